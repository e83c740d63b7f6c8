"""``sensors.yaml``: the discrete sensors of the cell and the values each reads."""
from __future__ import annotations

from pathlib import Path

from ..yamlio import BAD_VALUE, Checker
from .yamlfile import load_node

__all__ = ["read_sensors"]


def read_sensors(path: Path | None, chk: Checker) -> dict[str, list[str]]:
    """``sensors.yaml``: sensor name → allowed values."""
    if path is None:
        return {}
    doc = load_node(path, chk)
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
