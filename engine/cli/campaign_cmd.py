"""``cellsup campaign [PLAN]``: many supervised runs, scored against the simulation's ground truth.

    cellsup campaign --runs 100 --seed 90000 --band-k 4 6 8 --out campaign

See :mod:`engine.campaign` for what is drawn, run and scored.
"""
from __future__ import annotations

import argparse
import json
import sys

__all__ = ["register", "run"]

EXAMPLE = """\
example:
  cellsup campaign --runs 100 --seed 90000 --band-k 4 6 8 --out campaign
      100 runs of the built-in pick-and-place with the default mix, once per band k;
      campaign/report.json, summary.md, confusion-*.png, operating-curve.png, journal.db

mix file (--mix):
  nominal: 0.2          # share of runs with nothing provoked
  per_run: 1            # provocations/faults drawn in every other run
  provoke:
    - {kind: object-moving, nodes: [approach-grasp, transfer], weight: 2}
  faults:
    - {kind: ft-dropout, nodes: [approach-ungrasp]}
"""


def register(sub) -> None:
    p = sub.add_parser("campaign", help="score the supervisor over many runs against the ground truth",
                       description="Run N supervised runs of a plan on the simulated cell, each with provoked "
                                   "errors and system faults drawn from its own seed, and score detection, "
                                   "classification, cause and recovery against what really happened.",
                       epilog=EXAMPLE, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("plan", nargs="?", metavar="PLAN", help="plan YAML file (default: the built-in pick-and-place)")
    p.add_argument("--runs", type=int, default=100, help="supervised runs per band k (default 100)")
    p.add_argument("--seed", type=int, default=0, help="campaign seed; run i uses (seed, i) (default 0)")
    p.add_argument("--mix", metavar="FILE.yaml",
                   help="what to provoke and inject, where and how often (default: every supervised "
                        "provocation kind and every fault kind, 20%% nominal runs)")
    p.add_argument("--band-k", type=float, nargs="+", default=[6.0], metavar="K",
                   help="band half-width(s) in standard deviations; several give the operating curve "
                        "(default 6)")
    p.add_argument("--out", default="cellsup-campaign", help="output folder (default ./cellsup-campaign)")
    p.add_argument("--nominal-runs", type=int, default=8, help="nominal training runs for the bands (default 8)")
    p.add_argument("--max-retries", type=int, default=2, help="recovery attempts per node (default 2)")
    p.add_argument("--json", action="store_true", help="print the whole report as JSON")
    from engine.cli.cell_link import add_cell_options

    add_cell_options(p, cell_help="run the campaign on the simulated cell served at this OPC UA endpoint "
                                  "(`cellsup cell serve`) instead of one in this process")
    p.set_defaults(func=run)


def run(args) -> int:
    from engine.campaign import progress_printer, run_campaign

    from engine.cli import progress

    say = progress_printer(sys.stderr) if progress.enabled() else None   # -q / CELLSUP_PROGRESS=off
    kwargs = dict(runs=args.runs, seed=args.seed, mix=args.mix, band_k=args.band_k, out=args.out,
                  nominal_runs=args.nominal_runs, max_retries=args.max_retries, progress=say)
    if getattr(args, "cell", None):
        from engine.campaign.runner import check_campaign
        from engine.cli.cell_link import open_harness

        check_campaign(args.plan, **kwargs)   # bad input is refused before connecting
        with open_harness(args, needs_simulation="a campaign") as harness:
            report = run_campaign(args.plan, harness=harness, **kwargs)
    else:
        report = run_campaign(args.plan, **kwargs)
    if args.json:
        print(json.dumps(report, indent=2, sort_keys=True))
        return 0
    h = report["headline"]
    t = report["timing"]
    print(f"campaign {report['plan']}: {report['runs']} runs x {len(report['band_k'])} band k, seed "
          f"{report['seed']} ({t['runs_per_s']} runs/s)")
    print(_headline_text(h))
    if len(report["band_k"]) > 1:
        print("operating curve: " + ", ".join(
            f"k={c['band_k']}: recall {c['recall']}%, {c['false_stops_per_100']} false stops per 100"
            for c in report["operating_curve"]))
    print(f"written to {args.out}/: report.json, summary.md, journal.db, "
          + ", ".join(report.get("plots", [])))
    return 0


def _headline_text(h: dict) -> str:
    def f(v):
        return "-" if v is None else f"{v:g}"
    return (f"detection recall {f(h['detection_recall_pct'])}%, false stops {f(h['false_stops_per_100_motions'])}"
            f" per 100 nominal motions; failure type right {f(h['failure_type_right_pct'])}%; system faults named "
            f"{f(h['system_faults_named_pct'])}%; cause top-1 {f(h['cause_top1_pct'])}% (top-3 "
            f"{f(h['cause_top3_pct'])}%, moving vs still {f(h['moving_vs_still_pct'])}%); recovered or rightly "
            f"escalated {f(h['recovered_or_rightly_escalated_pct'])}%")
