"""Training data: the :class:`Dataset` and the readers and writers of its file formats.

Three formats hold classified examples:

``uci``
    The UCI "Robot Execution Failures" files (``lp1.data`` ... ``lp5.data``):
    a class label on a line of its own, then one line per sample with the six
    force/torque values ``Fx Fy Fz Tx Ty Tz`` (15 samples in the real data),
    examples separated by blank lines, no count line.
``paper``
    The example format of the paper (§IV-C): ``attribute = value`` lines, then
    the feature vector, possibly wrapped over several lines and terminated by
    ``.`` (the final number may carry it, as in ``... -3 0.``). A comment line
    ``# features: name1 name2 ...`` names the features; other ``#`` or ``;``
    lines are comments. The flat label of an example is its attribute values
    joined with ``/`` in the order they first appear in the file.
``store``
    An :class:`~learning.store.ExampleStore` SQLite file (``.db``).

Files are UTF-8 (a BOM is allowed), lines end at LF, CRLF or CR, and numbers
are plain ASCII decimals. :func:`load_dataset` reads a file or pipe once and
lets its content decide the format (:func:`read_source`). Every reader checks
the whole file and raises :class:`~learning.errors.DataError`
(``path:line: [LDxxx] message``) at the first problem; it never returns part
of a file. The writers refuse (LD110) what their reader would not read back.

>>> import tempfile, pathlib
>>> p = pathlib.Path(tempfile.mkdtemp()) / "tiny.data"
>>> _ = p.write_text("normal\\n" + "\\t1\\t2\\t3\\t4\\t5\\t6\\n" * 15 + "\\n")
>>> ds = read_uci(p)
>>> len(ds), ds.traces.shape, ds.labels
(1, (1, 15, 6), ['normal'])
"""
from __future__ import annotations

import logging
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from kb.model import CHANNELS
from learning.errors import DataError

__all__ = [
    "CHANNELS",
    "Dataset",
    "detect_format",
    "load_dataset",
    "read_source",
    "read_paper",
    "read_uci",
    "write_paper",
    "write_uci",
]

log = logging.getLogger(__name__)

#: The six force/torque channels, in the order of the UCI files.

_LABEL_RE = re.compile(r"^[A-Za-z_][\w\-]*$")
_ATTR_RE = re.compile(r"^([A-Za-z_][\w\-]*)\s*=\s*([A-Za-z0-9_][\w\-.]*)$")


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
            from learning.features import FeatureExtractor

            extractor = FeatureExtractor()
        X = extractor.transform(self.traces)
        return X, list(extractor.names_)


# ---------------------------------------------------------------- readers

_SQLITE_MAGIC = b"SQLite format 3\x00"


def _read_bytes(path: Path) -> bytes:
    # One read of the whole source: DATA may be a pipe (``<(zcat lp1.data.gz)``),
    # which cannot be opened a second time to look at its start.
    try:
        with open(path, "rb") as fh:
            return fh.read()
    except FileNotFoundError:
        raise DataError("no such file", path=str(path), code="LD101") from None
    except IsADirectoryError:
        raise DataError("is a folder, not a data file", path=str(path), code="LD101") from None
    except OSError as exc:
        raise DataError(f"cannot read: {exc.strerror or exc}", path=str(path), code="LD101") from None


def _not_a_file(path: Path) -> str:
    if not path.exists():
        return "no such file"
    if path.is_dir():
        return "is a folder, not an example store (an SQLite file)"
    return "not a regular file (an example store is an SQLite file)"


def _decode(data: bytes, path: Path) -> list[str]:
    try:
        text = data.decode("utf-8-sig")  # a BOM (Windows editors write one) is no part of the first line
    except UnicodeDecodeError as exc:
        line = data[:exc.start].count(b"\n") + 1
        raise DataError(f"cannot read: not UTF-8 text, byte 0x{data[exc.start]:02x} "
                        f"(save the file as UTF-8)", path=str(path), line=line, code="LD101") from None
    # Lines end at LF, CRLF or CR only, as an editor numbers them; str.splitlines
    # also breaks at form feeds and Unicode separators, which shifts line numbers.
    lines = text.replace("\r\n", "\n").replace("\r", "\n").split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    return lines


def _read_lines(path: Path) -> list[str]:
    return _decode(_read_bytes(path), path)


_NUMBER_RE = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?", re.ASCII)


def _number(token: str) -> float:
    # float() alone also takes '1_000', 'nan', 'infinity' and non-ASCII digits:
    # in a data file those are damage, not numbers.
    plain_int = token.isascii() and token[1:].isdigit() and (token[0].isdigit() or token[0] in "+-")
    if not plain_int and not _NUMBER_RE.fullmatch(token):  # the UCI files are plain integers: skip the regex
        raise ValueError(token)
    value = float(token)
    if not math.isfinite(value):
        raise ValueError(token)
    return value


def read_uci(path: str | Path, n_samples: int | None = 15, operation: str | None = None) -> Dataset:
    """Read a UCI robot-failure file (see the module docstring).

    ``n_samples`` is the number of samples per example (15 in the UCI files);
    None accepts any length as long as every example has the same.
    Raises :class:`DataError` LD101–LD105.
    """
    path = Path(path)
    return _parse_uci(_read_lines(path), str(path), n_samples, operation)


def _parse_uci(lines: list[str], where: str, n_samples: int | None, operation: str | None) -> Dataset:
    labels: list[str] = []
    traces: list[list[list[float]]] = []
    current: list[list[float]] | None = None
    start = 0
    expected = n_samples

    def close(lineno: int) -> None:
        nonlocal current, expected
        if current is None:
            return
        if not current:
            raise DataError(f"example '{labels[-1]}' (line {start}) has no samples", path=where, line=lineno,
                            code="LD104")
        if expected is None:
            expected = len(current)
        if len(current) != expected:
            raise DataError(
                f"example '{labels[-1]}' (line {start}) has {len(current)} samples, expected {expected}",
                path=where, line=lineno, code="LD104",
            )
        traces.append(current)
        current = None

    for lineno, raw in enumerate(lines, 1):
        text = raw.strip()
        if not text:
            close(lineno)
            continue
        tokens = text.split()
        if current is None:
            if len(tokens) != 1 or not _LABEL_RE.match(tokens[0]):
                raise DataError(
                    f"expected a class label line, got {text[:40]!r}", path=where, line=lineno, code="LD102"
                )
            labels.append(tokens[0])
            current = []
            start = lineno
            continue
        if len(tokens) == 1 and _LABEL_RE.match(tokens[0]):
            close(lineno)  # a label right after the samples, without a blank line
            labels.append(tokens[0])
            current = []
            start = lineno
            continue
        if len(tokens) != 6:
            raise DataError(
                f"a sample line needs 6 values (Fx Fy Fz Tx Ty Tz), got {len(tokens)}",
                path=where, line=lineno, code="LD103",
            )
        try:
            sample = [_number(t) for t in tokens]
        except ValueError:
            raise DataError(f"not a finite number in {text[:60]!r}", path=where, line=lineno, code="LD103") from None
        current.append(sample)
        if expected is not None and len(current) > expected:
            raise DataError(
                f"example '{labels[-1]}' (line {start}) has more than {expected} samples",
                path=where, line=lineno, code="LD104",
            )
    close(len(lines) + 1)
    if not labels:
        raise DataError("no example in file", path=where, line=None, code="LD105")
    arr = np.asarray(traces, dtype=np.float64).reshape(len(labels), -1, 6)
    log.debug("read %d UCI examples from %s", len(labels), where)
    return Dataset(arr, labels, [{} for _ in labels], where, operation)


def read_paper(path: str | Path, operation: str | None = None) -> Dataset:
    """Read the paper's example format (see the module docstring).

    Raises :class:`DataError` LD101, LD105–LD108.
    """
    path = Path(path)
    return _parse_paper(_read_lines(path), str(path), operation)


def _parse_paper(lines: list[str], where: str, operation: str | None) -> Dataset:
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
                vector.append(_number(token))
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


def _format_of_text(lines: list[str], path: Path) -> str:
    # The content decides; the suffix only when there is no content to go by.
    for raw in lines:
        text = raw.strip()
        if not text or text[0] in "#;":
            continue
        return "paper" if "=" in text else "uci"
    if path.suffix == ".data":
        return "uci"  # an empty .data file: the UCI reader says it holds no example
    raise DataError("cannot tell the format of an empty file; use --format", path=str(path), code="LD109")


def read_source(path: str | Path, format: str | None = None,
                operation: str | None = None) -> tuple[str, Dataset | None]:
    """``(format, dataset)`` of a data source, reading it only once.

    ``format`` None detects it: a ``.db`` suffix or an SQLite header is a
    store, otherwise the first line that is neither blank nor a comment
    decides (``attribute = value``: paper, else UCI). For a store the dataset
    is None (open it with :class:`~learning.store.ExampleStore`). A pipe or
    FIFO works as well as a file, since it is read once.
    """
    path = Path(path)
    if format not in (None, "uci", "paper", "store"):
        raise DataError(f"unknown format {format!r} (uci, paper, store)", path=str(path), code="LD109")
    if format == "store" or (format is None and path.suffix == ".db"):
        return "store", None
    data = _read_bytes(path)
    if format is None and data.startswith(_SQLITE_MAGIC):
        return "store", None
    lines = _decode(data, path)
    fmt = format or _format_of_text(lines, path)
    if fmt == "uci":
        return fmt, _parse_uci(lines, str(path), 15, operation)
    return fmt, _parse_paper(lines, str(path), operation)


def detect_format(path: str | Path) -> str:
    """``'uci'``, ``'paper'`` or ``'store'`` for a data file (see :func:`read_source`).

    It reads the file; for a pipe use :func:`read_source`, which reads it once.
    """
    path = Path(path)
    if path.suffix == ".db":
        return "store"
    data = _read_bytes(path)
    if data.startswith(_SQLITE_MAGIC):
        return "store"
    return _format_of_text(_decode(data, path), path)


def load_dataset(path: str | Path, format: str | None = None, operation: str | None = None) -> Dataset:
    """Read ``path`` in ``format`` (``uci``, ``paper``, ``store``; None: detect).

    For a store, ``operation`` selects the examples of one operation.
    """
    fmt, ds = read_source(path, format, operation)
    if ds is not None:
        return ds
    from learning.store import ExampleStore

    if not Path(path).is_file():
        raise DataError(_not_a_file(Path(path)), path=str(path), code="LD101")
    with ExampleStore(path, create=False) as store:
        return store.dataset(operation)


# ---------------------------------------------------------------- writers

def _fmt(value: float) -> str:
    return str(int(value)) if float(value).is_integer() and abs(value) < 2**53 else repr(float(value))


def _write_text(path: str | Path, text: str) -> None:
    # A regular file is replaced in one step, so a failed or interrupted write
    # never leaves half a dataset where a whole one was. Anything else is written
    # through: a pipe or device, and a symbolic link, which a rename would
    # replace by a file (/dev/stdout -> /proc/self/fd/1 when stdout is a file).
    path = Path(path)
    if path.is_dir():
        raise DataError("is a folder, not a file to write", path=str(path), code="LD101")
    tmp = path.with_name(path.name + ".tmp")
    try:
        if path.is_symlink() or (path.exists() and not path.is_file()):
            path.write_text(text, encoding="utf-8")
            return
        tmp.write_text(text, encoding="utf-8")
        tmp.replace(path)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise DataError(f"cannot write: {exc.strerror or exc}", path=str(path), code="LD101") from None


def write_uci(dataset: Dataset, path: str | Path) -> None:
    """Write the traces and flat labels of ``dataset`` in the UCI format.

    Integral values are written as integers (as in the UCI files), others in
    full precision, so :func:`read_uci` gives the same numbers back. What the
    reader would refuse (a label with a space, NaN) raises LD110 and writes
    nothing.
    """
    if not dataset.has_traces:
        raise DataError("dataset has no traces to write in the UCI format", path=str(path), code="LD110")
    for label in dataset.labels:
        if not _LABEL_RE.match(label):
            raise DataError(f"label {label!r} cannot be written as a UCI label line", path=str(path), code="LD110")
    if not np.all(np.isfinite(dataset.traces)):
        i = int(np.argwhere(~np.isfinite(dataset.traces))[0][0])
        raise DataError(f"example {i + 1} holds NaN or infinite values, which the UCI format cannot hold",
                        path=str(path), code="LD110")
    out = []
    for label, trace in zip(dataset.labels, dataset.traces):
        out.append(label)
        out.extend("\t" + "\t".join(_fmt(v) for v in row) for row in trace)
        out.append("")
        out.append("")
    _write_text(path, "\n".join(out))


_VALUE_RE = re.compile(r"^[A-Za-z0-9_][\w\-.]*$")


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
            if not _LABEL_RE.match(str(k)) or not _VALUE_RE.match(str(v)):
                raise DataError(f"example {i}: '{k} = {v}' cannot be written as an 'attribute = value' line",
                                path=where, code="LD110")
        out.extend(f"{k} = {v}" for k, v in items.items())
        tokens = [repr(float(v)) for v in row]
        chunks = [" ".join(tokens[i:i + per_line]) for i in range(0, len(tokens), per_line)] or [""]
        chunks[-1] = (chunks[-1] + " .").strip()
        out.extend(chunks)
        out.append("")
    _write_text(path, "\n".join(out))
