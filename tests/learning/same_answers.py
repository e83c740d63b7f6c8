"""What a learner answers on a problem, to check that a faster version answers the same.

:func:`answers` runs a 10-fold cross-validation of each learner of :data:`LEARNERS` on a
problem and keeps what a user sees of it: every held-out prediction and its confidence,
the settings each fold chose, and the rules the learner fitted on all examples (their
text's SHA-256). ``python -m tests.learning.same_answers OUT.json`` writes them for the
problems of :func:`problems` (the reference in tests/learning/data was written so).
"""
from __future__ import annotations

import hashlib
import json
import sys

import numpy as np

#: the learners compared: the defaults, one tree (settings searched inside fit), a vote of 100
LEARNERS = {"defaults": {}, "tree": {"members": 1}, "vote100": {"members": 100}}
#: simulated development problems of the 30 window features (used when their stores are cached)
DEV = ("ungrasp-117-s2", "grasp-40-s1", "transfer-164-s3", "grasp-200-s12", "transfer-47-s4")
SYNTHETIC = ((117, 3, 0), (60, 4, 1), (200, 3, 2))


def synthetic(n: int, k: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    from learning.features import FeatureExtractor
    from learning.synthetic import CLASSES, make_traces

    traces, labels = make_traces(n, seed=seed, noise=6.0, label_noise=0.1, classes=CLASSES[:k])
    return FeatureExtractor().transform(traces), labels


def problems(dev: bool = True) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    out = {f"synthetic-{n}-{k}-s{s}": synthetic(n, k, s) for n, k, s in SYNTHETIC}
    if dev:
        from bench.learning_problems import DEV_PROBLEMS, sim_problems

        out.update(sim_problems([p for p in DEV_PROBLEMS if p[0] in DEV]))
    return out


def answers(X: np.ndarray, y: np.ndarray) -> dict:
    from learning.condis import Condis
    from learning.evaluate import cross_validate

    out = {}
    for name, params in LEARNERS.items():
        r = cross_validate(Condis(**params), X, y, folds=10, seed=0)
        full = Condis(**params).fit(X, y)
        out[name] = {"predicted": [p["class"] for p in r.predicted], "confidence": [float(c) for c in r.confidence],
                     "fold_settings": [json.dumps(s, sort_keys=True, default=str) for s in r.fold_settings],
                     "rules_sha256": hashlib.sha256(full.export_text().encode()).hexdigest(),
                     "settings": full.settings_text()}
    return out


if __name__ == "__main__":
    ref = {name: answers(X, y) for name, (X, y) in problems().items()}
    with open(sys.argv[1], "w") as fh:
        json.dump(ref, fh, indent=0, sort_keys=True)
