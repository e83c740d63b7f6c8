"""The example store: classified training examples in one SQLite file.

The training loop (``cellsup train``) appends one example per provoked or
nominal run; ``cellsup learn store.db`` reads them back as a
:class:`~learning.dataset.Dataset`. The file is in WAL mode with a busy timeout,
so a reader (``cellsup dataset info``) can look while training writes; each
example is written in its own transaction, so an interrupted training run
loses at most the example in flight.

The schema is versioned (table ``schema_version``); opening an older file
migrates it in place, in one transaction. Version history:

1. ``examples(id, operation, label, window BLOB, created)``: the 15×6 window only.
2. adds ``attributes`` (JSON), ``window_shape``, ``trace`` + ``trace_shape``
   (the full trace), ``source``, ``seed``, ``meta`` (JSON).

Arrays are stored as little-endian float64 bytes with their shape as text
(``"15,6"``).

>>> import tempfile, pathlib, numpy as np
>>> db = pathlib.Path(tempfile.mkdtemp()) / "ex.db"
>>> with ExampleStore(db) as store:
...     _ = store.add(Example("approach-ungrasp", "normal", {"behavior": "normal"}, np.zeros((15, 6))))
...     store.info()["n_examples"]
1
"""
from __future__ import annotations

import contextlib
import json
import logging
import math
import sqlite3
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from kb.fileio import STATEMENT_SECONDS, LinkedDatabase, connect_sqlite, connect_sqlite_readonly
from learning.dataset import Dataset
from learning.errors import DataError

__all__ = ["Example", "ExampleStore", "SCHEMA_VERSION"]

log = logging.getLogger(__name__)

SCHEMA_VERSION = 2
BUSY_TIMEOUT_MS = 10_000

_SCHEMA_V2 = """
CREATE TABLE IF NOT EXISTS schema_version (version INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS examples (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    operation TEXT NOT NULL,
    label TEXT NOT NULL,
    attributes TEXT NOT NULL DEFAULT '{}',
    window BLOB NOT NULL,
    window_shape TEXT NOT NULL DEFAULT '15,6',
    trace BLOB,
    trace_shape TEXT,
    source TEXT NOT NULL DEFAULT '',
    seed INTEGER,
    meta TEXT NOT NULL DEFAULT '{}',
    created TEXT NOT NULL
);
CREATE INDEX IF NOT EXISTS examples_operation ON examples(operation, label);
"""


def _migrate_1_to_2(conn: sqlite3.Connection) -> None:
    # v1 stored only the 15x6 window; the new columns get neutral defaults.
    for ddl in (
        "ALTER TABLE examples ADD COLUMN attributes TEXT NOT NULL DEFAULT '{}'",
        "ALTER TABLE examples ADD COLUMN window_shape TEXT NOT NULL DEFAULT '15,6'",
        "ALTER TABLE examples ADD COLUMN trace BLOB",
        "ALTER TABLE examples ADD COLUMN trace_shape TEXT",
        "ALTER TABLE examples ADD COLUMN source TEXT NOT NULL DEFAULT ''",
        "ALTER TABLE examples ADD COLUMN seed INTEGER",
        "ALTER TABLE examples ADD COLUMN meta TEXT NOT NULL DEFAULT '{}'",
        "CREATE INDEX IF NOT EXISTS examples_operation ON examples(operation, label)",
    ):
        conn.execute(ddl)


#: from-version -> function that upgrades the schema by one version
MIGRATIONS = {1: _migrate_1_to_2}
#: from-version -> the temporary views that show a store opened read-only as the current schema
READ_AS_CURRENT = {1: (
    "CREATE TEMP VIEW examples AS SELECT id, operation, label, '{}' AS attributes, window, '15,6' AS window_shape,"
    " NULL AS trace, NULL AS trace_shape, '' AS source, NULL AS seed, '{}' AS meta, created FROM main.examples",
    f"CREATE TEMP VIEW schema_version AS SELECT {SCHEMA_VERSION} AS version")}


@dataclass
class Example:
    """One classified example: the 15×6 window around the event, optionally the full trace."""

    operation: str
    label: str
    attributes: dict[str, str] = field(default_factory=dict)
    window: np.ndarray = field(default_factory=lambda: np.zeros((15, 6)))
    trace: np.ndarray | None = None
    source: str = ""
    seed: int | None = None
    meta: dict[str, Any] = field(default_factory=dict)
    id: int | None = None
    created: str | None = None


_INSERT = ("INSERT INTO examples(operation, label, attributes, window, window_shape, trace, trace_shape,"
           " source, seed, meta, created) VALUES (?,?,?,?,?,?,?,?,?,?,?)")


def _pack(arr: np.ndarray) -> tuple[bytes, str]:
    a = np.ascontiguousarray(arr, dtype="<f8")
    return a.tobytes(), ",".join(str(d) for d in a.shape)


def _unpack(blob: bytes | None, shape: str | None) -> np.ndarray | None:
    if blob is None:
        return None
    dims = tuple(int(d) for d in shape.split(",")) if shape else (-1, 6)
    return np.frombuffer(blob, dtype="<f8").reshape(dims).copy()


def _busy(exc: sqlite3.Error) -> bool:
    """Whether SQLite refused because another program holds the file."""
    return "locked" in str(exc) or "busy" in str(exc)


def _store_error(exc: sqlite3.Error, where: str) -> DataError:
    """The DataError a user sees for what SQLite said about the store file."""
    text = str(exc)
    if "interrupted" in text:   # the read-only connection's statement budget (SQL stored in the file?)
        return DataError(f"a statement on the example store took more than its time budget of "
                         f"{STATEMENT_SECONDS:g} s: refused", path=where, code="LD207")
    if _busy(exc):
        return DataError(f"the example store is locked by another program (waited {BUSY_TIMEOUT_MS / 1000:g} s): "
                         f"{text}", path=where, code="LD201")
    if "readonly" in text or "read-only" in text:
        return DataError(f"cannot write to the example store: {text}", path=where, code="LD201")
    if "unable to open" in text:
        return DataError(f"cannot open the example store: {text}", path=where, code="LD101")
    if "malformed" in text or "not a database" in text or "encrypted" in text:
        return DataError(f"not an example store, or a damaged one: {text}", path=where, code="LD201")
    return DataError(f"example store error: {text}", path=where, code="LD201")


def _json_scalar(value):
    # numpy scalars in meta (an episode counter, a measured time) as the plain number
    if isinstance(value, np.generic) and np.ndim(value) == 0:
        return value.item()
    raise TypeError(f"Object of type {type(value).__name__} is not JSON serializable")


class ExampleStore:
    """SQLite store of :class:`Example` rows (see the module docstring).

    ``create=False`` refuses a missing file (LD101) instead of creating it, and
    an empty one (LD201) instead of writing a schema into it, and opens it read-only (an old
    schema read through temporary views; each statement has a time budget, LD207 past it). Raises
    :class:`DataError` LD201 (not a store, a damaged one, or locked by another
    program past the busy timeout; also from reads and writes later), LD202
    (newer schema). :meth:`dataset` without an operation refuses a store of
    several operations (LD204).
    """

    def __init__(self, path: str | Path, create: bool = True) -> None:
        self.path = Path(path)
        where = str(self.path)
        if not create and not self.path.is_file():
            raise DataError("no such example store", path=where, code="LD101")
        if create and not self.path.exists() and not self.path.parent.is_dir():
            raise DataError(f"cannot create the example store: folder {self.path.parent} does not exist",
                            path=where, code="LD101")
        self._create = create
        self._conn = None
        try:
            # SQLite would create or rewrite a database wherever a link planted under the name
            # leads, even one planted after a check of the name
            if create:
                self._conn = connect_sqlite(self.path, create=create, timeout=BUSY_TIMEOUT_MS / 1000)
            else:   # a store read as data: never written (no WAL switch, no migration in place)
                self._conn = connect_sqlite_readonly(self.path, timeout=BUSY_TIMEOUT_MS / 1000)
            self._conn.execute(f"PRAGMA busy_timeout = {BUSY_TIMEOUT_MS}")
            self._open_schema()
        except LinkedDatabase as exc:
            raise DataError(f"{exc.why}: refused, the example store is not opened through it", path=where,
                            code="LD206") from None
        except sqlite3.Error as exc:
            self._close_quietly()
            raise _store_error(exc, where) from None
        except DataError:
            self._close_quietly()
            raise

    @contextlib.contextmanager
    def _sqlite(self):
        """SQLite's errors (locked, damaged, read-only) as a DataError on this store."""
        try:
            yield
        except sqlite3.Error as exc:
            raise _store_error(exc, str(self.path)) from None

    # -- schema
    def _wal(self) -> None:
        """Switch to WAL mode. Two programs creating one store at once can find
        the switch refused at once ("database is locked"): SQLite's busy handler
        does not wait for it. Try again until the busy timeout has passed."""
        deadline = time.monotonic() + BUSY_TIMEOUT_MS / 1000
        while True:
            try:
                self._conn.execute("PRAGMA journal_mode = WAL")
                return
            except sqlite3.OperationalError as exc:
                if not _busy(exc) or time.monotonic() > deadline:
                    raise
                time.sleep(0.02)

    def _open_schema(self) -> None:
        conn = self._conn
        # Look before writing anything: reading an empty or foreign file must not
        # turn it into a store (nor switch its journal mode).
        tables = self._tables()
        if not tables and not self._create:
            raise DataError("an empty SQLite file, not an example store", path=str(self.path), code="LD201")
        if tables and ("schema_version" not in tables or "examples" not in tables):
            raise DataError("SQLite file without the example-store tables", path=str(self.path), code="LD201")
        if tables and self._version() > SCHEMA_VERSION:
            self._newer(self._version())
        if not self._create:
            if self._version() < SCHEMA_VERSION:
                self._migrated_copy()
            return
        self._wal()
        if tables and self._version() == SCHEMA_VERSION:
            return
        with self._transaction():
            # Decide again under the write lock: another program may have created
            # or migrated the store since we looked.
            tables = self._tables()
            if not tables:
                for stmt in _SCHEMA_V2.split(";"):
                    if stmt.strip():
                        conn.execute(stmt)
                conn.execute("INSERT INTO schema_version(version) VALUES (?)", (SCHEMA_VERSION,))
                return
            version = self._version()
            if version > SCHEMA_VERSION:
                self._newer(version)
            for v in range(version, SCHEMA_VERSION):
                MIGRATIONS[v](conn)
                log.info("migrated example store %s from schema %d to %d", self.path, v, v + 1)
            if version < SCHEMA_VERSION:
                conn.execute("DELETE FROM schema_version")
                conn.execute("INSERT INTO schema_version(version) VALUES (?)", (SCHEMA_VERSION,))

    def _migrated_copy(self) -> None:
        """Read an old-schema store opened read-only as the current schema, through
        temporary views over its own tables (nothing copied, nothing written)."""
        for sql in READ_AS_CURRENT[self._version()]:
            self._conn.execute(sql)

    def _tables(self) -> set[str]:
        return {r[0] for r in self._conn.execute("SELECT name FROM sqlite_master WHERE type='table'")}

    def _version(self) -> int:
        row = self._conn.execute("SELECT MAX(version) FROM schema_version").fetchone()
        if not row or row[0] is None:
            return 1  # the first files wrote no version row
        version = row[0]
        if isinstance(version, bool) or not isinstance(version, int) or version < 1:
            raise DataError(f"store schema version {version!r} is not a version cellsup knows (1 to {SCHEMA_VERSION})",
                            path=str(self.path), code="LD201")
        return version

    def _newer(self, version: int) -> None:
        raise DataError(f"store schema version {version} is newer than this cellsup knows ({SCHEMA_VERSION})",
                        path=str(self.path), code="LD202")

    def _transaction(self):
        store = self
        if not self._create:
            raise DataError("the example store was opened to be read: nothing is written to it",
                            path=str(self.path), code="LD201")

        class _Tx:
            def __enter__(self):
                store._conn.execute("BEGIN IMMEDIATE")

            def __exit__(self, exc_type, exc, tb):
                if exc_type is None:
                    try:
                        store._conn.execute("COMMIT")
                        return False
                    except sqlite3.Error:
                        # a failed COMMIT leaves the transaction open: end it, so the
                        # next add() does not meet "transaction within a transaction"
                        if store._conn.in_transaction:
                            store._conn.execute("ROLLBACK")
                        raise
                if store._conn.in_transaction:
                    store._conn.execute("ROLLBACK")
                return False

        return _Tx()

    @property
    def schema_version(self) -> int:
        with self._sqlite():
            return self._version()

    # -- writing
    def add(self, example: Example) -> int:
        """Append ``example`` in its own transaction; returns its row id."""
        row = self._row(example)
        with self._sqlite(), self._transaction():
            cur = self._conn.execute(_INSERT, row)
        return int(cur.lastrowid)

    def add_many(self, examples) -> list[int]:
        """Append all ``examples`` in one transaction (an import: all or nothing)."""
        rows = [self._row(e) for e in examples]  # validate everything before writing anything
        ids = []
        with self._sqlite(), self._transaction():
            for row in rows:
                ids.append(int(self._conn.execute(_INSERT, row).lastrowid))
        return ids

    def _row(self, example: Example) -> tuple:
        where = str(self.path)
        if not isinstance(example.operation, str) or not example.operation:
            raise DataError("example needs an operation name", path=where, code="LD203")
        if not isinstance(example.label, str) or not example.label:
            raise DataError("example needs a non-empty label", path=where, code="LD203")
        window = np.asarray(example.window, dtype=np.float64)
        if window.size == 0 and "features" in (example.meta or {}):
            window = window.reshape(0, 6)  # a paper-format example: feature vector only, in meta
            self._check_features(example.meta)
        elif window.ndim != 2 or window.shape[1] != 6 or window.shape[0] == 0:
            raise DataError(f"window must have shape (T, 6), got {window.shape}", path=where, code="LD203")
        if not np.all(np.isfinite(window)):
            raise DataError("window holds NaN or infinite values", path=where, code="LD203")
        trace_blob = trace_shape = None
        if example.trace is not None:
            trace = np.asarray(example.trace, dtype=np.float64)
            if trace.ndim != 2 or trace.shape[1] != 6:
                raise DataError(f"trace must have shape (T, 6), got {trace.shape}", path=where, code="LD203")
            trace_blob, trace_shape = _pack(trace)
        seed = example.seed
        if seed is not None:
            # sqlite3 binds a numpy integer through the buffer protocol, as an
            # 8-byte BLOB that reads back as bytes: store the plain int
            if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, (int, np.integer)):
                raise DataError(f"seed must be an integer, got {seed!r}", path=where, code="LD203")
            seed = int(seed)
        attrs = {str(k): str(v) for k, v in (example.attributes or {}).items()}
        try:
            meta = json.dumps(example.meta or {}, sort_keys=True, default=_json_scalar)
        except TypeError as exc:
            raise DataError(f"meta is not JSON-serialisable: {exc}", path=where, code="LD203") from None
        wblob, wshape = _pack(window)
        created = example.created or time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
        return (example.operation, example.label, json.dumps(attrs, sort_keys=True), wblob, wshape,
                trace_blob, trace_shape, example.source or "", seed, meta, created)

    def _check_features(self, meta: dict) -> None:
        where = str(self.path)
        feats, names = meta.get("features"), meta.get("feature_names")
        if not isinstance(feats, (list, tuple)) or not all(
                isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in feats):
            raise DataError("meta 'features' must be a list of finite numbers", path=where, code="LD203")
        if names is not None and (not isinstance(names, (list, tuple)) or len(names) != len(feats)):
            raise DataError(f"meta 'feature_names' must name the {len(feats)} features", path=where, code="LD203")

    # -- reading
    def examples(self, operation: str | None = None) -> list[Example]:
        """All examples (of ``operation`` when given), in insertion order."""
        sql = ("SELECT id, operation, label, attributes, window, window_shape, trace, trace_shape,"
               " source, seed, meta, created FROM examples")
        args: tuple = ()
        if operation is not None:
            sql += " WHERE operation = ?"
            args = (operation,)
        with self._sqlite():
            found = self._conn.execute(sql + " ORDER BY id", args).fetchall()
        out = []
        for r in found:
            try:
                out.append(Example(
                    operation=r[1], label=r[2], attributes=json.loads(r[3] or "{}"),
                    window=_unpack(r[4], r[5]), trace=_unpack(r[6], r[7]), source=r[8] or "",
                    seed=r[9], meta=json.loads(r[10] or "{}"), id=r[0], created=r[11],
                ))
            except (ValueError, TypeError) as exc:  # JSONDecodeError is a ValueError
                # A row whose bytes or JSON do not match its shape: refuse it rather
                # than hand the learner a misread example.
                raise DataError(f"example {r[0]} is corrupt: {exc}", path=str(self.path), code="LD205") from None
        return out

    def dataset(self, operation: str | None = None) -> Dataset:
        """The windows of the examples (of ``operation``) as a :class:`Dataset`.

        Raises LD204 when there is none, LD203 when their window shapes differ.
        """
        rows = self.examples(operation)
        where = str(self.path)
        if not rows:
            what = f"operation '{operation}'" if operation else "any operation"
            ops = sorted(self.info()["operations"])
            raise DataError(f"no examples for {what} (operations here: {', '.join(ops) or 'none'})",
                            path=where, code="LD204")
        shapes = {r.window.shape for r in rows}
        if len(shapes) > 1:
            raise DataError(f"examples have different window shapes {sorted(shapes)}", path=where, code="LD203")
        ops = {r.operation for r in rows}
        if len(ops) > 1:
            # the operations have their own failure classes: one rule set over all
            # of them would be silently wrong
            counts = ", ".join(f"{op}: {n}" for op, n in sorted(self.info()["operations"].items()))
            raise DataError(f"the store holds examples of several operations ({counts}); choose one with "
                            "--operation", path=where, code="LD204")
        for r in rows:
            if not isinstance(r.attributes, dict) or not isinstance(r.meta, dict):
                raise DataError(f"example {r.id} is corrupt: its attributes or meta are not a JSON object",
                                path=where, code="LD205")
        if shapes == {(0, 6)}:
            # feature vectors imported from the paper's format, kept in meta
            names = rows[0].meta.get("feature_names")
            if any(r.meta.get("feature_names") != names for r in rows):
                raise DataError("examples have different feature names", path=where, code="LD203")
            for r in rows:
                try:
                    self._check_features(r.meta)
                except DataError as exc:
                    raise DataError(f"example {r.id} is corrupt: {exc.diagnostics[0].message}", path=where,
                                    code="LD205") from None
            widths = {len(r.meta["features"]) for r in rows}
            if len(widths) > 1:
                raise DataError(f"examples have feature vectors of different lengths {sorted(widths)}",
                                path=where, code="LD203")
            return Dataset(np.zeros((len(rows), 0, 6)), [r.label for r in rows],
                           [dict(r.attributes) for r in rows], where, operation or next(iter(ops)),
                           np.asarray([r.meta["features"] for r in rows], dtype=np.float64), names)
        return Dataset(
            np.stack([r.window for r in rows]),
            [r.label for r in rows],
            [dict(r.attributes) for r in rows],
            where,
            operation or next(iter(ops)),
        )

    def info(self) -> dict:
        """Summary: ``path``, ``schema_version``, ``n_examples``, ``operations``
        (count per operation) and ``classes`` (count per operation and label)."""
        classes: dict[str, dict[str, int]] = {}
        with self._sqlite():
            counted = self._conn.execute("SELECT operation, label, COUNT(*) FROM examples"
                                         " GROUP BY operation, label ORDER BY operation, label").fetchall()
        for op, label, n in counted:
            classes.setdefault(op, {})[label] = n
        return {
            "path": str(self.path),
            "schema_version": self.schema_version,
            "n_examples": sum(sum(c.values()) for c in classes.values()),
            "operations": {op: sum(c.values()) for op, c in classes.items()},
            "classes": classes,
        }

    def __len__(self) -> int:
        with self._sqlite():
            return int(self._conn.execute("SELECT COUNT(*) FROM examples").fetchone()[0])

    # -- lifecycle
    def _close_quietly(self) -> None:
        try:
            if self._conn is not None:
                self._conn.close()
        except Exception:  # noqa: BLE001 - closing after a failed open
            pass

    def close(self) -> None:
        self._conn.close()

    def __enter__(self) -> "ExampleStore":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
