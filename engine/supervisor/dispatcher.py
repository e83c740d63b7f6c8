"""The dispatcher: walks a hierarchical plan and executes its nodes under supervision (paper §II).

:class:`Supervisor` walks the plan tree (Fig. 17) depth first. For each node:

1. **discrete monitoring before** (:class:`~engine.supervisor.monitor.ExecutionMonitor`):
   the node's preconditions are checked by the monitoring rules against the
   world model and, for a ``(sensor NAME VALUE)`` precondition, against the
   discrete sensors read just before, so a wrong tool is found before the
   robot moves, not by what it hits;
2. **execution**: a primitive is executed through the cell port (frame slots and methods only) while
   the low-level monitor checks every force/torque sample against the operation's nominal band; a
   deviation stops the guarded move. A composite node runs its children stage by stage
   (:meth:`Supervisor._run_stage`: the nodes of a ``concurrent:`` stage are dispatched together and
   run at the same time, in the cell's one stepping loop: :mod:`.concurrency`);
3. **discrete monitoring after**: expected sensor readings, add/delete effects, intended effects;
4. on a failure: **diagnosis** (:mod:`.diagnoser`), the **human operator** when the rules cannot
   classify with enough support (the dispatcher coordinates that interaction: :mod:`.questions`),
   then **recovery** (:mod:`.recovery`): the chosen strategy runs as a supervised sub-plan and the
   node is retried, at most ``max_retries`` times. When a level cannot classify, explain or recover,
   the failure goes up to the parent with its context, and from the top to the human operator with a
   replan/reschedule request. The nominal plan is never altered.

Every step is journalled (:mod:`engine.journal`, a failure's records at its decision: :mod:`.latency`);
``observer(kind, text, data)`` gets a readable account. The result is a :class:`~engine.supervisor.reports.RunReport`.
"""
from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from engine.plans import Plan, PlanNode
from engine.supervisor.cellport import CellPort, Execution
from engine.supervisor.concurrency import StageState, run_concurrent_stage
from engine.supervisor.diagnoser import Diagnoser
from engine.supervisor.latency import decision_made, failure_window
from engine.supervisor.frameport import FramePort
from engine.supervisor.monitor import ExecutionMonitor, Symptom, breach_excess, motion_direction
from engine.tutor import AbsentOperator
from engine.supervisor.questions import HumanOperatorQuestions
from engine.supervisor.recovery import (STRATEGY_ASKS_OPERATOR, Escalated, Failure, Recoverer, Restart, climb,
                                        replan_request, strips_operator)
from engine.supervisor.reports import FailureReport, RunReport, trace_record
from engine.supervisor.world import WorldModel

__all__ = ["Supervisor"]

log = logging.getLogger(__name__)


@dataclass
class _Tries:
    """The tries of one node: how many, and what recovery already did for it."""

    max_retries: int
    attempt: int = 0
    unconfirmed: int = 0      # retries after deviations diagnosis did not confirm (own budget)
    tried: list[str] = field(default_factory=list)   # recovery strategies, in order
    resume: int = 0           # for a composite retried after a recovery: the stage to resume at


class Supervisor:
    """Supervise plans on a cell seen through its frame system.

    Parameters
    ----------
    kb : the ``KnowledgeBase`` (operators, strategies, taxonomy, causal links).
    engine : an ``engine.clips.Engine`` with the KB (and learned rules) loaded.
    frames : the cell's ``FrameSystem`` (or pass ``port=``, a :class:`CellPort`).
    journal : an :class:`engine.journal.Journal`.
    bands : operation/profile name → ``learning.band.NominalBand``.
    operator : the human operator (``engine.tutor``); absent by default.
    trainer : an :class:`engine.tutor.Trainer` to turn the human operator's answers into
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
        self.kb, self.engine = kb, engine
        self.port: CellPort = port if port is not None else FramePort(frames)
        self.journal = journal
        self.bands = dict(bands or {})
        self.max_retries = int(max_retries)
        self.max_unconfirmed = 3
        self.seed = seed
        self.before_node = before_node
        self.observer = observer
        self.world = WorldModel(engine)
        self.diagnoser = Diagnoser(kb, engine, min_support=min_support)
        self.recoverer = Recoverer(kb, engine)
        self.monitor = ExecutionMonitor(kb, engine, self.world, self.port, say=self._say, record=self._rec)
        self.questions = HumanOperatorQuestions(kb, engine, self.diagnoser, operator or AbsentOperator(),
                                                trainer, say=self._say, record=self._rec)
        self._last_execution: Execution | None = None
        self._run: int | None = None
        self._plan: Plan | None = None
        self._failures: list[FailureReport] = []
        self._n_episodes = 0
        self.traces: list[tuple[str, np.ndarray]] = []   # (profile, trace) of each nominal motion
        self._restarts: dict[str, int] = {}
        self._after_restart: set[str] = set()
        self._completed_by_recovery: set[str] = set()
        # nodes recovered through a restart of their operation (a regrasp, a re-pick): the
        # failed node and the operation that started over end "recovered", not "succeeded"
        self._recovered: set[str] = set()
        self.stages = StageState()     # concurrent stages in progress (:mod:`.concurrency`)

    @property
    def human_operator(self) -> Any:
        """The human operator the supervisor asks (``AbsentOperator`` when none was given)."""
        return self.questions.human_operator

    @property
    def trainer(self) -> Any:
        """The trainer the human operator's classifications go to (None: no re-learning)."""
        return self.questions.trainer

    # ------------------------------------------------------------------ helpers
    def _say(self, kind: str, text: str, **data: Any) -> None:
        log.info("%s: %s", kind, text)
        if self.observer is not None:
            self.observer(kind, text, data)

    def _rec(self, kind: str, node: PlanNode | None = None, episode: str | None = None, **kw: Any) -> int:
        return 0 if self.journal is None else self.journal.record(
            kind, run=self._run, node=node.id if node else None, episode=episode, **kw)

    def _set_state(self, node: PlanNode, state: str, **data: Any) -> None:
        self.world.set_state(node.id, state)
        self._rec("node-state", node, state=state, operator=node.operator, **data)

    # ------------------------------------------------------------------ the plan walk
    def run_plan(self, plan: Plan) -> RunReport:
        """Supervise ``plan`` from its root; returns the :class:`RunReport`."""
        t0 = time.perf_counter()
        self._start_run(plan)
        self._say("run", f"plan {plan.name}: {sum(1 for _ in plan.walk())} nodes")
        escalation = None
        try:
            self._run_node(plan.root, depth=0)
            status = "recovered" if self._failures else "succeeded"
        except Escalated as esc:
            status = "escalated"
            escalation = self._escalate_to_human_operator(esc.failure)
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
                         escalation=escalation, relearned=list(self.questions.relearned))

    def _start_run(self, plan: Plan) -> None:
        """Reset the run's state and load the plan's nodes and initial state into the world model."""
        self._plan = plan
        self._failures = []
        if hasattr(self.port, "positions") and plan.positions:
            self.port.positions.update(plan.positions)
        if hasattr(self.port, "new_run"):
            self.port.new_run()     # a second run on one port does not back off to the first's poses
        if self.journal is not None:
            self._run = self.journal.start_run(plan.name, seed=self.seed, path=plan.path)
        self.world.reset()
        self._restarts = {}
        self._after_restart = set()
        self._completed_by_recovery = set()
        self._recovered = set()
        self.stages.reset()
        self._n_episodes = 0
        self.questions.new_run()
        self.world.load_plan(plan, self.kb)
        self.monitor.read_sensors()

    def _run_node(self, node: PlanNode, depth: int, *, recovery: bool = False) -> str:
        """Run one node to success (returns its final state) or raise :class:`Escalated`."""
        op = strips_operator(self.kb, node.operator)
        self._set_state(node, "running")
        self._rec("node-dispatched", node, operator=node.operator, operands=node.operands,
                  level=depth, in_recovery=recovery)
        self._say("dispatch", f"{'  ' * depth}{node.id} ({node.operator})", node=node.id)
        tries = _Tries(node.max_retries if node.max_retries is not None else self.max_retries)
        while True:
            symptom, failure = self._try_node(node, op, depth, tries, recovery)
            if symptom is None and failure is None:
                state = "recovered" if tries.attempt or node.id in self._completed_by_recovery \
                    or node.id in self._recovered else "succeeded"
                self._set_state(node, state)
                self._say("done", f"{'  ' * depth}{node.id} {state}", node=node.id)
                return state
            self.world.set_state(node.id, "failed")
            with failure_window(self.journal):   # its records commit when the recovery is chosen
                if failure is None:
                    failure = self._diagnose(node, symptom, depth)
                else:
                    failure = self._climb(node, failure, depth)
                    # A strategy whose sub-plan already failed below is not tried again from here
                    # (a regrasp that could not grasp the part would start by carrying nothing).
                    tries.tried.extend(s for s in failure.failed_strategies if s not in tries.tried)
                self._handle_failure(node, failure, depth, tries, recovery)

    def _try_node(self, node: PlanNode, op: Any, depth: int, tries: _Tries,
                  recovery: bool) -> tuple[Symptom | None, Failure | None]:
        """One try of ``node``: check before, execute (or run its stages), confirm after.
        Returns what went wrong here (a symptom) or below (a child's failure), or neither."""
        failure: Failure | None = None
        # A composite resumed after a recovery is past its preconditions; a recovery
        # step is a reflexive action from a failure state the STRIPS model does not
        # describe, so only its intended effects are confirmed.
        fresh_start = node.id in self._after_restart
        self._after_restart.discard(node.id)
        if node.id in self.stages.prechecked:
            # its concurrent stage already checked it (and armed what the harness arms) at dispatch
            symptom = self.stages.prechecked.pop(node.id)
        else:
            if self.before_node is not None:
                # Before the discrete check: what the harness arms (a wrong tool put on the
                # wrist) is part of the world the preconditions are checked against.
                self.before_node(node, tries.attempt)
            symptom = self.monitor.check(node, op, "before") if not (tries.resume or recovery or fresh_start) \
                else None
        if symptom is None:
            if node.is_primitive:
                symptom = self._execute(node, op, tries.attempt, recovery or fresh_start)
            else:
                try:
                    tries.resume = self._run_stages(node, depth, tries.resume, recovery)
                except Escalated as esc:
                    failure = esc.failure
                    tries.resume = esc.failure.stage
        if symptom is None and failure is None:
            symptom = self.monitor.confirm_effects(node, op, self._last_execution)
        return symptom, failure

    def _handle_failure(self, node: PlanNode, failure: Failure, depth: int, tries: _Tries,
                        recovery: bool) -> None:
        """After a diagnosed failure of ``node``: retry it (an unconfirmed deviation), recover it
        and retry, or raise :class:`Escalated`/:class:`Restart` to the parent."""
        if recovery:
            # Inside a recovery sub-plan there is no second recovery: the sub-plan fails.
            self._escalate(node, failure)
        if not failure.diagnosis.confirmed and tries.unconfirmed < self.max_unconfirmed:
            tries.unconfirmed += 1
            tries.attempt += 1
            self._say("retry", f"{'  ' * depth}{node.id}: deviation not confirmed, retrying", node=node.id)
            failure.report.outcome = "not-confirmed"
            self.world.clear_episode([failure.clips_episode], node.id)
            return
        if tries.attempt >= tries.max_retries:
            self._say("escalate", f"{'  ' * depth}{node.id}: {tries.attempt} recovery attempt(s) used up",
                      node=node.id)
            self._escalate(node, failure)
        ok = self._recover(node, failure, tries.tried, tries.attempt + 1, depth)
        self.world.clear_episode([failure.clips_episode], node.id)
        if not ok:
            last = failure.report.recoveries[-1] if failure.report.recoveries else {}
            if last.get("outcome") == "sub-plan failed" and last.get("strategy"):
                failure.failed_strategies.append(last["strategy"])
            self._escalate(node, failure)
        tries.attempt += 1
        self._restart_after_recovery(node, failure, depth, tries)
        self._set_state(node, "running", attempt=tries.attempt)

    def _escalate(self, node: PlanNode, failure: Failure) -> None:
        failure.report.outcome = "escalated"
        self._set_state(node, "escalated", episode=failure.report.episode)
        raise Escalated(failure)

    def _restart_after_recovery(self, node: PlanNode, failure: Failure, depth: int, tries: _Tries) -> None:
        """Where a recovered node goes on from: its failed stage, its first stage when the sub-plan
        took the robot away, or (a part picked anew) the operation above it starts over."""
        strategy = tries.tried[-1]
        if not node.is_primitive and not self.monitor.resumable(node, tries.resume):
            # The sub-plan took the robot away from where the failed stage starts (a tool
            # exchange goes to the magazine): the operation starts over from its first
            # stage, its preconditions checked again; its first motion starts from here.
            first = next((n for n in node.stages()[0][0].walk() if n.is_primitive), None)
            if first is not None:
                self._after_restart.add(first.id)
            self._say("restart", f"{'  ' * depth}{node.id}: starting over after {strategy}", node=node.id)
            self._rec("restart", node, strategy=strategy, from_node=failure.report.escalated_from)
            tries.resume = 0
        if node.parent is not None and self.recoverer.regrasps(strategy) and node.is_primitive \
                and self._restarts.get(node.parent.id, 0) < self.max_retries:
            self._restarts[node.parent.id] = self._restarts.get(node.parent.id, 0) + 1
            # The part was picked anew: this node's start state is gone, the operation
            # above it starts over (e.g. place: transfer again, then approach-ungrasp).
            self._set_state(node, "recovered", strategy=strategy)
            self._recovered.add(node.id)
            done = self.recoverer.redoes(strategy, [a.operator for a in node.ancestors()])
            complete = next((a.id for a in node.ancestors() if a.operator == done), None) if done else None
            raise Restart(node, strategy, complete)

    # ------------------------------------------------------------------ stages
    def _run_stages(self, node: PlanNode, depth: int, start: int, recovery: bool) -> int:
        """Run ``node``'s stages from ``start`` (:meth:`_run_stage`); returns the number of stages."""
        stages = node.stages()
        i = start
        while i < len(stages):
            try:
                self._run_stage(node, stages[i], i, depth, recovery)
            except Restart as rs:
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

    def _run_stage(self, node: PlanNode, stage: list[PlanNode], i: int, depth: int, recovery: bool) -> None:
        """Execute stage ``i`` of ``node``: one child, or a concurrent group run at the same time
        (:mod:`.concurrency`). A failure leaves with the stage's index, where the parent resumes."""
        try:
            if len(stage) > 1:
                run_concurrent_stage(self, node, stage, depth, recovery)
            else:
                self._run_node(stage[0], depth + 1, recovery=recovery)
        except Escalated as esc:
            esc.failure.stage = i
            raise

    # ------------------------------------------------------------------ execution of primitives
    def _execute(self, node: PlanNode, op: Any, attempt: int, recovery: bool = False) -> Symptom | None:
        """Execute primitive ``node`` through the port; a Symptom when the move deviated or faulted."""
        # A recovery step starts from a failure state (in contact, part displaced), not from
        # the nominal start its band was learned from: it is guarded by the monitor's
        # collision guard and by discrete monitoring only.
        band = self.bands.get(op.profile) if op.profile and not recovery else None
        # A retract starts pressed against whatever stopped the move: releasing that force
        # is what it is for, so the collision guard (a force change from the start) is off.
        guard = not (recovery and node.operator == "depart")
        # a node started with its concurrent stage is waited for; any other is executed
        ex: Execution = self.stages.join(self.port, node) \
            or self.port.execute(node, op, band, guard=guard, retry=attempt > 0)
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
                self._rec("trace", node, trace=trace_record(node.operator, ex, band), samples=ex.samples)
            return None
        direction = motion_direction(self.port, node)
        guarded = ex.kind == "deviation" and band is not None and guard
        hold = self.monitor.hold(ex, direction) if guarded else None   # read once: the probe's and the diagnosis's
        probe = self.monitor.probe(node, ex, direction, hold) if guarded else None
        sensors = self.monitor.read_sensors()
        kind = "fault" if ex.kind == "fault" else "deviation"
        self.monitor.say_stopped(node, ex)
        # How far outside the band, in the band's standard deviations, from the breach
        # through the hold after the stop.
        noise = breach_excess(band, ex.trace, ex.breach) if kind == "deviation" else None
        return Symptom(kind=kind, node=node, operation=node.operator, breach=ex.breach, fault=ex.fault,
                       message=ex.message, trace=ex.trace, window=ex.window, sensors=sensors, excess_sigma=noise,
                       direction=direction, probe=probe, hold=hold)

    # ------------------------------------------------------------------ diagnosis
    def _diagnose(self, node: PlanNode, symptom: Symptom, depth: int) -> Failure:
        self._n_episodes += 1
        episode = f"e{self._n_episodes}"
        clips_ep = symptom.clips_episode or f"{node.id}-{episode}"
        op = self.kb.operators.get(node.operator)
        band = self.bands.get(op.profile) if op is not None and op.profile else None
        ex = self._last_execution if symptom.kind in ("deviation", "fault") else None
        detection = symptom.detection()
        trace = trace_record(node.operator, ex, band) if ex is not None and (
            ex.trace is not None or ex.window is not None) else None
        dev = dict(symptom.breach, operation=node.operator) if symptom.breach else None
        ev = self._rec("failure", node, episode, trace=trace, deviation=dev, symptom=symptom.kind,
                       detection=detection, clips_episode=clips_ep)
        d = self.diagnoser.diagnose(clips_ep, symptom)
        d.episode = episode
        report = FailureReport(episode=episode, node=node.id, operation=node.operator, kind=symptom.kind,
                               event=ev, detection=detection, diagnosis=d.to_dict())
        self._failures.append(report)
        failure = Failure(symptom, d, report, clips_ep)
        self.stages.branch_failed(self, node, depth)   # the branches beside it: finish or pause
        if d.needs_operator:
            decision_made(self.journal)   # what is known so far, before waiting for the operator
            self.questions.ask(node, failure, reason=d.reason)
        report.diagnosis = d.to_dict()
        removed = self.world.follow_gripper(symptom.sensors)
        if removed:
            self._rec("world-update", None, removed=[list(l) for l in removed],
                      reason=f"gripper-state={symptom.sensors.get('gripper-state')}")
        self._rec("diagnosis", node, episode, firings=d.firings, diagnosis=d.journal_record())
        cause = d.causes[0]["nodes"][0] if d.causes and d.causes[0].get("nodes") else None
        self._say("diagnosis", f"{'  ' * depth}{node.id}: " + " < ".join(d.levels)
                  + (f", caused by {cause}" if cause else "") + f" [{d.source}]", node=node.id)
        return failure

    # ------------------------------------------------------------------ recovery and escalation
    def _climb(self, node: PlanNode, child: Failure, depth: int) -> Failure:
        """A child's failure reaches this node with its context (the diagnosis is kept)."""
        from_node = child.report.node
        failure = climb(self.kb, self.engine, node, child)
        self._rec("escalated", node, failure.report.episode, from_node=from_node, failure=failure.diagnosis.failure)
        self._say("escalate", f"{'  ' * depth}{from_node} -> {node.id}: {failure.diagnosis.summary}", node=node.id)
        return failure

    def _recover(self, node: PlanNode, failure: Failure, tried: list[str], attempt: int, depth: int) -> bool:
        """Choose a recovery strategy and run it as a supervised sub-plan; whether it succeeded."""
        choice = self.recoverer.choose(node, failure, tried)
        entry = choice.entry(node.id, attempt, tried)
        if choice.chosen is None:
            entry["outcome"] = "none"
            failure.report.recoveries.append(entry)
            self._rec("recovery-chosen", node, failure.report.episode, firings=choice.firings,
                      recovery=dict(entry))
            self._say("recovery", f"{'  ' * depth}{node.id}: no recovery at this level", node=node.id)
            decision_made(self.journal)
            return False
        strategy = choice.chosen.strategy
        tried.append(strategy)
        self._say("recovery", f"{'  ' * depth}{node.id}: {strategy} ({choice.chosen.reason})", node=node.id)
        decision_made(self.journal)   # the failure's events, committed before the recovery acts
        steps = self.recoverer.subplan(strategy, node, self._plan, attempt)
        ok = self._run_subplan(node, steps, depth, entry)
        if ok and strategy in STRATEGY_ASKS_OPERATOR:
            what = "please clear the cell and confirm" if strategy != "ask-operator" or not choice.chosen.reason \
                else f"{choice.chosen.reason}, please, and confirm"
            ans = self.questions.ask(node, failure, reason=f"{strategy}: {what}", kind="clear")
            ok = not ans.declined
            entry["operator_confirmed"] = ok
        entry["steps"] = [s.id for s in steps]
        entry["outcome"] = "sub-plan done" if ok else "sub-plan failed"
        failure.report.recoveries.append(entry)
        self._rec("recovery-chosen", node, failure.report.episode, firings=choice.firings, recovery=dict(entry))
        if ok:
            failure.report.outcome = "recovered"
        return ok

    def _run_subplan(self, node: PlanNode, steps: list[PlanNode], depth: int, entry: dict) -> bool:
        """Run a recovery sub-plan's steps under supervision; a failed step is noted in ``entry``."""
        for step in steps:
            op_s = self.kb.operators.get(step.operator)
            self.world.add_node(step.id, step.operator, node.id, getattr(op_s, "level", 1) or 1)
            try:
                self._run_node(step, depth + 1, recovery=True)
            except Escalated as esc:
                entry["failed_step"] = step.id
                entry["step_failure"] = esc.failure.report.episode
                return False
        return True

    def _escalate_to_human_operator(self, failure: Failure) -> dict:
        """From the top of the plan: a replan/reschedule request to the human operator."""
        root = self._plan.root
        ans = self.questions.ask(root, failure, kind="escalation",
                                       reason="no level of the plan could recover: replan or reschedule")
        request = replan_request(failure, ans.to_dict())
        self._rec("replan-request", root, failure.report.episode, **request)
        request["episode"] = failure.report.episode
        self._say("escalate", f"top of the plan reached: replan/reschedule requested for "
                  f"{failure.diagnosis.summary}", node=root.id)
        return request
