"""Where the check reads an argument as data (a fact's slot name, a slot
override's name) only CLIPS's own functions, by their exact names, count: the
KB's functions take expressions whatever their names, and a list where a name
belongs is checked as code."""
from __future__ import annotations

import pytest

from kb.clp import check_clp


@pytest.mark.parametrize("name", ["zz-modify-instance", "zz-message-modify-instance", "my-duplicate-instance",
                                  "zz-active-duplicate-instance"])
def test_a_kb_function_named_like_an_instance_function_takes_expressions(name):
    text = (f"(deffunction {name} ($?a) TRUE)\n"
            f'(defrule zz-r => ({name} x (system "true")))\n')
    diags = check_clp(text, "n.clp")
    assert [(d.line, d.code) for d in diags] == [(2, "KB401")] and "'system'" in diags[0].message


def test_a_function_of_another_file_named_so_takes_expressions_too():
    text = '(defrule zz-r => (zz-modify-instance x (system "true")))\n'
    diags = check_clp(text, "n.clp", deffunctions=frozenset({"zz-modify-instance"}))
    assert [(d.line, d.code) for d in diags] == [(1, "KB401")]


@pytest.mark.parametrize("change", ["modify", "duplicate"])
def test_a_list_in_a_slot_names_place_is_checked(change):
    # CLIPS refuses this syntax; the check refuses the call in it all the same
    text = f'(deftemplate t (slot a))\n(defrule r ?f <- (t) => ({change} ?f ((system "x") 1)))\n'
    assert [(d.line, d.code) for d in check_clp(text, "s.clp")] == [(2, "KB401")]


def test_the_real_instance_functions_still_read_slot_names_as_data():
    text = ("(defclass C (is-a USER) (slot remove))\n"
            "(defrule r => (make-instance c of C) (modify-instance [c] (remove 1))"
            " (message-duplicate-instance [c] to d (remove 2)))\n")
    assert check_clp(text, "ok.clp") == []
