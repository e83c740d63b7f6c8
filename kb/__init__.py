"""Knowledge base: taxonomy, causal links, operators, cell model, domains, rules.

``kb`` imports only the standard library and PyYAML.

>>> kb = load_kb()
>>> kb.taxonomy["front-collision"].family
'execution-failure'
>>> check_paths([])
[]
"""
from .errors import CellsupError, Diagnostic, InputError, KBError, UnsafeRuleError
from .model import (
    FAMILIES, PLAN_LEVELS, CausalLink, DomainSpec, Evidence, FeatureSpec, KnowledgeBase,
    Operator, RecoveryStrategy, Taxonomy, TaxonomyNode,
)
from .domains import load_domain
from .loader import builtin_root, load_kb
from .check import CheckReport, check_paths, check_report
from .clp import SAFE_FUNCTIONS, check_clp

__all__ = [
    "CellsupError", "Diagnostic", "InputError", "KBError", "UnsafeRuleError",
    "FAMILIES", "PLAN_LEVELS", "CausalLink", "DomainSpec", "Evidence", "FeatureSpec", "KnowledgeBase",
    "Operator", "RecoveryStrategy", "Taxonomy", "TaxonomyNode",
    "load_domain", "builtin_root", "load_kb", "check_paths", "check_report", "CheckReport",
    "SAFE_FUNCTIONS", "check_clp",
]
