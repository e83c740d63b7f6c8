"""``cellsup run PLAN``: supervise a plan on the simulated cell and tell what happens as it goes.

    cellsup run examples/plans/pick-and-place.yaml --provoke object-still@approach-ungrasp \\
        --operator examples/operator-answers.yaml --journal run.db

Before supervising, the plan is run ``--nominal-runs`` times to learn the
nominal bands of its motions (nominal training); the learned rules are those
of the KB (``kb/learned/``) plus any ``--rules FILE.clp``. Every input (plan,
answers file, rule files, ``--provoke``/``--fault`` targets) is checked
before the cell starts: a bad one gives ``path:line: [CODE] message`` and
nothing runs.
"""
from __future__ import annotations

import json
import sys
from dataclasses import replace
from pathlib import Path

from kb.errors import escape_name

__all__ = ["register", "run"]

DEFAULT_JOURNAL = "cellsup-journal.db"


def register(sub) -> None:
    p = sub.add_parser("run", help="supervise a plan on the simulated cell",
                       description="Supervise a hierarchical plan on the simulated B-LEARN cell: dispatch, "
                                   "monitor, diagnose, recover or escalate; a readable account as it goes.")
    p.add_argument("plan", metavar="PLAN", help="plan YAML file (see examples/plans/)")
    p.add_argument("--seed", type=int, default=0, help="simulation seed")
    p.add_argument("--provoke", action="append", default=[], metavar="KIND@NODE",
                   help="provoke an error when NODE runs (object, object-still, object-moving, slippage, "
                        "missing-part, feeder-empty, wrong-tool, misplaced-part); repeatable")
    p.add_argument("--fault", action="append", default=[], metavar="KIND[@NODE]",
                   help="inject a system fault (ft-dropout, controller-not-answering ...) from the start "
                        "or when NODE runs; repeatable")
    p.add_argument("--operator", metavar="interactive|FILE",
                   help="who answers the supervisor's questions: a prompt, or an answers file")
    p.add_argument("--journal", default=DEFAULT_JOURNAL, help=f"journal file (default {DEFAULT_JOURNAL})")
    p.add_argument("--rules", action="append", default=[], metavar="FILE.clp",
                   help="extra (learned) rule files to load, e.g. a demo's learned/*.clp; repeatable")
    p.add_argument("--store", metavar="PATH.db",
                   help="example store: the operator's classifications are added to it as examples")
    p.add_argument("--relearn-after", type=int, default=3, metavar="N",
                   help="with --store: re-learn an operation after N new operator examples and hot-load "
                        "the rules (default 3; 0: never)")
    p.add_argument("--learned-dir", default="learned", metavar="DIR",
                   help="with --store: where re-learned rule files are written (default ./learned)")
    p.add_argument("--nominal-runs", type=int, default=8,
                   help="nominal training runs before supervising, for the bands (default 8; 0: no bands)")
    p.add_argument("--band-k", type=float, default=6.0, help="band half-width in standard deviations")
    p.add_argument("--max-retries", type=int, default=2, help="recovery attempts per node")
    p.add_argument("--trust", action="store_true", help="load --rules without the safety check")
    p.add_argument("--json", action="store_true", help="print the run report as JSON at the end")
    from engine.cli.cell_link import add_cell_options

    add_cell_options(p)
    p.set_defaults(func=run)


def run(args) -> int:
    # Supervision runs in a child process watched by this one: a rule set that
    # crashes CLIPS or hangs a run cannot take the guardian down with it.
    import copy

    from engine.clips import sandbox
    from engine.cli import report_error

    own = {str(Path(r)) for r in args.rules}
    code = sandbox.guarded(lambda: _run(args), report=lambda exc: report_error(exc, args),
                           then="supervision goes on with the last good rules" if own else
                           "supervision stopped (there are no earlier rules to go on with)")
    fault = sandbox.LAST_FAULT
    if fault is None or not own:
        return code
    if not own & set(fault["files"]):
        print("the fault is in the knowledge base's own rules, not in --rules: supervision stopped",
              file=sys.stderr)
        return 1
    # The last good rules: the knowledge base's own, before the --rules files were loaded.
    # The cell stopped with the process that died: the plan starts again from a reset cell.
    print(f"supervision goes on with the knowledge base's own rules, without "
          f"{', '.join(escape_name(str(f)) for f in sorted(own))}; "
          f"the plan starts again on a reset cell (the faulty run is closed in the journal as a "
          f"knowledge-base fault)", file=sys.stderr, flush=True)
    again = copy.copy(args)
    again.rules = []
    sandbox.guarded(lambda: _run(again), report=lambda exc: report_error(exc, again),
                    then="supervision stopped (there are no earlier rules to go on with)")
    return 1  # the --rules files are faulty: the command fails, whatever the plan did after


def _run(args) -> int:
    from engine.cli.progress import Progress
    from engine.clips import Engine
    from engine.journal import Journal
    from engine.plans import load_plan
    from engine.supervisor.dispatcher import Supervisor
    from engine.supervisor.harness import HarnessError, SimHarness, parse_targets
    from engine.tutor import Trainer, operator_from_arg
    from kb.loader import load_kb

    # Everything the user gave is checked before the cell starts.
    kb = load_kb()
    plan = load_plan(args.plan, kb=kb)
    from engine.errors import PlanError
    from engine.supervisor.cellport import check_positions

    missing = check_positions(plan)
    if missing:
        raise PlanError(diagnostics=missing)
    operator = operator_from_arg(args.operator, kb)
    provokes = parse_targets(args.provoke, plan, SimHarness.provoke_kinds(), option="--provoke",
                             node_required=True)
    faults = parse_targets(args.fault, plan, SimHarness.fault_kinds(), option="--fault", node_required=False)
    if args.nominal_runs == 1 or args.nominal_runs < 0:
        raise HarnessError("--nominal-runs is 0 (no bands) or at least 2", path="--nominal-runs", code="RN106")
    if args.relearn_after < 0:
        raise HarnessError("--relearn-after is 0 (never) or a number of new examples", path="--relearn-after",
                           code="RN106")
    if args.rules:
        # A rule file given here replaces the KB's learned file of the same name.
        names = {Path(r).name for r in args.rules}
        kb = replace(kb, learned_files=[p for p in kb.learned_files if p.name not in names])
    engine = Engine(kb)
    if args.rules:
        engine.load_rules(args.rules, trust=args.trust)

    def account(kind: str, text: str, data: dict) -> None:
        if not args.json:
            print(f"{kind:>10}  {text}", flush=True)   # shown escaped by the command line

    from engine.cli.cell_link import open_harness

    with open_harness(args) as harness:
        bands = {}
        if args.nominal_runs:
            trainer = Trainer(kb, engine, store=None, out_dir=".", k=args.band_k)
            with Progress(args.nominal_runs, f"nominal training runs of {plan.name}") as bar:
                traces = harness.nominal_traces(
                    plan, lambda: Supervisor(kb, engine, port=harness.new_port(plan), before_node=harness.before_node),
                    args.nominal_runs, progress=bar.update)
            bands = trainer.fit_bands(traces)
        harness.arm(provokes, faults)
        harness.reset(plan)
        store = None
        tutor = None
        if args.store:
            from learning.store import ExampleStore

            store = ExampleStore(args.store)
            tutor = Trainer(kb, engine, store, args.learned_dir, relearn_after=args.relearn_after, k=args.band_k)
        try:
            with Journal(args.journal) as journal:
                sup = Supervisor(kb, engine, journal=journal, port=harness.new_port(plan),
                                 before_node=harness.before_node, bands=bands, operator=operator, trainer=tutor,
                                 max_retries=args.max_retries, seed=args.seed, observer=account)
                report = harness.supervise(sup, plan)
        finally:
            if store is not None:
                store.close()
    if args.json:
        print(json.dumps(report.to_dict(), indent=2, default=str))
    else:
        journal = escape_name(str(args.journal))
        print(f"\n{plan.name}: {report.status} ({len(report.failures)} failure(s), "
              f"{report.duration_s:.2f} s); journal {journal}")
        for f in report.failures:
            print(f"  event {f.event}: {f.diagnosis.get('summary')} at {f.escalated_from or f.node}: "
                  f"{f.outcome}  (cellsup explain --event {f.event} --journal {journal})")
    return 0
