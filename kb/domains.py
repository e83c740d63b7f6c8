"""Learning domain specifications (``kb/domains/*.yaml``), paper Tables II and IV.

A domain file says, for one operation, which classification attributes SKIL
learns, their values, where induction starts (``top_level``), which attributes
become relevant once another takes a value (``enabling`` triples), how traces
become features, and how flat labels (UCI classes, the paper's seven
Approach-Ungrasp classes) decompose into attribute values::

    name: approach-ungrasp
    operation: approach-ungrasp
    attributes:
      behavior: [normal, failure]
      failure_type: [collision, obstruction]
    top_level: [behavior]
    enabling:
      - [behavior, failure, [failure_type]]
    features: {n_windows: 3, slopes: true, monotonicity: true}
    label_map:
      normal: {behavior: normal}
      collision: {behavior: failure, failure_type: collision}

Checks (codes ``KB1xx`` for shape, ``KB2xx`` for meaning): the usual schema
checks of :class:`kb.yamlio.Checker`; ``KB210`` an enabling triple, top-level
attribute or label names an unknown attribute or value; ``KB211`` a label gives
an attribute that neither is top-level nor is enabled by the label's other
values (SKIL would never ask for it); ``KB212`` an attribute nothing enables.

>>> from importlib.resources import files
>>> spec = load_domain(files("kb") / "domains" / "approach-ungrasp.yaml")
>>> spec.top_level
['behavior', 'part_status']
>>> spec.decompose("front_collision_part_lost")["collision_type"]
'front'
"""
from __future__ import annotations

import logging
import os

from pathlib import Path

from .model import DomainSpec, FeatureSpec
from .readers.yamlfile import load_node
from .yamlio import BAD_VALUE, WRONG_TYPE, Checker, Node, load_yaml

__all__ = ["load_domain", "parse_domain", "read_domains"]

log = logging.getLogger(__name__)

_KEYS_REQUIRED = ("name", "attributes", "top_level")
_KEYS_OPTIONAL = ("operation", "description", "enabling", "features", "label_map")
_FEATURE_KEYS = ("n_windows", "slopes", "monotonicity", "channels")


def load_domain(path: str | os.PathLike) -> DomainSpec:
    """Read one domain specification file; raises :class:`KBError` with every problem."""
    chk = Checker()
    spec = parse_domain(load_yaml(path), chk)
    chk.raise_if_any()
    assert spec is not None
    return spec


def parse_domain(doc: Node, chk: Checker) -> DomainSpec | None:
    """Build a :class:`DomainSpec` from a parsed file, recording problems in ``chk``.

    Returns ``None`` when the file is too broken to build one.
    """
    if not chk.mapping(doc, required=_KEYS_REQUIRED, optional=_KEYS_OPTIONAL, what="domain specification"):
        return None
    name = chk.str(doc["name"], "domain name") if "name" in doc else None
    what = f"domain '{name}'" if name else "domain"
    operation = chk.str(doc["operation"], f"{what}: operation") if "operation" in doc else None
    description = ""
    if "description" in doc:
        description = chk.str(doc["description"], f"{what}: description", nonempty=False) or ""
    r = _DomainReader(doc, chk, what)
    top_level = r.top_level()
    enabling = r.enabling()
    r.check_reachable(top_level, enabling)
    features = r.features()
    label_map = r.label_map(name, top_level, enabling)
    if name is None:
        return None
    return DomainSpec(name=name, attributes=r.attributes, top_level=top_level, enabling=enabling,
                      features=features, label_map=label_map, operation=operation,
                      description=description, path=doc.path, line=doc.line)


class _DomainReader:
    """The parts of one domain file, each checked against its attributes."""

    def __init__(self, doc: Node, chk: Checker, what: str) -> None:
        self.doc, self.chk, self.what = doc, chk, what
        self.attributes = self._attributes()

    def _attributes(self) -> dict[str, list[str]]:
        doc, chk, what = self.doc, self.chk, self.what
        attributes: dict[str, list[str]] = {}
        if "attributes" in doc:
            anode = doc["attributes"]
            if chk.mapping(anode, what=f"{what}: attributes", open_keys=True):
                if len(anode) == 0:
                    chk.error(anode, BAD_VALUE, f"{what}: attributes must not be empty")
                for attr, vnode in anode.items():
                    values = chk.str_list(vnode, f"{what}: values of attribute '{attr}'", unique=True)
                    if values is not None:
                        if not values:
                            chk.error(vnode, BAD_VALUE, f"{what}: attribute '{attr}' has no values")
                        attributes[attr] = values
        return attributes

    def known_attr(self, node: Node, text: str | None, ctx: str) -> bool:
        if text is None:
            return False
        if text not in self.attributes:
            if self.attributes or "attributes" not in self.doc:
                self.chk.report(node.path, node.line, "KB210",
                                f"{self.what}: {ctx} names unknown attribute '{text}'")
            return False
        return True

    def known_value(self, node: Node, attr: str, value: str | None, ctx: str) -> bool:
        if value is None:
            return False
        if value not in self.attributes.get(attr, []):
            self.chk.report(node.path, node.line, "KB210",
                            f"{self.what}: {ctx}: '{value}' is not a value of '{attr}' "
                            f"(values: {', '.join(self.attributes.get(attr, []))})")
            return False
        return True

    def top_level(self) -> list[str]:
        doc, chk, what = self.doc, self.chk, self.what
        top_level: list[str] = []
        if "top_level" in doc:
            items = chk.sequence(doc["top_level"], f"{what}: top_level", allow_null=False)
            for item in items or []:
                t = chk.str(item, f"{what}: top_level item")
                if self.known_attr(item, t, "top_level"):
                    top_level.append(t)
            if items is not None and not items:
                chk.error(doc["top_level"], BAD_VALUE, f"{what}: top_level must name at least one attribute")
        return top_level

    def enabling(self) -> list[tuple[str, str, list[str]]]:
        doc, chk, what = self.doc, self.chk, self.what
        enabling: list[tuple[str, str, list[str]]] = []
        if "enabling" in doc:
            for item in chk.sequence(doc["enabling"], f"{what}: enabling") or []:
                if not (item.is_sequence and len(item) == 3):
                    chk.error(item, WRONG_TYPE,
                              f"{what}: an enabling triple is [attribute, value, [enabled attributes]]")
                    continue
                a = chk.str(item[0], f"{what}: enabling attribute")
                v = chk.str(item[1], f"{what}: enabling value")
                enabled = chk.str_list(item[2], f"{what}: enabled attributes")
                ok = self.known_attr(item[0], a, "enabling triple")
                if ok:
                    ok = self.known_value(item[1], a, v, "enabling triple")
                good_enabled = []
                for e_node, e in zip(item[2] if item[2].is_sequence else [], enabled or []):
                    if self.known_attr(e_node, e, "enabling triple"):
                        good_enabled.append(e)
                if ok and enabled is not None:
                    enabling.append((a, v, good_enabled))
        return enabling

    def check_reachable(self, top_level: list[str], enabling: list[tuple[str, str, list[str]]]) -> None:
        """Every attribute must be reachable, or SKIL never learns it (``KB212``)."""
        doc = self.doc
        reachable = set(top_level) | {e for _, _, es in enabling for e in es}
        if "attributes" in doc and doc["attributes"].is_mapping:
            for attr in self.attributes:
                if attr not in reachable and top_level:
                    self.chk.report(doc.path, doc["attributes"].key_line(attr), "KB212",
                                    f"{self.what}: attribute '{attr}' is neither top-level nor enabled by any "
                                    f"triple")

    def features(self) -> FeatureSpec | None:
        doc, chk, what = self.doc, self.chk, self.what
        if "features" not in doc:
            return None
        fnode = doc["features"]
        if not chk.mapping(fnode, optional=_FEATURE_KEYS, what=f"{what}: features"):
            return None
        kw = {}
        if "n_windows" in fnode:
            n = chk.number(fnode["n_windows"], f"{what}: features.n_windows", low=1, high=15, integer=True)
            if n is not None:
                kw["n_windows"] = n
        for flag in ("slopes", "monotonicity"):
            if flag in fnode:
                b = chk.boolean(fnode[flag], f"{what}: features.{flag}")
                if b is not None:
                    kw[flag] = b
        if "channels" in fnode:
            ch = chk.str_list(fnode["channels"], f"{what}: features.channels", unique=True)
            if ch is not None:
                if len(ch) != 6:
                    chk.error(fnode["channels"], BAD_VALUE,
                              f"{what}: features.channels must name the 6 force/torque channels")
                else:
                    kw["channels"] = tuple(ch)
        return FeatureSpec(**kw)

    def label_map(self, name: str | None, top_level: list[str],
                  enabling: list[tuple[str, str, list[str]]]) -> dict[str, dict[str, str]]:
        doc, chk, what = self.doc, self.chk, self.what
        label_map: dict[str, dict[str, str]] = {}
        if "label_map" not in doc:
            return label_map
        lnode = doc["label_map"]
        if not chk.mapping(lnode, what=f"{what}: label_map", open_keys=True):
            return label_map
        for label, vnode in lnode.items():
            ctx = f"label '{label}'"
            if not chk.mapping(vnode, what=f"{what}: {ctx}", open_keys=True):
                continue
            values: dict[str, str] = {}
            for attr, val_node in vnode.items():
                val = chk.str(val_node, f"{what}: {ctx}: value of '{attr}'")
                key_node = Node("scalar", attr, vnode.path, vnode.key_line(attr), text=attr)
                if self.known_attr(key_node, attr, ctx) and self.known_value(val_node, attr, val, ctx):
                    values[attr] = val
            if len(values) == len(vnode):  # only judge reachability on a clean assignment
                relevant = set(DomainSpec(name or "", self.attributes, top_level, enabling, None, {})
                               .relevant_attributes(values))
                for attr in values:
                    if attr not in relevant:
                        chk.report(vnode.path, vnode.key_line(attr), "KB211",
                                   f"{what}: {ctx} gives '{attr}', which no top-level attribute or "
                                   f"enabling triple makes relevant for this label")
            label_map[label] = values
        return label_map


def read_domains(paths: list[Path], chk: Checker) -> dict[str, DomainSpec]:
    """The domain files of a KB folder, by name (``KB241``: a name defined twice)."""
    out: dict[str, DomainSpec] = {}
    for p in paths:
        doc = load_node(p, chk)
        if doc is None:
            continue
        spec = parse_domain(doc, chk)
        if spec is None:
            continue
        if spec.name in out:
            chk.report(str(p), doc.key_line("name"), "KB241",
                       f"domain '{spec.name}' is also defined in {out[spec.name].path}")
            continue
        out[spec.name] = spec
    return out
