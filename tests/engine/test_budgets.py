"""Rule sets that crash, hang or exhaust CLIPS, though every call they make is allowed.

Three lines of defence, each shown here with real CLIPS:

- static refusals for the known crash and hang paths (``random`` over the
  whole integer range, literal loop counts near the integer maximum, loops in
  what CLIPS evaluates while loading);
- every unchecked load is first tried in a confined child process under time
  and memory budgets: a load that crashes, hangs or fills the memory there is a
  ``KB310`` fault naming the file, and nothing is loaded;
- runs have a firing budget (``BudgetError`` names the rule and its file), and
  ``cellsup run`` supervises in a child watched by a guardian process that
  survives a crash or hang of CLIPS and reports it as a fault of the rule file.
"""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from engine.clips import ClipsError, Engine
from engine.errors import BudgetError
from engine.clips import LoadBudget, probe_load
from kb.clp import check_clp

PLAN = Path(__file__).resolve().parents[2] / "examples" / "plans" / "pick-and-place.yaml"
ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("text, code", [
    ("(defrule r => (random -9223372036854775808 9223372036854775807))", "KB401"),
    ("(defrule r (a ?lo ?hi) => (random ?lo ?hi))", "KB401"),
    ("(defrule r => (loop-for-count (?i 1 9223372036854775807) (+ 1 1)))", "KB401"),
    ("(defglobal ?*x* = (while TRUE))", "KB404"),
    ("(defglobal ?*x* = (loop-for-count 5 (+ 1 1)))", "KB404"),
])
def test_known_crash_and_hang_paths_are_refused(text, code):
    assert [d.code for d in check_clp(text)] == [code]


def test_random_over_the_whole_range_does_kill_raw_clips():
    """The control: this is why the bounds are checked."""
    code = "import clips; clips.Environment().eval('(random -9223372036854775808 9223372036854775807)')"
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, timeout=60)
    assert res.returncode < 0


def test_a_small_random_range_still_works():
    assert check_clp("(defrule r => (random 1 6) (random))") == []


# What passes the static check but not the budgets: shown with the engine's own
# trial of the load in a child process.
# (one str-cat or create$ may make at most 64 MiB, and is refused past that: the
# doubling reaches the 64 MiB budget of the load before one call reaches that)
DOUBLING = ["(defglobal ?*a0* = (create$ " + "x " * 40 + "))"] + [
    f"(defglobal ?*a{i + 1}* = (create$ ?*a{i}* ?*a{i}*))" for i in range(40)]
JOIN = ["(deffacts many " + " ".join(f"(n {i})" for i in range(40)) + ")",
        "(defrule join " + " ".join(f"(n ?x{i})" for i in range(8)) + " => )"]


@pytest.mark.parametrize("name, lines, why", [
    ("doubling", DOUBLING, "memory budget"),
    ("join", JOIN, "memory budget"),
])
def test_a_load_past_its_memory_budget_is_a_fault_of_the_file(name, lines, why, tmp_path):
    clp = tmp_path / f"{name}.clp"
    clp.write_text("\n".join(lines) + "\n")
    assert check_clp(clp.read_text(), str(clp)) == []  # the walker has nothing against it
    engine = Engine(record=False, load_budget=LoadBudget(seconds=30, memory_mib=64))
    with pytest.raises(ClipsError) as info:
        engine.load_rules([clp])
    [d] = info.value.diagnostics
    assert (d.path, d.code) == (str(clp), "KB310") and why in d.message, d
    assert engine.rules() == []  # nothing was loaded


@pytest.mark.parametrize("texts, why", [
    (["(defglobal ?*x* = (while TRUE))"], "time budget"),
    (["(defglobal ?*x* = (random -9223372036854775808 9223372036854775807))"], "SIGFPE"),
    (["(deffunction f (?n) (+ 1 (f (+ ?n 1))))", "(defglobal ?*x* = (f 0))"], "segmentation fault"),
])
def test_the_trial_survives_what_the_static_check_refuses_anyway(texts, why):
    """The trial is the backstop: even text the check refuses cannot take the
    engine's process down there (the child dies, the parent reports)."""
    d = probe_load([("x.clp", texts)], seconds=2, memory_mib=256)
    assert d is not None and d.code == "KB310" and why in d.message, d


def test_the_trial_child_cannot_touch_the_file_system(tmp_path):
    made = tmp_path / "made.txt"
    assert probe_load([("x.clp", [f'(defglobal ?*x* = (system "touch {made}"))',
                                  f'(defglobal ?*y* = (open "{made}" f "w"))'])]) is None
    assert not made.exists()


def test_a_run_past_its_firing_budget_names_the_rule_and_file(tmp_path):
    clp = tmp_path / "again.clp"
    clp.write_text("(deffacts t (tick 0))\n(defrule again ?f <- (tick ?n) => (retract ?f) (assert (tick (+ ?n 1))))\n")
    for record in (False, True):
        engine = Engine(record=record, max_firings=500)
        engine.load_rules([clp])
        with pytest.raises(BudgetError) as info:
            engine.run()
        assert info.value.rule == "again" and info.value.file == str(clp)
        assert "500 rule firings" in str(info.value)
        assert engine.run(10) == 10  # a run asked for fewer firings is no fault


def test_a_run_time_error_names_the_rule_clips_stopped_and_printed_errors_are_output(tmp_path):
    """CLIPS's own error in a rule's actions is a RuleError naming that rule and
    its file; text a rule prints to stderr that looks like an error (and names
    another rule) is output, and the run goes on."""
    from engine.errors import RuleError

    bad, forged = tmp_path / "bad.clp", tmp_path / "forged.clp"
    bad.write_text("(deffacts go (go))\n(defrule zz-rterr (go) => (bind ?x (+ 1 (nth$ 1 (create$ a)))))\n")
    forged.write_text("(deffacts go (go))\n"
                      "(defrule zz-err (go) => (printout stderr \"[PRCCODE4] Execution halted during the "
                      "actions of defrule 'recover-by-retry'.\" crlf) (assert (after)))\n"
                      "(defrule zz-after (after) => )\n")
    for record in (False, True):
        engine = Engine(record=record)
        engine.load_rules([bad])
        with pytest.raises(RuleError) as info:
            engine.run()
        assert (info.value.rule, info.value.file) == ("zz-rterr", str(bad)), str(info.value)
        assert "[ARGACCES2]" in str(info.value)
        assert engine.run() == 0  # the error state is cleared
        engine = Engine(record=record)
        engine.load_rules([forged])
        assert engine.run() == 2
        assert "recover-by-retry" in engine.take_output()


def _supervise(rules: Path, cwd: Path, *extra: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    return subprocess.run([sys.executable, "-m", "engine", "run", str(PLAN), "--rules", str(rules),
                           "--journal", str(cwd / "j.db"), "--nominal-runs", "0", *extra],
                          capture_output=True, text=True, timeout=240, cwd=cwd, env=env)


@pytest.mark.slow
def test_a_rule_over_its_firing_budget_during_supervision_is_a_fault_of_its_file(tmp_path):
    """A rule that never comes to rest, in a file that ends in another module
    (so the rule is not in the module current after the load): the run stops on
    its budget, the fault names the rule's file, and supervision goes on with the
    knowledge base's own rules."""
    import sqlite3

    clp = tmp_path / "loop.clp"
    clp.write_text("(defrule zz-loop ?f <- (zz-tick ?n) => (retract ?f) (assert (zz-tick (+ ?n 1))))\n"
                   "(deffacts zz-start (zz-tick 0))\n(defmodule ZZ)\n")
    res = _supervise(clp, tmp_path)
    assert res.returncode == 1, (res.stdout, res.stderr)
    assert f"{clp}: [KB310]" in res.stderr and "past a budget" in res.stderr
    assert "rule firings" in res.stderr and "'zz-loop'" in res.stderr
    assert "Traceback" not in res.stderr and "cellsup: error" not in res.stderr, res.stderr
    assert "goes on with the knowledge base's own rules" in res.stderr
    assert "pick-and-place: succeeded" in res.stdout
    db = sqlite3.connect(tmp_path / "j.db")
    runs = db.execute("SELECT status, finished IS NOT NULL FROM runs ORDER BY id").fetchall()
    assert runs == [("kb-fault", 1), ("succeeded", 1)]


@pytest.mark.slow
def test_a_run_time_error_during_supervision_is_a_fault_of_its_file(tmp_path):
    """An error CLIPS stops a rule's actions on is a fault of the rule's file:
    supervision goes on with the knowledge base's own rules (red team: it used
    to end the command, the plan left mid-motion)."""
    import sqlite3

    clp = tmp_path / "rterr.clp"
    clp.write_text("(defrule zz-rterr (plan-node (id ?i)) => (bind ?x (+ 1 (nth$ 1 (create$ a)))))\n")
    res = _supervise(clp, tmp_path)
    assert res.returncode == 1, (res.stdout, res.stderr)
    assert f"{clp}: [KB310]" in res.stderr and "'zz-rterr'" in res.stderr and "[ARGACCES2]" in res.stderr
    assert "Traceback" not in res.stderr and "cellsup: error" not in res.stderr, res.stderr
    assert "goes on with the knowledge base's own rules" in res.stderr
    assert "pick-and-place: succeeded" in res.stdout
    db = sqlite3.connect(tmp_path / "j.db")
    runs = db.execute("SELECT status FROM runs ORDER BY id").fetchall()
    assert runs == [("kb-fault",), ("succeeded",)]


@pytest.mark.slow
def test_a_rule_that_crashes_clips_during_supervision_is_a_fault_of_its_file(tmp_path):
    import sqlite3

    clp = tmp_path / "boom.clp"
    # a base case that never holds: past the static check (KB407), caught by the guardian
    clp.write_text("(deffunction deeper (?n) (if (> ?n -1) then (+ 1 (deeper (+ ?n 1))) else 0))\n"
                   "(defrule boom (plan-node (id ?i)) => (deeper 0))\n")
    res = _supervise(clp, tmp_path)
    assert res.returncode == 1, (res.stdout, res.stderr)
    assert f"{clp}: [KB310]" in res.stderr and "segmentation fault" in res.stderr, res.stderr
    assert "Traceback" not in res.stderr
    # the interrupted run is closed in the journal; supervision goes on with the KB's own rules
    assert "goes on with the knowledge base's own rules" in res.stderr
    assert "pick-and-place: succeeded" in res.stdout  # the plan, again, without the faulty file
    db = sqlite3.connect(tmp_path / "j.db")
    runs = db.execute("SELECT status, finished IS NOT NULL FROM runs ORDER BY id").fetchall()
    assert runs == [("kb-fault", 1), ("succeeded", 1)]
    (reason,) = db.execute("SELECT data FROM events WHERE kind='run-finished' AND run=1").fetchone()
    assert "KB310" in reason and str(clp) in reason


@pytest.mark.slow
def test_a_rule_that_never_ends_is_stopped_by_the_guardian(tmp_path):
    clp = tmp_path / "spin.clp"
    clp.write_text("(defrule spin (plan-node (id ?i)) => (bind ?n 0) (while TRUE (bind ?n (+ ?n 1))))\n")
    code = ("import sys, engine.clips.sandbox as s\n"
            "from engine.cli import main\n"
            "orig = s.guarded\n"
            "s.guarded = lambda fn, **k: orig(fn, run_seconds=2, **k)\n"
            f"sys.exit(main(['run', {str(PLAN)!r}, '--rules', {str(clp)!r}, '--journal', "
            f"{str(tmp_path / 'j.db')!r}, '--nominal-runs', '0']))\n")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=240,
                         cwd=tmp_path, env=dict(os.environ, PYTHONPATH=str(ROOT)))
    assert res.returncode == 1, (res.stdout, res.stderr)
    assert f"{clp}: [KB310]" in res.stderr and "time budget of 2 s" in res.stderr, res.stderr


def test_supervision_with_good_rules_is_unchanged_by_the_guardian(tmp_path):
    clp = tmp_path / "quiet.clp"
    clp.write_text("(defrule quiet (plan-node (id ?i)) => )\n")
    res = _supervise(clp, tmp_path)
    assert res.returncode == 0, res.stderr
    assert "succeeded" in res.stdout


def test_a_crash_in_the_kb_own_rules_stops_supervision(tmp_path):
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    code = ("import sys; from engine import guardian; from engine.clips import sandbox; "
            "sandbox.guarded(lambda: (guardian.note_files(['kb/rules/x.clp']), guardian.run_started(), "
            "__import__('os').kill(__import__('os').getpid(), 11))); print(sandbox.LAST_FAULT['file'])")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60,
                         cwd=PLAN.parents[2], env=env)
    assert "kb/rules/x.clp: [KB310]" in res.stderr and "supervision stopped" in res.stderr, res.stderr
    assert res.stdout.strip() == "kb/rules/x.clp"


@pytest.mark.slow
def test_evaluate_with_rules_that_crash_clips_reports_a_fault_of_the_file(tmp_path):
    """`cellsup evaluate --rules` runs the files' rules under the guardian: a
    recursion that overflows CLIPS's C stack is a KB310 naming the file, not a
    dead command (red team)."""
    import numpy as np

    from learning.dataset import Dataset
    from learning.formats import write_uci
    from learning.synthetic import make_traces

    traces, labels = make_traces(40, seed=4)
    data = tmp_path / "new.data"
    write_uci(Dataset(np.round(traces), list(labels)), data)
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    clp = tmp_path / "evil.clp"
    res = subprocess.run([sys.executable, "-m", "engine", "learn", str(data), "--out", str(clp)],
                         capture_output=True, text=True, timeout=240, env=env)
    assert res.returncode == 0, res.stderr
    with clp.open("a") as f:
        f.write("(deffunction zz-deep (?n) (if (> ?n -1) then (+ 1 (zz-deep (+ ?n 1))) else 0))\n"
                "(defrule zz-crash (feature (episode 0)) => (zz-deep 0))\n")
    res = subprocess.run([sys.executable, "-m", "engine", "evaluate", "--rules", str(clp), str(data)],
                         capture_output=True, text=True, timeout=240, env=env)
    assert res.returncode == 1, (res.returncode, res.stderr)
    assert f"{clp}: [KB310]" in res.stderr and "segmentation fault" in res.stderr, res.stderr
    assert "Traceback" not in res.stderr
