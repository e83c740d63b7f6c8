"""``cellsup demo``: placeholder until the supervisor lands (issue 5 replaces this module)."""
from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("demo", help="the main job: train, learn, supervise a pick-and-place, report")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", default="cellsup-demo")
    p.set_defaults(func=run)


def run(args) -> int:
    print("cellsup demo: the supervisor is not built yet; nothing to run.")
    return 0
