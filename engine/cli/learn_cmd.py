"""``cellsup learn DATA [--algorithm condis|skil] [--stop ...] [--transform ...] [--partition ...]
[--ensemble boosting|bagging] [--spec DOMAIN] --out FILE.clp [--json]``: induce rules, write them as CLIPS rules.

``DATA`` is a UCI ``.data`` file, a paper-format file or an example store
``.db`` (detected; ``--format`` overrides). ``--spec`` is a domain YAML file
or the name of a built-in domain (``approach-ungrasp``, ``approach-grasp``,
``transfer``); SKIL needs one, CONDIS uses its label map to assert attribute
values and its feature settings.
"""
from __future__ import annotations

import json
import re
from pathlib import Path

from engine.cli.learning_args import add_model_args, check_out, make_model, spec_of, training_data


def register(sub) -> None:
    p = sub.add_parser("learn", help="induce CONDIS/SKIL rules from examples and write them as CLIPS rules")
    add_model_args(p, True)
    p.add_argument("--print-rules", action="store_true", help="also print the rules as ∀x: ... ⇒ ...")
    p.set_defaults(func=run_learn)


def _domain_name(args, spec, ds) -> str:
    name = getattr(args, "domain", None) or (spec.name if spec is not None else None) or ds.operation \
        or Path(args.data).stem
    name = re.sub(r"[^A-Za-z0-9_\-]+", "-", name).strip("-").lower() or "data"
    return name if name[0].isalpha() else f"d-{name}"


def run_learn(args) -> int:
    import time

    from learning.export import export_rules

    out = check_out(args.out, args.data, what="rule file")
    spec = spec_of(args)
    ds, X, names, attrs = training_data(args, spec)
    model = make_model(args, spec, names)
    t0 = time.perf_counter()
    if args.algorithm == "skil":
        model.fit(X, None, attributes=attrs)
        train_err = 1.0 - model.score(X, attributes=attrs)
    else:
        model.fit(X, ds.labels)
        train_err = 1.0 - model.score(X, ds.labels)
    fit_s = time.perf_counter() - t0
    domain = _domain_name(args, spec, ds)
    from learning.errors import DataError
    from learning.export import export_ensemble
    from learning.export.clips import NotASymbol

    export = export_ensemble if args.ensemble else export_rules
    try:
        text = export(model, domain, names, label_map=spec.label_map if spec is not None else None,
                      header=f"trained on {len(ds)} examples of {args.data}")
    except NotASymbol as exc:  # nothing is written
        raise DataError(f"{exc}: the rules cannot be written", path=args.data, code="LD115") from None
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
