"""Fixtures shared by the engine tests: the built-in KB's pick-and-place plan, and nominal
bands learned on a module's own simulated cell (one of each per test module)."""
from __future__ import annotations

import pytest

from engine.clips import Engine
from engine.plans import builtin_plan_path, load_plan
from engine.supervisor import Supervisor
from engine.tutor import Trainer


@pytest.fixture(scope="module")
def plan(kb):
    return load_plan(builtin_plan_path(), kb=kb)


@pytest.fixture(scope="module")
def bands(request, kb, plan, cell):
    """Nominal training on the module's ``cell``: the plan run ``NOMINAL_RUNS`` times (a module
    attribute, default 8) without bands, each motion's traces -> its band."""
    engine = Engine(kb)
    cell.sim.reseed(1000)      # the same bands whichever test comes first
    runs = getattr(request.module, "NOMINAL_RUNS", 8)
    traces = cell.nominal_traces(
        plan, lambda: Supervisor(kb, engine, port=cell.new_port(plan), before_node=cell.before_node), runs)
    return Trainer(kb, engine, None, ".", k=6.0).fit_bands(traces)
