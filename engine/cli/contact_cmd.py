"""``cellsup learn-contact JOURNAL... --out FILE [--source TEXT] [--json]``: learn the moving/still
reading of a contact from campaign journals.

    cellsup campaign --mix examples/mixes/moving-and-still.yaml --runs 500 --seed 7000 --out c7000
    cellsup learn-contact c7000/journal.db --out kb/learned/contact-motion.yaml

See :mod:`engine.campaign.contact` for what is learned and how the supervisor reads it.
"""
from __future__ import annotations

import json

__all__ = ["register", "run"]


def register(sub) -> None:
    p = sub.add_parser("learn-contact", help="learn the moving/still reading of a contact from campaign journals",
                       description="Pair every probed contact of the journals' confirmed collisions with the "
                                   "object's real motion, grow a vote of CONDIS trees on them (one tree with "
                                   "--members 1) and write their leaves as the model the supervisor reads "
                                   "contacts with.")
    p.add_argument("journals", nargs="+", metavar="JOURNAL",
                   help="journal.db files of campaigns that provoke moving and still objects")
    p.add_argument("--out", required=True, metavar="FILE.yaml",
                   help="the model file to write (the shipped one: kb/learned/contact-motion.yaml)")
    p.add_argument("--source", default=None, help="what the journals are, for the file's header (default: their paths)")
    p.add_argument("--members", type=int, default=None, metavar="N",
                   help="trees in the vote; 1: one tree (default 25)")
    p.add_argument("--json", action="store_true", help="print the model's training figures as JSON")
    p.set_defaults(func=run)


def run(args) -> int:
    from engine.campaign.contact import MEMBERS, learn_from_journals, model_summary
    from engine.campaign.mix import CampaignError

    members = MEMBERS if args.members is None else args.members
    if members < 1:
        raise CampaignError("give at least 1 tree", path="--members", code="CP120")
    spec = learn_from_journals(args.journals, args.out, source=args.source, members=members)
    if args.json:
        print(json.dumps({"out": str(args.out), "rules": len(spec["rules"]), **spec["trained"]}, indent=2))
    else:
        print(model_summary(spec, args.out))
    return 0
