"""What a reset evaluates (deffacts and definstances values, a slot's
``default-dynamic``) may not read the clock, random numbers or the memory in
use: the load trial resets too, and a file must not be able to tell the trial
from the engine's own load and behave well only in the trial."""
from __future__ import annotations

import pytest

from kb.clpsafe import check_clp


@pytest.mark.parametrize("text", [
    "(deffacts d (m (mem-used)))",
    "(deffacts d (t (time)))",
    "(deffacts d (r (random 1 5)))",
    "(deftemplate q (slot a (default-dynamic (mem-requests))))",
    "(defclass C (is-a USER))\n(definstances i (c of C (x (mem-used))))",
])
def test_what_differs_between_trial_and_load_is_refused_at_reset(text):
    codes = [d.code for d in check_clp(text, "t.clp")]
    assert "KB404" in codes, codes


@pytest.mark.parametrize("text", [
    "(defrule r => (printout t (mem-used) (time) (random 1 5) crlf))",
    "(deftemplate q (slot id (default-dynamic (gensym*))))",
    "(deffacts d (m 1 (+ 1 2)))",
])
def test_the_same_calls_elsewhere_are_allowed(text):
    assert check_clp(text, "t.clp") == []
