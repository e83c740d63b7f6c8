"""Concurrent plan stages on the real KB, the real CLIPS engine and the simulated cell (PyBullet DIRECT).

The Pick-and-Place plan's ``place`` has a concurrent stage: the robot transfers the part
(about 1 s) while feeder 1 presents the next part (its 1 s escapement cycle). Both start at
the same simulated time, advance in the cell's one stepping loop, and the stage takes about
as long as its longest branch, not the sum.
"""
from __future__ import annotations

import pytest

from engine.clips import Engine
from engine.journal import Journal
from engine.plans import load_plan
from engine.supervisor.concurrency import branch_decisions
from engine.supervisor.dispatcher import Supervisor
from engine.supervisor.harness import SimHarness
from engine.tutor import ScriptedOperator
from tests.cell.opcua_helpers import ROOT

PLAN = ROOT / "examples" / "plans" / "pick-and-place.yaml"
CLEAR = "answers:\n" + "  - {when: {kind: clear}, confirm: true}\n" * 3


@pytest.fixture(scope="module")
def plan():
    return load_plan(PLAN)


@pytest.fixture(scope="module")
def cell():
    with SimHarness(seed=7) as h:
        yield h




def _run(kb, plan, cell, bands, path, provoke=(), seed=3):
    cell.arm(list(provoke), [])
    cell.reset(plan, seed=seed)
    journal = Journal(path)
    sup = Supervisor(kb, Engine(kb), journal=journal, port=cell.new_port(plan), before_node=cell.before_node,
                     bands=bands, operator=ScriptedOperator.parse(CLEAR, kb=kb), seed=seed)
    report = sup.run_plan(plan)
    events = [(e["kind"], e["node"], e["episode"], e["data"]) for e in journal.events()]
    journal.close()
    return report, events


def _one(events, kind):
    found = [e for e in events if e[0] == kind]
    assert len(found) == 1, [e[:2] for e in events if e[0].startswith(("stage", "branch"))]
    return found[0]


def test_concurrent_nodes_start_together_and_the_stage_takes_its_longest_branch(kb, plan, cell, bands, tmp_path):
    report, events = _run(kb, plan, cell, bands, tmp_path / "j.db")
    assert report.states["transfer"] == report.states["feed-next-part"] == "succeeded"
    started = {e[1]: e[3] for e in events if e[0] == "branch-started"}
    assert set(started) == {"transfer", "feed-next-part"}
    # both nodes started at the same simulated time
    assert started["transfer"]["sim_t"] == started["feed-next-part"]["sim_t"] is not None
    assert started["transfer"]["sim_sample"] == started["feed-next-part"]["sim_sample"]
    done = _one(events, "stage-finished")[3]
    branches = done["branch_sim_s"]
    # two motions of about 1 s each (the robot's transfer, the feeder's escapement) ...
    assert branches["feed-next-part"] == pytest.approx(1.0, abs=0.02)
    assert branches["transfer"] == pytest.approx(1.0, abs=0.1)
    # ... take about 1 s of simulated time together, not 2
    assert done["sim_duration_s"] == pytest.approx(max(branches.values()), abs=1e-6)
    assert done["sim_duration_s"] < 0.6 * done["sum_sim_s"]
    assert done["sim_t"] == pytest.approx(started["transfer"]["sim_t"] + done["sim_duration_s"], abs=1e-3)
    # the feed ran beside the transfer, in one stepping loop: its node was dispatched once
    assert sum(1 for e in events if e[0] == "node-dispatched" and e[1] == "feed-next-part") == 1


def test_two_runs_give_the_same_journal(kb, plan, cell, bands, tmp_path):
    _, a = _run(kb, plan, cell, bands, tmp_path / "a.db", provoke=[("object-still", "transfer")])
    _, b = _run(kb, plan, cell, bands, tmp_path / "b.db", provoke=[("object-still", "transfer")])
    assert any(e[0] == "stage-finished" for e in a)
    assert a == b


def test_a_failure_in_the_motion_is_diagnosed_in_its_own_context_and_the_feed_finishes(kb, plan, cell, bands,
                                                                                       tmp_path):
    report, events = _run(kb, plan, cell, bands, tmp_path / "f.db", provoke=[("object-still", "transfer")])
    real = [f for f in report.failures if f.outcome != "not-confirmed"]
    assert real and real[0].node == "transfer" and real[0].kind == "deviation"
    # the failure's event and detection are the transfer's own (its band, its trace's sample)
    failure = next(e for e in events if e[0] == "failure" and e[2] == real[0].episode)
    assert failure[1] == "transfer" and failure[3]["detection"]["name"] == "band-transfer"
    assert failure[3]["clips_episode"].startswith("transfer-")
    assert not any(e[0] == "failure" and e[1] == "feed-next-part" for e in events)
    # the KB's rule decided: the feeder, a device action apart from the robot, finishes
    decision = _one(events, "branch-decision")
    assert decision[1] == "feed-next-part" and decision[3]["decision"] == "finish"
    assert decision[3]["failed_node"] == "transfer"
    assert report.states["feed-next-part"] == "succeeded"
    assert sum(1 for e in events if e[0] == "node-dispatched" and e[1] == "feed-next-part") == 1
    # the stage took the transfer's failure, recovery and retry: longer than the feed
    done = _one(events, "stage-finished")[3]
    assert done["sim_duration_s"] > done["branch_sim_s"]["feed-next-part"] == pytest.approx(1.0, abs=0.02)


def test_the_rules_pause_a_motion_and_finish_a_feed(kb, plan):
    nodes = {n.id: n for n in plan.walk()}
    engine = Engine(kb)
    decided = branch_decisions(kb, engine, nodes["feed-next-part"], [nodes["transfer"]])
    assert decided["transfer"][0] == "pause"
    decided = branch_decisions(kb, engine, "transfer", [nodes["feed-next-part"]])
    assert decided["feed-next-part"][0] == "finish"
    # the decision facts do not stay behind
    assert not engine.facts("branch-decision") and not engine.facts("concurrent-branch")


def test_a_motion_failure_that_leaves_the_stage_finishes_the_feed_and_it_is_not_fed_again(kb, plan, cell, bands,
                                                                                         tmp_path):
    # the object makes the transfer lose its part: place starts over after a re-pick; the
    # feed beside it, decided "finish", ran to its end and is not run again
    report, events = _run(kb, plan, cell, bands, tmp_path / "s.db", provoke=[("object-still", "transfer")], seed=0)
    assert report.status == "recovered"
    assert any(e[0] == "restart" for e in events)
    finished = _one(events, "branch-finished")
    assert finished[1] == "feed-next-part" and finished[3]["failed_node"] == "transfer"
    assert finished[3]["sim_t"] is not None
    assert sum(1 for e in events if e[0] == "node-dispatched" and e[1] == "feed-next-part") == 1
    assert report.states["feed-next-part"] == "succeeded"
    assert "branch-paused" not in [e[0] for e in events]
