"""The journal: what a supervised run leaves behind, and the "why?" answer read back from it."""
from __future__ import annotations

import sqlite3

import numpy as np
import pytest

from engine.journal import Journal, JournalError, explain_event, plot_event, render_explanation


def _failure_episode(j: Journal, run: int) -> dict:
    """One failure written the way the supervisor writes it; returns the event ids."""
    band_low = np.full((15, 6), -5.0)
    band_high = np.full((15, 6), 5.0)
    trace = np.zeros((15, 6))
    trace[7:, 1] = -30.0  # Fy drops out of the band at sample 7
    ids = {}
    ids["dispatch"] = j.record("node-dispatched", run=run, node="approach-ungrasp", state="running")
    ids["deviation"] = j.record(
        "deviation", run=run, node="approach-ungrasp", episode="e1",
        trace={"operation": "approach-ungrasp", "trace": trace, "band_low": band_low,
               "band_high": band_high, "band_mean": np.zeros((15, 6))},
        deviation={"operation": "approach-ungrasp", "channel": "Fy", "sample": 7,
                   "value": -30.0, "low": -5.0, "high": 5.0, "amount": 25.0})
    ids["diagnosis"] = j.record(
        "diagnosis", run=run, node="approach-ungrasp", episode="e1",
        firings=[{"rule": "learned-approach-ungrasp-3",
                  "matched": [{"__template": "feature", "episode": "e1", "name": "mean_Fy_3of3", "value": -30.0}],
                  "asserted": [{"__template": "classification", "episode": "e1", "attribute": "collision_type",
                                "value": "front", "rule": "learned-approach-ungrasp-3", "support": 12, "error": 0.0}]}],
        diagnosis={"failure": "front-collision", "family": "execution-failure", "level": 3, "source": "learned",
                   "summary": "front collision", "levels": ["deviation detected", "approach-ungrasp failure",
                                                            "collision", "front collision"],
                   "causes": [{"nodes": ["unexpected-object", "front-collision"], "score": 0.8,
                               "links": [{"cause": "unexpected-object", "effect": "front-collision",
                                          "status": "supported", "evidence": ["gripper-state=clamping"]}]}]})
    ids["recovery"] = j.record(
        "recovery-chosen", run=run, node="approach-ungrasp", episode="e1",
        recovery={"strategy": "retract-wait-retry", "reason": "rec-collision-moving-object fired",
                  "priority": 20, "attempt": 1, "outcome": "recovered",
                  "alternatives": [{"strategy": "ask-operator", "priority": 1}]})
    ids["outcome"] = j.record("outcome", run=run, node="approach-ungrasp", episode="e1", outcome="recovered")
    return ids


def test_explain_answers_across_all_layers(tmp_path):
    path = tmp_path / "journal.db"
    with Journal(path) as j:
        run = j.start_run("pick-and-place", seed=3)
        ids = _failure_episode(j, run)
    # any event of the episode gives the whole answer
    for key in ("deviation", "diagnosis", "outcome"):
        ex = explain_event(path, ids[key])
        assert ex["detection"]["channel"] == "Fy" and ex["detection"]["sample"] == 7
        assert ex["detection"]["amount"] == 25.0
        assert ex["classification"][0]["rule"] == "learned-approach-ungrasp-3"
        assert ex["classification"][0]["facts"][0]["name"] == "mean_Fy_3of3"
        assert ex["diagnosis"]["failure"] == "front-collision"
        assert ex["causes"][0]["nodes"] == ["unexpected-object", "front-collision"]
        assert ex["recovery"][0]["strategy"] == "retract-wait-retry"
        assert ex["outcome"] == "recovered"
        assert ex["run"]["plan"] == "pick-and-place"
    text = render_explanation(explain_event(path, ids["deviation"]))
    assert "Fy left the nominal band at sample 7" in text
    assert "learned-approach-ungrasp-3" in text and "retract-wait-retry" in text
    assert "unexpected-object -> front-collision" in text


def test_event_outside_an_episode_says_so(tmp_path):
    path = tmp_path / "journal.db"
    with Journal(path) as j:
        run = j.start_run("p")
        ids = _failure_episode(j, run)
    ex = explain_event(path, ids["dispatch"])
    assert ex["episode"] is None and ex["detection"] is None
    assert "not part of a failure episode" in render_explanation(ex)


def test_trace_and_band_come_back_and_plot(tmp_path):
    path = tmp_path / "journal.db"
    with Journal(path) as j:
        ids = _failure_episode(j, j.start_run("p"))
    ex = explain_event(path, ids["deviation"], include_trace=True)
    assert np.asarray(ex["trace"]["trace"]).shape == (15, 6)
    assert np.asarray(ex["trace"]["band_high"])[0, 0] == 5.0
    png = plot_event(path, ids["deviation"], tmp_path / "fig.png")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_each_record_is_one_transaction(tmp_path):
    path = tmp_path / "journal.db"
    with Journal(path) as j:
        run = j.start_run("p")
        with pytest.raises(AttributeError):
            # a firing without a rule name fails halfway: the event row must not stay behind
            j.record("diagnosis", run=run, episode="e9", firings=[object()])
        kinds = [e["kind"] for e in j.events(run)]
        # while a run writes, readers see committed events alongside (WAL)
        db = sqlite3.connect(path)
        assert db.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
        db.close()
    assert kinds == ["run-started"]


def test_a_closed_journal_is_one_file_and_explain_leaves_none_beside_it(tmp_path):
    path = tmp_path / "journal.db"
    with Journal(path) as j:
        ids = _failure_episode(j, j.start_run("p"))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["journal.db"]
    explain_event(path, ids["deviation"], include_trace=True)
    plot_event(path, ids["deviation"], tmp_path / "fig.png")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig.png", "journal.db"]
    with Journal(path) as j:               # a later run appends to it, in WAL again
        j.start_run("q")
        assert {p.name for p in tmp_path.iterdir()} >= {"journal.db-wal"}
    assert len(explain_event(path, ids["outcome"])["recovery"]) == 1


def test_unknown_event_and_missing_journal_are_input_errors(tmp_path):
    path = tmp_path / "journal.db"
    with Journal(path) as j:
        j.start_run("p")
    with pytest.raises(JournalError) as info:
        explain_event(path, 999)
    assert info.value.code == "JN103" and "1..1" in str(info.value)
    with pytest.raises(JournalError) as info:
        explain_event(tmp_path / "nothing.db", 1)
    assert info.value.code == "JN100"
    junk = tmp_path / "junk.db"
    junk.write_text("not sqlite at all " * 100)
    with pytest.raises(JournalError) as info:
        explain_event(junk, 1)
    assert info.value.code == "JN101"


def test_a_batch_commits_its_events_together_and_keeps_their_order(tmp_path):
    # the supervisor's records of one failure: written at once, seen by other readers
    # only when the batch commits, in the order and with the ids they were given
    path = tmp_path / "journal.db"
    reader = sqlite3.connect(path, isolation_level=None)

    def seen():
        return [k for (k,) in reader.execute("SELECT kind FROM events ORDER BY id")]

    with Journal(path) as j:
        run = j.start_run("p")
        with j.batch():
            a = j.record("failure", run=run, node="n", episode="e1", trace={"operation": "transfer", "trace": np.ones((4, 6))},
                         deviation={"operation": "transfer", "channel": "Fz", "sample": 2, "value": 9.0})
            with pytest.raises(AttributeError):
                # an event that fails is undone alone; the batch's others stay
                j.record("diagnosis", run=run, firings=[object()])
            b = j.record("diagnosis", run=run, node="n", episode="e1", firings=[{"rule": "r1", "matched": [], "asserted": []}],
                         diagnosis={"failure": "collision", "summary": "s"})
            assert seen() == ["run-started"]
            assert [e["kind"] for e in j.events(run)] == ["run-started", "failure", "diagnosis"]
            j.flush()
            assert seen() == ["run-started", "failure", "diagnosis"] and b == a + 1
            assert reader.execute("SELECT n_samples FROM traces WHERE event=?", (a,)).fetchone() == (4,)
            assert reader.execute("SELECT rule FROM firings WHERE event=?", (b,)).fetchall() == [("r1",)]
            # after the commit, each event commits alone again
            j.record("node-state", run=run, state="running")
            assert seen()[-1] == "node-state"
        ex = j.explain_event(a)
        assert ex["diagnosis"]["failure"] == "collision" and ex["detection"]["channel"] == "Fz"
    reader.close()


def test_a_link_planted_under_the_journal_name_is_refused_and_nothing_written(tmp_path, victim):
    # `cellsup run` writes ./cellsup-journal.db by default: in a folder from elsewhere a
    # link there had SQLite create a database wherever it led, or write into the file.
    dangling = tmp_path / "elsewhere" / "new.db"
    dangling.parent.mkdir()
    for target in (dangling, victim):
        link = tmp_path / "cellsup-journal.db"
        link.unlink(missing_ok=True)
        link.symlink_to(target)
        with pytest.raises(JournalError) as info:
            Journal(link)
        assert str(info.value).startswith(f"{link}: [JN106] a symbolic link (to {target})")
    assert not dangling.exists() and victim.read_text() == "precious user data"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cellsup-journal.db", "elsewhere", "victim"]
