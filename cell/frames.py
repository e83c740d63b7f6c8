"""The frame system: frames, slots with facets, is-a and relation inheritance.

This is the paper's abstract machine (§III-B, Figs. 6-11): the supervisor sees
the cell only as frames. A slot has facets: ``value``, ``default``, an
``if_read`` demon, an ``if_write`` demon, or a ``method``. A slot a frame does
not hold itself is looked up

1. up its ``is_a`` chain (nearest first), then
2. through the relations it takes part in that declare ``inherits``
   (``plays`` → the role's ``main_attributes``, ``supported_by`` → the
   component's ``component_attributes``, ``controlled_by`` → the controller's
   operations), recursively, so an agent reaches the robot's position and the
   robot reaches the controller's ``move_wc``.

Reading a slot with an ``if_read`` demon asks the device every time; writing a
slot with an ``if_write`` demon commands it. Values owned by a controller are
never stored in the frame.

>>> fs = FrameSystem()
>>> fs.add_relation(Relation("plays", inverse="played_by", inherits=("main_attributes",)))
>>> fs.add_frame(Frame("role", slots={"main_attributes": Slot("main_attributes", value=["current_tool"]),
...                                   "current_tool": Slot("current_tool", value="gripper-1")}))
>>> fs.add_frame(Frame("agent"))
>>> fs.set("agent", "plays", "role")
>>> fs.get("agent", "current_tool"), fs.get("role", "played_by")
('gripper-1', ['agent'])
"""
from __future__ import annotations

import logging
from dataclasses import dataclass, field, replace
from typing import Any, Iterable

from .demons import Demon, Method, Server
from .errors import ConnectionLost, FrameLookupError, SlotError
from .relations import RELATION_ROOT, Relation

__all__ = ["MISSING", "Slot", "Frame", "Resolution", "FrameSystem"]

log = logging.getLogger(__name__)


class _Missing:
    def __repr__(self) -> str:
        return "MISSING"

    def __bool__(self) -> bool:
        return False


MISSING: Any = _Missing()


@dataclass
class Slot:
    """One slot and its facets; a facet not given is ``MISSING``/``None``."""

    name: str
    value: Any = MISSING
    default: Any = MISSING
    if_read: Demon | None = None
    if_write: Demon | None = None
    method: Method | None = None
    doc: str = ""
    path: str | None = None
    line: int | None = None

    @property
    def device_backed(self) -> bool:
        return self.if_read is not None or self.if_write is not None

    def facets(self) -> dict[str, Any]:
        """The facets that are set, as plain data (for ``cellsup cell show``)."""
        out: dict[str, Any] = {}
        if self.value is not MISSING:
            out["value"] = self.value
        if self.default is not MISSING:
            out["default"] = self.default
        for name in ("if_read", "if_write"):
            d = getattr(self, name)
            if d is not None:
                out[name] = f"{d.server}.{d.service}" + (f" {dict(d.params)}" if d.params else "")
        if self.method is not None:
            m = self.method
            out["method"] = f"{m.server}.{m.service}({', '.join(m.args)})"
        return out


@dataclass
class Frame:
    """A named frame: its ``is_a`` parents and the slots it holds itself."""

    name: str
    is_a: list[str] = field(default_factory=list)
    slots: dict[str, Slot] = field(default_factory=dict)
    doc: str = ""
    path: str | None = None
    line: int | None = None


@dataclass(frozen=True)
class Resolution:
    """Where a slot of a frame was found.

    ``owner`` holds the slot's definition; ``context`` is the frame on whose
    behalf demons fire and values are stored (the frame asked, or the frame a
    relation led to); ``via`` the relation hops taken, e.g.
    ``(("supported_by", "scara_1"),)``.
    """

    slot: Slot
    owner: str
    context: str
    via: tuple[tuple[str, str], ...] = ()

    @property
    def inherited(self) -> bool:
        return bool(self.via) or self.owner != self.context


class FrameSystem:
    """Frames, relations and the servers their demons and methods talk to.

    ``request_timeout`` (seconds) is given to every request a demon or method
    sends unless the demon names its own: a controller that does not answer
    raises :class:`~cell.errors.ControllerTimeout` instead of hanging.
    """

    def __init__(self, *, request_timeout: float = 2.0) -> None:
        self.frames: dict[str, Frame] = {}
        self.relations: dict[str, Relation] = {}
        self.servers: dict[str, Server] = {}
        self.declared_servers: set[str] = set()
        self.request_timeout = request_timeout
        # where a slot is found depends only on the structure (is_a, relations,
        # plain slot values), never on device values: lookups are cached until
        # the structure changes (changed() is called by every structural write)
        self._version = 0
        self._lookups: dict[tuple[str, str], tuple[int, Resolution | None]] = {}

    def changed(self) -> None:
        """Forget cached lookups; call it after editing ``frames``/``relations`` directly."""
        self._version += 1

    # -- building ---------------------------------------------------------------
    def add_frame(self, frame: Frame) -> None:
        self.frames[frame.name] = frame
        self.changed()

    def add_relation(self, relation: Relation) -> None:
        """Declare ``relation`` (and its inverse, if it has one and is not declared)."""
        self.changed()
        self.relations[relation.name] = relation
        if relation.name not in self.frames:
            self.add_frame(Frame(relation.name, is_a=[RELATION_ROOT]))
        if relation.inverse and relation.inverse not in self.relations:
            inverse = Relation(relation.inverse, type=relation.type, inverse=relation.name)
            self.relations[inverse.name] = inverse
            if inverse.name not in self.frames:
                self.add_frame(Frame(inverse.name, is_a=[RELATION_ROOT]))

    def bind(self, server_name: str, server: Server) -> None:
        """Connect the demons and methods that name ``server_name`` to ``server``."""
        self.servers[server_name] = server

    def server(self, name: str) -> Server:
        try:
            return self.servers[name]
        except KeyError:
            raise ConnectionLost(f"server '{name}' is not bound (FrameSystem.bind)", server=name) from None

    # -- structure ----------------------------------------------------------------
    def frame(self, name: str) -> Frame:
        try:
            return self.frames[name]
        except KeyError:
            raise FrameLookupError(f"no frame '{name}'") from None

    def ancestors(self, name: str) -> list[str]:
        """The ``is_a`` ancestors of ``name``, nearest first (breadth first)."""
        out: list[str] = []
        queue = list(self.frame(name).is_a)
        while queue:
            parent = queue.pop(0)
            if parent in out or parent == name or parent not in self.frames:
                continue
            out.append(parent)
            queue.extend(self.frames[parent].is_a)
        return out

    def is_a(self, name: str, other: str) -> bool:
        return name == other or other in self.ancestors(name)

    def targets(self, name: str, relation: str) -> list[str]:
        """Direct targets of ``relation`` from ``name`` (its own or by is-a)."""
        for holder in [name, *self.ancestors(name)]:
            slot = self.frames[holder].slots.get(relation)
            if slot is not None and slot.value is not MISSING:
                return list(_as_list(slot.value))
        return []

    def related(self, name: str, relation: str) -> list[str]:
        """Targets of ``relation`` from ``name``; the closure for a transitive relation.

        >>> fs = FrameSystem()
        >>> fs.add_relation(Relation("located_in", type="transitive", inverse="contains"))
        >>> for f in ("part", "feeder", "cell"): fs.add_frame(Frame(f))
        >>> fs.set("part", "located_in", "feeder"); fs.set("feeder", "located_in", "cell")
        >>> fs.related("part", "located_in"), fs.related("cell", "contains")
        (['feeder', 'cell'], ['feeder', 'part'])
        """
        self.frame(name)
        if relation not in self.relations:
            raise FrameLookupError(f"no relation '{relation}'")
        direct = self.targets(name, relation)
        if not self.relations[relation].transitive:
            return direct
        out: list[str] = []
        queue = list(direct)
        while queue:
            t = queue.pop(0)
            if t in out or t == name:
                continue
            out.append(t)
            queue.extend(self.targets(t, relation))
        return out

    # -- lookup -------------------------------------------------------------------
    def _static(self, name: str, slot: str) -> Any:
        """Value or default of ``slot`` by is-a only, without firing demons."""
        for holder in [name, *self.ancestors(name)]:
            s = self.frames[holder].slots.get(slot)
            if s is not None:
                if s.value is not MISSING:
                    return s.value
                if s.default is not MISSING:
                    return s.default
        return MISSING

    def included(self, name: str, relation: str, source: str | None = None,
                 _seen: frozenset = frozenset()) -> list[str]:
        """The slot names ``name`` passes on through ``relation`` (its ``inclusion``).

        An inclusion entry that is a slot holding a list of names (the paper's
        ``main_attributes``) is looked up in ``name``, then in ``source`` (the
        frame asking) and the frames ``source`` is directly related to: Fig. 9
        keeps ``component_attributes`` in the role, not in the component. A
        listed name that is itself an inheriting relation of ``name`` passes on
        what that relation brings (``controlled_by`` in ``component_attributes``
        gives the agent the controller's operations).
        """
        out = self._included(name, relation, source)
        if (name, relation) in _seen:
            return out
        seen = _seen | {(name, relation)}
        for entry in list(out):
            rel = self.relations.get(entry)
            if rel is None or not rel.inherits or entry == relation:
                continue
            for t in self.targets(name, entry):
                if t in self.frames:
                    out.extend(x for x in self.included(t, entry, name, seen) if x not in out)
        return out

    def _included(self, name: str, relation: str, source: str | None) -> list[str]:
        out: list[str] = []
        for entry in self.relations[relation].inherits:
            listed = self._static(name, entry)
            if listed is MISSING and source is not None:
                listed = self._static(source, entry)
                if listed is MISSING:
                    for rel in self.relations:
                        for t in self.targets(source, rel):
                            if t in self.frames and t != name:
                                listed = self._static(t, entry)
                                if listed is not MISSING:
                                    break
                        if listed is not MISSING:
                            break
            if isinstance(listed, (list, tuple)) and all(isinstance(x, str) for x in listed):
                out.extend(x for x in listed if x not in out)
            elif entry not in out:
                out.append(entry)
        return out

    def resolve(self, name: str, slot: str) -> Resolution:
        """Find ``slot`` of frame ``name`` (see the module doc for the order).

        Raises :class:`~cell.errors.FrameLookupError` if neither the frame's is-a
        chain nor its inheriting relations provide it.
        """
        res = self._lookup(name, slot)
        if res is None:
            self.frame(name)
            raise FrameLookupError(f"frame '{name}' has no slot '{slot}'")
        return res

    def _lookup(self, name: str, slot: str) -> Resolution | None:
        """:meth:`_resolve` through the cache (``None`` when nothing provides ``slot``)."""
        key = (name, slot)
        hit = self._lookups.get(key)
        if hit is not None and hit[0] == self._version:
            return hit[1]
        res = self._resolve(name, slot, set())
        self._lookups[key] = (self._version, res)
        return res

    def _resolve(self, name: str, slot: str, visited: set[str]) -> Resolution | None:
        self.frame(name)
        if name in visited:
            return None
        visited.add(name)
        chain = [name, *self.ancestors(name)]
        for holder in chain:
            s = self.frames[holder].slots.get(slot)
            if s is not None:
                return Resolution(s, holder, name)
        for rel_name, rel in self.relations.items():
            if not rel.inherits:
                continue
            for target in self.targets(name, rel_name):
                if target not in self.frames or slot not in self.included(target, rel_name, name):
                    continue
                res = self._resolve(target, slot, visited)
                if res is not None:
                    return replace(res, via=((rel_name, target), *res.via))
        return None

    def slot_names(self, name: str) -> dict[str, Resolution]:
        """Every slot frame ``name`` can answer, own, by is-a and by relations."""
        names: list[str] = []
        for holder in [name, *self.ancestors(name)]:
            names.extend(s for s in self.frames[holder].slots if s not in names)
        for rel_name, rel in self.relations.items():
            if rel.inherits:
                for target in self.targets(name, rel_name):
                    if target in self.frames:
                        names.extend(s for s in self.included(target, rel_name, name) if s not in names)
        out: dict[str, Resolution] = {}
        for s in names:
            res = self._resolve(name, s, set())
            if res is not None:
                out[s] = res
        return out

    # -- access -------------------------------------------------------------------
    def get(self, name: str, slot: str) -> Any:
        """The value of ``slot``: asks the device if the slot has an ``if_read`` demon.

        A relation slot gives the list of its targets; a method slot gives a
        callable; a slot with no value and no default gives ``None``.
        """
        if slot in self.relations:
            self.frame(name)
            return self.targets(name, slot)
        res = self.resolve(name, slot)
        s = res.slot
        if s.method is not None:
            return lambda *args, **kwargs: self.call(name, slot, *args, **kwargs)
        if s.if_read is not None:
            log.debug("if_read %s.%s -> %s.%s", res.context, slot, s.if_read.server, s.if_read.service)
            return s.if_read.read(self.server(s.if_read.server), res.context, timeout=self.request_timeout)
        if s.if_write is not None:
            raise SlotError(f"slot '{slot}' of '{res.context}' is write-only (it has an if_write demon and no if_read)")
        if s.value is not MISSING:
            return s.value
        return None if s.default is MISSING else s.default

    def set(self, name: str, slot: str, value: Any) -> Any:
        """Write ``slot``: commands the device if it has an ``if_write`` demon.

        Writing a relation keeps its inverse up to date. Returns the demon's
        answer (a dict) or ``None``.
        """
        frame = self.frame(name)
        if slot in self.relations:
            self._relate(frame, slot, list(_as_list(value)))
            self.changed()
            return None
        res = self._lookup(name, slot)
        if res is None:
            frame.slots[slot] = Slot(slot, value=value)
            self.changed()
            return None
        s = res.slot
        if s.method is not None:
            raise SlotError(f"slot '{slot}' of '{res.context}' is a method; call it")
        if s.if_write is not None:
            log.debug("if_write %s.%s=%r -> %s.%s", res.context, slot, value, s.if_write.server, s.if_write.service)
            return s.if_write.write(self.server(s.if_write.server), res.context, value, timeout=self.request_timeout)
        if s.if_read is not None:
            raise SlotError(f"slot '{slot}' of '{res.context}' is read from the device and has no if_write demon")
        holder = self.frames[res.context]
        own = holder.slots.get(slot)
        holder.slots[slot] = replace(own, value=value) if own is not None else Slot(slot, value=value, doc=s.doc)
        self.changed()
        return None

    def call(self, name: str, method: str, *args: Any, **kwargs: Any) -> dict:
        """Call a method slot (``move_wc`` ...): one request to its server."""
        res = self.resolve(name, method)
        m = res.slot.method
        if m is None:
            raise SlotError(f"slot '{method}' of '{name}' is not a method")
        log.debug("method %s.%s%r -> %s.%s", res.context, method, args, m.server, m.service)
        return m.call(self.server(m.server), res.context, args, kwargs, timeout=self.request_timeout)

    def _relate(self, frame: Frame, relation: str, targets: list[str]) -> None:
        for t in targets:
            self.frame(t)
        rel = self.relations[relation]
        old = self.targets(frame.name, relation) if relation in frame.slots else []
        frame.slots[relation] = Slot(relation, value=targets)
        if rel.inverse:
            for t in old:
                if t not in targets:
                    inv = self.frames[t].slots.get(rel.inverse)
                    if inv is not None and inv.value is not MISSING:
                        inv.value = [x for x in _as_list(inv.value) if x != frame.name]
            for t in targets:
                inv = self.frames[t].slots.get(rel.inverse)
                current = list(_as_list(inv.value)) if inv is not None and inv.value is not MISSING else []
                if frame.name not in current:
                    current.append(frame.name)
                self.frames[t].slots[rel.inverse] = Slot(rel.inverse, value=current)

    # -- reporting ----------------------------------------------------------------
    def describe(self, names: Iterable[str] | None = None) -> dict[str, Any]:
        """Frames, slots with facets, relations and inherited slots, as plain data."""
        frames = {}
        for name in (names if names is not None else self.frames):
            f = self.frame(name)
            slots = {}
            for slot, res in self.slot_names(name).items():
                if slot in self.relations:
                    continue
                entry: dict[str, Any] = {"facets": res.slot.facets(), "inherited": res.inherited}
                if res.inherited:
                    entry["from"] = res.owner
                if res.via:
                    entry["via"] = [f"{r}:{t}" for r, t in res.via]
                slots[slot] = entry
            relations = {r: self.targets(name, r) for r in self.relations if self.targets(name, r)}
            frames[name] = {"is_a": list(f.is_a), "doc": f.doc, "slots": slots, "relations": relations}
        relations = {r.name: {"type": r.type, "inverse_relation": r.inverse, "inherits": list(r.inherits)}
                     for r in self.relations.values()}
        return {"frames": frames, "relations": relations}


def _as_list(value: Any) -> list:
    if value is None or value is MISSING:
        return []
    if isinstance(value, (list, tuple)):
        return list(value)
    return [value]
