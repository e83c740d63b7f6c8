"""``operators.yaml``: the STRIPS operators of the assembly plans and the
recovery strategies, with their cross-references.

Codes ``KB230``-``KB238`` (see :mod:`kb.loader`).
"""
from __future__ import annotations

from pathlib import Path

from ..model import PLAN_LEVELS, Operator, RecoveryStrategy, Taxonomy
from ..yamlio import BAD_VALUE, Checker, Node
from .causal import read_evidence
from .yamlfile import load_node

__all__ = ["read_operators", "parse_literal"]

_OP_REQUIRED = ("level", "parameters", "preconditions", "add", "delete", "intended_effects", "recovery")
_OP_OPTIONAL = ("description", "profile", "sensors", "children")
_STRATEGY_REQUIRED = ("description", "handles")
_STRATEGY_OPTIONAL = ("steps",)


def parse_literal(text: str) -> tuple:
    """Read a STRIPS literal written ``(pred ?a b)`` or ``(not (pred ?a))``.

    >>> parse_literal("(holding ?robot ?part)")
    ('holding', '?robot', '?part')
    >>> parse_literal("(not (holding ?robot ?part))")
    ('not', 'holding', '?robot', '?part')
    """
    s = text.strip()

    def inner(t: str) -> list[str]:
        t = t.strip()
        if not (t.startswith("(") and t.endswith(")")):
            raise ValueError(f"a literal is written '(predicate arg ...)', got {text!r}")
        body = t[1:-1].strip()
        if "(" in body or ")" in body:
            raise ValueError(f"unexpected parenthesis in literal {text!r}")
        toks = body.split()
        if not toks:
            raise ValueError(f"empty literal {text!r}")
        if toks[0].startswith("?"):
            raise ValueError(f"a literal starts with its predicate name, got {text!r}")
        return toks

    if s.startswith("(") and s[1:].lstrip().startswith("not") and s[1:].lstrip()[3:4] in (" ", "("):
        rest = s[1:].lstrip()[3:].strip()
        if not rest.endswith(")"):
            raise ValueError(f"unbalanced parentheses in literal {text!r}")
        return ("not", *inner(rest[:-1]))
    return tuple(inner(s))


def _flow_key_hint(node: Node) -> str:
    """A '?x' left unquoted inside [...] reads as a YAML key; say so."""
    if node.is_mapping and len(node) == 1 and next(iter(node.items()))[1].is_null:
        return f" (YAML reads an unquoted '?{next(iter(node.keys()))}' inside [...] as a key: quote it)"
    return ""


def _read_literals(node: Node, chk: Checker, what: str, params: set[str]) -> list[tuple]:
    out = []
    for item in chk.sequence(node, what) or []:
        text = chk.str(item, f"{what} item")
        if text is None:
            continue
        try:
            lit = parse_literal(text)
        except ValueError as exc:
            chk.report(item.path, item.line, "KB238", f"{what}: {exc}")
            continue
        for tok in lit:
            if tok.startswith("?") and tok not in params:
                chk.report(item.path, item.line, "KB234",
                           f"{what}: variable '{tok}' is not a parameter ({', '.join(sorted(params)) or 'none'})")
        out.append(lit)
    return out


def read_operators(path: Path, chk: Checker, taxonomy: Taxonomy, sensors: dict[str, list[str]]
                   ) -> tuple[dict[str, Operator], dict[str, RecoveryStrategy]]:
    """``operators.yaml``: strategies and operators, with their cross-references."""
    doc = load_node(path, chk)
    if doc is None or not chk.mapping(doc, required=("operators",), optional=("strategies",),
                                      what="operators file") or "operators" not in doc:
        return {}, {}
    strategies, step_refs = _read_strategies(doc, path, chk, taxonomy)
    operators: dict[str, Operator] = {}
    onodes = doc["operators"]
    child_refs: list[tuple[str, str, Node]] = []
    if not chk.mapping(onodes, what="operators", open_keys=True):
        return {}, strategies
    for name, o in onodes.items():
        op = _read_operator(name, o, onodes, path, chk, sensors, strategies, child_refs)
        if op is not None:
            operators[name] = op
    _check_references(operators, onodes, child_refs, step_refs, chk)
    return operators, strategies


def _read_strategies(doc: Node, path: Path, chk: Checker, taxonomy: Taxonomy
                     ) -> tuple[dict[str, RecoveryStrategy], list[tuple[str, Node]]]:
    """The recovery strategies, and their steps to check once the operators are read."""
    strategies: dict[str, RecoveryStrategy] = {}
    step_refs: list[tuple[str, Node]] = []
    if "strategies" in doc and chk.mapping(doc["strategies"], what="strategies", open_keys=True):
        snodes = doc["strategies"]
        for name, s in snodes.items():
            what = f"strategy '{name}'"
            if not chk.mapping(s, required=_STRATEGY_REQUIRED, optional=_STRATEGY_OPTIONAL, what=what):
                continue
            description = chk.str(s["description"], f"{what}: description") if "description" in s else ""
            handles = chk.str_list(s["handles"], f"{what}: handles") if "handles" in s else []
            for hnode, h in zip(list(s["handles"]) if "handles" in s and s["handles"].is_sequence else [],
                                handles or []):
                if len(taxonomy) and h not in taxonomy:
                    chk.report(hnode.path, hnode.line, "KB232", f"{what}: handles unknown taxonomy node '{h}'")
            steps = chk.str_list(s["steps"], f"{what}: steps") if "steps" in s else []
            if "steps" in s and s["steps"].is_sequence:
                step_refs.extend(zip(steps or [], list(s["steps"])))
            strategies[name] = RecoveryStrategy(name=name, description=description or "",
                                                handles=handles or [], steps=steps or [],
                                                path=str(path), line=snodes.key_line(name))
    return strategies, step_refs


def _read_operator(name: str, o: Node, onodes: Node, path: Path, chk: Checker, sensors: dict[str, list[str]],
                   strategies: dict[str, RecoveryStrategy], child_refs: list) -> Operator | None:
    """One operator (None when its level or parameters are unusable); its
    children go to ``child_refs``, checked once every operator is read."""
    what = f"operator '{name}'"
    if not chk.mapping(o, required=_OP_REQUIRED, optional=_OP_OPTIONAL, what=what):
        return None
    level = chk.number(o["level"], f"{what}: level", integer=True) if "level" in o else None
    if level is not None and level not in PLAN_LEVELS:
        chk.error(o["level"], BAD_VALUE, f"{what}: level {level} is not a plan level "
                                         f"({', '.join(f'{k} {v}' for k, v in PLAN_LEVELS.items())})")
        level = None
    params = _read_parameters(o, chk, what)
    pset = set(params or [])
    lits = _read_effects(o, chk, what, pset)
    profile = None
    if "profile" in o and not o["profile"].is_null:
        profile = chk.str(o["profile"], f"{what}: profile")
    op_sensors = (read_evidence(o["sensors"], chk, f"{what}: sensors", sensors, pset)
                  if "sensors" in o else [])
    recovery = chk.str_list(o["recovery"], f"{what}: recovery", unique=True) if "recovery" in o else []
    for rnode, r in zip(list(o["recovery"]) if "recovery" in o and o["recovery"].is_sequence else [],
                        recovery or []):
        if r not in strategies:
            chk.report(rnode.path, rnode.line, "KB231",
                       f"{what}: unknown recovery strategy '{r}' "
                       f"(strategies: {', '.join(strategies) or 'none'})")
    children = chk.str_list(o["children"], f"{what}: children") if "children" in o else []
    if "children" in o and o["children"].is_sequence:
        child_refs.extend((name, c, cnode) for c, cnode in zip(children or [], list(o["children"])))
    if level == 1 and children:
        chk.report(str(path), o["children"].line, "KB237",
                   f"{what}: a primitive (level 1) has no children")
    elif level is not None and level > 1 and not children:
        chk.report(str(path), onodes.key_line(name), "KB237",
                   f"{what}: a level {level} operator needs children (its decomposition)")
    description = ""
    if "description" in o:
        description = chk.str(o["description"], f"{what}: description", nonempty=False) or ""
    if level is None or params is None:
        return None
    return Operator(
        name=name, level=level, parameters=params, preconditions=lits["preconditions"], add=lits["add"],
        delete=lits["delete"], intended_effects=lits["intended_effects"], profile=profile,
        recovery=recovery or [], children=children or [], sensors=op_sensors, description=description,
        path=str(path), line=onodes.key_line(name))


def _read_parameters(o: Node, chk: Checker, what: str) -> list[str] | None:
    """An operator's ``?variable`` parameters (None when the list is unreadable)."""
    params = None
    if "parameters" in o:
        pitems = chk.sequence(o["parameters"], f"{what}: parameters")
        if pitems is not None:
            params = []
            for pnode in pitems:
                if pnode.is_mapping:
                    chk.error(pnode, "01", f"{what}: parameters item: expected a string, got a mapping"
                                           + _flow_key_hint(pnode))
                    continue
                p = chk.str(pnode, f"{what}: parameters item")
                if p is not None and p in params:
                    chk.error(pnode, BAD_VALUE, f"{what}: parameter '{p}' listed twice")
                elif p is not None:
                    params.append(p)
    for pnode, p in zip(list(o["parameters"]) if "parameters" in o and o["parameters"].is_sequence else [],
                        params or []):
        if not p.startswith("?") or len(p) < 2:
            chk.report(pnode.path, pnode.line, "KB238", f"{what}: parameter '{p}' must be a ?variable")
    return params


def _read_effects(o: Node, chk: Checker, what: str, pset: set[str]) -> dict[str, list[tuple]]:
    """Preconditions, add and delete lists and intended effects, checked against each other."""
    lits = {}
    for key in ("preconditions", "add", "delete", "intended_effects"):
        lits[key] = _read_literals(o[key], chk, f"{what}: {key}", pset) if key in o else []
    for key in ("add", "delete"):
        for nnode, lit in zip(list(o[key]) if key in o and o[key].is_sequence else [], lits[key]):
            if lit[0] == "not":
                chk.report(nnode.path, nnode.line, "KB238",
                           f"{what}: {key} effects are positive literals (delete lists what stops holding)")
    added, deleted = set(lits["add"]), set(lits["delete"])
    held = {p for p in lits["preconditions"] if p[0] != "not"}
    if "intended_effects" in o and o["intended_effects"].is_sequence:
        for inode, lit in zip(list(o["intended_effects"]), lits["intended_effects"]):
            ok = (lit[1:] in {d for d in deleted} if lit[0] == "not" else
                  (lit in added or (lit in held and lit not in deleted)))
            if not ok:
                chk.report(inode.path, inode.line, "KB235",
                           f"{what}: intended effect {_lit_text(lit)} is not an add effect, a deleted "
                           f"literal (for a 'not'), or a precondition the operator keeps")
    return lits


def _check_references(operators: dict[str, Operator], onodes: Node, child_refs: list,
                      step_refs: list[tuple[str, Node]], chk: Checker) -> None:
    """Children and strategy steps name operators; a child sits below its parent."""
    for parent, child, cnode in child_refs:
        if child not in operators:
            if child not in onodes:
                chk.report(cnode.path, cnode.line, "KB230", f"operator '{parent}': unknown child operator '{child}'")
        elif parent in operators and operators[child].level >= operators[parent].level:
            chk.report(cnode.path, cnode.line, "KB236",
                       f"operator '{parent}' (level {operators[parent].level}): child '{child}' has level "
                       f"{operators[child].level}, not below")
    for step, snode in step_refs:
        if step not in onodes:
            chk.report(snode.path, snode.line, "KB233", f"strategy step '{step}' is not an operator")


def _lit_text(lit: tuple) -> str:
    if lit and lit[0] == "not":
        return f"(not ({' '.join(lit[1:])}))"
    return f"({' '.join(lit)})"
