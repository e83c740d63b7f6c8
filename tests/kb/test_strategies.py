"""Recovery strategies of operators.yaml as sub-plans: each step can run where the one before left the cell."""
from __future__ import annotations

from collections import defaultdict
from pathlib import Path


from engine.plans import load_plan




def test_recovery_steps_reach_the_position_each_step_needs(kb):
    """A strategy's steps run as a supervised sub-plan: a step that needs a position only one
    operator reaches (ungrasp needs at-ungrasp, made by approach-ungrasp) follows that
    operator, or the part is released from the approach height (dropped) and the regrasp of
    Fig. 3 cannot find it. Derived from operators.yaml, not listed here."""
    makers = defaultdict(set)
    for op in kb.operators.values():
        for lit in op.add:
            makers[lit[0]].add(op.name)
    plans = Path(__file__).resolve().parents[2] / "examples" / "plans"
    initial = {lit[0] for p in plans.glob("*.yaml") for lit in load_plan(p, kb=kb).initial_state}
    bad = []
    for name, s in kb.strategies.items():
        for i, step in enumerate(s.steps):
            for lit in kb.operators[step].preconditions:
                pred = lit[1] if lit[0] == "not" else lit[0]
                if lit[0] == "not" or pred in initial or len(makers[pred]) != 1:
                    continue
                (maker,) = makers[pred]
                if maker not in s.steps[:i]:
                    bad.append(f"{name}: step {step} needs ({pred} ...) from {maker}, which does not come before it")
    assert not bad, "\n".join(bad)
