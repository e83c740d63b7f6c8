"""The time budget of one ``Engine.run()``: an action that never ends, such as
``(while TRUE)``, fires no more rules, so the firing budget cannot stop it; the
engine's watchdog halts CLIPS when the run's seconds are over.

Each hanging run is done in a child process with a hard timeout, so that a
watchdog that fails cannot hang the test suite.
"""
from __future__ import annotations

import inspect
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from engine.clips import Engine
from engine.clips import budget, sandbox

ROOT = Path(__file__).resolve().parents[2]

CHILD = """
import json, sys, time
from engine.clips import Engine
from engine.errors import BudgetError
clp, record, seconds = sys.argv[1], sys.argv[2] == "1", float(sys.argv[3])
engine = Engine(record=record, max_seconds=seconds)
engine.load_rules([clp])
t0 = time.monotonic()
try:
    engine.run()
    out = {"error": None}
except BudgetError as exc:
    out = {"error": str(exc), "rule": exc.rule, "file": exc.file}
out["elapsed"] = time.monotonic() - t0
# the engine is usable again: the halt flag is cleared, the next rules fire
engine.build("(defrule after => (assert (after-ran)))")
out["next"] = engine.run()
out["after"] = [f["__template"] for f in engine.facts("after-ran")]
print(json.dumps(out))
"""


def _child(clp: Path, record: bool, seconds: float) -> dict:
    res = subprocess.run([sys.executable, "-c", CHILD, str(clp), "1" if record else "0", str(seconds)],
                         capture_output=True, text=True, timeout=60, cwd=ROOT,
                         env=dict(os.environ, PYTHONPATH=str(ROOT)))
    assert res.returncode == 0, res.stderr
    return json.loads(res.stdout.strip().splitlines()[-1])


@pytest.mark.parametrize("record", [False, True])
@pytest.mark.parametrize("text", [
    "(defrule r => (while TRUE))",
    "(defrule r => (bind ?n 0) (while TRUE (bind ?n (+ ?n 1))))",
    # a rule set that can call (halt) is recorded in one whole run: (halt) stops
    # the agenda, not the action, so the while still spins
    "(deffunction halt-later () (halt))\n(defrule r => (halt-later) (while TRUE))",
], ids=["bare", "counting", "halt-capable"])
def test_an_action_that_never_ends_is_stopped_at_the_time_budget(tmp_path, record, text):
    clp = tmp_path / "spin.clp"
    clp.write_text(text + "\n")
    out = _child(clp, record, 1.0)
    assert out["error"] is not None, out
    assert out["rule"] == "r" and out["file"] == str(clp), out
    assert "time budget" in out["error"] and "'r'" in out["error"] and str(clp) in out["error"]
    assert 1.0 <= out["elapsed"] < 1.0 + 1.5, out  # the budget, plus a margin for a busy machine
    assert out["next"] == 1 and out["after"] == ["after-ran"], out


def test_a_run_within_its_time_budget_is_unchanged(tmp_path):
    clp = tmp_path / "count.clp"
    clp.write_text("(deffacts t (tick 0))\n"
                   "(defrule count ?f <- (tick ?n&:(< ?n 50)) => (retract ?f) (assert (tick (+ ?n 1))))\n")
    for record in (False, True):
        engine = Engine(record=record, max_seconds=5.0)
        engine.load_rules([clp])
        assert engine.run() == 50
        assert [f["implied"] for f in engine.facts("tick")] == [[50]]


def test_the_default_time_budget_is_the_guardian_run_budget():
    assert Engine(record=False).max_seconds == budget.RUN_SECONDS
    assert inspect.signature(sandbox.guarded).parameters["run_seconds"].default == budget.RUN_SECONDS


def test_no_time_budget_means_no_watchdog(tmp_path):
    engine = Engine(record=False, max_seconds=None)
    engine.build("(defrule r => (assert (done)))")
    assert engine.run() == 1


SHELL_CHILD = """
import io, sys
from engine.clips import Engine
from engine.clips.shell import Shell
out = io.StringIO()
Shell(Engine(record=False, max_seconds=1.0), out=out).loop(io.StringIO(
    "(defrule r => (while TRUE))\\n(run)\\n(+ 1 2)\\n"))
print(out.getvalue())
"""


def test_the_shell_run_of_a_rule_that_never_ends_is_stopped_and_the_shell_goes_on():
    res = subprocess.run([sys.executable, "-c", SHELL_CHILD], capture_output=True, text=True, timeout=60,
                         cwd=ROOT, env=dict(os.environ, PYTHONPATH=str(ROOT)))
    assert res.returncode == 0, res.stderr
    assert "time budget" in res.stdout and "'r'" in res.stdout, res.stdout
    assert "3" in res.stdout.split("time budget", 1)[1], res.stdout  # the next input is answered


def test_a_crash_in_kb_shell_on_untrusted_files_is_a_fault_of_the_files(tmp_path):
    """A recursion whose base case never holds passes the static check and
    overflows CLIPS's C stack when the rule runs: the shell runs under the
    guardian, which reports the crash as KB310 naming the file, and exits 1."""
    clp = tmp_path / "boom.clp"
    clp.write_text("(deffunction deeper (?n) (if (> ?n -1) then (+ 1 (deeper (+ ?n 1))) else 0))\n"
                   "(defrule boom (go) => (deeper 0))\n")
    res = subprocess.run([sys.executable, "-m", "engine", "kb", "shell", str(clp)], input="(+ 1 2)\n(assert (go))\n(run)\n",
                         capture_output=True, text=True, timeout=120, cwd=tmp_path,
                         env=dict(os.environ, PYTHONPATH=str(ROOT)))
    assert res.returncode == 1, (res.stdout, res.stderr)
    assert f"{clp}: [KB310]" in res.stderr and "segmentation fault" in res.stderr, res.stderr
    assert "the shell stopped" in res.stderr and "Traceback" not in res.stderr, res.stderr
    assert res.stdout.splitlines()[0] == "3"  # what came before the crash was answered


def test_kb_shell_on_good_files_is_unchanged_by_the_guardian(tmp_path):
    clp = tmp_path / "good.clp"
    clp.write_text("(defrule hello (go) => (printout t \"hello\" crlf))\n")
    res = subprocess.run([sys.executable, "-m", "engine", "kb", "shell", str(clp)], input="(assert (go))\n(run)\n",
                         capture_output=True, text=True, timeout=120, cwd=tmp_path,
                         env=dict(os.environ, PYTHONPATH=str(ROOT)))
    assert res.returncode == 0, res.stderr
    assert "hello" in res.stdout and res.stderr == "", res.stderr


FORK_CHILD = """
import os, sys
from engine.clips import Engine
from engine.errors import BudgetError
Engine(record=False).run()          # the parent's watchdog thread is started
pid = os.fork()
if pid == 0:
    import signal
    signal.alarm(10)                 # dies anyway should the watchdog fail
    engine = Engine(record=False, max_seconds=0.5)
    engine.build("(defrule r => (while TRUE))")
    try:
        engine.run()
    except BudgetError:
        os._exit(7)
    os._exit(0)
_, status = os.waitpid(pid, 0)
print(os.waitstatus_to_exitcode(status))
"""


def test_a_forked_child_has_its_own_watchdog():
    res = subprocess.run([sys.executable, "-c", FORK_CHILD], capture_output=True, text=True, timeout=60,
                         cwd=ROOT, env=dict(os.environ, PYTHONPATH=str(ROOT)))
    assert res.returncode == 0 and res.stdout.strip() == "7", (res.stdout, res.stderr)


MEMORY_CHILD = """
import json, resource, sys
resource.setrlimit(resource.RLIMIT_AS, (3 * 2**30, 3 * 2**30))   # a budget that fails cannot take the host
from engine.clips import Engine
from engine.errors import BudgetError
clp, record = sys.argv[1], sys.argv[2] == "1"
engine = Engine(record=record, max_memory_mib=64)
engine.load_rules([clp])
out = []
for _ in range(2):
    try:
        engine.run()
        out.append(None)
    except BudgetError as exc:
        out.append([str(exc), exc.rule, exc.file])
engine.build("(defrule after => (assert (after-ran)))")
print(json.dumps({"stops": out, "next": engine.run()}))
"""


@pytest.mark.parametrize("record", [False, True])
def test_a_run_that_fills_the_memory_is_stopped_by_its_memory_budget_naming_the_rule(record, tmp_path):
    """Doubling a string or a multifield in a loop, with allowed functions only:
    the watchdog reads CLIPS's memory while the run goes on and halts it past
    the budget, naming the rule and its file; the engine stays usable."""
    clp = tmp_path / "grow.clp"
    clp.write_text('(defrule zz-grow => (bind ?s "xxxxxxxxxxxxxxxx") (loop-for-count (?i 1 40) do '
                   '(bind ?s (str-cat ?s ?s))))\n'
                   '(defrule zz-many => (bind ?m (create$ a)) (loop-for-count (?i 1 40) do '
                   '(bind ?m (create$ ?m ?m))))\n')
    res = subprocess.run([sys.executable, "-c", MEMORY_CHILD, str(clp), "1" if record else "0"],
                         capture_output=True, text=True, timeout=120, cwd=ROOT,
                         env=dict(os.environ, PYTHONPATH=str(ROOT)))
    assert res.returncode == 0, res.stderr[-2000:]
    out = json.loads(res.stdout.strip().splitlines()[-1])
    assert sorted(stop[1] for stop in out["stops"]) == ["zz-grow", "zz-many"], out
    for message, _, file in out["stops"]:
        assert file == str(clp) and "64 MiB of memory, its memory budget" in message
    assert out["next"] == 1


def test_the_memory_budget_is_on_by_default_and_can_be_changed():
    assert Engine(record=False).max_memory_mib == budget.RUN_MEMORY_MIB
    assert Engine(record=False, max_memory_mib=None).max_memory_mib is None


MATCH_CHILD = """
import json, sys
from engine.clips import Engine
from engine.errors import BudgetError
clp = sys.argv[1]
engine = Engine(max_seconds=1)
engine.load_rules([clp])
out = []
for call in (lambda: engine.assert_string("(zz-go)"), engine.reset):
    try:
        call()
        out.append(None)
    except BudgetError as exc:
        out.append(str(exc))
engine.build("(defrule after => (assert (after-ran)))")
print(json.dumps({"stops": out, "next": engine.run()}))
"""


def test_conditions_that_never_end_are_stopped_in_asserts_and_resets_from_python(tmp_path):
    """A test CE that spins runs while a fact asserted from Python is matched, or
    at a reset, outside any run: the time budget holds there too (red team: it
    hung cellsup run for ever; a second reset that differs from the first hung
    kb shell)."""
    clp = tmp_path / "spin.clp"
    clp.write_text("(defglobal ?*zz-g* = (set-reset-globals FALSE))\n(defglobal ?*zz-n* = 0)\n"
                   "(deffunction zz-spin () (while TRUE (bind ?x 1)) TRUE)\n"
                   "(defrule zz-r (zz-go) (test (zz-spin)) => )\n"
                   "(deffacts zz-a (zz-count (bind ?*zz-n* (+ ?*zz-n* 1))))\n"
                   "(deffacts zz-b (zz-bomb (if (> ?*zz-n* 1) then (zz-spin) else 0)))\n")
    res = subprocess.run([sys.executable, "-c", MATCH_CHILD, str(clp)], capture_output=True, text=True,
                         timeout=60, cwd=ROOT, env=dict(os.environ, PYTHONPATH=str(ROOT)))
    assert res.returncode == 0, res.stderr[-2000:]
    out = json.loads(res.stdout.strip().splitlines()[-1])
    assert all(stop and "match facts" in stop and "after 1 s" in stop for stop in out["stops"]), out
    assert out["next"] == 1
