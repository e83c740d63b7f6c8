"""The paper's example format (§IV-C): reader and writer.

``attribute = value`` lines, then the feature vector, possibly wrapped over
several lines and terminated by ``.`` (the final number may carry it, as in
``... -3 0.``). A comment line ``# features: name1 name2 ...`` names the
features; other ``#`` or ``;`` lines are comments. The flat label of an
example is its attribute values joined with ``/`` in the order they first
appear in the file.
"""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from learning.dataset import Dataset
from learning.errors import DataError
from learning.formats.text import LABEL_RE, VALUE_RE, parse_number, read_lines, write_text

_ATTR_RE = re.compile(r"^([A-Za-z_][\w\-]*)\s*=\s*([A-Za-z0-9_][\w\-.]*)$")


def read_paper(path: str | Path, operation: str | None = None) -> Dataset:
    """Read the paper's example format (see the module docstring).

    Raises :class:`DataError` LD101, LD105–LD108.
    """
    path = Path(path)
    return parse_paper(read_lines(path), str(path), operation)


def parse_paper(lines: list[str], where: str, operation: str | None) -> Dataset:
    """The dataset that the paper-format ``lines`` of ``where`` hold (see :func:`read_paper`)."""
    names: list[str] | None = None
    names_line = 0
    attr_order: list[str] = []
    examples: list[tuple[dict[str, str], list[float], int]] = []
    attrs: dict[str, str] = {}
    vector: list[float] | None = None
    start = 0
    for lineno, raw in enumerate(lines, 1):
        text = raw.strip()
        if not text:
            continue
        if text[0] in "#;":
            body = text[1:].strip()
            if body.startswith("features:"):
                names = body[len("features:"):].split()
                names_line = lineno
            continue
        if vector is None and "=" in text:
            m = _ATTR_RE.match(text)
            if not m:
                raise DataError(f"expected 'attribute = value', got {text[:60]!r}",
                                path=where, line=lineno, code="LD106")
            key, value = m.groups()
            if not attrs:
                start = lineno
            if key in attrs:
                raise DataError(f"attribute '{key}' given twice in one example",
                                path=where, line=lineno, code="LD106")
            attrs[key] = value
            if key not in attr_order:
                attr_order.append(key)
            continue
        if not attrs and vector is None:
            raise DataError("an example starts with its 'attribute = value' lines",
                            path=where, line=lineno, code="LD106")
        if vector is not None and _ATTR_RE.match(text):
            raise DataError(f"the example of line {start} is not terminated by '.' before this next example",
                            path=where, line=lineno, code="LD108")
        if vector is None:
            vector = []
        done = False
        for token in text.split():
            if done:
                raise DataError(f"text after the terminating '.': {token!r}",
                                path=where, line=lineno, code="LD108")
            if token.endswith("."):
                done = True
                token = token[:-1]
                if not token:
                    continue
            try:
                vector.append(parse_number(token))
            except ValueError:
                raise DataError(f"not a finite number: {token!r}", path=where, line=lineno, code="LD107") from None
        if done:
            examples.append((attrs, vector, start))
            attrs, vector = {}, None
    if attrs or vector is not None:
        raise DataError("last example is not terminated by '.'", path=where, line=len(lines), code="LD108")
    if not examples:
        raise DataError("no example in file", path=where, code="LD105")
    width = len(examples[0][1])
    for _, vec, line in examples:
        if len(vec) != width:
            raise DataError(f"example has {len(vec)} feature values, the first one has {width}",
                            path=where, line=line, code="LD108")
    if names is not None and len(names) != width:
        raise DataError(f"'# features:' names {len(names)} features, the vectors have {width}",
                        path=where, line=names_line, code="LD108")
    labels = ["/".join(a[k] for k in attr_order if k in a) for a, _, _ in examples]
    feats = np.asarray([v for _, v, _ in examples], dtype=np.float64).reshape(len(examples), width)
    return Dataset(np.zeros((len(examples), 0, 6)), labels, [a for a, _, _ in examples], where, operation,
                   feats, names or [f"f{i + 1}" for i in range(width)])


def write_paper(dataset: Dataset, path: str | Path, extractor=None, per_line: int = 13) -> None:
    """Write ``dataset`` in the paper's example format (feature vectors).

    Examples with no attributes get ``class = <label>``. What :func:`read_paper`
    would refuse or read differently (a key or value with a space or ``/``, a
    feature name with a space, NaN) raises LD110 and writes nothing.
    """
    where = str(path)
    X, names = dataset.feature_matrix(extractor)
    for name in names:
        if not name or any(c.isspace() for c in name):
            raise DataError(f"feature name {name!r} cannot be written on the '# features:' line",
                            path=where, code="LD110")
    if not np.all(np.isfinite(X)):
        i = int(np.argwhere(~np.isfinite(X))[0][0])
        raise DataError(f"example {i + 1} holds NaN or infinite feature values", path=where, code="LD110")
    if per_line < 1:
        raise DataError("per_line must be at least 1", path=where, code="LD110")
    out = ["# features: " + " ".join(names)]
    for i, (label, attrs, row) in enumerate(zip(dataset.labels, dataset.attributes, X), 1):
        items = attrs or {"class": label}
        for k, v in items.items():
            if not LABEL_RE.match(str(k)) or not VALUE_RE.match(str(v)):
                raise DataError(f"example {i}: '{k} = {v}' cannot be written as an 'attribute = value' line",
                                path=where, code="LD110")
        out.extend(f"{k} = {v}" for k, v in items.items())
        tokens = [repr(float(v)) for v in row]
        chunks = [" ".join(tokens[i:i + per_line]) for i in range(0, len(tokens), per_line)] or [""]
        chunks[-1] = (chunks[-1] + " .").strip()
        out.extend(chunks)
        out.append("")
    write_text(path, "\n".join(out))
