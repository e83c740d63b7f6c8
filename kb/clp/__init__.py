"""CLIPS text before it reaches CLIPS: reader, grammar, policy, definitions, safety check.

- :mod:`kb.clp.reader`: the one CLIPS tokenizer and s-expression reader;
- :mod:`kb.clp.grammar`: the shape of every construct (``KB405``, ``KB406``);
- :mod:`kb.clp.policy`: which functions are allowed, refused or terminal-only;
- :mod:`kb.clp.definitions`: the functions and templates a text defines;
- :mod:`kb.clp.expressions` and :mod:`kb.clp.safety`: the checking walk;
- :mod:`kb.clp.recursion`: recursions that never end (``KB407``);
- :mod:`kb.clp.reset_reach`: what a reset may reach (``KB404``);
- :mod:`kb.clp.conditions`: rule conditions and the engine's functions at a reset;
- :mod:`kb.clp.texts`: a text read once, and what the checks derive from it;
- :mod:`kb.clp.sets`: the check of the files that load together.

>>> [d.code for d in check_clp('(defrule r => (system "ls"))', "r.clp")]
['KB401']
"""
from .definitions import ClpDefinitions, builtin_definitions, scan_definitions
from .policy import CLIPS_FUNCTIONS, REFUSED_FUNCTIONS, SAFE_FUNCTIONS, function_table
from .reader import (
    NUMBER, Atom, ClpSyntaxError, SList, open_parens, read_forms, split_forms, tokenize, top_level_forms,
)
from .recursion import call_graph, recursion_diagnostics
from .reset_reach import reset_call_diagnostics
from .safety import assert_safe, check_clp, check_read
from .sets import MAX_SET_TOKENS, check_set
from .texts import ReadText

__all__ = [
    "ClpDefinitions", "builtin_definitions", "scan_definitions",
    "CLIPS_FUNCTIONS", "REFUSED_FUNCTIONS", "SAFE_FUNCTIONS", "function_table",
    "NUMBER", "Atom", "ClpSyntaxError", "SList", "open_parens", "read_forms", "split_forms", "tokenize",
    "top_level_forms",
    "call_graph", "recursion_diagnostics", "reset_call_diagnostics",
    "assert_safe", "check_clp", "check_read", "check_set", "MAX_SET_TOKENS", "ReadText",
]
