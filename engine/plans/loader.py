"""The plan file: the hierarchical YAML format and its loader.

A plan is what the scheduler hands the execution supervisor (paper §I–II): a
tree of operator nodes, each naming its operator from ``kb/operators.yaml``,
its operands, the resources it uses and the *intended effects* the planner
meant when it chose the operator (Fig. 1), which are all that discrete
monitoring checks afterwards. A level may run nodes concurrently: a
``concurrent:`` item in a ``children`` list groups nodes that are dispatched
together (e.g. the feeder prepares the next part while the robot transfers).

The format::

    plan: pick-and-place-demo          # plan name
    description: Fig. 17 of the paper   # optional
    initial_state:                      # the world model when the plan starts
      - [part-at, part-1, feeder-1]
    positions:                          # taught poses of the tool mount point
      feeder-1: {approach: [0.40, 0.30, 0.34, 0.0], work: [0.40, 0.30, 0.24, 0.0]}
    root:
      id: pick-and-place                # unique within the plan
      operator: pick-and-place          # an operator of kb/operators.yaml
      operands: {part: part-1}          # operator parameter -> constant
      resources: [robot-1]
      intended_effects:                 # optional; default: the operator's,
        - [at, part-1, fixture-1]       #   grounded with the operands
      children:
        - {id: pick, operator: pick, operands: {part: part-1}}
        - concurrent:
            - {id: transfer, operator: transfer, resources: [robot-1]}
            - {id: feed-next, operator: feed-part, resources: [feeder-1]}

Every problem is reported as ``path:line: [PLxxx] message`` (all of them at
once), and a plan that has one is not returned at all.

>>> plan = parse_plan('''
... plan: p
... root:
...   id: top
...   operator: pick-and-place
...   children:
...     - {id: a, operator: approach-grasp}
...     - concurrent:
...         - {id: b, operator: transfer, resources: [robot-1]}
...         - {id: c, operator: feed-part, resources: [feeder-1]}
... ''', path="p.yaml")
>>> [n.id for n in plan.walk()]
['top', 'a', 'b', 'c']
>>> plan.node("b").group == plan.node("c").group
True
"""
from __future__ import annotations

import logging
import re
from importlib import resources
from pathlib import Path
from typing import Any, Callable, Mapping

from kb.yamlio import Checker, Node
from kb.yamlpairs import parse_yaml_pairs

from engine.errors import PlanError

from .model import Plan, PlanNode, ground

__all__ = ["load_plan", "parse_plan", "builtin_plan_path"]

log = logging.getLogger(__name__)

_NODE_KEYS = {"id", "operator", "operands", "resources", "intended_effects", "children",
              "description", "max_retries", "speed"}
_TOP_KEYS = {"plan", "description", "cell", "initial_state", "positions", "recovery_places", "root"}
_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_.\-]*$")

# --------------------------------------------------------------------- loading

class _Ctx:
    """One plan being read: the checker collecting its diagnostics, the KB's operators, the ids seen."""

    def __init__(self, operators: Mapping[str, Any] | None):
        self.operators = operators
        self.chk = Checker("PL1")
        self.ids: dict[str, int | None] = {}

    def err(self, node: Node, code: str, msg: str) -> None:
        self.chk.at(node, code, msg)


def _pairs(ctx: _Ctx, node: Node, what: str, allowed: set[str]) -> dict[str, tuple[Node, Node]] | None:
    if not node.is_mapping:
        ctx.err(node, "PL103", f"{what} must be a mapping")
        return None
    out: dict[str, tuple[Node, Node]] = {}
    for k, v in node.pairs:
        key = k.scalar
        if not isinstance(key, str):
            ctx.err(k, "PL103", f"{what}: keys must be strings")
            continue
        if key not in allowed:
            ctx.err(k, "PL102", f"{what}: unknown key {key!r} (allowed: {', '.join(sorted(allowed))})")
            continue
        if key in out:
            ctx.err(k, "PL102", f"{what}: key {key!r} given twice")
            continue
        out[key] = (k, v)
    return out


def _name(ctx: _Ctx, node: Node, what: str) -> str | None:
    value = node.scalar
    if not isinstance(value, str) or not _NAME.match(value):
        ctx.err(node, "PL103", f"{what} must be a name (letters, digits, '-', '_', '.'), got {value!r}")
        return None
    return value


def _items(ctx: _Ctx, node: Node, message: str, read: Callable[[Node], Any]) -> list:
    """The items of the YAML list ``node`` as ``read`` gives them, those it refuses (None) left out;
    ``[]`` and a PL103 ``message`` when ``node`` is not a list."""
    if not node.is_sequence:
        ctx.err(node, "PL103", message)
        return []
    return [v for v in map(read, node) if v]


def _literal(ctx: _Ctx, node: Node, what: str) -> tuple | None:
    # A literal is written [relation, arg, ...] or "relation arg ...".
    if node.is_sequence:
        parts = [n.scalar for n in node]
    else:
        v = node.scalar
        # "(at robot-1 feeder-1)" as in kb/operators.yaml, or "at robot-1 feeder-1"
        parts = v.replace("(", " ").replace(")", " ").split() if isinstance(v, str) else [None]
    if not parts or any(not isinstance(p, (str, int, float)) or isinstance(p, bool) for p in parts) \
            or not isinstance(parts[0], str):
        ctx.err(node, "PL114", f"{what}: a literal is [relation, arg, ...], got {node.scalar or 'a nested value'!r}")
        return None
    return tuple(str(p) for p in parts)


def _operator_params(op: Any) -> list[str] | None:
    params = getattr(op, "parameters", None)
    if params is None and isinstance(op, Mapping):
        params = op.get("parameters")
    if params is None:
        return None
    names = []
    for p in params:
        name = p if isinstance(p, str) else getattr(p, "name", None) or (p.get("name") if isinstance(p, Mapping) else None)
        if name:
            names.append(str(name).lstrip("?"))
    return names


def _operator_effects(op: Any) -> list[tuple]:
    eff = getattr(op, "intended_effects", None)
    if eff is None and isinstance(op, Mapping):
        eff = op.get("intended_effects")
    return [tuple(str(x) for x in e) for e in (eff or [])]


def _parse_node(ctx: _Ctx, ynode: Node, parent: PlanNode | None, level: int, group: int) -> PlanNode | None:
    """One plan node and, recursively, its children (None when it cannot be built)."""
    fields = _pairs(ctx, ynode, "plan node", _NODE_KEYS)
    if fields is None:
        return None
    line = ynode.line
    ok = True
    for req in ("id", "operator"):
        if req not in fields:
            ctx.err(ynode, "PL104", f"plan node is missing {req!r}")
            ok = False
    if not ok:
        return None
    node_id = _name(ctx, fields["id"][1], "node id")
    operator = _name(ctx, fields["operator"][1], "operator")
    if node_id is None or operator is None:
        return None
    if node_id in ctx.ids:
        ctx.err(fields["id"][1], "PL105", f"node id {node_id!r} already used at line {ctx.ids[node_id]}")
    else:
        ctx.ids[node_id] = line
    node = PlanNode(id=node_id, operator=operator, parent=parent, level=level, group=group, line=line)

    _parse_node_fields(ctx, node, fields)
    if ctx.operators is not None:
        _check_operator(ctx, node, fields)
    if "children" in fields:
        _parse_children(ctx, node, fields["children"][1], level)
    return node


def _parse_node_fields(ctx: _Ctx, node: PlanNode, fields: dict) -> None:
    """A node's optional fields: description, retries, speed, operands, resources, intended effects."""
    node_id = node.id
    if "description" in fields:
        node.description = str(fields["description"][1].scalar or "")
    if "max_retries" in fields:
        mr = fields["max_retries"][1].scalar
        if not isinstance(mr, int) or isinstance(mr, bool) or mr < 0:
            ctx.err(fields["max_retries"][1], "PL103", f"max_retries must be a whole number >= 0, got {mr!r}")
        else:
            node.max_retries = mr
    if "speed" in fields:
        sp = fields["speed"][1].scalar
        if not isinstance(sp, (int, float)) or isinstance(sp, bool) or not 0 < sp <= 2:
            ctx.err(fields["speed"][1], "PL103", f"speed must be a number in (0, 2], got {sp!r}")
        else:
            node.speed = float(sp)
    if "operands" in fields:
        yops = fields["operands"][1]
        if not yops.is_mapping:
            ctx.err(yops, "PL103", "operands must be a mapping of parameter to value")
        else:
            for k, v in yops.pairs:
                key, val = k.scalar, v.scalar
                if not isinstance(key, str) or not isinstance(val, (str, int, float)) or isinstance(val, bool):
                    ctx.err(k, "PL103", f"operand {key!r} must map a name to a value")
                    continue
                node.operands[key.lstrip("?")] = str(val)
    if "resources" in fields:
        node.resources.extend(_items(ctx, fields["resources"][1], "resources must be a list of names",
                                     lambda r: _name(ctx, r, "resource")))
    if "intended_effects" in fields:
        node.intended_effects.extend(_items(ctx, fields["intended_effects"][1],
                                            "intended_effects must be a list of literals",
                                            lambda e: _literal(ctx, e, f"node {node_id!r} intended effect")))


def _check_operator(ctx: _Ctx, node: PlanNode, fields: dict) -> None:
    """The node's STRIPS operator is the KB's, with those parameters; its effects by default."""
    node_id, operator = node.id, node.operator
    op = ctx.operators.get(operator)
    if op is None:
        known = ", ".join(sorted(ctx.operators)) or "none"
        ctx.err(fields["operator"][1], "PL110", f"node {node_id!r}: unknown operator {operator!r} (the KB has: {known})")
    else:
        params = _operator_params(op)
        if params is not None:
            for k in node.operands:
                if k not in params:
                    ctx.err(fields["operands"][1], "PL111",
                            f"node {node_id!r}: operator {operator!r} has no parameter {k!r} "
                            f"(parameters: {', '.join(params) or 'none'})")
        if "intended_effects" not in fields:
            node.intended_effects = [ground(e, node.operands) for e in _operator_effects(op)]


def _parse_children(ctx: _Ctx, node: PlanNode, ykids: Node, level: int) -> None:
    """A node's children, in sequence or in ``concurrent:`` groups."""
    node_id = node.id
    if not ykids.is_sequence:
        ctx.err(ykids, "PL103", "children must be a list of nodes (or concurrent: groups)")
    else:
        g = 0
        for item in ykids.value:
            conc = None
            if item.is_mapping and any(k.scalar == "concurrent" for k, _ in item.pairs):
                pairs = _pairs(ctx, item, "concurrent group", {"concurrent"})
                conc = pairs["concurrent"][1] if pairs and "concurrent" in pairs else None
                if conc is None:
                    g += 1
                    continue
                if not conc.is_sequence or len(conc.value) < 2:
                    ctx.err(conc, "PL106", "a concurrent group lists two or more nodes")
                    g += 1
                    continue
                members = [_parse_node(ctx, m, node, level + 1, g) for m in conc.value]
                members = [m for m in members if m is not None]
                _check_disjoint(ctx, conc, members)
                node.children.extend(members)
            else:
                child = _parse_node(ctx, item, node, level + 1, g)
                if child is not None:
                    node.children.append(child)
            g += 1
        if not ykids.value:
            ctx.err(ykids, "PL103", f"node {node_id!r}: children is empty (leave it out for a primitive)")


def _check_disjoint(ctx: _Ctx, ynode: Node, members: list[PlanNode]) -> None:
    # The cell has one of each resource; two concurrent nodes cannot share one.
    seen: dict[str, str] = {}
    for m in members:
        for r in _all_resources(m):
            if r in seen and seen[r] != m.id:
                ctx.err(ynode, "PL113", f"concurrent nodes {seen[r]!r} and {m.id!r} both use resource {r!r}")
            seen.setdefault(r, m.id)


def _all_resources(node: PlanNode) -> set[str]:
    out = set(node.resources)
    for c in node.children:
        out |= _all_resources(c)
    return out


def _positions(ctx: _Ctx, ynode: Node) -> dict[str, dict[str, list[float]]]:
    # place -> {approach: [x, y, z, q], work: [...], ...}; a bare list is the approach pose.
    out: dict[str, dict[str, list[float]]] = {}
    if not ynode.is_mapping:
        ctx.err(ynode, "PL103", "positions maps a place to its taught poses")
        return out
    for k, v in ynode.pairs:
        place = _name(ctx, k, "position name")
        if place is None:
            continue
        poses = {"approach": v} if v.is_sequence else None
        if poses is None:
            if not v.is_mapping:
                ctx.err(v, "PL103", f"position {place!r}: a pose [x, y, z, q] or a mapping of poses")
                continue
            poses = {pk.scalar: pv for pk, pv in v.pairs}
        out[place] = {}
        for kind, pv in poses.items():
            vals = [x.scalar for x in pv.value] if pv.is_sequence else None
            if not vals or len(vals) != 4 or not all(isinstance(x, (int, float)) and not isinstance(x, bool)
                                                      for x in vals):
                ctx.err(pv, "PL115", f"position {place!r} {kind}: a pose is [x, y, z, q] (m, rad)")
                continue
            out[place][str(kind)] = [float(x) for x in vals]
    return out


def parse_plan(text: str, *, path: str = "<plan>", operators: Mapping[str, Any] | None = None) -> Plan:
    """Parse plan YAML text; ``operators`` (name → KB operator) enables the KB checks.

    Raises :class:`PlanError` holding every diagnostic found.
    """
    ctx = _Ctx(operators)
    doc = parse_yaml_pairs(text, path, code="PL100", error=PlanError)
    if doc is None:
        raise PlanError("the plan file is empty", path=str(path), line=1, code="PL101")
    top = _pairs(ctx, doc, "plan", _TOP_KEYS)
    root = None
    name = ""
    desc = cell = ""
    init: list[tuple] = []
    positions: dict[str, dict[str, list[float]]] = {}
    recovery_places: dict[str, str] = {}
    if top is not None:
        for req in ("plan", "root"):
            if req not in top:
                ctx.err(doc, "PL101", f"the plan is missing {req!r}")
        if "plan" in top:
            name = _name(ctx, top["plan"][1], "plan name") or ""
        if "description" in top:
            desc = str(top["description"][1].scalar or "")
        if "cell" in top:
            cell = str(top["cell"][1].scalar or "")
        if "initial_state" in top:
            init.extend(_items(ctx, top["initial_state"][1], "initial_state must be a list of literals",
                               lambda e: _literal(ctx, e, "initial_state")))
        if "positions" in top:
            positions = _positions(ctx, top["positions"][1])
        if "recovery_places" in top:
            yrp = top["recovery_places"][1]
            if not yrp.is_mapping:
                ctx.err(yrp, "PL103", "recovery_places maps a recovery strategy to a place")
            else:
                for k, v in yrp.pairs:
                    rp_strategy, rp_place = _name(ctx, k, "strategy"), _name(ctx, v, "place")
                    if rp_strategy and rp_place:
                        if rp_place not in positions:
                            ctx.err(v, "PL116", f"recovery place {rp_place!r} has no taught position")
                        recovery_places[rp_strategy] = rp_place
        if "root" in top:
            root = _parse_node(ctx, top["root"][1], None, 0, 0)
    if ctx.chk:
        raise PlanError(diagnostics=sorted(ctx.chk.diagnostics, key=lambda d: (d.line or 0, d.code)))
    assert root is not None
    plan = Plan(name=name, root=root, description=desc, cell=cell, path=str(path), initial_state=init,
                positions=positions, recovery_places=recovery_places)
    log.debug("loaded plan %s (%d nodes) from %s", name, sum(1 for _ in plan.walk()), path)
    return plan


def load_plan(path: str | Path, *, kb: Any = None) -> Plan:
    """Load a plan file; with a ``kb`` (a ``KnowledgeBase``) operators are checked against it.

    Raises :class:`PlanError` (``PL1xx``) for any problem, with file and line.
    """
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as exc:
        raise PlanError(f"cannot read plan: {exc.strerror}", path=str(p), code="PL100") from None
    except UnicodeDecodeError as exc:
        raise PlanError(f"not UTF-8 text: {exc.reason}", path=str(p), code="PL100") from None
    operators = getattr(kb, "operators", None) if kb is not None else None
    return parse_plan(text, path=str(p), operators=operators)


def builtin_plan_path(name: str = "pick-and-place") -> Path:
    """The packaged plan ``<name>.yaml`` (``examples/plans/`` links to the same files)."""
    return Path(str(resources.files("engine.plans") / f"{name}.yaml"))
