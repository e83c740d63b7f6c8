"""Shared by the file formats: reading a source once, decoding its lines, plain numbers, safe writes.

Files are UTF-8 (a BOM is allowed), lines end at LF, CRLF or CR, and numbers
are plain ASCII decimals. Every problem raises
:class:`~learning.errors.DataError` (``path:line: [LD1xx] message``).
"""
from __future__ import annotations

import math
import re
from pathlib import Path

from kb.fileio import replace_file
from learning.errors import DataError

#: a class label or attribute name as the formats write it
LABEL_RE = re.compile(r"^[A-Za-z_][\w\-]*$")
#: an attribute value as the paper format writes it
VALUE_RE = re.compile(r"^[A-Za-z0-9_][\w\-.]*$")
#: the first bytes of an SQLite file (an example store)
SQLITE_MAGIC = b"SQLite format 3\x00"


def read_bytes(path: Path) -> bytes:
    """The whole content of ``path``, read once (LD101 when it cannot be read)."""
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



def not_a_store(path: Path) -> str:
    """Why ``path``, given as an example store, is not one it could open (a message)."""
    if not path.exists():
        return "no such file"
    if path.is_dir():
        return "is a folder, not an example store (an SQLite file)"
    return "not a regular file (an example store is an SQLite file)"


def decode(data: bytes, path: Path) -> list[str]:
    """The lines of UTF-8 ``data`` read from ``path`` (LD101 when it is not UTF-8)."""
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


def read_lines(path: Path) -> list[str]:
    """The lines of the text file ``path``."""
    return decode(read_bytes(path), path)


_NUMBER_RE = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?", re.ASCII)


def parse_number(token: str) -> float:
    """The finite number a data file's ``token`` writes; ValueError for anything else."""
    # float() alone also takes '1_000', 'nan', 'infinity' and non-ASCII digits:
    # in a data file those are damage, not numbers.
    plain_int = token.isascii() and token[1:].isdigit() and (token[0].isdigit() or token[0] in "+-")
    if not plain_int and not _NUMBER_RE.fullmatch(token):  # the UCI files are plain integers: skip the regex
        raise ValueError(token)
    value = float(token)
    if not math.isfinite(value):
        raise ValueError(token)
    return value


def format_number(value: float) -> str:
    """``value`` as the UCI files write it: an integer when integral, else in full precision."""
    return str(int(value)) if float(value).is_integer() and abs(value) < 2**53 else repr(float(value))


def write_text(path: str | Path, text: str) -> None:
    """Write ``text`` to ``path`` whole or not at all (LD101 when it cannot be written)."""
    # A regular file is replaced in one step, so a failed or interrupted write
    # never leaves half a dataset where a whole one was; the new text goes to a file
    # created under a fresh name beside it (a link planted under a fixed temporary
    # name would be written through). Anything else the user named is written
    # through: a pipe or device, and a symbolic link, which a rename would
    # replace by a file (/dev/stdout -> /proc/self/fd/1 when stdout is a file).
    path = Path(path)
    if path.is_dir():
        raise DataError("is a folder, not a file to write", path=str(path), code="LD101")
    try:
        if path.is_symlink() or (path.exists() and not path.is_file()):
            path.write_text(text, encoding="utf-8")
            return
        replace_file(path, text)
    except OSError as exc:
        raise DataError(f"cannot write: {exc.strerror or exc}", path=str(path), code="LD101") from None
