"""The journal store: an append-only SQLite file of supervised runs (WAL, one transaction per event or batch).

The supervisor records what it dispatched, every trace, every deviation (which
channel, which sample, by how much), the rules that fired with the facts they
matched, the classification, the causal path, the recovery and the outcome.
Each :meth:`Journal.record` call is one transaction, so a reader (another
process running ``cellsup explain``) never sees half an event. The file is in
WAL mode so it can be read while a run writes it, with ``synchronous=NORMAL``:
every committed event survives the supervisor's process being killed; an OS
crash or a power loss can lose the last few commits (the file stays sound).
A :meth:`Journal.batch` commits several events together (the supervisor's
records of one failure, from its report to the recovery chosen).
"""
from __future__ import annotations

import json
import logging
import sqlite3
import time
from pathlib import Path
from typing import Any, Iterable, Mapping

from kb.fileio import LinkedDatabase, connect_sqlite
from kb.model import CHANNELS

from engine import guardian

from .explain import _explain
from .schema import _SCHEMA, SCHEMA_VERSION, Damaged, JournalError, _clean, _dumps, _events, _num, damaged

__all__ = ["Journal", "journal_batch", "journal_flush"]

log = logging.getLogger(__name__)


class Journal:
    """An append-only SQLite journal of supervised runs (WAL, one transaction per event).

    Use as a context manager, or call :meth:`close`.
    """

    def __init__(self, path: str | Path, *, firing_budget: int | None = None) -> None:
        self.path = Path(path)
        #: the bytes of firing records one run may journal (:data:`MAX_RUN_FIRING_BYTES`)
        self.firing_budget = MAX_RUN_FIRING_BYTES if firing_budget is None else int(firing_budget)
        self._spent: dict[int | None, int] = {}   # run -> bytes of firing records written
        self._full: set[int | None] = set()       # the runs whose firing budget is spent
        self.path.parent.mkdir(parents=True, exist_ok=True)
        try:
            # SQLite would create or write the database wherever a link planted under the
            # (default, fixed) name leads, even one planted after a check of the name
            self._db = connect_sqlite(self.path, timeout=10.0)
        except LinkedDatabase as exc:
            raise JournalError(f"{exc.why}: refused, the journal is not written through it (remove it, or give "
                               f"another --journal)", path=str(self.path), code="JN106") from None
        except sqlite3.Error as exc:
            raise JournalError(f"cannot open the journal: {exc}", path=str(self.path), code="JN101") from None
        try:
            self._open_schema()
        except sqlite3.Error as exc:
            self._db.close()
            raise JournalError(f"cannot open the journal: {exc}", path=str(self.path), code="JN101") from None
        except JournalError:
            self._db.close()
            raise
        self._t0 = time.monotonic()
        self._batch: bool | None = None   # None: no batch; False: a batch, nothing written yet; True: written
        self._pending: list[tuple] = []    # a batch's event details, written at its commit

    def _open_schema(self) -> None:
        """WAL mode and the journal's tables (made when new); JN102 for another schema version."""
        self._db.execute("PRAGMA journal_mode=WAL")
        # In WAL mode, synchronous=NORMAL writes each commit to the WAL file without
        # waiting for the disk: a killed process (SIGKILL, a crash of CLIPS's C code)
        # loses no committed event, since the OS holds what was written; only an OS
        # crash or power loss can lose the last commits (never corrupt the file). FULL
        # waited for an fsync per event, 2 to 15 ms each, on the supervisor's path.
        self._db.execute("PRAGMA synchronous=NORMAL")
        self._db.execute("PRAGMA busy_timeout=10000")
        self._db.execute("PRAGMA foreign_keys=ON")
        # executescript commits by itself; run it outside an explicit transaction.
        self._db.executescript(_SCHEMA)
        row = self._db.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone()
        if row is None:
            self._db.execute("INSERT INTO meta VALUES ('schema_version', ?)", (str(SCHEMA_VERSION),))
        elif int(row[0]) != SCHEMA_VERSION:
            raise JournalError(f"journal schema version {row[0]}, this cellsup reads {SCHEMA_VERSION}",
                               path=str(self.path), code="JN102")

    # -- plumbing
    def _tx(self):
        """One event's transaction; inside :meth:`batch`, a savepoint of the batch's transaction
        (an event that fails is undone alone, the batch's earlier events are kept)."""
        journal = self
        db = self._db

        class _T:
            def __enter__(self_inner):
                if journal._batch is None:
                    db.execute("BEGIN IMMEDIATE")
                    return
                journal._begin_batch()
                db.execute("SAVEPOINT journal_event")

            def __exit__(self_inner, et, ev, tb):
                if journal._batch is None:
                    db.execute("COMMIT" if et is None else "ROLLBACK")
                else:
                    if et is not None:
                        db.execute("ROLLBACK TO journal_event")
                    db.execute("RELEASE journal_event")
                return False
        return _T()

    def batch(self):
        """A context in which events are recorded (ids given, rows written) but committed
        together: at :meth:`flush` or when the context ends, whichever comes first. Until
        then a reader in another process does not see them, and a supervisor process killed
        in between loses them. Events recorded after :meth:`flush` commit one by one again."""
        journal = self

        class _B:
            def __enter__(self_inner):
                if journal._batch is None:
                    journal._batch = False
                    self_inner.mine = True
                else:   # a batch already open: this one is part of it
                    self_inner.mine = False
                return journal

            def __exit__(self_inner, et, ev, tb):
                if self_inner.mine:
                    journal.flush()
                return False
        return _B()

    def flush(self) -> None:
        """Commit the events recorded in the open :meth:`batch` now, and end the batch."""
        started, self._batch = self._batch, None
        if not started:
            return
        try:
            self._write_pending()
        except BaseException:
            self._pending = []
            self._db.execute("ROLLBACK")
            raise
        self._db.execute("COMMIT")

    def close(self) -> None:
        if self._db is not None:
            self.flush()
            # Back to a rollback journal: the WAL is checkpointed into the file
            # and the -wal/-shm files go, so journal.db is one self-contained
            # file and read-only readers (explain) create none. Refused while
            # another connection has the file open; that one finishes the job.
            try:
                self._db.execute("PRAGMA journal_mode=DELETE")
            except sqlite3.OperationalError:
                pass
            self._db.close()
            self._db = None  # type: ignore[assignment]

    def __enter__(self) -> "Journal":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- writing
    def start_run(self, plan: str, *, seed: int | None = None, **data: Any) -> int:
        """Open a run and return its id."""
        with self._tx():
            cur = self._db.execute("INSERT INTO runs (started, plan, seed, data) VALUES (?,?,?,?)",
                                   (time.time(), plan, seed, _dumps(data)))
            run = int(cur.lastrowid)
            self._db.execute("INSERT INTO events (run, time, kind, data) VALUES (?,?,?,?)",
                             (run, time.time(), "run-started", _dumps({"plan": plan, "seed": seed, **data})))
        # a guardian, if any, closes this run should the process die before it ends
        guardian.note_journal_run(str(self.path.resolve()), run, open_=True)
        return run

    def finish_run(self, run: int, status: str, **data: Any) -> None:
        """Close a run with its final status (``succeeded``, ``recovered``, ``escalated`` ...)."""
        with self._tx():
            self._db.execute("UPDATE runs SET finished=?, status=? WHERE id=?", (time.time(), status, run))
            self._db.execute("INSERT INTO events (run, time, kind, data) VALUES (?,?,?,?)",
                             (run, time.time(), "run-finished", _dumps({"status": status, **data})))
        guardian.note_journal_run(str(self.path.resolve()), run, open_=False)

    def record(
        self,
        kind: str,
        *,
        run: int | None = None,
        node: str | None = None,
        episode: str | None = None,
        trace: Mapping[str, Any] | None = None,
        deviation: Mapping[str, Any] | None = None,
        firings: Iterable[Any] | None = None,
        diagnosis: Mapping[str, Any] | None = None,
        recovery: Mapping[str, Any] | None = None,
        **data: Any,
    ) -> int:
        """Record one event and its details in one transaction; returns the event id.

        ``trace``: ``{"operation", "trace" (T×6), "band_low", "band_high", "band_mean"}``;
        ``deviation``: ``{"operation", "channel", "sample", "value", "low", "high", "amount"}``;
        ``firings``: engine ``Firing`` objects or dicts ``{"rule", "matched", "asserted"}``;
        ``diagnosis``: ``{"failure", "family", "level", "source", "summary", ...}``;
        ``recovery``: ``{"strategy", "reason", "priority", "attempt", "outcome", ...}``.
        """
        # what rules conclude (a diagnosis's attributes, its summary) is cut as a firing's facts are
        row = (run, time.time(), kind, node, episode, _dumps(_cut(data)))
        details = (run, node, episode, dict(trace) if trace is not None else None,
                   dict(deviation) if deviation is not None else None,
                   [_firing(f) for f in firings] if firings is not None else None,
                   _cut(dict(diagnosis)) if diagnosis is not None else None,
                   _cut(dict(recovery)) if recovery is not None else None)
        if self._batch is None:
            with self._tx():
                ev = self._insert_event(row)
                self._details(ev, *details)
        else:
            # In a batch the event's row is its only statement until the commit (its details
            # are written then, in this order), and one statement is undone by itself when it
            # fails: no savepoint of its own is needed.
            self._begin_batch()
            ev = self._insert_event(row)
            self._pending.append((ev, *details))
        log.debug("journal event %d %s node=%s episode=%s", ev, kind, node, episode)
        return ev

    def _begin_batch(self) -> None:
        """Inside :meth:`batch`: its transaction, begun at its first write."""
        if not self._batch:
            self._db.execute("BEGIN IMMEDIATE")
            self._batch = True

    def _insert_event(self, row: tuple) -> int:
        cur = self._db.execute("INSERT INTO events (run, time, kind, node, episode, data) VALUES (?,?,?,?,?,?)", row)
        return int(cur.lastrowid)

    def _write_pending(self) -> None:
        pending, self._pending = self._pending, []
        for details in pending:
            self._details(*details)

    def _details(self, ev: int, run: int | None, node: str | None, episode: str | None, trace, deviation,
                 firings, diagnosis, recovery) -> None:
        """The rows of event ``ev``'s trace, deviation, firings, diagnosis and recovery."""
        if trace is not None:
            tr = _clean(trace.get("trace"))
            self._db.execute(
                "INSERT INTO traces (event, run, episode, node, operation, n_samples, channels, trace,"
                " band_low, band_high, band_mean) VALUES (?,?,?,?,?,?,?,?,?,?,?)",
                (ev, run, episode, node, trace.get("operation"), len(tr or []),
                 _dumps(trace.get("channels", CHANNELS)), json.dumps(tr),
                 _dumps(trace.get("band_low")), _dumps(trace.get("band_high")),
                 _dumps(trace.get("band_mean"))))
        if deviation is not None:
            d = dict(deviation)
            self._db.execute(
                "INSERT INTO deviations (event, run, episode, node, operation, channel, sample, value,"
                " low, high, amount, data) VALUES (?,?,?,?,?,?,?,?,?,?,?,?)",
                (ev, run, episode, node, d.pop("operation", None), _clean(d.pop("channel", None)),
                 d.pop("sample", None), _num(d.pop("value", None)), _num(d.pop("low", None)),
                 _num(d.pop("high", None)), _num(d.pop("amount", None)), _dumps(d)))
        if firings:
            self._firings(ev, run, episode, list(firings))
        if diagnosis is not None:
            d = dict(diagnosis)
            self._db.execute(
                "INSERT INTO diagnoses (event, run, episode, node, failure, family, level, source, summary, data)"
                " VALUES (?,?,?,?,?,?,?,?,?,?)",
                (ev, run, episode, node, d.pop("failure", None), d.pop("family", None), d.pop("level", None),
                 d.pop("source", None), d.pop("summary", None), _dumps(d)))
        if recovery is not None:
            d = dict(recovery)
            self._db.execute(
                "INSERT INTO recoveries (event, run, episode, node, strategy, reason, priority, attempt,"
                " outcome, data) VALUES (?,?,?,?,?,?,?,?,?,?)",
                (ev, run, episode, node, d.pop("strategy", None), d.pop("reason", None),
                 _num(d.pop("priority", None)), d.pop("attempt", None), d.pop("outcome", None), _dumps(d)))

    def _firings(self, ev: int, run: int | None, episode: str | None, firings: list) -> None:
        """The firing rows of event ``ev``: at most :data:`MAX_FIRINGS`, and no more
        bytes in a run than :attr:`firing_budget`; what is left out is counted in one
        more row, which says why (a rule set firing in a loop must not fill the disk)."""
        spent = self._spent.get(run, 0)
        seq = 0   # the rows written, and the next row's seq
        room = [] if run in self._full else firings[:MAX_FIRINGS]   # a run past its budget writes none
        for rule, matched, asserted in room:
            row = (str(rule)[:MAX_TEXT], _dumps(_cut(matched)), _dumps(_cut(asserted)))
            size = len(row[0].encode("utf-8", "replace")) + len(row[1]) + len(row[2])  # JSON is ASCII
            if spent + size > self.firing_budget:
                self._full.add(run)
                log.warning("journal %s: run %s's firing records reached their budget of %d bytes; the "
                            "later firings of the run are counted, not journaled", self.path, run,
                            self.firing_budget)
                break
            spent += size
            self._db.execute(
                "INSERT INTO firings (event, run, episode, seq, rule, matched, asserted) VALUES (?,?,?,?,?,?,?)",
                (ev, run, episode, seq, *row))
            seq += 1
        self._spent[run] = spent
        left = len(firings) - seq
        if left > 0:   # the rest is counted, not written
            why = (f"this run's firing records reached their budget of {self.firing_budget} bytes"
                   if run in self._full else f"an event journals at most {MAX_FIRINGS} firings")
            self._db.execute(
                "INSERT INTO firings (event, run, episode, seq, rule, matched, asserted) VALUES (?,?,?,?,?,?,?)",
                (ev, run, episode, seq, f"({left} more firings not journaled: {why})", "[]", "[]"))

    def last_event_id(self) -> int:
        """The id of the newest event (0 for an empty journal)."""
        return int(self._db.execute("SELECT coalesce(max(id), 0) FROM events").fetchone()[0])

    def record_truth(self, run: int, rows: Iterable[Mapping[str, Any]]) -> int:
        """Write the ground truth of a run's node runs, in one transaction; returns how many.

        Only the simulation harness writes it, after the run (the supervisor never sees it).
        Each row: ``seq``, ``node``, ``operation``, ``attempt``, ``in_recovery``, ``failure``
        (bool), ``label``, ``failure_type``, ``cause``, ``event`` (the failure event linked
        to it, or None), ``link``, ``first_event``, ``last_event``; anything else goes to ``data``.
        """
        cols = ("seq", "node", "operation", "attempt", "in_recovery", "failure", "label", "failure_type",
                "cause", "event", "link", "first_event", "last_event")
        n = 0
        with self._tx():
            for row in rows:
                r = dict(row)
                vals = [r.pop(c, None) for c in cols]
                vals[4] = int(bool(vals[4]))
                vals[5] = int(bool(vals[5]))
                self._db.execute(f"INSERT INTO truth (run, {', '.join(cols)}, data) VALUES "
                                 f"({', '.join('?' * (len(cols) + 2))})", [run, *vals, _dumps(r)])
                n += 1
        return n

    # -- reading
    def events(self, run: int | None = None, kind: str | None = None) -> list[dict]:
        """Events as dicts, oldest first, optionally of one run and/or kind."""
        self._write_pending()
        return _events(self._db, run=run, kind=kind)

    def explain_event(self, event_id: int, *, include_trace: bool = False) -> dict:
        """Same as the module function, on this open journal."""
        self._write_pending()
        try:
            return _explain(self._db, str(self.path), event_id, include_trace=include_trace)
        except Damaged as exc:
            raise damaged(exc, self.path) from None



#: the most firings one event journals (the rest are counted in one more row)
MAX_FIRINGS = 2000
#: the longest text a firing's record keeps of one value (the rest is counted)
MAX_TEXT = 4096
#: the bytes of firing records one run journals (its later firings are counted, not written):
#: a supervised run of the built-in rules writes some 7 KB
MAX_RUN_FIRING_BYTES = 16 << 20


#: the most items the journal keeps of one list or mapping in a record (the rest is counted)
MAX_ITEMS = 2000


def _cut(value):
    """A firing's facts (or a diagnosis, a recovery, an event's data) with every
    text longer than :data:`MAX_TEXT` cut and every list or mapping of more than
    :data:`MAX_ITEMS` items shortened, each saying how long it was: a rule
    firing many times on a fact holding a long string wrote it out whole each
    time (64 KiB x 3000 firings: 198 MB), and 50 attributes a rule concluded,
    each a 1 MiB symbol, made one diagnosis record of 52 MB."""
    if isinstance(value, str):
        return value if len(value) <= MAX_TEXT else f"{value[:MAX_TEXT]}... ({len(value)} characters)"
    if isinstance(value, (list, tuple)):
        kept = [_cut(v) for v in value[:MAX_ITEMS]]
        return kept + [f"... ({len(value) - MAX_ITEMS} more items)"] if len(value) > MAX_ITEMS else kept
    if isinstance(value, dict):
        kept = {k: _cut(v) for k, v in list(value.items())[:MAX_ITEMS]}
        if len(value) > MAX_ITEMS:
            kept["..."] = f"{len(value) - MAX_ITEMS} more items"
        return kept
    return value


def _firing(f: Any) -> tuple[Any, Any, Any]:
    """A firing's rule, matched and asserted facts (an engine ``Firing`` or a dict)."""
    if isinstance(f, Mapping):
        return f.get("rule"), f.get("matched", []), f.get("asserted", [])
    return getattr(f, "rule"), getattr(f, "matched", []), getattr(f, "asserted", [])


def journal_batch(journal: Journal | None):
    """``journal.batch()``, or a context that does nothing without a journal."""
    import contextlib

    return journal.batch() if journal is not None else contextlib.nullcontext()


def journal_flush(journal: Journal | None) -> None:
    """``journal.flush()`` when there is a journal."""
    if journal is not None:
        journal.flush()
