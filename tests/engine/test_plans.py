"""The plan loader: the format users write, and the errors they get when they get it wrong."""
from __future__ import annotations

from pathlib import Path

import pytest

from engine.errors import PlanError
from engine.plans import load_plan, parse_plan

ROOT = Path(__file__).resolve().parents[2]
OPS = {name: {"parameters": ["part", "robot"], "intended_effects": [["holding", "?robot", "?part"]]}
       for name in ("pick-and-place", "pick", "approach-grasp", "grasp", "transfer", "feed-part")}

GOOD = """\
plan: demo
description: two levels and a concurrent stage
root:
  id: top
  operator: pick-and-place
  operands: {part: part-1}
  children:
    - id: pick
      operator: pick
      operands: {part: part-1, robot: robot-1}
      children:
        - {id: approach-grasp, operator: approach-grasp}
        - {id: grasp, operator: grasp, intended_effects: [[holding, robot-1, part-1]]}
    - concurrent:
        - {id: transfer, operator: transfer, resources: [robot-1]}
        - {id: feed-next, operator: feed-part, resources: [feeder-1]}
"""


def test_hierarchy_order_and_concurrent_stages():
    plan = parse_plan(GOOD, path="demo.yaml", operators=OPS)
    assert [n.id for n in plan.walk()] == ["top", "pick", "approach-grasp", "grasp", "transfer", "feed-next"]
    stages = plan.root.stages()
    # pick alone, then transfer and feed-next dispatched together
    assert [[n.id for n in s] for s in stages] == [["pick"], ["transfer", "feed-next"]]
    assert plan.node("grasp").parent.id == "pick"
    assert plan.node("grasp").level == 2 and plan.node("grasp").is_primitive


def test_intended_effects_default_to_the_operators_grounded():
    plan = parse_plan(GOOD, path="demo.yaml", operators=OPS)
    # pick names both operands: the operator's effect is grounded with them
    assert plan.node("pick").intended_effects == [("holding", "robot-1", "part-1")]
    # the planner's own intention wins when written
    assert plan.node("grasp").intended_effects == [("holding", "robot-1", "part-1")]


@pytest.mark.parametrize("text, line, code", [
    ("plan: p\nroot:\n  id: a\n  operator: pick: twice\n", 4, "PL100"),
    ("plan: p\n", 1, "PL101"),
    ("plan: p\nroot:\n  id: a\n  operator: pick\n  colour: red\n", 5, "PL102"),
    ("plan: p\nroot:\n  operator: pick\n", 3, "PL104"),
    ("plan: p\nroot:\n  id: a\n  operator: pick\n  children:\n    - {id: a, operator: grasp}\n", 6, "PL105"),
    ("plan: p\nroot:\n  id: a\n  operator: pick\n  children:\n    - concurrent: [{id: b, operator: grasp}]\n", 6, "PL106"),
    ("plan: p\nroot:\n  id: a\n  operator: pik\n", 4, "PL110"),
    ("plan: p\nroot:\n  id: a\n  operator: pick\n  operands: {colour: red}\n", 5, "PL111"),
    ("plan: p\nroot:\n  id: a\n  operator: pick\n  children:\n    - concurrent:\n"
     "        - {id: b, operator: grasp, resources: [robot-1]}\n"
     "        - {id: c, operator: transfer, resources: [robot-1]}\n", 7, "PL113"),
    ("plan: p\nroot:\n  id: a\n  operator: pick\n  intended_effects: [[]]\n", 5, "PL114"),
])
def test_bad_plans_name_file_line_and_code(tmp_path, text, line, code):
    path = tmp_path / "bad.yaml"
    path.write_text(text)

    class KB:  # only the operators table is consulted
        operators = OPS

    with pytest.raises(PlanError) as info:
        load_plan(path, kb=KB())
    diag = info.value.diagnostics[0]
    assert (diag.path, diag.line, diag.code) == (str(path), line, code), str(info.value)


def test_all_problems_reported_at_once():
    text = "plan: p\nroot:\n  id: a\n  operator: nope\n  children:\n    - {id: b, operator: nada}\n"
    with pytest.raises(PlanError) as info:
        parse_plan(text, path="p.yaml", operators=OPS)
    assert [(d.line, d.code) for d in info.value.diagnostics] == [(4, "PL110"), (6, "PL110")]


def test_missing_file_is_an_input_error(tmp_path):
    with pytest.raises(PlanError) as info:
        load_plan(tmp_path / "none.yaml")
    assert info.value.code == "PL100"


def test_motions_need_taught_positions_before_anything_runs(tmp_path):
    import subprocess
    import sys

    from engine.supervisor.cellport import check_positions

    text = ("plan: p\nroot:\n  id: top\n  operator: pick\n  children:\n"
            "    - {id: m, operator: move, operands: {robot: robot-1, from: home, to: feeder-1}}\n")
    path = tmp_path / "nopos.yaml"
    path.write_text(text)
    plan = parse_plan(text, path=str(path))
    assert [(d.line, d.code) for d in check_positions(plan)] == [(6, "PL117")]
    r = subprocess.run([sys.executable, "-m", "engine", "run", str(path), "--journal", str(tmp_path / "j.db")],
                       capture_output=True, text=True)
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert f"{path}:6: [PL117]" in r.stderr
    assert not (tmp_path / "j.db").exists()  # nothing ran


def test_example_plans_load_against_the_built_in_kb():
    from engine.supervisor.cellport import check_positions
    from kb.loader import load_kb

    kb = load_kb()
    for name in ("pick-and-place", "peg-in-hole"):
        plan = load_plan(ROOT / "examples" / "plans" / f"{name}.yaml", kb=kb)
        assert check_positions(plan) == []
        assert any(len(stage) > 1 for n in plan.walk() for stage in n.stages()) or name == "peg-in-hole"
