"""``taxonomy.yaml``: the failure taxonomy, a forest with one tree per family.

Codes: ``KB201`` unknown parent, ``KB202`` cycle, ``KB203`` family roots,
``KB204`` level not the parent's + 1, ``KB205`` attribute or value no domain knows.
"""
from __future__ import annotations

from pathlib import Path

from ..model import FAMILIES, DomainSpec, Taxonomy, TaxonomyNode
from ..yamlio import BAD_VALUE, Checker, Node
from .yamlfile import load_node

__all__ = ["read_taxonomy"]

_NODE_REQUIRED = ("level", "description")
_NODE_OPTIONAL = ("parent", "label", "attributes")


def read_taxonomy(path: Path, chk: Checker, *, domains: dict[str, DomainSpec] | None = None) -> Taxonomy:
    """``taxonomy.yaml``: checked as a forest with one tree per family.

    Nodes with problems of their own are still returned when they can be built,
    so that references to them do not cascade into more diagnostics.
    """
    doc = load_node(path, chk)
    if doc is None or not chk.mapping(doc, required=("nodes",), what="taxonomy file") \
            or "nodes" not in doc:
        return Taxonomy([])
    nodes_node = doc["nodes"]
    if not chk.mapping(nodes_node, what="taxonomy nodes", open_keys=True):
        return Taxonomy([])
    raw = _read_nodes(nodes_node, chk, domains)
    _check_parents(raw, path, chk)
    _check_cycles(raw, path, chk)
    _check_roots(raw, nodes_node, path, chk)
    return Taxonomy(_build_nodes(raw, path, chk))


def _read_nodes(nodes_node: Node, chk: Checker, domains: dict[str, DomainSpec] | None) -> dict[str, dict]:
    """Each node's own fields, checked one node at a time."""
    raw: dict[str, dict] = {}
    for name, n in nodes_node.items():
        what = f"taxonomy node '{name}'"
        if not chk.mapping(n, required=_NODE_REQUIRED, optional=_NODE_OPTIONAL, what=what):
            continue
        parent = None
        if "parent" in n and not n["parent"].is_null:
            parent = chk.str(n["parent"], f"{what}: parent")
        level = chk.number(n["level"], f"{what}: level", low=0, integer=True) if "level" in n else None
        description = chk.str(n["description"], f"{what}: description") if "description" in n else None
        label = chk.str(n["label"], f"{what}: label") if "label" in n else None
        attr_sets = _read_attribute_sets(n["attributes"], chk, what, domains) if "attributes" in n else ()
        raw[name] = dict(parent=parent, level=level, description=description or "", label=label,
                         attribute_sets=attr_sets, line=nodes_node.key_line(name), node=n)
    return raw


def _check_parents(raw: dict[str, dict], path: Path, chk: Checker) -> None:
    """Parents must exist (``KB201``)."""
    for name, r in raw.items():
        if r["parent"] is not None and r["parent"] not in raw:
            chk.report(str(path), r["node"]["parent"].line, "KB201",
                       f"taxonomy node '{name}': unknown parent '{r['parent']}'")


def _check_cycles(raw: dict[str, dict], path: Path, chk: Checker) -> None:
    """Follow parents: a node is in a cycle if it reaches itself (``KB202``, once per cycle).

    Each node is walked once: a walk stops at a node an earlier walk finished,
    so a deep taxonomy costs its size, not its size times its depth."""
    done: set[str] = set()
    for name in raw:
        seen: dict[str, int] = {}  # this walk's nodes, in order
        cur: str | None = name
        while cur is not None and cur in raw and cur not in seen and cur not in done:
            seen[cur] = len(seen)
            cur = raw[cur]["parent"]
        if cur is not None and cur in seen:
            cycle = list(seen)[seen[cur]:]
            first = min(cycle, key=lambda c: raw[c]["line"])
            order = cycle[cycle.index(first):] + cycle[:cycle.index(first)]
            chk.report(str(path), raw[first]["line"], "KB202",
                       "taxonomy cycle: " + " -> ".join(order + [first]) + " (each node's parent)")
        done.update(seen)


def _check_roots(raw: dict[str, dict], nodes_node: Node, path: Path, chk: Checker) -> None:
    """One root per family, and no other root (``KB203``)."""
    roots: dict[str, list[str]] = {}
    for name, r in raw.items():
        if r["parent"] is None:
            if name not in FAMILIES:
                chk.report(str(path), r["line"], "KB203",
                           f"taxonomy node '{name}' has no parent and is not a family root "
                           f"({', '.join(FAMILIES)})")
            else:
                roots.setdefault(name, []).append(name)
    for fam in FAMILIES:
        if fam not in roots:
            if fam in raw:
                chk.report(str(path), raw[fam]["line"], "KB203",
                           f"family root '{fam}' must not have a parent")
            else:
                chk.report(str(path), nodes_node.line, "KB203", f"taxonomy has no root for family '{fam}'")


def _ancestry(raw: dict[str, dict]) -> dict[str, tuple[str | None, int]]:
    """Each node's family (``None`` where its ancestry is unsound: an unknown
    parent, a cycle, a root that is no family) and depth, each node walked once."""
    known: dict[str, tuple[str | None, int]] = {}
    for name in raw:
        chain: dict[str, None] = {}
        cur: str | None = name
        while cur is not None and cur in raw and cur not in known and cur not in chain:
            chain[cur] = None
            cur = raw[cur]["parent"]
        if cur is None:  # the last node of the chain is a root
            *_, root = chain
            family, depth = (root if root in FAMILIES else None), -1
        elif cur in known:
            family, depth = known[cur]
        else:  # an unknown parent, or a cycle
            family, depth = None, 0
        for node in reversed(chain):
            depth += 1
            known[node] = (family, depth)
    return known


def _build_nodes(raw: dict[str, dict], path: Path, chk: Checker) -> list[TaxonomyNode]:
    """The family and depth of each node whose ancestry is sound (``KB204``), and the nodes."""
    built: list[TaxonomyNode] = []
    ancestry = _ancestry(raw)
    for name, r in raw.items():
        family, depth = ancestry[name]
        if family is not None and r["level"] is not None and r["level"] != depth:
            chk.report(str(path), r["node"]["level"].line, "KB204",
                       f"taxonomy node '{name}': level {r['level']} but it is {depth} below "
                       f"'{family}' (level must be the parent's level + 1)")
        sets = r["attribute_sets"]
        built.append(TaxonomyNode(
            name=name, parent=r["parent"], family=family or "", level=depth if family else (r["level"] or 0),
            description=r["description"], label=r["label"],
            attributes=dict(sets[0]) if sets else {}, attribute_sets=tuple(sets),
            path=str(path), line=r["line"]))
    return built


def _read_attribute_sets(node: Node, chk: Checker, what: str,
                         domains: dict[str, DomainSpec] | None) -> tuple[dict[str, str], ...]:
    items = [node] if node.is_mapping else chk.sequence(node, f"{what}: attributes")
    if items is None:
        return ()
    known: dict[str, set[str]] = {}
    for d in (domains or {}).values():
        for a, vs in d.attributes.items():
            known.setdefault(a, set()).update(vs)
    out = []
    for item in items:
        if not chk.mapping(item, what=f"{what}: attributes", open_keys=True):
            continue
        s: dict[str, str] = {}
        for attr, vnode in item.items():
            v = chk.str(vnode, f"{what}: attribute '{attr}'")
            if v is None:
                continue
            if known and attr not in known:
                chk.report(item.path, item.key_line(attr), "KB205",
                           f"{what}: attribute '{attr}' is not a classification attribute of any domain")
            elif known and v not in known[attr]:
                chk.report(vnode.path, vnode.line, "KB205",
                           f"{what}: '{v}' is not a value of attribute '{attr}' in any domain")
            s[attr] = v
        if not s:
            chk.error(item, BAD_VALUE, f"{what}: an attribute set must not be empty")
            continue
        out.append(s)
    return tuple(out)
