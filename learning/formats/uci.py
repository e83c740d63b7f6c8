"""The UCI "Robot Execution Failures" format (``lp1.data`` ... ``lp5.data``): reader and writer.

A class label on a line of its own, then one line per sample with the six
force/torque values ``Fx Fy Fz Tx Ty Tz`` (15 samples in the real data),
examples separated by blank lines, no count line.

>>> import tempfile, pathlib
>>> p = pathlib.Path(tempfile.mkdtemp()) / "tiny.data"
>>> _ = p.write_text("normal\\n" + "\\t1\\t2\\t3\\t4\\t5\\t6\\n" * 15 + "\\n")
>>> ds = read_uci(p)
>>> len(ds), ds.traces.shape, ds.labels
(1, (1, 15, 6), ['normal'])
"""
from __future__ import annotations

import logging
from pathlib import Path

import numpy as np

from learning.dataset import Dataset
from learning.errors import DataError
from learning.formats.text import LABEL_RE, format_number, parse_number, read_lines, write_text

log = logging.getLogger(__name__)


def read_uci(path: str | Path, n_samples: int | None = 15, operation: str | None = None) -> Dataset:
    """Read a UCI robot-failure file (see the module docstring).

    ``n_samples`` is the number of samples per example (15 in the UCI files);
    None accepts any length as long as every example has the same.
    Raises :class:`DataError` LD101–LD105.
    """
    path = Path(path)
    return parse_uci(read_lines(path), str(path), n_samples, operation)


def parse_uci(lines: list[str], where: str, n_samples: int | None, operation: str | None) -> Dataset:
    """The dataset that the UCI-format ``lines`` of ``where`` hold (see :func:`read_uci`)."""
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
            if len(tokens) != 1 or not LABEL_RE.match(tokens[0]):
                raise DataError(
                    f"expected a class label line, got {text[:40]!r}", path=where, line=lineno, code="LD102"
                )
            labels.append(tokens[0])
            current = []
            start = lineno
            continue
        if len(tokens) == 1 and LABEL_RE.match(tokens[0]):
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
            sample = [parse_number(t) for t in tokens]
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
        if not LABEL_RE.match(label):
            raise DataError(f"label {label!r} cannot be written as a UCI label line", path=str(path), code="LD110")
    if not np.all(np.isfinite(dataset.traces)):
        i = int(np.argwhere(~np.isfinite(dataset.traces))[0][0])
        raise DataError(f"example {i + 1} holds NaN or infinite values, which the UCI format cannot hold",
                        path=str(path), code="LD110")
    out = []
    for label, trace in zip(dataset.labels, dataset.traces):
        out.append(label)
        out.extend("\t" + "\t".join(format_number(v) for v in row) for row in trace)
        out.append("")
        out.append("")
    write_text(path, "\n".join(out))
