"""The journal's SQLite format and its row reads: the schema, the error type, JSON cleaning.

The lowest module of :mod:`engine.journal`: :mod:`.store` writes with it,
:mod:`.explain` reads with it, and the campaign scorer opens a journal
read-only through :func:`open_readonly` and reads the ground truth with
:func:`read_truth`.
"""
from __future__ import annotations

import json
import math
import sqlite3
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from kb.errors import InputError

__all__ = ["JournalError", "SCHEMA_VERSION", "open_readonly", "read_truth"]

SCHEMA_VERSION = 1

_SCHEMA = """
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS runs (
    id INTEGER PRIMARY KEY, started REAL NOT NULL, finished REAL, plan TEXT, seed INTEGER,
    status TEXT NOT NULL DEFAULT 'running', data TEXT NOT NULL DEFAULT '{}');
CREATE TABLE IF NOT EXISTS events (
    id INTEGER PRIMARY KEY, run INTEGER REFERENCES runs(id), time REAL NOT NULL,
    kind TEXT NOT NULL, node TEXT, episode TEXT, data TEXT NOT NULL DEFAULT '{}');
CREATE INDEX IF NOT EXISTS events_episode ON events(run, episode);
CREATE TABLE IF NOT EXISTS traces (
    id INTEGER PRIMARY KEY, event INTEGER NOT NULL REFERENCES events(id), run INTEGER,
    episode TEXT, node TEXT, operation TEXT, n_samples INTEGER, channels TEXT,
    trace TEXT NOT NULL, band_low TEXT, band_high TEXT, band_mean TEXT);
CREATE TABLE IF NOT EXISTS deviations (
    id INTEGER PRIMARY KEY, event INTEGER NOT NULL REFERENCES events(id), run INTEGER,
    episode TEXT, node TEXT, operation TEXT, channel TEXT, sample INTEGER,
    value REAL, low REAL, high REAL, amount REAL, data TEXT NOT NULL DEFAULT '{}');
CREATE TABLE IF NOT EXISTS firings (
    id INTEGER PRIMARY KEY, event INTEGER NOT NULL REFERENCES events(id), run INTEGER,
    episode TEXT, seq INTEGER, rule TEXT NOT NULL, matched TEXT NOT NULL, asserted TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS diagnoses (
    id INTEGER PRIMARY KEY, event INTEGER NOT NULL REFERENCES events(id), run INTEGER,
    episode TEXT, node TEXT, failure TEXT, family TEXT, level INTEGER, source TEXT,
    summary TEXT, data TEXT NOT NULL DEFAULT '{}');
CREATE TABLE IF NOT EXISTS recoveries (
    id INTEGER PRIMARY KEY, event INTEGER NOT NULL REFERENCES events(id), run INTEGER,
    episode TEXT, node TEXT, strategy TEXT, reason TEXT, priority REAL, attempt INTEGER,
    outcome TEXT, data TEXT NOT NULL DEFAULT '{}');
CREATE TABLE IF NOT EXISTS truth (
    id INTEGER PRIMARY KEY, run INTEGER REFERENCES runs(id), seq INTEGER NOT NULL, node TEXT NOT NULL,
    operation TEXT, attempt INTEGER, in_recovery INTEGER NOT NULL DEFAULT 0,
    failure INTEGER NOT NULL, label TEXT, failure_type TEXT, cause TEXT,
    event INTEGER REFERENCES events(id), link TEXT, first_event INTEGER, last_event INTEGER,
    data TEXT NOT NULL DEFAULT '{}');
CREATE INDEX IF NOT EXISTS truth_run ON truth(run, seq);
"""


class JournalError(InputError):
    """The journal file is missing, not a journal, or has no such event (JN1xx)."""


#: the longest JSON text of one journal column that is read, in characters
MAX_JSON = 64 << 20


class Damaged(ValueError):
    """A journal column that does not hold what cellsup writes there."""


def _json(text, kind: type | None = dict):
    """The JSON of one journal column, checked: at most :data:`MAX_JSON`
    characters, nested no deeper than Python's JSON reader goes, and a
    ``kind`` (None: any) where cellsup writes one; :class:`Damaged` else (a
    journal made or changed by someone else may hold anything)."""
    if not isinstance(text, str) or len(text) > MAX_JSON:
        raise Damaged(f"a column holds {type(text).__name__} data of {len(text) if text else 0} characters, "
                      "not the JSON cellsup writes")
    try:
        value = json.loads(text)
    except (ValueError, RecursionError) as exc:
        raise Damaged(f"a column holds text that is not JSON cellsup can read ({type(exc).__name__})") from None
    if kind is not None and not isinstance(value, kind):
        raise Damaged(f"a column holds a JSON {type(value).__name__} where cellsup writes a {kind.__name__}")
    return value


def damaged(exc: Damaged, path) -> JournalError:
    """The JN107 error of a damaged journal."""
    return JournalError(f"damaged journal: {exc}", path=str(path), code="JN107")


_PLAIN = (str, int, bool, type(None))


def _clean(value: Any) -> Any:
    """JSON-safe copy: numpy scalars/arrays to Python, NaN/inf to strings."""
    t = type(value)
    # the common plain types first, without the generic checks below (a failure's
    # records hold thousands of small values)
    if t is str or t is int or t is bool or value is None:
        return value
    if t is float:
        return value if math.isfinite(value) else str(value)
    if t is dict:
        return {str(k): _clean(v) for k, v in value.items()}
    if t is list or t is tuple:
        return _clean_list(value)
    kind = getattr(getattr(value, "dtype", None), "kind", None)
    if kind in ("b", "i", "u") or (kind == "f" and bool(np.isfinite(value).all())):
        return value.tolist()   # plain Python numbers already: nothing to clean (a trace's T×6 samples)
    if hasattr(value, "tolist"):
        value = value.tolist()
    if isinstance(value, float):
        return value if math.isfinite(value) else str(value)
    if isinstance(value, Mapping):
        return {str(k): _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return _clean_list(value)
    if isinstance(value, (set, frozenset)):
        return [_clean(v) for v in value]
    if isinstance(value, (str, int, bool)) or value is None:
        return value
    return str(value)


def _clean_list(value: list | tuple) -> list:
    if all(type(v) in _PLAIN or (type(v) is float and math.isfinite(v)) for v in value):
        return list(value)
    return [_clean(v) for v in value]


def _dumps(value: Any) -> str:
    return json.dumps(_clean(value), sort_keys=True)


def _num(value: Any) -> float | None:
    if value is None:
        return None
    try:
        return float(value)
    except (TypeError, ValueError):
        return None



# ------------------------------------------------------------------ row reads

_EVENT_COLUMNS = "id, run, time, kind, node, episode, data"


def _event(r: tuple) -> dict:
    """An ``events`` row (selected as ``_EVENT_COLUMNS``) as a dict."""
    return {"id": r[0], "run": r[1], "time": r[2], "kind": r[3], "node": r[4], "episode": r[5],
            "data": _json(r[6])}


def _events(db: sqlite3.Connection, *, run: int | None = None, kind: str | None = None,
            episode: str | None = None) -> list[dict]:
    q, args = f"SELECT {_EVENT_COLUMNS} FROM events WHERE 1=1", []
    if run is not None:
        q += " AND run=?"
        args.append(run)
    if kind is not None:
        q += " AND kind=?"
        args.append(kind)
    if episode is not None:
        q += " AND episode=?"
        args.append(episode)
    return [_event(r) for r in db.execute(q + " ORDER BY id", args).fetchall()]


def open_readonly(path: str | Path) -> sqlite3.Connection:
    """Open a journal file read-only; :class:`JournalError` JN100 (no file) or JN101 (not a journal)."""
    p = Path(path)
    if not p.is_file():
        raise JournalError("no journal here (run `cellsup run` or `cellsup demo` first)",
                           path=str(p), code="JN100")
    from kb.fileio import LinkedDatabase, connect_sqlite_readonly

    try:
        # (never through a link; a view or trigger stored in the file would run on a read)
        db = connect_sqlite_readonly(p, timeout=10.0)
    except LinkedDatabase as exc:
        raise JournalError(f"{exc.why}: refused, the journal is not read through it", path=str(p),
                           code="JN106") from None
    except sqlite3.DatabaseError as exc:
        raise JournalError(f"not a cellsup journal: {exc}", path=str(p), code="JN101") from None
    try:
        db.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone()
    except sqlite3.DatabaseError as exc:
        db.close()
        raise JournalError(f"not a cellsup journal: {exc}", path=str(p), code="JN101") from None
    return db



_TRUTH_COLUMNS = ("id", "run", "seq", "node", "operation", "attempt", "in_recovery", "failure", "label",
                  "failure_type", "cause", "event", "link", "first_event", "last_event", "data")


def read_truth(db: sqlite3.Connection, *, run: int | None = None) -> list[dict]:
    """The ``truth`` rows of an open journal (one per node run), by run and order; [] for an older journal."""
    q, args = f"SELECT {', '.join(_TRUTH_COLUMNS)} FROM truth", []
    if run is not None:
        q += " WHERE run IS ?"
        args.append(run)
    try:
        rows = db.execute(q + " ORDER BY run, seq", args).fetchall()
    except sqlite3.OperationalError:
        return []       # a journal written before ground truth was recorded
    out = []
    for r in rows:
        d = dict(zip(_TRUTH_COLUMNS, r))
        d["in_recovery"], d["failure"] = bool(d["in_recovery"]), bool(d["failure"])
        d.update(_json(d.pop("data")))
        out.append(d)
    return out

