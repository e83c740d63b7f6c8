"""One call that joins its arguments into a huge value is refused before
CLIPS builds it.

``replace-member$`` puts its substitute in place of every match (4096 times a
16384-field substitute asked for 2^26 fields in one call), ``sort`` and
``create$`` join every multifield written or handed to them by a nested call
(``progn`` hid the nesting from the static count), ``format`` copies every
argument: the process ended for want of memory, with no message, before the
memory budget's watchdog could look (red team). Each is checked in a child
capped 3 GiB above what it holds; the guarded calls answer as CLIPS's own on
small inputs.
"""
from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from tests.kb.clp.test_load_budgets import _STR_REPLACE

ROOT = Path(__file__).parents[2]

# the child of the str-replace bound's tests, and what it held at most
_CHILD = textwrap.dedent("""
    import resource
    with open("/proc/self/statm") as f:   # resident at the start; the peak below is this process's own
        resident = int(f.read().split()[1]) * resource.getpagesize()
""") + _STR_REPLACE + textwrap.dedent("""
    # VmHWM, not ru_maxrss: a child's ru_maxrss starts at its parent's peak (Linux keeps it
    # across exec), so under a grown pytest process it read hundreds of MiB never held here
    peak = next(int(line.split()[1]) for line in open("/proc/self/status") if line.startswith("VmHWM:"))
    print("held MiB", (peak * 1024 - resident) >> 20)
""")

# a multifield of 2^20 fields (8 MiB): far under the budget alone
_BIG = "(bind ?m (create$ a)) (loop-for-count 20 (bind ?m (create$ ?m ?m)))"


def _run(tmp_path, name: str, text: str) -> subprocess.CompletedProcess:
    clp = tmp_path / name
    clp.write_text(text)
    check = subprocess.run([sys.executable, "-m", "engine", "kb", "check", str(clp)], capture_output=True,
                           text=True, timeout=120, cwd=ROOT)
    assert check.returncode == 0, check.stdout + check.stderr   # the static check passes each of them
    res = subprocess.run([sys.executable, "-c", _CHILD, str(clp)], capture_output=True, text=True,
                         timeout=180, cwd=ROOT)
    assert res.returncode == 0 and "survived" in res.stdout, (res.returncode, res.stdout, res.stderr[-2000:])
    return res


def test_one_replace_member_that_would_make_a_gigabyte_is_refused(tmp_path):
    res = _run(tmp_path, "rm.clp",
               "(deffacts zz-d (zz-v 1))\n"
               "(defrule zz-r (zz-v 1) => (bind ?m (create$ a)) (loop-for-count 12 (bind ?m (create$ ?m ?m)))\n"
               "  (bind ?s (create$ b)) (loop-for-count 14 (bind ?s (create$ ?s ?s)))\n"
               "  (printout t (length$ ?m) \" \" (length$ ?s) crlf)\n"
               "  (bind ?r (replace-member$ ?m ?s a)) (printout t (length$ ?r) crlf))\n")
    assert f"[CELLSUP2] replace-member$ refused: its result would be {(4096 + 4096 * 16384) * 8} bytes" \
        in res.stdout, res.stdout
    assert "zz-r" in res.stdout


def test_one_sort_of_many_written_multifields_is_refused(tmp_path):
    res = _run(tmp_path, "sort.clp", "(deffacts zz-d (zz-v 1))\n(defrule zz-r (zz-v 1) => " + _BIG +
               " (bind ?c (sort > " + " ".join(["?m"] * 100) + ")) (printout t (length$ ?c) crlf))\n")
    assert "[CELLSUP2] sort refused" in res.stdout, res.stdout


@pytest.mark.parametrize("wrap", ["(progn {})", "(if TRUE then {})", "(bind ?x {})"])
def test_nested_joins_hidden_behind_a_wrapper_are_refused(wrap, tmp_path):
    inner = wrap.format("(create$ ?m ?m ?m ?m ?m ?m ?m ?m)")
    res = _run(tmp_path, "pg.clp", "(deffacts zz-d (zz-v 1))\n(defrule zz-r (zz-v 1) => " + _BIG +
               " (bind ?c (create$ " + " ".join([inner] * 8) + ")) (printout t (length$ ?c) crlf))\n")
    # the first inner join is made, the next one would take the run past its
    # 100 MiB budget: it is never made, so the process holds at most the budget
    # and one call's 64 MiB more (the watchdog alone let 2.3 times the budget through)
    assert "stopped: the run was stopped when it had taken more than 100 MiB of memory" in res.stdout, res.stdout
    held = int(res.stdout.split("held MiB")[1])
    assert 0 < held < 200, res.stdout


def test_one_format_over_the_bytes_one_call_may_make_is_refused(tmp_path):
    # 8 directives (what the static check allows) of a 16 MiB string: 128 MiB in one call
    res = _run(tmp_path, "fmt.clp", "(deffacts zz-d (zz-v 1))\n(defrule zz-r (zz-v 1) => (bind ?s \"x\")"
               " (loop-for-count 24 (bind ?s (str-cat ?s ?s)))"
               " (bind ?c (format nil \"%s%s%s%s%s%s%s%s\" ?s ?s ?s ?s ?s ?s ?s ?s)) (printout t (str-length ?c) crlf))\n")
    assert "[CELLSUP2] format refused" in res.stdout, res.stdout


_SMALL = ['(create$ a b (create$ c d) 1 2.5 "s" [i])', '(create$ a (printout t "") b)', '(create$ (printout t ""))',
          '(insert$ (create$ a) 1 (printout t "") b)', '(create$)', '(create$ (create$))',
          '(insert$ (create$ a b c) 2 x (create$ y z))', '(replace$ (create$ a b c d) 2 3 x (create$ y z))',
          '(replace-member$ (create$ a b a c a) (create$ x y) a)',
          '(replace-member$ (create$ a b a b c) z (create$ a b) c)', '(replace-member$ (create$ a b a) (create$) a)',
          '(replace-member$ (create$ 1 2 1.0 "a" a) q 1 "a")',
          '(replace-member$ (rest$ (create$ a b a c a)) (rest$ (create$ q x y)) a)',
          '(union$ (create$ a b) (create$ b c))', '(sort > 3 1 2 (create$ 5 4))', '(sort < (create$))',
          '(create$ (sort > 1 2 3) (sort > 9 8))', '(format nil "%d-%s-%5.2e" 3 abc 2.5)', '(format nil "x")']


@pytest.mark.parametrize("call", _SMALL)
def test_the_guarded_joins_answer_as_clips_does(call):
    import clips
    from engine.clips.guards import install_guards
    raw, guarded = clips.Environment(), clips.Environment()
    install_guards(guarded)
    got, want = guarded.eval(call), raw.eval(call)
    assert (got, type(got)) == (want, type(want))


@pytest.mark.parametrize("call", ["(insert$ a 1 b)", "(sort zz-no-such-function 3 1)", "(replace$ (create$ a) x 1 b)"])
def test_a_wrong_argument_is_clips_own_error(call):
    import clips
    from engine.clips.guards import install_guards
    raw, guarded = clips.Environment(), clips.Environment()
    install_guards(guarded)
    answers = []
    for env in (raw, guarded):
        try:
            answers.append(("value", env.eval(call)))
        except clips.CLIPSError as exc:
            answers.append(("error", str(exc).split("]")[0]))
    assert answers[0] == answers[1]


def test_a_comparator_that_joins_runs_as_in_clips(tmp_path):
    """sort's comparator is a deffunction that itself calls guarded joins: the
    nested calls are guarded too and the answers are CLIPS's."""
    import clips
    from engine.clips.guards import install_guards
    text = ("(deffunction zz-cmp (?a ?b) (bind ?t (create$ ?a ?b (create$ 1 2))) (> (nth$ 1 ?t) (nth$ 2 ?t)))\n"
            "(deffunction zz-go () (bind ?s (create$)) (loop-for-count (?i 200) "
            "(bind ?s (create$ ?s (length$ (sort zz-cmp 5 3 (create$ ?i 7 (insert$ (create$ 4) 1 ?i)) 9 1))))) ?s)\n")
    raw, guarded = clips.Environment(), clips.Environment()
    install_guards(guarded)
    for env in (raw, guarded):
        env.build(text.splitlines()[0])
        env.build(text.splitlines()[1])
    assert guarded.eval("(zz-go)") == raw.eval("(zz-go)")


def test_a_format_width_of_thousands_of_digits_is_refused_not_a_callback_failure(tmp_path, capfd):
    """A control string made at run time with a width of 5000 digits made the
    format check's int() raise inside CLIPS's callback: Python printed a
    traceback and format answered nothing, with no error (red team)."""
    from engine.errors import RuleError
    clp = tmp_path / "fmt.clp"
    clp.write_text("(deffacts zz-d (zz-go))\n(defrule zz-r (zz-go) => (bind ?w \"\") (loop-for-count 5000 "
                   "(bind ?w (str-cat ?w \"9\"))) (bind ?c (str-cat \"%\" ?w \"d\")) (bind ?x (format nil ?c 1)))\n")
    from engine.clips import Engine
    eng = Engine(trust=False)
    eng.load_rules([clp])
    eng.reset()
    with pytest.raises(RuleError, match=r"\[CELLSUP1\] format refused its control string: directive") as info:
        eng.run()
    assert info.value.rule == "zz-r"
    assert "Traceback" not in capfd.readouterr().err
