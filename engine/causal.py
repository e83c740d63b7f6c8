"""The causal graph of the model of errors, and explanation queries over it.

The model of errors (paper §II-3, Figs. 2 and 13) is a taxonomy with
cause-effect links at several of its levels. :class:`CausalGraph` is a networkx
``DiGraph`` whose nodes are the taxonomy nodes (attributes ``parent``,
``family``, ``level``, ``label``, ``description``) and whose edges are the
causal links (attributes ``weight``, ``description``, ``supports``,
``excludes``, ``inherit``, ``path``, ``line``). Taxonomy edges are not graph edges: the
taxonomy lives in the node attributes, so a path in the graph is always a
causal chain.

:func:`explain` answers "what could have caused FAILURE, given this
evidence?".

Chains
    A chain is a simple path of causal links ``root -> ... -> FAILURE`` whose
    first node is a root cause: a node of the ``system-fault`` or
    ``external-exception`` family. Going backwards from a node X, a link is
    followed when its effect is X *or a taxonomy ancestor of X* (a link into
    ``collision`` explains ``front-collision``: what causes a collision in
    general causes this one), unless the link says ``inherit: false``: a link
    into a generic detection node (``ft-dropout -> deviation-detected``: a
    sensor fault makes an *apparent* deviation) explains that node itself and
    never a real front collision below it. Links into a *refinement* of X are followed too
    (a cause of ``front-collision`` is a possible cause of ``collision``), at
    half weight because X may not be that refinement; a link into an ancestor counts ``0.8`` per level
    between the ancestor and X, so a specific link outranks a general one of
    the same weight. Chains have at most ``max_links`` links (default
    4); a node never repeats in a chain, so cycles in the graph are harmless.

Judging a link against the evidence (discrete sensor readings ``name=value``)
    * ``excluded``: one of the link's ``excludes`` readings was observed;
    * ``supported``: otherwise, one of its ``supports`` readings was observed;
    * ``unknown``: neither (nothing observed speaks for or against it).

Ranking (deterministic)
    ``score = product over links of weight x factor(status) x attach``, with
    factor 1.0 for supported and 0.5 for unknown links, and ``attach`` the
    ancestor or refinement factor above (1.0 for a link into X itself). Chains are sorted by score
    (descending), then number of links (fewer first), then the node names
    (alphabetical). A chain with an excluded link is ruled out: it is left out
    of ``chains`` and listed, with score 0, in ``ruled_out`` (same order
    without the score), so a user can see why a cause was dismissed.

Levels of detail
    ``levels`` is the taxonomy path family root -> FAILURE; ``level_details``
    adds each node's level, label and description, so the answer can be read
    at the depth the user needs ("deviation detected" < "collision" <
    "front collision").

Example:

>>> from kb.model import Taxonomy, TaxonomyNode, CausalLink, Evidence
>>> nodes = [TaxonomyNode("external-exception", None, "external-exception", 0, "outside"),
...          TaxonomyNode("unexpected-object", "external-exception", "external-exception", 1, "object"),
...          TaxonomyNode("execution-failure", None, "execution-failure", 0, "failure"),
...          TaxonomyNode("collision", "execution-failure", "execution-failure", 1, "hit"),
...          TaxonomyNode("front-collision", "collision", "execution-failure", 2, "head-on")]
>>> links = [CausalLink("unexpected-object", "collision", "in the path", [], [], 0.6)]
>>> g = CausalGraph.from_parts(Taxonomy(nodes), links)
>>> e = explain(g, "front-collision", {})
>>> [c.nodes for c in e.chains], round(e.chains[0].score, 3)
([['unexpected-object', 'front-collision']], 0.24)
>>> e.levels
['execution-failure', 'collision', 'front-collision']
"""
from __future__ import annotations

import difflib
from dataclasses import dataclass, field
from typing import Iterable, Mapping

import networkx as nx

from .errors import ExplainError

__all__ = ["CausalGraph", "Explanation", "Chain", "LinkJudgement", "explain",
           "format_explanation", "ROOT_FAMILIES"]

#: Families whose nodes are root causes of a chain.
ROOT_FAMILIES = ("system-fault", "external-exception")
STATUS_FACTOR = {"supported": 1.0, "unknown": 0.5, "excluded": 0.0}
REFINEMENT_FACTOR = 0.5
ANCESTOR_FACTOR = 0.8


class CausalGraph(nx.DiGraph):
    """Taxonomy nodes with causal links as edges; see the module docstring."""

    @classmethod
    def from_kb(cls, kb) -> "CausalGraph":
        """The graph of a loaded :class:`kb.KnowledgeBase`."""
        return cls.from_parts(kb.taxonomy, kb.causal, sensors=getattr(kb, "sensors", None))

    @classmethod
    def from_parts(cls, taxonomy, links: Iterable, sensors: Mapping[str, list] | None = None) -> "CausalGraph":
        g = cls()
        g.graph["sensors"] = {k: [str(v) for v in vals] for k, vals in (sensors or {}).items()}
        for node in taxonomy.nodes.values():
            g.add_node(node.name, parent=node.parent, family=node.family, level=int(node.level),
                       label=getattr(node, "label", None) or node.name.replace("-", " "),
                       description=node.description or "")
        for link in links:
            for end in (link.cause, link.effect):
                if end not in g:
                    raise ExplainError(f"causal link {link.cause} -> {link.effect}: unknown node '{end}'",
                                       path=getattr(link, "path", None) or "<causal>",
                                       line=getattr(link, "line", None), code="EX110")
            g.add_edge(link.cause, link.effect, weight=float(link.weight),
                       description=link.description or "",
                       supports=[(e.sensor, str(e.value)) for e in link.supports],
                       excludes=[(e.sensor, str(e.value)) for e in link.excludes],
                       inherit=bool(getattr(link, "inherit", True)),
                       path=getattr(link, "path", None), line=getattr(link, "line", None))
        return g

    def fingerprint(self) -> str:
        """A digest of what explanations depend on: the nodes, the causal links
        and the sensors, with their data. Two graphs of the same KB have the same
        fingerprint; any change to a node, a link or a sensor changes it."""
        import hashlib

        def plain(data: dict) -> list:
            return sorted((k, repr(v)) for k, v in data.items() if k not in ("path", "line"))
        text = repr((sorted((n, plain(d)) for n, d in self.nodes(data=True)),
                     sorted((u, v, plain(d)) for u, v, d in self.edges(data=True)),
                     sorted((k, repr(v)) for k, v in self.graph.items())))
        return hashlib.sha1(text.encode()).hexdigest()

    # -- taxonomy views --------------------------------------------------------------

    def ancestors_of(self, name: str) -> list[str]:
        """Taxonomy ancestors, nearest first (not causal ancestors)."""
        out: list[str] = []
        parent = self.nodes[name]["parent"]
        while parent is not None and parent in self and parent not in out:
            out.append(parent)
            parent = self.nodes[parent]["parent"]
        return out

    def _children(self) -> dict[str, list[str]]:
        """The taxonomy's children of each node, sorted: made once (again if nodes were added)."""
        index = getattr(self, "_children_index", None)
        if index is None or index[0] != self.number_of_nodes():
            children: dict[str, list[str]] = {}
            for n, d in self.nodes(data=True):
                children.setdefault(d["parent"], []).append(n)
            index = self._children_index = (self.number_of_nodes(), {k: sorted(v) for k, v in children.items()})
        return index[1]

    def children_of(self, name: str) -> list[str]:
        return list(self._children().get(name, ()))

    def descendants_of(self, name: str) -> list[str]:
        children = self._children()
        out, stack = [], children.get(name, [])[::-1]
        while stack:
            n = stack.pop()
            out.append(n)
            stack.extend(children.get(n, [])[::-1])
        return out

    def taxonomy_path(self, name: str) -> list[str]:
        return list(reversed(self.ancestors_of(name))) + [name]

    def roots(self) -> list[str]:
        return sorted(n for n, d in self.nodes(data=True) if d["parent"] is None)

    def is_root_cause(self, name: str) -> bool:
        return self.nodes[name]["family"] in ROOT_FAMILIES


@dataclass
class LinkJudgement:
    """One link of a chain and what the evidence says about it."""

    cause: str
    effect: str
    status: str                      # supported | excluded | unknown
    evidence: list[str] = field(default_factory=list)   # the readings that decided it
    weight: float = 1.0
    description: str = ""
    via: str | None = None           # the node the chain's next step is, when the link's
                                     # effect is its ancestor or refinement

    def to_dict(self) -> dict:
        return {"cause": self.cause, "effect": self.effect, "status": self.status,
                "evidence": list(self.evidence), "weight": self.weight,
                "description": self.description, "via": self.via}


@dataclass
class Chain:
    """A causal chain, root cause first, the explained failure last."""

    nodes: list[str]
    score: float
    links: list[LinkJudgement]
    root_path: list[str] = field(default_factory=list)   # taxonomy path of the root cause

    @property
    def root(self) -> str:
        return self.nodes[0]

    @property
    def excluded(self) -> bool:
        return any(l.status == "excluded" for l in self.links)

    def to_dict(self) -> dict:
        return {"nodes": list(self.nodes), "score": round(self.score, 6), "root": self.root,
                "root_path": list(self.root_path), "links": [l.to_dict() for l in self.links]}


@dataclass
class Explanation:
    """The answer to "what could have caused FAILURE given EVIDENCE"."""

    failure: str
    levels: list[str]
    chains: list[Chain]
    ruled_out: list[Chain] = field(default_factory=list)
    evidence: dict[str, str] = field(default_factory=dict)
    level_details: list[dict] = field(default_factory=list)

    def to_dict(self) -> dict:
        return {"failure": self.failure, "evidence": dict(self.evidence), "levels": list(self.levels),
                "level_details": [dict(d) for d in self.level_details],
                "chains": [c.to_dict() for c in self.chains],
                "ruled_out": [c.to_dict() for c in self.ruled_out]}


def _judge(data: dict, evidence: Mapping[str, str]) -> tuple[str, list[str]]:
    hits = [f"{s}={v}" for s, v in data["excludes"] if evidence.get(s) == v]
    if hits:
        return "excluded", hits
    hits = [f"{s}={v}" for s, v in data["supports"] if evidence.get(s) == v]
    if hits:
        return "supported", hits
    return "unknown", []


def _suggest(name: str, known: Iterable[str]) -> str:
    close = difflib.get_close_matches(name, sorted(known), n=3, cutoff=0.5)
    return f" (did you mean {', '.join(close)}?)" if close else ""


def check_evidence(graph: CausalGraph, evidence: Mapping[str, str]) -> dict[str, str]:
    """Evidence as ``{sensor: value}`` strings, checked against the KB's sensors
    when the graph knows them (ExplainError EX102 unknown sensor, EX103 value)."""
    sensors = graph.graph.get("sensors") or {}
    out: dict[str, str] = {}
    for name, value in evidence.items():
        name, value = str(name), str(value).lower() if isinstance(value, bool) else str(value)
        if sensors:
            if name not in sensors:
                raise ExplainError(f"unknown sensor '{name}'{_suggest(name, sensors)}",
                                   path="<command line>", code="EX102")
            if sensors[name] and value not in sensors[name]:
                raise ExplainError(f"sensor '{name}' has no value '{value}' "
                                   f"(values: {', '.join(sensors[name])})", path="<command line>", code="EX103")
        out[name] = value
    return out


def explain(graph: CausalGraph, failure: str, evidence: Mapping[str, str] | None = None,
            *, max_links: int = 4) -> Explanation:
    """Ranked causal chains that could explain ``failure`` given ``evidence``.

    See the module docstring for how chains are found, judged and ranked.
    Raises ExplainError (EX101) when ``failure`` is not a taxonomy node (the
    message suggests the closest names), EX102/EX103 for unknown evidence.
    """
    if failure not in graph:
        raise ExplainError(f"unknown failure '{failure}'{_suggest(failure, graph.nodes)}",
                           path="<command line>", code="EX101")
    ev = check_evidence(graph, evidence or {})

    known_entries: dict[str, list[tuple[str, str, str | None, float]]] = {}

    def entries(node: str) -> list[tuple[str, str, str | None, float]]:
        """(cause, link effect, via, attach factor) of links explaining ``node``
        (the same for every chain that reaches ``node``: made once per node)."""
        got = known_entries.get(node)
        if got is not None:
            return got
        out = known_entries[node] = []
        lineage = graph.ancestors_of(node)
        ancestors = set(lineage)
        targets = [(node, None, 1.0)] + [(a, node, ANCESTOR_FACTOR ** k)
                                         for k, a in enumerate(lineage, 1)]
        targets += [(d, node, REFINEMENT_FACTOR) for d in graph.descendants_of(node)]
        for effect, via, factor in targets:
            for cause in sorted(graph.predecessors(effect)):
                if effect in ancestors and not graph.edges[cause, effect]["inherit"]:
                    continue
                out.append((cause, effect, via if effect != node else None, factor))
        return out

    found: dict[tuple, Chain] = {}

    def walk(node: str, tail: list[LinkJudgement], tail_nodes: list[str], score: float):
        if len(tail) >= max_links:
            return
        for cause, effect, via, factor in entries(node):
            if cause in tail_nodes:
                continue
            data = graph.edges[cause, effect]
            status, hits = _judge(data, ev)
            judged = LinkJudgement(cause, effect, status, hits, data["weight"], data["description"],
                                   via=node if effect != node else None)
            links = [judged] + tail
            nodes = [cause] + tail_nodes
            s = score * data["weight"] * STATUS_FACTOR[status] * factor
            if graph.is_root_cause(cause):
                key = tuple(nodes)
                if key not in found or found[key].score < s:
                    found[key] = Chain(nodes, s, links, graph.taxonomy_path(cause))
            walk(cause, links, nodes, s)

    walk(failure, [], [failure], 1.0)
    order = sorted(found.values(), key=lambda c: (-c.score, len(c.links), c.nodes))
    chains = [c for c in order if not c.excluded]
    ruled_out = sorted((c for c in order if c.excluded), key=lambda c: (len(c.links), c.nodes))
    levels = graph.taxonomy_path(failure)
    details = [{"name": n, "level": graph.nodes[n]["level"], "label": graph.nodes[n]["label"],
                "family": graph.nodes[n]["family"], "description": graph.nodes[n]["description"]}
               for n in levels]
    return Explanation(failure, levels, chains, ruled_out, ev, details)


def format_explanation(exp: Explanation, *, top: int = 10, graph: CausalGraph | None = None) -> str:
    """The explanation as text for people (what ``cellsup explain`` prints)."""
    lines = []
    ev = ", ".join(f"{k}={v}" for k, v in exp.evidence.items()) or "none"
    lines.append(f"What could have caused {exp.failure}? (evidence: {ev})")
    lines.append("")
    lines.append("Levels of detail:")
    for d in exp.level_details:
        lines.append(f"  {'  ' * d['level']}{d['name']} (level {d['level']}): {d['description']}")
    lines.append("")
    if not exp.chains:
        lines.append("No causal chain to a root cause fits the evidence.")
    else:
        shown = exp.chains[:top]
        lines.append(f"Causes, most plausible first ({len(exp.chains)} chains"
                     + (f", top {top} shown" if len(exp.chains) > top else "") + "):")
        for i, chain in enumerate(shown, 1):
            lines.append(f"{i:2d}. {' -> '.join(chain.nodes)}   score {chain.score:.3f}")
            lines.append(f"      root cause: {' > '.join(chain.root_path)}")
            for link in chain.links:
                why = f" [{', '.join(link.evidence)}]" if link.evidence else ""
                via = f" (as {link.via})" if link.via else ""
                lines.append(f"      {link.cause} -> {link.effect}{via}: {link.status}{why}"
                             f" w={link.weight:g}  {link.description}")
    if exp.ruled_out:
        lines.append("")
        lines.append(f"Ruled out by the evidence ({len(exp.ruled_out)}):")
        for chain in exp.ruled_out[:top]:
            bad = [l for l in chain.links if l.status == "excluded"]
            reason = "; ".join(f"{l.cause} -> {l.effect} excluded by {', '.join(l.evidence)}" for l in bad)
            lines.append(f"    {' -> '.join(chain.nodes)}  ({reason})")
        if len(exp.ruled_out) > top:
            lines.append(f"    ... and {len(exp.ruled_out) - top} more")
    return "\n".join(lines) + "\n"


def to_dot(graph: CausalGraph) -> str:
    """The causal graph in Graphviz dot: causal links solid, taxonomy dashed."""
    def q(s: str) -> str:
        return '"' + str(s).replace("\\", "\\\\").replace('"', '\\"') + '"'
    colours = {"system-fault": "lightsalmon", "external-exception": "lightgoldenrod",
               "execution-failure": "lightblue"}
    out = ["digraph causal {", "  rankdir=LR;", "  node [shape=box, style=filled, fontsize=10];"]
    for n, d in sorted(graph.nodes(data=True)):
        out.append(f"  {q(n)} [fillcolor={q(colours.get(d['family'], 'white'))}, "
                   f"tooltip={q(d['description'])}];")
    for n, d in sorted(graph.nodes(data=True)):
        if d["parent"] is not None:
            out.append(f"  {q(d['parent'])} -> {q(n)} [style=dashed, arrowhead=none, color=gray];")
    for u, v, d in sorted(graph.edges(data=True)):
        out.append(f"  {q(u)} -> {q(v)} [label={q(format(d['weight'], 'g'))}, "
                   f"tooltip={q(d['description'])}];")
    out.append("}")
    return "\n".join(out) + "\n"
