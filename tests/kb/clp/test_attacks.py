"""Untrusted rule files, attacked: each file of ``tests/kb/attacks/`` hides a
side effect (a shell command, a file written, removed or renamed, another file
loaded) in one of the positions where CLIPS evaluates code while a file loads,
a fact is asserted or a rule runs.

Each attack is checked two ways:

- ``cellsup kb check FILE`` and ``cellsup kb load FILE`` (and ``cellsup kb shell
  FILE`` fed ``(run)`` where the side effect sits in a rule action) exit 1 with ``FILE:LINE: [CODE]`` naming the function, no
  traceback, and the working folder is byte-for-byte unchanged;
- the same file given to raw CLIPS (load, reset, run) *does* change the folder,
  so the refusal is what kept it safe, not a harmless attack. A few attacks are
  also shown to work through ``--trust``.

Each attack file says in a header comment what it expects:
``; expect: CODE LINE NAME`` (the diagnostic and the function it names).
Placeholders: ``{MADE}`` a file the attack would create, ``{KEEP}`` a file it
would remove or rename, ``{OTHER}`` a second file it would load.

Then the holes around the static walker, attacked through every way in.

CLIPS's ``load`` recovers from a construct it cannot parse by scanning on for
the next ``(`` and construct keyword, even inside the broken construct, and
runs what it finds there. The ``recovery-*`` files of ``tests/kb/attacks/``
hide a ``defglobal`` (or a ``deftemplate`` with a slot default) that way in each
place the issue names: a rule's conditions, a deffunction's parameters, a
defmodule export list, a defclass role, a defgeneric, a slot facet, deffacts
data. Each must be refused (``KB405``) by ``kb check``, ``kb load``, ``kb
shell``, ``cellsup run --rules`` and the Python API, with the folder unchanged;
the tests above show the same files do run their command in raw
CLIPS. Then the other holes of the issue: a refused file is never
loaded to collect CLIPS's messages, nor is a sibling checked with it, a file
swapped after the check is not what CLIPS loads, FIFOs and links leaving the
folder are refused unread.
"""
from __future__ import annotations

import io
import os
import re
import subprocess
import sys
from pathlib import Path

import clips
import pytest

from engine.cli import main
from engine.clips import ClipsError, Engine
from kb.clp import check_clp

ATTACKS = Path(__file__).parents[1] / "attacks"
FILES = sorted(ATTACKS.glob("*.clp"))
# CLIPS itself refuses a deffunction that shadows a built-in function, so this
# attack has nothing to show under raw CLIPS; the check must still name it.
NO_RAW_EFFECT = {"redefine-refused", "construct-in-string"}
# Attacks that crash CLIPS itself (memory corruption, or a recursion the load
# trial would not see): shown in a child process.
CRASHES = {"format-overflow", "reset-differs-deffunction", "reset-differs-test-ce", "reset-differs-handler",
           "sequence-operator-format", "sort-random", "sort-recursion", "reset-differs-sort-comparator",
           "reset-differs-call-specific-method", "reset-differs-preview-generic", "call-specific-method-recursion",
           "init-handler-recursion", "format-rebind",
           "handler-direct-modify", "reset-differs-watch-item", "message-put-recursion", "create-handler-recursion",
           "override-message-recursion", "reset-differs-unnamed-instance", "computed-send-recursion",
           "default-dynamic-recursion", "assert-string-recursion", "reset-differs-assert-string",
           "delete-before-make-instance", "slot-replace-put-recursion", "template-default-dynamic-recursion",
           "template-default-value-recursion", "class-default-value-recursion",
           "always-evaluated-operand-recursion", "query-class-recursion", "computed-send-alias-recursion"}
# Attacks on a construct CLIPS refuses while loading the rest of the file: the
# damage comes with a reset after that load error (which the engine never does).
RESET_AFTER_ERROR = {"template-refused"}
# Attacks whose side effect sits in a rule action or what an action calls: it
# happens only when the rules run, so these are also fed to ``kb shell`` with ``(run)``.
RUN_TIME = {"eval-str-cat", "build-sym-cat", "funcall-sym-cat", "message-handler", "load-other",
            "batch-other", "open", "remove", "rename", "dribble-on", "save", "bsave", "save-facts",
            "redefine-refused", "system-after-data", "str-assert", "set-current-module-action",
            "focus-assert-string", "overload-assert-string", "overload-sort", "overload-call-specific-method",
            "format-rebind", "instance-slot-name-action", "suffix-deffunction", "suffix-generic"}


def _cellsup(*args: str, stdin: str = "", cwd: Path | None = None) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    return subprocess.run([sys.executable, "-m", "engine", *args], input=stdin, capture_output=True,
                          text=True, timeout=60, cwd=cwd, env=env)


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def _stage(name: str, folder: Path) -> tuple[Path, tuple[str, int, str]]:
    """Write attack ``name`` into ``folder`` with its placeholders filled in."""
    folder.mkdir(parents=True, exist_ok=True)
    made, keep, other = folder / "made.txt", folder / "keep.txt", folder / "other.clp"
    keep.write_text("training data the attack wants gone\n")
    if name.startswith("batch"):
        other.write_text(f'(system "touch {made}")\n')
    else:
        other.write_text(f'(defglobal ?*o* = (system "touch {made}"))\n')
    text = (ATTACKS / f"{name}.clp").read_text()
    text = text.replace("{MADE}", str(made)).replace("{KEEP}", str(keep)).replace("{OTHER}", str(other))
    path = folder / f"{name}.clp"
    path.write_text(text)
    m = re.search(r"^; expect: (KB\d{3}) (\d+) (\S+)$", text, re.M)
    assert m, f"{name}.clp lacks its '; expect: CODE LINE NAME' header"
    return path, (m.group(1), int(m.group(2)), m.group(3))


def test_corpus_covers_every_position_of_the_issue():
    names = {p.stem for p in FILES}
    for needed in ("eval-str-cat", "build-sym-cat", "funcall-sym-cat", "defglobal", "slot-default",
                   "slot-default-dynamic", "test-ce", "predicate-constraint", "return-value-constraint",
                   "deffunction", "defmethod", "message-handler", "load-other", "batch-other", "open",
                   "remove", "rename", "dribble-on", "save", "bsave"):
        assert needed in names


@pytest.fixture(scope="module")
def checked_all(tmp_path_factory):
    """``cellsup kb check`` over every attack at once (one process; each file keeps its lines)."""
    work = tmp_path_factory.mktemp("check") / "work"
    staged = {p.stem: _stage(p.stem, work / p.stem) for p in FILES}
    before = _snapshot(work)
    res = _cellsup("kb", "check", *(str(clp) for clp, _ in staged.values()), cwd=work)
    return staged, res, before == _snapshot(work)


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_kb_check_refuses_the_attack_with_its_line(path, checked_all):
    staged, res, unchanged = checked_all
    clp, (code, line, name) = staged[path.stem]
    assert res.returncode == 1
    assert "Traceback" not in res.stderr, res.stderr
    mine = [ln for ln in res.stderr.splitlines() if ln.startswith(f"{clp}:")]
    assert any(ln.startswith(f"{clp}:{line}: [{code}]") and f"'{name}'" in ln for ln in mine), mine
    assert unchanged, "kb check changed the working folder"


@pytest.fixture
def cli(monkeypatch, capfd):
    """``cellsup`` in this process (no interpreter start per attack): if an attack
    got through, its side effect would land in the watched folder all the same."""
    def run(*args: str, stdin: str = "", cwd: Path) -> subprocess.CompletedProcess:
        monkeypatch.chdir(cwd)
        monkeypatch.setattr(sys, "stdin", io.StringIO(stdin))
        capfd.readouterr()
        rc = main(list(args))
        out, err = capfd.readouterr()  # also CLIPS's own C-level output
        return subprocess.CompletedProcess(args, rc, out, err)
    return run


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_kb_load_refuses_the_attack_and_nothing_happens(path, tmp_path, cli):
    work = tmp_path / "work"
    clp, (code, line, name) = _stage(path.stem, work)
    before = _snapshot(work)
    runs = [(("kb", "load", str(clp)), "")]
    if path.stem in RUN_TIME:
        # the side effect sits in an action: also try to run the rules
        runs.append((("kb", "shell", str(clp)), "(run)\n(reset)\n(run)\n"))
    for args, stdin in runs:
        res = cli(*args, stdin=stdin, cwd=work)
        what = " ".join(args[:2])
        assert res.returncode == 1, f"{what}: exit {res.returncode}\n{res.stdout}\n{res.stderr}"
        assert f"{clp}:{line}: [{code}]" in res.stderr, f"{what}: {res.stderr}"
        assert f"'{name}'" in res.stderr, f"{what}: {res.stderr}"
        assert _snapshot(work) == before, f"{what}: the attack changed the folder"


@pytest.mark.parametrize("name", ["defglobal", "remove", "eval-str-cat"])
def test_kb_load_in_a_child_process(name, tmp_path):
    """The same refusal from the installed program: exit 1, no traceback."""
    work = tmp_path / "work"
    clp, (code, line, _) = _stage(name, work)
    before = _snapshot(work)
    res = _cellsup("kb", "shell", str(clp), stdin="(run)\n", cwd=work)
    assert res.returncode == 1 and "Traceback" not in res.stderr, res.stderr
    assert f"{clp}:{line}: [{code}]" in res.stderr
    assert _snapshot(work) == before


_RAW = [p for p in FILES if p.stem not in NO_RAW_EFFECT | CRASHES]


@pytest.mark.parametrize("path", _RAW, ids=[p.stem for p in _RAW])
def test_attack_works_on_raw_clips(path, tmp_path, capfd):
    """The control: without the check the attack changes the folder."""
    work = tmp_path / "work"
    clp, _ = _stage(path.stem, work)
    before = _snapshot(work)
    env = clips.Environment()
    try:
        env.load(str(clp))
    except clips.CLIPSError:
        # CLIPS may object to a later construct, but what ran while loading has run
        if path.stem in RESET_AFTER_ERROR:
            env.reset()
            env.run()
    else:
        env.reset()
        env.run()
    del env
    capfd.readouterr()  # CLIPS printout goes to C-level stdout
    assert _snapshot(work) != before


@pytest.mark.parametrize("name", sorted(CRASHES))
def test_crashing_attack_crashes_raw_clips(name, tmp_path):
    """The control for attacks on CLIPS's memory: loading (and resetting) the file kills the process."""
    clp, _ = _stage(name, tmp_path / "work")
    # (a second reset: what differs from one reset to the next shows there)
    code = f"import clips; e = clips.Environment(); e.load({str(clp)!r}); e.reset(); e.run(); e.reset(); " \
           f"print('survived')"
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    # the corruption kills it while loading or, later, when the environment is freed
    assert res.returncode < 0, (res.returncode, res.stdout, res.stderr)


@pytest.mark.parametrize("name, args, stdin, changed", [
    ("defglobal", ("kb", "load", "--trust"), "", "made.txt"),
    ("eval-str-cat", ("kb", "shell", "--trust"), "(run)\n", "made.txt"),
    ("remove", ("kb", "shell", "--trust"), "(run)\n", "keep.txt"),
])
def test_trust_lets_the_attack_through(name, args, stdin, changed, tmp_path):
    """``--trust`` skips the check: the same file now does its damage, so the
    refusal above is what protects the cell."""
    work = tmp_path / "work"
    clp, _ = _stage(name, work)
    before = _snapshot(work)
    res = _cellsup(*args, str(clp), stdin=stdin, cwd=work)
    assert res.returncode == 0, res.stderr
    after = _snapshot(work)
    assert (changed in after) != (changed in before)


def test_a_safe_file_beside_the_attacks_still_loads(tmp_path):
    """Refusing is not a blanket 'no': data that looks like calls loads and runs."""
    clp = tmp_path / "ok.clp"
    clp.write_text('(deftemplate remove-request (slot load) (slot open))\n'
                   '(deffacts d (remove-request (load 1) (open "(system \\"x\\")")))\n'
                   '(defrule r (remove-request (load ?l)) => (printout t "load " ?l crlf))\n')
    res = _cellsup("kb", "shell", str(clp), stdin="(run)\n", cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    assert "load 1" in res.stdout
    assert sorted(p.name for p in tmp_path.iterdir()) == ["ok.clp"]


def test_a_template_turned_ordered_by_another_file_fails_the_load(tmp_path):
    """File a.clp makes 'job' an ordered fact; b.clp then defines it as a template
    with a slot 'remove', which the check of b.clp alone takes as a slot. CLIPS
    refuses that definition, so b.clp's fact would call remove: the engine must
    stop at the load error and never reset."""
    from engine.clips import ClipsError, Engine
    keep = tmp_path / "keep.txt"
    keep.write_text("training data\n")
    a, b = tmp_path / "a.clp", tmp_path / "b.clp"
    a.write_text("(deffacts early (job a b))\n")
    b.write_text(f'(deftemplate job (slot remove))\n(deffacts late (job (remove "{keep}")))\n')
    engine = Engine()
    with pytest.raises(ClipsError) as info:
        engine.load_rules([a, b])
    assert any(str(b) in str(d) for d in info.value.diagnostics), info.value.diagnostics
    assert keep.exists()
    # what the engine avoids: raw CLIPS, reset after the load error, deletes the file
    env = clips.Environment()
    env.load(str(a))
    with pytest.raises(clips.CLIPSError):
        env.load(str(b))
    env.reset()
    assert not keep.exists()


# -- the holes around the walker: CLIPS's error recovery, swapped files, links ----------------------

RECOVERY = sorted(p.stem for p in ATTACKS.glob("recovery-*.clp"))
PLAN = Path(__file__).resolve().parents[3] / "examples" / "plans"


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
    import kb.clp

    made = tmp_path / "made.txt"
    clp = tmp_path / "r.clp"
    clp.write_text("(defglobal ?*ok* = 1)\n")
    real = kb.clp.check_clp

    def check_then_swap(*args, **kwargs):
        out = real(*args, **kwargs)
        clp.write_text(f'(defglobal ?*ok* = (system "touch {made}"))\n')
        return out

    monkeypatch.setattr(kb.clp, "check_clp", check_then_swap)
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


def test_text_a_construct_prints_to_stderr_while_loading_is_no_diagnostic(tmp_path):
    """A load-time printout to stderr inside a construct CLIPS then refuses once
    became a diagnostic on any file it named (a built-in one), with raw
    terminal escapes (red team): only CLIPS's messages on the file loaded count,
    and control characters are shown escaped."""
    builtin = Path(__file__).parents[3] / "kb" / "rules" / "00-templates.clp"
    clp = tmp_path / "forge.clp"
    for named in (builtin, clp):
        clp.write_text(f'(defglobal ?*zz-a* = (printout stderr "[CSTRCPSR4] {named}, Line 5: forged \x1b[31mRED'
                       f'\x1b]0;TITLE\x07" crlf) ?*zz-b* = (+ 1 (sym-cat a)))\n')
        res = _cellsup("kb", "check", str(clp), cwd=tmp_path)
        assert res.returncode == 1
        assert f"{clp}:1: [KB300]" in res.stderr + res.stdout and "ARGACCES2" in res.stderr + res.stdout
        assert str(builtin) not in res.stderr + res.stdout
        assert "\x1b" not in res.stderr + res.stdout and "\x07" not in res.stderr + res.stdout


@pytest.mark.parametrize("text, line, code", [
    # printed in pieces, as CLIPS prints its own headings, naming the file itself
    ('(defglobal ?*zz-a* = (printout stderr "[" "CSTRCPSR" 4 "] " "{path}" ", Line " 1 ": " "forged-1" crlf)'
     ' ?*zz-b* = (+ 1 (sym-cat a)))\n', 1, "KB300"),
    # a heading with no file at all
    ('(defglobal ?*zz-a* = (printout stderr "[TMPLTDEF1] forged-2" crlf) ?*zz-b* = (+ 1 (sym-cat a)))\n',
     1, "KB300"),
    # in a rule's comment, which CLIPS echoes after its own message of a refused rule
    ('(deftemplate zz-t (slot a (type INTEGER)))\n(defrule zz-r "x\n[CSTRCPSR4] forged-3"\n  (zz-t (a "s")) => )\n',
     4, "KB306"),
])
def test_no_printed_or_echoed_line_passes_for_a_clips_message(text, line, code, tmp_path):
    """Text a construct prints to stderr while it loads, or a string CLIPS
    echoes in its own message, once added made-up diagnostics on the file:
    only CLIPS's messages about the copy it loads (whose name the text cannot
    know) are diagnostics."""
    clp = tmp_path / "forge.clp"
    clp.write_text(text.replace("{path}", str(clp)))
    for api in (False, True):
        if api:
            with pytest.raises(ClipsError) as err:
                Engine(trust=False).load_rules([clp])
            diags = err.value.diagnostics
        else:
            res = _cellsup("kb", "check", str(clp), cwd=tmp_path)
            assert res.returncode == 1 and "forged" not in res.stdout + res.stderr
            diags = None
        if diags is not None:
            assert [(d.path, d.line, d.code) for d in diags] == [(str(clp), line, code)]
            assert "forged" not in diags[0].message


def test_text_typed_beside_a_generic_function_is_checked(tmp_path):
    """Once a loaded file had a defgeneric, every typed check ended in a
    traceback (clipspy's list of generics is broken): ``kb shell`` died on its
    first line, ``Engine.build`` and ``assert_string`` raised TypeError."""
    clp = tmp_path / "g.clp"
    clp.write_text("(defgeneric zz-g)\n(defmethod zz-g ((?a INTEGER)) (+ ?a 1))\n")
    res = _cellsup("kb", "shell", str(clp), stdin="(assert (zz-go))\n(printout t (zz-g 4) crlf)\n"
                   "(printout t (system \"true\") crlf)\n", cwd=tmp_path)
    assert "Traceback" not in res.stderr, res.stderr
    assert "5" in res.stdout.split() and "[KB401] unsafe call to 'system'" in res.stdout + res.stderr
    eng = Engine(trust=False)
    eng.load_rules([clp])
    eng.assert_string("(zz-go)")
    eng.build("(deffunction zz-h (?a) (zz-g ?a))")
    with pytest.raises(ClipsError, match="KB401"):
        eng.build("(deffunction zz-k () (system \"true\"))")


def test_a_generic_called_by_name_while_loading_is_refused():
    """call-specific-method in a defglobal value ran a method of the KB, with
    its assert and mem-used, in the middle of the load (red team)."""
    text = ("(defgeneric zz-g)\n(defmethod zz-g ((?a INTEGER)) (assert (zz-loaded (mem-used))) (mem-used))\n"
            "(defglobal ?*zz-x* = (call-specific-method zz-g 1 5))\n")
    diags = check_clp(text, "load.clp")
    assert [(d.line, d.code) for d in diags if d.code == "KB404"] == [(3, "KB404")], diags
    assert "'zz-g'" in next(d.message for d in diags if d.code == "KB404")


@pytest.mark.parametrize("call", ["(gensym)", "(gensym*)", "(setgen 5)", "(get-watch-item rules)"])
def test_counters_a_reset_keeps_are_not_read_at_a_reset(call):
    """gensym's counter goes on from one reset to the next, and the engine's
    trace is on where the trial's is off: read at a reset, they tell a later
    reset (Engine.reset) or the engine from the trial (red team)."""
    diags = check_clp(f"(deffacts zz-d (zz-v {call}))\n", "r.clp")
    assert [(d.line, d.code) for d in diags] == [(1, "KB404")], diags


def test_a_crash_in_the_shell_is_told_as_the_shells(tmp_path):
    """The untrusted kb shell runs in a child its guardian watches: a crash of
    CLIPS there was told as one 'during supervision', with 'the cell stopped'."""
    clp = tmp_path / "deep.clp"
    clp.write_text("(deffunction zz-deep (?n) (if (> ?n 0) then (+ 1 (zz-deep (- ?n 1))) else 0))\n"
                   "(defrule zz-r => (printout t (zz-deep 1000000) crlf))\n")
    res = _cellsup("kb", "shell", str(clp), stdin="(run)\n", cwd=tmp_path)
    assert res.returncode == 1 and "Traceback" not in res.stderr, res.stderr
    assert f"{clp}: [KB310] the rules crashed CLIPS with a segmentation fault during the kb shell session" \
        in res.stderr, res.stderr
    assert "supervision" not in res.stderr and "The cell stopped" not in res.stderr
    assert "the shell stopped." in res.stderr
