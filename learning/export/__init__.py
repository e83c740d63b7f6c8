"""Rule export: learned models as readable, hot-loadable ``.clp`` files of ``defrule``s.

- :mod:`learning.export.rules` — :func:`export_rules`: one rule per leaf of a CONDIS tree or SKIL hierarchy
- :mod:`learning.export.voting` — :func:`export_ensemble`: a rule ensemble as rules that vote, and the tally
- :mod:`learning.export.clips` — what both share (symbols, numbers, intervals, a leaf's patterns)
"""
from learning.export.clips import rule_name
from learning.export.rules import export_rules
from learning.export.voting import TALLY_SALIENCE, export_ensemble

__all__ = ["TALLY_SALIENCE", "export_ensemble", "export_rules", "rule_name"]
