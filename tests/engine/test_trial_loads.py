"""Rule sets that pass the static check but crash, exhaust or hang CLIPS only
once the knowledge base's own facts (taxonomy nodes, causal links) are in:
the load trial asserts those facts as the engine does, so the fault is a
``KB310`` naming the right file, through ``kb check``, ``kb load``,
``cellsup run --rules`` and the API. Also: the guardian learns the rule files
before they load, times loads, and cannot be fed forged notes by a path."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from engine import guardian
from engine.clips import Engine, LoadBudget, sandbox
from engine.errors import ClipsError
from kb.loader import load_kb

ROOT = Path(__file__).resolve().parents[2]
PLAN = ROOT / "examples" / "plans" / "pick-and-place.yaml"

RECURSE = """(deffunction r (?n) (+ 1 (r (+ ?n 1))))
(defrule go (taxonomy-node (name ?x)) (test (> (r 0) 0)) =>)
"""
JOIN = "(defrule boom " + " ".join(f"(taxonomy-node (name ?{v}))" for v in "abcdef") + " =>)\n"
SPIN = """(deffunction spin () (while TRUE do (bind ?x 1)) FALSE)
(defrule hang (taxonomy-node (name ?a)) (test (spin)) =>)
"""


def _cellsup(*args, timeout=120):
    return subprocess.run([sys.executable, "-m", "engine", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, cwd=ROOT)


def _kb_with(tmp_path, name, text) -> Path:
    kb = tmp_path / "kb"
    shutil.copytree(ROOT / "kb", kb, ignore=shutil.ignore_patterns("__pycache__", "*.py"))
    (kb / "rules" / name).write_text(text)
    return kb


@pytest.mark.parametrize("command", ["check", "load"])
def test_a_rule_over_the_kb_facts_that_exhausts_clips_is_named(tmp_path, command):
    kb = _kb_with(tmp_path, "zz-join.clp", JOIN)
    res = _cellsup("kb", command, kb)
    assert res.returncode == 1, res.stdout + res.stderr
    assert f"{kb / 'rules' / 'zz-join.clp'}: [KB310]" in res.stderr
    assert "memory budget" in res.stderr and "Traceback" not in res.stderr


def test_recursion_is_refused_before_clips_sees_it(tmp_path):
    a, b = tmp_path / "a.clp", tmp_path / "b.clp"
    a.write_text(RECURSE)
    res = _cellsup("kb", "check", a)
    assert res.returncode == 1 and f"{a}:1: [KB407]" in res.stderr, res.stderr
    # through two files: f in one calls g of the other, which calls f
    a.write_text("(deffunction g (?n))\n(deffunction f (?n) (g ?n))\n")
    b.write_text("(deffunction g (?n) (f ?n))\n")
    engine = Engine(record=False)
    with pytest.raises(ClipsError) as err:
        engine.load_rules([a, b])
    assert "KB407" in {d.code for d in err.value.diagnostics}
    # handlers that send themselves their own message
    a.write_text("(defclass C (is-a USER))\n(defmessage-handler C go () (send ?self go))\n")
    res = _cellsup("kb", "check", a)
    assert res.returncode == 1 and "[KB407] recursive message 'go'" in res.stderr, res.stderr


def test_a_lone_file_over_the_builtin_kb_is_tried_with_its_facts(tmp_path):
    f = tmp_path / "join.clp"
    f.write_text(JOIN)
    res = _cellsup("kb", "check", f)
    assert res.returncode == 1 and f"{f}: [KB310]" in res.stderr and "memory budget" in res.stderr, res.stderr


@pytest.mark.slow
def test_run_rules_names_the_file_that_fails_with_the_kb_facts(tmp_path):
    f = tmp_path / "join.clp"
    f.write_text(JOIN)
    res = _cellsup("run", PLAN, "--rules", f, "--nominal-runs", "0", "--journal", tmp_path / "j.db")
    assert res.returncode == 1, res.stdout + res.stderr
    assert f"{f}: [KB310]" in res.stderr and "learned-transfer" not in res.stderr


def test_api_load_trial_times_a_hang_over_the_kb_facts(tmp_path):
    f = tmp_path / "spin.clp"
    f.write_text(SPIN)
    engine = Engine(load_kb(), record=False, load_budget=LoadBudget(seconds=2))
    with pytest.raises(ClipsError) as err:
        engine.load_rules([f])
    (d,) = err.value.diagnostics
    assert d.code == "KB310" and d.path == str(f) and "time budget of 2 s" in d.message
    assert str(f) not in map(str, engine.files)  # nothing was loaded


def test_nested_literal_loops_multiply(tmp_path):
    f = tmp_path / "loops.clp"
    f.write_text("(deffunction spin () (loop-for-count (?i 1 10000000) do "
                 "(loop-for-count (?j 1 10000000) do (bind ?x 1))) FALSE)\n")
    res = _cellsup("kb", "check", f)
    assert res.returncode == 1 and "[KB401]" in res.stderr and "inside loops of" in res.stderr, res.stderr
    f.write_text("(deffunction ok () (loop-for-count (?i 1 1000) do (loop-for-count (?j 1 1000) do "
                 "(bind ?x 1))) FALSE)\n")
    assert _cellsup("kb", "check", f).returncode == 0


def _guarded_load(path: str) -> None:  # runs in a child interpreter
    engine = Engine(load_kb(), record=False, load_budget=None)  # no trial: the real load fails
    engine.load_rules([path])


def test_guardian_blames_the_file_that_exhausted_clips_during_its_load(tmp_path):
    f = tmp_path / "join.clp"
    f.write_text(JOIN)
    code = ("import sys; from engine.clips import sandbox; from tests.engine.test_trial_loads import "
            "_guarded_load; sys.exit(sandbox.guarded(lambda: _guarded_load(sys.argv[1]), memory_mib=512))")
    res = subprocess.run([sys.executable, "-c", code, str(f)], capture_output=True, text=True, timeout=120,
                         cwd=ROOT)
    assert res.returncode == 1, res.stderr
    assert res.stderr.startswith(f"{f}: [KB310]"), res.stderr


def test_guardian_times_a_load(tmp_path):
    def hang():
        guardian.load_started()
        import time
        time.sleep(30)
        return 0

    assert sandbox.guarded(hang, load_seconds=1) == 1


def test_a_path_cannot_forge_guardian_notes():
    def body():
        guardian.note_files(["/tmp/x\nX oops\nR\n.clp"])
        return 3

    assert sandbox.guarded(body, run_seconds=1) == 3


def test_guarded_child_has_a_memory_budget():
    def grow():
        try:
            bytearray(600 * 2**20)
        except MemoryError:
            return 7
        return 0

    assert sandbox.guarded(grow, memory_mib=256) == 7


@pytest.mark.skipif(not hasattr(os, "link"), reason="no hard links here")
def test_a_hard_link_is_refused_unread(tmp_path):
    outside = tmp_path / "secret.txt"
    outside.write_text("top-secret-token\n")
    (tmp_path / "kb" / "rules").mkdir(parents=True)
    link = tmp_path / "kb" / "rules" / "leak.clp"
    os.link(outside, link)
    res = _cellsup("kb", "check", link)
    assert res.returncode == 1 and "[KB307]" in res.stderr and "hard links" in res.stderr
    assert "top-secret-token" not in res.stdout + res.stderr


def test_a_loop_of_links_in_a_kb_folder_is_a_diagnostic(tmp_path):
    kb = _kb_with(tmp_path, "00-x.clp", "")
    (kb / "rules" / "00-x.clp").unlink()
    (kb / "rules" / "zz-loop.clp").symlink_to("zz-loop.clp")
    res = _cellsup("kb", "check", kb)
    assert res.returncode == 1 and "[KB307]" in res.stderr and "Traceback" not in res.stderr, res.stderr


@pytest.mark.slow
def test_a_long_file_of_many_constructs_loads_in_memory_of_its_own_size(tmp_path):
    """Each construct goes to CLIPS on its own with its line base, not after the
    empty lines above it (which made memory grow as constructs x lines)."""
    import resource

    f = tmp_path / "long.clp"
    f.write_text("\n" * 1_000_000 + "(deffacts a)\n" * 1000 + "(defrule r (nothing (y 1)) =>)\n")

    def cap():  # 1 GiB of address space: the old pieces alone took 1 GB
        resource.setrlimit(resource.RLIMIT_AS, (2**30, 2**30))

    res = subprocess.run([sys.executable, "-m", "engine", "kb", "check", str(f)], capture_output=True,
                         text=True, timeout=120, cwd=ROOT, preexec_fn=cap)
    assert res.returncode == 1 and "MemoryError" not in res.stderr, res.stderr
    # CLIPS's own word on the last construct keeps the file's line number
    assert f"{f}:1001001: [KB3" in res.stderr, res.stderr


@pytest.mark.parametrize("command", ["check", "load"])
def test_a_reset_fault_names_the_file_of_the_function_that_was_running(tmp_path, command):
    """A counter one file's deffacts raise and another file's deffacts read (the
    reset-counting attack): the trial resets as the engine does and crashes,
    and the fault names the file whose function was running, not the last file
    of the KB (a built-in one)."""
    kb = _kb_with(tmp_path, "04-zz-a.clp", "(defglobal ?*zz-g* = (set-reset-globals FALSE))\n"
                                          "(defglobal ?*zz-n* = 0)\n"
                                          "(deffacts zz-a-count (zz-count (bind ?*zz-n* (+ ?*zz-n* 1))))\n")
    (kb / "rules" / "05-zz-b.clp").write_text(
        "(deffunction zz-deep (?n) (if (> ?n -1) then (+ 1 (zz-deep (+ ?n 1))) else 0))\n"
        "(deffacts zz-b-bomb (zz-bomb (if (= ?*zz-n* 1) then (zz-deep 0) else 0)))\n")
    res = _cellsup("kb", command, kb)
    assert res.returncode == 1, res.stdout + res.stderr
    assert f"{kb / 'rules' / '05-zz-b.clp'}: [KB310]" in res.stderr, res.stderr
    assert "in function 'zz-deep' of this file" in res.stderr and "segmentation fault" in res.stderr
