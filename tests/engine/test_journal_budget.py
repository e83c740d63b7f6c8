"""What one supervised run may write into the journal is bounded in bytes.

Each text of a firing's facts is kept up to 4,096 characters and an event
keeps at most 2,000 firings, but a rule set firing in a loop on a fact of
many long texts still multiplied it into the journal, event after event,
run after run. A run's firing records now stop at a budget of bytes
(``Journal.firing_budget``, 16 MiB by default); the later firings are
counted in one row per event that says why.
"""
from __future__ import annotations

import re
import sqlite3
import subprocess
import sys
from pathlib import Path

from engine.journal import Journal
from engine.journal.store import MAX_RUN_FIRING_BYTES

ROOT = Path(__file__).resolve().parents[2]
PLAN = ROOT / "examples" / "plans" / "pick-and-place.yaml"

#: at a deviation: a fact of eight distinct 64 KiB strings, then 3,000 firings matching it
LOOP = """(defrule zz-mk (deviation) (not (zz-big $?)) =>
  (bind ?s "x") (loop-for-count 16 (bind ?s (str-cat ?s ?s)))
  (assert (zz-big (str-cat a ?s) (str-cat b ?s) (str-cat c ?s) (str-cat d ?s)
                  (str-cat e ?s) (str-cat f ?s) (str-cat g ?s) (str-cat h ?s)))
  (assert (zz-n 0)))
(defrule zz-loop (zz-big $?) ?c <- (zz-n ?n&:(< ?n 3000)) => (retract ?c) (assert (zz-n (+ ?n 1))))
"""


def _firing_rows(path: Path) -> list[tuple]:
    db = sqlite3.connect(path)
    try:
        return db.execute("SELECT run, rule, length(rule) + length(matched) + length(asserted) FROM firings "
                          "ORDER BY id").fetchall()
    finally:
        db.close()


def test_a_rule_set_firing_in_a_loop_cannot_grow_the_journal_past_the_runs_budget(tmp_path):
    clp, journal = tmp_path / "loop.clp", tmp_path / "j.db"
    clp.write_text(LOOP)
    res = subprocess.run([sys.executable, "-m", "engine", "run", str(PLAN), "--provoke", "slippage@transfer",
                          "--rules", str(clp), "--journal", str(journal), "--nominal-runs", "0"],
                         capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert res.returncode == 0 and "recovered" in res.stdout, (res.stdout, res.stderr)
    rows = _firing_rows(journal)
    kept = sum(n for _, rule, n in rows if not rule.startswith("("))
    assert kept <= MAX_RUN_FIRING_BYTES
    cuts = [rule for _, rule, _ in rows if rule.startswith("(")]
    assert cuts and all(r.endswith(f"this run's firing records reached their budget of {MAX_RUN_FIRING_BYTES} "
                                   "bytes)") for r in cuts), cuts
    # without the budget, 2,000 firings of some 33 KB each: 66 MB
    assert journal.stat().st_size < MAX_RUN_FIRING_BYTES + (4 << 20), journal.stat().st_size
    # the journal still explains the run
    event = re.search(r"cellsup explain --event (\d+)", res.stdout).group(1)
    ev = subprocess.run([sys.executable, "-m", "engine", "explain", "--event", event, "--journal", str(journal)],
                        capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert ev.returncode == 0 and "supervisor concluded" in ev.stdout, (ev.stdout[-2000:], ev.stderr)


def test_the_budget_is_per_run_and_counts_what_it_drops(tmp_path):
    path = tmp_path / "j.db"
    j = Journal(path, firing_budget=100_000)
    fact = {"__template": "zz", "__index": 1, "implied": ["y" * 4000]}
    one, two = j.start_run("a"), j.start_run("b")
    for run in (one, one, two):
        j.record("deviation", run=run, firings=[{"rule": "zz-r", "matched": [fact], "asserted": []}] * 20)
    j.close()
    rows = _firing_rows(path)
    size = rows[0][2]
    assert 24 * size <= 100_000 < 25 * size
    # run one: its first event kept whole, its second cut after 4 firings, counted with why
    assert [(r, rule) for r, rule, _ in rows if r == one][20:] == [(one, "zz-r")] * 4 + [
        (one, "(16 more firings not journaled: this run's firing records reached their budget of 100000 bytes)")]
    # run two's budget is its own
    assert [(r, rule) for r, rule, _ in rows if r == two] == [(two, "zz-r")] * 20


#: at a deviation: 50 attributes concluded, each value a 1 MiB symbol (one shared symbol in CLIPS)
CLASSIFY = ("(defrule zz-r (deviation (episode ?e)) =>\n"
            "  (bind ?s \"x\") (loop-for-count 20 (bind ?s (str-cat ?s ?s))) (bind ?v (sym-cat ?s))\n"
            + "".join(f"  (assert (classification (episode ?e) (attribute zz-a{i}) (value ?v) (rule zz-r)"
                      f" (support 100)))\n" for i in range(50)) + ")\n")


def test_what_rules_conclude_is_cut_in_the_diagnosis_record(tmp_path):
    """The diagnosis record kept every attribute a --rules file concluded whole:
    50 values of 1 MiB made a 52.8 MB journal for one deviation."""
    clp, journal = tmp_path / "cls.clp", tmp_path / "j.db"
    clp.write_text(CLASSIFY)
    res = subprocess.run([sys.executable, "-m", "engine", "run", str(PLAN), "--provoke", "slippage@transfer",
                          "--rules", str(clp), "--journal", str(journal), "--nominal-runs", "0"],
                         capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert res.returncode == 0, (res.stdout, res.stderr[-2000:])
    db = sqlite3.connect(journal)
    try:
        longest = db.execute("SELECT max(length(data)) FROM diagnoses").fetchone()[0]
        cut = db.execute("SELECT count(*) FROM diagnoses WHERE data LIKE '%characters)%'").fetchone()[0]
    finally:
        db.close()
    assert longest < 50 * 4200 + 20000 and cut >= 1, (longest, cut)
    assert journal.stat().st_size < 8 << 20, journal.stat().st_size
