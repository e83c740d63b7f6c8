"""Reading any data source: a UCI file, a paper-format file or an example store, told apart by content.

:func:`load_dataset` reads a file or pipe once and lets its content decide the
format (:func:`read_source`). Every reader checks the whole file and raises
:class:`~learning.errors.DataError` (``path:line: [LDxxx] message``) at the
first problem; it never returns part of a file.
"""
from __future__ import annotations

from pathlib import Path

from learning.dataset import Dataset
from learning.errors import DataError
from learning.formats.paper import parse_paper
from learning.formats.text import SQLITE_MAGIC, decode, not_a_store, read_bytes
from learning.formats.uci import parse_uci
from learning.store import ExampleStore

#: the formats a data source may be in
FORMATS = ("uci", "paper", "store")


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
    data = read_bytes(path)
    if format is None and data.startswith(SQLITE_MAGIC):
        return "store", None
    lines = decode(data, path)
    fmt = format or _format_of_text(lines, path)
    if fmt == "uci":
        return fmt, parse_uci(lines, str(path), 15, operation)
    return fmt, parse_paper(lines, str(path), operation)


def detect_format(path: str | Path) -> str:
    """``'uci'``, ``'paper'`` or ``'store'`` for a data file (see :func:`read_source`).

    It reads the file; for a pipe use :func:`read_source`, which reads it once.
    """
    path = Path(path)
    if path.suffix == ".db":
        return "store"
    data = read_bytes(path)
    if data.startswith(SQLITE_MAGIC):
        return "store"
    return _format_of_text(decode(data, path), path)


def load_dataset(path: str | Path, format: str | None = None, operation: str | None = None) -> Dataset:
    """Read ``path`` in ``format`` (``uci``, ``paper``, ``store``; None: detect).

    For a store, ``operation`` selects the examples of one operation.
    """
    fmt, ds = read_source(path, format, operation)
    if ds is not None:
        return ds
    if not Path(path).is_file():
        raise DataError(not_a_store(Path(path)), path=str(path), code="LD101")
    with ExampleStore(path, create=False) as store:
        return store.dataset(operation)
