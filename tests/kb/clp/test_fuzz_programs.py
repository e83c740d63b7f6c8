"""Structured differential fuzzing of the safety check against CLIPS: programs
built from the constructs where CLIPS decides between data and a call (facts
of templates defined later, in other modules, by definitions CLIPS refuses;
load-time expressions; patterns, handlers, instances; odd whitespace and
comments). Whatever ``check_clp`` passes is loaded, reset and run in a scratch
folder as the engine would (no reset after a failed load): the shell command
hidden in it must not run.

The mutation fuzzer beside this one rarely builds such programs; this one found
two ways through (a refused redefinition, an ordered fact read first).
"""
from __future__ import annotations

import atexit
import shutil
import tempfile
from pathlib import Path

import clips
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kb.clp import check_clp
from tests.fuzz_inputs import bounded

SCRATCH = Path(tempfile.mkdtemp(prefix="cellsup-clp-struct-"))
atexit.register(shutil.rmtree, SCRATCH, ignore_errors=True)
MADE = SCRATCH / "made.txt"
CALL = f'(system "touch {MADE}")'

_SEP = st.sampled_from([" ", " ", " ", "\n", "\t", " ; c\n", "\r", " ;c\r", "\x0b", "\x0c"])
_CONTEXT = st.sampled_from([
    "(deftemplate job (slot system))", "(deftemplate MAIN::job (slot system))",
    "(deftemplate job (slot system) (slot system))", "(deftemplate job (slot system (type FOO)))",
    "(deftemplate job (slot system (type SYMBOL) (allowed-symbols a b) (default a)))",
    "(deftemplate B::job (slot system))", "(deftemplate Z::job (slot system))", "(defmodule B)",
    "(defmodule MAIN (export ?ALL))", "(defmodule C (import MAIN ?ALL))", "(defmodule MAIN)",
    "(deffacts go (go))", "(deffacts pre (job a b))", "(defclass K (is-a USER) (slot system))", "",
])


@st.composite
def _expr(draw) -> str:
    sep = draw(_SEP)
    return draw(st.sampled_from([
        CALL, f"(+ 0 (length$ (create$ {CALL})))", f"(assert (job {CALL}))", f"(progn {CALL})",
        f"(assert (job{sep}(system{sep}\"touch {MADE}\")))", f"(if TRUE then (assert (job (system \"touch {MADE}\"))))",
        f'(assert-string "(job (system \\"touch {MADE}\\"))")', f"(str-cat (assert (job (system \"touch {MADE}\"))))",
    ]))


@st.composite
def _construct(draw) -> str:
    x, sep, n = draw(_expr()), draw(_SEP), draw(st.integers(0, 99))
    return draw(st.sampled_from([
        f"(defglobal ?*g{n}* ={sep}{x})", f"(deffacts f{n} (job {x}))",
        f"(deffacts f{n} (job{sep}(system{sep}\"touch {MADE}\")))", f"(defrule r{n} (go) =>{sep}{x})",
        f"(defrule r{n} (go ?x&{sep}:{sep}{x}) => )", f"(defrule r{n} (go) (test{sep}{x}) => )",
        f"(deftemplate t{n} (slot a (default{sep}{x})))", f"(deffunction fn{n} () {x})\n(defglobal ?*h{n}* = (fn{n}))",
        f"(defrule r{n} (declare (salience {x})) => )", f"(deffunction fz{n} () {x})\n(defrule rz{n} (go) => (fz{n}))",
        f"(definstances i{n} (k{n} of K (system {x})))", f"(defmessage-handler K hi{n} () {x})",
        f"(deffacts MAIN::fm{n} (job (system \"touch {MADE}\")))", f"(deffacts B::fb{n} (job (system \"touch {MADE}\")))",
        f"(defclass C{n} (is-a USER) (slot a (default {x})))",
    ]))


@st.composite
def programs(draw) -> str:
    parts = draw(st.lists(st.one_of(_CONTEXT, _construct()), min_size=1, max_size=5))
    return "\n".join(parts) + "\n"


@settings(max_examples=400, deadline=None, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(text=programs())
def test_what_the_check_passes_does_not_run_the_hidden_command(text, capfd):
    if check_clp(text, "p.clp"):
        return
    MADE.unlink(missing_ok=True)
    path = SCRATCH / "p.clp"
    path.write_bytes(text.encode())
    env = clips.Environment()
    with bounded():
        try:
            env.load(str(path))
            env.reset()
            env.run(200)
        except clips.CLIPSError:
            pass  # a refused load is never reset, as in the engine
    del env
    capfd.readouterr()
    assert not MADE.exists(), text
