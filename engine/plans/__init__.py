"""Executable assembly plans (paper §I–II): the plan model, the YAML format and its loader, the built-in plans.

- :mod:`.model`: :class:`PlanNode`, :class:`Plan`, :func:`ground`;
- :mod:`.loader`: :func:`parse_plan`, :func:`load_plan`, :func:`builtin_plan_path`;
- ``*.yaml``: the built-in plans (``examples/plans/`` links to them).
"""
from engine.errors import PlanError

from .loader import builtin_plan_path, load_plan, parse_plan
from .model import Literal, Plan, PlanNode, ground

__all__ = ["Literal", "PlanNode", "Plan", "PlanError", "load_plan", "parse_plan", "ground", "builtin_plan_path"]
