"""Readers of a KB folder's YAML files, one module per file kind.

Each reader takes a path and a :class:`kb.yamlio.Checker`, records every
problem it finds in the checker and returns what it could build, so that one
bad entry does not hide the others. :func:`kb.loader.load_kb` calls them in
order (sensors, domains, taxonomy, causal links, operators).
"""
from .causal import read_causal, read_evidence
from .operators import parse_literal, read_operators
from .sensors import read_sensors
from .taxonomy import read_taxonomy
from .yamlfile import load_node

__all__ = ["load_node", "read_sensors", "read_taxonomy", "read_causal", "read_evidence", "read_operators",
           "parse_literal"]
