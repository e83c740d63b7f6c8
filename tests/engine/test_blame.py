"""A run's fault is charged to the rule CLIPS was running, never to a rule
named in text.

A --rules file printed "actions of defrule 'mon-precondition-not-met'" to
stderr, then caused an error that names no rule; a --rules file defined a rule
with a shipped rule's name in a module of its own. Both times the shipped
file was blamed and supervision stopped, instead of going on without the bad
file (red team). The rule now comes from CLIPS's firing callbacks,
module-qualified.
"""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from engine.clips import Engine
from engine.errors import BudgetError, RuleError

ROOT = Path(__file__).parents[2]
_PLAN = ROOT / "examples" / "plans" / "pick-and-place.yaml"
_SHIPPED = "mon-precondition-not-met"

INJECT = ("(deffacts zz-d (zz-go))\n"
          f"(defrule zz-p (zz-go) => (printout stderr \"note: in the actions of defrule '{_SHIPPED}' \" crlf) "
          "(assert (zz-boom)))\n"
          "(defrule zz-bad (zz-boom) (test (> (div 1 0) 0)) => )\n")
MODULE = ("(defmodule ZZ)\n(deffacts ZZ::zz-d (zz-go))\n"
          f"(defrule ZZ::{_SHIPPED} (zz-go) => (printout t \"zz in ZZ\" crlf) (bind ?x (div 1 0)))\n"
          "(defrule MAIN::zz-f => (focus ZZ))\n")


def _beside_a_shipped_name(tmp_path, text: str, **options) -> tuple[Engine, Path]:
    """An engine that loaded a file defining a rule of the shipped name, then ``text``'s file."""
    a, b = tmp_path / "a.clp", tmp_path / "b.clp"
    a.write_text(f"(defrule {_SHIPPED} (zz-never) => )\n")
    b.write_text(text)
    eng = Engine(trust=False, **options)
    eng.load_rules([a, b])
    eng.reset()
    return eng, b


def test_printed_text_naming_a_rule_is_not_blame(tmp_path):
    eng, b = _beside_a_shipped_name(tmp_path, INJECT)
    with pytest.raises(RuleError) as info:
        eng.run()
    assert (info.value.rule, info.value.file) == ("zz-p", str(b))


def test_a_rule_of_another_module_is_its_own_files(tmp_path):
    eng, b = _beside_a_shipped_name(tmp_path, MODULE)
    assert eng.rules_by_file == {str(tmp_path / "a.clp"): [_SHIPPED], str(b): ["zz-f", f"ZZ::{_SHIPPED}"]}
    with pytest.raises(RuleError) as info:
        eng.run()
    assert (info.value.rule, info.value.file) == (f"ZZ::{_SHIPPED}", str(b))


def test_a_budget_names_the_rule_whose_actions_were_halted_not_a_printed_one(tmp_path):
    eng, b = _beside_a_shipped_name(tmp_path, "(deffacts zz-d (zz-go))\n"
                                    f"(defrule zz-spin (zz-go) => (printout t \"[PRCCODE4] Execution halted during "
                                    f"the actions of defrule '{_SHIPPED}'.\" crlf) (while TRUE))\n", max_seconds=0.5)
    with pytest.raises(BudgetError) as info:
        eng.run()
    assert (info.value.rule, info.value.file) == ("zz-spin", str(b))


@pytest.mark.slow
@pytest.mark.parametrize("text", [INJECT, MODULE], ids=["printed", "module"])
def test_supervision_goes_on_without_the_rules_file_that_erred(text, tmp_path):
    clp = tmp_path / "bad.clp"
    clp.write_text(text)
    res = subprocess.run([sys.executable, "-m", "engine", "run", str(_PLAN), "--rules", str(clp), "--journal",
                          str(tmp_path / "j.db"), "--nominal-runs", "0"], capture_output=True, text=True,
                         timeout=240, cwd=tmp_path)
    assert f"\n{clp}: [KB310] CLIPS stopped a rule's actions on an error" in "\n" + res.stderr, res.stderr
    assert "goes on with the knowledge base's own rules" in res.stderr, res.stderr
    assert "20-monitoring.clp: [KB310]" not in res.stderr and "not in --rules" not in res.stderr, res.stderr


def test_the_firing_records_name_the_rule_of_the_module_that_fired(tmp_path):
    a, b = tmp_path / "a.clp", tmp_path / "b.clp"
    a.write_text("(defrule MAIN::zz-x (zz-never) => )\n")
    b.write_text("(defmodule ZZ)\n(deffacts ZZ::zz-d (zz-go))\n(defrule ZZ::zz-x (zz-go) => )\n"
                 "(defrule MAIN::zz-f => (focus ZZ))\n")
    eng = Engine(trust=False)
    eng.load_rules([a, b])
    eng.reset()
    eng.run()
    assert [f.rule for f in eng.firings] == ["zz-f", "ZZ::zz-x"]
