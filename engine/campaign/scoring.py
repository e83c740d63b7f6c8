"""Scoring a campaign from its journal alone: the supervisor's events against the harness's truth.

Every figure comes from the journal's ``events`` and ``truth`` tables, never from
the supervisor's own run reports (see :mod:`engine.campaign` for what is scored).
"""
from __future__ import annotations

import json
import sqlite3
from pathlib import Path
from typing import Any

import numpy as np

from engine.journal import open_readonly, read_truth

__all__ = ["score_journal", "SUITABLE", "ACCEPTED_CAUSES", "PART_STRATEGIES", "OBJECT_CAUSES"]


#: Strategies that suit each real cause (what a person would do); a recovery by another
#: strategy still counts as recovered, "with an unsuitable strategy".
SUITABLE = {
    "unexpected-moving-object": ("retract-wait-retry",),
    "unexpected-stopped-object": ("retract-ask-operator",),
    "gripper-weak-grip": ("regrasp-after-calibration", "repick-from-feeder"),
    "misplaced-part": ("retract-ask-operator", "regrasp-after-calibration", "repick-from-feeder"),
    "part-missing": ("wait-for-feeder", "ask-operator"),
    "feeder-empty": ("ask-operator", "wait-for-feeder"),
    "wrong-tool-attached": ("exchange-tool",),
}
#: Strategies that suit any failure that left the part moved in the gripper or lost.
PART_STRATEGIES = ("regrasp-after-calibration", "repick-from-feeder")
#: Taxonomy nodes taken as the right root cause for each real cause (besides the cause itself).
ACCEPTED_CAUSES = {
    "gripper-weak-grip": ("gripper-weak-grip", "part-slippage"),
    "part-missing": ("part-missing", "feeder-empty"),
}
OBJECT_CAUSES = ("unexpected-moving-object", "unexpected-stopped-object")


def _rows(db: sqlite3.Connection, q: str, args=()) -> list[tuple]:
    return db.execute(q, args).fetchall()


def _load(db: sqlite3.Connection) -> tuple[dict, dict, dict]:
    """Per run: the truth rows; per (run, event id): the failure's journal record; run -> band k."""
    truth: dict[int, list[dict]] = {}
    for t in read_truth(db):
        truth.setdefault(t["run"], []).append(t)
    failures: dict[int, dict] = {}
    for ev, run, node, episode, data in _rows(db, "SELECT id, run, node, episode, data FROM events "
                                                  "WHERE kind='failure' ORDER BY id"):
        d = json.loads(data)
        failures[ev] = {"event": ev, "run": run, "node": node, "episode": episode, "symptom": d.get("symptom"),
                        "detection": d.get("detection") or {}, "diagnosis": {}, "recoveries": [], "outcome": None}
    by_ep = {(f["run"], f["episode"]): f for f in failures.values()}
    for run, episode, kind, data in _rows(db, "SELECT run, episode, kind, data FROM events WHERE kind IN "
                                              "('diagnosis', 'outcome') ORDER BY id"):
        f = by_ep.get((run, episode))
        if f is None:
            continue
        d = json.loads(data)
        if kind == "outcome":
            f["outcome"] = d.get("outcome")
        elif not f["diagnosis"]:
            f["diagnosis"] = d.get("diagnosis") or {}
    for run, episode, strategy, outcome, data in _rows(db, "SELECT run, episode, strategy, outcome, data FROM "
                                                           "recoveries ORDER BY id"):
        f = by_ep.get((run, episode))
        if f is not None:
            f["recoveries"].append({"strategy": strategy, "outcome": outcome, "node": json.loads(data).get("node")})
    # diagnoses table: the attributes and causes (the event's data has no payload)
    for run, episode, failure, family, data in _rows(db, "SELECT run, episode, failure, family, data FROM "
                                                         "diagnoses ORDER BY id"):
        f = by_ep.get((run, episode))
        if f is not None and not f["diagnosis"]:
            f["diagnosis"] = dict(json.loads(data), failure=failure, family=family)
    kmap = {}
    for run, data in _rows(db, "SELECT run, data FROM events WHERE kind='campaign-run'"):
        kmap[run] = json.loads(data).get("band_k")
    return truth, failures, kmap


def _type_of(diag: dict, operation: str | None, kb: Any) -> str | None:
    """The supervisor's failure type in the labels' vocabulary (collision, fr_collision, obstruction)."""
    attrs = diag.get("attributes") or {}
    if attrs.get("failure_type"):
        return str(attrs["failure_type"])
    name = diag.get("failure")
    if not name or kb is None or name not in kb.taxonomy:
        return name
    # the primary diagnosis, then what else holds ("part lost, collision in tool": a collision)
    for candidate in [name] + [a for a in diag.get("also") or [] if a in kb.taxonomy]:
        chain = kb.taxonomy.path(candidate)
        if "obstruction" in chain:
            return "obstruction"
        if "front-collision" in chain:
            return "collision" if operation == "approach-ungrasp" else "fr_collision"
        if "collision" in chain:
            return "collision"
    return name


def _kind_of(t: dict) -> str:
    if t["faults"]:
        return t["faults"][0]["kind"]
    if t["provoked"]:
        p = t["provoked"][0]
        return f"object-{p['motion']}" if p.get("motion") else p["kind"]
    return "unprovoked"


def _pct(a: float, b: float) -> float | None:
    return round(100.0 * a / b, 2) if b else None


def score_journal(journal: str | Path, *, plan: Any = None, kb: Any = None) -> dict:
    """Every campaign figure from a journal's ``truth`` and event tables (see the module doc).

    Returns ``{"results": {band_k: figures}, "headline": figures of the first band k}``;
    a journal without campaign runs is scored as one group (band k ``None``).
    """
    db = open_readonly(journal)
    try:
        truth, failures, kmap = _load(db)
    finally:
        db.close()
    groups: dict[Any, list[int]] = {}
    for run in sorted(truth):
        groups.setdefault(kmap.get(run), []).append(run)
    results = {("none" if k is None else f"{k:g}"): _score(runs, truth, failures, plan, kb)
               for k, runs in groups.items()}
    first = next(iter(results.values()), None)
    curve = [{"band_k": k, "recall": r["detection"]["recall_pct"],
              "false_stops_per_100": r["detection"]["false_stops_per_100_motions"]} for k, r in results.items()]
    return {"results": results, "headline": _headline(first) if first else {}, "operating_curve": curve}


def _headline(r: dict) -> dict:
    return {"detection_recall_pct": r["detection"]["recall_pct"],
            "false_stops_per_100_motions": r["detection"]["false_stops_per_100_motions"],
            "failure_type_right_pct": r["classification"]["failure_type_pct"],
            "system_faults_named_pct": r["classification"]["system_fault_named_pct"],
            "cause_top1_pct": r["cause"]["top1_pct"], "cause_top3_pct": r["cause"]["top3_pct"],
            "moving_vs_still_pct": r["cause"]["moving_vs_still_pct"],
            "recovered_or_rightly_escalated_pct": r["recovery"]["recovered_or_rightly_escalated_pct"]}


def _ladder(plan: Any, node_id: str) -> list[str]:
    if plan is None:
        return [node_id]
    n = next((x for x in plan.walk() if x.id == node_id), None)
    return [node_id] + ([a.id for a in n.ancestors()] if n is not None else [])


def _score(runs: list[int], truth: dict, failures: dict, plan: Any, kb: Any) -> dict:
    """The figures of one campaign (one band half-width): detection, classification, cause, recovery, per kind."""
    # A recovery step starts from a failure state (pressed against what stopped the move, the
    # part between closing fingers): its node runs are recorded but not scored on their own.
    rows = [t for r in runs for t in truth[r] if not t["in_recovery"]]
    real = [t for t in rows if t["failure"]]
    ops = {n.id: n.operator for n in plan.walk()} if plan is not None else {}
    detection, confirmed = _score_detection(rows, real, failures)
    classification = _score_classification(confirmed, real, ops, kb)
    cause, cause_rows = _score_cause(confirmed)
    recovery = _score_recovery(confirmed, runs, truth, plan, ops, kb)
    per_kind = _score_per_kind(real, confirmed, cause_rows, failures, kb)
    return {"runs": len(runs), "node_runs": len(rows), "detection": detection, "classification": classification,
            "cause": cause, "recovery": recovery, "per_kind": dict(sorted(per_kind.items()))}


def _score_detection(rows: list[dict], real: list[dict], failures: dict) -> tuple[dict, list[tuple]]:
    """Recall, misses, false stops per 100 nominal motions, detection delay; and the confirmed (truth, failure) pairs."""
    linked = {t["event"] for t in real if t["event"] is not None}
    nominal_motions = [t for t in rows if t["motion"] and not t["failure"] and not t["faults_active"]]
    false_stops = []
    for t in rows:
        if t["failure"] or t["faults_active"]:
            continue
        for ev in t.get("events") or []:
            f = failures.get(ev)
            if f is not None and ev not in linked and f["symptom"] == "deviation":
                false_stops.append(f)
    false_confirmed = sum(bool((f["diagnosis"] or {}).get("confirmed")) for f in false_stops)
    other_alarms = sum(1 for t in rows if not t["failure"] and not t["faults_active"]
                       for ev in t.get("events") or [] if ev not in linked
                       and (failures.get(ev) or {}).get("symptom") != "deviation")
    confirmed, stopped_only, missed, delays = [], [], [], []
    for t in real:
        f = failures.get(t["event"]) if t["event"] is not None else None
        if f is None:
            missed.append(t)
        elif (f["diagnosis"] or {}).get("confirmed", True) is False:
            stopped_only.append(t)
        else:
            confirmed.append((t, f))
            s = (f["detection"] or {}).get("sample")
            if t["link"] == "same-node" and s is not None and t.get("onset") is not None:
                delays.append(int(s) - int(t["onset"]))
    provoked_no_failure = sum(1 for t in rows if t["provoked"] and not t["failure"])
    detection = {
        "real_failures": len(real), "confirmed": len(confirmed), "stopped_not_confirmed": len(stopped_only),
        "missed": len(missed), "recall_pct": _pct(len(confirmed), len(real)),
        "detected_later": sum(1 for t, _ in confirmed if t["link"] == "later"),
        "nominal_motions": len(nominal_motions), "false_stops": len(false_stops),
        "false_stops_confirmed": false_confirmed,
        "false_stops_per_100_motions": round(100.0 * len(false_stops) / len(nominal_motions), 2)
        if nominal_motions else None,
        "other_false_alarms": other_alarms,
        "provoked_without_failure": provoked_no_failure,
        "delay_samples_mean": round(float(np.mean(delays)), 2) if delays else None,
        "delay_samples_max": int(max(delays)) if delays else None,
        "missed_examples": [{"run": t["run"], "node": t["node"], "kind": _kind_of(t), "label": t["label"]}
                            for t in missed[:10]],
    }
    return detection, confirmed


def _score_classification(confirmed: list[tuple], real: list[dict], ops: dict, kb: Any) -> dict:
    """Failure type and affected body against the labels, the confusion per operation, system faults named."""
    typed = [(t, f) for t, f in confirmed if t.get("failure_type")]
    type_right = 0
    confusion: dict[str, dict[str, dict[str, int]]] = {}
    for t, f in confirmed:
        op = t["operation"] or ops.get(t["node"])
        got = _type_of(f["diagnosis"] or {}, op, kb) or "none"
        real_c = t.get("failure_type") or t["label"]
        row = confusion.setdefault(op, {}).setdefault(real_c, {})
        row[got] = row.get(got, 0) + 1
        if t.get("failure_type") and got == t["failure_type"]:
            type_right += 1
    body = [(t, f) for t, f in typed if (t["attributes"] or {}).get("affected_body")
            and ((f["diagnosis"] or {}).get("attributes") or {}).get("affected_body")]
    body_right = sum(1 for t, f in body if t["attributes"]["affected_body"] == f["diagnosis"]["attributes"]["affected_body"])
    fault_rows = [(t, f) for t, f in confirmed if t["faults"]]
    fault_named = sum(1 for t, f in fault_rows if (f["diagnosis"] or {}).get("family") == "system-fault")
    all_fault_rows = [t for t in real if t["faults"]]
    not_fault = [(t, f) for t, f in confirmed if not t["faults"]]
    wrongly_fault = sum(1 for t, f in not_fault if (f["diagnosis"] or {}).get("family") == "system-fault")
    classification = {
        "failure_type_n": len(typed), "failure_type_right": type_right,
        "failure_type_pct": _pct(type_right, len(typed)),
        "affected_body_n": len(body), "affected_body_pct": _pct(body_right, len(body)),
        "system_faults": len(all_fault_rows), "system_faults_named": fault_named,
        "system_fault_named_pct": _pct(fault_named, len(all_fault_rows)),
        "named_system_fault_wrongly": wrongly_fault,
        "confusion": confusion,
    }
    return classification


def _score_cause(confirmed: list[tuple]) -> tuple[dict, list[tuple]]:
    """Top-1/top-3 root causes against the provoked cause, moving versus still objects; and each row's hits."""
    caused = [(t, f) for t, f in confirmed if t.get("cause")]
    top1 = top3 = 0
    mv_n = mv_ok = 0
    cause_rows = []
    for t, f in caused:
        d = f["diagnosis"] or {}
        # a failure diagnosed as a system fault or an external exception is its own root cause
        cands = ([d["failure"]] if d.get("family") in ("system-fault", "external-exception")
                 and d.get("failure") else []) + \
            [c["nodes"][0] for c in d.get("causes") or [] if c.get("nodes")]
        if not cands and d.get("failure"):
            cands = [d["failure"]]      # nothing deeper to explain it by: the failure is its own account
        cands = list(dict.fromkeys(cands))
        ok = set(ACCEPTED_CAUSES.get(t["cause"], (t["cause"],)))
        h1 = bool(cands) and cands[0] in ok
        h3 = bool(ok & set(cands[:3]))
        top1 += h1
        top3 += h3
        if t["cause"] in OBJECT_CAUSES:
            mv_n += 1
            mv_ok += h1
        cause_rows.append((t, h1, h3, cands[0] if cands else None))
    cause = {"n": len(caused), "top1": top1, "top3": top3, "top1_pct": _pct(top1, len(caused)),
             "top3_pct": _pct(top3, len(caused)), "moving_vs_still_n": mv_n,
             "moving_vs_still_pct": _pct(mv_ok, mv_n)}
    return cause, cause_rows


def _score_recovery(confirmed: list[tuple], runs: list[int], truth: dict, plan: Any, ops: dict, kb: Any) -> dict:
    """Recovered (suitably or not), escalated rightly or wrongly, unresolved; retries; simulated time lost."""
    cats = {"recovered": 0, "recovered_unsuitable": 0, "escalated_rightly": 0, "escalated_wrongly": 0,
            "unresolved": 0}
    retries = []
    for t, f in confirmed:
        used = [r for r in f["recoveries"] if r["strategy"]]
        retries.append(len(used))
        won = next((r["strategy"] for r in reversed(used) if r["outcome"] == "sub-plan done"), None)
        fit = SUITABLE.get(t.get("cause") or "", ())
        if fit and (t["attributes"] or {}).get("part_status") in ("moved", "lost"):
            fit = fit + PART_STRATEGIES     # the collision displaced the part: putting it right suits
        if f["outcome"] == "recovered":
            cats["recovered" if (not fit or won in fit) else "recovered_unsuitable"] += 1
        elif f["outcome"] == "escalated":
            listed = set()
            for nid in _ladder(plan, f["node"]):
                op = kb.operators.get(ops.get(nid)) if kb is not None and ops.get(nid) else None
                listed |= set(getattr(op, "recovery", []) or [])
            right = bool(t["faults"]) or not (set(fit) & listed) if fit else bool(t["faults"])
            cats["escalated_rightly" if right else "escalated_wrongly"] += 1
        else:
            cats["unresolved"] += 1
    n_rec = len(confirmed)
    # simulated time lost: a run's simulated duration beyond that of the clean runs
    def duration(run: int) -> float:
        rs = truth[run]
        return float(rs[-1]["sim_t1"] - rs[0]["sim_t0"]) if rs else 0.0
    clean = [duration(r) for r in runs if not any(t["failure"] or t.get("events") for t in truth[r])]
    base = float(np.median(clean)) if clean else None
    lost = []
    for r in runs:
        n = sum(t["failure"] for t in truth[r])
        if n and base is not None:
            lost.append((duration(r) - base) / n)
    recovery = {"n": n_rec, **cats,
                **{f"{k}_pct": _pct(v, n_rec) for k, v in cats.items()},
                "recovered_or_rightly_escalated_pct": _pct(cats["recovered"] + cats["recovered_unsuitable"]
                                                           + cats["escalated_rightly"], n_rec),
                "retries_mean": round(float(np.mean(retries)), 2) if retries else None,
                "sim_time_lost_per_failure_s": round(float(np.mean(lost)), 3) if lost else None,
                "clean_run_sim_s": round(base, 3) if base is not None else None}
    return recovery


def _score_per_kind(real: list[dict], confirmed: list[tuple], cause_rows: list[tuple], failures: dict,
                    kb: Any) -> dict[str, dict]:
    """The detection, type and cause counts per kind of truth (provocation or fault)."""
    per_kind: dict[str, dict] = {}
    for t in real:
        k = per_kind.setdefault(_kind_of(t), {"real": 0, "confirmed": 0, "missed": 0, "type_n": 0, "type_right": 0,
                                              "cause_n": 0, "cause_top1": 0, "recovered_or_rightly": 0})
        k["real"] += 1
        f = failures.get(t["event"]) if t["event"] is not None else None
        if f is None:
            k["missed"] += 1
    for t, f in confirmed:
        k = per_kind[_kind_of(t)]
        k["confirmed"] += 1
        if t.get("failure_type"):
            k["type_n"] += 1
            k["type_right"] += _type_of(f["diagnosis"] or {}, t["operation"], kb) == t["failure_type"]
    for t, h1, _, _ in cause_rows:
        k = per_kind[_kind_of(t)]
        k["cause_n"] += 1
        k["cause_top1"] += h1
    return per_kind
