"""The holes around the static walker, attacked through every way in.

CLIPS's ``load`` recovers from a construct it cannot parse by scanning on for
the next ``(`` and construct keyword, even inside the broken construct, and
runs what it finds there. The ``recovery-*`` files of ``tests/kb/attacks/``
hide a ``defglobal`` (or a ``deftemplate`` with a slot default) that way in each
place the issue names: a rule's conditions, a deffunction's parameters, a
defmodule export list, a defclass role, a defgeneric, a slot facet, deffacts
data. Each must be refused (``KB405``) by ``kb check``, ``kb load``, ``kb
shell``, ``cellsup run --rules`` and the Python API, with the folder unchanged;
:mod:`tests.kb.test_attack_clpsafe` shows the same files do run their command
in raw CLIPS. Then the other holes of the issue: a refused file is never
loaded to collect CLIPS's messages, nor is a sibling checked with it, a file
swapped after the check is not what CLIPS loads, FIFOs and links leaving the
folder are refused unread.
"""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import clips
import pytest

from engine.clips import ClipsError, Engine
from kb.clpsafe import check_clp

from .test_attack_clpsafe import ATTACKS, _cellsup, _snapshot, _stage

RECOVERY = sorted(p.stem for p in ATTACKS.glob("recovery-*.clp"))
PLAN = Path(__file__).resolve().parents[2] / "examples" / "plans"


def test_every_construct_kind_of_the_issue_is_attacked():
    for needed in ("rule-pattern", "deffunction-params", "defmodule-export", "defclass-role",
                   "defgeneric", "slot-facet"):
        assert f"recovery-{needed}" in RECOVERY


@pytest.mark.parametrize("name", RECOVERY)
def test_python_api_refuses_the_recovery_attack(name, tmp_path):
    work = tmp_path / "work"
    clp, (code, line, keyword) = _stage(name, work)
    before = _snapshot(work)
    engine = Engine(record=False)
    with pytest.raises(ClipsError) as info:
        engine.load_rules([clp])
    assert any(d.code == code and d.line == line and f"'{keyword}'" in d.message
               for d in info.value.diagnostics), info.value.diagnostics
    with pytest.raises(ClipsError):
        engine.build(clp.read_text().split("\n", 3)[-1])
    assert _snapshot(work) == before


@pytest.mark.parametrize("name", RECOVERY)
def test_run_rules_refuses_the_recovery_attack(name, tmp_path):
    work = tmp_path / "work"
    clp, (code, line, _) = _stage(name, work)
    before = _snapshot(work)
    plan = next(iter(sorted(PLAN.glob("*.yaml"))))
    res = _cellsup("run", str(plan), "--rules", str(clp), "--journal", str(tmp_path / "j.db"), cwd=work)
    assert res.returncode == 1 and "Traceback" not in res.stderr, res.stderr
    assert f"{clp}:{line}: [{code}]" in res.stderr
    assert _snapshot(work) == before


def test_shell_refuses_a_recovery_attack_typed_in(tmp_path):
    made = tmp_path / "made.txt"
    typed = f'(deffunction f (?a 1 (defglobal ?*x* = (system "touch {made}"))) ?a)\n'
    res = _cellsup("kb", "shell", stdin=typed, cwd=tmp_path)
    assert "[KB405]" in res.stdout + res.stderr
    assert not made.exists()


def test_kb_check_never_loads_a_file_with_a_syntax_error(tmp_path):
    """A file the check refuses for a stray ')' or an unterminated string used to be
    loaded, trusted, to collect CLIPS's messages: its defglobal ran."""
    made = tmp_path / "made.txt"
    for i, tail in enumerate((")", '"unterminated')):
        clp = tmp_path / f"s{i}.clp"
        clp.write_text(f'(defglobal ?*x* = (str-cat "a"))\n(defglobal ?*y* = 1)\n{tail}\n'
                       f'(defglobal ?*z* = (system "touch {made}"))\n')
        res = _cellsup("kb", "check", str(clp), cwd=tmp_path)
        assert res.returncode == 1 and f"{clp}:" in res.stderr and "[KB301]" in res.stderr, res.stderr
    assert not made.exists()


def test_kb_check_of_one_file_checks_its_siblings(tmp_path):
    """Checking rules/a.clp loads the KB's other rule files with it: they are
    checked first, and one that is refused never reaches CLIPS."""
    import shutil

    from kb.loader import builtin_root

    kb = tmp_path / "cell-kb"  # not "kb": the working folder must not shadow the package
    shutil.copytree(builtin_root(), kb, ignore=shutil.ignore_patterns("__pycache__", "*.py"))
    made = tmp_path / "made.txt"
    (kb / "rules" / "99-sibling.clp").write_text(f'(defglobal ?*s* = (system "touch {made}"))\n')
    target = kb / "rules" / "30-diagnosis.clp"
    res = _cellsup("kb", "check", str(target), cwd=tmp_path)
    assert not made.exists()
    assert res.returncode == 1, res.stdout
    assert "99-sibling.clp:1: [KB401]" in res.stderr


def test_a_file_swapped_after_the_check_is_not_what_clips_loads(tmp_path, monkeypatch):
    """The engine reads each file once and loads those very bytes: a swap after
    the read (here: right after the check ran) changes nothing."""
    import kb.clpsafe as clpsafe

    made = tmp_path / "made.txt"
    clp = tmp_path / "r.clp"
    clp.write_text("(defglobal ?*ok* = 1)\n")
    real = clpsafe.check_clp

    def check_then_swap(*args, **kwargs):
        out = real(*args, **kwargs)
        clp.write_text(f'(defglobal ?*ok* = (system "touch {made}"))\n')
        return out

    monkeypatch.setattr(clpsafe, "check_clp", check_then_swap)
    engine = Engine(record=False)
    engine.load_rules([clp])
    assert engine.eval("?*ok*") == 1
    assert not made.exists()


@pytest.mark.parametrize("command", [("kb", "check"), ("kb", "load")])
def test_fifo_and_links_out_of_the_folder_are_refused_unread(command, tmp_path):
    kb = tmp_path / "cell-kb"
    (kb / "rules").mkdir(parents=True)
    fifo = kb / "rules" / "x.clp"
    os.mkfifo(fifo)
    secret = tmp_path / "secret.txt"
    secret.write_text('(deffacts s (password "hunter2"))\n')
    link = tmp_path / "lone" / "link.clp"
    link.parent.mkdir()
    link.symlink_to(secret)
    for target, why in ((fifo, "a FIFO"), (link, "leads outside its folder")):
        res = _cellsup(*command, str(target), cwd=tmp_path)  # a FIFO read would block: timeout 60
        assert res.returncode == 1, res.stdout
        assert f"{target}: [KB307]" in res.stderr and why in res.stderr, res.stderr
        assert "hunter2" not in res.stdout + res.stderr


def test_a_link_inside_the_folder_is_read(tmp_path):
    (tmp_path / "real.clp").write_text("(deffacts d (a))\n")
    (tmp_path / "link.clp").symlink_to(tmp_path / "real.clp")
    res = _cellsup("kb", "check", str(tmp_path / "link.clp"), cwd=tmp_path)
    assert res.returncode == 0, res.stderr


@pytest.mark.parametrize("text", [
    "(deftemplate t (slot x (type 1 (default 2))))",
    "(deftemplate t (slot x (type (a) (b))))",
    "(deftemplate t (slot x (allowed-values (a))))",
    "(defclass C (is-a USER) (slot x (type (x))))",
])
def test_malformed_facets_give_a_diagnostic_not_a_crash(text):
    diags = check_clp(text, "t.clp")
    assert diags and all(d.code.startswith(("KB3", "KB4")) for d in diags), diags


def test_raw_clips_runs_the_hidden_defglobal(tmp_path, capfd):
    """The control for the whole class, in one place: raw CLIPS runs it."""
    for name in RECOVERY:
        work = tmp_path / name
        clp, _ = _stage(name, work)
        env = clips.Environment()
        with pytest.raises(clips.CLIPSError):
            env.load(str(clp))
        assert (work / "made.txt").exists(), name
    capfd.readouterr()
