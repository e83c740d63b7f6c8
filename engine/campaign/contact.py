"""Learning the ``contact-motion`` reading from campaigns: what the hold and the probe recorded,
against what really happened (:mod:`engine.supervisor.contact` applies what is learned here).

A campaign whose mix provokes moving and still objects (``cellsup campaign --mix``) leaves in
its journal, for every confirmed collision, the features of the contact the supervisor
recorded (the diagnosis's ``contact`` record) and, in the harness's own table, the object's
real motion. :func:`rows_from_journal` pairs them; :func:`learn_contact_model` grows a CONDIS
tree (:class:`learning.Condis`) on the pairs and returns its leaves as rules;
:func:`write_contact_model` writes them for :class:`~engine.supervisor.contact.ContactModel`.
``cellsup learn-contact JOURNAL... --out FILE`` (or ``python -m engine.campaign.contact``, the same
arguments) does all three (:func:`learn_from_journals`).
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any, Iterable, Mapping

import numpy as np

from kb.fileio import replace_file

from engine.supervisor.contact import FEATURES, contact_vector

__all__ = ["MEMBERS", "rows_from_journal", "learn_contact_model", "write_contact_model", "learn_from_journals", "model_summary",
           "main"]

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


#: Trees in the shipped vote (``learn_contact_model``'s default): on the training campaigns
#: (seeds 7000, 8000, 9000, each held out in turn) 25 bagged trees read 92-94 % of the held-out
#: contacts right, one tree 90-92 %.
MEMBERS = 25


def learn_contact_model(rows: Iterable[Mapping[str, Any]], *, members: int = MEMBERS, **condis: Any) -> dict:
    """Grow CONDIS trees on ``rows`` (:func:`rows_from_journal`) and return their leaves as the
    model's spec (:class:`ContactModel`): with ``members`` > 1, a vote of that many trees, each
    grown on a bootstrap sample of the rows (:class:`learning.RuleEnsemble`, bagging); with 1,
    one tree (:class:`learning.Condis`, ``condis``: its settings)."""
    rows = list(rows)
    if not rows:
        raise ValueError("no probed contacts with a known motion to learn from")
    X = np.array([contact_vector(r["contact"], r["operation"]) for r in rows])
    y = np.array([r["truth"] for r in rows])
    bound = lambda v: None if not np.isfinite(v) else float(v)  # noqa: E731
    counts = {str(c): int((y == c).sum()) for c in np.unique(y)}
    if int(members) > 1:
        from learning import RuleEnsemble

        vote = RuleEnsemble(n_estimators=int(members), method="bagging", stop="R1.2", random_state=0).fit(X, y)
        rules = [{"if": {f: [bound(lo), bound(hi)] for f, (lo, hi) in v.conditions.items()},
                  "votes": {str(c): int(w) for c, w in v.weights.items()}, "support": int(v.support)}
                 for v in vote.votes(list(FEATURES))]
        trained = {"examples": len(rows), "classes": counts, "members": int(members),
                   "accuracy": round(float(vote.score(X, y)), 4),
                   "out_of_bag_accuracy": round(1.0 - float(vote.oob_errors_) / len(rows), 4)}
        return {"features": list(FEATURES), "vote": True, "rules": rules, "trained": trained}
    from learning import Condis

    clf = Condis(discrete_features=[0], **condis).fit(X, y)
    rules = []
    for r in clf.rules(list(FEATURES)):
        cond = {f: [bound(lo), bound(hi)] for f, (lo, hi) in r.conditions.items()}
        rules.append({"if": cond, "then": str(r.conclusion.get("class")), "support": int(r.support),
                      "error": round(float(r.error), 4)})
    return {"features": list(FEATURES), "rules": rules,
            "trained": {"examples": len(rows), "classes": counts, "accuracy": round(float(clf.score(X, y)), 4)}}


def write_contact_model(spec: Mapping[str, Any], path: str | Path, *, source: str = "") -> None:
    """Write a model spec as YAML, with a header saying where it came from."""
    import yaml

    head = ("# Learned reading of a contact after a stop: moving or still (engine/supervisor/contact.py).\n"
            + (f"# Trained on: {source}\n" if source else "")
            + ("# A vote: the rules that hold (one of each tree) add their votes; the most votes is the reading.\n"
               if spec.get("vote") else "")
            + "# Each rule: the features' intervals [lo, hi[ (null: unbounded) => the reading.\n")
    text = yaml.safe_dump(json.loads(json.dumps(spec)), sort_keys=False, width=120, default_flow_style=None)
    replace_file(path, head + text)


def learn_from_journals(journals: Iterable[str | Path], out: str | Path, *, source: str | None = None,
                        members: int = MEMBERS) -> dict:
    """Learn the reading from campaign journals and write it to ``out``; returns the model's spec.

    Raises :class:`~engine.journal.JournalError` (JN100/JN101) for a journal that is not there or
    is not one, and :class:`~engine.campaign.mix.CampaignError` CP130 when they hold no probed
    contact with a known motion, CP131 when ``out`` cannot be written; nothing is written then.
    """
    from .mix import CampaignError

    journals = [str(j) for j in journals]
    rows = []
    for j in journals:
        rows += rows_from_journal(j)
    if not rows:
        raise CampaignError("no probed contacts with a known motion: give journals of campaigns that provoke "
                            "moving and still objects (--mix examples/mixes/moving-and-still.yaml)",
                            path=", ".join(journals), code="CP130")
    spec = learn_contact_model(rows, members=members)
    try:
        write_contact_model(spec, out, source=source or ", ".join(journals))
    except OSError as exc:
        raise CampaignError(f"cannot write the model: {exc.strerror or exc}", path=str(out), code="CP131") from None
    return spec


def main(argv: list[str] | None = None) -> int:
    """Learn the reading from campaign journals and write it (see the module doc)."""
    from kb.errors import CellsupError

    ap = argparse.ArgumentParser(prog="python -m engine.campaign.contact",
                                 description="learn the moving/still reading of a contact from campaign journals")
    ap.add_argument("journals", nargs="+", help="journal.db files of campaigns with moving and still objects")
    ap.add_argument("--out", required=True, help="the model file to write (kb/learned/contact-motion.yaml)")
    ap.add_argument("--source", default=None, help="what the journals are, for the file's header "
                                                   "(default: their paths)")
    ap.add_argument("--members", type=int, default=MEMBERS,
                    help=f"trees in the vote; 1: one tree (default {MEMBERS})")
    args = ap.parse_args(argv)
    try:
        spec = learn_from_journals(args.journals, args.out, source=args.source, members=args.members)
    except CellsupError as exc:
        print(str(exc), file=sys.stderr)
        return 1
    print(model_summary(spec, args.out))
    return 0


def model_summary(spec: Mapping[str, Any], out: str | Path) -> str:
    """One line on a learned model: its rules, the contacts and classes it came from, its training accuracy."""
    t = spec["trained"]
    what = f"a vote of {t['members']} trees, " if spec.get("vote") else ""
    oob = f", out-of-bag {t['out_of_bag_accuracy']:.3f}" if "out_of_bag_accuracy" in t else ""
    return (f"{out}: {what}{len(spec['rules'])} rules from {t['examples']} contacts ({t['classes']}), "
            f"training accuracy {t['accuracy']:.3f}{oob}")


if __name__ == "__main__":
    sys.exit(main())
