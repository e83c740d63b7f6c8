"""Learning the ``contact-motion`` reading from campaigns: what the hold and the probe recorded,
against what really happened (:mod:`engine.supervisor.contact` applies what is learned here).

A campaign whose mix provokes moving and still objects (``cellsup campaign --mix``) leaves in
its journal, for every confirmed collision, the features of the contact the supervisor
recorded (the diagnosis's ``contact`` record) and, in the harness's own table, the object's
real motion. :func:`rows_from_journal` pairs them; :func:`learn_contact_model` grows a CONDIS
tree (:class:`learning.Condis`) on the pairs and returns its leaves as rules;
:func:`write_contact_model` writes them for :class:`~engine.supervisor.contact.ContactModel`.
``python -m engine.campaign.contact JOURNAL... --out FILE`` does all three.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any, Iterable, Mapping

import numpy as np

from engine.supervisor.contact import FEATURES, contact_vector

__all__ = ["rows_from_journal", "learn_contact_model", "write_contact_model", "main"]

#: The real causes an object's motion is read from.
MOTION_OF = {"unexpected-moving-object": "moving", "unexpected-stopped-object": "still"}


def rows_from_journal(journal: str | Path) -> list[dict]:
    """Every confirmed collision with a provoked object in a campaign journal whose contact
    was probed: ``{"operation", "contact", "truth": moving | still}`` (the truth from the
    harness's ``truth`` table, the contact from the supervisor's diagnosis)."""
    from engine.journal import open_readonly, read_truth

    db = open_readonly(journal)
    try:
        truth = read_truth(db)
        episode_of = {ev: (run, ep) for ev, run, ep in db.execute(
            "SELECT id, run, episode FROM events WHERE kind='failure'")}
        diagnosis: dict[tuple, dict] = {}
        for run, ep, data in db.execute("SELECT run, episode, data FROM diagnoses ORDER BY id"):
            diagnosis.setdefault((run, ep), json.loads(data))
    finally:
        db.close()
    rows = []
    for t in truth:
        if t["in_recovery"] or not t["failure"] or t.get("cause") not in MOTION_OF or t["event"] not in episode_of:
            continue
        d = diagnosis.get(episode_of[t["event"]]) or {}
        contact = d.get("contact") or {}
        if d.get("confirmed", True) is False or "probe_first" not in contact:
            continue
        rows.append({"operation": t["operation"], "contact": contact, "truth": MOTION_OF[t["cause"]]})
    return rows


def learn_contact_model(rows: Iterable[Mapping[str, Any]], **condis: Any) -> dict:
    """Grow a CONDIS tree on ``rows`` (:func:`rows_from_journal`) and return its leaves as the
    model's spec (:class:`ContactModel`); ``condis``: settings for :class:`learning.Condis`."""
    from learning import Condis

    rows = list(rows)
    if not rows:
        raise ValueError("no probed contacts with a known motion to learn from")
    X = np.array([contact_vector(r["contact"], r["operation"]) for r in rows])
    y = np.array([r["truth"] for r in rows])
    clf = Condis(discrete_features=[0], **condis).fit(X, y)
    rules = []
    for r in clf.rules(list(FEATURES)):
        cond = {f: [None if lo == -np.inf else float(lo), None if hi == np.inf else float(hi)]
                for f, (lo, hi) in r.conditions.items()}
        rules.append({"if": cond, "then": str(r.conclusion.get("class")), "support": int(r.support),
                      "error": round(float(r.error), 4)})
    counts = {str(c): int((y == c).sum()) for c in np.unique(y)}
    return {"features": list(FEATURES), "rules": rules,
            "trained": {"examples": len(rows), "classes": counts, "accuracy": round(float(clf.score(X, y)), 4)}}


def write_contact_model(spec: Mapping[str, Any], path: str | Path, *, source: str = "") -> None:
    """Write a model spec as YAML, with a header saying where it came from."""
    import yaml

    head = ("# Learned reading of a contact after a stop: moving or still (engine/supervisor/contact.py).\n"
            + (f"# Trained on: {source}\n" if source else "")
            + "# Each rule: the features' intervals [lo, hi[ (null: unbounded) => the reading.\n")
    text = yaml.safe_dump(json.loads(json.dumps(spec)), sort_keys=False, width=120, default_flow_style=None)
    Path(path).write_text(head + text, encoding="utf-8")


def main(argv: list[str] | None = None) -> int:
    """Learn the reading from campaign journals and write it (see the module doc)."""
    ap = argparse.ArgumentParser(prog="python -m engine.campaign.contact",
                                 description="learn the moving/still reading of a contact from campaign journals")
    ap.add_argument("journals", nargs="+", help="journal.db files of campaigns with moving and still objects")
    ap.add_argument("--out", required=True, help="the model file to write (kb/learned/contact-motion.yaml)")
    ap.add_argument("--source", default=None, help="what the journals are, for the file's header "
                                                   "(default: their paths)")
    args = ap.parse_args(argv)
    rows = []
    for j in args.journals:
        if not Path(j).is_file():
            print(f"{j}: no such journal", file=sys.stderr)
            return 1
        rows += rows_from_journal(j)
    if not rows:
        print("no probed contacts with a known motion in " + ", ".join(args.journals), file=sys.stderr)
        return 1
    spec = learn_contact_model(rows)
    write_contact_model(spec, args.out, source=args.source or ", ".join(args.journals))
    print(f"{args.out}: {len(spec['rules'])} rules from {len(rows)} contacts "
          f"({spec['trained']['classes']}), training accuracy {spec['trained']['accuracy']:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
