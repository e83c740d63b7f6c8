"""The decision window (engine.supervisor.latency): no cyclic garbage collection from a
failure's diagnosis to the recovery chosen, the collector back on right after, and the
failure's journal records committed at the choice."""
from __future__ import annotations

import gc
import sqlite3
from pathlib import Path

from engine.clips import Engine
from engine.journal import Journal
from engine.plans import load_plan
from engine.supervisor.dispatcher import Supervisor
from engine.supervisor.harness import SimHarness
from engine.supervisor.latency import decision_made, failure_window

ROOT = Path(__file__).resolve().parents[2]


def test_a_failure_is_diagnosed_without_collection_and_the_collector_runs_again_once_recovery_is_chosen(
        tmp_path, kb):
    plan = load_plan(ROOT / "examples" / "plans" / "pick-and-place.yaml", kb=kb)
    harness = SimHarness(seed=5)
    seen: list[tuple[str, bool]] = []
    path = tmp_path / "j.db"

    def observe(kind, text, data):
        committed = sqlite3.connect(path).execute("SELECT count(*) FROM events WHERE kind='failure'").fetchone()[0]
        seen.append((kind, gc.isenabled(), committed))
    try:
        harness.arm([("object-still", "transfer", {"size": "large", "hardness": "hard", "at": 0.5})])
        harness.reset(plan)
        with Journal(path) as journal:
            Supervisor(kb, Engine(kb), journal=journal, port=harness.new_port(plan), before_node=harness.before_node,
                       max_retries=1, seed=0, observer=observe).run_plan(plan)
    finally:
        harness.close()
    kinds = [k for k, _on, _n in seen]
    assert "diagnosis" in kinds and "recovery" in kinds
    diagnosis, recovery = kinds.index("diagnosis"), kinds.index("recovery")
    assert seen[diagnosis][1] is False and seen[recovery][1] is False
    # the failure's report is committed once the recovery is chosen, not before
    assert seen[diagnosis][2] == 0 and seen[recovery + 1][2] == 1
    # the recovery's own steps run with the collector on, and the run ends with it on
    assert seen[recovery + 1][1] is True
    assert gc.isenabled()


def test_a_collector_turned_off_by_the_program_stays_off(tmp_path):
    with Journal(tmp_path / "j.db") as journal:
        gc.disable()
        try:
            with failure_window(journal):
                decision_made(journal)
                assert not gc.isenabled()
            assert not gc.isenabled()
        finally:
            gc.enable()
        with failure_window(journal):
            assert not gc.isenabled()
            decision_made(journal)
            assert gc.isenabled()
        assert gc.isenabled()
