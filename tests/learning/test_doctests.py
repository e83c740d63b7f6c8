"""The examples in the learning modules' docstrings run and give what they show."""
from __future__ import annotations

import doctest
import importlib

import pytest

MODULES = ["learning.dataset", "learning.formats.uci", "learning.formats.paper", "learning.store", "learning.features", "learning.band", "learning.discretize", "learning.discretize.fit",
           "learning.condis", "learning.skil", "learning.export.rules", "learning.evaluate", "learning.synthetic",
           "learning.errors"]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    result = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS)
    assert result.failed == 0
