"""What the learning commands (``learn``, ``evaluate``, ``dataset``) share.

The model options and the learner they build, reading ``DATA`` and a domain
spec (and refusing a spec that does not fit the data), and checking an output
path before any long work.
"""
from __future__ import annotations

from pathlib import Path

from kb.errors import InputError

#: the formats ``--format`` accepts for DATA
FORMATS = ("uci", "paper", "store")


def add_model_args(p, with_out: bool) -> None:
    """The options of ``learn`` and ``evaluate``: DATA, the learner and its settings."""
    p.add_argument("data", metavar="DATA", help="UCI .data file, paper-format file or example store .db")
    p.add_argument("--format", choices=FORMATS, help="data format (default: detected)")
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
    p.add_argument("--trees", default="auto", metavar="auto|N",
                   help="CONDIS: one tree (1), a vote of N bagged trees, or auto (default: a vote of 25 "
                        "grown-out bagged trees from 20 training examples, one tree below)")
    p.add_argument("--ensemble", choices=("boosting", "bagging"),
                   help="learn a rule ensemble of CONDIS trees whose rules vote (AdaBoost or bootstrap samples)")
    p.add_argument("--members", type=int, default=50, metavar="N", help="trees in the ensemble (default 50)")
    p.add_argument("--weighting", choices=("nearness", "shares"), default="nearness",
                   help="--ensemble bagging: a member's vote counts less for an example near its cuts (nearness, "
                        "default) or always its leaf's class shares (shares)")
    p.add_argument("--spec", metavar="DOMAIN", help="domain spec YAML or built-in domain name (needed by SKIL)")
    p.add_argument("--json", action="store_true", help="print a JSON object")
    if with_out:
        p.add_argument("--out", required=True, metavar="FILE.clp", help="where to write the rules")
        p.add_argument("--domain", help="domain name in the rule names (default: the spec's, else the operation)")


def spec_of(args):
    """The domain spec that ``--spec`` names, or None (SKIL needs one: LD112)."""
    if not getattr(args, "spec", None):
        if getattr(args, "algorithm", None) == "skil":
            raise InputError("SKIL needs a domain spec: give --spec DOMAIN.yaml or a built-in domain name",
                             path=args.data, code="LD112")
        return None
    from learning.skil import load_spec

    return load_spec(args.spec)


def load_data(args):
    """The dataset that DATA holds."""
    from learning.formats import load_dataset

    return load_dataset(args.data, format=args.format, operation=getattr(args, "operation", None))


def extractor_of(spec):
    """The feature extractor of a domain spec (the default one without a spec)."""
    from learning.features import FeatureExtractor

    f = getattr(spec, "features", None) if spec is not None else None
    if f is None:
        return FeatureExtractor()
    return FeatureExtractor(n_windows=f.n_windows, slopes=f.slopes, monotonicity=f.monotonicity,
                            channels=tuple(f.channels))


def make_model(args, spec, feature_names):
    """The learner the options describe (LD112/LD113 for options that do not fit)."""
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
                            confidence=args.confidence, weighting=args.weighting, **fixed)
    params = dict(stop=args.stop, transform_features=args.transform, partition=args.partition,
                  confidence=args.confidence, inner_folds=args.inner_folds, feature_names=feature_names)
    if args.algorithm == "skil":
        if spec is None:
            raise InputError("SKIL needs a domain spec: give --spec DOMAIN.yaml or a built-in domain name",
                             path=args.data, code="LD112")
        from learning.skil import Skil

        return Skil(spec, **params)
    from learning.condis import Condis

    return Condis(members=_trees(args), **params)


def _trees(args) -> int | str:
    """``--trees``: ``auto`` or a whole number >= 1 (LD113 otherwise)."""
    t = str(args.trees).strip().lower()
    if t == "auto":
        return t
    if not t.isdigit() or int(t) < 1:
        raise InputError(f"--trees needs auto or a whole number N >= 1, got {args.trees!r}", path=args.data,
                         code="LD113")
    return int(t)


def training_data(args, spec):
    """``(dataset, X, feature names, attributes)`` for the learner; attributes only for SKIL."""
    ds = load_data(args)
    if spec is not None:
        check_spec_matches(spec, ds, args.data)
    X, names = ds.feature_matrix(extractor_of(spec))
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


def check_out(out, *inputs, what: str = "output") -> Path:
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


def spec_line(spec, *keys) -> int | None:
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


def check_spec_matches(spec, ds, data) -> None:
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
                        f"have{more}", path=spec.path or spec.name, line=spec_line(spec, *keys), code="LD111")
    missing = sorted({lab for lab, a in zip(ds.labels, ds.attributes) if not a and lab not in spec.label_map})
    if missing:
        raise DataError(f"domain '{spec.name}' does not fit {data}: its label_map has no "
                        f"{', '.join(missing)}", path=spec.path or spec.name,
                        line=spec_line(spec, "label_map"), code="LD111")
