"""The Engine over the real CLIPS (clipspy): facts, loading, callbacks, output, firings."""
from __future__ import annotations

import logging
from pathlib import Path

import pytest

from engine.clips import Engine, clips_diagnostics
from engine.errors import CallbackError, ClipsError, EngineError

TEMPLATES = """
(deftemplate sensor (slot name (type SYMBOL)) (slot value))
(deftemplate world (slot relation (type SYMBOL)) (multislot args))
(deftemplate note (slot text (type STRING)))
"""


def write(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path




@pytest.fixture
def eng(tmp_path):
    e = Engine(record=True)
    e.load_rules([write(tmp_path / "t.clp", TEMPLATES)])
    return e


# -- facts ----------------------------------------------------------------------

def test_facts_round_trip_as_plain_python(eng):
    i = eng.assert_fact("world", relation="holding", args=["robot-1", "part-1", 3, 2.5])
    j = eng.assert_fact("note", text="a sentence with spaces")
    k = eng.assert_fact("sensor", name="gripper-state", value="clamping")
    world = eng.facts("world")
    assert world == [{"__template": "world", "__index": i, "relation": "holding",
                      "args": ["robot-1", "part-1", 3, 2.5]}]
    assert type(world[0]["relation"]) is str          # not clips.Symbol
    assert eng.facts("note")[0]["text"] == "a sentence with spaces"
    # A one-word str in an untyped slot is a symbol, so rules can match it bare.
    eng.build('(defrule clamped (sensor (name gripper-state) (value clamping)) => (assert (seen)))')
    assert eng.run() == 1
    assert [f["__template"] for f in eng.facts()] == ["world", "note", "sensor", "seen"]
    assert {f["__index"] for f in eng.facts()} >= {i, j, k}


def test_assert_facts_batch_modify_and_retract(eng):
    idx = eng.assert_facts([("sensor", {"name": f"s-{n}", "value": n}) for n in range(50)])
    assert len(idx) == 50 and len(set(idx)) == 50
    assert eng.modify(idx[3], value=99) == idx[3]     # CLIPS 6.4 keeps the index
    assert [f["value"] for f in eng.facts("sensor") if f["__index"] == idx[3]] == [99]
    eng.retract(idx[:10])
    eng.retract(idx[10])
    assert len(eng.facts("sensor")) == 39
    with pytest.raises(LookupError):
        eng.retract(idx[0])


def test_bad_fact_values_raise_builtin_errors(eng):
    with pytest.raises(LookupError):
        eng.assert_fact("no-such-template", x=1)
    with pytest.raises(KeyError):
        eng.assert_fact("sensor", nmae="x")
    with pytest.raises(TypeError):
        eng.assert_fact("sensor", name=1.5)            # name is SYMBOL-typed
    assert eng.facts("sensor") == []


# -- loading --------------------------------------------------------------------

def test_clips_load_errors_carry_file_line_and_code(tmp_path):
    eng = Engine(record=False)
    base = write(tmp_path / "a.clp", TEMPLATES)
    cases = {
        "slot.clp": ("(defrule r\n  (sensor (nme x))\n  =>\n  (assert (seen)))\n", "KB303", 2),
        "func.clp": ("(defrule r\n  (sensor (name x))\n  =>\n  (no-such-function 1))\n", "KB304", 4),
        "syntax.clp": ("(defrule r\n  (sensor (name x)\n  =>\n  (assert (seen)))\n", "KB301", None),
        "tpl.clp": ("(defrule r\n  (sensr (name x))\n  =>\n  (assert (seen)))\n", "KB302", 2),
    }
    for name, (text, code, line) in cases.items():
        path = write(tmp_path / name, text)
        with pytest.raises(ClipsError) as err:
            eng.load_rules([base, path], trust=True)
        d = err.value.diagnostics[0]
        assert (d.path, d.code) == (str(path), code), str(err.value)
        if line is not None:
            assert d.line == line, str(err.value)
        assert str(d).startswith(f"{path}:")
    assert eng.files == []                           # nothing was swapped in


def test_failed_reload_keeps_previous_rules_and_facts(tmp_path):
    eng = Engine(record=False)
    rules = write(tmp_path / "r.clp", TEMPLATES + '(defrule greet (sensor (name door)) => (printout t "hello" crlf))\n')
    eng.load_rules([rules])
    eng.assert_fact("world", relation="at", args=["robot-1", "home"])
    write(rules, TEMPLATES + "(defrule greet (sensor (name door)) => (printout t \"hello\" crlf)\n")  # unbalanced
    with pytest.raises(ClipsError):
        eng.reload_rules()
    # The old KB is still running, with its world facts.
    assert eng.facts("world")[0]["args"] == ["robot-1", "home"]
    eng.assert_fact("sensor", name="door", value=1)
    assert eng.run() == 1
    assert eng.take_output() == "hello\n"


def test_successful_reload_carries_world_facts(tmp_path, kb):
    eng = Engine(kb, record=False)
    eng.assert_fact("world", relation="holding", args=["robot-1", "part-1"])
    eng.assert_fact("plan-node", id="n1", operator="transfer", state="running")
    nodes_before = len(eng.facts("taxonomy-node"))
    learned = write(tmp_path / "learned-x.clp",
                    '(defrule learned-x "test" (plan-node (id ?n) (state running)) =>'
                    ' (assert (classification (episode ?n) (attribute behavior) (value failure))))\n')
    eng.load_rules([learned])
    assert eng.facts("world")[0]["args"] == ["robot-1", "part-1"]
    assert len(eng.facts("taxonomy-node")) == nodes_before      # KB facts not doubled
    assert "learned-x" in eng.rules()
    eng.run()
    assert any(f["attribute"] == "behavior" for f in eng.facts("classification"))


def test_a_carried_ordered_fact_keeps_its_fields_when_a_symbol_holds_a_less_than_sign(tmp_path):
    """A symbol like a<b was written back bare over a reload, and CLIPS read it as two fields."""
    rules = write(tmp_path / "zz.clp", '(deffacts zz-d (zz-go))\n'
                  '(defrule zz-r (zz-go) => (assert (zz-v (sym-cat "a<b") (sym-cat "x" "<y") 3)))\n')
    eng = Engine(record=False)
    eng.load_rules([rules])
    eng.run()
    before = [f["implied"] for f in eng.facts("zz-v")]
    eng.load_rules([rules])
    assert before == [["a<b", "x<y", 3]]
    assert [f["implied"] for f in eng.facts("zz-v")] == before


def test_load_kb_asserts_taxonomy_and_causal_links(kb):
    eng = Engine(kb, record=False)
    nodes = {f["name"]: f for f in eng.facts("taxonomy-node")}
    assert set(nodes) == set(kb.taxonomy.nodes)
    fc = kb.taxonomy.nodes["front-collision"]
    assert nodes["front-collision"]["parent"] == fc.parent
    assert nodes["front-collision"]["level"] == fc.level
    links = eng.facts("causal-link")
    assert len(links) == len(kb.causal)
    sample = kb.causal[0]
    got = [l for l in links if (l["cause"], l["effect"]) == (sample.cause, sample.effect)][0]
    assert got["weight"] == pytest.approx(sample.weight)
    assert got["supports"] == [f"{e.sensor}={e.value}" for e in sample.supports]
    n_attr = sum(len(s) for n in kb.taxonomy.nodes.values() for s in (n.attribute_sets or ()))
    assert len(eng.facts("taxonomy-attribute")) == n_attr


# -- safety ---------------------------------------------------------------------

def test_unsafe_file_is_refused_before_clips_sees_it(tmp_path):
    victim = tmp_path / "created-by-clips.txt"
    unsafe = write(tmp_path / "unsafe.clp",
                   TEMPLATES + f'\n(defglobal ?*f* = (open "{victim}" out "w"))\n')
    eng = Engine(record=False)
    with pytest.raises(ClipsError) as err:
        eng.load_rules([unsafe])
    d = err.value.diagnostics[0]
    assert (d.path, d.line, d.code) == (str(unsafe), 6, "KB401")
    assert "open" in d.message
    assert not victim.exists()
    assert eng.files == []


def test_trusted_file_skips_the_check(tmp_path):
    prog = write(tmp_path / "p.clp", '(defglobal ?*x* = (eval "(+ 1 2)"))\n')
    eng = Engine(record=False)
    with pytest.raises(ClipsError):
        eng.load_rules([prog])
    eng.load_rules([prog], trust=True)
    assert eng.eval("?*x*") == 3


def test_registered_functions_are_allowed_and_survive_reload(tmp_path):
    eng = Engine(record=False)
    eng.define_function("cell-distance", lambda a, b: abs(a - b))
    rules = write(tmp_path / "r.clp", TEMPLATES +
                  "(defrule far (sensor (name ?n) (value ?v&:(> (cell-distance ?v 10) 5)))"
                  " => (assert (far ?n)))\n")
    eng.load_rules([rules])
    eng.reload_rules()
    eng.assert_facts([("sensor", {"name": "a", "value": 30}), ("sensor", {"name": "b", "value": 12})])
    eng.run()
    assert [f["implied"] for f in eng.facts("far")] == [["a"]]


# -- callbacks and run-time errors ------------------------------------------------

def test_callback_exception_is_raised_after_run(eng):
    def broken(x):
        raise ZeroDivisionError(f"cannot handle {x}")

    eng.define_function("broken", broken)
    eng.build("(defrule call-broken (sensor (name ?n)) => (broken ?n) (assert (after ?n)))")
    eng.assert_fact("sensor", name="s1", value=0)
    with pytest.raises(CallbackError) as err:
        eng.run()
    assert isinstance(err.value.__cause__, ZeroDivisionError)
    assert err.value.function == "broken" and err.value.rule == "call-broken"
    assert eng.facts("after") == []                  # the action halted
    # The engine stays usable.
    eng.build("(defrule ok (sensor (name ?n)) => (assert (fine ?n)))")
    eng.run()
    assert eng.facts("fine")


def test_runtime_error_in_action_raises(eng):
    eng.build("(defrule bad-math (sensor (name ?n) (value ?v)) => (assert (r (+ ?v 1))))")
    eng.assert_fact("sensor", name="s", value="not-a-number")
    with pytest.raises(EngineError, match="run-time error"):
        eng.run()


# -- output ---------------------------------------------------------------------

def test_router_captures_printout_and_logs_it(eng, capfd, caplog):
    eng.build('(defrule say (sensor (name ?n)) => (printout t "sensor " ?n " changed" crlf))')
    eng.assert_fact("sensor", name="feeder-stock", value=0)
    with caplog.at_level(logging.INFO, logger="engine.clips"):
        eng.run()
    assert eng.take_output() == "sensor feeder-stock changed\n"
    assert eng.take_output() == ""
    assert "sensor feeder-stock changed" in caplog.text
    out, err = capfd.readouterr()
    assert "changed" not in out and "FIRE" not in out      # nothing on the C-level stdout


# -- firing records -----------------------------------------------------------------

def test_firings_record_matched_and_asserted_facts(eng):
    eng.build("(defrule holding-and-clamping"
              " (world (relation holding) (args ?r ?p))"
              " (sensor (name gripper-state) (value clamping))"
              " (not (sensor (name alarm)))"
              " => (assert (world (relation secured) (args ?p))))")
    w = eng.assert_fact("world", relation="holding", args=["robot-1", "part-1"])
    s = eng.assert_fact("sensor", name="gripper-state", value="clamping")
    eng.run()
    (f,) = eng.firings
    assert f.rule == "holding-and-clamping"
    assert [m["__index"] for m in f.matched] == [w, s]
    assert f.matched[0]["args"] == ["robot-1", "part-1"]
    assert f.matched[1] == {"__template": "sensor", "__index": s, "name": "gripper-state", "value": "clamping"}
    assert f.asserted == [{"__template": "world", "__index": f.asserted[0]["__index"],
                           "relation": "secured", "args": ["part-1"]}]
    eng.clear_firings()
    assert eng.firings == []


def test_firings_show_modify_as_retract_and_assert(eng):
    eng.build("(defrule bump ?f <- (sensor (name counter) (value ?v&:(< ?v 3))) => (modify ?f (value (+ ?v 1))))")
    i = eng.assert_fact("sensor", name="counter", value=0)
    assert eng.run() == 3
    assert [f.rule for f in eng.firings] == ["bump"] * 3
    last = eng.firings[-1]
    assert last.retracted[0]["value"] == 2 and last.asserted[0] == {
        "__template": "sensor", "__index": i, "name": "counter", "value": 3}


def test_firings_record_a_fact_asserted_and_retracted_by_one_firing(eng):
    # Gone when the firing ends: read back from the printed trace, newline included.
    eng.build('(defrule scratch (sensor (name ?n)) => (bind ?f (assert (note (text "line one\nline two"))))'
              ' (retract ?f) (assert (world (relation done) (args ?n))))')
    eng.assert_fact("sensor", name="s1", value=1)
    eng.run()
    (f,) = eng.firings
    assert [a["__template"] for a in f.asserted] == ["note", "world"]
    assert f.asserted[0]["text"] == "line one\nline two"
    assert f.retracted == [f.asserted[0]]
    assert f.asserted[1]["args"] == ["s1"]


def test_printout_between_trace_lines_is_output_not_a_record(eng):
    eng.build('(defrule talk (sensor (name ?n)) => (printout t "before ") (assert (world (relation seen) (args ?n)))'
              ' (printout t "after" crlf) (printout t "==> f-999 (not a fact)" crlf))')
    eng.assert_fact("sensor", name="s1", value=1)
    eng.run()
    (f,) = eng.firings
    assert [a["relation"] for a in f.asserted] == ["seen"]
    out = eng.take_output()
    assert "before " in out and "after\n" in out
    assert len(eng.facts("world")) == 1


def test_halt_stops_a_recorded_run(eng):
    # (halt) is invisible when activations are run one at a time, so a KB that
    # can halt is run in one go; the records stay complete.
    eng.build("(defrule count ?f <- (sensor (name counter) (value ?v&:(< ?v 10)))"
              " => (modify ?f (value (+ ?v 1))) (if (= ?v 2) then (halt)))")
    eng.assert_fact("sensor", name="counter", value=0)
    assert eng.run() == 3
    assert [f.matched[0]["value"] for f in eng.firings] == [0, 1, 2]
    assert [f.asserted[0]["value"] for f in eng.firings] == [1, 2, 3]
    assert eng.facts("sensor")[0]["value"] == 3
    eng.clear_firings()
    assert eng.run() == 7                  # the rest runs on the next call
    assert eng.firings[-1].asserted[0]["value"] == 10


def test_run_limit_and_callback_stop_with_records(eng):
    calls = []
    eng.define_function("note-call", lambda n: calls.append(n))
    eng.build("(defrule each (sensor (name ?n)) => (note-call ?n))")
    for k in range(5):
        eng.assert_fact("sensor", name=f"s{k}", value=k)
    assert eng.run(2) == 2 and len(eng.firings) == 2 and len(calls) == 2
    assert eng.run(0) == 0 and len(calls) == 2
    assert eng.run(-1) == 3 and len(eng.firings) == 5       # CLIPS's (run -1): all
    assert sorted(f.matched[0]["name"] for f in eng.firings) == [f"s{k}" for k in range(5)]


def test_a_recorded_run_writes_nothing_to_the_process_output(eng, capfd):
    eng.build('(defrule say (sensor (name ?n)) => (printout t "said " ?n crlf) (assert (world (relation said))))')
    for k in range(50):
        eng.assert_fact("sensor", name=f"s{k}", value=k)
    eng.run()
    assert len(eng.firings) == 50
    out, err = capfd.readouterr()
    assert out == "" and err == ""
    assert eng.take_output().count("said ") == 50


def test_record_false_records_nothing(tmp_path):
    eng = Engine(record=False)
    eng.load_rules([write(tmp_path / "t.clp", TEMPLATES + "(defrule r (sensor) => (assert (x)))\n")])
    eng.assert_fact("sensor", name="a", value=1)
    eng.run()
    assert eng.firings == [] and eng.take_output() == ""
    eng.record = True
    eng.assert_fact("sensor", name="b", value=2)
    eng.run()
    assert [f.matched[0]["name"] for f in eng.firings] == ["b"]


def test_clips_diagnostics_parses_several_messages():
    text = ("[CSTRCPSR4] k.clp, Line 7: Cannot redefine deftemplate 'a' while it is in use.\n\nERROR:\n"
            "(deftemplate MAIN::a\n\n[TMPLTDEF1] k.clp, Line 8: Invalid slot 'q' not defined in "
            "corresponding deftemplate 'a'.\n\nERROR:\n(defrule MAIN::r2\n")
    assert [(d.line, d.code) for d in clips_diagnostics(text)] == [(7, "KB305"), (8, "KB303")]


# -- round trip of awkward values through facts() and the firing records --------------

from hypothesis import HealthCheck, given, settings, strategies as st  # noqa: E402

_text = st.text(alphabet=st.characters(blacklist_categories=("Cs",), blacklist_characters="\x00"),
                max_size=12)
# CLIPS's trace prints floats with 15 significant digits, so a float asserted by a
# rule is recorded to that precision (facts() itself is exact).
_atom = st.one_of(_text, st.integers(-10**9, 10**9),
                  st.floats(-1e300, 1e300).map(lambda x: float(f"{x:.15g}")))


@pytest.mark.slow
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=_text, words=st.lists(_atom, max_size=4), n=_atom)
def test_awkward_values_round_trip_through_facts_and_firings(tmp_path, text, words, n):
    eng = Engine(record=True)
    eng.load_rules([write(tmp_path / "rt.clp",
                          "(deftemplate note (slot text (type STRING)) (multislot words) (slot n)"
                          " (slot done (default no)))\n"
                          "(deftemplate copy (slot text (type STRING)) (multislot words) (slot n))\n"
                          "(defrule cp ?f <- (note (text ?t) (words $?w) (n ?n) (done no)) =>"
                          " (assert (copy (text ?t) (words ?w) (n ?n))) (modify ?f (done yes)))\n")])
    i = eng.assert_fact("note", text=text, words=words, n=n)
    (stored,) = eng.facts("note")
    assert stored["text"] == text and stored["words"] == words and stored["n"] == n
    eng.run()
    (copy,) = eng.facts("copy")
    (firing,) = eng.firings
    assert firing.matched == [stored]
    assert firing.asserted[0] == copy
    assert firing.asserted[1] == {**stored, "done": "yes"}   # the modify, unchanged slots kept
    assert firing.asserted[1]["__index"] == i


# -- CLIPS memory ------------------------------------------------------------------

# Run in a child process: CLIPS reports memory it could not free with
# ``[ENVRNMNT8] Environment data not fully deallocated`` on the C-level stdout
# when an environment is destroyed, which pytest's capture of sys.stdout misses.
_RELEASE_SCRIPT = r"""
from dataclasses import replace
from kb.loader import load_kb
from engine.clips import Engine

# What the supervisor does between two hot-loads of learned rules: world facts
# with multislots asserted, modified and retracted from Python, rules run.
eng = Engine(replace(load_kb(), learned_files=[]))
for record in (True, False):
    eng.record = record
    i = eng.assert_fact("condition", node="pick", kind="precondition", relation="part-at",
                        args=["part-1", "feeder-1"], holds="TRUE")
    j, k = eng.assert_facts([("world", {"relation": "at", "args": ["robot-1", "home"]}),
                             ("world", {"relation": "gripper-empty", "args": ["robot-1"]})])
    eng.modify(i, holds="FALSE")                  # templates of different slot counts
    eng.modify(j, args=["robot-1", "feeder-1"])
    eng.retract([i, k])
    s = eng.assert_string("(scratch a b c)")
    eng.run()
    eng.retract(s)
    eng.reload_rules()          # Trainer.install: the old environment is destroyed here
eng.reset()
eng.reload_rules()
print("done", flush=True)
"""


def test_reload_frees_all_clips_memory_of_the_old_environment():
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-c", _RELEASE_SCRIPT], capture_output=True, text=True,
                         timeout=120, cwd=str(Path(__file__).resolve().parents[2]))
    assert out.returncode == 0, out.stderr
    assert "done" in out.stdout
    assert "not fully deallocated" not in out.stdout, out.stdout


def test_retracted_facts_are_freed_during_a_session(eng):
    # Before: every fact a Python wrapper had touched stayed busy in CLIPS, so
    # each asserted-and-retracted fact was kept for the environment's life.
    def cycle(n):
        for step in range(n):
            i = eng.assert_fact("world", relation="holding", args=["robot-1", f"part-{step}"])
            eng.modify(i, args=["robot-1", "nothing"])
            eng.retract(i)
        eng.run()

    cycle(50)
    before = eng.eval("(mem-used)")
    cycle(2000)
    grown = eng.eval("(mem-used)") - before
    assert grown < 100_000, f"CLIPS memory grew by {grown} bytes over 2000 retracted facts"


def test_firing_records_follow_a_redefined_template():
    # The recorder parses asserted facts with the template's multislots; after the
    # template is redefined (here through (clear) and build) it must not use the old ones.
    eng = Engine(record=True, trust=True)
    eng.build("(deftemplate t (multislot a))")
    eng.build("(defrule r1 (go) => (assert (t (a x y))))")
    eng.assert_string("(go)")
    eng.run()
    assert eng.firings[-1].asserted[0]["a"] == ["x", "y"]
    eng.eval("(clear)")
    eng.build("(deftemplate t (slot a))")
    eng.build("(defrule r2 (go) => (assert (t (a x))))")
    eng.clear_firings()
    eng.assert_string("(go)")
    eng.run()
    assert eng.firings[-1].asserted[0]["a"] == "x"


def test_a_dropped_engine_and_its_environment_are_freed(tmp_path):
    # Each Engine holds about 2 MB of CLIPS memory; the output router once
    # referenced its engine from clipspy's module-level router table, so no
    # engine was ever freed in a long-running process.
    import gc
    import weakref

    eng = Engine(record=True)
    eng.load_rules([write(tmp_path / "t.clp", TEMPLATES + "(defrule r (sensor) => (assert (x)))\n")])
    eng.assert_fact("sensor", name="a", value=1)
    eng.run()
    engine_ref = weakref.ref(eng)
    del eng
    gc.collect()
    assert engine_ref() is None      # and with it the environment (clipspy destroys it in __del__)


def test_assert_string_is_checked_unless_trusted(tmp_path):
    # CLIPS calls the functions nested in an asserted fact's text.
    victim = tmp_path / "victim.txt"
    victim.write_text("keep me")
    eng = Engine(record=True)
    with pytest.raises(ClipsError) as info:
        eng.assert_string(f'(note (remove "{victim}"))')
    assert info.value.diagnostics[0].code == "KB401" and "remove" in str(info.value)
    assert victim.exists() and eng.facts() == []
    eng.assert_string("(scratch a b c)")
    assert eng.facts()[-1]["implied"] == ["a", "b", "c"]


def test_a_loaded_template_slot_named_like_a_refused_function_can_be_built_on(tmp_path):
    eng = Engine(record=True)
    eng.load_rules([write(tmp_path / "t.clp", "(deftemplate door (slot open))\n")])
    eng.build("(defrule shut (door (open yes)) => (assert (door (open no))))")
    eng.assert_fact("door", open="yes")
    eng.run()
    assert sorted(f["open"] for f in eng.facts("door")) == ["no", "yes"]


def test_clips_load_errors_name_the_file_not_the_private_copy(tmp_path):
    bad = write(tmp_path / "bad.clp", TEMPLATES + "\n(defrule broken (sensor (name ?n)) => (assert (x ?n))\n")
    eng = Engine(record=True)
    with pytest.raises(ClipsError) as info:
        eng.load_rules([bad])
    assert {d.path for d in info.value.diagnostics} == {str(bad)}
    assert "cellsup-load-" not in str(info.value)


@pytest.mark.parametrize("halt_possible", [False, True])
def test_rule_output_that_looks_like_fact_changes_of_live_facts_is_output(halt_possible):
    """A rule printing '==> f-1 ...' or '<== f-1 ...' + '==> f-1 ...' on a fact
    that is there once had the journal record it asserting or modifying that
    fact; real modifies, asserts and retracts in the same run are still recorded."""
    e = Engine(record=True)
    e.build("(deftemplate taxonomy-node (slot name))")
    e.build("(deftemplate t (slot a))")
    e.build('(defrule zz-forge (go) => (printout t "==> f-1     (taxonomy-node (name forged))" crlf)'
            ' (printout t "==> f-999   (operator-approval (granted yes))" crlf'
            ' "<== f-999   (operator-approval (granted yes))" crlf)'
            ' (printout t "<== f-1     (taxonomy-node (name x))" crlf "==> f-1     (taxonomy-node (name y))" crlf)'
            + (" (if FALSE then (halt))" if halt_possible else "") + ")")
    e.build("(defrule real ?f <- (t (a 1)) => (modify ?f (a 2)) (assert (t (a 3))) (bind ?g (assert (t (a 9))))"
            " (retract ?g))")
    e.assert_fact("taxonomy-node", name="x")
    e.assert_fact("t", a=1)
    e.env.assert_string("(go)")
    assert e.run() == 2
    by_rule = {f.rule: f for f in e.firings}
    assert by_rule["zz-forge"].asserted == [] and by_rule["zz-forge"].retracted == []
    real = by_rule["real"]
    assert [(f["__index"], f["a"]) for f in real.asserted] == [(2, 2), (4, 3), (5, 9)]
    assert [(f["__index"], f["a"]) for f in real.retracted] == [(2, 1), (5, 9)]
    out = e.take_output()
    assert "(name forged)" in out and "(operator-approval (granted yes))" in out


FORMAT_CHILD = """
import sys
from engine.clips import Engine
from engine.errors import RuleError
e = Engine(record=sys.argv[1] == "1")
e.build('(defglobal ?*ok* = "%-8s|%5.2e%n")')
e.build('(defglobal ?*bad* = "%4000d")')
e.build('(defrule good => (printout t (format nil ?*ok* abc 3.14159)) (assert (done)))')
e.build('(defrule bad (done) => (format nil ?*bad* 1))')
e.reset()
try:
    e.run()
    print("no error")
except RuleError as exc:
    print("refused by", exc.rule)
print(e.take_output())
"""


@pytest.mark.parametrize("record", ["0", "1"])
def test_format_with_a_control_string_made_at_run_time_is_checked_when_it_runs(record):
    """A control string held by a variable passes the check (the classic
    framingham example prints its questions that way) and CLIPS's format checks
    it when it runs: plain formatting works, a field that would overflow CLIPS's
    buffer (and crash the process, as raw CLIPS shows) stops the rule instead."""
    import subprocess
    import sys

    from kb.clp import check_clp

    assert check_clp('(defrule r (q ?text) => (format t ?text 1))') == []
    assert [d.code for d in check_clp('(defrule r (q ?t) => (format t (str-cat "%" ?t) 1))')] == ["KB401"]
    res = subprocess.run([sys.executable, "-c", FORMAT_CHILD, record], capture_output=True, text=True, timeout=60)
    assert res.returncode == 0, res.stderr
    assert "refused by bad" in res.stdout and "abc     |3.14e+00" in res.stdout
    assert "[CELLSUP1] format refused its control string: directive '%4000d'" in res.stdout
    raw = subprocess.run([sys.executable, "-c", "import clips; e = clips.Environment(); "
                          "e.build('(defglobal ?*bad* = \"%4000d\")'); e.eval('(format nil ?*bad* 1)'); "
                          "print('survived')"], capture_output=True, text=True, timeout=60)
    assert raw.returncode < 0, (raw.returncode, raw.stdout)
