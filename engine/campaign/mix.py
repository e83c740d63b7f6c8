"""A campaign's mix: what each run provokes and which system faults it injects, at which nodes.

A mix file (``cellsup campaign --mix``) weighs a nominal run against each kind of
provocation and fault; errors are ``path:line: [CP1xx] message``.

>>> mix = Mix.parse("nominal: 0.5\\nprovoke:\\n  - {kind: slippage, nodes: [transfer]}\\n", path="m.yaml")
>>> mix.nominal, mix.provoke[0].kind
(0.5, 'slippage')
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

from kb.errors import InputError
from kb.yamlio import Checker, Node
from kb.yamlpairs import TaggedScalar, parse_yaml_pairs

from engine.supervisor.cellport import MOTIONS
from engine.supervisor.harness import OBJECT_PROVOCATIONS, SUPERVISED_PROVOCATIONS, SimHarness

__all__ = ["Mix", "MixItem", "CampaignError", "default_mix"]


class CampaignError(InputError):
    """A campaign's arguments or mix file are wrong (CP1xx).

    CP100 the mix file cannot be read or is not YAML; CP101 structure (not a mapping, nothing
    to draw); CP102 unknown key; CP103 wrong type or out of range; CP110 unknown kind;
    CP111 a node the plan does not have; CP112 a kind that cannot be provoked at that node;
    CP120 a bad command-line value (runs, band-k); CP121 ``--out`` cannot be written.
    """




# ---------------------------------------------------------------- the mix

@dataclass
class MixItem:
    kind: str
    nodes: list[str]
    weight: float = 1.0
    fault: bool = False
    line: int | None = None


@dataclass
class Mix:
    """What a campaign run may provoke and inject, and how often.

    ``nominal``: share of runs with nothing provoked; every other run draws ``per_run``
    items (provocations and faults together, by ``weight``), each at one of its nodes.
    """

    nominal: float = 0.2
    per_run: int = 1
    provoke: list[MixItem] = field(default_factory=list)
    faults: list[MixItem] = field(default_factory=list)
    path: str = "<default mix>"

    @property
    def items(self) -> list[MixItem]:
        return self.provoke + self.faults

    def to_dict(self) -> dict:
        return {"nominal": self.nominal, "per_run": self.per_run,
                "provoke": [{"kind": i.kind, "nodes": i.nodes, "weight": i.weight} for i in self.provoke],
                "faults": [{"kind": i.kind, "nodes": i.nodes, "weight": i.weight} for i in self.faults]}

    def draw(self, rng: np.random.Generator) -> tuple[list[tuple[str, str]], list[tuple[str, str]]]:
        """``(provocations, faults)`` for one run, each ``[(kind, node)]``."""
        if rng.random() < self.nominal or not self.items:
            return [], []
        items = self.items
        w = np.array([i.weight for i in items], dtype=float)
        provs, faults, used = [], [], set()
        for _ in range(self.per_run):
            item = items[int(rng.choice(len(items), p=w / w.sum()))]
            free = [n for n in item.nodes if n not in used] or item.nodes
            node = free[int(rng.integers(len(free)))]
            used.add(node)
            (faults if item.fault else provs).append((item.kind, node))
        return provs, faults

    @classmethod
    def load(cls, path: str | Path, plan: Any) -> "Mix":
        p = Path(path)
        try:
            text = p.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise CampaignError(f"cannot read the mix file: {getattr(exc, 'strerror', None) or exc}",
                                path=str(p), code="CP100") from None
        return cls.parse(text, path=str(p), plan=plan)

    @classmethod
    def parse(cls, text: str, *, path: str = "<mix>", plan: Any = None) -> "Mix":
        """Read a mix file (see ``docs/usage-supervisor.md``); ``plan`` checks its nodes.

        Raises :class:`CampaignError` with every problem found, each ``path:line: [CPxxx]``.
        """
        chk = Checker("CP1")
        root = _document(text, path)
        mix = cls(provoke=[], faults=[], path=path)
        if root is None or not root.is_mapping:
            raise CampaignError("a mix file is a mapping with nominal:, per_run:, provoke: and faults:",
                                path=path, line=root.line if root is not None else None, code="CP101")
        ids = [n.id for n in plan.walk()] if plan is not None else None
        fault_kinds = SimHarness.fault_kinds()
        seen = set()
        for k, v in root.pairs:
            key = k.text if k.is_scalar else None
            if key in seen:
                chk.at(k, "CP102", f"key {key!r} given twice")
                continue
            seen.add(key)
            if key == "nominal":
                x = _number(v)
                if x is None or not 0.0 <= x <= 1.0:
                    chk.at(v, "CP103", "nominal: a share of runs between 0 and 1")
                else:
                    mix.nominal = x
            elif key == "per_run":
                x = _number(v)
                if x is None or x != int(x) or not 1 <= x <= 4:
                    chk.at(v, "CP103", "per_run: a whole number of draws per run, 1 to 4")
                else:
                    mix.per_run = int(x)
            elif key in ("provoke", "faults"):
                if not v.is_sequence:
                    chk.at(v, "CP103", f"{key}: a list of {{kind:, nodes:, weight:}}")
                    continue
                for entry in v:
                    item = _item(entry, key == "faults", chk.at, ids, plan,
                                 fault_kinds if key == "faults" else SUPERVISED_PROVOCATIONS,
                                 OBJECT_PROVOCATIONS, MOTIONS)
                    if item is not None:
                        (mix.faults if item.fault else mix.provoke).append(item)
            else:
                chk.at(k, "CP102", f"unknown key {key!r} (known: nominal, per_run, provoke, faults)")
        if not chk and not mix.items and mix.nominal < 1.0:
            chk.report(path, 1, "CP101", "nothing to provoke or inject: give provoke: or faults:, or nominal: 1")
        if chk:  # in the order found, not sorted
            raise CampaignError(diagnostics=chk.diagnostics)
        return mix


def _document(text: str, path: str) -> Node | None:
    """The document's root node (``None`` when empty); CP100 "not YAML: ..." on a syntax error."""
    try:
        return parse_yaml_pairs(text, path, code="CP100", error=CampaignError)
    except CampaignError as exc:
        d = exc.diagnostics[0]
        prefix = "YAML syntax error: "
        if len(exc.diagnostics) != 1 or not d.message.startswith(prefix):
            raise
        raise CampaignError(f"not YAML: {d.message[len(prefix):]}", path=d.path, line=d.line,
                            code="CP100") from None


def _number(v: Node) -> float | None:
    """A scalar read as a number from its source text (so ``1e3`` counts); quoted text does not; finite."""
    if not isinstance(v, TaggedScalar) or v.tag.endswith(":str") and v.style:
        return None
    try:
        x = float(v.text)
    except ValueError:
        return None
    return x if math.isfinite(x) else None


def _item(entry: Node, fault: bool, err: Callable, ids: list[str] | None, plan: Any, kinds, objects,
          motions) -> MixItem | None:
    if not entry.is_mapping:
        err(entry, "CP103", "an entry is a mapping {kind: KIND, nodes: [NODE, ...], weight: W}")
        return None
    got: dict[str, Node] = {}
    for k, v in entry.pairs:
        key = k.text if k.is_scalar else None
        if key not in ("kind", "nodes", "weight"):
            err(k, "CP102", f"unknown key {key!r} in an entry (known: kind, nodes, weight)")
            return None
        got[key] = v
    kind_n = got.get("kind")
    if kind_n is None or not kind_n.is_scalar:
        err(entry, "CP103", "an entry needs kind:")
        return None
    kind = kind_n.text
    if kind not in kinds:
        err(kind_n, "CP110", f"unknown {'fault' if fault else 'provocation'} kind {kind!r} "
                             f"(known: {', '.join(kinds)})")
        return None
    weight = 1.0
    if "weight" in got:
        w = _number(got["weight"])
        if w is None or w <= 0:
            err(got["weight"], "CP103", "weight: a positive number")
            return None
        weight = w
    nodes_n = got.get("nodes")
    if nodes_n is None or not nodes_n.is_sequence or not len(nodes_n) \
            or not all(n.is_scalar for n in nodes_n):
        err(nodes_n if nodes_n is not None else entry, "CP103", f"{kind}: nodes: a non-empty list of plan nodes")
        return None
    nodes = []
    for n in nodes_n:
        if ids is not None and n.text not in ids:
            err(n, "CP111", f"{kind}: the plan has no node {n.text!r} (nodes: {', '.join(ids)})")
            return None
        if ids is not None and not fault and kind in objects:
            target = next(x for x in plan.walk() if x.id == n.text)
            how = motions.get(target.operator)
            if target.children or how is None or how[0] != "move":
                err(n, "CP112", f"{kind}: {n.text} ({target.operator}) is not a motion; an object is put "
                                f"in the path of one")
                return None
        nodes.append(n.text)
    return MixItem(kind, nodes, weight, fault, entry.line)


def default_mix(plan: Any) -> Mix:
    """Every supervised provocation kind and every fault kind, plus nominal runs (a share of 0.2).

    Objects go in the paths of the trained motions (approach-grasp, transfer,
    approach-ungrasp), each exception where it can happen, each fault where its
    device is used (a gripper at a grasp, a feeder sensor at a feed, the others at
    a motion).
    """
    by_op: dict[str, list[str]] = {}
    for n in plan.walk():
        by_op.setdefault(n.operator, []).append(n.id)
    trained = [i for op in ("approach-grasp", "transfer", "approach-ungrasp") for i in by_op.get(op, [])]
    where = {"object": trained, "object-still": trained, "object-moving": trained,
             "slippage": by_op.get("transfer", []) + by_op.get("approach-ungrasp", []),
             "missing-part": by_op.get("approach-grasp", []), "feeder-empty": by_op.get("approach-grasp", []),
             "misplaced-part": by_op.get("approach-grasp", []), "wrong-tool": by_op.get("pick", [])}
    weight = {"object-still": 3.0, "object-moving": 3.0}
    provoke = [MixItem(k, where[k], weight.get(k, 1.0)) for k in SUPERVISED_PROVOCATIONS
               if k != "object" and where.get(k)]
    fault_where = {"gripper-not-closing": by_op.get("grasp", []), "sensor-stuck": by_op.get("feed-part", [])}
    faults = [MixItem(k, fault_where.get(k) or trained, 0.5, True) for k in SimHarness.fault_kinds()
              if fault_where.get(k) or trained]
    return Mix(nominal=0.2, per_run=1, provoke=provoke, faults=faults)
