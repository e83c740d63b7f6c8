"""The simulated cell as a training and demonstration bench for the supervisor.

This is the part of a run that plays the human trainer of §IV-D: it builds
the simulated cell, binds its servers to the cell model's frames, resets the
scene for a new run, and *provokes* errors (an object placed in the arm's
path, a part slipping ...) or injects system faults just before a chosen plan
node runs. The :class:`~engine.supervisor.dispatcher.Supervisor` never sees any
of this: it only reads and writes frames. Only this module (and the CLI that
uses it) touches ``cell.sim``.

The cell's episode generator (``cell.sim.episodes.run_episode``) arms a
provocation from the planned increments of a training move; a supervised move
is planned by the operational server when the supervisor commands it, so the
harness plans the same increments (``OperationalServer.plan``) from the pose
the node will move to, and arms the object the same way.

**Ground truth.** Every node run (each try of a node, recovery steps included)
is labelled with what really happened there, by the labeller and vocabulary
of the training episodes (:func:`cell.sim.labels.label_episode`): failure or
not, failure type, affected body and region, the object's motion, size,
hardness and weight, the part's status, and every provoked exception and
injected system fault with its onset sample. The labels are kept here, out of
the supervisor's reach, and written to the journal's ``truth`` table only
when the run is over (:meth:`SimHarness.supervise`), each linked to the
failure event the supervisor reported for it, or to none (a missed failure).
"""
from __future__ import annotations

import logging
import zlib
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from engine.plans import Plan, PlanNode
from engine.supervisor.cellport import MOTIONS
from engine.supervisor.frameport import FramePort
from engine.supervisor.truth import link_failures
from kb.errors import InputError

__all__ = ["SimHarness", "parse_targets", "HarnessError", "SUPERVISED_PROVOCATIONS", "TRUE_CAUSE"]

log = logging.getLogger(__name__)


class HarnessError(InputError):
    """A ``--provoke``/``--fault`` argument names an unknown kind or node (RN1xx)."""


#: Provocations the harness can arm for a node of a supervised run (``SimCell.arm_for_move``);
#: the others (defective-part) exist for training episodes only.
SUPERVISED_PROVOCATIONS = ("object", "object-still", "object-moving", "slippage", "missing-part",
                           "feeder-empty", "misplaced-part", "wrong-tool")
#: Provocations that put an object in the arm's path: they need a motion node.
OBJECT_PROVOCATIONS = ("object", "object-still", "object-moving")


def parse_targets(values: list[str] | None, plan: Plan, kinds: tuple[str, ...], *, option: str,
                  node_required: bool, provocations: bool | None = None) -> list[tuple[str, str | None]]:
    """``KIND@NODE`` strings → ``[(kind, node)]``; checked against the plan and the known kinds.

    ``provocations`` (default: ``option == "--provoke"``): also check what the harness
    can arm there (RN104 an object for a node that is not a motion, RN105 a kind for
    training only), so that the run does not stop at that node after the cell started.

    >>> from engine.plans import parse_plan
    >>> plan = parse_plan("plan: p\\nroot: {id: top, operator: transfer}\\n")
    >>> parse_targets(["object-still@top"], plan, ("object-still",), option="--provoke", node_required=True)
    [('object-still', 'top')]
    """
    out = []
    ids = [n.id for n in plan.walk()]
    for v in values or []:
        kind, sep, node = v.partition("@")
        if kind not in kinds:
            raise HarnessError(f"{option} {v}: unknown kind {kind!r} (known: {', '.join(kinds)})",
                               path=option, code="RN101")
        if not sep:
            if node_required:
                raise HarnessError(f"{option} {v}: write KIND@NODE (nodes: {', '.join(ids)})",
                                   path=option, code="RN102")
            out.append((kind, None))
            continue
        if node not in ids:
            raise HarnessError(f"{option} {v}: plan {plan.name!r} has no node {node!r} (nodes: {', '.join(ids)})",
                               path=option, code="RN103")
        if provocations if provocations is not None else option == "--provoke":
            if kind not in SUPERVISED_PROVOCATIONS:
                raise HarnessError(f"{option} {v}: {kind} is provoked in training episodes only (in a run: "
                                   f"{', '.join(SUPERVISED_PROVOCATIONS)})", path=option, code="RN105")
            target = next(n for n in plan.walk() if n.id == node)
            how = MOTIONS.get(target.operator)
            if kind in OBJECT_PROVOCATIONS and (target.children or how is None or how[0] != "move"):
                motions = [n.id for n in plan.walk() if not n.children and MOTIONS.get(n.operator, ("",))[0] == "move"]
                raise HarnessError(f"{option} {v}: {node} ({target.operator}) is not a motion; an object is put "
                                   f"in the path of one (motions: {', '.join(motions)})", path=option, code="RN104")
        out.append((kind, node))
    return out


#: The taxonomy node that is the real root cause of each provoked kind and fault kind
#: (an object's by its motion); the causal explanation's root is scored against it.
TRUE_CAUSE = {
    "object-still": "unexpected-stopped-object", "object-moving": "unexpected-moving-object",
    "slippage": "gripper-weak-grip", "missing-part": "part-missing", "feeder-empty": "feeder-empty",
    "misplaced-part": "misplaced-part", "wrong-tool": "wrong-tool-attached", "defective-part": "defective-part",
    "controller-not-answering": "controller-not-answering", "controller-late": "controller-late",
    "connection-lost": "connection-lost", "ft-dropout": "ft-dropout", "ft-frozen": "ft-frozen",
    "ft-saturated": "ft-saturated", "ft-nan": "ft-nan", "sensor-stuck": "discrete-sensor-stuck",
    "gripper-not-closing": "gripper-does-not-close",
}


@dataclass
class _Try:
    """One run of one node, as the simulation saw it (labelled when it ends)."""

    seq: int
    node: PlanNode
    attempt: int
    in_recovery: bool
    first_event: int
    opened: dict                # what cell.sim.node_truth.open_node_run noted at its start
    target: list | None = None
    provoked: list = field(default_factory=list)    # (Provocation, armed dict)
    faults: list = field(default_factory=list)      # injected at this try: {"kind", "onset", "params"}


@dataclass
class _Armed:
    kind: str
    node: str
    done: bool = False
    params: dict = field(default_factory=dict)


class SimHarness:
    """A :class:`cell.sim.SimCell` with its frames, reset for plan runs, with provocations.

    ``request_timeout`` is the frames' per-request timeout (a controller that
    does not answer costs this much per request).
    """

    def __init__(self, seed: int = 0, *, request_timeout: float = 1.0, gui: bool = False, remote=None) -> None:
        from cell.model import load_cell_model

        self.seed = seed
        self.frames = load_cell_model(request_timeout=request_timeout)
        if remote is None:
            from cell.sim import SimCell

            self.sim = SimCell(seed=seed, gui=gui)
            self.sim.bind(self.frames)
        else:
            # a simulated cell served over OPC UA (engine.supervisor.remote): its frames are
            # bound to the link, the harness's scene work goes through its control object
            self.sim = remote.sim(seed)
            remote.bind(self.frames)
        # The ground truth is labelled from the simulation's own state (contacts, faults,
        # the part), where the simulation is: here, or for a served simulated cell in the
        # server, through its control object (a real cell has none: no truth).
        self._served = remote is not None
        self.labels_truth = remote is None or remote.simulated
        self.port: FramePort | None = None
        self.provocations: list[_Armed] = []
        self.faults: list[_Armed] = []
        self.log: list[dict] = []
        self._active: str | None = None
        self._emptied: list[str] = []   # feeders a provocation emptied that only the operator refills
        self.truth: list[dict] = []     # the labelled node runs of the current run
        self._try: _Try | None = None
        self._pending_faults: list[dict] = []
        self._journal: Any = None
        self._plan_ids: set[str] = set()

    def close(self) -> None:
        self.sim.close()

    def __enter__(self) -> "SimHarness":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- kinds
    @staticmethod
    def provoke_kinds() -> tuple[str, ...]:
        from cell.sim.faults import PROVOKE_KINDS

        return tuple(PROVOKE_KINDS)

    @staticmethod
    def fault_kinds() -> tuple[str, ...]:
        from cell.sim import FAULT_KINDS

        return tuple(FAULT_KINDS)

    # -- runs
    def new_port(self, plan: Plan) -> FramePort:
        self.port = FramePort(self.frames, positions=plan.positions)
        return self.port

    def reset(self, plan: Plan | None = None, *, seed=None) -> None:
        """A fresh scene for a plan run: faults cleared, robot home, a part in feeder 1.
        With ``seed`` the cell's random stream restarts from it first (see
        ``SimCell.reseed``): the run then does not depend on the runs before."""
        sim = self.sim
        if seed is not None:
            sim.reseed(seed)
        sim.clear_faults()
        sim.reset()
        sim.present_part()
        home = (plan.positions.get("home", {}).get("approach") if plan is not None else None)
        if home:
            sim.teleport(*home)
            sim.step(8)
        self._active = None
        self._emptied = []
        self.truth = []
        self._try = None
        self._pending_faults = []
        self._plan_ids = {n.id for n in plan.walk()} if plan is not None else set()
        self.provocations = [_Armed(a.kind, a.node, params=a.params) for a in self.provocations]
        self.faults = [_Armed(a.kind, a.node, params=a.params) for a in self.faults]
        for f in self.faults:
            if f.node is None and plan is not None and f.kind in self.FAULT_DEFAULT_OPERATOR:
                f.node = next((n.id for n in plan.walk() if n.operator == self.FAULT_DEFAULT_OPERATOR[f.kind]),
                              None)
            if f.node is None:
                self._inject(f)

    def arm(self, provocations: list[tuple] = (), faults: list[tuple[str, str | None]] = ()) -> None:
        """What to provoke at which node: ``(kind, node)`` or ``(kind, node, params)``
        (params as for ``cell.sim.faults.Provocation``); faults ``(kind, node or None)``."""
        self.provocations = [_Armed(p[0], p[1], params=dict(p[2]) if len(p) > 2 else {}) for p in provocations]
        self.faults = [_Armed(k, n or "") for k, n in faults]
        for f in self.faults:
            f.node = f.node or None  # type: ignore[assignment]

    #: Parameters a fault needs when the command line gives none.
    FAULT_DEFAULTS = {"sensor-stuck": {"sensor": "part-in-feeder", "value": False}}
    #: Where a fault given without @NODE is injected when not from the start: before the
    #: first node of this operator (a feeder sensor sticks when the feeder is next used;
    #: stuck from the start, the pick would first see a part missing).
    FAULT_DEFAULT_OPERATOR = {"sensor-stuck": "feed-part"}

    def _inject(self, f: _Armed) -> None:
        params = dict(self.FAULT_DEFAULTS.get(f.kind, {}), **f.params)
        self.sim.inject_fault(f.kind, **params)
        f.done = True
        self.log.append({"fault": f.kind, "node": f.node})
        entry = {"kind": f.kind, "onset": int(params.get("from_sample", 0)),
                 "params": {k: v for k, v in params.items() if k != "from_sample"}}
        if self._try is not None:
            self._try.faults.append(entry)
        else:
            self._pending_faults.append(entry)   # injected before the first node: its first run
        log.info("fault %s injected%s", f.kind, f" at {f.node}" if f.node else "")

    def before_node(self, node: PlanNode, attempt: int) -> None:
        """Hook for ``Supervisor(before_node=...)``: arm what was asked for this node."""
        sim = self.sim
        self._close_try()
        self._open_try(node, attempt)
        if self._active is not None:
            # A provocation lasts one operation: by the next dispatch (a retry after a
            # recovery, or the next node) a moving object has passed, a stopped one the
            # operator removed when asked to clear the cell, a slip has happened.
            self._clear_objects()
            self._active = None
        sim.sample_index = 0
        sim.contact_log = []
        for f in self.faults:
            if not f.done and f.node == node.id:
                self._inject(f)
        for a in self.provocations:
            if not a.done and a.node == node.id and attempt == 0:
                self._provoke(a, node)
                self._active = node.id
        if attempt > 0 and self._emptied:
            # A feeder emptied by a provocation is refilled by nobody but the operator (unless
            # its supply was given a refill time). A node is tried again after a recovery only
            # when that recovery succeeded, and for an empty feeder that took the operator's
            # confirmed refill: the operator's hands have put parts in it by now.
            for feeder in self._emptied:
                if sim.feeder_stock.get(feeder, 0) <= 0:
                    sim.refill(feeder)
                    sim.feeder_part[feeder] = True
                    sim.present_part(feeder=feeder)
                    self.log.append({"refill": feeder, "node": node.id, "by": "operator"})
                    log.info("the operator refilled %s before %s is retried", feeder, node.id)
            self._emptied = []
        if node.operator == "feed-part" and sim.discrete("gripper-state", sim.tool_on_wrist) != "clamping" \
                and sim.feeder_stock.get("feeder-1", 0) > 0:
            # The simulated cell has one part body: when the gripper holds nothing (the part
            # was lost), the feeder "presents the next part" by putting that body back in it.
            sim.release()
            sim.present_part()

    def _clear_objects(self) -> None:
        self.sim.clear_provocations()

    def _provoke(self, a: _Armed, node: PlanNode) -> None:
        from cell.sim.faults import Provocation

        a.done = True
        prov = Provocation.make(a.kind, **a.params)
        how = MOTIONS.get(node.operator)
        target = None
        if prov.is_object:
            if how is None or how[0] != "move" or self.port is None:
                raise HarnessError(f"--provoke {a.kind}@{node.id}: {node.operator} is not a motion",
                                   path="--provoke", code="RN104")
            target = self.port.pose_of(node.operands.get(how[1]), how[2])
        try:
            armed = self.sim.arm_for_move(prov, target, speed=node.speed or 1.0, operation=node.operator)
        except ValueError as exc:
            raise HarnessError(f"--provoke {a.kind}@{node.id}: {exc} (use it in training)",
                               path="--provoke", code="RN105") from None
        if prov.kind == "feeder-empty" and "refill_after" not in prov.params:
            self._emptied.append(armed.get("feeder", "feeder-1"))
        entry = dict(armed, node=node.id)
        if self._try is not None:
            self._try.provoked.append((prov, armed))
            self._try.target = list(target) if target is not None else None
        self.log.append(entry)
        log.info("provoked %s at %s: %s", a.kind, node.id, entry)

    # -- ground truth
    def supervise(self, supervisor: Any, plan: Plan) -> Any:
        """``supervisor.run_plan(plan)``, then the run's ground truth into its journal.

        Call :meth:`reset` (and :meth:`arm`) first, as for any run. The labels are
        written after the run has ended, so nothing the supervisor does can read them.
        Returns the supervisor's ``RunReport``.
        """
        self._journal = supervisor.journal
        try:
            report = supervisor.run_plan(plan)
        finally:
            self._close_try()
            journal, self._journal = self._journal, None
        if journal is not None and report.run:
            journal.record_truth(report.run, link_failures(self.truth, journal.events(run=report.run, kind="failure")))
        return report

    def _open_try(self, node: PlanNode, attempt: int) -> None:
        if not self.labels_truth:
            return
        sim = self.sim
        how = MOTIONS.get(node.operator)
        target = None
        if how is not None and how[0] == "move" and not node.children and self.port is not None:
            try:
                target = self.port.pose_of(node.operands.get(how[1]), how[2])
            except Exception:   # a pose the port cannot give: the try is labelled without a direction
                target = None
        first = self._journal.last_event_id() if self._journal is not None else 0
        from cell.sim.node_truth import open_node_run

        opened = sim.open_node_run() if self._served else open_node_run(sim)
        self._try = _Try(len(self.truth), node, attempt, bool(self._plan_ids) and node.id not in self._plan_ids,
                         first, opened, target)
        if self._pending_faults:
            self._try.faults.extend(self._pending_faults)
            self._pending_faults = []

    def _close_try(self) -> None:
        """Label the node run that just ended from what happened in the simulation."""
        t, self._try = self._try, None
        if t is None:
            return
        from cell.sim.node_truth import label_node_run

        node = t.node
        how = MOTIONS.get(node.operator)
        motion = how is not None and how[0] == "move" and not node.children
        prov = t.provoked[0][0] if t.provoked else None
        kw = {"operation": node.operator, "motion": motion, "target": t.target, "provoked": t.provoked}
        done = self.sim.label_node_run(t.opened, **kw) if self._served else label_node_run(self.sim, t.opened, **kw)
        truth = done["truth"]
        attrs = dict(truth["attributes"])
        provoked = [{"kind": p_.kind, **({"motion": p_.motion} if p_.is_object else {}),
                     "onset": onset, "params": a_.get("params", {})}
                    for (p_, a_), onset in zip(t.provoked, done["onsets"])]
        faults = [dict(f) for f in t.faults]
        if faults:
            attrs["behavior"] = "failure"
            attrs.setdefault("exception", faults[0]["kind"])
        failure = attrs.get("behavior") == "failure"
        cause = None
        if faults:
            cause = TRUE_CAUSE.get(faults[0]["kind"])
        elif prov is not None and failure:
            cause = TRUE_CAUSE.get(f"object-{prov.motion}" if prov.is_object else prov.kind)
        self.truth.append({
            "seq": t.seq, "node": node.id, "operation": node.operator, "attempt": t.attempt,
            "in_recovery": t.in_recovery, "failure": failure, "label": truth["label"],
            "failure_type": attrs.get("failure_type"), "cause": cause,
            "first_event": t.first_event,
            "last_event": self._journal.last_event_id() if self._journal is not None else 0,
            "motion": motion, "attributes": attrs, "onset": truth["onset"], "provoked": provoked,
            "faults": faults, "faults_active": done["faults_active"],
            "paper_label": truth.get("paper_label"), "contacts": truth.get("contacts", [])[:8],
            "sim_t0": round(t.opened["t0"], 4), "sim_t1": round(done["sim_t1"], 4)})

    # -- training helpers
    def nominal_traces(self, plan: Plan, supervisor_factory, runs: int,
                       progress: Callable[[], None] | None = None) -> dict[str, list[np.ndarray]]:
        """Run the plan ``runs`` times without bands; each monitored primitive's trace, by profile.

        ``progress`` is called after each run (a progress bar's step).
        """
        out: dict[str, list[np.ndarray]] = {}
        for _ in range(runs):
            self.reset(plan)
            sup = supervisor_factory()
            report = sup.run_plan(plan)
            if progress is not None:
                progress()
            if report.status != "succeeded":
                log.warning("nominal training run %s: %s", report.run, report.status)
                continue
            for op, trace in sup.traces:
                out.setdefault(op, []).append(trace)
        return out

    def episodes(self, operation: str, n: int, *, nominal_share: float = 0.25, kinds=None,
                 progress: Callable[[], None] | None = None) -> list[Any]:
        """``n`` labelled training episodes of ``operation`` with provoked errors drawn at random;
        ``progress`` is called after each (a progress bar's step)."""
        from cell.sim.faults import draw_provocation
        from cell.sim.episodes import Episode, run_episode

        rng = np.random.default_rng([self.seed, zlib.crc32(operation.encode())])
        out = []
        for _ in range(n):
            prov = draw_provocation(rng, operation, kinds=kinds, nominal_share=nominal_share)
            # a served simulated cell runs it itself, through its control object
            out.append(Episode(**self.sim.run_episode(operation, prov)) if self._served
                       else run_episode(self.sim, operation, prov))
            if progress is not None:
                progress()
        return out
