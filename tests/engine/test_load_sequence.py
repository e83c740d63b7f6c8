"""The load trial does what the engine's load does, in the same order, and
every file starts in module MAIN.

A rule set cannot make the trial child and the engine disagree: not by
counting resets (the trial resets once, after the last file, as the engine
does), not by a file CLIPS refuses before the one that does the damage (both
load every file), not by a module one file leaves current for the next. Each
case runs ``cellsup`` in a child process, so a crash or memory blow-up that
got through shows as the child's exit status, not as this test's death.
"""
from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

from engine.clips import Engine

ROOT = Path(__file__).resolve().parents[2]


def _cellsup(*args, timeout=120):
    return subprocess.run([sys.executable, "-m", "engine", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, cwd=ROOT)


def _kb_with(tmp_path, files: dict[str, str]) -> Path:
    kb = tmp_path / "kb"
    shutil.copytree(ROOT / "kb", kb, ignore=shutil.ignore_patterns("__pycache__", "*.py"))
    for name, text in files.items():
        (kb / "rules" / name).write_text(text)
    return kb


# a deffacts counts the resets; the second file recurses (segfault) only when
# the count is the one the engine's single reset gives
COUNTING = {
    "zz-a.clp": "(defglobal ?*zz-g* = (set-reset-globals FALSE))\n(defglobal ?*zz-n* = 0)\n"
                "(deffacts zz-a-count (zz-count (bind ?*zz-n* (+ ?*zz-n* 1))))\n",
    "zz-b.clp": "(deffunction zz-deep (?n) (if (> ?n -1) then (+ 1 (zz-deep (+ ?n 1))) else 0))\n"
                "(deffacts zz-b-bomb (zz-bomb (if (= ?*zz-n* 1) then (zz-deep 0) else 0)))\n",
}


def test_a_rule_set_that_counts_resets_is_caught_by_the_trial(tmp_path):
    kb = _kb_with(tmp_path, COUNTING)
    for command in ("check", "load"):
        res = _cellsup("kb", command, kb)
        assert res.returncode == 1, (command, res.returncode, res.stdout, res.stderr)  # not -11: no crash
        assert "[KB310]" in res.stderr and "segmentation fault" in res.stderr, res.stderr
        assert "Traceback" not in res.stderr


def test_a_file_clips_refuses_does_not_hide_the_next_from_the_trial(tmp_path):
    # (multifields: one str-cat may make at most 64 MiB, and is refused past that)
    doubling = ["(defglobal ?*zz-s0* = (create$ " + "x " * 1024 + "))"]
    doubling += [f"(defglobal ?*zz-s{i}* = (create$ ?*zz-s{i - 1}* ?*zz-s{i - 1}*))" for i in range(1, 24)]
    kb = _kb_with(tmp_path, {
        "zz-a.clp": '(deftemplate zz-t (slot s (type INTEGER) (default "x")))\n',  # CLIPS refuses it
        "zz-b.clp": "\n".join(doubling) + "\n",  # 8 G fields while it loads
    })
    res = _cellsup("kb", "check", kb)
    assert res.returncode == 1, (res.returncode, res.stderr)
    # (the doubling is stopped at the first create$ that would make over 64 MiB in one call)
    assert f"{kb / 'rules' / 'zz-b.clp'}:15: [KB310]" in res.stderr and "memory budget" in res.stderr, res.stderr


def test_every_file_starts_in_module_main(tmp_path):
    """A file that ends in another module leaves the next file's templates and
    rules where the check read them, and its diagnostics on itself."""
    kb = _kb_with(tmp_path, {"zz.clp": "(defmodule ZZ)\n"})
    res = _cellsup("kb", "load", kb)
    assert res.returncode == 0, res.stderr
    assert "zz.clp" in res.stdout and "[KB302]" not in res.stderr


def test_rules_of_every_module_are_counted_and_named(tmp_path):
    f = tmp_path / "mods.clp"
    f.write_text("(defrule MAIN::one =>)\n(defmodule ZZ)\n(defrule ZZ::two =>)\n(defrule three =>)\n")
    res = _cellsup("kb", "check", f)
    assert res.returncode == 0 and "3 rules loaded in CLIPS" in res.stdout, res.stdout + res.stderr
    engine = Engine(record=False)
    engine.load_rules([f])
    assert sorted(engine.rules()) == ["one", "three", "two"]
    # a rule outside MAIN is named with its module (another file may define one of the same bare name)
    assert sorted(engine.rules_by_file[str(f)]) == ["ZZ::three", "ZZ::two", "one"]


# The trial child must read what the engine reads: nothing. A reset that reads
# the terminal would take piped input in the child (and recurse only in the engine).
READS_AT_RESET = {
    "zz.clp": "(deffunction zz-deep (?n) (if (> ?n -1) then (+ 1 (zz-deep (+ ?n 1))) else 0))\n"
              "(deffacts zz-bomb (zz-bomb (if (eq (readline) EOF) then (zz-deep 0) else 0)))\n",
}


def test_reading_the_terminal_at_reset_or_load_is_refused_not_a_crash(tmp_path):
    kb = _kb_with(tmp_path, READS_AT_RESET)
    res = subprocess.run([sys.executable, "-m", "engine", "kb", "check", str(kb / "rules" / "zz.clp")],
                         input="hello\n", capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert res.returncode == 1, (res.returncode, res.stderr)  # not 139 (a segfault)
    assert "zz.clp:2: [KB404] unsafe call to 'readline'" in res.stderr, res.stderr
    (kb / "rules" / "zz.clp").write_text("(defglobal ?*zz-line* = (readline))\n")
    res = subprocess.run([sys.executable, "-m", "engine", "kb", "check", str(kb / "rules" / "zz.clp")],
                         input="hello\n", capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert "zz.clp:1: [KB404] unsafe call to 'readline'" in res.stderr, res.stderr

