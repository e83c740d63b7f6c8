"""Learning: features, signals to symbols, CONDIS, SKIL, evaluation, rule export, example store (paper §IV).

Modules (import what you use; nothing heavy is imported here):

- :mod:`learning.data` — :class:`~learning.data.Dataset`, UCI and paper-format readers/writers
- :mod:`learning.store` — :class:`~learning.store.ExampleStore`, the SQLite example store
- :mod:`learning.features` — :class:`~learning.features.FeatureExtractor` (window means, slopes, monotonicity)
- :mod:`learning.band` — :class:`~learning.band.NominalBand`, the nominal behaviour model
- :mod:`learning.discretize` — R5.1 equal width / Sturges, R5.2 class intervals (Fig. 12)
- :mod:`learning.condis` — :class:`~learning.condis.Condis`, the CONDIS kit (R1–R6)
- :mod:`learning.skil` — :class:`~learning.skil.Skil`, concept hierarchies (Fig. 14)
- :mod:`learning.evaluate` — leave-one-out/k-fold, Tables I/III/V, Fig. 21
- :mod:`learning.export` — learned rules as CLIPS ``defrule``s
- :mod:`learning.synthetic` — synthetic traces for checks and benchmarks
"""
