"""The dispatcher: runs a hierarchical plan, monitors it, and drives diagnosis and recovery (paper §II).

:class:`Supervisor` walks the plan tree (Fig. 17) depth first. For each node:

1. **discrete monitoring before**: the node's preconditions (the operator's,
   grounded with the node's operands) are asserted as ``condition`` facts and
   a ``monitor-request`` asks the monitoring rules to check them against the
   world model (Fig. 1); a ``(sensor NAME VALUE)`` precondition (the tool on
   the flange, the jig in place) is checked against the discrete sensors, read
   through the frames just before, so a wrong tool is found before the robot
   moves, not by what it hits;
2. **execution**: a primitive is executed through the cell port (frame slots
   and methods only) while the low-level monitor checks every force/torque
   sample against the operation's nominal band; a deviation stops the guarded
   move. A composite node runs its children stage by stage (the nodes of a
   ``concurrent:`` stage are dispatched together: all are ``running`` at once;
   the simulated cell is one process, so they execute one after the other);
3. **discrete monitoring after**: the operator's expected sensor readings are
   read through the frames; when they hold, the add/delete effects update the
   world model; the intended effects are then confirmed by the monitoring
   rules;
4. on a failure: **diagnosis** (:mod:`.diagnose`), the **operator** when the
   rules cannot classify with enough support (:mod:`.operator`), then
   **recovery** (:mod:`.recover`): the chosen strategy runs as a supervised
   sub-plan and the node is retried, at most ``max_retries`` times. When a
   level cannot classify, explain or recover, the failure goes up to the
   parent with its context, and from the top to the operator with a
   replan/reschedule request. The nominal plan is never altered.

Every step is journalled (:mod:`engine.journal`); ``observer(kind, text, data)``
gets a readable account as it goes.
"""
from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from engine.plans import Plan, PlanNode, ground
from engine.supervisor.cellport import CellPort, Execution, FramePort
from engine.supervisor.diagnose import Diagnoser, Diagnosis, Symptom, breach_excess, motion_direction, object_motion
from engine.tutor import AbsentOperator, OperatorAnswer, OperatorQuestion
from engine.supervisor.recover import STRATEGY_ASKS_OPERATOR, Proposal, Recoverer
from engine.supervisor.world import WorldModel

__all__ = ["Supervisor", "RunReport", "FailureReport"]

log = logging.getLogger(__name__)


@dataclass
class FailureReport:
    """One failure episode as the user sees it (``report.json``, ``--json``)."""

    episode: str
    node: str
    operation: str | None
    kind: str
    event: int                        # journal event id: `cellsup explain --event ID`
    detection: dict | None
    diagnosis: dict
    recoveries: list[dict] = field(default_factory=list)
    outcome: str = "pending"          # recovered | escalated | not-confirmed
    operator: dict | None = None      # the operator's classification, when asked for one
    escalated_from: str | None = None
    requests: list[dict] = field(default_factory=list)   # "clear the cell", "replan" and the answers

    def to_dict(self) -> dict:
        return {"episode": self.episode, "node": self.node, "operation": self.operation,
                "kind": self.kind, "event": self.event, "detection": self.detection,
                "classification": self.diagnosis.get("levels"),
                "failure": self.diagnosis.get("failure"), "also": self.diagnosis.get("also") or [],
                "family": self.diagnosis.get("family"),
                "attributes": self.diagnosis.get("attributes"), "source": self.diagnosis.get("source"),
                "support": self.diagnosis.get("support"),
                "explanation": self.diagnosis.get("causes", [])[:3],
                "recoveries": self.recoveries, "outcome": self.outcome, "operator": self.operator,
                "requests": self.requests, "escalated_from": self.escalated_from}


@dataclass
class RunReport:
    """What happened in one supervised run of a plan."""

    plan: str
    run: int
    status: str                        # succeeded | recovered | escalated
    states: dict[str, str]
    failures: list[FailureReport]
    journal: str
    duration_s: float
    escalation: dict | None = None
    relearned: list[dict] = field(default_factory=list)

    def to_dict(self) -> dict:
        return {"plan": self.plan, "run": self.run, "status": self.status, "states": self.states,
                "failures": [f.to_dict() for f in self.failures], "journal": self.journal,
                "duration_s": round(self.duration_s, 3), "escalation": self.escalation,
                "relearned": self.relearned}


@dataclass
class _Failure:
    """A failure travelling up the plan hierarchy."""

    symptom: Symptom
    diagnosis: Diagnosis
    report: FailureReport
    clips_episode: str
    stage: int = 0          # the parent's stage where it happened (to resume there)
    failed_strategies: list[str] = field(default_factory=list)   # sub-plans that failed below


class _Escalated(Exception):
    def __init__(self, failure: _Failure):
        self.failure = failure


class _Restart(Exception):
    """A recovery re-established the operation's start elsewhere: the parent starts over,
    or, when the sub-plan itself did an ancestor's operation (a re-pick does the pick),
    that ancestor is complete (``complete`` names it)."""

    def __init__(self, node: PlanNode, strategy: str, complete: str | None = None):
        self.node = node
        self.strategy = strategy
        self.complete = complete


class Supervisor:
    """Supervise plans on a cell seen through its frame system.

    Parameters
    ----------
    kb : the ``KnowledgeBase`` (operators, strategies, taxonomy, causal links).
    engine : an ``engine.clips_engine.Engine`` with the KB (and learned rules) loaded.
    frames : the cell's ``FrameSystem`` (or pass ``port=``, a :class:`CellPort`).
    journal : an :class:`engine.journal.Journal`.
    bands : operation/profile name → ``learning.band.NominalBand``.
    operator : an operator (``engine.tutor``); absent by default.
    trainer : an :class:`engine.tutor.Trainer` to turn operator answers into
        examples and re-learn (optional).
    max_retries : recovery attempts per node before escalating.
    before_node : ``f(node, attempt)`` called before each try of a node, ahead of its
        discrete check (the harness arms provoked errors there; the supervisor itself
        never touches the simulator).
    observer : ``f(kind, text, data)`` for a readable account as it goes.
    """

    def __init__(self, kb: Any, engine: Any, frames: Any = None, journal: Any = None, *,
                 port: CellPort | None = None, bands: dict | None = None, operator: Any = None,
                 trainer: Any = None, max_retries: int = 2, min_support: float = 3.0,
                 seed: int | None = None, before_node: Callable | None = None,
                 observer: Callable | None = None) -> None:
        if port is None and frames is None:
            raise ValueError("Supervisor needs the cell's frames (or a port)")
        self.kb = kb
        self.engine = engine
        self.port: CellPort = port if port is not None else FramePort(frames)
        self.journal = journal
        self.bands = dict(bands or {})
        self.operator = operator or AbsentOperator()
        self.trainer = trainer
        self.max_retries = int(max_retries)
        self.max_unconfirmed = 3
        self.seed = seed
        self.before_node = before_node
        self.observer = observer
        self.world = WorldModel(engine)
        self.diagnoser = Diagnoser(kb, engine, min_support=min_support)
        self.recoverer = Recoverer(kb, engine)
        self._run: int | None = None
        self._plan: Plan | None = None
        self._failures: list[FailureReport] = []
        self._n_episodes = 0
        self._n_questions = 0
        self._relearned: list[dict] = []
        self.traces: list[tuple[str, np.ndarray]] = []   # (profile, trace) of each nominal motion
        self._restarts: dict[str, int] = {}
        self._after_restart: set[str] = set()
        self._completed_by_recovery: set[str] = set()
        # nodes recovered through a restart of their operation (a regrasp, a re-pick): the
        # failed node and the operation that started over end "recovered", not "succeeded"
        self._recovered: set[str] = set()

    # ------------------------------------------------------------------ helpers
    def _say(self, kind: str, text: str, **data: Any) -> None:
        log.info("%s: %s", kind, text)
        if self.observer is not None:
            self.observer(kind, text, data)

    def _rec(self, kind: str, node: PlanNode | None = None, episode: str | None = None, **kw: Any) -> int:
        if self.journal is None:
            return 0
        return self.journal.record(kind, run=self._run, node=node.id if node else None, episode=episode, **kw)

    def _operator(self, name: str):
        op = self.kb.operators.get(name)
        if op is None:
            raise KeyError(f"operator {name!r} is not in the KB")
        return op

    def _diagnosis_fact(self, episode: str, failure: str, source: str, reason: str) -> dict:
        """The slots of a CLIPS ``diagnosis`` fact naming ``failure`` at its taxonomy level."""
        return {"episode": episode, "failure": failure, "level": int(self.kb.taxonomy[failure].level),
                "source": source, "reason": reason}

    def _sensors(self) -> dict[str, str]:
        readings = self.port.sensors()
        self.world.sync_sensors(readings)
        return readings

    def _set_state(self, node: PlanNode, state: str, **data: Any) -> None:
        self.world.set_state(node.id, state)
        self._rec("node-state", node, state=state, operator=node.operator, **data)

    # ------------------------------------------------------------------ running a plan
    def run_plan(self, plan: Plan) -> RunReport:
        """Supervise ``plan`` from its root; returns the :class:`RunReport`."""
        t0 = time.perf_counter()
        self._plan = plan
        self._failures = []
        if hasattr(self.port, "positions") and plan.positions:
            self.port.positions.update(plan.positions)
        if hasattr(self.port, "new_run"):
            self.port.new_run()     # a second run on one port does not back off to the first's poses
        self._relearned = []
        if self.journal is not None:
            self._run = self.journal.start_run(plan.name, seed=self.seed, path=plan.path)
        self.world.reset()
        self._restarts = {}
        self._after_restart = set()
        self._completed_by_recovery = set()
        self._recovered = set()
        self._n_episodes = 0
        self._n_questions = 0
        self.world.add(plan.initial_state)
        for n in plan.walk():
            op = self.kb.operators.get(n.operator)
            self.world.add_node(n.id, n.operator, n.parent.id if n.parent else None,
                                getattr(op, "level", 1) or 1)
        self._sensors()
        self._say("run", f"plan {plan.name}: {sum(1 for _ in plan.walk())} nodes")
        escalation = None
        try:
            self._node(plan.root, depth=0)
            status = "recovered" if self._failures else "succeeded"
        except _Escalated as esc:
            status = "escalated"
            escalation = self._escalate_to_operator(esc.failure)
        except BaseException as exc:
            # Whatever stopped the run (a bug, Ctrl-C), the journal says the run ended and how.
            if self.journal is not None and self._run is not None:
                self.journal.finish_run(self._run, "aborted", error=f"{type(exc).__name__}: {exc}")
            raise
        for f in self._failures:
            self._rec("outcome", None, f.episode, outcome=f.outcome, node_id=f.node)
        states = self.world.states()
        states = {n.id: states.get(n.id, "pending") for n in plan.walk()}
        if self.journal is not None:
            self.journal.finish_run(self._run, status, failures=len(self._failures))
        self._say("run", f"plan {plan.name} {status}"
                  + (f" after {len(self._failures)} failure(s)" if self._failures else ""))
        return RunReport(plan=plan.name, run=self._run or 0, status=status, states=states,
                         failures=list(self._failures),
                         journal=str(getattr(self.journal, "path", "")), duration_s=time.perf_counter() - t0,
                         escalation=escalation, relearned=list(self._relearned))

    def _node(self, node: PlanNode, depth: int, *, recovery: bool = False) -> str:
        """Run one node to success (returns its final state) or raise :class:`_Escalated`."""
        op = self._operator(node.operator)
        self._set_state(node, "running")
        self._rec("node-dispatched", node, operator=node.operator, operands=node.operands,
                  level=depth, in_recovery=recovery)
        self._say("dispatch", f"{'  ' * depth}{node.id} ({node.operator})", node=node.id)
        attempt = 0
        unconfirmed = 0  # retries after deviations diagnosis did not confirm (own budget)
        tried: list[str] = []
        resume = 0  # for a composite retried after a recovery: the stage to resume at
        max_retries = node.max_retries if node.max_retries is not None else self.max_retries
        while True:
            failure: _Failure | None = None
            # A composite resumed after a recovery is past its preconditions; a recovery
            # step is a reflexive action from a failure state the STRIPS model does not
            # describe, so only its intended effects are confirmed.
            fresh_start = node.id in self._after_restart
            self._after_restart.discard(node.id)
            if self.before_node is not None:
                # Before the discrete check: what the harness arms (a wrong tool put on the
                # wrist) is part of the world the preconditions are checked against.
                self.before_node(node, attempt)
            symptom = self._check(node, op, "before") if not (resume or recovery or fresh_start) else None
            if symptom is None:
                if node.is_primitive:
                    symptom = self._execute(node, op, attempt, recovery or fresh_start)
                else:
                    try:
                        resume = self._children(node, depth, resume, recovery)
                    except _Escalated as esc:
                        failure = esc.failure
                        resume = esc.failure.stage
            if symptom is None and failure is None:
                symptom = self._confirm_effects(node, op)
            if symptom is None and failure is None:
                state = "recovered" if attempt or node.id in self._completed_by_recovery \
                    or node.id in self._recovered else "succeeded"
                self._set_state(node, state)
                self._say("done", f"{'  ' * depth}{node.id} {state}", node=node.id)
                return state
            self.world.set_state(node.id, "failed")
            if failure is None:
                failure = self._diagnose(node, symptom, depth)
            else:
                failure = self._climb(node, failure, depth)
                # A strategy whose sub-plan already failed below is not tried again from here
                # (a regrasp that could not grasp the part would start by carrying nothing).
                tried.extend(s for s in failure.failed_strategies if s not in tried)
            if recovery:
                # Inside a recovery sub-plan there is no second recovery: the sub-plan fails.
                failure.report.outcome = "escalated"
                self._set_state(node, "escalated", episode=failure.report.episode)
                raise _Escalated(failure)
            if not failure.diagnosis.confirmed and unconfirmed < self.max_unconfirmed:
                unconfirmed += 1
                attempt_nc = True
            else:
                attempt_nc = False
            if not attempt_nc and attempt >= max_retries:
                self._say("escalate", f"{'  ' * depth}{node.id}: {attempt} recovery attempt(s) used up", node=node.id)
                failure.report.outcome = "escalated"
                self._set_state(node, "escalated", episode=failure.report.episode)
                raise _Escalated(failure)
            if attempt_nc:
                attempt += 1
                self._say("retry", f"{'  ' * depth}{node.id}: deviation not confirmed, retrying", node=node.id)
                failure.report.outcome = "not-confirmed"
                self._cleanup(failure, node)
                continue
            ok = self._recover(node, failure, tried, attempt + 1, depth)
            self._cleanup(failure, node)
            if not ok:
                last = failure.report.recoveries[-1] if failure.report.recoveries else {}
                if last.get("outcome") == "sub-plan failed" and last.get("strategy"):
                    failure.failed_strategies.append(last["strategy"])
                failure.report.outcome = "escalated"
                self._set_state(node, "escalated", episode=failure.report.episode)
                raise _Escalated(failure)
            attempt += 1
            if not node.is_primitive and not self._resumable(node, resume):
                # The sub-plan took the robot away from where the failed stage starts (a tool
                # exchange goes to the magazine): the operation starts over from its first
                # stage, its preconditions checked again; its first motion starts from here.
                first = next((n for n in node.stages()[0][0].walk() if n.is_primitive), None)
                if first is not None:
                    self._after_restart.add(first.id)
                self._say("restart", f"{'  ' * depth}{node.id}: starting over after {tried[-1]}", node=node.id)
                self._rec("restart", node, strategy=tried[-1], from_node=failure.report.escalated_from)
                resume = 0
            if node.parent is not None and self.recoverer.regrasps(tried[-1]) and node.is_primitive \
                    and self._restarts.get(node.parent.id, 0) < self.max_retries:
                self._restarts[node.parent.id] = self._restarts.get(node.parent.id, 0) + 1
                # The part was picked anew: this node's start state is gone, the operation
                # above it starts over (e.g. place: transfer again, then approach-ungrasp).
                self._set_state(node, "recovered", strategy=tried[-1])
                self._recovered.add(node.id)
                done = self.recoverer.redoes(tried[-1], [a.operator for a in node.ancestors()])
                complete = next((a.id for a in node.ancestors() if a.operator == done), None) if done else None
                raise _Restart(node, tried[-1], complete)
            self._set_state(node, "running", attempt=attempt)

    def _resumable(self, node: PlanNode, stage: int) -> bool:
        """Whether the world model still holds the preconditions of the first primitive of
        ``node``'s stage ``stage`` (after a recovery, before resuming there)."""
        stages = node.stages()
        if stage >= len(stages):
            return True
        first = next((n for n in stages[stage][0].walk() if n.is_primitive), None)
        op = self.kb.operators.get(first.operator) if first is not None else None
        if op is None:
            return True
        for lit in (ground(l, first.operands) for l in op.preconditions):
            positive = not (lit and lit[0] == "not")
            lit = tuple(lit if positive else lit[1:])
            if not lit or lit[0] == "sensor" or any(str(a).startswith("?") for a in lit):
                continue
            if self.world.holds(lit) != positive:
                return False
        return True

    def _children(self, node: PlanNode, depth: int, start: int, recovery: bool) -> int:
        stages = node.stages()
        i = start
        while i < len(stages):
            stage = stages[i]
            try:
                self._stage(node, stage, i, depth, recovery)
            except _Restart as rs:
                if rs.complete == node.id:
                    # The sub-plan did this whole operation (e.g. a re-pick is a pick): done.
                    self._say("restart", f"{'  ' * depth}{node.id}: done by {rs.strategy} at {rs.node.id}",
                              node=node.id)
                    self._rec("completed-by-recovery", node, strategy=rs.strategy, from_node=rs.node.id)
                    self._completed_by_recovery.add(node.id)
                    return len(stages)
                if rs.complete is not None:
                    raise
                self._recovered.add(node.id)
                # The recovery re-established the start of this operation elsewhere (a part
                # picked anew): the first motion again starts from there, not from the nominal
                # start its preconditions and band describe.
                first = next((n for n in stages[0][0].walk() if n.is_primitive), None)
                if first is not None:
                    self._after_restart.add(first.id)
                self._say("restart", f"{'  ' * depth}{node.id}: starting over after {rs.strategy} at {rs.node.id}",
                          node=node.id)
                self._rec("restart", node, strategy=rs.strategy, from_node=rs.node.id)
                i = 0
                continue
            i += 1
        return len(stages)

    def _stage(self, node: PlanNode, stage: list[PlanNode], i: int, depth: int, recovery: bool) -> None:
        if len(stage) > 1:
            self._say("concurrent", f"{'  ' * (depth + 1)}dispatching together: "
                      + ", ".join(n.id for n in stage), nodes=[n.id for n in stage])
            for n in stage:
                self.world.set_state(n.id, "running")
        for child in stage:
            try:
                self._node(child, depth + 1, recovery=recovery)
            except _Escalated as esc:
                esc.failure.stage = i
                raise

    # ------------------------------------------------------------------ monitoring
    def _conditions(self, node: PlanNode, literals: list[tuple], kind: str) -> list[tuple[str, dict]]:
        out = []
        for lit in literals:
            holds = "TRUE"
            if lit and lit[0] == "not":
                holds, lit = "FALSE", tuple(lit[1:])
            if not lit or any(str(a).startswith("?") for a in lit):
                log.debug("node %s: %s literal %s has unbound variables; not checked", node.id, kind, lit)
                continue
            out.append(("condition", {"node": node.id, "kind": kind, "relation": lit[0],
                                      "args": list(lit[1:]), "holds": holds}))
        return out

    def _check(self, node: PlanNode, op: Any, phase: str) -> Symptom | None:
        """Discrete monitoring through the monitoring rules; a Symptom when a literal fails."""
        eng = self.engine
        if phase == "before":
            lits = [ground(l, node.operands) for l in op.preconditions]
            kind = "precondition"
        else:
            lits = list(node.intended_effects) or [ground(l, node.operands) for l in op.intended_effects]
            kind = "intended-effect"
        conds = self._conditions(node, lits, kind)
        if not conds:
            return None
        if phase == "before" and any(c[1]["relation"] == "sensor" for c in conds):
            # A (sensor NAME VALUE) precondition is checked against the cell as it is now,
            # read through the frames (a tool changed by hand since the last reading).
            self._sensors()
        eng.assert_facts(conds + [("monitor-request", {"node": node.id, "phase": phase})])
        eng.clear_firings()
        eng.run()
        firings = list(eng.firings)
        mine = [f for f in eng.facts("deviation") if str(f.get("node")) == node.id]
        devs = [f for f in mine if f.get("kind") == kind]
        signal = [f for f in mine if f.get("kind") == "signal"]
        # The conditions were only for this check.
        idx = [f["__index"] for f in eng.facts("condition") if str(f.get("node")) == node.id]
        if idx:
            eng.retract(idx)
        if signal and node.is_primitive:
            # The monitoring rules saw a signal-health reading go bad (a late controller, a
            # force/torque signal that dropped out): a system fault, whatever the literals say.
            return self._signal_symptom(node, signal[0], firings)
        if signal:
            # An operation or task does not drive the devices itself: its primitives, where
            # the signals are watched, will see the fault; this node's copy is dropped.
            self.world.clear_episode([str(f.get("episode")) for f in signal])
        if not devs:
            return None
        unmet = [tuple(str(x) for x in (d.get("literal") or [])) for d in devs]
        sensors = self.world.sensors()
        shown = [f"{u[1]}={u[2]} (reads {sensors.get(u[1], 'nothing')})" if len(u) == 3 and u[0] == "sensor"
                 else " ".join(u) for u in unmet]
        self._say("monitor", f"{node.id}: {kind} not met: " + "; ".join(shown), node=node.id)
        return Symptom(kind="precondition" if phase == "before" else "effect", node=node,
                       operation=node.operator, unmet=unmet, sensors=sensors,
                       message=f"{kind} not met", clips_episode=str(devs[0].get("episode")),
                       firings=firings)

    def _signal_symptom(self, node: PlanNode, dev: dict, firings: list) -> Symptom:
        episode = str(dev.get("episode"))
        tax = self.kb.taxonomy
        named = [str(f.get("failure")) for f in self.engine.facts("diagnosis")
                 if str(f.get("episode")) == episode and str(f.get("failure")) in tax
                 and tax[str(f["failure"])].family == "system-fault"]
        fault = max(named, key=lambda n: tax[n].level) if named else None
        literal = " ".join(str(a) for a in dev.get("literal") or [])
        self._say("fault", f"{node.id}: signal health: {literal}", node=node.id)
        return Symptom(kind="fault", node=node, operation=node.operator, fault=fault,
                       message=f"signal health {literal}", sensors=self.world.sensors(),
                       clips_episode=episode, firings=firings)

    def _stuck_sensor(self, node: PlanNode, sensors: dict[str, str]) -> Symptom | None:
        """A device that says it did what it was told while its sensor says otherwise:
        the sensor is suspect (the feeder answers that it fed a part, part-in-feeder says none)."""
        ex = getattr(self, "_last_execution", None)
        answer = (ex.data.get("answer") if ex is not None else None) or {}
        if node.operator == "feed-part" and answer.get("ok") and answer.get("value") is True \
                and sensors.get("part-in-feeder") == "false":
            self._say("fault", f"{node.id}: the feeder reports a part fed, part-in-feeder reads false", node=node.id)
            return Symptom(kind="fault", node=node, operation=node.operator, fault="discrete-sensor-stuck",
                           message="FEED answered ok (a part presented) but part-in-feeder reads false",
                           sensors=sensors)
        return None

    def _confirm_effects(self, node: PlanNode, op: Any) -> Symptom | None:
        """Read the sensors the operator names; apply its effects when they agree; confirm."""
        sensors = self._sensors()
        if node.is_primitive:
            stuck = self._stuck_sensor(node, sensors)
            if stuck is not None:
                return stuck
        expected = [(e.sensor, ground((str(e.value),), node.operands)[0]) for e in getattr(op, "sensors", []) or []]
        wrong = [(s, v, sensors.get(s)) for s, v in expected if sensors.get(s) is not None and sensors.get(s) != v]
        ex = getattr(self, "_last_execution", None)
        measured = (ex.data.get("calibration") if ex is not None and node.is_primitive else None) or None
        if measured is not None:
            self._rec("calibration", node, **measured)
            self._say("calibrate", f"{node.id}: {measured.get('message')}", node=node.id)
        # The device measured that the action did not achieve its effect (no part seated
        # where it was to be calibrated): the effects are not applied, the check below fails.
        refused = node.is_primitive and ex is not None and ex.data.get("effects") is False
        if not wrong and not refused:
            self.world.apply([ground(l, node.operands) for l in op.add],
                             [ground(l, node.operands) for l in op.delete])
        elif wrong:
            self._say("monitor", f"{node.id}: sensors disagree: "
                      + ", ".join(f"{s}={got} (expected {v})" for s, v, got in wrong), node=node.id)
        return self._check(node, op, "after")

    def _execute(self, node: PlanNode, op: Any, attempt: int, recovery: bool = False) -> Symptom | None:
        # A recovery step starts from a failure state (in contact, part displaced), not from
        # the nominal start its band was learned from: it is guarded by the monitor's
        # collision guard and by discrete monitoring only.
        band = self.bands.get(op.profile) if op.profile and not recovery else None
        # A retract starts pressed against whatever stopped the move: releasing that force
        # is what it is for, so the collision guard (a force change from the start) is off.
        guard = not (recovery and node.operator == "depart")
        ex: Execution = self.port.execute(node, op, band, guard=guard, retry=attempt > 0)
        self._last_execution = ex
        answer = ex.data.get("answer")
        if isinstance(answer, dict) and answer.get("waited_s"):
            # a device that waited (an empty feeder waiting for its supply): say how long
            self._say("wait", f"{node.id}: waited {float(answer['waited_s']):.1f} s for the device"
                      + ("" if answer.get("ok") else ", in vain"), node=node.id)
            self._rec("device-wait", node, waited_s=float(answer["waited_s"]), ok=bool(answer.get("ok")))
        if ex.ok:
            if ex.trace is not None and op.profile and len(ex.trace):
                self.traces.append((op.profile, ex.trace))
            if ex.trace is not None:
                self._rec("trace", node, trace=self._trace_record(node, op, ex, band), samples=ex.samples)
            return None
        direction = motion_direction(self.port, node)
        probe = self._probe(node, ex, direction) if ex.kind == "deviation" and band is not None and guard else None
        sensors = self._sensors()
        kind = "fault" if ex.kind == "fault" else "deviation"
        if ex.kind == "deviation":
            b = ex.breach or {}
            if b.get("kind") == "condition":
                self._say("deviation", f"{node.id}: condition {b.get('name')} held at sample {b.get('sample')} "
                          f"({b.get('channel')} {float(b.get('value') or 0):.1f} > {b.get('high')}); move stopped",
                          node=node.id)
            else:
                self._say("deviation", f"{node.id}: {b.get('channel')} left the band at sample {b.get('sample')} "
                          f"(by {float(b.get('amount') or 0):.2f}); move stopped", node=node.id)
        else:
            self._say("fault", f"{node.id}: {ex.fault}: {ex.message}", node=node.id)
        # How far outside the band, in the band's standard deviations, from the breach
        # through the hold after the stop.
        noise = breach_excess(band, ex.trace, ex.breach) if kind == "deviation" else None
        return Symptom(kind=kind, node=node, operation=node.operator, breach=ex.breach, fault=ex.fault,
                       message=ex.message, trace=ex.trace, window=ex.window, sensors=sensors, excess_sigma=noise,
                       direction=direction, probe=probe)

    def _probe(self, node: PlanNode, ex: Execution, direction: Any) -> dict | None:
        """Probe the contact that stopped a guarded move when the hold after the stop says the
        object stands still: a hand pushing an object steadily looks the same through the
        wrist sensor. The port backs off and holds again (``FramePort.probe``); the sensors
        are read after it."""
        probe = getattr(self.port, "probe", None)
        if probe is None:
            return None
        judged, _ = object_motion(ex.trace, (ex.breach or {}).get("sample"), direction)
        if judged != "still":
            return None
        out = probe(node)
        if out is not None:
            self._rec("contact-probe", node, back_m=out.get("back_m"), samples=int(len(out["trace"])))
        return out

    def _trace_record(self, node: PlanNode, op: Any, ex: Execution, band: Any) -> dict:
        trace = ex.trace if ex.trace is not None else ex.window
        rec: dict = {"operation": node.operator, "trace": trace}
        if band is not None and trace is not None and getattr(band, "low", None) is not None:
            n = min(len(band.low), len(trace))
            rec.update(band_low=band.low[:n], band_high=band.high[:n], band_mean=band.mean[:n])
        return rec

    # ------------------------------------------------------------------ diagnosis
    def _new_episode(self) -> str:
        self._n_episodes += 1
        return f"e{self._n_episodes}"

    def _diagnose(self, node: PlanNode, symptom: Symptom, depth: int) -> _Failure:
        episode = self._new_episode()
        clips_ep = symptom.clips_episode or f"{node.id}-{episode}"
        op = self.kb.operators.get(node.operator)
        band = self.bands.get(op.profile) if op is not None and op.profile else None
        ex = getattr(self, "_last_execution", None) if symptom.kind in ("deviation", "fault") else None
        detection = dict(symptom.breach) if symptom.breach else (
            {"unmet": [" ".join(u) for u in symptom.unmet]} if symptom.unmet else
            {"fault": symptom.fault, "message": symptom.message})
        trace = self._trace_record(node, op, ex, band) if ex is not None and (
            ex.trace is not None or ex.window is not None) else None
        dev = dict(symptom.breach, operation=node.operator) if symptom.breach else None
        ev = self._rec("failure", node, episode, trace=trace, deviation=dev, symptom=symptom.kind,
                       detection=detection, clips_episode=clips_ep)
        d = self.diagnoser.diagnose(clips_ep, symptom)
        d.episode = episode
        report = FailureReport(episode=episode, node=node.id, operation=node.operator, kind=symptom.kind,
                               event=ev, detection=detection, diagnosis=d.to_dict())
        self._failures.append(report)
        failure = _Failure(symptom, d, report, clips_ep)
        if d.needs_operator:
            self._ask(node, failure, reason=d.reason)
        report.diagnosis = d.to_dict()
        self._update_world(symptom.sensors)
        self._rec("diagnosis", node, episode, firings=d.firings,
                  diagnosis={"failure": d.failure, "family": d.family, "level": d.level, "source": d.source,
                             "summary": d.summary, "levels": d.levels, "causes": d.causes,
                             "attributes": d.attributes, "support": d.support, "set_aside": d.set_aside,
                             "also": d.also, "reason": d.reason, "confirmed": d.confirmed,
                             "contact": d.contact})
        cause = d.causes[0]["nodes"][0] if d.causes and d.causes[0].get("nodes") else None
        self._say("diagnosis", f"{'  ' * depth}{node.id}: " + " < ".join(d.levels)
                  + (f", caused by {cause}" if cause else "") + f" [{d.source}]", node=node.id)
        return failure

    def _update_world(self, sensors: dict[str, str]) -> None:
        """After a diagnosis, the world model follows the discrete sensors (paper II-3: the
        diagnosis "updates the internal model"): a gripper that is not clamping holds nothing."""
        if sensors.get("gripper-state") in ("open", "closed"):
            held = [l for l in self.world.literals() if l[0] == "holding"]
            if held:
                self.world.delete(held)
                self.world.add([("gripper-empty", l[1]) for l in held if len(l) > 1])
                self._rec("world-update", None, removed=[list(l) for l in held],
                          reason=f"gripper-state={sensors.get('gripper-state')}")

    def _ask(self, node: PlanNode, failure: _Failure, *, reason: str, kind: str = "classify") -> OperatorAnswer:
        d = failure.diagnosis
        self._n_questions += 1
        q = OperatorQuestion(episode=failure.report.episode, node=node.id, operation=failure.symptom.operation,
                             kind=kind, number=self._n_questions, detection=failure.report.detection,
                             proposed=list(d.path), support=d.support,
                             causes=[c.get("nodes", []) for c in d.causes],
                             strategies=list(getattr(self._operator(node.operator), "recovery", []) or []),
                             reason=reason,
                             causes_for=lambda f: [c.get("nodes", []) for c in
                                                   self.diagnoser.explain(f, failure.symptom.sensors)])
        self._rec("operator-question", node, failure.report.episode, question=kind, reason=reason,
                  proposed=d.path)
        self._say("operator", f"{node.id}: asking the operator ({reason})", node=node.id)
        answer = self.operator.ask(q)
        self._rec("operator-answer", node, failure.report.episode, answer=answer.to_dict())
        if kind == "classify":
            failure.report.operator = answer.to_dict()
        else:
            failure.report.requests.append({"kind": kind, "reason": reason, **answer.to_dict()})
        if kind == "classify" and not answer.declined and answer.classification:
            self.diagnoser.apply_answer(d, answer, failure.symptom)
            self.engine.assert_fact("diagnosis", **self._diagnosis_fact(
                failure.clips_episode, answer.failure, "operator", "classified by the operator"))
            self._say("operator", f"{node.id}: operator says " + " > ".join(answer.classification)
                      + (f", caused by {answer.explanation}" if answer.explanation else ""), node=node.id)
            if self.trainer is not None and failure.symptom.window is not None and failure.symptom.operation:
                info = self.trainer.add_operator_example(failure.symptom.operation, d.attributes,
                                                         failure.symptom.window, failure.symptom.trace,
                                                         episode=failure.report.episode)
                self._rec("example-added", node, failure.report.episode, **info)
                if info.get("relearned"):
                    relearned = info["relearned"]
                    self._relearned.append(relearned)
                    self._rec("relearned", node, failure.report.episode, **relearned)
                    if relearned.get("loaded", True):
                        self._say("learn", f"re-learned {failure.symptom.operation}: {relearned.get('rules')} rules "
                                  f"hot-loaded", node=node.id)
                    else:
                        diags = relearned.get("diagnostics") or []
                        why = relearned.get("reason") or (str(diags[0]) if diags else "the new rules were refused")
                        self._say("learn", f"re-learning {failure.symptom.operation} did not load ({why}); "
                                  f"the previous rules stay", node=node.id)
        elif answer.declined:
            self._say("operator", f"{node.id}: the operator gives no answer", node=node.id)
        return answer

    def _climb(self, node: PlanNode, child: _Failure, depth: int) -> _Failure:
        """A child's failure reaches this node with its context (the diagnosis is kept)."""
        episode = child.report.episode
        clips_ep = f"{child.clips_episode}-{node.id}"
        d = child.diagnosis
        # The parent sees the same failure: a deviation of this node with the child's diagnoses.
        facts = [("deviation", {"episode": clips_ep, "node": node.id, "operation": node.operator,
                                "kind": _clips_kind(child.symptom.kind)})]
        if d.failure:
            facts.append(("diagnosis", self._diagnosis_fact(
                clips_ep, d.failure, d.source if d.source in ("learned", "hand", "operator") else "hand",
                f"escalated from {child.report.node}")))
            for extra in d.also:
                if extra in self.kb.taxonomy:
                    facts.append(("diagnosis", self._diagnosis_fact(
                        clips_ep, extra, "hand", f"escalated from {child.report.node}")))
            root = _root_cause(self.kb, child)
            if root is not None:
                facts.append(("diagnosis", self._diagnosis_fact(clips_ep, *root)))
        self.engine.assert_facts(facts)
        self.engine.run()
        self._rec("escalated", node, episode, from_node=child.report.node, failure=d.failure)
        self._say("escalate", f"{'  ' * depth}{child.report.node} -> {node.id}: {d.summary}", node=node.id)
        report = child.report
        report.escalated_from = report.escalated_from or child.report.node
        report.node = node.id
        return _Failure(child.symptom, d, report, clips_ep, child.stage, list(child.failed_strategies))

    # ------------------------------------------------------------------ recovery
    def _recover(self, node: PlanNode, failure: _Failure, tried: list[str], attempt: int, depth: int) -> bool:
        d = failure.diagnosis
        failures = ([d.failure] if d.failure else []) + list(d.also)
        # The root cause found by the causal explanation is evidence for recovery rules too
        # (a moving object will have gone after a wait; a stopped one will not).
        root = _root_cause(self.kb, failure)
        if root is not None:
            self.engine.assert_fact("diagnosis", **self._diagnosis_fact(failure.clips_episode, *root))
            failures.append(root[0])
        choice = self.recoverer.propose(failure.clips_episode, node, failures, tried=tried,
                                        prior_firings=d.firings)
        op = self._operator(node.operator)
        listed = list(getattr(op, "recovery", []) or [])
        if listed:
            # The rules propose; the node's operator says which strategies apply at this level.
            keep = [p for p in [choice.chosen] + choice.alternatives if p is not None and p.strategy in listed]
            dropped = [p.strategy for p in [choice.chosen] + choice.alternatives
                       if p is not None and p.strategy not in listed]
            choice.chosen = keep[0] if keep else None
            choice.alternatives = keep[1:]
            if dropped:
                log.info("%s: strategies %s not listed by operator %s", node.id, dropped, node.operator)
        answer = failure.report.operator
        if answer and answer.get("recovery") and answer["recovery"] not in tried:
            # The operator's choice, when given, goes first.
            mine = Proposal(answer["recovery"], "chosen by the operator", 1000.0, "operator")
            if choice.chosen is not None:
                choice.alternatives.insert(0, choice.chosen)
            choice.chosen = mine
        entry = {"node": node.id, "attempt": attempt, "strategy": choice.chosen.strategy if choice.chosen else None,
                 "reason": choice.chosen.reason if choice.chosen else
                 (choice.none_reason or "no recovery strategy applies at this level"),
                 "priority": choice.chosen.priority if choice.chosen else None,
                 "source": choice.chosen.source if choice.chosen else None,
                 "rule": choice.chosen.rule if choice.chosen else None,
                 "alternatives": [a.to_dict() for a in choice.alternatives], "tried": list(tried)}
        if choice.chosen is None:
            entry["outcome"] = "none"
            failure.report.recoveries.append(entry)
            self._rec("recovery-chosen", node, failure.report.episode, firings=choice.firings,
                      recovery=dict(entry))
            self._say("recovery", f"{'  ' * depth}{node.id}: no recovery at this level", node=node.id)
            return False
        strategy = choice.chosen.strategy
        tried.append(strategy)
        self._say("recovery", f"{'  ' * depth}{node.id}: {strategy} ({choice.chosen.reason})", node=node.id)
        steps = self.recoverer.subplan(strategy, node, self._plan, attempt)
        ok = True
        for step in steps:
            op_s = self.kb.operators.get(step.operator)
            self.world.add_node(step.id, step.operator, node.id, getattr(op_s, "level", 1) or 1)
            try:
                self._node(step, depth + 1, recovery=True)
            except _Escalated as esc:
                ok = False
                entry["failed_step"] = step.id
                entry["step_failure"] = esc.failure.report.episode
                break
        if ok and strategy in STRATEGY_ASKS_OPERATOR:
            what = "please clear the cell and confirm" if strategy != "ask-operator" or not choice.chosen.reason \
                else f"{choice.chosen.reason}, please, and confirm"
            ans = self._ask(node, failure, reason=f"{strategy}: {what}", kind="clear")
            ok = not ans.declined
            entry["operator_confirmed"] = ok
        entry["steps"] = [s.id for s in steps]
        entry["outcome"] = "sub-plan done" if ok else "sub-plan failed"
        failure.report.recoveries.append(entry)
        self._rec("recovery-chosen", node, failure.report.episode, firings=choice.firings, recovery=dict(entry))
        if ok:
            failure.report.outcome = "recovered"
        return ok

    def _cleanup(self, failure: _Failure, node: PlanNode) -> None:
        self.world.clear_episode([failure.clips_episode], node.id)

    def _escalate_to_operator(self, failure: _Failure) -> dict:
        """From the top of the plan: a replan/reschedule request to the operator."""
        root = self._plan.root
        ans = self._ask(root, failure, reason="no level of the plan could recover: replan or reschedule",
                        kind="escalation")
        request = {"request": "replan-or-reschedule",
                   "failure": failure.diagnosis.failure,
                   "failed_node": failure.report.escalated_from or failure.report.node,
                   "operator": ans.to_dict()}
        self._rec("replan-request", root, failure.report.episode, **request)
        request["episode"] = failure.report.episode
        self._say("escalate", f"top of the plan reached: replan/reschedule requested for "
                  f"{failure.diagnosis.summary}", node=root.id)
        return request


def _clips_kind(kind: str) -> str:
    return {"deviation": "sensory", "fault": "signal", "precondition": "precondition",
            "effect": "intended-effect"}.get(kind, "sensory")


def _root_cause(kb: Any, failure: _Failure) -> tuple[str, str, str] | None:
    """(cause, source, reason) of the best causal chain's root when it is an external exception.

    The operator's explanation is the operator's word (source operator); the causal
    ranking's best chain is only a guess and says so in its reason, which recovery
    rules read (40-recovery.clp: a guessed stopped object does not rule out a retry).
    """
    d = failure.diagnosis
    if not (d.causes and d.causes[0].get("nodes")):
        return None
    root = d.causes[0]["nodes"][0]
    if not _external(kb, root):
        return None
    if (failure.report.operator or {}).get("explanation") == root:
        return root, "operator", "cause given by the operator"
    return root, "hand", "root cause of the best causal chain"


def _external(kb: Any, name: str) -> bool:
    return name in kb.taxonomy and kb.taxonomy[name].family == "external-exception"
