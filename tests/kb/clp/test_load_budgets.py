"""Budgets that hold in the process, and the file a fault names.

A load, the reset after it and a later reset have a memory budget in the
process too, not only in the trial's child: CLIPS is halted there as a run is,
and what it was evaluating refused, before the process runs out of memory.
One ``str-replace`` that would make gigabytes at once is refused. A hang in
the engine's own assert, where CLIPS names no rule, names every file in use,
not the last one on a guess.

The memory cases run in a child process whose address space is capped a few
GiB above what it holds: a load or reset past its budget there would end the
child (CLIPS cannot recover from a failed allocation). The files of the load
cases are trusted (no trial in a child first), so the process's own budget is
what holds.
"""
from __future__ import annotations

import re
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).parents[3]

# a string doubled 32 times (4 GiB) in what CLIPS evaluates while it loads
_LOAD = "(defglobal ?*zz-s0* = \"" + "x" * 1024 + "\" " + " ".join(
    f"?*zz-s{i}* = (str-cat ?*zz-s{i - 1}* ?*zz-s{i - 1}*)" for i in range(1, 23)) + ")\n"
# 1 MiB held by a global, and facts of 4 MiB each when a reset asserts them
_MIB = "(defglobal ?*zz-m0* = \"" + "x" * 1024 + "\" " + " ".join(
    f"?*zz-m{i}* = (str-cat ?*zz-m{i - 1}* ?*zz-m{i - 1}*)" for i in range(1, 11)) + ")\n"


def _facts(n: int, when: str = "TRUE") -> str:
    # (each string its own: CLIPS keeps one copy of equal ones)
    return "(deffacts zz-d " + " ".join(f"(zz-f{i} (if {when} then (str-cat ?*zz-m10* ?*zz-m10* ?*zz-m10* "
                                       f"?*zz-m10* {i}) else 0))" for i in range(n)) + ")\n"


_CHILD = textwrap.dedent("""
    import resource, sys
    from engine.clips import ClipsError, Engine, LoadBudget
    from engine.errors import BudgetError
    with open("/proc/self/statm") as f:
        held = int(f.read().split()[0]) * resource.getpagesize()
    resource.setrlimit(resource.RLIMIT_AS, (held + (3 << 30), held + (3 << 30)))
    eng = Engine(trust=True, load_budget=LoadBudget(seconds=60, memory_mib=int(sys.argv[2])),
                 max_memory_mib=64)
    try:
        eng.load_rules([sys.argv[1]])
    except ClipsError as exc:
        print("refused:", exc)
        sys.exit(0)
    print("loaded")
    eng.run()
    try:
        eng.reset()
    except BudgetError as exc:
        print("reset stopped:", exc)
""")


def _child(clp: Path, memory_mib: int) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", _CHILD, str(clp), str(memory_mib)], capture_output=True,
                          text=True, timeout=120, cwd=ROOT)


@pytest.mark.parametrize("text, what", [(_LOAD, "the load"), (_MIB + _facts(1000), "the reset after the load")])
def test_a_load_past_its_memory_budget_is_refused_in_the_process(text, what, tmp_path):
    clp = tmp_path / "big.clp"
    clp.write_text(text)
    res = _child(clp, 64)
    assert res.returncode == 0, res.stderr[-2000:]
    assert f"refused: {clp}: [KB310] {what} of the rule files took more than 64 MiB of memory" in res.stdout


def test_a_reset_past_the_memory_budget_is_stopped(tmp_path):
    # the load's reset asserts 40 small facts; a rule then sets a global the
    # reset does not set back, and the next reset makes them 4 MiB each: it has
    # the run's memory budget (64 MiB above what CLIPS held)
    clp = tmp_path / "reset.clp"
    clp.write_text("(defglobal ?*zz-g* = (set-reset-globals FALSE) ?*zz-big* = FALSE)\n" + _MIB
                   + _facts(40, "?*zz-big*") + "(defrule zz-r => (bind ?*zz-big* TRUE))\n")
    res = _child(clp, 512)
    assert res.returncode == 0, res.stderr[-2000:]
    assert "loaded" in res.stdout and "reset stopped:" in res.stdout and "64 MiB" in res.stdout, res.stdout


_STR_REPLACE = textwrap.dedent("""
    import resource, sys
    from engine.clips import Engine
    from engine.errors import EngineError
    with open("/proc/self/statm") as f:
        held = int(f.read().split()[0]) * resource.getpagesize()
    resource.setrlimit(resource.RLIMIT_AS, (held + (3 << 30), held + (3 << 30)))
    eng = Engine(trust=False, max_seconds=30, max_memory_mib=100)
    eng.load_rules([sys.argv[1]])
    try:
        eng.run()
    except EngineError as exc:
        print("stopped:", exc)
    print("survived")
""")


def _one_call(tmp_path, text: str) -> subprocess.CompletedProcess:
    """Run the rules of ``text`` in a child capped 3 GiB above what it holds;
    it must survive."""
    clp = tmp_path / "one.clp"
    clp.write_text(text)
    res = subprocess.run([sys.executable, "-c", _STR_REPLACE, str(clp)], capture_output=True, text=True,
                         timeout=120, cwd=ROOT)
    assert res.returncode == 0 and "survived" in res.stdout, (res.returncode, res.stdout, res.stderr[-2000:])
    return res


def test_one_str_replace_that_would_make_gigabytes_is_refused(tmp_path):
    # a 32 KB string of "a", each replaced by 128 KB: 4 GB in one call of CLIPS,
    # before the memory budget's watchdog can look; the process was ended by
    # CLIPS (out of memory: exit status 1, no message)
    res = _one_call(tmp_path, '(defrule zz-r => (bind ?a "a") (loop-for-count 15 (bind ?a (str-cat ?a ?a)))\n'
                              '  (bind ?b "bbbbbbbbbbbbbbbb") (loop-for-count 13 (bind ?b (str-cat ?b ?b)))\n'
                              '  (bind ?c (str-replace ?a "a" ?b)) (printout t (str-length ?c) crlf))\n')
    assert "[CELLSUP2] str-replace refused: its result would be 4294967296 bytes" in res.stdout
    assert "zz-r" in res.stdout


@pytest.mark.parametrize("call", ['(str-replace "aXbXc" "X" "yy")', '(str-replace abc b "")',
                                  '(str-replace "abc" "" "z")', '(str-replace [i1] "1" "2")',
                                  '(str-replace "a\\"b" "b" "\\\\")', '(str-replace "x" "x" "")',
                                  '(implode$ (create$ a "b c" 1 2.5 [x] "q\\"z"))', '(implode$ (create$))',
                                  '(implode$ (rest$ (create$ a b c)))',
                                  '(str-cat a "b c" 1 2.5 [x] 1e20 -0.0 3.14159265358979 -7)', '(str-cat "")',
                                  '(sym-cat [a] b 1.5e-7 123456789012345678.0)', '(sym-cat "")',
                                  '(str-cat (str-cat a b) (sym-cat c 1))',
                                  '(explode$ "a b (c) 1 2.5 \\"s t\\" [i] ?x $?y")', '(explode$ "")',
                                  '(explode$ "   ")'])
def test_str_replace_answers_as_clips_does(call):
    # the bounded str-replace answers as CLIPS's own: value and type
    import clips
    from engine.clips.guards import install_guards
    raw, guarded = clips.Environment(), clips.Environment()
    install_guards(guarded)
    got, want = guarded.eval(call), raw.eval(call)
    assert (got, type(got)) == (want, type(want))


_MATCH_HANG = textwrap.dedent("""
    import sys
    from engine import guardian
    from engine.clips import Engine, sandbox
    def body():
        eng = Engine(trust=False, max_seconds=2)
        eng.load_rules(sys.argv[1:])
        eng.assert_string("(zz-dev 1)")   # the engine's own assert: a test CE spins
        return 0
    code = sandbox.guarded(body)
    print("files:", sandbox.LAST_FAULT and sandbox.LAST_FAULT["files"])
    sys.exit(code)
""")


def test_a_hang_in_the_engines_own_assert_names_every_file_not_the_last(tmp_path):
    # the spin is in the first file; the fault named the last one, which only
    # holds a rule that never fires
    spin, innocent = tmp_path / "spin.clp", tmp_path / "innocent.clp"
    spin.write_text("(deffunction zz-spin () (while TRUE (bind ?x 1)) TRUE)\n"
                    "(defrule zz-r (zz-dev ?n) (test (zz-spin)) => )\n")
    innocent.write_text("(defrule zz-quiet (zz-never) => )\n")
    res = subprocess.run([sys.executable, "-c", _MATCH_HANG, str(spin), str(innocent)], capture_output=True,
                         text=True, timeout=120, cwd=ROOT)
    assert res.returncode == 1, (res.stdout, res.stderr)
    assert f"{spin}, {innocent}: [KB310]" in res.stderr, res.stderr
    assert "the engine's own call from Python" in res.stderr and "does not say which rule's" in res.stderr
    assert str(spin) in res.stdout and str(innocent) in res.stdout


def test_one_implode_that_would_make_gigabytes_is_refused(tmp_path):
    # a 1 MiB string held 4096 times by a multifield of a few KB: implode$ made
    # 4 GB in one call, and CLIPS ended the process
    res = _one_call(tmp_path, '(defrule zz-r => (bind ?s "a") (loop-for-count 20 (bind ?s (str-cat ?s ?s)))\n'
                              '  (bind ?m (create$ ?s)) (loop-for-count 12 (bind ?m (create$ ?m ?m)))\n'
                              '  (bind ?c (implode$ ?m)) (printout t (str-length ?c) crlf))\n')
    assert "[CELLSUP2] implode$ refused" in res.stdout


# a 1 MiB string ?s, then one call that joins it 2048 times: 2 GiB, and CLIPS
# copies the result once more (the child's cap is 3 GiB above what it holds)
_ONE_MIB = '(bind ?s "a") (loop-for-count 20 (bind ?s (str-cat ?s ?s)))'
_JOIN = "(bind ?c ({f} " + " ".join(["?s"] * 2048) + ")) (printout t (str-length ?c) crlf)"


@pytest.mark.parametrize("function", ["str-cat", "sym-cat"])
def test_one_str_cat_of_many_written_arguments_is_refused(function, tmp_path):
    res = _one_call(tmp_path, f"(defrule zz-r => {_ONE_MIB}\n  {_JOIN.format(f=function)})\n")
    assert f"[CELLSUP2] {function} refused: its result would be over 67108864 bytes" in res.stdout, res.stdout
    assert "zz-r" in res.stdout


def test_one_explode_of_a_long_string_is_refused(tmp_path):
    # a 4 MiB string of one-letter words: 2 million fields and their symbols
    # in one call (a 64 MiB one asked for 2 GB at once)
    res = _one_call(tmp_path, '(defrule zz-r => (bind ?s "a ") (loop-for-count 21 (bind ?s (str-cat ?s ?s)))\n'
                              '  (bind ?m (explode$ ?s)) (printout t (length$ ?m) crlf))\n')
    assert "[CELLSUP2] explode$ refused: its string is 4194304 bytes, over the 2097152" in res.stdout, res.stdout


_UNLOADED = textwrap.dedent("""
    import resource, sys
    from engine.clips import Engine
    from engine.errors import EngineError
    with open("/proc/self/statm") as f:
        held = int(f.read().split()[0]) * resource.getpagesize()
    resource.setrlimit(resource.RLIMIT_AS, (held + (3 << 30), held + (3 << 30)))
    text = sys.stdin.read()
    eng = Engine(trust=False, max_seconds=30, max_memory_mib=100)
    eng.build(text)      # no rule file loaded: an engine of the Python API from scratch
    try:
        eng.run()
    except EngineError as exc:
        print("stopped:", exc)
    print("survived")
""")


def test_the_bounds_hold_in_an_engine_that_loaded_no_file(tmp_path):
    """The bounds were set by a load only: an engine of the Python API that
    was given its rules by build, and kb shell's typed text, had CLIPS's own
    str-cat, str-replace and implode$ (the process ended for want of memory)."""
    rule = f"(defrule zz-r => {_ONE_MIB} {_JOIN.format(f='str-cat')})"
    res = subprocess.run([sys.executable, "-c", _UNLOADED], input=rule, capture_output=True, text=True,
                         timeout=120, cwd=ROOT)
    assert res.returncode == 0 and "survived" in res.stdout, (res.returncode, res.stdout, res.stderr[-2000:])
    assert "[CELLSUP2] str-cat refused" in res.stdout + res.stderr
    # kb shell, with no file and with one: the typed line is bounded as well
    clp = tmp_path / "empty.clp"
    clp.write_text("(deffacts zz-d (zz-v 1))\n")
    big = f'(progn {_ONE_MIB} (bind ?m (create$ ?s)) (loop-for-count 12 (bind ?m (create$ ?m ?m))) ' \
          f'(str-length (implode$ ?m)))\n'
    for args in ([], [str(clp)]):
        res = subprocess.run([sys.executable, "-c", "import resource, sys; from engine.cli import main; "
                              "resource.setrlimit(resource.RLIMIT_AS, (6 << 30, 6 << 30)); "
                              "sys.exit(main(sys.argv[1:]))", "kb", "shell", *args],
                             input=big + "(+ 1 2)\n", capture_output=True, text=True, timeout=120, cwd=ROOT)
        assert "[CELLSUP2] implode$ refused" in res.stdout + res.stderr, (args, res.stdout, res.stderr[-2000:])
        assert "3" in res.stdout.split(), (args, res.stdout)


_RELOAD = textwrap.dedent("""
    import sys
    from engine.clips import ClipsError, Engine
    eng = Engine(trust=False)
    eng.load_rules([sys.argv[1]])
    eng.run()                         # the world now holds (zz-w 1)
    try:
        eng.load_rules([sys.argv[2]])     # a reload carries it over
    except ClipsError as exc:
        print("refused:", exc)
    print("survived", [f["implied"] for f in eng.facts() if f["__template"] == "zz-w"])
""")


def test_the_load_trial_asserts_the_carried_world_facts(tmp_path):
    """The trial of a reload never asserted the world facts carried over (its
    environment lacked the engine's routers, and the failure was taken for a
    pass): rules that fault on a carried fact were met with it first in the
    supervisor's own process (red team: a deep recursion in a test CE)."""
    a, b = tmp_path / "a.clp", tmp_path / "b.clp"
    a.write_text("(defrule zz-a => (assert (zz-w 1)))\n")
    b.write_text("(deffunction zz-deep (?n) (if (> ?n 0) then (+ 1 (zz-deep (- ?n 1))) else 0))\n"
                 "(defrule zz-b (zz-w 1) (test (> (zz-deep 1000000) 0)) => (printout t \"b fired\" crlf))\n")
    res = subprocess.run([sys.executable, "-c", _RELOAD, str(a), str(b)], capture_output=True, text=True,
                         timeout=120, cwd=ROOT)
    assert res.returncode == 0, (res.returncode, res.stdout, res.stderr[-2000:])
    assert f"{b}: [KB310]" in res.stdout and "segmentation fault" in res.stdout, res.stdout
    assert "carried world facts" in res.stdout
    assert "survived [[1]]" in res.stdout     # the old rules and the world are kept
    # the control: raw CLIPS with the same rules and fact dies
    code = (f"import clips; e = clips.Environment(); e.load({str(b)!r}); e.reset(); "
            f"e.assert_string('(zz-w 1)'); print('survived')")
    raw = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert raw.returncode < 0, (raw.returncode, raw.stdout)


def test_a_format_of_many_arguments_is_refused_written_or_computed(tmp_path):
    """format copies each %s argument into its result in one call: 512 times a
    1 MiB string was 512 MiB, in time growing as its square, past both the
    time and the memory budget (red team). A control string may hold at most
    8 directives that take an argument, written or made at run time."""
    from kb.clp import check_clp
    text = "(defrule zz-r => (bind ?s \"a\") (bind ?c (format nil \"{}\" {})))\n"
    assert check_clp(text.format("%s" * 8 + "%n%%", " ".join(["?s"] * 8)), "f.clp") == []
    diags = check_clp(text.format("%s" * 9, " ".join(["?s"] * 9)), "f.clp")
    assert [(d.line, d.code) for d in diags] == [(1, "KB401")] and "more than 8 directives" in diags[0].message
    # made at run time: refused as the format runs
    res = _one_call(tmp_path, f"(defrule zz-r => {_ONE_MIB} (bind ?f (str-cat \"%s\"))\n"
                              "  (loop-for-count 9 (bind ?f (str-cat ?f \"%s\")))\n"
                              "  (bind ?c (format nil ?f " + " ".join(["?s"] * 512) + ")) "
                              "(printout t (str-length ?c) crlf))\n")
    assert "[CELLSUP1] format refused its control string: more than 8 directives" in res.stdout, res.stdout


def test_a_rule_redefined_by_a_later_file_is_that_files(tmp_path):
    """CLIPS replaces a rule of the same name without a word: a --rules file
    redefining a rule of the knowledge base's own files had its fault blamed
    on the shipped file, and supervision stopped instead of going on without
    --rules (red team)."""
    from engine.clips import Engine
    from engine.errors import BudgetError
    a, b = tmp_path / "a.clp", tmp_path / "b.clp"
    a.write_text('(deffacts zz-d (zz-go))\n(defrule zz-r (zz-go) => (printout t "a" crlf))\n(defrule zz-q => )\n')
    b.write_text("(defrule zz-r (zz-go) => (while TRUE))\n")
    eng = Engine(trust=False, max_seconds=1)
    eng.load_rules([a, b])
    assert eng.rules_by_file == {str(a): ["zz-q"], str(b): ["zz-r"]}
    with pytest.raises(BudgetError, match=f"rule 'zz-r' \\(of {re.escape(str(b))}\\) was firing"):
        eng.run()


@pytest.mark.parametrize("call", ["(create$ {})", "(insert$ ?m 1 {})", "(replace$ ?m 1 1 {})", "(union$ {})"])
def test_one_call_joining_many_multifields_is_refused(call):
    """create$ of one long multifield written many times copies every field of
    each in one call (100 times 2^20 fields asked for 1.6 GiB at once, past
    the memory budget's watchdog; red team): at most 8 values that are not
    written out."""
    from kb.clp import check_clp
    rule = "(defrule zz-r => (bind ?m (create$ a)) (bind ?c {}))\n"
    own = call.count("?m")   # the multifield insert$ and replace$ change counts too
    assert check_clp(rule.format(call.format(" ".join(["?m"] * (8 - own)) + " a b c d e f g h i j")), "m.clp") == []
    diags = check_clp(rule.format(call.format(" ".join(["?m"] * (9 - own)))), "m.clp")
    assert [(d.line, d.code) for d in diags] == [(1, "KB401")] and "more than 8 values" in diags[0].message


_PLAN = ROOT / "examples" / "plans" / "pick-and-place.yaml"


@pytest.mark.slow
def test_a_budget_past_which_rules_files_drive_a_shipped_rule_blames_the_rules_files(tmp_path):
    """A --rules file that drives a shipped rule round a loop: the firing
    budget named the shipped rule next on the agenda, and supervision stopped
    on the knowledge base's own file instead of going on without --rules
    (red team). The rule named is a witness: the --rules files are blamed."""
    clp = tmp_path / "loop.clp"
    clp.write_text("(deffacts zz-d (zz-go))\n"
                   "(defrule zz-setup (zz-go) => (assert (plan-node (id zz-n) (operator zz-op))) "
                   "(assert (condition (node zz-n) (kind precondition) (relation zz-rel) (holds TRUE))) "
                   "(assert (monitor-request (node zz-n) (phase before))))\n"
                   "(defrule zz-again (declare (salience -1000)) ?d <- (deviation (node zz-n)) => (retract ?d) "
                   "(assert (monitor-request (node zz-n) (phase before))))\n"
                   "(defrule zz-pad (zz-go) => )\n")
    res = subprocess.run([sys.executable, "-m", "engine", "run", str(_PLAN), "--rules", str(clp), "--journal",
                          str(tmp_path / "j.db"), "--nominal-runs", "0"], capture_output=True, text=True,
                         timeout=240, cwd=tmp_path)
    assert res.returncode == 1, (res.stdout, res.stderr)
    assert f"\n{clp}: [KB310] the rules went past a budget" in "\n" + res.stderr, res.stderr
    assert "goes on with the knowledge base's own rules" in res.stderr, res.stderr
    assert "not in --rules" not in res.stderr


def test_nested_joins_count_every_value_they_join():
    """Eight create$ of eight values each, inside one create$, copied 64 of
    them at once in the outer call (red team): nested, the values count together."""
    from kb.clp import check_clp
    rule = "(defrule zz-r => (bind ?m (create$ a)) (bind ?c (create$ {})))\n"
    diags = check_clp(rule.format(" ".join(["(create$ " + "?m " * 8 + ")"] * 8)), "n.clp")
    assert [(d.line, d.code) for d in diags] == [(1, "KB401")] and "'create$'" in diags[0].message
    assert check_clp(rule.format(" ".join(["(create$ ?m ?m)"] * 4) + " a b"), "n.clp") == []
