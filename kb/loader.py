"""Read a knowledge-base folder into a :class:`~kb.model.KnowledgeBase`.

A KB folder holds ``taxonomy.yaml``, ``causal.yaml``, ``operators.yaml``, an
optional ``sensors.yaml`` (the built-in one is used when it is absent),
``domains/*.yaml``, ``rules/*.clp``, ``learned/*.clp`` and ``cell/*.yaml``.
:func:`load_kb` reads and checks the YAML files and lists the others; the
``.clp`` files are checked by :func:`kb.check.check_paths` and loaded into
CLIPS by the engine.

Every problem found is collected and raised at once in one :class:`KBError`,
so a user fixes a file in one go. Codes:

- ``KB100``-``KB105``: YAML syntax and schema (see :mod:`kb.yamlio`).
- ``KB201`` unknown parent, ``KB202`` taxonomy cycle, ``KB203`` family roots
  (a root that is not a family, a family with no root or two roots),
  ``KB204`` level not parent's level + 1, ``KB205`` taxonomy attribute or
  value that no domain specification knows.
- ``KB210``-``KB212``: domain specifications (see :mod:`kb.domains`).
- ``KB220`` causal link endpoint not in the taxonomy, ``KB221`` unknown sensor,
  ``KB222`` value not a value of that sensor, ``KB223`` duplicate link,
  ``KB224`` a link from a node to itself, ``KB225`` a reading that both
  supports and excludes the same link.
- ``KB230`` unknown child operator, ``KB231`` unknown recovery strategy,
  ``KB232`` a strategy handles an unknown taxonomy node, ``KB233`` a strategy
  step that is not an operator, ``KB234`` a literal uses a variable that is not
  a parameter, ``KB235`` an intended effect that is neither added nor deleted,
  ``KB236`` a child whose plan level is not below its parent's, ``KB237`` a
  primitive with children or a higher-level operator without, ``KB238`` a
  malformed literal.
- ``KB240`` a required KB file is missing, ``KB241`` two domain files with
  the same name.

>>> kb = load_kb()
>>> kb.taxonomy.path("front-collision")
['execution-failure', 'deviation-detected', 'collision', 'front-collision']
>>> kb.operators["pick"].children
['move', 'approach-grasp', 'grasp', 'depart']
"""
from __future__ import annotations

import logging
import os
import stat
from importlib.resources import files
from pathlib import Path

from .domains import parse_domain
from .errors import KBError
from .model import (
    FAMILIES, PLAN_LEVELS, CausalLink, DomainSpec, Evidence, KnowledgeBase, Operator,
    RecoveryStrategy, Taxonomy, TaxonomyNode,
)
from .yamlio import BAD_VALUE, Checker, Node, load_yaml

__all__ = ["builtin_root", "load_kb", "read_sensors", "read_taxonomy", "read_causal", "read_operators",
           "parse_literal"]

log = logging.getLogger(__name__)

KB_FILES = ("sensors.yaml", "taxonomy.yaml", "causal.yaml", "operators.yaml")
REQUIRED_FILES = ("taxonomy.yaml", "causal.yaml", "operators.yaml")


def builtin_root() -> Path:
    """The folder of the built-in KB (the installed ``kb`` package)."""
    return Path(str(files("kb")))


def load_kb(root: str | os.PathLike | None = None) -> KnowledgeBase:
    """Read and check the KB in ``root`` (the built-in KB when ``None``).

    Raises :class:`KBError` holding every diagnostic found in the YAML files.
    """
    base = builtin_root() if root is None else Path(root)
    chk = Checker()
    if not base.is_dir():
        raise KBError("not a KB folder", path=str(base), code="KB240")
    for name in REQUIRED_FILES:
        if not (base / name).is_file():
            chk.report(str(base / name), None, "KB240", f"KB file '{name}' is missing from {base}")
    kb = read_kb_parts(base, chk)
    chk.raise_if_any()
    log.debug("loaded KB %s: %d taxonomy nodes, %d causal links, %d operators, %d domains",
              base, len(kb.taxonomy), len(kb.causal), len(kb.operators), len(kb.domains))
    return kb


def read_kb_parts(base: Path, chk: Checker, *, fallback: bool = True) -> KnowledgeBase:
    """Read whatever KB files ``base`` has, recording problems in ``chk``.

    With ``fallback``, a missing sensors, taxonomy or domain set is taken from
    the built-in KB so that references in the files present can be checked.
    """
    builtin = builtin_root()

    def pick(name: str) -> Path | None:
        p = base / name
        if p.is_file():
            return p
        if fallback and base.resolve() != builtin.resolve() and (builtin / name).is_file():
            return builtin / name
        return None

    sensors = read_sensors(pick("sensors.yaml"), chk)
    domain_dir = base / "domains"
    if not domain_dir.is_dir() and fallback:
        domain_dir = builtin / "domains"
    domains = read_domains(sorted(domain_dir.glob("*.yaml")) if domain_dir.is_dir() else [], chk)
    tax_path = pick("taxonomy.yaml")
    taxonomy = read_taxonomy(tax_path, chk, domains=domains) if tax_path else Taxonomy([])
    causal = read_causal(base / "causal.yaml", chk, taxonomy, sensors) if (base / "causal.yaml").is_file() else []
    operators, strategies = ({}, {})
    if (base / "operators.yaml").is_file():
        operators, strategies = read_operators(base / "operators.yaml", chk, taxonomy, sensors)
    return KnowledgeBase(
        root=base,
        taxonomy=taxonomy,
        causal=causal,
        operators=operators,
        domains=domains,
        rule_files=sorted((base / "rules").glob("*.clp")),
        learned_files=sorted((base / "learned").glob("*.clp")),
        cell_files=sorted((base / "cell").glob("*.yaml")),
        strategies=strategies,
        sensors=sensors,
    )


def _load(path: Path, chk: Checker) -> Node | None:
    home = path.parent.parent if path.parent.name in ("domains", "cell") else path.parent
    try:
        if path.is_symlink() and home.resolve() not in path.resolve().parents:
            chk.report(str(path), None, "KB100", f"leads outside its folder {home} (to {path.resolve()}): "
                                                 f"refused unread")
            return None
    except (OSError, RuntimeError) as exc:
        chk.report(str(path), None, "KB100", f"cannot resolve the path: {exc}")
        return None
    try:
        return load_yaml(path)
    except KBError as exc:
        chk.diagnostics.extend(exc.diagnostics)
        return None


# ------------------------------------------------------------------------ sensors
def read_sensors(path: Path | None, chk: Checker) -> dict[str, list[str]]:
    """``sensors.yaml``: sensor name → allowed values."""
    if path is None:
        return {}
    doc = _load(path, chk)
    if doc is None or not chk.mapping(doc, required=("sensors",), what="sensors file") \
            or "sensors" not in doc:
        return {}
    out: dict[str, list[str]] = {}
    snode = doc["sensors"]
    if not chk.mapping(snode, what="sensors", open_keys=True):
        return {}
    for name, node in snode.items():
        if chk.mapping(node, required=("values",), optional=("description",), what=f"sensor '{name}'"):
            values = chk.str_list(node["values"], f"sensor '{name}': values", unique=True) if "values" in node else None
            if "description" in node:
                chk.str(node["description"], f"sensor '{name}': description", nonempty=False)
            if values:
                out[name] = values
            elif values is not None:
                chk.error(node["values"], BAD_VALUE, f"sensor '{name}' has no values")
    return out


# ----------------------------------------------------------------------- domains
def read_domains(paths: list[Path], chk: Checker) -> dict[str, DomainSpec]:
    out: dict[str, DomainSpec] = {}
    for p in paths:
        doc = _load(p, chk)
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


# ---------------------------------------------------------------------- taxonomy
_NODE_REQUIRED = ("level", "description")
_NODE_OPTIONAL = ("parent", "label", "attributes")


def read_taxonomy(path: Path, chk: Checker, *, domains: dict[str, DomainSpec] | None = None) -> Taxonomy:
    """``taxonomy.yaml``: checked as a forest with one tree per family.

    Nodes with problems of their own are still returned when they can be built,
    so that references to them do not cascade into more diagnostics.
    """
    doc = _load(path, chk)
    if doc is None or not chk.mapping(doc, required=("nodes",), what="taxonomy file") \
            or "nodes" not in doc:
        return Taxonomy([])
    nodes_node = doc["nodes"]
    if not chk.mapping(nodes_node, what="taxonomy nodes", open_keys=True):
        return Taxonomy([])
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

    # parents must exist
    for name, r in raw.items():
        if r["parent"] is not None and r["parent"] not in raw:
            chk.report(str(path), r["node"]["parent"].line, "KB201",
                       f"taxonomy node '{name}': unknown parent '{r['parent']}'")

    # cycles: follow parents; a node is in a cycle if it reaches itself
    reported: set[str] = set()
    for name in raw:
        seen: list[str] = []
        cur: str | None = name
        while cur is not None and cur in raw and cur not in seen:
            seen.append(cur)
            cur = raw[cur]["parent"]
        if cur is not None and cur in seen:
            cycle = seen[seen.index(cur):]
            if not (set(cycle) & reported):
                reported.update(cycle)
                first = min(cycle, key=lambda c: raw[c]["line"])
                order = cycle[cycle.index(first):] + cycle[:cycle.index(first)]
                chk.report(str(path), raw[first]["line"], "KB202",
                           "taxonomy cycle: " + " -> ".join(order + [first]) + " (each node's parent)")

    # family roots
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

    # family and depth of each node whose ancestry is sound
    built: list[TaxonomyNode] = []
    for name, r in raw.items():
        chain = [name]
        cur = r["parent"]
        ok = True
        while cur is not None:
            if cur not in raw or cur in chain:
                ok = False
                break
            chain.append(cur)
            cur = raw[cur]["parent"]
        root = chain[-1]
        family = root if ok and root in FAMILIES else None
        depth = len(chain) - 1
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
    return Taxonomy(built)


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


# ------------------------------------------------------------------------ causal
_LINK_REQUIRED = ("cause", "effect", "weight", "description")
_LINK_OPTIONAL = ("supports", "excludes", "inherit")


def _read_evidence(node: Node, chk: Checker, what: str, sensors: dict[str, list[str]],
                   params: set[str] | None = None) -> list[Evidence]:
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
    doc = _load(path, chk)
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
        supports = _read_evidence(item["supports"], chk, f"{what}: supports", sensors) if "supports" in item else []
        excludes = _read_evidence(item["excludes"], chk, f"{what}: excludes", sensors) if "excludes" in item else []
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
    return links


# --------------------------------------------------------------------- operators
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
    doc = _load(path, chk)
    if doc is None or not chk.mapping(doc, required=("operators",), optional=("strategies",),
                                      what="operators file") or "operators" not in doc:
        return {}, {}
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

    operators: dict[str, Operator] = {}
    onodes = doc["operators"]
    child_refs: list[tuple[str, str, Node]] = []
    if not chk.mapping(onodes, what="operators", open_keys=True):
        return {}, strategies
    for name, o in onodes.items():
        what = f"operator '{name}'"
        if not chk.mapping(o, required=_OP_REQUIRED, optional=_OP_OPTIONAL, what=what):
            continue
        level = chk.number(o["level"], f"{what}: level", integer=True) if "level" in o else None
        if level is not None and level not in PLAN_LEVELS:
            chk.error(o["level"], BAD_VALUE, f"{what}: level {level} is not a plan level "
                                             f"({', '.join(f'{k} {v}' for k, v in PLAN_LEVELS.items())})")
            level = None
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
        pset = set(params or [])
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
        profile = None
        if "profile" in o and not o["profile"].is_null:
            profile = chk.str(o["profile"], f"{what}: profile")
        op_sensors = (_read_evidence(o["sensors"], chk, f"{what}: sensors", sensors, pset)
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
            continue
        operators[name] = Operator(
            name=name, level=level, parameters=params, preconditions=lits["preconditions"], add=lits["add"],
            delete=lits["delete"], intended_effects=lits["intended_effects"], profile=profile,
            recovery=recovery or [], children=children or [], sensors=op_sensors, description=description,
            path=str(path), line=onodes.key_line(name))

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
    return operators, strategies


def _lit_text(lit: tuple) -> str:
    if lit and lit[0] == "not":
        return f"(not ({' '.join(lit[1:])}))"
    return f"({' '.join(lit)})"


# ------------------------------------------------------------------ .clp files
#: A .clp file larger than this is refused unread (checking runs at ~1 MB/s).
MAX_CLP_BYTES = 32 * 2**20


def read_clp_text(path: str | os.PathLike, folder: str | os.PathLike | None = None) -> str:
    """The text of the ``.clp`` file ``path``, read once, refused unread unless it is
    a regular file inside ``folder`` (the KB folder; by default the file's own).

    A FIFO or device would block or never end, and a symbolic link leading out
    of the folder would show another file's text in the diagnostics: both are
    refused before a byte is read (``KB307``). The file is opened without
    blocking and checked again on the open descriptor, so a file swapped
    between the check and the read is caught too.

    >>> read_clp_text("/dev/null")
    Traceback (most recent call last):
    ...
    kb.errors.KBError: /dev/null: [KB307] not a regular file (a character device): refused unread
    """
    p = Path(path)
    home = Path(folder) if folder is not None else p.parent
    try:
        home_real = home.resolve()
        real = p.resolve()
    except (OSError, RuntimeError) as exc:  # a loop of links
        raise KBError(f"cannot resolve the path: {exc}", path=str(p), code="KB307") from None
    if home_real not in real.parents:
        raise KBError(f"leads outside its folder {home} (to {real}): refused unread", path=str(p), code="KB307")
    try:
        fd = os.open(p, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_NOCTTY", 0))
    except OSError as exc:
        raise KBError(f"cannot read file: {exc.strerror or exc}", path=str(p), code="KB307") from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise KBError(f"not a regular file ({_file_kind(st.st_mode)}): refused unread", path=str(p),
                          code="KB307")
        if st.st_nlink > 1:
            # a hard link is the same file as another name, perhaps outside the folder:
            # where it leads cannot be told, so it is refused unread
            raise KBError(f"a file with {st.st_nlink} hard links (another name for it may lie outside "
                          f"the folder {home}): refused unread", path=str(p), code="KB307")
        opened = Path(f"/proc/self/fd/{fd}")
        if opened.exists():  # what was opened, whatever happened to the path meanwhile
            where = Path(os.path.realpath(opened))
            if home_real not in where.parents:
                raise KBError(f"leads outside its folder {home} (to {where}): refused unread",
                              path=str(p), code="KB307")
        if st.st_size > MAX_CLP_BYTES:
            raise KBError(f"file too large ({st.st_size / 2**20:.0f} MiB; the limit is "
                          f"{MAX_CLP_BYTES // 2**20} MiB)", path=str(p), code="KB307")
        chunks, total = [], 0
        while True:
            chunk = os.read(fd, 1 << 20)
            if not chunk:
                break
            total += len(chunk)
            if total > MAX_CLP_BYTES:  # grew while being read
                raise KBError(f"file too large (over {MAX_CLP_BYTES // 2**20} MiB)", path=str(p), code="KB307")
            chunks.append(chunk)
    except OSError as exc:
        raise KBError(f"cannot read file: {exc.strerror or exc}", path=str(p), code="KB307") from None
    finally:
        os.close(fd)
    try:
        return b"".join(chunks).decode("utf-8")
    except UnicodeDecodeError as exc:
        raise KBError(f"not UTF-8 text: {exc.reason}", path=str(p), code="KB307") from None


def kb_folder_of(path: str | os.PathLike) -> Path:
    """The KB folder a ``.clp`` file belongs to: above ``rules/`` or ``learned/``, else its own.

    >>> kb_folder_of("kb/rules/10-diagnosis.clp"), kb_folder_of("lone.clp")
    (PosixPath('kb'), PosixPath('.'))
    """
    parent = Path(path).parent
    return parent.parent if parent.name in ("rules", "learned") else parent


def _file_kind(mode: int) -> str:
    for test, name in ((stat.S_ISFIFO, "a FIFO"), (stat.S_ISCHR, "a character device"),
                       (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket"),
                       (stat.S_ISDIR, "a folder")):
        if test(mode):
            return name
    return "not a plain file"
