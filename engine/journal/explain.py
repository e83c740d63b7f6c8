"""The journal's "why?" queries: one event explained across all layers, the ground truth, the failures.

A failure is tied together by its *episode* (a short string the supervisor
also uses in its CLIPS facts); :func:`explain_event` takes any event of an
episode and answers from the detection to the outcome.
"""
from __future__ import annotations

import sqlite3
from pathlib import Path
from typing import Any

from .schema import (_EVENT_COLUMNS, Damaged, JournalError, _event, _events, _json, damaged, open_readonly,
                     read_truth)

__all__ = ["explain_event", "failure_events", "truth_rows"]


def _votes_of(firings: list[dict]) -> list[dict]:
    """The votes of a rule ensemble's rules (``vote`` facts they asserted), in firing order."""
    return [{"rule": f["rule"], "attribute": fact.get("attribute"), "value": fact.get("value"),
             "weight": fact.get("weight"), "member": fact.get("member"), "support": fact.get("support"),
             "ensemble": fact.get("ensemble")}
            for f in firings for fact in f["asserted"] if fact.get("__template") == "vote"]


def _classifications(firings: list[dict]) -> list[dict]:
    """Which rule concluded each attribute, and from which facts (the "why" of a classification)."""
    out: list[dict] = []
    for f in firings:
        for fact in f["asserted"]:
            if fact.get("__template") == "classification":
                out.append({
                    "attribute": fact.get("attribute"), "value": fact.get("value"), "rule": f["rule"],
                    "support": fact.get("support"), "error": fact.get("error"),
                    "facts": [m for m in f["matched"]]})
            elif fact.get("__template") == "diagnosis":
                out.append({
                    "attribute": "failure", "value": fact.get("failure"), "rule": f["rule"],
                    "support": None, "error": None, "source": fact.get("source"),
                    "facts": [m for m in f["matched"]]})
    return out


def _add_diagnosis(db: sqlite3.Connection, where: str, args: tuple, out: dict) -> None:
    """Put the episode's last diagnosis, its causes and any operator-given classification in ``out``."""
    dg = db.execute(f"SELECT failure, family, level, source, summary, data, event FROM diagnoses"
                    f" WHERE {where} ORDER BY id DESC", args).fetchone()
    if dg:
        extra = _json(dg[5])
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


def _explain(db: sqlite3.Connection, path: str, event_id: int, *, include_trace: bool) -> dict:
    """:func:`explain_event` on an open journal (also :meth:`Journal.explain_event`)."""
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
                 **_json(run_row[4])} if run_row else None),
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
                            "high": dev[6], "amount": dev[7], "event": dev[9], **_json(dev[8])}
    tr = db.execute(f"SELECT operation, channels, trace, band_low, band_high, band_mean, n_samples, event"
                    f" FROM traces WHERE {where} ORDER BY id", args).fetchone()
    if tr:
        out["operation"] = out["operation"] or tr[0]
        out["trace"] = {"operation": tr[0], "channels": _json(tr[1], list), "n_samples": tr[6], "event": tr[7]}
        if include_trace:
            out["trace"].update(trace=_json(tr[2], None), band_low=_json(tr[3], None),
                                band_high=_json(tr[4], None), band_mean=_json(tr[5], None))
    firings = [{"seq": r[0], "rule": r[1], "matched": _json(r[2], list), "asserted": _json(r[3], list)}
               for r in db.execute(f"SELECT seq, rule, matched, asserted FROM firings WHERE {where}"
                                   f" ORDER BY event, seq", args)]
    out["rules"] = firings
    out["classification"] = _classifications(firings)
    out["votes"] = _votes_of(firings)
    _add_diagnosis(db, where, args, out)
    for r in db.execute(f"SELECT strategy, reason, priority, attempt, outcome, data, event FROM recoveries"
                        f" WHERE {where} ORDER BY id", args):
        out["recovery"].append({"strategy": r[0], "reason": r[1], "priority": r[2], "attempt": r[3],
                                "outcome": r[4], "event": r[6], **_json(r[5])})
    for e in reversed(out["timeline"]):
        if e["kind"] in ("outcome", "escalated", "recovered", "node-failed"):
            out["outcome"] = e["data"].get("outcome") or e["kind"]
            break
    failures = [e["id"] for e in out["timeline"] if e["kind"] == "failure"]
    out["truth"] = next((t for t in read_truth(db, run=run) if t["event"] in failures), None)
    return out



def truth_rows(journal_path: str | Path, run: int | None = None) -> list[dict]:
    """The ground truth the simulation harness recorded, one row per node run, by run and order.

    Empty for a journal of a real cell (nobody knows the truth there) or an older journal.
    """
    db = open_readonly(journal_path)
    try:
        return read_truth(db, run=run)
    except Damaged as exc:
        raise damaged(exc, journal_path) from None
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
    db = open_readonly(journal_path)
    try:
        return _explain(db, str(journal_path), event_id, include_trace=include_trace)
    except Damaged as exc:
        raise damaged(exc, journal_path) from None
    except sqlite3.OperationalError as exc:
        raise over_budget(db, exc, journal_path) from None
    finally:
        db.close()


def failure_events(journal_path: str | Path, run: int | None = None) -> list[dict]:
    """The ``failure`` events of a journal (one per failure episode), oldest first."""
    db = open_readonly(journal_path)
    try:
        return _events(db, run=run, kind="failure")
    except Damaged as exc:
        raise damaged(exc, journal_path) from None
    except sqlite3.OperationalError as exc:
        raise over_budget(db, exc, journal_path) from None
    finally:
        db.close()


def over_budget(db, exc: Exception, path) -> Exception:
    """JN108 when SQLite interrupted a statement of a journal opened read-only at
    its time budget (:func:`kb.fileio.connect_sqlite_readonly`), else ``exc``."""
    if not getattr(db, "over_budget", False):
        return exc
    from kb.fileio import STATEMENT_SECONDS

    return JournalError(f"a statement on the journal took more than its time budget of {STATEMENT_SECONDS:g} s: "
                        "refused", path=str(path), code="JN108")


