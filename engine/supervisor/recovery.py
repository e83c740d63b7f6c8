"""Failure recovery (paper §II-4, Fig. 3): choose a strategy for the classified failure, as a sub-plan.

The recovery rules of the KB (``kb/rules/*recovery*.clp``) look at the
episode's ``diagnosis`` facts, the plan node and the world model, and assert
``recovery-proposal`` facts (strategy, reason, priority). The
:class:`Recoverer` collects them, leaves out what was already tried for this
node, and picks the highest priority. When the rules propose nothing, the
KB's tables decide: the strategies the node's operator lists under
``recovery`` (in that order) whose ``handles`` cover the failure (a
refinement of a handled node is handled too). A proposal ``none`` means "no
recovery at this level": the failure goes up to the parent node.

The chosen strategy becomes a sub-plan of :class:`~engine.plans.PlanNode`
objects built from the strategy's ``steps`` (a step naming a level 2
operator expands into that operator's children), with operands taken from
the failed node and the plan, so the dispatcher runs it supervised like any
other plan. The nominal plan is never altered: the sub-plan is a separate tree.

**Escalation.** A failure a level cannot classify, explain or recover goes up
to the parent node with its context (:func:`climb`: the parent sees a
deviation of its own with the child's diagnoses); from the top of the plan it
goes to the human operator as a replan/reschedule request
(:func:`replan_request`). A :class:`Failure` is the failure travelling up;
:class:`Escalated` and :class:`Restart` carry it, or a restarted operation, up
the dispatcher's plan walk.
"""
from __future__ import annotations

import logging
from dataclasses import dataclass, field
from typing import Any

from engine.plans import Plan, PlanNode, ground
from engine.supervisor.diagnoser import Diagnosis
from engine.supervisor.monitor import Symptom
from engine.supervisor.reports import FailureReport
from engine.supervisor.world import WorldModel

__all__ = ["Proposal", "Choice", "Recoverer", "STRATEGY_ASKS_OPERATOR", "Failure", "Escalated", "Restart",
           "climb", "diagnosis_fact", "replan_request", "root_cause", "strips_operator"]

#: Primitives that are guarded motions (a failure stops them mid-way).
_MOTIONS = ("move", "approach-grasp", "depart", "transfer", "approach-ungrasp", "peg-into-hole")

log = logging.getLogger(__name__)

#: Motions that carry the part in the fingers (a collision may move it there).
_CARRYING = ("transfer", "approach-ungrasp", "peg-into-hole")
#: Strategies that put a displaced part right (it is measured and grasped anew, or replaced).
PART_STRATEGIES = ("regrasp-after-calibration", "repick-from-feeder")
#: Strategies that need the human operator (they are chosen, then the human operator is asked).
STRATEGY_ASKS_OPERATOR = {"ask-operator", "retract-ask-operator"}
#: The reason of a still object the hold and the probe established (a recovery rule reads it).
STILL_BY_PROBE = "the hold after the stop and the probe: the object stands still"


@dataclass
class Proposal:
    strategy: str
    reason: str
    priority: float
    source: str = "rule"   # rule | kb-table | operator
    rule: str | None = None

    def to_dict(self) -> dict:
        return {"strategy": self.strategy, "reason": self.reason, "priority": self.priority,
                "source": self.source, "rule": self.rule}


@dataclass
class Choice:
    """What recovery decided for one failure at one plan node."""

    node: str
    chosen: Proposal | None
    alternatives: list[Proposal] = field(default_factory=list)
    tried: list[str] = field(default_factory=list)
    firings: list[Any] = field(default_factory=list)
    none_reason: str = ""   # why the rules said "no recovery at this level", when they did

    def entry(self, node: str, attempt: int, tried: list[str]) -> dict:
        """The recovery entry of a failure report (and the journal) for this choice."""
        chosen = self.chosen
        return {"node": node, "attempt": attempt, "strategy": chosen.strategy if chosen else None,
                "reason": chosen.reason if chosen else
                (self.none_reason or "no recovery strategy applies at this level"),
                "priority": chosen.priority if chosen else None,
                "source": chosen.source if chosen else None,
                "rule": chosen.rule if chosen else None,
                "alternatives": [a.to_dict() for a in self.alternatives], "tried": list(tried)}


class Recoverer:
    """Pick recovery strategies with the engine's rules and the KB's strategy tables."""

    def __init__(self, kb: Any, engine: Any) -> None:
        self.kb = kb
        self.engine = engine

    def propose(self, episode: str, node: PlanNode, failures: list[str], *, tried: list[str] = (),
                prior_firings: list = ()) -> Choice:
        """Proposals for recovering ``node`` from the episode's ``failures`` (deepest first).

        ``prior_firings``: the diagnosis run's firings (recovery rules may have fired there).
        """
        eng = self.engine
        eng.clear_firings()
        eng.run()
        firings = list(eng.firings)
        props: list[Proposal] = []
        rule_of = {}
        for f in list(prior_firings) + firings:
            for a in getattr(f, "asserted", []) or []:
                if a.get("__template") == "recovery-proposal":
                    rule_of[(str(a.get("strategy")), str(a.get("node")))] = getattr(f, "rule", None)
        for p in eng.facts("recovery-proposal"):
            if p.get("episode") != episode or str(p.get("node")) != node.id:
                continue
            strat = str(p.get("strategy"))
            props.append(Proposal(strat, str(p.get("reason") or ""), float(p.get("priority") or 0),
                                  "rule", rule_of.get((strat, node.id))))
        if not props:
            props = self._from_tables(node, failures)
        props.sort(key=lambda p: (-p.priority, p.strategy))
        choice = Choice(node=node.id, chosen=None, tried=list(tried), firings=firings)
        for p in props:
            if p.strategy == "none":
                if choice.chosen is None:
                    choice.none_reason = f"{p.reason} ({p.rule or 'rule'})" if p.reason else ""
                break  # the rules say: nothing at this level
            if p.strategy in tried:
                continue
            if choice.chosen is None:
                choice.chosen = p
            else:
                choice.alternatives.append(p)
        log.info("recovery for %s at %s: %s (alternatives %s)", episode, node.id,
                 choice.chosen.strategy if choice.chosen else None, [a.strategy for a in choice.alternatives])
        return choice

    def choose(self, node: PlanNode, failure: "Failure", tried: list[str]) -> Choice:
        """The recovery choice for ``failure`` at ``node``: the rules' proposals (or the KB's
        tables) for its diagnoses and the causal root cause, narrowed to the strategies
        ``node``'s operator lists, the human operator's own choice first when given."""
        d = failure.diagnosis
        failures = ([d.failure] if d.failure else []) + list(d.also)
        # The root cause found by the causal explanation is evidence for recovery rules too
        # (a moving object will have gone after a wait; a stopped one will not).
        root = root_cause(self.kb, failure)
        if root is not None:
            self.engine.assert_fact("diagnosis", **diagnosis_fact(self.kb, failure.clips_episode, *root))
            failures.append(root[0])
        choice = self.propose(failure.clips_episode, node, failures, tried=tried, prior_firings=d.firings)
        op = strips_operator(self.kb, node.operator)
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
            # The human operator's choice, when given, goes first.
            mine = Proposal(answer["recovery"], "chosen by the operator", 1000.0, "operator")
            if choice.chosen is not None:
                choice.alternatives.insert(0, choice.chosen)
            choice.chosen = mine
        self._part_in_doubt(node, d, choice)
        return choice

    def _part_in_doubt(self, node: PlanNode, d: Diagnosis, choice: Choice) -> None:
        """A collision (or obstruction) while carrying the part, recovered by a strategy that
        does not put the part right (a retract and retry): the impact may have moved the part
        in the fingers without the diagnosis seeing it, so the world model marks its position
        unsure until it is let go or grasped anew (``WorldModel.mark_part_unsure``); a later
        collision where the part is placed is then put right by a regrasp
        (40-recovery.clp, rec-regrasp-part-position-unsure)."""
        tax = self.kb.taxonomy
        chain = [n for f in [d.failure] + list(d.also) if f in tax for n in tax.path(f)]
        hit = "collision" in chain or "obstruction" in chain
        strategy = choice.chosen.strategy if choice.chosen is not None else None
        if not hit or node.operator not in _CARRYING or strategy is None \
                or strategy in PART_STRATEGIES or self.regrasps(strategy):
            return
        parts = WorldModel(self.engine).mark_part_unsure()
        if parts:
            log.info("%s: %s after a collision with %s held: position marked unsure", node.id, strategy, parts)

    def _from_tables(self, node: PlanNode, failures: list[str]) -> list[Proposal]:
        tax = self.kb.taxonomy
        op = self.kb.operators.get(node.operator)
        strategies = getattr(self.kb, "strategies", {}) or {}
        out = []
        names = list(getattr(op, "recovery", []) or [])
        for rank, name in enumerate(names):
            s = strategies.get(name)
            if s is None:
                continue
            for f in failures:
                if f in tax and any(h in tax and tax.is_a(f, h) for h in s.handles):
                    handled = next(h for h in s.handles if h in tax and tax.is_a(f, h))
                    out.append(Proposal(name, f"operator {node.operator} lists {name} for {handled}"
                                              f" ({f} is-a {handled})" if f != handled else
                                        f"operator {node.operator} lists {name} for {f}",
                                        float(len(names) - rank), "kb-table"))
                    break
        return out

    # -- sub-plans
    def regrasps(self, strategy: str) -> bool:
        """True when the strategy's sub-plan grasps a part anew (the failed node's start is gone)."""
        s = (getattr(self.kb, "strategies", {}) or {}).get(strategy)
        if s is None:
            return False

        def grasps(opname: str, depth: int = 0) -> bool:
            op = self.kb.operators.get(opname)
            if op is None or depth > 4:
                return False
            return opname == "grasp" or any(grasps(c, depth + 1) for c in op.children)
        return any(grasps(step) for step in s.steps)

    def redoes(self, strategy: str, operators: list[str]) -> str | None:
        """The first of ``operators`` (the failed node's ancestors, nearest first) that the
        strategy's steps perform whole (repick-from-feeder performs a ``pick``), or None."""
        s = (getattr(self.kb, "strategies", {}) or {}).get(strategy)
        if s is None:
            return None
        return next((op for op in operators if op in s.steps), None)

    def subplan(self, strategy: str, failed: PlanNode, plan: Plan, attempt: int) -> list[PlanNode]:
        """The strategy's steps as primitive plan nodes, with operands bound from the plan."""
        s = (getattr(self.kb, "strategies", {}) or {}).get(strategy)
        if s is None:
            return []
        out: list[PlanNode] = []
        steps = list(s.steps)
        if failed.is_primitive and failed.operator in _MOTIONS and (not steps or steps[0] != "depart"):
            # A stopped motion leaves the robot in contact with what stopped it: back off to
            # where the motion started before anything else (a reflexive action).
            steps.insert(0, "depart")
        for i, step in enumerate(steps):
            out.extend(self._expand(step, failed, plan, f"{failed.id}~{strategy}{attempt}-{i + 1}", failed.level + 1))
        place = plan.recovery_places.get(strategy)
        if place:
            # The plan says where this strategy works (e.g. the positioning device of Fig. 3):
            # every step goes there, but a leading retract (it leaves the failure position).
            for n in out[1 if out and out[0].operator == "depart" else 0:]:
                for key in ("place", "to", "base"):
                    if key in n.operands:
                        n.operands[key] = place
                if n.operator == "transfer" and "from" in n.operands:
                    n.operands["from"] = failed.operands.get("place", n.operands["from"])
                op = self.kb.operators.get(n.operator)
                n.intended_effects = [ground(e, n.operands) for e in op.intended_effects]
        return out

    def _expand(self, opname: str, failed: PlanNode, plan: Plan, prefix: str, level: int) -> list[PlanNode]:
        op = self.kb.operators.get(opname)
        if op is None:
            log.warning("recovery step %s is not an operator of the KB; skipped", opname)
            return []
        operands = self._bind(op, failed, plan)
        if op.children:
            out = []
            for j, child in enumerate(op.children):
                out.extend(self._expand(child, failed, plan, f"{prefix}.{j + 1}", level))
            return out
        node = PlanNode(id=f"{prefix}-{opname}", operator=opname, operands=operands,
                        resources=list(failed.resources), level=level,
                        description=f"recovery step of {failed.id}")
        node.intended_effects = [ground(e, operands) for e in op.intended_effects]
        return [node]

    def _world_literals(self) -> list[tuple]:
        return [(str(f["relation"]), *[str(a) for a in f.get("args") or []]) for f in self.engine.facts("world")]

    def _sensor(self, name: str) -> str | None:
        for f in self.engine.facts("sensor"):
            if str(f.get("name")) == name:
                return str(f.get("value"))
        return None

    def _bind(self, op: Any, failed: PlanNode, plan: Plan) -> dict[str, str]:
        params = [p.lstrip("?") for p in op.parameters]
        # A step whose operator appears in the nominal plan takes that node's operands
        # (re-pick uses the pick's feeder); otherwise the failed node's, then its ancestors'.
        same = [n for n in plan.walk() if n.operator == op.name and n.operands]
        sources = ([same[0].operands] if same else []) + [failed.operands] + [a.operands for a in failed.ancestors()]
        aliases = {"place": ("place", "to", "from", "base"), "from": ("from", "place"), "to": ("to", "place"),
                   "base": ("base", "place"), "feeder": ("feeder", "from", "place")}
        if op.name == "depart":
            # A retract goes back to where the failed motion started.
            aliases = dict(aliases, place=("from", "place", "base"))
            sources = [failed.operands] + [a.operands for a in failed.ancestors()]
        out: dict[str, str] = {}
        if op.name == "exchange-tool":
            # The tool to take is the one the plan needs; the one to put back is on the wrist.
            world = self._world_literals()
            need = next((l[1] for l in world if l[0] == "tool-required" and len(l) > 1), None)
            have = self._sensor("tool-attached")
            if need:
                out["new"] = need
            if have and have != "none":
                out["old"] = have
        for p in params:
            if p in out:
                continue
            for src in sources:
                hit = next((src[a] for a in aliases.get(p, (p,)) if a in src), None)
                if hit is not None:
                    out[p] = hit
                    break
        return out


# ---------------------------------------------------------------------- escalation
@dataclass
class Failure:
    """A failure travelling up the plan hierarchy."""

    symptom: Symptom
    diagnosis: Diagnosis
    report: FailureReport
    clips_episode: str
    stage: int = 0          # the parent's stage where it happened (to resume there)
    failed_strategies: list[str] = field(default_factory=list)   # sub-plans that failed below


class Escalated(Exception):
    """A node could not recover: its :class:`Failure` goes up to the parent."""

    def __init__(self, failure: Failure):
        self.failure = failure


class Restart(Exception):
    """A recovery re-established the operation's start elsewhere: the parent starts over,
    or, when the sub-plan itself did an ancestor's operation (a re-pick does the pick),
    that ancestor is complete (``complete`` names it)."""

    def __init__(self, node: PlanNode, strategy: str, complete: str | None = None):
        self.node = node
        self.strategy = strategy
        self.complete = complete


def strips_operator(kb: Any, name: str) -> Any:
    """The KB's STRIPS operator ``name``; ``KeyError`` when the KB has none."""
    op = kb.operators.get(name)
    if op is None:
        raise KeyError(f"operator {name!r} is not in the KB")
    return op


def diagnosis_fact(kb: Any, episode: str, failure: str, source: str, reason: str) -> dict:
    """The slots of a CLIPS ``diagnosis`` fact naming ``failure`` at its taxonomy level."""
    return {"episode": episode, "failure": failure, "level": int(kb.taxonomy[failure].level),
            "source": source, "reason": reason}


def clips_kind(kind: str) -> str:
    """The ``deviation`` fact's kind for a symptom's kind."""
    return {"deviation": "sensory", "fault": "signal", "precondition": "precondition",
            "effect": "intended-effect"}.get(kind, "sensory")


def root_cause(kb: Any, failure: Failure) -> tuple[str, str, str] | None:
    """(cause, source, reason) of the best causal chain's root when it is an external exception.

    The human operator's explanation is the operator's word (source operator); the causal
    ranking's best chain is only a guess and says so in its reason, which recovery
    rules read (40-recovery.clp: a guessed stopped object does not rule out a retry). A still
    object that the hold after the stop and the probe both showed is evidence, and says so.
    """
    d = failure.diagnosis
    if not (d.causes and d.causes[0].get("nodes")):
        return None
    root = d.causes[0]["nodes"][0]
    if not (root in kb.taxonomy and kb.taxonomy[root].family == "external-exception"):
        return None
    if (failure.report.operator or {}).get("explanation") == root:
        return root, "operator", "cause given by the operator"
    link = (d.causes[0].get("links") or [{}])[0]
    if link.get("status") == "supported" and (d.contact or {}).get("probe") == "still":
        # Held still after the stop, then backed off: the push stayed behind where the robot
        # met it. That is the evidence of a still object, not the ranking's guess.
        return root, "hand", STILL_BY_PROBE
    return root, "hand", "root cause of the best causal chain"


def climb(kb: Any, engine: Any, node: PlanNode, child: Failure) -> Failure:
    """A child's failure reaches ``node`` with its context (the diagnosis is kept): the
    parent sees a deviation of its own with the child's diagnoses, and the report now
    names ``node``."""
    clips_ep = f"{child.clips_episode}-{node.id}"
    d = child.diagnosis
    facts = [("deviation", {"episode": clips_ep, "node": node.id, "operation": node.operator,
                            "kind": clips_kind(child.symptom.kind)})]
    if d.failure:
        facts.append(("diagnosis", diagnosis_fact(
            kb, clips_ep, d.failure, d.source if d.source in ("learned", "hand", "operator") else "hand",
            f"escalated from {child.report.node}")))
        for extra in d.also:
            if extra in kb.taxonomy:
                facts.append(("diagnosis", diagnosis_fact(
                    kb, clips_ep, extra, "hand", f"escalated from {child.report.node}")))
        root = root_cause(kb, child)
        if root is not None:
            facts.append(("diagnosis", diagnosis_fact(kb, clips_ep, *root)))
    engine.assert_facts(facts)
    engine.run()
    report = child.report
    report.escalated_from = report.escalated_from or child.report.node
    report.node = node.id
    return Failure(child.symptom, d, report, clips_ep, child.stage, list(child.failed_strategies))


def replan_request(failure: Failure, answer: dict) -> dict:
    """The request to the human operator from the top of the plan: replan or reschedule."""
    return {"request": "replan-or-reschedule",
            "failure": failure.diagnosis.failure,
            "failed_node": failure.report.escalated_from or failure.report.node,
            "operator": answer}
