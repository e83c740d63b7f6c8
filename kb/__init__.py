"""Knowledge base: taxonomy, causal links, operators, cell model, domains, rules.

``kb`` imports only the standard library and PyYAML.
"""
from .errors import CellsupError, Diagnostic, InputError, KBError, UnsafeRuleError
from .model import (
    FAMILIES, PLAN_LEVELS, CausalLink, DomainSpec, Evidence, FeatureSpec, KnowledgeBase,
    Operator, RecoveryStrategy, Taxonomy, TaxonomyNode,
)
from .domains import load_domain

__all__ = [
    "CellsupError", "Diagnostic", "InputError", "KBError", "UnsafeRuleError",
    "FAMILIES", "PLAN_LEVELS", "CausalLink", "DomainSpec", "Evidence", "FeatureSpec", "KnowledgeBase",
    "Operator", "RecoveryStrategy", "Taxonomy", "TaxonomyNode",
    "load_domain",
]
