"""Load the cell model (frames and relations) from YAML files.

``load_cell_model()`` reads every ``*.yaml`` of the built-in ``kb/cell/``
folder (in name order); ``load_cell_model(paths)`` reads the files given (a
folder stands for its ``*.yaml``). The files share one name space: a frame is
defined once. The whole model is checked before anything is returned, and
every problem is reported as ``path:line: [CM1xx] message`` in one
:class:`~cell.errors.CellModelError` (codes in :mod:`cell.errors`).

File format (see ``kb/cell/frames.yaml`` and ``docs/usage-cell.md``)::

    servers: [operational_server, low_level_monitor]
    frames:
      plays:                       # a relation is a frame that is_a relation
        is_a: relation
        type: intransitive
        inherits: inclusion(main_attributes)
        inverse_relation: played_by
      robot_component:
        is_a: manufacturing_component
        applications: [assembly, gluing]          # a plain value
        current_position:                         # facets
          if_read: {server: operational_server, service: GET_POSITION}
          if_write: {server: operational_server, service: MOVE_WC, params: {target: $value}}

>>> fs = load_cell_model()
>>> fs.get("blearn_robot", "current_tool")       # through plays -> the role
'gripper_1'
>>> fs.get("scara_ctrl_1", "controls")            # inverse kept by the loader
['scara_1']
"""
from __future__ import annotations

import logging
import os
from importlib import resources
from pathlib import Path
from typing import Iterable

from kb.errors import escape_name
from kb.yamlio import Checker, Node, load_yaml

from .demons import Demon, Method
from .errors import CellModelError
from .frames import MISSING, Frame, FrameSystem, Slot
from .relations import INTRANSITIVE, RELATION_ROOT, TRANSITIVE, Relation, parse_inclusion

__all__ = ["load_cell_model", "builtin_cell_files", "model_files"]

log = logging.getLogger(__name__)

FACETS = ("value", "default", "if_read", "if_write", "method", "doc")
FRAME_KEYS = ("is_a", "doc")
RELATION_KEYS = ("type", "inverse_relation", "inherits")
RESERVED = {"is_a"}


def builtin_cell_files() -> list[Path]:
    """The ``*.yaml`` files of the built-in cell model, in name order."""
    folder = Path(str(resources.files("kb") / "cell"))
    return sorted(folder.glob("*.yaml"))


def model_files(paths: Iterable[str | os.PathLike] | None = None) -> list[Path]:
    """The cell model's ``*.yaml`` files: the built-in ones for ``None``; else each path, a
    folder standing for its ``*.yaml`` files in name order."""
    if paths is None:
        return builtin_cell_files()
    out: list[Path] = []
    for p in map(Path, paths):
        out.extend(sorted(p.glob("*.yaml")) if p.is_dir() else [p])
    return out


class _Raw:
    """A frame as read, before references are checked."""

    def __init__(self, name: str, node: Node, key_line: int):
        self.name, self.node, self.line = name, node, key_line
        self.is_a: list[str] = []
        self.is_a_node: Node | None = None


def load_cell_model(paths: Iterable[str | os.PathLike] | None = None, *,
                    request_timeout: float = 2.0) -> "FrameSystem":
    """Read, check and build the cell model (see the module doc)."""
    files = model_files(paths)
    chk = Checker("CM1")
    raws, servers = _read_files(files, chk)
    _check_is_a(raws, chk)
    fs = FrameSystem(request_timeout=request_timeout)
    fs.declared_servers = set(servers)
    # relations first: slot names depend on them
    _build_relations(fs, raws, chk)
    links = _build_frames(fs, raws, chk, servers)
    chk.raise_if_any(CellModelError)
    fs.changed()
    for name, rel, targets, _node in links:
        fs.set(name, rel, targets)
    log.info("cell model: %d frames, %d relations from %d files", len(fs.frames), len(fs.relations), len(files))
    return fs


def _read_files(files: list[Path], chk: Checker) -> tuple[dict[str, _Raw], set[str]]:
    """Every file's frames as read (name -> :class:`_Raw`) and the servers they declare."""
    raws: dict[str, _Raw] = {}
    servers: set[str] = set()
    for path in files:
        doc = load_yaml(path, code_prefix="CM1", error=CellModelError)
        if doc.is_null:
            continue
        if not chk.mapping(doc, optional=("servers", "frames", "doc", "opcua"),
                           what="cell model file"):
            continue
        if "servers" in doc:
            servers.update(chk.str_list(doc["servers"], "servers") or [])
        if "frames" not in doc:
            continue
        frames = doc["frames"]
        if not chk.mapping(frames, what="frames", open_keys=True):
            continue
        for name, node in frames.items():
            if name in raws:
                first = raws[name]
                chk.report(str(path), frames.key_line(name), "CM113",
                           f"frame '{name}' is defined twice (first at {first.node.path}:{first.line})")
                continue
            if name in RESERVED:
                chk.report(str(path), frames.key_line(name), "CM118", f"'{name}' is reserved and cannot name a frame")
                continue
            if _hidden(name, path, frames.key_line(name), "frame", chk):
                continue
            if node.is_null:
                node = Node("mapping", {}, node.path, node.line)
            if not chk.mapping(node, what=f"frame '{name}'", open_keys=True):
                continue
            raws[name] = _Raw(name, node, frames.key_line(name))
    return raws, servers


def _check_is_a(raws: dict[str, _Raw], chk: Checker) -> None:
    """Resolve every frame's is_a references; report unknown parents and cycles."""
    for raw in raws.values():
        if "is_a" not in raw.node:
            continue
        n = raw.node["is_a"]
        parents = [n.value] if n.is_scalar and isinstance(n.value, str) else chk.str_list(n, f"frame '{raw.name}': is_a")
        for parent in parents or []:
            if parent not in raws:
                chk.error(n, "10", f"frame '{raw.name}': is_a names unknown frame '{parent}'")
            else:
                raw.is_a.append(parent)
    for raw in raws.values():
        if _cycles(raw.name, raws):
            chk.error(raw.node["is_a"], "11", f"frame '{raw.name}': is_a cycle ({' -> '.join(_cycles(raw.name, raws))})")


def _is_relation(name: str, raws: dict[str, _Raw]) -> bool:
    """Whether frame ``name`` is (below) the relation root."""
    seen, queue = set(), [name]
    while queue:
        n = queue.pop()
        if n == RELATION_ROOT:
            return True
        if n in seen or n not in raws:
            continue
        seen.add(n)
        queue.extend(raws[n].is_a)
    return False


def _build_relations(fs: FrameSystem, raws: dict[str, _Raw], chk: Checker) -> None:
    """The relation frames as :class:`Relation` objects, inverses made consistent."""
    inverse_of: dict[str, tuple[str, Node]] = {}
    for raw in raws.values():
        if raw.name == RELATION_ROOT or not _is_relation(raw.name, raws):
            continue
        rel = Relation(raw.name)
        node = raw.node
        if "type" in node:
            rel.type = chk.str(node["type"], f"relation '{raw.name}': type", choices=(TRANSITIVE, INTRANSITIVE)) or INTRANSITIVE
        if "inverse_relation" in node:
            rel.inverse = chk.str(node["inverse_relation"], f"relation '{raw.name}': inverse_relation")
        if "inherits" in node:
            text = chk.str(node["inherits"], f"relation '{raw.name}': inherits")
            if text is not None:
                inc = parse_inclusion(text)
                if inc is None:
                    chk.error(node["inherits"], "14",
                              f"relation '{raw.name}': inherits must read inclusion(slot, ...), got '{text}'")
                else:
                    rel.inherits = inc
        fs.relations[rel.name] = rel
        if rel.inverse:
            inverse_of[rel.name] = (rel.inverse, node["inverse_relation"])
    for name, (inv, node) in inverse_of.items():
        other = fs.relations.get(inv)
        if other is not None and other.inverse not in (None, name):
            chk.error(node, "15", f"relation '{name}' has inverse '{inv}', but '{inv}' has inverse '{other.inverse}'")
    for name, (inv, _node) in inverse_of.items():
        if inv not in fs.relations:
            fs.relations[inv] = Relation(inv, type=fs.relations[name].type, inverse=name)
        elif fs.relations[inv].inverse is None:
            fs.relations[inv].inverse = name


def _build_frames(fs: FrameSystem, raws: dict[str, _Raw], chk: Checker,
                  servers: set[str]) -> list[tuple[str, str, list[str], Node]]:
    """The frames and their slots; returns the relation links to set once every frame exists."""
    links: list[tuple[str, str, list[str], Node]] = []
    for raw in raws.values():
        node = raw.node
        doc = ""
        if "doc" in node:
            doc = chk.str(node["doc"], f"frame '{raw.name}': doc", nonempty=False) or ""
        frame = Frame(raw.name, is_a=list(raw.is_a), doc=doc, path=str(node.path), line=raw.line)
        relation_frame = _is_relation(raw.name, raws) or raw.name == RELATION_ROOT
        for key, value in node.items():
            if key in FRAME_KEYS or (relation_frame and key in RELATION_KEYS):
                if relation_frame and key in RELATION_KEYS:
                    frame.slots[key] = Slot(key, value=value.plain(), path=str(value.path), line=node.key_line(key))
                continue
            if _hidden(key, node.path, node.key_line(key), f"frame '{raw.name}': slot", chk):
                continue
            where = f"frame '{raw.name}', slot '{key}'"
            if key in fs.relations:
                targets = [value.value] if value.is_scalar and isinstance(value.value, str) else chk.str_list(value, where)
                if targets is None:
                    continue
                bad = [t for t in targets if t not in raws]
                for t in bad:
                    chk.error(value, "12", f"{where}: unknown frame '{t}'")
                if not bad:
                    links.append((raw.name, key, targets, value))
                continue
            slot = _slot(key, value, node.key_line(key), where, chk, servers)
            if slot is not None:
                frame.slots[key] = slot
        fs.frames[raw.name] = frame
    for name in fs.relations:
        fs.frames.setdefault(name, Frame(name, is_a=[RELATION_ROOT]))
    return links


def _hidden(name: str, path, line: int | None, what: str, chk: Checker) -> bool:
    """Report (CM119) and say whether ``name`` holds a control, bidirectional or
    invisible character: YAML's escapes can write one, and a name holding one
    could drive the terminal it is shown on or pass for another name."""
    if escape_name(name) == name:
        return False
    chk.report(str(path), line, "CM119", f"{what} name '{escape_name(name)}' holds a control or invisible character")
    return True


def _cycles(start: str, raws: dict[str, _Raw]) -> list[str] | None:
    path: list[str] = []

    def visit(n: str) -> list[str] | None:
        if n in path:
            return path[path.index(n):] + [n]
        path.append(n)
        for p in raws[n].is_a if n in raws else []:
            found = visit(p)
            if found and found[0] == start:
                return found
        path.pop()
        return None

    found = visit(start)
    return found if found and found[0] == start else None


def _demon(node: Node, where: str, chk: Checker, servers: set[str]) -> Demon | None:
    if not chk.mapping(node, required=("server", "service"), optional=("params", "result", "timeout"), what=where):
        return None
    target = _server_service(node, where, chk, servers)
    if target is None:
        return None
    params = _params(node, where, chk)
    result = chk.str(node["result"], f"{where}: result") if "result" in node else "value"
    timeout = chk.number(node["timeout"], f"{where}: timeout", low=0) if "timeout" in node else None
    return Demon(*target, params, result or "value", timeout)


def _method(node: Node, where: str, chk: Checker, servers: set[str]) -> Method | None:
    if not chk.mapping(node, required=("server", "service"), optional=("args", "params", "timeout"), what=where):
        return None
    target = _server_service(node, where, chk, servers)
    if target is None:
        return None
    args = tuple(chk.str_list(node["args"], f"{where}: args") or ()) if "args" in node else ()
    params = _params(node, where, chk)
    timeout = chk.number(node["timeout"], f"{where}: timeout", low=0) if "timeout" in node else None
    return Method(*target, args, params, timeout)


def _server_service(node: Node, where: str, chk: Checker, servers: set[str]) -> tuple[str, str] | None:
    """The ``(server, service)`` a demon or method asks, or None (the problem recorded in ``chk``)."""
    server = chk.str(node["server"], f"{where}: server") if "server" in node else None
    service = chk.str(node["service"], f"{where}: service") if "service" in node else None
    if server is None or service is None:
        return None
    if server not in servers:
        chk.error(node["server"], "17", f"{where}: server '{server}' is not declared under 'servers:'")
        return None
    return server, service


def _params(node: Node, where: str, chk: Checker) -> dict:
    """The fixed request parameters of a demon or method (``{}`` when absent or not a mapping)."""
    if "params" in node and chk.mapping(node["params"], what=f"{where}: params", open_keys=True):
        return node["params"].plain()
    return {}


def _slot(name: str, node: Node, line: int, where: str, chk: Checker, servers: set[str]) -> Slot | None:
    if not node.is_mapping:
        return Slot(name, value=node.plain(), path=str(node.path), line=line)
    keys = set(node.keys())
    facet_keys = keys & set(FACETS)
    if not facet_keys:
        return Slot(name, value=node.plain(), path=str(node.path), line=line)  # a mapping value
    if keys - set(FACETS):
        extra = sorted(keys - set(FACETS))
        chk.error(node, "16", f"{where}: mixes facets ({', '.join(sorted(facet_keys))}) with other keys "
                              f"({', '.join(extra)}); put a mapping value under 'value:'",
                  line=node.key_line(extra[0]))
        return None
    slot = Slot(name, path=str(node.path), line=line)
    if "value" in node:
        slot.value = node["value"].plain()
    if "default" in node:
        slot.default = node["default"].plain()
    if "doc" in node:
        slot.doc = chk.str(node["doc"], f"{where}: doc", nonempty=False) or ""
    if "if_read" in node:
        slot.if_read = _demon(node["if_read"], f"{where}: if_read", chk, servers)
    if "if_write" in node:
        slot.if_write = _demon(node["if_write"], f"{where}: if_write", chk, servers)
    if "method" in node:
        slot.method = _method(node["method"], f"{where}: method", chk, servers)
        if slot.device_backed and slot.method is not None:
            chk.error(node, "16", f"{where}: a slot is either a method or a demon-backed value, not both")
    if slot.value is MISSING and slot.default is MISSING and not slot.device_backed and slot.method is None:
        slot.value = None
    return slot
