"""User-defined relations of the frame system (paper Figs. 6-10).

A relation is itself a frame (``is_a: relation``) with three slots:

- ``type``: ``transitive`` (``located_in``: a part in a feeder in a cell is in
  the cell) or ``intransitive`` (``plays``, ``controlled_by``);
- ``inverse_relation``: the relation kept up to date on the other side
  (setting ``controlled_by`` of a robot sets ``controls`` of its controller);
- ``inherits: inclusion(slot, ...)``: the slots a frame inherits from the
  frames it is related to. A name in the inclusion is either a slot of the
  related frame whose value *lists* slot names (the paper's ``main_attributes``
  of a role, ``component_attributes``), or a slot to inherit as it is
  (``move_wc`` of a controller).

>>> parse_inclusion("inclusion(main_attributes)")
('main_attributes',)
>>> parse_inclusion("inclusion(move_wc, move_jc, hardhome)")
('move_wc', 'move_jc', 'hardhome')
>>> parse_inclusion("move_wc") is None
True
"""
from __future__ import annotations

import re
from dataclasses import dataclass

__all__ = ["Relation", "parse_inclusion", "RELATION_ROOT", "TRANSITIVE", "INTRANSITIVE"]

RELATION_ROOT = "relation"
TRANSITIVE, INTRANSITIVE = "transitive", "intransitive"

_INCLUSION = re.compile(r"^\s*inclusion\s*\(\s*([A-Za-z_][\w\-]*(?:\s*,\s*[A-Za-z_][\w\-]*)*)?\s*\)\s*$")


def parse_inclusion(text: str) -> tuple[str, ...] | None:
    """The slot names of ``inclusion(a, b, ...)``, or ``None`` if malformed."""
    m = _INCLUSION.match(text)
    if not m:
        return None
    inner = m.group(1)
    return tuple(s.strip() for s in inner.split(",")) if inner else ()


@dataclass
class Relation:
    """A declared relation: name, type, inverse and inherited slots."""

    name: str
    type: str = INTRANSITIVE
    inverse: str | None = None
    inherits: tuple[str, ...] = ()

    @property
    def transitive(self) -> bool:
        return self.type == TRANSITIVE
