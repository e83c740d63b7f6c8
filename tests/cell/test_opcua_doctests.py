"""The examples in the OPC UA boundary's docstrings run and give what they show."""
from __future__ import annotations

import doctest
import importlib

import pytest

MODULES = ["cell.link", "cell.opcua.codec", "cell.opcua.errors", "cell.opcua.mapping", "cell.opcua.security",
           "cell.opcua.link", "engine.supervisor.remote"]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    result = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS)
    assert result.failed == 0 and result.attempted > 0
