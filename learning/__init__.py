"""Learning: features, signals to symbols, CONDIS, SKIL, evaluation, rule export, example store (paper §IV).

Modules, one concept each:

- :mod:`learning.dataset` — :class:`~learning.dataset.Dataset`, classified examples (traces or feature vectors)
- :mod:`learning.formats` — the file formats, one module each (UCI robot-failure, the paper's), and
  :func:`~learning.formats.load_dataset` for any source
- :mod:`learning.store` — :class:`~learning.store.ExampleStore`, the SQLite example store
- :mod:`learning.features` — :class:`~learning.features.FeatureExtractor` (window means, slopes, monotonicity)
- :mod:`learning.band` — :class:`~learning.band.NominalBand`, the nominal behaviour model
- :mod:`learning.discretize` — signals to symbols: R5.1 equal width / Sturges, R5.2 class intervals (Fig. 12)
- :mod:`learning.tree` — the induction engine CONDIS and SKIL share (Fig. 14): growth, partition, gain, stop rules
- :mod:`learning.condis` — :class:`~learning.condis.Condis`, the CONDIS kit (R1–R6)
- :mod:`learning.skil` — :class:`~learning.skil.Skil`, concept hierarchies (Fig. 14)
- :mod:`learning.tune` — the settings CONDIS and SKIL choose inside ``fit`` (inner cross-validation)
- :mod:`learning.ensemble` — :class:`~learning.ensemble.RuleEnsemble`, CONDIS trees whose rules vote
- :mod:`learning.evaluate` — leave-one-out/k-fold, Tables I/III/V, Fig. 21, risk–coverage
- :mod:`learning.export` — learned rules as CLIPS ``defrule``s (leaf rules, voting rules)
- :mod:`learning.synthetic` — synthetic traces for checks and benchmarks

The names below are importable from ``learning`` itself; each is imported on
first use, so ``import learning`` stays light.
"""
from __future__ import annotations

import importlib

_WHERE = {
    "Dataset": "learning.dataset", "load_dataset": "learning.formats", "ExampleStore": "learning.store",
    "Example": "learning.store", "FeatureExtractor": "learning.features", "NominalBand": "learning.band",
    "Condis": "learning.condis", "Skil": "learning.skil", "RuleEnsemble": "learning.ensemble",
    "cross_validate": "learning.evaluate", "export_rules": "learning.export", "export_ensemble": "learning.export",
    "DataError": "learning.errors", "NotFittedError": "learning.errors",
}

__all__ = sorted(_WHERE)


def __getattr__(name: str):
    if name in _WHERE:
        return getattr(importlib.import_module(_WHERE[name]), name)
    raise AttributeError(f"module 'learning' has no attribute {name!r}")
