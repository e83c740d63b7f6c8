"""kb.clp.safety: unsafe calls are refused in every call position, data is not a call."""
from __future__ import annotations

import re
import time
from pathlib import Path

import clips
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kb.clp import CLIPS_FUNCTIONS, REFUSED_FUNCTIONS, SAFE_FUNCTIONS, assert_safe, check_clp
from kb.errors import KBError, UnsafeRuleError

HERE = Path(__file__).parents[1]  # tests/kb, where the .clp samples are
BAD = HERE / "bad" / "clp"
OK = HERE / "clp_ok"
RULES = HERE.parent.parent / "kb" / "rules"


def _found(text, **kw):
    return [(d.line, d.code, re.search(r"'([^']+)'", d.message).group(1)) for d in check_clp(text, "t.clp", **kw)]


def test_every_call_position_is_checked():
    """unsafe-positions.clp marks each unsafe line with '; expect: NAME'."""
    text = (BAD / "unsafe-positions.clp").read_text()
    expected = []
    for n, line in enumerate(text.splitlines(), 1):
        m = re.search(r"; expect: (\S+)", line)
        if m:
            expected.append((n, m.group(1)))
    assert len(expected) == 19
    diags = check_clp(text, str(BAD / "unsafe-positions.clp"))
    got = [(d.line, re.search(r"unsafe call to '([^']+)'", d.message).group(1)) for d in diags]
    assert got == expected
    assert all(d.path.endswith("unsafe-positions.clp") for d in diags)
    # refused functions say why; an unknown function is KB402
    by_name = {re.search(r"'([^']+)'", d.message).group(1): d for d in diags}
    assert by_name["system"].code == "KB401" and "shell" in by_name["system"].message
    assert by_name["shell-out"].code == "KB402"


@pytest.mark.parametrize(
    "fname, line, fragment",
    [
        ("syntax-string.clp", 6, "unterminated string"),
        ("syntax-paren.clp", 3, "never closed"),
        ("syntax-extra-paren.clp", 2, "unexpected ')'"),
    ],
)
def test_syntax_errors_have_their_line(fname, line, fragment):
    diags = check_clp((BAD / fname).read_text(), fname)
    assert [(d.path, d.line, d.code) for d in diags] == [(fname, line, "KB301")]
    assert fragment in diags[0].message


def test_text_outside_constructs_is_a_syntax_error():
    diags = check_clp('(deffacts f (a))\nstray "text"\n', "s.clp")
    assert [(d.line, d.code) for d in diags] == [(2, "KB301"), (2, "KB301")]


@pytest.mark.parametrize(
    "text",
    [
        '(defrule r => (funcall (sym-cat sys tem) "ls"))',
        '(defrule r => (eval (str-cat "(sys" "tem \\"ls\\")")))',
        '(defrule r => (build (str-cat "(defrule x => (system \\"ls\\"))")))',
        '(defrule r => (bind ?f system) (funcall ?f "ls"))',
        '(defrule r => (python-function anything))',
    ],
)
def test_dynamic_calls_are_refused_whatever_the_argument(text):
    codes = [d.code for d in check_clp(text, "d.clp")]
    assert codes == ["KB401"]


def test_sort_must_name_a_safe_comparison():
    assert check_clp('(defrule r => (sort > 3 1 2))', "s.clp") == []
    assert _found('(defrule r => (sort system 3 1 2))') == [(1, "KB401", "system")]
    assert [d.code for d in check_clp('(defrule r => (bind ?f >) (sort ?f 3 1))', "s.clp")] == ["KB401"]


@pytest.mark.parametrize(
    "text",
    [
        # templates, facts and slots named like functions are data
        "(deftemplate remove-viewpoint (slot load) (slot open))\n"
        "(defrule r ?f <- (remove-viewpoint (load ?x)) => (modify ?f (load 2)) "
        "(assert (remove-viewpoint (load 1) (open yes))))",
        "(deffacts doors (open door) (system ready) (eval pending))",
        "(defrule r (open door) (remove ?what) (load ?x&~heavy) => (printout t ?what crlf))",
        # strings and comments that look like calls
        '(defrule r => (printout t "(system \\"rm -rf /\\")" crlf))  ; (system "ls")',
        ';; (defrule evil => (system "ls"))\n(deffacts f (note "(open \\"x\\")"))',
        # printout to any logical name, format to nil
        '(defrule r => (printout stdout "x" crlf) (printout wclips (format nil "%d" 3)))',
        # a slot named like a refused function in a template defined in the built-in rules
        "(defrule r => (assert (sensor (name gripper-state) (value open))))",
    ],
)
def test_harmless_text_passes(text):
    assert check_clp(text, "h.clp") == []


def test_fact_of_unknown_template_refuses_functions_but_not_slots():
    # 'load' is a CLIPS function: in an ordered fact CLIPS would call it
    assert _found("(defrule r => (assert (thing (load \"x.clp\"))))") == [(1, "KB401", "load")]
    # defined earlier in the same text and module, the template makes it a slot
    assert check_clp("(deftemplate thing (slot load))\n(defrule r => (assert (thing (load \"x.clp\"))))",
                     "t.clp") == []
    # a name that is no function at all is read as a slot of a template defined elsewhere
    assert check_clp("(defrule r => (assert (thing (colour red))))", "t.clp") == []


@pytest.mark.parametrize("text, why", [
    # another file's template may load after this file: CLIPS would then read an ordered fact
    ("(defrule r => (assert (thing (load \"x.clp\"))))", "define the template earlier"),
    # defined further down the text: CLIPS has not read it yet
    ("(defrule r => (assert (thing (load \"x.clp\"))))\n(deftemplate thing (slot load))",
     "define the template earlier"),
    # defined in MAIN, used from a module that does not see it
    ("(deftemplate thing (slot load))\n(defmodule B)\n(defrule r => (assert (thing (load \"x.clp\"))))",
     "define the template earlier"),
])
def test_a_slot_named_like_a_refused_function_needs_its_template_first(text, why):
    diags = check_clp(text, "t.clp", templates={"thing": ["load"]})
    assert [(d.line, d.code) for d in diags] == [(text[:text.index("(assert")].count("\n") + 1, "KB401")]
    assert why in diags[0].message and "'load'" in diags[0].message


def test_modules_are_followed():
    # a construct named B::x switches to module B, as CLIPS does
    ok = "(defmodule B)\n(deftemplate MAIN::thing (slot load))\n(deffacts d (thing (load 1)))\n"
    assert check_clp(ok, "m.clp") == []
    assert _found(ok + "(deffacts B::e (thing (load 1)))\n") == [(4, "KB401", "load")]
    bad = "(deftemplate MAIN::thing (slot load))\n(defmodule B)\n(deffacts d (thing (load 1)))"
    assert _found(bad) == [(3, "KB401", "load")]
    # naming the template's module makes it visible again
    assert check_clp(bad.replace("(deffacts d (thing", "(deffacts d (MAIN::thing"), "m.clp") == []


def test_a_comment_ends_at_a_carriage_return_as_in_clips(tmp_path, monkeypatch):
    """Text handed over directly (the shell, ``Engine.build``) keeps its ``\\r``:
    CLIPS ends the comment there, so must the check."""
    monkeypatch.chdir(tmp_path)
    text = '; a note\r(defglobal ?*x* = (system "touch made-by-clips"))\n'
    assert _found(text) == [(2, "KB401", "system")]
    (tmp_path / "cr.clp").write_bytes(text.encode())
    clips.Environment().load(str(tmp_path / "cr.clp"))   # what the check prevents
    assert (tmp_path / "made-by-clips").exists()


def test_a_byte_order_mark_is_no_syntax_error(tmp_path):
    text = "\ufeff(deffacts f (a))\n"
    assert check_clp(text, "bom.clp") == []
    (tmp_path / "bom.clp").write_text(text, encoding="utf-8")
    env = clips.Environment()
    env.load(str(tmp_path / "bom.clp"))                  # CLIPS reads it too
    env.reset()
    assert [f.template.name for f in env.facts()] == ["a"]
    assert _found('\ufeff(defglobal ?*x* = (system "x"))') == [(1, "KB401", "system")]


def test_assert_string_is_checked_as_the_fact_it_reads():
    assert check_clp('(defrule r => (assert-string "(part (name p1) (at \\"feeder\\"))"))', "a.clp") == []
    assert _found('(defrule r =>\n (assert-string "(job\n (system \\"ls\\"))"))') == [(3, "KB401", "system")]
    assert [d.code for d in check_clp('(defrule r => (assert-string ?s))', "a.clp")] == ["KB401"]
    assert [d.code for d in check_clp('(defrule r => (str-assert "(a) (b)"))', "a.clp")] == ["KB401"]


@pytest.mark.parametrize("control, refused", [
    ('"force %g N, %d samples, %s%n"', False), ('"%-99.99e|%99d|%%f"', False),
    ('"%100d"', True), ('"%.240g"', True), ('"%f"', True), ('"%8.3f"', True), ('(str-cat "%" "400d")', True),
    ('"%c"', True), ("?fmt", False), ("?*fmt*", False), ("$?fmt", True),
])
def test_format_fields_that_overflow_clips_are_refused(control, refused):
    """A literal control string is checked here; one held by a variable when the call runs (the engine)."""
    diags = check_clp(f"(defrule r => (printout t (format nil {control} 1.5 2 x) crlf))", "f.clp")
    assert [d.code for d in diags] == (["KB401"] if refused else [])


def test_format_overflow_really_crashes_clips(tmp_path):
    """Why: a 400-wide field (or %f of 1e230) corrupts CLIPS's memory."""
    import subprocess
    import sys
    code = "import clips; print(clips.Environment().eval('(format nil \"%400d\" 1)'))"
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert res.returncode != 0
    assert check_clp('(defglobal ?*t* = (format nil "%400d" 1))', "f.clp")[0].code == "KB401"


def test_format_c_makes_text_python_cannot_read(tmp_path):
    """Why %c is refused: (format nil "%c" 255) gives a string that is not UTF-8."""
    import clips
    env = clips.Environment()
    with pytest.raises(UnicodeDecodeError):
        str(env.eval('(format nil "%c" 255)'))


def test_registered_functions_and_deffunctions_of_other_files():
    text = "(defrule r (x ?v&:(plausible ?v)) => (cellsup-log ?v) (half ?v))"
    assert {n for _, _, n in _found(text)} == {"plausible", "cellsup-log", "half"}
    assert check_clp(text, "t.clp", allowed={"cellsup-log", "plausible"}, deffunctions={"half"}) == []
    # a deffunction in the same text is known, wherever it is defined
    assert check_clp("(defrule r => (half 2))\n(deffunction half (?x) (/ ?x 2))", "t.clp") == []
    # allowing a refused name does not make it safe
    assert _found('(defrule r => (system "ls"))', allowed={"system"}) == [(1, "KB401", "system")]


def test_redefining_a_refused_function_is_refused():
    assert [d.code for d in check_clp('(deffunction system (?c) (printout t ?c))', "f.clp")] == ["KB403"]


def test_classic_programs_pass_and_really_run_in_clips(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    for path in sorted(OK.glob("*.clp")):
        assert check_clp(path.read_text(), str(path)) == [], path.name
        env = clips.Environment()
        env.load(str(path))
        env.reset()
        assert env.run() > 0, f"{path.name} fired no rule"
    assert list(tmp_path.iterdir()) == []


def test_builtin_rule_files_pass():
    files = sorted(RULES.glob("*.clp"))
    assert files, f"no built-in rule files in {RULES}"
    for path in files:
        assert check_clp(path.read_text(encoding="utf-8"), str(path)) == [], path.name


def test_a_refused_file_would_really_have_acted(tmp_path, monkeypatch):
    """Why the check exists: CLIPS runs a defglobal's value while loading."""
    monkeypatch.chdir(tmp_path)
    text = '(defglobal ?*x* = (system "touch created-by-clips"))\n'
    (tmp_path / "evil.clp").write_text(text)
    diags = check_clp(text, "evil.clp")
    assert [(d.line, d.code) for d in diags] == [(1, "KB401")]
    with pytest.raises(UnsafeRuleError):
        assert_safe(text, "evil.clp")
    assert not (tmp_path / "created-by-clips").exists()
    clips.Environment().load(str(tmp_path / "evil.clp"))  # what would happen without the check
    assert (tmp_path / "created-by-clips").exists()


def test_function_lists_match_the_clips_in_use():
    """Every function this CLIPS knows is either safe or refused, so none slips through
    as a 'slot' of an unknown template."""
    env = clips.Environment()
    names = {str(f) for f in env.eval("(get-function-list)") if not str(f).startswith("(")}
    assert names - CLIPS_FUNCTIONS == set()
    assert not (SAFE_FUNCTIONS & set(REFUSED_FUNCTIONS))


def test_deep_nesting_is_a_diagnostic_not_a_crash():
    diags = check_clp("(defrule r => " + "(+ 1 " * 5000 + ")" * 5000 + ")", "deep.clp")
    assert [d.code for d in diags] == ["KB301"]


_ALPHABET = st.sampled_from(list('()";\n ?$&|~:=<-ab') + ["system", "defrule", "=>", "deffacts", "test", '"x'])


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(_ALPHABET, max_size=60))
def test_random_text_never_crashes(pieces):
    text = " ".join(pieces)
    t0 = time.perf_counter()
    diags = check_clp(text, "r.clp")
    assert time.perf_counter() - t0 < 1.0
    assert all(d.code.startswith(("KB3", "KB4")) and d.path == "r.clp" for d in diags)


_SOURCES = [p.read_text() for p in sorted(OK.glob("*.clp"))] + [(BAD / "unsafe-positions.clp").read_text()]


@settings(max_examples=150, deadline=None)
@given(st.sampled_from(_SOURCES), st.lists(st.tuples(st.integers(0, 4000), st.sampled_from(list('()";\n?&:=x')),
                                                     st.booleans()), max_size=8))
def test_mutated_programs_never_crash(source, edits):
    text = source
    for pos, ch, insert in edits:
        pos = pos % (len(text) + 1)
        text = text[:pos] + ch + text[pos:] if insert else text[:pos] + text[pos + 1:]
    try:
        diags = check_clp(text, "m.clp")
    except KBError:  # allowed by the contract, though check_clp reports instead of raising
        return
    assert isinstance(diags, list)


# ------------------------------------------------ templates CLIPS might refuse
_FACETS = st.sampled_from([
    "(type SYMBOL)", "(type INTEGER)", "(type INTEGER FLOAT)", "(type LEXEME)", "(type ?VARIABLE)",
    "(type FOO)", "(type SYMBOL SYMBOL)", "(allowed-symbols yes no)", "(allowed-symbols 1 2)",
    "(allowed-strings \"a\" \"b\")", "(allowed-values 1 x)", "(allowed-integers 1 2)",
    "(allowed-numbers 1 2.5)", "(default no)", "(default 1)", "(default \"a\")", "(default x 1)",
    "(default 2.5)", "(default ?DERIVE)", "(default ?NONE)", "(default-dynamic (gensym*))",
    "(default-dynamic (create$ 1 2))", "(range 1 5)", "(cardinality 1 2)"])


@settings(max_examples=300, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(["slot", "multislot"]), st.sampled_from(["open", "load", "s"]),
                          st.lists(_FACETS, max_size=3)), min_size=1, max_size=3))
def test_a_template_trusted_by_the_check_is_one_clips_accepts(slots):
    """A template CLIPS refuses leaves its name an ordered fact, whose nested
    lists CLIPS calls: the check trusts a definition only when CLIPS surely takes it."""
    from kb.clp.definitions import sound_template
    from kb.clp.reader import read_forms

    text = "(deftemplate job " + " ".join(f"({k} {n} {' '.join(f)})" for k, n, f in slots) + ")"
    if not sound_template(read_forms(text)[0]):
        return
    env = clips.Environment()
    env.build(text)  # raises CLIPSError if CLIPS refuses it
    assert env.find_template("job").slots


def test_a_slot_named_like_a_refused_function_in_a_sound_template_is_data():
    text = ("(deftemplate gripper (slot open (type SYMBOL) (allowed-symbols yes no) (default no)))\n"
            "(deffacts g (gripper (open yes)))\n(defrule r => (assert (gripper (open no))))\n")
    assert check_clp(text, "g.clp") == []
    # the same slot after a definition CLIPS refuses (a duplicate slot) is a call
    bad = text.replace("(slot open (type", "(slot open) (slot open (type")
    assert {(d.line, d.code) for d in check_clp(bad, "g.clp")} == {(2, "KB401"), (3, "KB401")}
    # as is one read before the template is defined
    late = "(defrule p (gripper (open ?o)) => )\n" + text
    assert {(d.line, d.code) for d in check_clp(late, "g.clp")} == {(3, "KB401"), (4, "KB401")}


def test_what_clips_evaluates_while_loading_may_not_assert_or_call_the_kb():
    assert _found("(defglobal ?*f* = (assert (go)))") == [(1, "KB404", "assert")]
    assert _found("(deffunction f () 1)\n(defglobal ?*x* = (f))") == [(2, "KB404", "f")]
    assert _found("(defrule r (declare (salience (make-instance a of USER))) => )") == \
        [(1, "KB404", "make-instance")]
    # values and arithmetic are fine; so is a default-dynamic (run at assert). The engine's
    # registered functions, the clock and random numbers are not: the engine first tries each
    # load in a child process, where they would not give what they give in the engine.
    for call in ("(cellsup-now)", "(random 1 6)", "(time)"):
        assert [c for _, c, _ in _found(f"(defglobal ?*t* = (+ 1 {call}))", allowed={"cellsup-now"})] == ["KB404"]
    assert check_clp("(defglobal ?*x* = (+ 1 2) ?*y* = (create$ a b))\n"
                     "(deffunction f () 1)\n(deftemplate t (slot a (default-dynamic (f))))", "g.clp",
                     allowed={"cellsup-now"}) == []


def test_templates_present_in_a_loaded_engine_make_slots():
    """At a shell over a loaded KB the template exists: 'open' is its slot."""
    typed = "(assert (gripper (open yes)))"
    assert _found(typed, templates={"gripper": ["open"]}) == [(1, "KB401", "open")]
    assert check_clp(typed, "<shell>", templates={"gripper": ["open"]}, present={"gripper"}) == []
    # still not while loading, nor in another module
    assert [d.code for d in check_clp("(defglobal ?*g* = " + typed + ")", "<shell>",
                                      present={"gripper"})] == ["KB401", "KB404"]
    assert _found("(defmodule B)\n(defrule r => " + typed + ")", present={"gripper"}) == [(2, "KB401", "open")]


@pytest.mark.parametrize("text", [
    "(defrule r => (assert (command eval)) (bind ?x system) (printout t (create$ open load) crlf))",
    "(defrule r (command ?c&:(eq ?c remove)) => (printout t \"(system \\\"x\\\") \" ?c crlf))",
    "(deftemplate door (slot open (type SYMBOL) (allowed-symbols yes no) (default no)))\n"
    "(defrule r ?d <- (door (open no)) => (modify ?d (open yes)) (assert (door (open yes))))",
    "(defrule r => (printout t (format nil \"%-8s %5d %.3g%n\" name 3 2.5)))",
])
def test_what_engineers_write_passes(text):
    assert check_clp(text, "e.clp") == []


@pytest.mark.parametrize("text", [
    # a redefinition CLIPS refuses takes the first definition with it
    "(deftemplate job (slot remove))\n(deftemplate job (slot remove) (slot remove))\n"
    "(deffacts d (job (remove \"f\")))",
    # an ordered 'job' read first (the first stretch of a file may be MAIN)
    "(deffacts pre (job a b))\n(deftemplate MAIN::job (slot remove))\n(deffacts d (job (remove \"f\")))",
])
def test_a_template_clips_may_not_hold_is_no_template(text):
    assert _found(text) == [(3, "KB401", "remove")]


def test_docs_decide_every_clips_function_once_as_the_check_does():
    """docs/usage-kb.md's table: each function of CLIPS's own list in exactly one
    row, allowed exactly when the check allows it."""
    docs = (HERE.parents[1] / "docs" / "usage-kb.md").read_text()
    rows: dict[str, list[str]] = {}
    for line in docs.splitlines():
        m = re.match(r"\| (allowed|refused) \| .*? \| (.*) \|$", line)
        if m:
            for name in re.findall(r"`([^`]+)`", m.group(2)):
                rows.setdefault(name, []).append(m.group(1))
    env = clips.Environment()
    names = {str(f) for f in env.eval("(get-function-list)") if not str(f).startswith("(")}
    for name in names:
        assert len(rows.get(name, [])) == 1, f"{name}: {rows.get(name)}"
        assert (rows[name][0] == "allowed") == (name in SAFE_FUNCTIONS), name


def test_terminal_reads_and_engine_settings_are_allowed_other_routers_are_not():
    assert check_clp("(deffunction ask () (read) (read t) (readline stdin) (get-char) (read-number))\n"
                     "(defrule r => (set-fact-duplication TRUE) (set-strategy breadth))") == []
    assert [d.code for d in check_clp('(defrule r => (readline data))')] == ["KB401"]
    assert [d.code for d in check_clp('(defrule r => (set-locale "C"))')] == ["KB401"]
    assert [d.code for d in check_clp('(defrule r => (watch facts))')] == ["KB401"]


def test_a_classic_question_and_answer_program_passes_unchanged():
    path = HERE / "clp_interactive" / "meal-advisor.clp"
    assert check_clp(path.read_text(), str(path)) == []


# What a reset evaluates (deffacts and definstances values, a slot's
# ``default-dynamic``) may not read the clock, random numbers or the memory in
# use: the load trial resets too, and a file must not be able to tell the trial
# from the engine's own load and behave well only in the trial.


@pytest.mark.parametrize("text", [
    "(deffacts d (m (mem-used)))",
    "(deffacts d (t (time)))",
    "(deffacts d (r (random 1 5)))",
    "(deftemplate q (slot a (default-dynamic (mem-requests))))",
    "(deftemplate q (slot id (default-dynamic (gensym*))))",
    "(defclass C (is-a USER))\n(definstances i (c of C (x (mem-used))))",
])
def test_what_differs_between_trial_and_load_is_refused_at_reset(text):
    codes = [d.code for d in check_clp(text, "t.clp")]
    assert "KB404" in codes, codes


@pytest.mark.parametrize("text", [
    "(defrule r => (printout t (mem-used) (time) (random 1 5) (gensym*) crlf))",
    "(deffacts d (m 1 (+ 1 2)))",
])
def test_the_same_calls_elsewhere_are_allowed(text):
    assert check_clp(text, "t.clp") == []


def test_expand_spreads_only_into_the_kbs_own_functions():
    """``expand$`` into a deffunction or generic of the KB is allowed (its body is
    checked on its own); into a call whose check reads written arguments, refused."""
    own = "(deffunction f ($?a) (length$ ?a))\n(defgeneric g)\n(defmethod g (?x ?y) (+ ?x ?y))\n"
    assert _found(own + "(defrule r => (f (expand$ (create$ 1 2))) (g (expand$ (create$ 1 2))))") == []
    assert _found(own + '(defrule r => (format t (expand$ (create$ "%400d" 1))))') == [
        (4, "KB401", "expand$"), (4, "KB401", "format")]
    assert _found(own + "(defrule r => (printout t (expand$ (create$ 1 2))))") == [(4, "KB401", "expand$")]
    # what is spread is still walked
    assert _found(own + '(defrule r => (f (expand$ (create$ (system "x")))))') == [(4, "KB401", "system")]


@pytest.mark.parametrize("text, expected", [
    # N1: the module switched while loading; the deffacts' template is not visible in B
    ("(deftemplate MAIN::foo (slot system))\n(defmodule B)\n(defglobal MAIN ?*x* = (set-current-module B))\n"
     "(deffacts d (foo (system \"x\")))", (3, "KB401", "set-current-module")),
    ("(deftemplate MAIN::foo (slot system))\n(defmodule B)\n(defglobal MAIN ?*x* = (focus B))\n"
     "(deffacts d (foo (system \"x\")))", (3, "KB404", "focus")),
    # N2: a fact string is read in the module current when the action runs
    ("(deftemplate MAIN::foo (slot system))\n(defmodule B)\n"
     "(defrule MAIN::r => (focus B) (assert-string \"(foo (system \\\"x\\\"))\"))", (3, "KB401", "system")),
])
def test_nothing_changes_the_module_clips_reads_in_unseen(text, expected):
    assert expected in _found(text)


def test_what_differs_between_the_trial_and_the_engine_is_refused_wherever_a_reset_reaches_it(tmp_path):
    """The load trial resets the same text in a child: what a reset evaluates
    must come out the same there. A deffunction reading (mem-used) called from
    a deffacts value, a test CE or an init handler could tell the two apart and
    crash the real load only (red team: a threshold on mem-used)."""
    from engine.clips import ClipsError, Engine

    def found(text, **kw):
        return [(d.line, d.code) for d in check_clp(text, "t.clp", **kw)]

    deep = "(deffunction zz-m () (mem-used))\n(deffunction zz-w () (if TRUE then (zz-m)))\n"
    assert found(deep + "(deffacts d (a (zz-w)))") == [(3, "KB404")]
    assert found(deep + "(defrule r (a ?x&:(> (zz-w) ?x)) => )") == [(3, "KB404")]
    assert found(deep + "(deftemplate t (slot s (default-dynamic (zz-m))))") == [(3, "KB404")]
    assert found("(defclass K (is-a USER))\n(defmessage-handler K init after () (random))\n"
                 "(definstances i (k of K))") == [(2, "KB404")]
    # what CLIPS frees differs between the trial's environment and the engine's
    assert found("(defglobal ?*m* = (release-mem))\n(deffacts d (a (conserve-mem on)))") == [(1, "KB404"),
                                                                                          (2, "KB404")]
    # a rule action may read them: the trial does not run the rules
    assert found(deep + "(defrule r (a) => (printout t (zz-w) crlf))") == []
    # the engine's registered functions: stand-ins in the trial, so not at a reset;
    # in a rule's conditions they stay allowed
    assert found("(deffacts d (a (py-f)))", allowed={"py-f"}) == [(1, "KB404")]
    assert found("(deffunction w () (py-f))\n(deffacts d (a (w)))", allowed={"py-f"}) == [(2, "KB404")]
    assert found("(defrule r (a ?x&:(py-f ?x)) => )", allowed={"py-f"}) == []
    # across files loaded together: the function in one, the deffacts in the other
    a, b = tmp_path / "a.clp", tmp_path / "b.clp"
    a.write_text("(deffunction zz-m () (+ 0 (mem-used)))\n")
    b.write_text("(deffacts d (a (zz-m)))\n")
    with pytest.raises(ClipsError) as info:
        Engine().load_rules([a, b])
    assert [(d.path, d.line, d.code) for d in info.value.diagnostics] == [(str(b), 1, "KB404")]


def test_long_runs_of_semicolons_parentheses_and_spaces_do_not_hang_the_check():
    """The scan for construct keywords once split a run of ';' into comments in
    2^n ways: 40 of them in a string hung the check (red team)."""
    from tests.fuzz_inputs import bounded

    for body in (";" * 40, ";" * 20000, "(" * 5000 + ";" * 5000, "( " * 5000 + "\n;" * 5000, "(\t;\n" * 5000):
        with bounded():
            assert check_clp(f'(deffacts zz-d (zz "{body}"))', "r.clp") == []
    assert [d.code for d in check_clp('(defrule r (a "(;c\ndefglobal") => )', "r.clp")] == ["KB405"]


_MOVES = ("(defclass ZZ-S (is-a USER) (slot parent) (slot depth (default 0)))\n"
          "(defmessage-handler ZZ-S move ()\n"
          "  (bind ?x (make-instance (gensym) of ZZ-S (parent ?self) (depth (+ ?self:depth 1))))\n"
          "  (if (< (send ?x get-depth) 3) then (send ?x move)))\n")


def test_a_handler_only_rule_actions_reach_may_read_what_differs_between_resets(tmp_path):
    """The classic dilemma2.clp makes its states with (make-instance (gensym)
    ...) in handlers that only a rule action sends to: a reset never runs
    them, so they may name instances with gensym. A handler a reset does run
    is still refused: those of the instances definstances make (init, create,
    the slot messages and what they send), delete (a reset deletes every
    instance), and every handler once a reset sends a message computed at run
    time."""
    from engine.clips import ClipsError, Engine

    def found(text, **kw):
        return [(d.line, d.code) for d in check_clp(text, "t.clp", **kw)]

    rule = "(defrule zz-go => (send (make-instance zz-start of ZZ-S) move))\n"
    assert found(_MOVES + rule) == []
    # the same handler, reached from an init handler of the instances definstances make
    init = "(defmessage-handler ZZ-S init after () (if (= ?self:depth 0) then (send ?self move)))\n"
    assert found(_MOVES + init + "(definstances zz-i (zz-a of ZZ-S))\n") == [(3, "KB404")]
    # a slot message of a definstances' slot value, through a deffunction
    assert found("(defclass ZZ-T (is-a USER) (slot a (create-accessor read)))\n"
                 "(deffunction zz-name () (gensym*))\n"
                 "(defmessage-handler ZZ-T put-a ($?v) (bind ?self:a (zz-name)))\n"
                 "(definstances zz-i (zz-a of ZZ-T (a 1)))\n") == [(3, "KB404")]
    # the message a slot's override-message facet names stands for put-<slot>
    assert found("(defclass ZZ-T (is-a USER) (slot a (override-message zz-set)))\n"
                 "(defmessage-handler ZZ-T zz-set ($?v) (bind ?self:a (gensym)))\n"
                 "(definstances zz-i (zz-a of ZZ-T (a 1)))\n") == [(2, "KB404")]
    # a reset deletes the instances the rules made
    assert found("(defclass ZZ-T (is-a USER))\n(defmessage-handler ZZ-T delete before () (setgen 9))\n") \
        == [(2, "KB404")]
    # a message computed at run time, at a reset: any handler
    assert found(_MOVES + init.replace("move", "(sym-cat mo ve)") + "(definstances zz-i (zz-a of ZZ-S))\n") \
        == [(3, "KB404")]
    # the handler in one file, the definstances in another loaded with it
    a, b = tmp_path / "a.clp", tmp_path / "b.clp"
    a.write_text(_MOVES + init)
    b.write_text("(definstances zz-i (zz-a of ZZ-S))\n")
    with pytest.raises(ClipsError) as info:
        Engine(trust=False).load_rules([a, b])
    assert [(d.path, d.line, d.code) for d in info.value.diagnostics] == [(str(a), 3, "KB404")]
    # text added to a loaded engine: its instances are not in the text, so every handler counts
    eng = Engine(trust=False)
    eng.build("(defclass ZZ-U (is-a USER))")
    with pytest.raises(ClipsError, match="KB404"):
        eng.build("(defmessage-handler ZZ-U zz-m () (gensym))")


def test_an_instance_a_reset_makes_without_a_name_is_refused():
    """CLIPS names an instance made without a name from gensym*'s counter,
    which a reset does not set back: the load trial's reset and a later one
    name it differently (red team: a handler branching on the name)."""
    def found(text):
        return [(d.line, d.code) for d in check_clp(text, "t.clp")]

    cls = "(defclass ZZ-C (is-a USER) (slot a (default 0)))\n"
    init = "(defmessage-handler ZZ-C init after () (printout t ?self crlf))\n"
    assert found(cls + init + "(definstances zz-i (of ZZ-C))\n") == [(3, "KB404")]
    assert found(cls + init + "(definstances zz-i (zz-x of ZZ-C) ([zz-y] of ZZ-C (a 1)))\n") == []
    # the name seen by a rule's conditions, or by a function of what a reset evaluates
    assert found(cls + "(definstances zz-i (of ZZ-C))\n(defrule zz-r (object (is-a ZZ-C) (name ?n)) => )\n") \
        == [(2, "KB404")]
    assert found(cls + "(deffunction zz-n () (length$ (find-all-instances ((?i ZZ-C)) TRUE)))\n"
                 "(definstances zz-i (of ZZ-C))\n(defrule zz-r (zz-go) (test (> (zz-n) 0)) => )\n") \
        == [(3, "KB404")]
    # nothing at the reset sees it (the classic dilemma3.clp): allowed
    assert found(cls + "(definstances zz-i (of ZZ-C))\n(defrule zz-r (object (is-a ZZ-C) (a ?a&:(> ?a 1))) => )\n") \
        == []
    made = "(defmessage-handler ZZ-C init after () (if (= ?self:a 0) then {}))\n(definstances zz-i (zz-x of ZZ-C))\n"
    assert found(cls + made.format("(make-instance of ZZ-C (a 1))")) == [(2, "KB404")]
    assert found(cls + made.format("(duplicate-instance ?self (a 1))")) == [(2, "KB404")]
    assert found(cls + made.format("(duplicate-instance ?self to [zz-z] (a 1))")) == []
    # in a rule action the name may come from the counter
    assert found(cls + "(defrule zz-r => (make-instance of ZZ-C) (duplicate-instance [zz-x]))\n") == []
