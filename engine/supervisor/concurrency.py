"""A concurrent stage of a plan: its nodes dispatched at the same time, sharing the cell's time.

The nodes of a ``concurrent:`` group use different resources. The dispatcher
(:class:`~engine.supervisor.dispatcher.Supervisor`) runs such a stage through
:func:`run_concurrent_stage`:

1. every node is checked before (discrete monitoring) and every node whose
   device runs beside the robot (a feed) is **started** on its controller
   (``port.start``) at the same sample;
2. the other nodes (the robot's motion) run under supervision as usual,
   while the cell's one stepping loop advances the started devices with the
   robot: simulated time runs once for all of them;
3. the started nodes are then **joined** (``port.join``) and confirmed, each
   in its own context: a failure there is diagnosed with its own node and
   episode.

When a branch fails while others still run, the KB's rules
(``kb/rules/50-concurrency.clp``) decide per running branch ``finish`` (it
runs to its end and is not run again) or ``pause`` (stopped where it is; it
runs again when the stage resumes after the recovery).

The journal gets ``stage-dispatched`` (the nodes and the sample they started
at), ``branch-paused``/``branch-finished`` and ``stage-finished`` (the stage's
simulated duration beside each branch's), in samples and simulated seconds.
"""
from __future__ import annotations

from typing import Any

from engine.plans import PlanNode
from engine.supervisor.cellport import MOTIONS
from engine.supervisor.recovery import Escalated, Restart, strips_operator

__all__ = ["run_concurrent_stage", "branch_decisions", "StageState", "SAMPLE_S"]

#: Simulated seconds per sample of the cell's stepping loop (4 physics steps of 1/240 s).
SAMPLE_S = 4.0 / 240.0


class StageState:
    """What the dispatcher keeps of the concurrent stages in progress: the nodes started on
    their devices, the before-check each had at dispatch, the answers of those joined, and
    the nodes of the current stage already done (not run again when it resumes)."""

    def __init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        self.started: dict[str, dict] = {}
        self.prechecked: dict[str, Any] = {}
        self.joined: dict[str, dict] = {}
        self.done: set[str] = set()

    def join(self, port: Any, node: PlanNode) -> Any:
        """The :class:`Execution` of ``node`` when its stage started it (waited for now), else None."""
        handle = self.started.pop(node.id, None)
        if handle is None:
            return None
        ex = port.join(node, handle)
        self.joined[node.id] = ex.data.get("answer") or {}
        return ex


def run_concurrent_stage(sup: Any, parent: PlanNode, stage: list[PlanNode], depth: int,
                         recovery: bool) -> None:
    """Run the concurrent ``stage`` of ``parent`` (see the module doc); raises as the
    failed branch's node does (:class:`Escalated`, :class:`Restart`)."""
    st = sup.stages
    todo = [n for n in stage if n.id not in st.done]
    sup._say("concurrent", f"{'  ' * (depth + 1)}dispatching together: " + ", ".join(n.id for n in todo),
             nodes=[n.id for n in todo])
    for n in todo:
        sup.world.set_state(n.id, "running")
    started = _start_devices(sup, todo, recovery)
    first = min(started.values(), key=lambda h: h["answer"].get("started_at", 0))["answer"] if started else {}
    at, at_t = first.get("started_at"), first.get("started_t")
    if started:
        # every node of the stage starts now: the devices started, the others run next, with no
        # simulated time between (the cell's stepping loop moves only when a motion or a wait asks)
        sup._rec("stage-dispatched", parent, nodes=[n.id for n in todo], started=sorted(started),
                 sample=at, sim_t=at_t)
        for n in todo:
            sup._rec("branch-started", n, stage=parent.id, sample=at, sim_t=at_t,
                     how="beside the robot" if n.id in started else "supervised motion")
    foreground = [n for n in todo if n.id not in started]
    try:
        for child in foreground:
            sup._run_node(child, depth + 1, recovery=recovery)
            st.done.add(child.id)
    except (Escalated, Restart) as exc:
        failed = exc.failure.report.node if isinstance(exc, Escalated) else exc.node.id
        _settle_branches(sup, parent, [n for n in todo if n.id in started], failed, depth)
        raise
    answers = {}
    for child in todo:
        if child.id in started:
            sup._run_node(child, depth + 1, recovery=recovery)
            st.done.add(child.id)
            answers[child.id] = st.joined.get(child.id) or {}
    for n in stage:
        st.done.discard(n.id)
    _stage_finished(sup, parent, todo, foreground, at, answers, depth)


def _stage_finished(sup: Any, parent: PlanNode, todo: list[PlanNode], foreground: list[PlanNode],
                    at: int | None, answers: dict[str, dict], depth: int) -> None:
    """Journal the stage's simulated duration beside each branch's (from the cell's answers)."""
    timed = {k: a for k, a in answers.items() if "finished_at" in a}
    if at is None or not timed:
        return
    # each device branch: from its start to its end; the supervised motions: until the first
    # wait for a device was asked (the motions were done by then)
    branches = {k: _secs(a["finished_at"] - at) for k, a in timed.items()}
    asked = min(a.get("asked_at", a["finished_at"]) for a in timed.values())
    if foreground:
        branches[",".join(n.id for n in foreground)] = _secs(asked - at)
    end = max(max(a["finished_at"] for a in timed.values()), asked)
    end_t = max(a.get("finished_t", 0.0) for a in timed.values())
    sup._rec("stage-finished", parent, nodes=[n.id for n in todo], sample=end, sim_t=end_t,
             started_sample=at, sim_duration_s=_secs(end - at), branch_sim_s=branches,
             sum_sim_s=round(sum(branches.values()), 4))
    sup._say("concurrent", f"{'  ' * (depth + 1)}stage took {_secs(end - at):.2f} s simulated "
             f"(branches: {', '.join(f'{k} {v:.2f} s' for k, v in branches.items())})",
             nodes=[n.id for n in todo])


def _secs(sample: int | None) -> float | None:
    return None if sample is None else round(sample * SAMPLE_S, 4)


def _start_devices(sup: Any, nodes: list[PlanNode], recovery: bool) -> dict[str, dict]:
    """Check each node before and start those whose device runs beside the robot, all at one sample."""
    st, start = sup.stages, getattr(sup.port, "start", None)
    out: dict[str, dict] = {}
    if start is None or recovery or len(nodes) < 2:
        return out
    for n in nodes:
        how = MOTIONS.get(n.operator)
        if not n.is_primitive or how is None or how[0] != "feed":
            continue
        op = strips_operator(sup.kb, n.operator)
        if sup.before_node is not None:
            sup.before_node(n, 0)
        symptom = sup.monitor.check(n, op, "before")
        st.prechecked[n.id] = symptom
        if symptom is None:
            handle = start(n, op)
            if handle is not None:
                out[n.id] = handle
                st.started[n.id] = handle
    return out


def branch_decisions(kb: Any, engine: Any, failed: PlanNode | str, running: list[PlanNode]) -> dict[str, tuple]:
    """The KB's decision (``finish``/``pause``, reason) for each branch still ``running``
    beside the ``failed`` one (``kb/rules/50-concurrency.clp``); pause where no rule decides."""
    failed_id = failed if isinstance(failed, str) else failed.id
    facts = []
    for n in running:
        how = MOTIONS.get(n.operator, ("none",))
        facts.append(engine.assert_fact("concurrent-branch", node=n.id, operator=n.operator, kind=how[0],
                                        **{"failed-node": failed_id, "failed-operator": "none"}))
    engine.run()
    out = {}
    for f in engine.facts("branch-decision"):
        out[str(f["node"])] = (str(f["decision"]), str(f["reason"]))
    engine.retract([f["__index"] for f in engine.facts("branch-decision")] + facts)
    return {n.id: out.get(n.id, ("pause", "no rule decided")) for n in running}


def _settle_branches(sup: Any, parent: PlanNode, running: list[PlanNode], failed: str, depth: int) -> None:
    """A branch failed: finish or pause each started branch, as the KB's rules decide."""
    st = sup.stages
    running = [n for n in running if n.id in st.started]
    if not running:
        return
    for n in running:
        choice, reason = branch_decisions(sup.kb, sup.engine, failed, [n])[n.id]
        sup._say("concurrent", f"{'  ' * (depth + 1)}{n.id}: {choice} ({reason}), {failed} failed", node=n.id)
        if choice == "finish":
            try:
                sup._run_node(n, depth + 1)
                st.done.add(n.id)
                ans = st.joined.get(n.id) or {}
                sup._rec("branch-finished", n, failed_node=failed, reason=reason,
                         sample=ans.get("finished_at"), sim_t=ans.get("finished_t"))
            except (Escalated, Restart):
                # its own failure was diagnosed in its own context; the first failure goes up
                sup._rec("branch-finished", n, failed_node=failed, reason=reason, outcome="failed")
        else:
            handle = st.started.pop(n.id)
            st.prechecked.pop(n.id, None)
            ans = sup.port.pause(n, handle)
            sup.world.set_state(n.id, "pending")
            sup._rec("branch-paused", n, failed_node=failed, reason=reason,
                     sample=ans.get("finished_at"), sim_t=ans.get("finished_t"))
