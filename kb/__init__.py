"""Knowledge base: taxonomy, causal links, operators, cell model, domains, rules.

``kb`` imports only the standard library and PyYAML.
"""
from .errors import CellsupError, Diagnostic, InputError, KBError, UnsafeRuleError

__all__ = ["CellsupError", "Diagnostic", "InputError", "KBError", "UnsafeRuleError"]
