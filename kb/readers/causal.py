"""``causal.yaml``: the causal links between taxonomy nodes, and the sensor
readings (evidence) that support or exclude each."""
from __future__ import annotations

from pathlib import Path

from ..model import CausalLink, Evidence, Taxonomy
from ..yamlio import BAD_VALUE, Checker, Node
from .yamlfile import load_node

__all__ = ["read_causal", "read_evidence", "chain_bound"]

_LINK_REQUIRED = ("cause", "effect", "weight", "description")
#: An explanation follows chains of at most this many links (``engine.causal.explain``) ...
CHAIN_LINKS = 4
#: ... and a causal graph through which more chains than this could reach one
#: failure is refused (``KB226``). Under it an explanation takes well under a
#: second; 40 causes of each other make 90 million chains. The built-in KB's
#: bound is under a thousand.
MAX_CHAINS = 50_000
_LINK_OPTIONAL = ("supports", "excludes", "inherit")


def read_evidence(node: Node, chk: Checker, what: str, sensors: dict[str, list[str]],
                  params: set[str] | None = None) -> list[Evidence]:
    """A list of ``sensor=value`` readings, each checked against ``sensors``
    (a value may also be one of the operator's ``params``)."""
    out: list[Evidence] = []
    for item in chk.sequence(node, what) or []:
        text = chk.str(item, f"{what} item")
        if text is None:
            continue
        try:
            ev = Evidence.parse(text)
        except ValueError as exc:
            chk.error(item, "01", f"{what}: {exc}")
            continue
        if sensors and ev.sensor not in sensors:
            chk.report(item.path, item.line, "KB221",
                       f"{what}: unknown sensor '{ev.sensor}' (sensors: {', '.join(sensors)})")
        elif sensors and ev.value not in sensors[ev.sensor] and not (params and ev.value in params):
            chk.report(item.path, item.line, "KB222",
                       f"{what}: '{ev.value}' is not a value of sensor '{ev.sensor}' "
                       f"(values: {', '.join(sensors[ev.sensor])})")
        out.append(ev)
    return out


def read_causal(path: Path, chk: Checker, taxonomy: Taxonomy, sensors: dict[str, list[str]]) -> list[CausalLink]:
    """``causal.yaml``: links between existing taxonomy nodes with valid evidence."""
    doc = load_node(path, chk)
    if doc is None or not chk.mapping(doc, required=("links",), what="causal file") \
            or "links" not in doc:
        return []
    links: list[CausalLink] = []
    seen: dict[tuple[str, str], int] = {}
    for item in chk.sequence(doc["links"], "links") or []:
        if not chk.mapping(item, required=_LINK_REQUIRED, optional=_LINK_OPTIONAL, what="causal link"):
            continue
        cause = chk.str(item["cause"], "causal link: cause") if "cause" in item else None
        effect = chk.str(item["effect"], "causal link: effect") if "effect" in item else None
        what = f"causal link {cause or '?'} -> {effect or '?'}"
        for end, key in ((cause, "cause"), (effect, "effect")):
            if end is not None and len(taxonomy) and end not in taxonomy:
                chk.report(str(path), item[key].line, "KB220",
                           f"{what}: {key} '{end}' is not a taxonomy node")
        weight = chk.number(item["weight"], f"{what}: weight", low=0, high=1) if "weight" in item else None
        if weight == 0:
            chk.error(item["weight"], BAD_VALUE, f"{what}: weight must be above 0 (drop the link instead)")
        description = chk.str(item["description"], f"{what}: description") if "description" in item else None
        supports = read_evidence(item["supports"], chk, f"{what}: supports", sensors) if "supports" in item else []
        excludes = read_evidence(item["excludes"], chk, f"{what}: excludes", sensors) if "excludes" in item else []
        inherit = chk.boolean(item["inherit"], f"{what}: inherit") if "inherit" in item else True
        for ev in set(supports) & set(excludes):
            chk.report(str(path), item["excludes"].line, "KB225",
                       f"{what}: '{ev}' both supports and excludes the link")
        if cause is not None and cause == effect:
            chk.report(str(path), item.line, "KB224", f"{what}: a node cannot cause itself")
        if cause is not None and effect is not None:
            if (cause, effect) in seen:
                chk.report(str(path), item.line, "KB223",
                           f"{what}: duplicate link (first at line {seen[(cause, effect)]})")
                continue
            seen[(cause, effect)] = item.line
        if None in (cause, effect, weight, description):
            continue
        links.append(CausalLink(cause=cause, effect=effect, description=description, supports=supports,
                                excludes=excludes, weight=float(weight), path=str(path), line=item.line,
                                inherit=inherit is not False))
    if links and len(taxonomy):
        worst, node = chain_bound(links, taxonomy)
        if worst > MAX_CHAINS:
            chk.report(str(path), doc.key_line("links"), "KB226",
                       f"up to {worst} chains of at most {CHAIN_LINKS} links could explain '{node}' (at most "
                       f"{MAX_CHAINS}): explaining a failure could take minutes; link fewer causes to each other")
    return links


def chain_bound(links: list[CausalLink], taxonomy: Taxonomy) -> tuple[int, str]:
    """An upper bound on the chains of at most :data:`CHAIN_LINKS` links an
    explanation can walk back from one node, and that node.

    An explanation of ``v`` follows the links into ``v``, into its taxonomy
    ancestors and into its descendants, then the same from each cause. Let
    ``a(e)`` be the links into ``e``, each counted with the chains behind its
    cause: then the chains at ``v`` are ``a`` summed over ``v``'s ancestors,
    ``v`` and its descendants, two sums the tree gives for all nodes in one
    pass each. Ignoring ``inherit`` and repeated nodes only makes the bound
    larger. Linear in nodes and links per step, however the links fan in.
    """
    order = []  # parents before children (a node in a parent cycle, already an error, is left out)
    for root in (n for n, node in taxonomy.nodes.items() if node.parent is None):
        order.append(root)
        order.extend(taxonomy.descendants(root))
    placed = set(order)
    into: dict[str, list[str]] = {}
    for link in links:
        if link.cause in placed and link.effect in placed:
            into.setdefault(link.effect, []).append(link.cause)
    chains = dict.fromkeys(order, 0)
    for _ in range(CHAIN_LINKS):
        a = {e: sum(1 + chains[c] for c in causes) for e, causes in into.items()}
        down = {}  # a summed over each node and its ancestors
        for n in order:
            parent = taxonomy.nodes[n].parent
            down[n] = a.get(n, 0) + (down[parent] if parent is not None else 0)
        up = dict.fromkeys(order, 0)  # a summed over each node's descendants
        for n in reversed(order):
            parent = taxonomy.nodes[n].parent
            if parent is not None:
                up[parent] += up[n] + a.get(n, 0)
        chains = {n: down[n] + up[n] for n in order}
    node = max(order, key=lambda n: chains[n])
    return chains[node], node
