"""``cellsup learn``, ``cellsup evaluate`` and ``cellsup dataset``: induce rules, measure them, manage examples.

- ``cellsup learn DATA [--algorithm condis|skil] [--stop R1.1|R1.2] [--transform R5.1|R5.2]
  [--partition binary|multiway] [--spec DOMAIN] --out FILE.clp [--json]``
- ``cellsup evaluate DATA [...] [--loo | --folds K] [--table] [--plot PNG] [--json]``
- ``cellsup dataset info X.db``, ``dataset import SRC --out X.db``,
  ``dataset export X.db --format uci --out FILE``

``DATA`` is a UCI ``.data`` file, a paper-format file or an example store
``.db`` (detected; ``--format`` overrides). ``--spec`` is a domain YAML file
or the name of a built-in domain (``approach-ungrasp``, ``approach-grasp``,
``transfer``); SKIL needs one, CONDIS uses its label map to assert attribute
values and its feature settings.
"""
from __future__ import annotations

import json
import logging
import re
from pathlib import Path

from kb.errors import InputError

log = logging.getLogger(__name__)

_FORMATS = ("uci", "paper", "store")


def _add_model_args(p, with_out: bool) -> None:
    p.add_argument("data", metavar="DATA", help="UCI .data file, paper-format file or example store .db")
    p.add_argument("--format", choices=_FORMATS, help="data format (default: detected)")
    p.add_argument("--operation", help="for a store: the operation whose examples to use")
    p.add_argument("--algorithm", choices=("condis", "skil"), default="condis")
    p.add_argument("--stop", choices=("auto", "R1.1", "R1.2"), default="auto",
                   help="R1 stop rule (default auto: chosen with its confidence by cross-validation on the "
                        "training examples)")
    p.add_argument("--confidence", type=float, default=0.975, metavar="C",
                   help="with --stop R1.2: the chi-square test's confidence (default 0.975)")
    p.add_argument("--transform", choices=("auto", "R5.1", "R5.2", "midpoints"), default="auto",
                   help="R5 signals to symbols (default auto; R5.2 is the paper's method)")
    p.add_argument("--partition", choices=("auto", "binary", "multiway"), default="auto",
                   help="R4: binary cuts among the qualitative values or one branch per value (default auto)")
    p.add_argument("--inner-folds", type=int, default=4, metavar="K",
                   help="folds of the inner cross-validation that chooses the auto settings (default 4)")
    p.add_argument("--ensemble", choices=("boosting", "bagging"),
                   help="learn a rule ensemble of CONDIS trees whose rules vote (AdaBoost or bootstrap samples)")
    p.add_argument("--members", type=int, default=50, metavar="N", help="trees in the ensemble (default 50)")
    p.add_argument("--spec", metavar="DOMAIN", help="domain spec YAML or built-in domain name (needed by SKIL)")
    p.add_argument("--json", action="store_true", help="print a JSON object")
    if with_out:
        p.add_argument("--out", required=True, metavar="FILE.clp", help="where to write the rules")
        p.add_argument("--domain", help="domain name in the rule names (default: the spec's, else the operation)")


def register(sub) -> None:
    p = sub.add_parser("learn", help="induce CONDIS/SKIL rules from examples and write them as CLIPS rules")
    _add_model_args(p, True)
    p.add_argument("--print-rules", action="store_true", help="also print the rules as ∀x: ... ⇒ ...")
    p.set_defaults(func=run_learn)

    p = sub.add_parser("evaluate", help="leave-one-out / k-fold error, Tables I and III, Fig. 21")
    _add_model_args(p, False)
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
    p.set_defaults(func=run_evaluate)

    p = sub.add_parser("dataset", help="inspect, import and export example stores")
    dsub = p.add_subparsers(dest="dataset_command", metavar="ACTION")
    q = dsub.add_parser("info", help="counts by operation and class, schema version")
    q.add_argument("data", metavar="DATA")
    q.add_argument("--format", choices=_FORMATS)
    q.add_argument("--json", action="store_true")
    q.set_defaults(func=run_info)
    q = dsub.add_parser("import", help="add the examples of a UCI or paper-format file to a store")
    q.add_argument("source", metavar="FILE")
    q.add_argument("--out", required=True, metavar="X.db", help="the example store (created if missing)")
    q.add_argument("--format", choices=("uci", "paper"))
    q.add_argument("--operation", help="operation of the examples (default: the spec's, else the file name)")
    q.add_argument("--spec", metavar="DOMAIN", help="decompose labels into attribute values with its label map")
    q.add_argument("--json", action="store_true")
    q.set_defaults(func=run_import)
    q = dsub.add_parser("export", help="write the examples of a store in the UCI format")
    q.add_argument("data", metavar="X.db")
    q.add_argument("--format", choices=("uci", "paper"), default="uci")
    q.add_argument("--operation")
    q.add_argument("--out", required=True, metavar="FILE")
    q.set_defaults(func=run_export)
    p.set_defaults(func=lambda args: (p.print_help(), 2)[1])


# ------------------------------------------------------------------ helpers

def _spec(args):
    if not getattr(args, "spec", None):
        if getattr(args, "algorithm", None) == "skil":
            raise InputError("SKIL needs a domain spec: give --spec DOMAIN.yaml or a built-in domain name",
                             path=args.data, code="LD112")
        return None
    from learning.skil import load_spec

    return load_spec(args.spec)


def _load(args):
    from learning.formats import load_dataset

    return load_dataset(args.data, format=args.format, operation=getattr(args, "operation", None))


def _extractor(spec):
    from learning.features import FeatureExtractor

    f = getattr(spec, "features", None) if spec is not None else None
    if f is None:
        return FeatureExtractor()
    return FeatureExtractor(n_windows=f.n_windows, slopes=f.slopes, monotonicity=f.monotonicity,
                            channels=tuple(f.channels))


def _model(args, spec, feature_names):
    if args.inner_folds < 2:
        raise InputError("--inner-folds needs K >= 2", path=args.data, code="LD113")
    if not 0.0 < args.confidence < 1.0:
        raise InputError("--confidence must lie in ]0, 1[", path=args.data, code="LD113")
    if args.ensemble:
        if args.algorithm == "skil":
            raise InputError("--ensemble builds CONDIS trees; it does not combine with --algorithm skil",
                             path=args.data, code="LD113")
        if args.members < 1:
            raise InputError("--members needs N >= 1", path=args.data, code="LD113")
        from learning.ensemble import RuleEnsemble

        fixed = {k: v for k, v in (("stop", args.stop), ("transform_features", args.transform),
                                   ("partition", args.partition)) if v != "auto"}
        return RuleEnsemble(n_estimators=args.members, method=args.ensemble, feature_names=feature_names,
                            confidence=args.confidence, **fixed)
    params = dict(stop=args.stop, transform_features=args.transform, partition=args.partition,
                  confidence=args.confidence, inner_folds=args.inner_folds, feature_names=feature_names)
    if args.algorithm == "skil":
        if spec is None:
            raise InputError("SKIL needs a domain spec: give --spec DOMAIN.yaml or a built-in domain name",
                             path=args.data, code="LD112")
        from learning.skil import Skil

        return Skil(spec, **params)
    from learning.condis import Condis

    return Condis(**params)


def _training_data(args, spec):
    ds = _load(args)
    if spec is not None:
        _check_spec_matches(spec, ds, args.data)
    X, names = ds.feature_matrix(_extractor(spec))
    attrs = None
    if args.algorithm == "skil":
        known = [bool(a) for a in ds.attributes]
        if all(known):
            attrs = ds.attributes
        else:
            from learning.errors import DataError

            missing = sorted({lab for lab, k in zip(ds.labels, known) if not k and lab not in spec.label_map})
            if missing:
                raise DataError(f"label(s) {', '.join(missing)} have no attribute values and are not in the "
                                f"label_map of domain '{spec.name}'", path=args.data, code="LD111")
            attrs = [a if a else dict(spec.label_map[lab]) for a, lab in zip(ds.attributes, ds.labels)]
    return ds, X, names, attrs


def _domain_name(args, spec, ds) -> str:
    name = getattr(args, "domain", None) or (spec.name if spec is not None else None) or ds.operation \
        or Path(args.data).stem
    name = re.sub(r"[^A-Za-z0-9_\-]+", "-", name).strip("-").lower() or "data"
    return name if name[0].isalpha() else f"d-{name}"


def _check_out(out, *inputs, what: str = "output") -> Path:
    """``out`` as a Path, once it is sure a file can be written there without
    touching an input; checked before any work, so a long fit is not lost."""
    from learning.errors import DataError

    out = Path(out)
    if out.is_dir():
        raise DataError(f"{what} is a folder, not a file", path=str(out), code="LD101")
    parent = out.parent if str(out.parent) else Path(".")
    if not parent.is_dir():
        raise DataError(f"cannot write the {what}: folder {parent} does not exist", path=str(out), code="LD101")
    for src in inputs:
        try:
            same = out.exists() and Path(src).exists() and out.samefile(src)
        except OSError:
            same = False
        if same:
            raise DataError(f"the {what} would overwrite the input {src}", path=str(out), code="LD101")
    return out


# ------------------------------------------------------------------ learn

def run_learn(args) -> int:
    import time

    from learning.export import export_rules

    out = _check_out(args.out, args.data, what="rule file")
    spec = _spec(args)
    ds, X, names, attrs = _training_data(args, spec)
    model = _model(args, spec, names)
    t0 = time.perf_counter()
    if args.algorithm == "skil":
        model.fit(X, None, attributes=attrs)
        train_err = 1.0 - model.score(X, attributes=attrs)
    else:
        model.fit(X, ds.labels)
        train_err = 1.0 - model.score(X, ds.labels)
    fit_s = time.perf_counter() - t0
    domain = _domain_name(args, spec, ds)
    if args.ensemble:
        from learning.export import export_ensemble

        text = export_ensemble(model, domain, names, label_map=spec.label_map if spec is not None else None,
                               header=f"trained on {len(ds)} examples of {args.data}")
    else:
        text = export_rules(model, domain, names, label_map=spec.label_map if spec is not None else None,
                            header=f"trained on {len(ds)} examples of {args.data}")
    from learning.formats import write_text

    write_text(out, text)  # a regular file is replaced in one step: never half a rule file for the engine
    stats = model.statistics()
    summary = {"algorithm": args.algorithm, "data": args.data, "n_examples": len(ds), "n_features": X.shape[1],
               "n_rules": stats["rules"], "training_error": train_err, "fit_seconds": fit_s,
               "out": str(out), "domain": domain, "settings": model.settings(), **stats}
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        what = (f"{args.ensemble} ensemble of {stats['members']} CONDIS trees" if args.ensemble
                else args.algorithm.upper())
        print(f"{what} on {len(ds)} examples, {X.shape[1]} features: {stats['rules']} rules, "
              f"{stats['decisions']} decisions, {stats['tree_nodes']} tree nodes; "
              f"training error {100 * train_err:.1f}%; fit {1000 * fit_s:.0f} ms")
        if args.ensemble:
            print(f"each rule votes with a weight; the tally rule learned-{domain}-tally decides")
        else:
            print(f"settings: {model.settings_text()}")
        if args.algorithm == "skil":
            print(f"concept hierarchy: {stats['taxonomy_nodes']} nodes ({stats['taxonomy_interior']} interior, "
                  f"{stats['taxonomy_leaves']} leaves)")
        print(f"wrote {out}")
        if args.print_rules and not args.ensemble:
            print(model.export_text(names))
    return 0


# ------------------------------------------------------------------ evaluate

def model_settings_text(settings: dict) -> str:
    """``settings()`` of a fitted learner in one line (as its ``settings_text()``)."""
    stop = settings.get("stop")
    if stop == "R1.2":
        stop = f"R1.2 (confidence {settings.get('confidence'):g})"
    text = f"{stop}, {settings.get('transform_features')}, {settings.get('partition')}"
    if settings.get("chosen_by"):
        text += f"; chosen by {settings['chosen_by']}"
    return text


def run_evaluate(args) -> int:
    from engine.cli.progress import Progress
    from learning.evaluate import condis_table, cross_validate, format_table, plot_value_errors, value_errors

    if args.plot:
        _check_out(args.plot, args.data, what="plot")
    if args.risk_plot:
        _check_out(args.risk_plot, args.data, what="plot")
    if args.rules:
        return _evaluate_rules(args)
    spec = _spec(args)
    if args.folds is not None and args.folds < 2:
        raise InputError("--folds needs K >= 2", path=args.data, code="LD113")
    ds, X, names, attrs = _training_data(args, spec)
    if len(ds) < 2:
        raise InputError(f"cross-validation needs at least 2 examples, the data holds {len(ds)}",
                         path=args.data, code="LD113")
    folds = args.folds
    model = _model(args, spec, names)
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
    from learning.evaluate import format_risk_coverage, plot_risk_coverage, risk_coverage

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
    return 0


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
    spec = _spec(args)
    ds = _load(args)
    if spec is not None:
        _check_spec_matches(spec, ds, args.data)
    X, names = ds.feature_matrix(_extractor(spec))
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
                   operation=operation if operation in ops else None)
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


def _spec_line(spec, *keys) -> int | None:
    """The line of ``keys`` (a path of mapping keys) in the spec's YAML file, else the spec's own line."""
    if not getattr(spec, "path", None):
        return getattr(spec, "line", None)
    try:
        from kb.yamlio import load_yaml

        node = load_yaml(spec.path)
        line = node.line
        for k in keys:
            line = node.key_line(k)
            node = node[k]
        return line
    except Exception:  # noqa: BLE001 - the line is a courtesy; the spec itself was read before
        return getattr(spec, "line", None)


def _check_spec_matches(spec, ds, data) -> None:
    """Refuse a domain whose attributes do not fit the data (LD111 at the spec's line): an
    attribute or value of an example that the domain does not have, or a label without
    attribute values that its label map does not know."""
    from learning.errors import DataError

    bad: dict[tuple[str, str], int] = {}
    for a in ds.attributes:
        for k, v in a.items():
            if k not in spec.attributes or str(v) not in spec.attributes[k]:
                bad[(k, str(v))] = bad.get((k, str(v)), 0) + 1
    if bad:
        (k, v), n = next(iter(sorted(bad.items())))
        what = (f"attribute {k}" if k not in spec.attributes else f"value {v} of attribute {k}")
        more = f" (and {len(bad) - 1} more attribute values)" if len(bad) > 1 else ""
        keys = ("attributes",) if k not in spec.attributes else ("attributes", k)
        raise DataError(f"domain '{spec.name}' does not fit {data}: it has no {what}, which {n} of its examples "
                        f"have{more}", path=spec.path or spec.name, line=_spec_line(spec, *keys), code="LD111")
    missing = sorted({lab for lab, a in zip(ds.labels, ds.attributes) if not a and lab not in spec.label_map})
    if missing:
        raise DataError(f"domain '{spec.name}' does not fit {data}: its label_map has no "
                        f"{', '.join(missing)}", path=spec.path or spec.name,
                        line=_spec_line(spec, "label_map"), code="LD111")


# ------------------------------------------------------------------ dataset

def run_info(args) -> int:
    from learning.formats import read_source
    from learning.store import ExampleStore

    fmt, ds = read_source(args.data, args.format)  # once: DATA may be a pipe
    if fmt == "store":
        if not Path(args.data).is_file():
            from learning.formats.text import not_a_store
            from learning.errors import DataError

            raise DataError(not_a_store(Path(args.data)), path=args.data, code="LD101")
        with ExampleStore(args.data, create=False) as store:
            info = store.info()
    else:
        info = {"path": args.data, "format": fmt, "schema_version": None, "n_examples": len(ds),
                "operations": {ds.operation or "-": len(ds)}, "classes": {ds.operation or "-": ds.class_counts()}}
    if args.json:
        print(json.dumps(info, indent=2))
        return 0
    version = info.get("schema_version")
    print(f"{info['path']}: {info['n_examples']} examples" + (f", schema version {version}" if version else ""))
    for op, counts in info["classes"].items():
        print(f"  {op}: {info['operations'][op]}")
        for label, n in counts.items():
            print(f"    {label:30s} {n:6d}")
    return 0


def run_import(args) -> int:
    from learning.formats import read_source
    from learning.store import Example, ExampleStore

    _check_out(args.out, args.source, what="example store")
    fmt, ds = read_source(args.source, args.format)  # once: the source may be a pipe
    if ds is None:
        raise InputError("the source is already an example store", path=args.source, code="LD109")
    spec = _spec(args)
    if spec is not None:
        ds = ds.with_label_map(spec.label_map)
    operation = args.operation or (spec.operation if spec is not None and spec.operation else None) \
        or (spec.name if spec is not None else Path(args.source).stem)
    examples = []
    for i in range(len(ds)):
        if ds.has_traces:
            examples.append(Example(operation, ds.labels[i], ds.attributes[i], ds.traces[i], None,
                                    f"import:{Path(args.source).name}", None, {"index": i + 1}))
        else:
            examples.append(Example(operation, ds.labels[i], ds.attributes[i], [], None,
                                    f"import:{Path(args.source).name}", None,
                                    {"index": i + 1, "features": ds.features[i].tolist(),
                                     "feature_names": ds.feature_names}))
    with ExampleStore(args.out) as store:
        ids = store.add_many(examples)
        info = store.info()
    if args.json:
        print(json.dumps({"imported": len(ids), "operation": operation, **info}, indent=2))
    else:
        print(f"imported {len(ids)} examples of {args.source} into {args.out} as operation '{operation}' "
              f"({info['n_examples']} examples in the store)")
    return 0


def run_export(args) -> int:
    from learning.formats import load_dataset, write_paper, write_uci

    out = _check_out(args.out, args.data)
    ds = load_dataset(args.data, format="store", operation=args.operation)
    (write_uci if args.format == "uci" else write_paper)(ds, out)  # validated first, then replaced in one step
    print(f"wrote {len(ds)} examples to {out} ({args.format} format)")
    return 0
