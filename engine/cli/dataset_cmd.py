"""``cellsup dataset info X.db``, ``dataset import SRC --out X.db``, ``dataset export X.db --format uci --out FILE``:
inspect, import and export example stores.
"""
from __future__ import annotations

import json
from pathlib import Path

from engine.cli.learning_args import FORMATS, check_out, spec_of
from kb.errors import InputError


def register(sub) -> None:
    p = sub.add_parser("dataset", help="inspect, import and export example stores")
    dsub = p.add_subparsers(dest="dataset_command", metavar="ACTION")
    q = dsub.add_parser("info", help="counts by operation and class, schema version")
    q.add_argument("data", metavar="DATA")
    q.add_argument("--format", choices=FORMATS)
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
    from kb.errors import escape_name

    version = info.get("schema_version")
    print(f"{escape_name(str(info['path']))}: {info['n_examples']} examples"
          + (f", schema version {version}" if version else ""))
    for op, counts in info["classes"].items():  # names read from a store someone else may have written
        print(f"  {escape_name(str(op))}: {info['operations'][op]}")
        for label, n in counts.items():
            print(f"    {escape_name(str(label)):30s} {n:6d}")
    return 0


def run_import(args) -> int:
    from learning.formats import read_source
    from learning.store import Example, ExampleStore

    check_out(args.out, args.source, what="example store")
    fmt, ds = read_source(args.source, args.format)  # once: the source may be a pipe
    if ds is None:
        raise InputError("the source is already an example store", path=args.source, code="LD109")
    spec = spec_of(args)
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

    out = check_out(args.out, args.data)
    ds = load_dataset(args.data, format="store", operation=args.operation)
    (write_uci if args.format == "uci" else write_paper)(ds, out)  # validated first, then replaced in one step
    print(f"wrote {len(ds)} examples to {out} ({args.format} format)")
    return 0
