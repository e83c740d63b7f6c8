"""The :class:`Dataset`: classified examples, as force/torque traces or feature vectors.

The file formats that hold datasets are in :mod:`learning.formats`; the
SQLite example store is :mod:`learning.store`.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping, Sequence

import numpy as np

from kb.errors import escape_name
from learning.errors import DataError
from learning.features import FeatureExtractor


def _hidden_names(ds: "Dataset") -> str | None:
    """The first label, attribute, value, operation or feature name of ``ds``
    holding a control, bidirectional or invisible character, as shown, or None."""
    names = {("label", x) for x in ds.labels} | {("attribute", k) for a in ds.attributes for k in a}
    names |= {("attribute value", v) for a in ds.attributes for v in a.values()}
    names |= {("feature name", f) for f in ds.feature_names or ()}
    if ds.operation is not None:
        names.add(("operation", ds.operation))
    bad = [(what, name) for what, name in names if isinstance(name, str) and escape_name(name) != name]
    if not bad:
        return None
    what, name = min(bad)
    return f"{what} '{escape_name(name)}'"


@dataclass
class Dataset:
    """Classified examples: force/torque traces or precomputed feature vectors.

    ``traces`` has shape ``(n, T, 6)``; a dataset read from the paper format
    holds feature vectors instead (``features`` of shape ``(n, f)`` and
    ``feature_names``) and ``traces`` of shape ``(n, 0, 6)``. ``labels`` are the
    flat classes; ``attributes`` the classification attribute values of each
    example (SKIL's view), empty dicts when unknown.

    >>> ds = Dataset(np.zeros((2, 15, 6)), ["normal", "collision"], [{}, {}])
    >>> ds.class_counts()
    {'collision': 1, 'normal': 1}
    """

    traces: np.ndarray
    labels: list[str]
    attributes: list[dict[str, str]] = field(default_factory=list)
    source: str = ""
    operation: str | None = None
    features: np.ndarray | None = None
    feature_names: list[str] | None = None

    def __post_init__(self) -> None:
        self.traces = np.asarray(self.traces, dtype=np.float64)
        n = len(self.labels)
        if not self.attributes:
            self.attributes = [{} for _ in range(n)]
        problems = []
        if self.traces.ndim != 3 or self.traces.shape[0] != n or self.traces.shape[2] != 6:
            problems.append(f"traces must have shape (n={n}, T, 6), got {self.traces.shape}")
        if len(self.attributes) != n:
            problems.append(f"{len(self.attributes)} attribute dicts for {n} labels")
        if self.features is not None:
            self.features = np.asarray(self.features, dtype=np.float64)
            if self.features.ndim != 2 or self.features.shape[0] != n:
                problems.append(f"features must have shape (n={n}, f), got {self.features.shape}")
            elif self.feature_names is not None and len(self.feature_names) != self.features.shape[1]:
                problems.append(
                    f"{len(self.feature_names)} feature names for {self.features.shape[1]} features"
                )
        if problems:
            raise DataError("; ".join(problems), path=self.source or "<dataset>", code="LD110")
        hidden = _hidden_names(self)
        if hidden:
            raise DataError(f"{hidden} holds a control or invisible character: the names of classes, "
                            "attributes and operations are shown on terminals and written into CLIPS rules",
                            path=self.source or "<dataset>", code="LD114")

    def __len__(self) -> int:
        return len(self.labels)

    @property
    def has_traces(self) -> bool:
        return self.traces.shape[1] > 0

    def class_counts(self) -> dict[str, int]:
        """Number of examples per flat label, sorted by label."""
        out: dict[str, int] = {}
        for label in self.labels:
            out[label] = out.get(label, 0) + 1
        return dict(sorted(out.items()))

    def subset(self, index: Sequence[int] | np.ndarray) -> "Dataset":
        """The examples at ``index`` (positions), as a new dataset."""
        idx = np.asarray(index, dtype=np.intp)
        return Dataset(
            self.traces[idx],
            [self.labels[i] for i in idx],
            [dict(self.attributes[i]) for i in idx],
            self.source,
            self.operation,
            None if self.features is None else self.features[idx],
            None if self.feature_names is None else list(self.feature_names),
        )

    def with_label_map(self, label_map: Mapping[str, Mapping[str, str]]) -> "Dataset":
        """A copy whose ``attributes`` come from a domain spec's ``label_map``.

        An example whose label is not in the map keeps the attributes it had;
        attributes it already has take precedence over the map's.
        """
        attrs = []
        for label, own in zip(self.labels, self.attributes):
            mapped = dict(label_map.get(label, {}))
            mapped.update(own)
            attrs.append({str(k): str(v) for k, v in mapped.items()})
        return Dataset(self.traces, list(self.labels), attrs, self.source, self.operation,
                       self.features, self.feature_names)

    def feature_matrix(self, extractor=None) -> tuple[np.ndarray, list[str]]:
        """``(X, names)``: the stored feature vectors, or features of the traces.

        ``extractor`` is a :class:`~learning.features.FeatureExtractor` (the
        default one when None); it is not used when the dataset holds features.
        """
        if self.features is not None:
            names = self.feature_names or [f"f{i + 1}" for i in range(self.features.shape[1])]
            return self.features, list(names)
        if extractor is None:
            extractor = FeatureExtractor()
        X = extractor.transform(self.traces)
        return X, list(extractor.names_)
