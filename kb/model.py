"""The knowledge base as plain Python objects.

These classes hold what the YAML files of ``kb/`` say, already checked by
:mod:`kb.loader`. They are plain data with a few lookups; the engine turns them
into CLIPS facts and a causal graph, ``learning`` reads :class:`DomainSpec`.

Paper words: the *taxonomy* of errors with its three families (§II-3, Fig. 2),
*causal links* between taxonomy nodes (Fig. 13), STRIPS *operators* at three
plan levels (Fig. 17) with their *intended effects* (Fig. 1), and the SKIL
*domain specification* (classification attributes, top-level attributes,
attribute enabling triples; Tables II and IV).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Mapping

__all__ = [
    "CHANNELS", "FAMILIES", "PLAN_LEVELS", "Evidence", "TaxonomyNode", "Taxonomy", "CausalLink",
    "Literal", "Operator", "RecoveryStrategy", "FeatureSpec", "DomainSpec", "KnowledgeBase",
]

#: The six channels of the wrist force/torque sensor, in the order every trace keeps.
CHANNELS = ("Fx", "Fy", "Fz", "Tx", "Ty", "Tz")

#: The three error families of the paper (§II-3), each the root of one tree.
FAMILIES = ("system-fault", "external-exception", "execution-failure")

#: Plan levels of operators (Fig. 17): 1 primitive, 2 operation, 3 task.
PLAN_LEVELS = {1: "primitive", 2: "operation", 3: "task"}


@dataclass(frozen=True, order=True)
class Evidence:
    """One discrete sensor reading, e.g. ``gripper-state=clamping``.

    >>> Evidence.parse("part-in-feeder=false")
    Evidence(sensor='part-in-feeder', value='false')
    >>> str(Evidence("gripper-state", "open"))
    'gripper-state=open'
    """

    sensor: str
    value: str

    @classmethod
    def parse(cls, text: str) -> "Evidence":
        """Read ``sensor=value``; raises ValueError when there is no single ``=``."""
        sensor, sep, value = text.partition("=")
        if not sep or not sensor.strip() or not value.strip() or "=" in value:
            raise ValueError(f"expected 'sensor=value', got {text!r}")
        return cls(sensor.strip(), value.strip())

    def __str__(self) -> str:
        return f"{self.sensor}={self.value}"


@dataclass(frozen=True)
class TaxonomyNode:
    """One kind of error at one level of detail.

    ``attributes`` are the classification attribute values (paper Tables II/IV)
    that identify the node; ``attribute_sets`` holds every alternative set, the
    first being ``attributes`` (one node may be named differently by two domain
    specifications, e.g. a front collision is ``collision_type=front`` in
    Approach-Ungrasp and ``failure_type=fr_collision`` in Approach-Grasp).
    """

    name: str
    parent: str | None
    family: str
    level: int
    description: str
    label: str | None = None
    attributes: dict[str, str] = field(default_factory=dict)
    attribute_sets: tuple[dict[str, str], ...] = ()
    path: str | None = None
    line: int | None = None

    def matches(self, assignment: Mapping[str, str]) -> bool:
        """True if one of this node's attribute sets is contained in ``assignment``
        (a node without attributes matches nothing)."""
        return any(all(assignment.get(a) == v for a, v in s.items()) for s in self.attribute_sets if s)

    @property
    def title(self) -> str:
        """The label for people, or the name with dashes as spaces."""
        return self.label or self.name.replace("-", " ")


class Taxonomy:
    """The error taxonomy: a forest with one tree per family.

    >>> t = Taxonomy([TaxonomyNode("execution-failure", None, "execution-failure", 0, "root"),
    ...               TaxonomyNode("collision", "execution-failure", "execution-failure", 1, "hit",
    ...                            attributes={"failure_type": "collision"},
    ...                            attribute_sets=({"failure_type": "collision"},))])
    >>> t.path("collision")
    ['execution-failure', 'collision']
    >>> t.match({"behavior": "failure", "failure_type": "collision"})
    ['collision']
    """

    def __init__(self, nodes: Iterable[TaxonomyNode]) -> None:
        self.nodes: dict[str, TaxonomyNode] = {n.name: n for n in nodes}
        self._children: dict[str, list[str]] = {n: [] for n in self.nodes}
        for n in self.nodes.values():
            if n.parent in self._children:
                self._children[n.parent].append(n.name)

    def __contains__(self, name: object) -> bool:
        return name in self.nodes

    def __getitem__(self, name: str) -> TaxonomyNode:
        try:
            return self.nodes[name]
        except KeyError:
            raise KeyError(f"no taxonomy node '{name}'") from None

    def __iter__(self):
        return iter(self.nodes.values())

    def __len__(self) -> int:
        return len(self.nodes)

    def roots(self) -> list[str]:
        """Family roots, in the order of :data:`FAMILIES`."""
        return [n.name for n in sorted((n for n in self.nodes.values() if n.parent is None),
                                       key=lambda n: (FAMILIES.index(n.family) if n.family in FAMILIES else 9, n.name))]

    def children(self, name: str) -> list[str]:
        """Direct refinements of ``name``, in file order."""
        self[name]
        return list(self._children[name])

    def ancestors(self, name: str) -> list[str]:
        """Parent, grandparent, ... up to the family root (nearest first)."""
        out: dict[str, None] = {}  # ordered, and a lookup per step that does not grow with the depth
        node = self[name]
        while node.parent is not None and node.parent not in out:
            out[node.parent] = None
            node = self.nodes[node.parent]
        return list(out)

    def path(self, name: str) -> list[str]:
        """Family root → ... → ``name``."""
        return list(reversed(self.ancestors(name))) + [name]

    def descendants(self, name: str) -> list[str]:
        """Every node below ``name`` (depth first, file order)."""
        out: list[str] = []
        stack = list(reversed(self.children(name)))
        while stack:
            n = stack.pop()
            out.append(n)
            stack.extend(reversed(self._children[n]))
        return out

    def is_a(self, name: str, ancestor: str) -> bool:
        """True if ``name`` is ``ancestor`` or a refinement of it."""
        return name == ancestor or ancestor in self.ancestors(name)

    def match(self, assignment: Mapping[str, str]) -> list[str]:
        """The deepest nodes whose attributes all hold in ``assignment``.

        A node is left out when one of its descendants also matches, so the
        answer is the most detailed diagnosis the classification supports.
        """
        hits = {n.name for n in self.nodes.values() if n.matches(assignment)}
        deepest = [h for h in hits if not any(h in self.ancestors(o) for o in hits if o != h)]
        return sorted(deepest, key=lambda n: (-self.nodes[n].level, n))


@dataclass(frozen=True)
class CausalLink:
    """``cause`` may produce ``effect`` (both taxonomy nodes), with prior ``weight``
    in (0, 1]; ``supports``/``excludes`` are the sensor readings that make the
    link more or less plausible in a given situation. ``inherit`` False: the
    link explains its effect node only, not the effect's taxonomy descendants
    (a sensor fault makes an *apparent* deviation, never a real collision)."""

    cause: str
    effect: str
    description: str
    supports: list[Evidence]
    excludes: list[Evidence]
    weight: float
    path: str | None = None
    line: int | None = None
    inherit: bool = True


#: A STRIPS literal: predicate name then arguments, e.g. ``("holding", "?robot", "?part")``.
#: A negative literal starts with ``"not"``: ``("not", "holding", "?robot", "?part")``.
Literal = tuple


@dataclass(frozen=True)
class Operator:
    """A STRIPS-style operator of the plan (Fig. 17).

    ``intended_effects`` are the literals the monitor confirms after execution
    (Fig. 1); ``sensors`` the discrete readings expected once the operator
    succeeded; ``profile`` names the nominal force/torque band watched during the
    motion (``None`` for operators without a monitored motion); ``recovery``
    the strategy names tried in order; ``children`` the decomposition of a
    non-primitive operator into lower-level operators, in execution order.
    """

    name: str
    level: int
    parameters: list[str]
    preconditions: list[Literal]
    add: list[Literal]
    delete: list[Literal]
    intended_effects: list[Literal]
    profile: str | None
    recovery: list[str]
    children: list[str]
    sensors: list[Evidence] = field(default_factory=list)
    description: str = ""
    path: str | None = None
    line: int | None = None

    @property
    def is_primitive(self) -> bool:
        return not self.children


@dataclass(frozen=True)
class RecoveryStrategy:
    """A named way back to a nominal state (paper §II-4, Fig. 3).

    ``handles`` are the taxonomy nodes it recovers from (a refinement of a
    handled node is handled too); ``steps`` the operators of the supervised
    sub-plan it runs, in order (empty when it only waits or asks the operator).
    """

    name: str
    description: str
    handles: list[str]
    steps: list[str]
    path: str | None = None
    line: int | None = None


@dataclass(frozen=True)
class FeatureSpec:
    """How traces become features (§V-B-2): per channel, the mean of
    ``n_windows`` equal windows, the least-squares slope, the monotonicity."""

    n_windows: int = 3
    slopes: bool = True
    monotonicity: bool = True
    channels: tuple[str, ...] = ("Fx", "Fy", "Fz", "Tx", "Ty", "Tz")


@dataclass(frozen=True)
class DomainSpec:
    """A SKIL domain specification (paper Tables II and IV), plus a label map.

    >>> d = DomainSpec("toy", {"behavior": ["normal", "failure"], "failure_type": ["collision", "obstruction"]},
    ...                ["behavior"], [("behavior", "failure", ["failure_type"])], None,
    ...                {"collision": {"behavior": "failure", "failure_type": "collision"}})
    >>> d.decompose("collision")
    {'behavior': 'failure', 'failure_type': 'collision'}
    >>> d.relevant_attributes({"behavior": "failure"})
    ['behavior', 'failure_type']
    >>> d.relevant_attributes({"behavior": "normal"})
    ['behavior']
    """

    name: str
    attributes: dict[str, list[str]]
    top_level: list[str]
    enabling: list[tuple[str, str, list[str]]]
    features: FeatureSpec | None
    label_map: dict[str, dict[str, str]]
    operation: str | None = None
    description: str = ""
    path: str | None = None
    line: int | None = None

    @property
    def labels(self) -> list[str]:
        """The flat labels the label map knows, in file order."""
        return list(self.label_map)

    def enabled(self, attribute: str, value: str) -> list[str]:
        """Attributes enabled once ``attribute`` takes ``value``."""
        out: list[str] = []
        for a, v, enabled in self.enabling:
            if a == attribute and v == value:
                out.extend(e for e in enabled if e not in out)
        return out

    def relevant_attributes(self, assignment: Mapping[str, str]) -> list[str]:
        """Top-level attributes plus those the ``assignment`` enables, recursively
        (the open and closed attributes of SKIL for that assignment)."""
        out = list(self.top_level)
        i = 0
        while i < len(out):
            a = out[i]
            if a in assignment:
                out.extend(e for e in self.enabled(a, assignment[a]) if e not in out)
            i += 1
        return out

    def decompose(self, label: str) -> dict[str, str]:
        """Attribute values of a flat ``label``; KeyError names the known labels."""
        try:
            return dict(self.label_map[label])
        except KeyError:
            raise KeyError(f"domain '{self.name}' has no label '{label}' "
                           f"(known: {', '.join(self.label_map)})") from None

    def label_for(self, assignment: Mapping[str, str]) -> str | None:
        """The flat label whose attribute values are exactly ``assignment``, if any."""
        for label, values in self.label_map.items():
            if values == dict(assignment):
                return label
        return None


@dataclass
class KnowledgeBase:
    """Everything in one KB folder (``kb/`` itself by default)."""

    root: Path
    taxonomy: Taxonomy
    causal: list[CausalLink]
    operators: dict[str, Operator]
    domains: dict[str, DomainSpec]
    rule_files: list[Path]
    learned_files: list[Path]
    cell_files: list[Path]
    strategies: dict[str, RecoveryStrategy] = field(default_factory=dict)
    sensors: dict[str, list[str]] = field(default_factory=dict)

    def domain_for(self, operation: str) -> DomainSpec | None:
        """The domain specification whose ``operation`` is ``operation``."""
        for d in self.domains.values():
            if d.operation == operation:
                return d
        return self.domains.get(operation)

    def links_from(self, cause: str) -> list[CausalLink]:
        return [l for l in self.causal if l.cause == cause]

    def links_to(self, effect: str) -> list[CausalLink]:
        return [l for l in self.causal if l.effect == effect]
