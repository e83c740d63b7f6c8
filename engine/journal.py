"""The supervision journal: every step of a supervised run, in SQLite, and "why?" queries over it.

The supervisor records what it dispatched, every trace, every deviation (which
channel, which sample, by how much), the rules that fired with the facts they
matched, the classification, the causal path, the recovery and the outcome.
Each :meth:`Journal.record` call is one transaction, so a reader (another
process running ``cellsup explain``) never sees half an event. The file is in
WAL mode so it can be read while a run writes it.

A failure is tied together by its *episode* (a short string the supervisor
also uses in its CLIPS facts); :func:`explain_event` takes any event of an
episode and answers across all layers at once.

>>> import tempfile, os
>>> path = os.path.join(tempfile.mkdtemp(), "j.db")
>>> with Journal(path) as j:
...     run = j.start_run("demo-plan", seed=1)
...     ev = j.record("deviation", run=run, node="approach-ungrasp", episode="e1",
...                   deviation={"operation": "approach-ungrasp", "channel": "Fy",
...                              "sample": 7, "value": -40.0, "low": -12.0,
...                              "high": 10.0, "amount": 28.0})
>>> explain_event(path, ev)["detection"]["channel"]
'Fy'
"""
from __future__ import annotations

import json
import logging
import math
import sqlite3
import time
from pathlib import Path
from typing import Any, Iterable, Mapping

from kb.errors import InputError
from kb.model import CHANNELS

from . import guardian

__all__ = ["Journal", "JournalError", "SCHEMA_VERSION", "explain_event", "render_explanation",
           "plot_event", "plot_trace_band", "trace_figure", "CHANNELS", "truth_rows", "render_truth"]

log = logging.getLogger(__name__)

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


def _clean(value: Any) -> Any:
    """JSON-safe copy: numpy scalars/arrays to Python, NaN/inf to strings."""
    if hasattr(value, "tolist"):
        value = value.tolist()
    if isinstance(value, float):
        return value if math.isfinite(value) else str(value)
    if isinstance(value, Mapping):
        return {str(k): _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, set, frozenset)):
        return [_clean(v) for v in value]
    if isinstance(value, (str, int, bool)) or value is None:
        return value
    return str(value)


def _dumps(value: Any) -> str:
    return json.dumps(_clean(value), sort_keys=True)


def _num(value: Any) -> float | None:
    if value is None:
        return None
    try:
        return float(value)
    except (TypeError, ValueError):
        return None


class Journal:
    """An append-only SQLite journal of supervised runs (WAL, one transaction per event).

    Use as a context manager, or call :meth:`close`.
    """

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._db = sqlite3.connect(str(self.path), timeout=10.0, isolation_level=None)
        self._db.execute("PRAGMA journal_mode=WAL")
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
        self._t0 = time.monotonic()

    # -- plumbing
    def _tx(self):
        db = self._db

        class _T:
            def __enter__(self_inner):
                db.execute("BEGIN IMMEDIATE")

            def __exit__(self_inner, et, ev, tb):
                db.execute("COMMIT" if et is None else "ROLLBACK")
                return False
        return _T()

    def close(self) -> None:
        if self._db is not None:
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
        now = time.time()
        with self._tx():
            cur = self._db.execute(
                "INSERT INTO events (run, time, kind, node, episode, data) VALUES (?,?,?,?,?,?)",
                (run, now, kind, node, episode, _dumps(data)))
            ev = int(cur.lastrowid)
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
            for seq, f in enumerate(firings or ()):
                rule = f.get("rule") if isinstance(f, Mapping) else getattr(f, "rule")
                matched = f.get("matched", []) if isinstance(f, Mapping) else getattr(f, "matched", [])
                asserted = f.get("asserted", []) if isinstance(f, Mapping) else getattr(f, "asserted", [])
                self._db.execute(
                    "INSERT INTO firings (event, run, episode, seq, rule, matched, asserted) VALUES (?,?,?,?,?,?,?)",
                    (ev, run, episode, seq, str(rule), _dumps(matched), _dumps(asserted)))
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
        log.debug("journal event %d %s node=%s episode=%s", ev, kind, node, episode)
        return ev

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
        return _events(self._db, run=run, kind=kind)

    def explain_event(self, event_id: int, *, include_trace: bool = False) -> dict:
        """Same as the module function, on this open journal."""
        return _explain(self._db, str(self.path), event_id, include_trace=include_trace)


# ------------------------------------------------------------------ queries

_EVENT_COLUMNS = "id, run, time, kind, node, episode, data"


def _event(r: tuple) -> dict:
    """An ``events`` row (selected as ``_EVENT_COLUMNS``) as a dict."""
    return {"id": r[0], "run": r[1], "time": r[2], "kind": r[3], "node": r[4], "episode": r[5],
            "data": json.loads(r[6])}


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


def _open_readonly(path: str | Path) -> sqlite3.Connection:
    p = Path(path)
    if not p.is_file():
        raise JournalError("no journal here (run `cellsup run` or `cellsup demo` first)",
                           path=str(p), code="JN100")
    try:
        db = sqlite3.connect(f"file:{p}?mode=ro", uri=True, timeout=10.0)
        db.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone()
    except sqlite3.DatabaseError as exc:
        raise JournalError(f"not a cellsup journal: {exc}", path=str(p), code="JN101") from None
    return db


def _explain(db: sqlite3.Connection, path: str, event_id: int, *, include_trace: bool) -> dict:
    row = db.execute(f"SELECT {_EVENT_COLUMNS} FROM events WHERE id=?", (int(event_id),)).fetchone()
    if row is None:
        last = db.execute("SELECT max(id) FROM events").fetchone()[0]
        raise JournalError(f"no event {event_id} in this journal (events are 1..{last or 0})",
                           path=path, code="JN103")
    event = _event(row)
    run_row = db.execute("SELECT id, plan, seed, status, data FROM runs WHERE id=?", (event["run"],)).fetchone()
    out: dict[str, Any] = {
        "event": event,
        "run": ({"id": run_row[0], "plan": run_row[1], "seed": run_row[2], "status": run_row[3],
                 **json.loads(run_row[4])} if run_row else None),
        "node": event["node"], "operation": None, "episode": event["episode"],
        "detection": None, "trace": None, "classification": [], "rules": [],
        "diagnosis": None, "causes": [], "recovery": [], "outcome": None, "timeline": [],
    }
    ep, run = event["episode"], event["run"]
    if ep is None:
        # An event outside any failure episode (a dispatch, a node that succeeded).
        out["timeline"] = [event]
        out["outcome"] = event["data"].get("state") or event["kind"]
        return out
    where, args = "run IS ? AND episode=?", (run, ep)
    out["timeline"] = [{"id": e["id"], "kind": e["kind"], "node": e["node"], "data": e["data"]}
                       for e in _events(db, run=run, episode=ep)]
    dev = db.execute(f"SELECT node, operation, channel, sample, value, low, high, amount, data, event"
                     f" FROM deviations WHERE {where} ORDER BY id", args).fetchone()
    if dev:
        out["node"] = dev[0] or out["node"]
        out["operation"] = dev[1]
        out["detection"] = {"channel": dev[2], "sample": dev[3], "value": dev[4], "low": dev[5],
                            "high": dev[6], "amount": dev[7], "event": dev[9], **json.loads(dev[8])}
    tr = db.execute(f"SELECT operation, channels, trace, band_low, band_high, band_mean, n_samples, event"
                    f" FROM traces WHERE {where} ORDER BY id", args).fetchone()
    if tr:
        out["operation"] = out["operation"] or tr[0]
        out["trace"] = {"operation": tr[0], "channels": json.loads(tr[1]), "n_samples": tr[6], "event": tr[7]}
        if include_trace:
            out["trace"].update(trace=json.loads(tr[2]), band_low=json.loads(tr[3]),
                                band_high=json.loads(tr[4]), band_mean=json.loads(tr[5]))
    firings = [{"seq": r[0], "rule": r[1], "matched": json.loads(r[2]), "asserted": json.loads(r[3])}
               for r in db.execute(f"SELECT seq, rule, matched, asserted FROM firings WHERE {where}"
                                   f" ORDER BY event, seq", args)]
    out["rules"] = firings
    # Which rule concluded each attribute, and from which facts (the "why" of a classification).
    for f in firings:
        for fact in f["asserted"]:
            if fact.get("__template") == "classification":
                out["classification"].append({
                    "attribute": fact.get("attribute"), "value": fact.get("value"), "rule": f["rule"],
                    "support": fact.get("support"), "error": fact.get("error"),
                    "facts": [m for m in f["matched"]]})
            elif fact.get("__template") == "diagnosis":
                out["classification"].append({
                    "attribute": "failure", "value": fact.get("failure"), "rule": f["rule"],
                    "support": None, "error": None, "source": fact.get("source"),
                    "facts": [m for m in f["matched"]]})
    out["votes"] = _votes_of(firings)
    dg = db.execute(f"SELECT failure, family, level, source, summary, data, event FROM diagnoses"
                    f" WHERE {where} ORDER BY id DESC", args).fetchone()
    if dg:
        extra = json.loads(dg[5])
        out["diagnosis"] = {"failure": dg[0], "family": dg[1], "level": dg[2], "source": dg[3],
                            "summary": dg[4], "event": dg[6],
                            **{k: v for k, v in extra.items() if k != "causes"}}
        out["causes"] = extra.get("causes", [])
        if dg[3] == "operator" and dg[0]:
            # The operator's classification is a fact asserted for the episode, not a rule firing.
            out["classification"].insert(0, {"attribute": "failure", "value": dg[0], "rule": None,
                                             "support": None, "error": None, "source": "operator",
                                             "facts": []})
        # Operator-given classifications come with no rule firing; show them too.
        if not out["classification"] and extra.get("attributes"):
            out["classification"] = [{"attribute": k, "value": v, "rule": None, "support": None,
                                      "error": None, "source": dg[3], "facts": []}
                                     for k, v in sorted(extra["attributes"].items())]
    for r in db.execute(f"SELECT strategy, reason, priority, attempt, outcome, data, event FROM recoveries"
                        f" WHERE {where} ORDER BY id", args):
        out["recovery"].append({"strategy": r[0], "reason": r[1], "priority": r[2], "attempt": r[3],
                                "outcome": r[4], "event": r[6], **json.loads(r[5])})
    for e in reversed(out["timeline"]):
        if e["kind"] in ("outcome", "escalated", "recovered", "node-failed"):
            out["outcome"] = e["data"].get("outcome") or e["kind"]
            break
    failures = [e["id"] for e in out["timeline"] if e["kind"] == "failure"]
    out["truth"] = next((t for t in _truth(db, run=run) if t["event"] in failures), None)
    return out


_TRUTH_COLUMNS = ("id", "run", "seq", "node", "operation", "attempt", "in_recovery", "failure", "label",
                  "failure_type", "cause", "event", "link", "first_event", "last_event", "data")


def _truth(db: sqlite3.Connection, *, run: int | None = None) -> list[dict]:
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
        d.update(json.loads(d.pop("data")))
        out.append(d)
    return out


def truth_rows(journal_path: str | Path, run: int | None = None) -> list[dict]:
    """The ground truth the simulation harness recorded, one row per node run, by run and order.

    Empty for a journal of a real cell (nobody knows the truth there) or an older journal.
    """
    db = _open_readonly(journal_path)
    try:
        return _truth(db, run=run)
    finally:
        db.close()


def explain_event(journal_path: str | Path, event_id: int, *, include_trace: bool = False) -> dict:
    """Answer "why?" for a recorded event, across all layers at once.

    Returns a dict with ``event``, ``run``, ``node``, ``operation``,
    ``detection`` (band breach: channel, sample, value, low, high, amount),
    ``trace`` (with the samples and the band when ``include_trace``),
    ``classification`` (each attribute with the rule that concluded it and the
    facts it matched), ``rules`` (every firing), ``diagnosis`` (failure,
    family, levels, summary), ``causes`` (ranked causal chains), ``recovery``
    (each strategy tried, why it was chosen, the alternatives, the outcome),
    ``outcome`` and ``timeline``.

    Raises :class:`JournalError` (``JN100`` no file, ``JN101`` not a journal,
    ``JN103`` no such event).
    """
    db = _open_readonly(journal_path)
    try:
        return _explain(db, str(journal_path), event_id, include_trace=include_trace)
    finally:
        db.close()


def failure_events(journal_path: str | Path, run: int | None = None) -> list[dict]:
    """The ``failure`` events of a journal (one per failure episode), oldest first."""
    db = _open_readonly(journal_path)
    try:
        return _events(db, run=run, kind="failure")
    finally:
        db.close()


# ------------------------------------------------------------------ rendering

def _fmt(v: Any, nd: int = 2) -> str:
    if isinstance(v, float):
        return f"{v:.{nd}f}"
    return str(v)


def _votes_of(firings: list[dict]) -> list[dict]:
    """The votes of a rule ensemble's rules (``vote`` facts they asserted), in firing order."""
    return [{"rule": f["rule"], "attribute": fact.get("attribute"), "value": fact.get("value"),
             "weight": fact.get("weight"), "member": fact.get("member"), "support": fact.get("support"),
             "ensemble": fact.get("ensemble")}
            for f in firings for fact in f["asserted"] if fact.get("__template") == "vote"]


def _vote_lines(votes: list[dict], shown: int = 8) -> list[str]:
    """Per value voted for: the summed weight, how many rules voted for it, and the heaviest rules."""
    if not votes:
        return []
    by_value: dict[str, list[dict]] = {}
    for v in votes:
        by_value.setdefault(str(v.get("value")), []).append(v)
    total = sum(int(v.get("weight") or 0) for v in votes)
    lines = [f"votes of the ensemble ({len({v.get('rule') for v in votes})} rules, total weight {total}):"]
    for value, vs in sorted(by_value.items(), key=lambda kv: -sum(int(v.get("weight") or 0) for v in kv[1])):
        w = sum(int(v.get("weight") or 0) for v in vs)
        heavy = sorted(vs, key=lambda v: -int(v.get("weight") or 0))
        names = ", ".join(f"{v['rule']} ({v.get('weight')})" for v in heavy[:shown])
        more = f", {len(heavy) - shown} more" if len(heavy) > shown else ""
        lines.append(f"  {vs[0].get('attribute')} = {value}: weight {w} ({100 * w / max(total, 1):.0f}%) "
                     f"from {len(vs)} rules: {names}{more}")
    return lines


def render_explanation(ex: Mapping[str, Any]) -> str:
    """A readable account of :func:`explain_event`'s answer."""
    ev = ex["event"]
    lines = [f"event {ev['id']} ({ev['kind']}) in run {ev['run']}"
             + (f", plan {ex['run']['plan']}" if ex.get("run") else "")
             + (f": node {ex['node']}" if ex.get("node") else "")
             + (f", operation {ex['operation']}" if ex.get("operation") else "")]
    if ex.get("episode") is None:
        lines.append(f"  not part of a failure episode; data: {json.dumps(ev['data'], sort_keys=True)}")
        return "\n".join(lines)
    det = ex.get("detection")
    if det and det.get("kind") == "signal":
        lines.append(f"detected: the force/torque signal went bad at sample {det.get('sample')}: "
                     f"{det.get('name')} (signal health, judged by the low-level monitor)")
    elif det and det.get("kind") == "condition":
        lines.append(f"detected: the low-level monitor's condition {det.get('name')} held at sample "
                     f"{det['sample']}: {det['channel']} {_fmt(det.get('value'))} > {_fmt(det.get('high'))}"
                     f" (by {_fmt(det.get('amount'))})")
    elif det and det.get("value") is not None:
        side = "above high" if det.get("high") is not None and det["value"] > det["high"] else "below low"
        bound = det.get("high") if side == "above high" else det.get("low")
        lines.append(f"detected: {det['channel']} left the nominal band at sample {det['sample']}: "
                     f"{_fmt(det.get('value'))} {side} {_fmt(bound)} (by {_fmt(det.get('amount'))})")
    elif det:
        lines.append(f"detected: {det.get('channel')} at sample {det.get('sample')}")
    else:
        first = next((e for e in ex.get("timeline", []) if e["kind"] == "failure"), None)
        d = (first or {}).get("data", {})
        what = {"precondition": "a precondition does not hold before the node runs",
                "effect": "an intended effect is not confirmed after the node ran",
                "fault": "the cell reported a fault"}.get(d.get("symptom"), d.get("symptom"))
        if first is not None:
            detail = d.get("detection") or {}
            lines.append(f"detected: {what}: " + (", ".join(detail.get("unmet", [])) or
                                                   f"{detail.get('fault')} ({detail.get('message')})"))
    general = list(dict.fromkeys(str(c["value"]) for c in ex.get("classification", [])
                                 if c.get("rule") == "diag-generalise"))
    if ex.get("classification"):
        lines.append("classified:")
        seen = set()
        for c in ex["classification"]:
            key = (c.get("attribute"), str(c.get("value")), c.get("rule"))
            if c.get("rule") == "diag-generalise" or key in seen:
                continue
            seen.add(key)
            by = f"by rule {c['rule']}" if c.get("rule") else f"by the {c.get('source') or 'operator'}"
            sup = f" (support {c['support']}, error {_fmt(c['error'])})" if c.get("support") is not None else ""
            facts = []
            for f in c.get("facts", [])[:4]:
                t = f.get("__template")
                if t == "feature":
                    facts.append(f"{f.get('name')}={_fmt(f.get('value'))}")
                elif t == "sensor":
                    facts.append(f"{f.get('name')}={f.get('value')}")
                elif t == "world":
                    facts.append("world " + " ".join([str(f.get("relation"))] + [str(a) for a in f.get("args") or []]))
                elif t == "deviation" and f.get("kind") in ("precondition", "intended-effect"):
                    facts.append(f"{f.get('kind')} not met: " + " ".join(str(a) for a in f.get("literal") or []))
                elif t == "deviation":
                    facts.append(f"deviation {f.get('kind')} on {f.get('channel')} at sample {f.get('sample')}")
                elif t == "classification":
                    facts.append(f"{f.get('attribute')}={f.get('value')}")
                elif t in ("plan-node", "taxonomy-node", "taxonomy-attribute", "condition"):
                    continue  # structure, not evidence
                elif t:
                    facts.append(t)
            lines.append(f"  {c['attribute']} = {c['value']}  {by}{sup}"
                         + (f"  from {'; '.join(facts)}" if facts else ""))
        if general:
            lines.append("  generalised to: " + ", ".join(general))
    lines += _vote_lines(ex.get("votes") or [])
    dg = ex.get("diagnosis")
    if dg:
        levels = dg.get("levels") or []
        lines.append(f"diagnosis ({dg.get('source')}): " + (" < ".join(levels) if levels else str(dg.get("summary"))))
        if dg.get("family"):
            lines.append(f"  failure {dg.get('failure')} (family {dg.get('family')}, detail level {dg.get('level')})")
    for i, ch in enumerate(ex.get("causes") or []):
        if i >= 3:
            break
        nodes = ch.get("nodes") or []
        ev_txt = []
        for lj in ch.get("links", []):
            if lj.get("evidence"):
                ev_txt.append(f"{lj.get('cause')}->{lj.get('effect')} {lj.get('status')} by "
                              + ", ".join(str(x) for x in lj["evidence"]))
        lines.append(f"{'cause' if i == 0 else '  or'}: " + " -> ".join(nodes)
                     + f"  (score {_fmt(ch.get('score'))})" + (f"; {'; '.join(ev_txt)}" if ev_txt else ""))
    for r in ex.get("recovery") or []:
        where = f" at {r['node']}" if r.get("node") else ""
        if not r.get("strategy"):
            lines.append(f"recovery{where}: none (attempt {r.get('attempt')}): {r.get('reason')} -> escalated")
            continue
        alt = [a for a in r.get("alternatives") or [] if a.get("strategy") != r.get("strategy")]
        alt_txt = (", alternatives " + ", ".join(f"{a.get('strategy')} ({_fmt(a.get('priority'), 0)})" for a in alt)) if alt else ""
        if r.get("source") == "operator":
            why = "chosen by the operator"
        else:
            why = (f"priority {_fmt(r.get('priority'), 0)}" + (f", rule {r['rule']}" if r.get("rule") else "")
                   + f": {r.get('reason')}")
        lines.append(f"recovery{where}: {r.get('strategy')} (attempt {r.get('attempt')}), {why}{alt_txt}"
                     f" -> {r.get('outcome')}")
    if ex.get("outcome"):
        lines.append(f"outcome: {ex['outcome']}")
    if ex.get("truth"):
        lines.extend(render_truth(ex["truth"], ex.get("diagnosis"), ex.get("causes")))
    return "\n".join(lines)


def render_truth(t: Mapping[str, Any], diagnosis: Mapping[str, Any] | None = None,
                 causes: list | None = None) -> list[str]:
    """Lines showing what really happened (the simulation's labels) beside the conclusion."""
    attrs = t.get("attributes") or {}
    what = "a real failure" if t.get("failure") else "no real failure (a false stop)"
    lines = [f"truth (simulation, node {t.get('node')} attempt {t.get('attempt')}): {what}"
             + (f", {t.get('label')}" if t.get("failure") and t.get("label") else "")]
    shown = {k: v for k, v in sorted(attrs.items()) if k not in ("behavior",)}
    if shown:
        lines.append("  labels: " + ", ".join(f"{k}={v}" for k, v in shown.items()))
    for prov in t.get("provoked") or []:
        lines.append(f"  provoked: {prov.get('kind')} (onset sample {prov.get('onset')})"
                     + (f", {prov.get('motion')} object" if prov.get("motion") else ""))
    for f in t.get("faults") or []:
        lines.append(f"  system fault injected: {f.get('kind')} (onset sample {f.get('onset')})")
    if t.get("cause"):
        lines.append(f"  real cause: {t['cause']}")
    if diagnosis:
        got = (diagnosis.get("attributes") or {}).get("failure_type") or diagnosis.get("failure")
        lines.append(f"  supervisor concluded: {got}" + (f" (real: {t.get('failure_type')})"
                                                          if t.get("failure_type") else ""))
    root = next((c["nodes"][0] for c in causes or [] if c.get("nodes")), None)
    if root and t.get("cause"):
        lines.append(f"  cause concluded: {root} ({'right' if root == t['cause'] else 'real: ' + t['cause']})")
    if t.get("link") == "later":
        lines.append("  (detected at a later node than where it happened)")
    return lines


def plot_event(journal_path: str | Path, event_id: int, png: str | Path) -> Path:
    """Plot the failure's trace against the operation's nominal band (as Fig. 19) to ``png``.

    The title says the diagnosis and its most plausible cause; the monitor's limit,
    the detection sample (where the move was stopped) and the samples recorded
    after the stop are drawn and named in the legend.
    Raises :class:`JournalError` (``JN104``) when the event's episode has no trace.
    """
    ex = explain_event(journal_path, event_id, include_trace=True)
    tr = ex.get("trace")
    if not tr or not tr.get("trace"):
        raise JournalError(f"event {event_id} has no recorded trace to plot", path=str(journal_path), code="JN104")
    diag = ex.get("diagnosis") or {}
    causes = ex.get("causes") or []
    title = f"event {event_id} at {ex.get('node')}: {diag.get('summary') or diag.get('failure') or 'failure'}"
    if causes and causes[0].get("nodes"):
        title += f", caused by {causes[0]['nodes'][0]}"
    return plot_trace_band(tr, png, detection=ex.get("detection"), title=title)


def _limit_lines(detection: Mapping | None, channels: list[str], trace) -> dict[int, list[float]]:
    """Where the monitor's condition would hold, per channel index (tare: the move's first sample)."""
    if not detection or detection.get("kind") != "condition" or detection.get("high") is None:
        return {}
    ch, high = str(detection.get("channel")), float(detection["high"])
    tare = trace[0] if len(trace) else None
    if ch in ("any_force", "any_torque"):
        idx = [i for i, c in enumerate(channels) if c.startswith("F" if ch == "any_force" else "T")]
    elif ch in channels:
        idx = [channels.index(ch)]
    else:
        return {}
    return {i: [float(tare[i]) - high, float(tare[i]) + high] if tare is not None else [-high, high] for i in idx}


def plot_trace_band(tr: Mapping[str, Any], png: str | Path, *, detection: Mapping | None = None,
                    title: str = "") -> Path:
    """Draw :func:`trace_figure` to ``png``."""
    import matplotlib.pyplot as plt

    fig = trace_figure(tr, detection=detection, title=title)
    out = Path(png)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=90)
    plt.close(fig)
    return out


def trace_figure(tr: Mapping[str, Any], *, detection: Mapping | None = None, title: str = ""):
    """Each channel's trace with its nominal band shaded, the detection marked (a matplotlib figure).

    The detection sample is where the low-level monitor stopped the move; the
    samples after it (recorded while the stop takes effect and the arm holds)
    are shaded. A condition's limit (e.g. ``any_force > 30 N`` from the move's
    start) is drawn as dotted lines on the channels it watches.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    trace = np.asarray(tr["trace"], dtype=float)
    channels = list(tr.get("channels") or CHANNELS)
    low = np.asarray(tr["band_low"], dtype=float) if tr.get("band_low") is not None else None
    high = np.asarray(tr["band_high"], dtype=float) if tr.get("band_high") is not None else None
    stop = int(detection["sample"]) if detection and detection.get("sample") is not None else None
    limits = _limit_lines(detection, channels, trace)
    limit_name = (f"monitor limit: {detection.get('channel')} > {float(detection['high']):g} "
                  f"{'N' if str(detection.get('channel')).endswith('force') else 'N·m'} from the move's start"
                  if limits else None)
    marked = None  # the channel that tripped the monitor
    if stop is not None and 0 <= stop < len(trace):
        if limits:
            marked = max(limits, key=lambda i: abs(trace[stop, i] - trace[0, i]))
        elif str(detection.get("channel")) in channels:
            marked = channels.index(str(detection.get("channel")))
    fig, axes = plt.subplots(2, 3, figsize=(12, 6), sharex=True)
    t = np.arange(len(trace))
    handles: dict[str, Any] = {}
    for c, ax in enumerate(axes.ravel()):
        if c >= trace.shape[1]:
            ax.axis("off")
            continue
        if low is not None and high is not None and low.ndim == 2:
            n = min(len(low), len(trace))
            handles["nominal band (mean ± k·std)"] = ax.fill_between(
                np.arange(n), low[:n, c], high[:n, c], color="tab:green", alpha=0.25)
        if stop is not None and stop < len(trace) - 1:
            handles[f"recorded after the stop (samples {stop + 1}–{len(trace) - 1})"] = ax.axvspan(
                stop + 0.5, len(trace) - 1, color="0.85", alpha=0.6, lw=0)
        (handles["trace"],) = ax.plot(t, trace[:, c], color="tab:blue", lw=1.2)
        for y in limits.get(c, []):
            (handles[limit_name],) = ax.plot([0, len(trace) - 1], [y, y], color="tab:orange", ls=":", lw=1.2)
        ch = channels[c] if c < len(channels) else str(c)
        if stop is not None:
            handles[f"detection: move stopped at sample {stop}"] = ax.axvline(stop, color="tab:red", lw=1.0,
                                                                              ls="--")
            if 0 <= stop < len(trace) and c == marked:
                (handles["detected value"],) = ax.plot([stop], [trace[stop, c]], "o", color="tab:red")
        ax.set_title(ch + (" (N)" if ch.startswith("F") else " (N·m)"), fontsize=9)
        ax.tick_params(labelsize=8)
    from matplotlib.ticker import MaxNLocator

    for ax in axes[1]:
        ax.set_xlabel("sample", fontsize=9)
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    fig.legend(list(handles.values()), list(handles), loc="lower center", ncol=3, fontsize=8, frameon=False)
    fig.suptitle(title, fontsize=11)
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    return fig
