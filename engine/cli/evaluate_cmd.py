"""``cellsup evaluate DATA [...] [--loo | --folds K] [--table] [--plot PNG] [--risk-plot PNG] [--json]``
and ``cellsup evaluate --rules FILE.clp DATA``: measure a learner by cross-validation, or score existing rules.
"""
from __future__ import annotations

import json
import re
from pathlib import Path

from engine.cli.learning_args import (add_model_args, check_out, check_spec_matches, extractor_of, load_data,
                                      make_model, spec_of, training_data)
from kb.errors import InputError


def register(sub) -> None:
    p = sub.add_parser("evaluate", help="leave-one-out / k-fold error, Tables I and III, Fig. 21")
    add_model_args(p, False)
    g = p.add_mutually_exclusive_group()
    g.add_argument("--loo", action="store_true", help="leave-one-out (the default)")
    g.add_argument("--folds", type=int, metavar="K", help="K-fold cross-validation")
    p.add_argument("--seed", type=int, default=0, help="fold assignment seed (k-fold)")
    p.add_argument("--table", action="store_true",
                   help="the four CONDIS variants side by side (Table I), plus SKIL with --spec")
    p.add_argument("--plot", metavar="PNG", help="write Fig. 21 (error per attribute value) as a PNG")
    p.add_argument("--risk-plot", metavar="PNG", help="write the risk-coverage curve as a PNG")
    p.add_argument("--rules", action="append", metavar="FILE.clp",
                   help="score this rule file (run in CLIPS) on DATA instead of learning, no cross-validation; "
                        "repeat to load several together")
    p.add_argument("--trust", action="store_true",
                   help="with --rules: load them without the safety check, CLIPS in this process (files you vouch for)")
    p.set_defaults(func=run_evaluate)


def model_settings_text(settings: dict) -> str:
    """``settings()`` of a fitted learner in one line (as its ``settings_text()``)."""
    stop = settings.get("stop")
    if stop == "R1.2":
        stop = f"R1.2 (confidence {settings.get('confidence'):g})"
    text = f"{stop}, {settings.get('transform_features')}, {settings.get('partition')}"
    if settings.get("chosen_by"):
        text += f"; chosen by {settings['chosen_by']}"
    if settings.get("members", 1) > 1:
        text = f"vote of {settings['members']} bagged trees instead of one tree ({text})"
    if settings.get("members_chosen_by"):
        text += f"; {settings['members_chosen_by']}"
    return text


def run_evaluate(args) -> int:
    from engine.cli.progress import Progress
    from learning.evaluate import condis_table, cross_validate, plot_value_errors, value_errors

    if args.plot:
        check_out(args.plot, args.data, what="plot")
    if args.risk_plot:
        check_out(args.risk_plot, args.data, what="plot")
    if args.rules:
        from engine.cli import report_error
        from engine.clips import sandbox

        # rule files from anywhere: a crash or a hang in CLIPS is a fault of the files (KB310)
        return sandbox.guarded(lambda: _evaluate_rules(args), report=lambda exc: report_error(exc, args),
                               then="the evaluation stopped", during="the evaluation of the rules")
    spec = spec_of(args)
    if args.folds is not None and args.folds < 2:
        raise InputError("--folds needs K >= 2", path=args.data, code="LD113")
    ds, X, names, attrs = training_data(args, spec)
    if len(ds) < 2:
        raise InputError(f"cross-validation needs at least 2 examples, the data holds {len(ds)}",
                         path=args.data, code="LD113")
    folds = args.folds
    model = make_model(args, spec, names)
    labels = list(ds.labels)
    n_folds = len(ds) if folds is None else min(folds, len(ds))
    with Progress(n_folds, "folds") as bar:
        result = cross_validate(model, X, labels, attributes=attrs, folds=folds, seed=args.seed,
                                progress=bar.update)
    method = "leave-one-out" if result.folds == result.n_examples else f"{result.folds}-fold"
    out = {"algorithm": args.algorithm, "data": args.data, "method": method, "stop": args.stop,
           "transform": args.transform, "partition": args.partition, **result.as_dict()}
    fixed = "auto" not in (args.stop, args.transform, args.partition) or bool(args.ensemble)
    if args.table:
        part = "multiway" if args.partition == "auto" else args.partition  # Table I: the paper's partition
        n_cols = 5 + (spec is not None)
        with Progress(n_cols * n_folds, "folds of Table I") as bar:
            cols = condis_table(X, labels, spec=spec if spec is not None and attrs is None else None, folds=folds,
                                seed=args.seed, partition=part, auto=True, progress=bar.update)
            if spec is not None and attrs is not None:
                from learning.skil import Skil

                r = cross_validate(Skil(spec, stop="R1.2", transform_features="R5.2", partition=part), X, labels,
                                   attributes=attrs, folds=folds, seed=args.seed, progress=bar.update)
                cols["SKIL"] = {**r.statistics, "error_rate": r.error_rate}
        out["table"] = cols
    rows = value_errors(result)
    out["per_value"] = rows
    from learning.evaluate import plot_risk_coverage, risk_coverage

    risk = risk_coverage(result) if result.confidence else []
    out["risk_coverage"] = risk
    if args.risk_plot and risk:
        plot_risk_coverage(risk, args.risk_plot, title=f"{Path(args.data).name}: risk-coverage ({method})")
        out["risk_plot"] = args.risk_plot
    if args.plot:
        plot_value_errors(rows, args.plot, title=f"{Path(args.data).name}: error per attribute value ({method})")
        out["plot"] = args.plot
    if args.json:
        print(json.dumps(out, indent=2, default=float))
        return 0
    _print_result(args, out, result, model, method, fixed)
    return 0


def _print_result(args, out, result, model, method: str, fixed: bool) -> None:
    """The text report of a cross-validation: error, chosen settings, Table I, per value, risk-coverage."""
    from learning.evaluate import format_risk_coverage, format_table

    rows, risk = out["per_value"], out["risk_coverage"]
    what = f"{args.ensemble} ensemble of {args.members} CONDIS trees" if args.ensemble else args.algorithm.upper()
    print(f"{what} ({args.stop}, {args.transform}, {args.partition}) on {args.data}: "
          f"{method} error {100 * result.error_rate:.1f}% ({result.n_errors}/{result.n_examples}); "
          f"{out['rules']} rules, {out['decisions']} decisions")
    if not fixed:
        print(f"settings on all examples: {model_settings_text(result.settings)}")
        counts = result.settings_counts()
        shown = ", ".join(f"{k} ({v})" for k, v in list(counts.items())[:4])
        more = f", {len(counts) - 4} more" if len(counts) > 4 else ""
        print(f"settings chosen in the {result.folds} folds (each on its training examples only): {shown}{more}")
    if args.table:
        print()
        print(format_table(out["table"]))
    print()
    print(f"{'attribute value':32s} {'examples':>8s} {'errors':>7s} {'error':>7s}")
    for r in rows:
        print(f"{r['attribute'] + ' = ' + r['value']:32s} {r['n_examples']:8d} {r['errors']:7d} "
              f"{100 * r['error_rate']:6.1f}%")
    if risk:
        print()
        print("risk-coverage (the least confident left at the level above):")
        print(format_risk_coverage(risk))
    if args.plot:
        print(f"\nwrote {args.plot}")
    if args.risk_plot and risk:
        print(f"wrote {args.risk_plot}")


def _rules_domain(rule_files, ds):
    """The domain spec that decomposes the data's labels for rules that conclude attribute values:
    the one the rule names say (``learned-<domain>-n``) when built in, else the data's operation's."""
    from learning.skil import load_spec

    from engine.learned_rules import _texts

    names = []
    for _, text in _texts(rule_files):
        names += re.findall(r"\(defrule learned-([A-Za-z][A-Za-z0-9_\-]*?)-(?:\d+|vote|tally)", text)
    for name in [*names, ds.operation]:
        if not name:
            continue
        try:
            return load_spec(name)
        except InputError:
            continue
    return None


def _evaluate_rules(args) -> int:
    """``evaluate --rules FILE.clp ... DATA``: the rules' error on DATA, classified through CLIPS."""
    from engine.learned_rules import score

    if args.table or args.folds is not None or args.loo:
        raise InputError("--rules scores existing rules: --table, --loo and --folds do not apply",
                         path=args.rules[0], code="LD113")
    spec = spec_of(args)
    ds = load_data(args)
    if spec is not None:
        check_spec_matches(spec, ds, args.data)
    X, names = ds.feature_matrix(extractor_of(spec))
    attrs = None
    if not all(ds.attributes):
        spec = spec or _rules_domain(args.rules, ds)
        if spec is not None:
            ds = ds.with_label_map(spec.label_map)
    attrs = ds.attributes
    from engine.learned_rules import rule_operations

    ops = rule_operations(args.rules)
    operation = args.operation or ds.operation
    result = score(args.rules, X, names, labels=ds.labels, attributes=attrs,
                   operation=operation if operation in ops else None, trust=args.trust)
    rows = result.per_value()
    out = {"rules": [str(r) for r in args.rules], "data": args.data, "method": "rules as given",
           **result.as_dict()}
    if args.plot:
        from learning.evaluate import plot_value_errors

        plot_value_errors([{**r, "n_training": 0} for r in rows], args.plot,
                          title=f"{Path(args.data).name}: error per attribute value of the given rules")
        out["plot"] = args.plot
    if args.json:
        print(json.dumps(out, indent=2, default=float))
        return 0
    files_text = ", ".join(str(r) for r in args.rules)
    print(f"rules {files_text} on {args.data}: error {100 * result.error_rate:.1f}% "
          f"({result.n_errors}/{result.n_examples}); {result.n_unclassified} unclassified; "
          f"{len(result.rules_fired)} rules fired; scored on {', '.join(result.attributes)}")
    print()
    print(f"{'attribute value':32s} {'examples':>8s} {'errors':>7s} {'error':>7s}")
    for r in rows:
        print(f"{r['attribute'] + ' = ' + r['value']:32s} {r['n_examples']:8d} {r['errors']:7d} "
              f"{100 * r['error_rate']:6.1f}%")
    if args.plot:
        print(f"\nwrote {args.plot}")
    return 0
