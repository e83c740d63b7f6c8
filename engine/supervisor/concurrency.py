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
        self.supervised: set[str] = set()      # the nodes of the stage running under supervision now
        self.decided: dict[str, tuple] = {}    # started node -> (decision, reason, failed node)

    def branch_failed(self, sup: Any, node: PlanNode, depth: int) -> None:
        """``node`` (a supervised branch of the running stage, or a node below one) failed:
        the KB's rules decide for each started branch beside it; a paused one stops now."""
        if not self.started or not ({node.id} | {a.id for a in node.ancestors()}) & self.supervised:
            return
        for b in sorted(self.started):
            if b in self.decided:
                continue
            branch = next(n for n in sup._plan.walk() if n.id == b)
            choice, reason = branch_decisions(sup.kb, sup.engine, node, [branch])[b]
            self.decided[b] = (choice, reason, node.id)
            sup._say("concurrent", f"{'  ' * depth}{b}: {choice} ({reason}), {node.id} failed", node=b)
            if choice == "pause":
                _pause(sup, branch, node.id, reason)
            else:
                sup._rec("branch-decision", branch, decision=choice, failed_node=node.id, reason=reason)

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
    if len(todo) > 1:       # (a branch finished beside a failure is not run again)
        sup._say("concurrent", f"{'  ' * (depth + 1)}dispatching together: " + ", ".join(n.id for n in todo),
                 nodes=[n.id for n in todo])
    for n in todo:
        sup.world.set_state(n.id, "running")
    started = _start_devices(sup, todo, recovery)
    at = min((h["answer"].get("started_t", 0.0) for h in started.values()), default=None)
    if started:
        # every node of the stage starts now: the devices started, the others run next, with no
        # simulated time between (the cell's stepping loop moves only when a motion or a wait asks)
        sup._rec("stage-dispatched", parent, nodes=[n.id for n in todo], started=sorted(started), **_when(at))
        for n in todo:
            sup._rec("branch-started", n, stage=parent.id, **_when(at),
                     how="beside the robot" if n.id in started else "supervised motion")
    foreground = [n for n in todo if n.id not in started]
    st.supervised = {n.id for n in foreground}
    try:
        for child in foreground:
            sup._run_node(child, depth + 1, recovery=recovery)
            st.done.add(child.id)
    except (Escalated, Restart) as exc:
        failed = exc.failure.report.node if isinstance(exc, Escalated) else exc.node.id
        _settle_branches(sup, [n for n in todo if n.id in started], failed, depth)
        raise
    finally:
        st.supervised = set()
    answers = {}
    for child in todo:
        if child.id in started:
            # joined (a branch paused beside a failure runs now, as a whole)
            sup._run_node(child, depth + 1, recovery=recovery)
            st.done.add(child.id)
            answers[child.id] = st.joined.get(child.id) or {}
    for n in stage:
        st.done.discard(n.id)
        st.decided.pop(n.id, None)
    _stage_finished(sup, parent, todo, foreground, at, answers, depth)


def _stage_finished(sup: Any, parent: PlanNode, todo: list[PlanNode], foreground: list[PlanNode],
                    at: float | None, answers: dict[str, dict], depth: int) -> None:
    """Journal the stage's simulated duration beside each branch's (from the cell's answers)."""
    timed = {k: a for k, a in answers.items() if "finished_t" in a}
    if at is None or not timed:
        return
    # each device branch: from its start to its end; the supervised motions: until the first
    # wait for a device was asked (the motions were done by then)
    branches = {k: round(a["finished_t"] - at, 4) for k, a in timed.items()}
    asked = min(a.get("asked_t", a["finished_t"]) for a in timed.values())
    if foreground:
        branches[",".join(n.id for n in foreground)] = round(asked - at, 4)
    end = max(max(a["finished_t"] for a in timed.values()), asked)
    sup._rec("stage-finished", parent, nodes=[n.id for n in todo], **_when(end), started_t=at,
             sim_duration_s=round(end - at, 4), branch_sim_s=branches, sum_sim_s=round(sum(branches.values()), 4))
    sup._say("concurrent", f"{'  ' * (depth + 1)}stage took {end - at:.2f} s simulated "
             f"(branches: {', '.join(f'{k} {v:.2f} s' for k, v in branches.items())})",
             nodes=[n.id for n in todo])


def _when(sim_t: float | None) -> dict:
    """An event's simulated time: seconds of the cell's clock and the sensor sample it is at."""
    if sim_t is None:
        return {"sim_t": None, "sim_sample": None}
    return {"sim_t": round(sim_t, 4), "sim_sample": int(round(sim_t / SAMPLE_S))}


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
    decided = engine.facts("branch-decision")
    out = {str(f["node"]): (str(f["decision"]), str(f["reason"])) for f in decided}
    engine.retract([f["__index"] for f in decided] + facts)
    return {n.id: out.get(n.id, ("pause", "no rule decided")) for n in running}


def _settle_branches(sup: Any, running: list[PlanNode], failed: str, depth: int) -> None:
    """A supervised branch failed and its failure leaves the stage: each started branch
    finishes (it runs to its end and is not run again when the stage resumes) or pauses,
    as the KB's rules decided (:meth:`StageState.branch_failed`)."""
    st = sup.stages
    for n in running:
        if n.id not in st.started:
            continue            # paused when the failure was diagnosed
        if n.id not in st.decided:
            choice, reason = branch_decisions(sup.kb, sup.engine, failed, [n])[n.id]
            st.decided[n.id] = (choice, reason, failed)
        choice, reason, failed_node = st.decided.pop(n.id)
        if choice == "pause":
            _pause(sup, n, failed_node, reason)
            if n.id not in st.started:
                continue
        try:
            sup._run_node(n, depth + 1)
            st.done.add(n.id)
            ans = st.joined.get(n.id) or {}
            sup._rec("branch-finished", n, failed_node=failed_node, reason=reason,
                     **_when(ans.get("finished_t")))
        except (Escalated, Restart):
            # its own failure was diagnosed in its own context; the first failure goes up
            sup._rec("branch-finished", n, failed_node=failed_node, reason=reason, outcome="failed")


def _pause(sup: Any, branch: PlanNode, failed: str, reason: str) -> None:
    """Stop a started branch where it is; it runs again, as a whole, when its stage goes on.
    A branch that had already finished is left to be joined (its result stands)."""
    st = sup.stages
    ans = sup.port.pause(branch, st.started[branch.id])
    if not ans.get("paused"):
        sup._rec("branch-decision", branch, decision="finish", failed_node=failed,
                 reason="it had finished before it could be paused")
        return
    del st.started[branch.id]
    st.prechecked.pop(branch.id, None)
    sup.world.set_state(branch.id, "pending")
    sup._rec("branch-paused", branch, failed_node=failed, reason=reason,
             **_when(ans.get("finished_t")))
