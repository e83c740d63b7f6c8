"""Load, the fast version (``bench/bench_reliability.py`` runs 1,000+
primitives): plans supervised one after another on one engine leave no
per-episode facts behind (deviations, features, classifications, diagnoses,
recovery proposals, monitor requests are retracted when done), so the fact
count after a plan does not grow with the number of plans."""
from __future__ import annotations

import collections
import dataclasses
from pathlib import Path

import pytest

from engine.clips import Engine
from engine.journal import Journal
from engine.plans import load_plan
from engine.supervisor.dispatcher import Supervisor
from engine.supervisor.harness import SimHarness
from kb.loader import load_kb

PLAN = Path(__file__).resolve().parents[2] / "examples" / "plans" / "pick-and-place.yaml"
KB_TEMPLATES = {"taxonomy-node", "taxonomy-attribute", "causal-link"}
# what may stay between plans: the world model, the plan's nodes and the sensors
BETWEEN_PLANS = {"world", "plan-node", "sensor"}


@pytest.mark.slow
def test_facts_do_not_pile_up_over_plans_with_failures(tmp_path):
    # Without the shipped learned rules, two recovered plans take the same recovery (the
    # count below compares plans with the same outcome, sub-plan nodes included).
    kb = dataclasses.replace(load_kb(), learned_files=[])
    engine = Engine(kb, record=False)
    plan = load_plan(PLAN, kb=kb)
    counts, statuses, taken = [], [], []
    with SimHarness(seed=0) as harness, Journal(tmp_path / "j.db") as journal:
        for i in range(6):
            # every other plan has an object in the way of the final approach
            harness.arm(provocations=[("object", "approach-ungrasp")] if i % 2 else [], faults=[])
            harness.reset(plan)
            sup = Supervisor(kb, engine, journal=journal, port=harness.new_port(plan), before_node=harness.before_node)
            report = sup.run_plan(plan)
            # the outcome and the recoveries taken (a part lost too is picked anew: more nodes)
            statuses.append(report.status)
            taken.append((report.status, tuple(r["strategy"] for f in report.failures for r in f.recoveries)))
            by_template = collections.Counter(f["__template"] for f in engine.facts())
            left = set(by_template) - KB_TEMPLATES - BETWEEN_PLANS
            assert not left, f"plan {i} ({statuses[-1]}) left {sorted(left)} facts behind"
            counts.append(sum(n for t, n in by_template.items() if t not in KB_TEMPLATES))
    assert statuses[0] == "succeeded" and any(s != "succeeded" for s in statuses[1::2]), statuses
    # plans with the same outcome leave the same number of facts, however many came before
    # (a recovered plan keeps its recovery sub-plan's nodes until the next plan starts)
    by_status = collections.defaultdict(set)
    for key, n in zip(taken, counts):
        by_status[key].add(n)
    assert all(len(ns) == 1 for ns in by_status.values()), (taken, counts)
