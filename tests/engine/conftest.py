"""Fixtures shared by the engine tests: the built-in KB and its pick-and-place plan (one of
each per test module, as they are read-only)."""
from __future__ import annotations

import pytest

from engine.plans import load_plan
from engine.plans import builtin_plan_path




@pytest.fixture(scope="module")
def plan(kb):
    return load_plan(builtin_plan_path(), kb=kb)
