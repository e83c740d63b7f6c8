"""Writing files into folders someone else may have prepared, never through a link.

A folder the user points cellsup at (``./learned``, a demo's ``--out``, a
PKI folder) may come from a checkout or a shared disk, and so may hold a
symbolic link under a name cellsup writes, leading to a file of the user's
elsewhere. Opening that name for writing would overwrite the file the link
leads to. The functions here never open an existing name for writing: a new
file is created under a fresh random name (``O_CREAT | O_EXCL |
O_NOFOLLOW``, by :func:`tempfile.mkstemp`) and renamed over the final name,
which replaces a link there by the new file rather than writing through it.
:func:`refusal` tells why a name must not be used at all.

>>> import tempfile, pathlib
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> (d / "victim.txt").write_text("precious")
8
>>> (d / "out.txt").symlink_to(d / "victim.txt")
>>> refusal(d / "out.txt").startswith("a symbolic link")
True
>>> replace_file(d / "out.txt", "new text")
>>> (d / "victim.txt").read_text(), (d / "out.txt").is_symlink()
('precious', False)
"""
from __future__ import annotations

import os
import re
import stat
import tempfile
from pathlib import Path

__all__ = ["create_new", "folder_refusal", "read_once", "read_regular", "refusal", "replace_file",
           "save_figure", "LinkedDatabase", "connect_sqlite", "connect_sqlite_readonly", "schema_refusal",
           "SQLITE_COMPANIONS"]


def _kind(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISFIFO(mode):
        return "a FIFO"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def refusal(path: str | os.PathLike) -> str | None:
    """Why ``path`` must not be written as a file: it is a symbolic link or not a
    regular file (the reason, as a phrase); None when it is absent or a regular file."""
    return _refusal(Path(path), folder=False)


def folder_refusal(path: str | os.PathLike) -> str | None:
    """Why files must not be written into the folder ``path``: it is a symbolic link
    or not a folder; None when it is absent (it may be created) or a real folder."""
    return _refusal(Path(path), folder=True)


def _refusal(p: Path, *, folder: bool) -> str | None:
    try:
        st = os.lstat(p)
    except (FileNotFoundError, NotADirectoryError):  # absent (writing it fails in its own words)
        return None
    except OSError as exc:
        return f"cannot be examined: {exc.strerror or exc}"
    if stat.S_ISLNK(st.st_mode):
        try:
            to = f" (to {os.readlink(p)})"
        except OSError:   # removed or replaced since: a link all the same
            to = ""
        return f"a symbolic link{to}, " + ("not a folder of its own" if folder else "not a file cellsup wrote")
    if folder and not stat.S_ISDIR(st.st_mode):
        return f"{'a file' if stat.S_ISREG(st.st_mode) else _kind(st.st_mode)}, not a folder"
    if not folder and not stat.S_ISREG(st.st_mode):
        return f"{_kind(st.st_mode)}, not a regular file"
    return None


def _data(text: str | bytes) -> bytes:
    return text.encode("utf-8") if isinstance(text, str) else bytes(text)


def create_new(folder: str | os.PathLike, text: str | bytes, *, prefix: str = ".", suffix: str = ".new",
               mode: int = 0o644) -> Path:
    """A new file in ``folder`` holding ``text``, under a fresh name (``prefix`` +
    random + ``suffix``) created exclusively, never following a link; its path.
    Raises ``OSError``; a file half written is removed."""
    fd, name = tempfile.mkstemp(prefix=prefix, suffix=suffix, dir=os.fspath(folder))
    try:
        with os.fdopen(fd, "wb") as f:
            os.fchmod(f.fileno(), mode)
            f.write(_data(text))
    except BaseException:
        Path(name).unlink(missing_ok=True)
        raise
    return Path(name)


def replace_file(path: str | os.PathLike, text: str | bytes, *, mode: int = 0o644) -> None:
    """Make ``path`` a regular file holding ``text``, whole or not at all: written to
    a new file beside it and renamed over it, so a link at ``path`` is replaced,
    never written through. Raises ``OSError`` (``IsADirectoryError`` for a folder)."""
    p = Path(path)
    tmp = create_new(p.parent, text, prefix=f".{p.name}.", suffix=".tmp", mode=mode)
    try:
        os.replace(tmp, p)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def save_figure(fig, path: str | os.PathLike, **options) -> Path:
    """Draw the matplotlib figure ``fig`` to ``path`` (its format from the name's
    suffix) as :func:`replace_file` writes: a link at ``path`` is replaced, never
    written through. ``options`` go to ``savefig``."""
    import io

    p = Path(path)
    buf = io.BytesIO()
    fig.savefig(buf, format=p.suffix.lstrip(".").lower() or "png", **options)
    replace_file(p, buf.getvalue())
    return p


class _NotRegular(OSError):
    """The path names something other than a regular file (``kind`` says what)."""

    def __init__(self, kind: str) -> None:
        super().__init__(kind)
        self.kind = kind


def _open_regular(p, *, follow: bool) -> tuple[int, os.stat_result]:
    """A descriptor opened for reading on the regular file ``p``, and its
    status. What ``p`` names is looked at first through a descriptor that
    opens nothing (``O_PATH``): opening a device can act by itself (a
    hardware watchdog starts, a tape rewinds), so only a regular file is
    ever opened, and it is the same file the look saw. ``follow``: through
    a link (else a link is refused, ``_NotRegular``). IsADirectoryError for
    a folder."""
    nofollow = 0 if follow else getattr(os, "O_NOFOLLOW", 0)
    o_path = getattr(os, "O_PATH", None)
    if o_path is not None:
        look = os.open(p, o_path | nofollow)
        try:
            st = os.fstat(look)
            if stat.S_ISLNK(st.st_mode):
                raise _NotRegular("a symbolic link")
            if stat.S_ISDIR(st.st_mode):
                raise IsADirectoryError(21, "Is a directory")
            if not stat.S_ISREG(st.st_mode):
                raise _NotRegular(_kind(st.st_mode))
            fd = os.open(f"/proc/self/fd/{look}", os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_NOCTTY", 0))
        finally:
            os.close(look)
    else:   # pragma: no cover - Linux has O_PATH
        st = os.stat(p) if follow else os.lstat(p)
        if not stat.S_ISREG(st.st_mode):
            raise IsADirectoryError(21, "Is a directory") if stat.S_ISDIR(st.st_mode) else _NotRegular(
                _kind(st.st_mode))
        fd = os.open(p, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_NOCTTY", 0) | nofollow)
    got = os.fstat(fd)
    if (got.st_dev, got.st_ino) != (st.st_dev, st.st_ino) or not stat.S_ISREG(got.st_mode):
        os.close(fd)
        raise _NotRegular("a file that changed while it was opened")
    return fd, got


def read_regular(path: str | os.PathLike) -> bytes | None:
    """The bytes of the regular file ``path`` (None when absent), read without
    following a link; ``OSError`` for a link or anything but a regular file
    (which is never opened)."""
    try:
        fd, _st = _open_regular(os.fspath(path), follow=False)
    except FileNotFoundError:
        return None
    except _NotRegular as exc:
        raise OSError(f"{path}: {exc.kind}, not a regular file") from None
    except OSError as exc:
        if exc.errno == 40:   # ELOOP: O_NOFOLLOW on a link
            raise OSError(f"{path}: a symbolic link, not a regular file") from None
        raise
    with os.fdopen(fd, "rb") as f:
        return f.read()


def read_once(p: Path, limit: int, error, where: dict, *, inside=None) -> bytes:
    """The bytes of the file ``p``, opened once without blocking and checked
    on its descriptor: a regular file (else ``error(message, **where)``), no
    larger than ``limit`` (read no further), and with ``inside`` (a folder)
    lying in that folder through whatever links, with one name only. OSError
    when it cannot be opened or is a folder."""
    try:
        fd, st = _open_regular(p, follow=True)   # (a device is never opened)
    except _NotRegular:
        raise error("not a regular file", **where) from None
    try:
        if inside is not None:
            home = Path(inside).resolve()
            opened = Path(f"/proc/self/fd/{fd}")
            real = Path(os.path.realpath(opened)) if opened.exists() else p.resolve()
            if home not in real.parents:
                raise error(f"leads outside its folder {inside} (to {real}): refused unread", **where)
            if st.st_nlink > 1:
                raise error(f"a file with {st.st_nlink} hard links (another name for it may lie outside the "
                            f"folder {inside}): refused unread", **where)
        if st.st_size > limit:
            raise error(f"file too large ({st.st_size / 2**20:.0f} MiB; the limit is "
                        f"{limit // 2**20} MiB)", **where)
        chunks, total = [], 0
        while chunk := os.read(fd, 1 << 20):
            total += len(chunk)
            if total > limit:  # grew while being read
                raise error(f"file too large (over {limit // 2**20} MiB)", **where)
            chunks.append(chunk)
        return b"".join(chunks)
    finally:
        os.close(fd)


class LinkedDatabase(OSError):
    """An SQLite file that cellsup must not open: its name is (or became) a symbolic
    link, or not a regular file. ``why`` says which, as :func:`refusal` does."""

    def __init__(self, why: str) -> None:
        super().__init__(why)
        self.why = why


#: the files SQLite opens by the database's name plus a suffix, later, by name
SQLITE_COMPANIONS = ("-wal", "-shm", "-journal")


def _companion_refusal(p: Path) -> str | None:
    """Why a file SQLite would open beside ``p`` (its WAL, WAL index or rollback
    journal) must not be used: a link, or not a regular file; None when all
    are absent or regular files."""
    for suffix in SQLITE_COMPANIONS:
        side = p.with_name(p.name + suffix)
        if os.path.lexists(side):
            why = refusal(side)
            if why is not None:
                return f"{side}: {why}"
    return None


def schema_refusal(conn) -> str | None:
    """Why an SQLite file's own schema must not be used (None: it may): SQL
    stored in the file runs when it is read or written - a view on a read, a
    trigger on a write, a virtual table's module, a generated column - and
    can hang the reader or fill the disk. A cellsup file holds tables and
    indexes of plain columns only."""
    rows = conn.execute("SELECT type, name, coalesce(sql, '') FROM sqlite_master").fetchall()
    for kind, name, sql in rows:
        text = " ".join(sql.upper().split())
        if kind in ("view", "trigger"):
            return f"it holds a {kind} ('{name}'), SQL that would run when cellsup reads or writes it"
        if kind == "table" and (text.startswith("CREATE VIRTUAL") or "GENERATED ALWAYS" in text
                                or " AS (" in text):
            return f"its table '{name}' is computed by SQL (a virtual table or a generated column)"
        if kind == "table" and (_CHECK.search(text) or _DEFAULT_EXPRESSION.search(text)):
            return f"its table '{name}' checks or fills its rows with SQL (a CHECK or a DEFAULT expression)"
        if kind == "index" and sql and not _PLAIN_INDEX.fullmatch(text):
            return f"its index '{name}' is computed by SQL (an expression or a WHERE clause)"
    return None


# what cellsup's own schemas use: literal defaults, indexes on plain columns
_CHECK = re.compile(r"\bCHECK\s*\(")
_DEFAULT_EXPRESSION = re.compile(r"\bDEFAULT\s*\(")
_NAME = r'(?:"[^"]*"|`[^`]*`|\[[^\]]*\]|[A-Z_][A-Z0-9_$]*)'
_PLAIN_INDEX = re.compile(rf"CREATE (?:UNIQUE )?INDEX (?:IF NOT EXISTS )?{_NAME} ON {_NAME} ?\( ?{_NAME}(?: (?:ASC|DESC))?"
                          rf"(?: ?, ?{_NAME}(?: (?:ASC|DESC))?)* ?\)")


def _hardened(conn, p: Path, real: Path):
    """``conn`` once it is known to be the file ``p`` names, with no link beside
    it and nothing in its schema that would run (SQLite's trusted_schema off,
    too): else closed, and LinkedDatabase."""
    try:
        conn.execute("PRAGMA trusted_schema = OFF")
        opened = conn.execute("PRAGMA database_list").fetchone()[2]
        why = refusal(p) or _companion_refusal(p)
        if why is None and opened != str(real):
            why = f"a name SQLite resolved to {opened}"
        if why is None:
            why = schema_refusal(conn)
        if why is not None:
            raise LinkedDatabase(why)
    except BaseException:
        conn.close()
        raise
    return conn


#: the wall-clock seconds one statement on an SQLite file read as data may take
#: (from its execute to its last row): cellsup's own reads of its files are scans
#: and index lookups, linear in the file
STATEMENT_SECONDS = 60.0


def _budgeted_connection():
    """The class of connection :func:`connect_sqlite_readonly` makes (built
    once, on first use: sqlite3 is imported only where SQLite is used)."""
    global _BUDGETED
    if _BUDGETED is None:
        import sqlite3
        import time

        class Budgeted(sqlite3.Connection):
            """A connection whose statements each have a time budget: SQLite's
            progress handler, called every few thousand steps of its virtual
            machine, interrupts a statement past its deadline, and
            :attr:`over_budget` says that this is why it stopped."""

            seconds = STATEMENT_SECONDS
            over_budget = False
            _deadline = float("inf")

            def _tick(self) -> int:
                if time.monotonic() > self._deadline:
                    self.over_budget = True
                    return 1   # SQLite stops the statement: OperationalError "interrupted"
                return 0

            def arm(self, seconds: float) -> None:
                self.seconds = seconds
                self.set_progress_handler(self._tick, 10_000)

            def execute(self, *args, **kwargs):
                self._deadline, self.over_budget = time.monotonic() + self.seconds, False
                return super().execute(*args, **kwargs)

            def executescript(self, *args, **kwargs):
                self._deadline, self.over_budget = time.monotonic() + self.seconds, False
                return super().executescript(*args, **kwargs)

        _BUDGETED = Budgeted
    return _BUDGETED


_BUDGETED = None


def connect_sqlite_readonly(path: str | os.PathLike, *, timeout: float = 10.0,
                            statement_seconds: float = STATEMENT_SECONDS):
    """A read-only SQLite connection to the regular file ``path``, checked as
    :func:`connect_sqlite` checks one (the name quoted in SQLite's URI: a
    ``?`` or ``#`` in it cannot change the open's mode). Each statement on it
    may take ``statement_seconds`` (``over_budget`` is set on the connection
    when SQLite was interrupted for that: ``sqlite3.OperationalError``)."""
    import sqlite3
    from urllib.parse import quote

    p = Path(path)
    why = refusal(p) or _companion_refusal(p)
    if why is not None:
        raise LinkedDatabase(why)
    real = Path(os.path.realpath(p.parent)) / p.name
    conn = sqlite3.connect(f"file:{quote(str(real))}?mode=ro", uri=True, timeout=timeout,
                           factory=_budgeted_connection())
    conn.arm(statement_seconds)
    return _hardened(conn, p, real)


def connect_sqlite(path: str | os.PathLike, *, create: bool = True, timeout: float = 10.0):
    """An SQLite connection to the regular file ``path``, never through a link.

    Checking the name first and then connecting leaves a moment in which a link can
    be planted there, and SQLite follows links. So the file is created, when
    ``create`` and it is missing, by an exclusive open that refuses links, then
    opened without SQLite's create flag; the name SQLite resolved is compared with
    the file's own before anything is read or written. Raises :class:`LinkedDatabase`
    when the name is a link (nothing is created or written where it leads), when
    a file SQLite opens beside it by name (``-wal``, ``-shm``, ``-journal``) is a
    link or not a regular file, or when the file's schema holds SQL that would
    run (:func:`schema_refusal`); ``sqlite3.Error``/``OSError`` for the rest.
    """
    import sqlite3
    from urllib.parse import quote

    p = Path(path)
    why = refusal(p) or _companion_refusal(p)   # (before anything is created)
    if why is not None:
        raise LinkedDatabase(why)
    for _attempt in range(3 if create else 0):
        try:
            os.close(os.open(p, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0), 0o644))
            break
        except FileExistsError:   # there already: a regular file, or a link planted just now
            why = refusal(p)
            if why is not None:
                raise LinkedDatabase(why) from None
            if os.path.lexists(p):
                break
    real = Path(os.path.realpath(p.parent)) / p.name
    conn = sqlite3.connect(f"file:{quote(str(real))}?mode=rw", uri=True, timeout=timeout, isolation_level=None)
    return _hardened(conn, p, real)
