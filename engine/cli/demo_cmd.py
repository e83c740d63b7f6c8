"""``cellsup demo``: the main job on the built-in KB and the simulated cell.

Nominal training, provoked-error training, SKIL learning, rule export and
hot-load, then a supervised Pick-and-Place with provoked failures of several
kinds and a system fault; progress on stderr, the summary on stdout, files in
``--out`` (see :mod:`engine.demo`).
"""
from __future__ import annotations

import json
import sys

__all__ = ["register", "run"]


def register(sub) -> None:
    p = sub.add_parser("demo", help="the main job: train, learn, supervise a pick-and-place, report",
                       description="Train the simulated B-LEARN cell (nominal and provoked-error runs), learn "
                                   "diagnosis rules with SKIL, then supervise a Pick-and-Place with provoked "
                                   "failures; writes the journal, report.json, learned rules and plots to --out.")
    p.add_argument("--seed", type=int, default=0, help="simulation seed (same seed, same run)")
    p.add_argument("--out", default="cellsup-demo", help="output folder (default: ./cellsup-demo)")
    p.add_argument("--fault", default="ft-dropout",
                   help="system fault shown in the last run (a cell fault kind, or 'none'; default ft-dropout)")
    p.add_argument("--episodes", type=int, default=60,
                   help="provoked-error training episodes per operation (default 60; small for a quick run)")
    p.add_argument("--nominal-runs", type=int, default=12, help="nominal training runs of the plan (default 12)")
    p.add_argument("--quick", action="store_true",
                   help="the same pipeline with small counts (8 episodes per operation, 3 nominal runs): "
                        "a few seconds, for a smoke test")
    p.add_argument("--train-only", action="store_true",
                   help="stop after learning: write the rules learned from the simulated training to "
                        "--out/learned/ (how kb/learned/ is made)")
    p.add_argument("--stop", choices=("auto", "R1.1", "R1.2"), default="auto",
                   help="SKIL's R1 stop rule for the learning (default auto: chosen by cross-validation on the "
                        "training examples; kb/learned/ uses R1.2)")
    p.add_argument("--transform", choices=("auto", "R5.1", "R5.2", "midpoints"), default="auto",
                   help="SKIL's R5 signals to symbols (default auto; kb/learned/ uses R5.2)")
    p.add_argument("--partition", choices=("auto", "binary", "multiway"), default="auto",
                   help="SKIL's R4 partition (default auto; kb/learned/ uses binary)")
    p.add_argument("--campaign-runs", type=int, default=20, metavar="N",
                   help="runs of the short campaign scored against the ground truth at the end (default 20; "
                        "0: none)")
    p.add_argument("--json", action="store_true", help="print the whole report as JSON")
    from engine.cli.cell_link import add_cell_options

    add_cell_options(p, cell_help="run the whole demo on the simulated cell served at this OPC UA endpoint "
                                  "(`cellsup cell serve`): its training, provocations and campaign go through "
                                  "the server's simulation control object")
    p.set_defaults(func=run)


def run(args) -> int:
    from engine.demo import run_demo
    from engine.supervisor.harness import HarnessError, SimHarness

    fault = None if args.fault in (None, "", "none") else args.fault
    if fault is not None and fault not in SimHarness.fault_kinds():
        raise HarnessError(f"--fault {fault}: unknown fault kind (known: {', '.join(SimHarness.fault_kinds())})",
                           path="--fault", code="RN101")
    if args.quick:
        args.episodes, args.nominal_runs = 8, 3
        args.campaign_runs = min(args.campaign_runs, 4)
    if args.campaign_runs < 0:
        raise HarnessError("--campaign-runs must be >= 0", path="<command line>", code="RN106")
    if args.episodes < 4 or args.nominal_runs < 2:
        raise HarnessError("--episodes must be >= 4 and --nominal-runs >= 2", path="<command line>", code="RN106")
    from engine.cli import progress

    say = (lambda t: print(t, file=sys.stderr, flush=True)) if progress.enabled() else None
    cell = None
    if getattr(args, "cell", None):
        import copy

        from engine.cli.cell_link import open_harness

        def served(seed: int):
            # the demo provokes errors and runs training episodes: a served simulated cell only
            at = copy.copy(args)
            at.seed = seed
            return open_harness(at, needs_simulation="the demo")
        cell = served
    report = run_demo(seed=args.seed, out=args.out, fault=fault or "", episodes=args.episodes,
                      nominal_runs=args.nominal_runs, progress=say, train_only=args.train_only,
                      campaign_runs=args.campaign_runs, skil_settings=_skil_settings(args),
                      bar=progress.Progress if progress.enabled() else None, cell=cell)
    if args.json:
        print(json.dumps(report, indent=2, default=str))
        return 0
    if args.train_only:
        for r in report["learned"]:
            print(f"learned {r['operation']}: {r['rules']} rules from {r['n_examples']} examples -> {r['path']}")
        return 0
    print(f"cellsup demo (seed {args.seed}): {report['summary']['runs']} supervised runs, "
          f"{report['summary']['failures']} failures, {report['timings']['total_s']:.1f} s")
    for r in report["runs"]:
        print(f"\n{r['title']}: {r['status']}")
        for f in r["failures"]:
            levels = " < ".join(f["classification"] or [])
            cause = (f["explanation"][0]["nodes"][0] if f.get("explanation") else None)
            rec = ", ".join(x["strategy"] for x in f["recoveries"] if x.get("strategy")) or "none"
            print(f"  event {f['event']}: {f['node']}: {levels}"
                  + (f" (caused by {cause})" if cause else "")
                  + f"; recovery: {rec}; {f['outcome']}")
            if (f.get("operator") or {}).get("classification"):
                print(f"    the operator classified it: {' > '.join(f['operator']['classification'])}")
        for x in r.get("relearned", []):
            print(f"  re-learned {x['operation']} from {x['n_examples']} examples: {x['rules']} rules, "
                  + ("hot-loaded" if x.get("loaded") else "REFUSED (old rules kept)"))
    if report.get("campaign"):
        from engine.cli.campaign_cmd import _headline_text

        c = report["campaign"]
        print(f"\ncampaign of {c['runs']} runs (seed {c['seed']}), against the ground truth: "
              + _headline_text(c["headline"]))
    print(f"\nwritten to {args.out}/: report.json, journal.db, examples.db, learned/*.clp, plots/*.png, "
          "operator-answers.yaml"
          + (", campaign/" if report.get("campaign") else ""))
    print(f"ask why: cellsup explain --event ID --journal {args.out}/journal.db")
    return 0


def _skil_settings(args) -> dict | None:
    """The fixed SKIL settings given on the command line, or None when all are auto."""
    given = {"stop": args.stop, "transform_features": args.transform, "partition": args.partition}
    fixed = {k: v for k, v in given.items() if v != "auto"}
    return fixed or None
