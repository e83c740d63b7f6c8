"""The OPC UA mapping: which OPC UA node backs each frame slot, method and server service.

A mapping lives in a cell model file, under a top-level ``opcua:`` key, one
section per named mapping (``kb/cell/blearn-opcua.yaml`` for the simulated
cell, ``kb/cell/generic-robot-opcua.yaml`` for a generic robot controller)::

    opcua:
      blearn-sim:
        namespace: urn:cellsup:blearn-sim     # bare node names are strings of this namespace
        frames:
          feeder_1:
            part_present: {read: feeder_1.part_present}       # an if-read demon: an OPC UA Read
            feed: {call: feeder_1.feed, object: feeder_1}     # a method: an OPC UA Call
          scara_ctrl_1:
            speed: {read: scara_ctrl_1.speed, write: scara_ctrl_1.speed}   # if-write: an OPC UA Write
        services:                                             # services the supervisor asks a server directly
          low_level_monitor:
            GET_BEHAVIOR: {call: low_level_monitor.GET_BEHAVIOR, object: low_level_monitor}
        deviation: low_level_monitor.deviation                # subscribed: the monitor's deviations
        diagnostics: cell.last_fault                          # read after a Bad status: what went wrong

A node is written ``ns=2;s=Robot.Pos`` / ``i=1234`` (standard OPC UA) or as a
bare name (a string node id in ``namespace``). A method entry may say
``inputs`` (the parameters sent as input arguments, in order; default: the
method's ``args``), ``options`` (send the other parameters as one JSON text
input; default true) and ``answer`` (``json``: the first output is the JSON
text of the answer; ``value``: it is the answer's value). A variable entry may
say ``encoding: json`` (a text variable holding JSON).

>>> m = builtin_mapping("blearn-sim")
>>> m.slots[("feeder_1", "part_present")].read
'feeder_1.part_present'
>>> m.node_string("feeder_1.part_present")
'nsu=urn:cellsup:blearn-sim;s=feeder_1.part_present'
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable

from kb.yamlio import Checker, Node, load_yaml

from ..errors import FrameLookupError
from ..model import model_files
from .errors import OpcuaInputError

__all__ = ["Mapping", "SlotNode", "CallNode", "load_mappings", "builtin_mapping", "generate_mapping",
           "device_frames", "DEFAULT_MAPPING", "SIM_NAMESPACE"]

DEFAULT_MAPPING = "blearn-sim"
SIM_NAMESPACE = "urn:cellsup:blearn-sim"
ANSWERS = ("json", "value")
ENCODINGS = ("plain", "json")


@dataclass(frozen=True)
class CallNode:
    """An OPC UA method: its node, its object, how parameters and the answer travel."""

    call: str
    object: str
    inputs: tuple[str, ...] | None = None   # None: the frame method's own args
    options: bool = True
    answer: str = "json"


@dataclass(frozen=True)
class SlotNode:
    """What backs one slot of one frame: a variable to read and/or write, or a method."""

    read: str | None = None
    write: str | None = None
    encoding: str = "plain"
    method: CallNode | None = None


@dataclass
class Mapping:
    """One named mapping (see the module doc)."""

    name: str
    namespace: str | None = None
    doc: str = ""
    slots: dict[tuple[str, str], SlotNode] = field(default_factory=dict)
    services: dict[tuple[str, str], CallNode] = field(default_factory=dict)
    deviation: str | None = None
    diagnostics: str | None = None
    path: str = "<generated>"

    def node_string(self, node: str) -> str:
        """The full node id text of ``node`` (a bare name is a string id in ``namespace``)."""
        if node.startswith(("ns=", "nsu=", "i=", "s=", "g=", "b=")):
            return node
        if self.namespace is None:
            raise OpcuaInputError(f"mapping {self.name!r}: node {node!r} is a bare name, but the mapping "
                                  f"gives no namespace", path=self.path, code="UA110")
        return f"nsu={self.namespace};s={node}"

    def servers(self) -> list[str]:
        return sorted({s for s, _ in self.services})

    def nodes(self) -> list[tuple[str, str]]:
        """Every node the mapping names, with what names it (``frame.slot`` / ``server.SERVICE``)."""
        out = []
        for (frame, slot), s in self.slots.items():
            for n in (s.read, s.write):
                if n:
                    out.append((f"{frame}.{slot}", n))
            if s.method:
                out += [(f"{frame}.{slot}", s.method.object), (f"{frame}.{slot}", s.method.call)]
        for (server, service), c in self.services.items():
            out += [(f"{server}.{service}", c.object), (f"{server}.{service}", c.call)]
        for what, n in (("deviation", self.deviation), ("diagnostics", self.diagnostics)):
            if n:
                out.append((what, n))
        return out

    def to_plain(self) -> dict[str, Any]:
        """The mapping as the YAML section it is read from."""
        frames: dict[str, dict] = {}
        for (frame, slot), s in self.slots.items():
            entry: dict[str, Any] = {}
            if s.method is not None:
                entry = _call_plain(s.method)
            else:
                if s.read:
                    entry["read"] = s.read
                if s.write:
                    entry["write"] = s.write
                if s.encoding != "plain":
                    entry["encoding"] = s.encoding
            frames.setdefault(frame, {})[slot] = entry
        services: dict[str, dict] = {}
        for (server, service), c in self.services.items():
            services.setdefault(server, {})[service] = _call_plain(c)
        out: dict[str, Any] = {}
        if self.doc:
            out["doc"] = self.doc
        if self.namespace:
            out["namespace"] = self.namespace
        out["frames"] = frames
        out["services"] = services
        if self.deviation:
            out["deviation"] = self.deviation
        if self.diagnostics:
            out["diagnostics"] = self.diagnostics
        return out


def _call_plain(c: CallNode) -> dict[str, Any]:
    entry: dict[str, Any] = {"call": c.call, "object": c.object}
    if c.inputs is not None:
        entry["inputs"] = list(c.inputs)
    if not c.options:
        entry["options"] = False
    if c.answer != "json":
        entry["answer"] = c.answer
    return entry


def _call(node: Node, where: str, chk: Checker) -> CallNode | None:
    if not chk.mapping(node, required=("call", "object"), optional=("inputs", "options", "answer", "doc"),
                       what=where):
        return None
    call = chk.str(node["call"], f"{where}: call") if "call" in node else None
    obj = chk.str(node["object"], f"{where}: object") if "object" in node else None
    inputs = tuple(chk.str_list(node["inputs"], f"{where}: inputs") or ()) if "inputs" in node else None
    options = chk.boolean(node["options"], f"{where}: options") if "options" in node else True
    answer = chk.str(node["answer"], f"{where}: answer", choices=ANSWERS) if "answer" in node else "json"
    if call is None or obj is None or options is None or answer is None:
        return None
    return CallNode(call, obj, inputs, options, answer)


def load_mappings(paths: Iterable[str | os.PathLike] | None = None) -> dict[str, Mapping]:
    """Every ``opcua:`` section of the cell model files (default: the built-in ``kb/cell/``)."""
    chk = Checker("UA1")
    out: dict[str, Mapping] = {}
    for path in model_files(paths):
        doc = load_yaml(path, code_prefix="UA1", error=OpcuaInputError)
        if not doc.is_mapping or "opcua" not in doc:
            continue
        sections = doc["opcua"]
        if not chk.mapping(sections, what="opcua", open_keys=True):
            continue
        for name, sec in sections.items():
            where = f"opcua mapping '{name}'"
            if name in out:
                chk.report(str(path), sections.key_line(name), "UA110", f"{where} is defined twice "
                           f"(first in {out[name].path})")
                continue
            if not chk.mapping(sec, optional=("doc", "namespace", "frames", "services", "deviation",
                                              "diagnostics"), what=where):
                continue
            m = Mapping(name, path=str(path))
            for key in ("doc", "namespace", "deviation", "diagnostics"):
                if key in sec:
                    setattr(m, key, chk.str(sec[key], f"{where}: {key}"))
            if "frames" in sec and chk.mapping(sec["frames"], what=f"{where}: frames", open_keys=True):
                for frame, slots in sec["frames"].items():
                    if not chk.mapping(slots, what=f"{where}: frame '{frame}'", open_keys=True):
                        continue
                    for slot, entry in slots.items():
                        w = f"{where}: {frame}.{slot}"
                        if entry.is_mapping and "call" in entry:
                            c = _call(entry, w, chk)
                            if c is not None:
                                m.slots[(frame, slot)] = SlotNode(method=c)
                            continue
                        if not chk.mapping(entry, optional=("read", "write", "encoding", "doc"), what=w):
                            continue
                        read = chk.str(entry["read"], f"{w}: read") if "read" in entry else None
                        write = chk.str(entry["write"], f"{w}: write") if "write" in entry else None
                        enc = chk.str(entry["encoding"], f"{w}: encoding", choices=ENCODINGS) \
                            if "encoding" in entry else "plain"
                        if read is None and write is None:
                            chk.error(entry, "10", f"{w}: give read:, write: or call:")
                            continue
                        m.slots[(frame, slot)] = SlotNode(read, write, enc or "plain")
            if "services" in sec and chk.mapping(sec["services"], what=f"{where}: services", open_keys=True):
                for server, services in sec["services"].items():
                    if not chk.mapping(services, what=f"{where}: server '{server}'", open_keys=True):
                        continue
                    for service, entry in services.items():
                        c = _call(entry, f"{where}: {server}.{service}", chk)
                        if c is not None:
                            m.services[(server, service)] = c
            out[name] = m
    chk.raise_if_any(OpcuaInputError)
    return out


def builtin_mapping(name: str = DEFAULT_MAPPING, paths: Iterable[str | os.PathLike] | None = None) -> Mapping:
    """The mapping ``name`` of the cell model files (UA112 when there is none)."""
    mappings = load_mappings(paths)
    if name not in mappings:
        raise OpcuaInputError(f"no OPC UA mapping {name!r} in the cell model (known: "
                              f"{', '.join(sorted(mappings)) or 'none'})", path="--mapping", code="UA112")
    return mappings[name]


def mapping_from_arg(value: str) -> Mapping:
    """``--mapping``: a mapping's name in the cell model, or a file holding one ``opcua:`` section."""
    if value.endswith((".yaml", ".yml")) or os.sep in value:
        if not Path(value).is_file():
            raise OpcuaInputError(f"no mapping file {value}", path="--mapping", code="UA112")
        mappings = load_mappings([value])
        if len(mappings) != 1:
            raise OpcuaInputError(f"{value} holds {len(mappings)} OPC UA mappings; give one by name "
                                  f"({', '.join(mappings) or 'none'})", path=value, code="UA112")
        return next(iter(mappings.values()))
    return builtin_mapping(value)


def check_against_model(mapping: Mapping, frames: Any) -> None:
    """UA111 for each mapped frame or slot the cell model does not have."""
    problems = []
    for frame, slot in mapping.slots:
        try:
            frames.resolve(frame, slot)
        except FrameLookupError as exc:
            problems.append(f"{frame}.{slot}: {exc}")
    if problems:
        raise OpcuaInputError(f"mapping {mapping.name!r} names what the cell model lacks: " + "; ".join(problems),
                              path=mapping.path, code="UA111")


# -- the simulated cell's mapping, generated from the cell model ----------------------------

def device_frames(frames: Any) -> dict[str, dict[str, Any]]:
    """The cell's devices: frames no other frame is-a (instances), with the slots they
    hold themselves or by is-a that a demon or a method backs: ``{frame: {slot: Slot}}``.
    Slots reached through a relation belong to the related frame's device."""
    parents = {p for f in frames.frames.values() for p in f.is_a}
    out: dict[str, dict[str, Any]] = {}
    for name in sorted(frames.frames):
        if name in parents or name in frames.relations:
            continue
        slots = {}
        for slot, res in frames.slot_names(name).items():
            if res.via or slot in frames.relations:
                continue
            if res.slot.device_backed or res.slot.method is not None:
                slots[slot] = res.slot
        if slots:
            out[name] = slots
    return out


def generate_mapping(frames: Any, services: dict[str, list[str]], *, name: str = DEFAULT_MAPPING,
                     namespace: str = SIM_NAMESPACE) -> Mapping:
    """The mapping of a server whose address space follows the cell model: an object per
    device, a variable per demon-backed slot, a method per method slot, and an object per
    controller server with a method per service (``services``: server -> service names)."""
    m = Mapping(name, namespace=namespace, doc="the simulated B-LEARN cell served by `cellsup cell serve` "
                                                 "(generated from the cell model)")
    for frame, slots in device_frames(frames).items():
        for slot, s in slots.items():
            node = f"{frame}.{slot}"
            if s.method is not None:
                m.slots[(frame, slot)] = SlotNode(method=CallNode(node, frame))
            else:
                m.slots[(frame, slot)] = SlotNode(read=node if s.if_read is not None else None,
                                                  write=node if s.if_write is not None else None)
    for server in sorted(services):
        for service in services[server]:
            m.services[(server, service)] = CallNode(f"{server}.{service}", server)
    m.deviation = "low_level_monitor.deviation"
    m.diagnostics = "cell.last_fault"
    return m
