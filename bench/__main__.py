"""Run every benchmark module, print one table, write bench/results.json.

Repeats: each module runs ``--repeat N`` times (default: the module's
``REPEAT`` attribute, else 3). For every figure the runner reports the run
whose value is the median of the N values (the lower median when N is even),
with the baseline, ratio and verdict measured in that same run, so a ratio is
never built from two different runs; all N values go in the row's
``samples``. A module that repeats internally (and quotes a median or best of
its own repeats) sets ``REPEAT = 1``; its rows may carry their own
``samples``, which the runner leaves alone.
"""
from __future__ import annotations

import argparse
import datetime as _dt
import importlib
import json
import math
import os
import platform
import sys
import time
import traceback
from pathlib import Path

HERE = Path(__file__).resolve().parent


def discover(names: list[str] | None = None) -> list[str]:
    mods = sorted(p.stem for p in HERE.glob("bench_*.py"))
    if names:
        wanted = {n if n.startswith("bench_") else f"bench_{n}" for n in names}
        unknown = wanted - set(mods)
        if unknown:
            raise SystemExit(f"bench: no such benchmark(s): {', '.join(sorted(unknown))}; have {', '.join(mods)}")
        mods = [m for m in mods if m in wanted]
    return mods


def _cpu_model() -> str | None:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return None


def machine_info() -> dict:
    versions = {}
    for mod in ("numpy", "scipy", "clips", "pybullet", "networkx", "sklearn", "yaml"):
        try:
            m = importlib.import_module(mod)
            versions[mod] = getattr(m, "__version__", "?")
        except Exception:  # noqa: BLE001 - a missing optional peer is reported, not fatal
            versions[mod] = None
    try:
        from importlib.metadata import version

        versions["clipspy"] = version("clipspy")
        versions["pybullet"] = version("pybullet")
    except Exception:  # noqa: BLE001
        pass
    return {
        "date": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
        "python": sys.version.split()[0],
        "platform": platform.platform(),
        "processor": platform.processor() or platform.machine(),
        "cpus": os.cpu_count(),
        "cpu_model": _cpu_model(),
        # the machine is shared: the load when the run started says how noisy it was
        "load_average": os.getloadavg() if hasattr(os, "getloadavg") else None,
        "versions": versions,
    }


def _fmt(v) -> str:
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "NO"
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if v == 0:
            return "0"
        a = abs(v)
        if a >= 1000:
            return f"{v:,.0f}"
        if a >= 10:
            return f"{v:.1f}"
        if a >= 0.01:
            return f"{v:.3f}"
        return f"{v:.2e}"
    return str(v)


def render(rows: list[dict]) -> str:
    cols = ["bench", "figure", "value", "unit", "baseline", "ratio", "target", "ok", "n"]
    table = [[_fmt(r.get(c)) if c not in ("bench", "figure", "unit", "target", "n") else str(r.get(c) or "")
              for c in cols] for r in rows]
    for r, line in zip(rows, table):
        # n: how many runs the quoted median is taken from (1: the bench's own best/median of repeats)
        line[-1] = str(r.get("repeats") or 1)
    for r, line in zip(rows, table):
        if r.get("baseline_name"):
            line[4] = f"{line[4]} ({r['baseline_name']})"
    widths = [max(len(c), *(len(t[i]) for t in table)) if table else len(c) for i, c in enumerate(cols)]
    out = ["  ".join(c.ljust(w) for c, w in zip(cols, widths)), "  ".join("-" * w for w in widths)]
    out += ["  ".join(x.ljust(w) for x, w in zip(t, widths)) for t in table]
    notes = [f"- {r['bench']}: {r['figure']}: {r['note']}" for r in rows if r.get("note")]
    if notes:
        out += ["", "notes:", *notes]
    return "\n".join(out)


def _number(v):
    return v if isinstance(v, (int, float)) and not isinstance(v, bool) and not math.isnan(v) else None


def merge_repeats(runs: list[list[dict]]) -> list[dict]:
    """One row per figure from N runs of a module: the median run's row, with every value in ``samples``.

    >>> rows = merge_repeats([[{"figure": "f", "value": 3.0, "baseline": 1.0}],
    ...                       [{"figure": "f", "value": 1.0, "baseline": 0.5}],
    ...                       [{"figure": "f", "value": 2.0, "baseline": 0.9}]])
    >>> rows[0]["value"], rows[0]["baseline"], rows[0]["samples"]
    (2.0, 0.9, [3.0, 1.0, 2.0])
    """
    if len(runs) == 1:
        return [dict(r) for r in runs[0]]
    order: list[str] = []
    by_fig: dict[str, list[dict]] = {}
    for rows in runs:
        for r in rows:
            fig = r.get("figure", "")
            if fig not in by_fig:
                order.append(fig)
                by_fig[fig] = []
            by_fig[fig].append(r)
    out = []
    for fig in order:
        seen = by_fig[fig]
        numeric = [(v, r) for r in seen if (v := _number(r.get("value"))) is not None]
        if not numeric:  # e.g. "UCI data missing": nothing to take a median of
            out.append(dict(seen[-1]))
            continue
        ranked = sorted(numeric, key=lambda vr: vr[0])
        row = dict(ranked[(len(ranked) - 1) // 2][1])
        if "samples" not in row:
            row["samples"] = [v for v, _ in numeric]
        row["repeats"] = len(seen)
        out.append(row)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench", description=__doc__)
    ap.add_argument("names", nargs="*", help="benchmarks to run (default: all), e.g. learning cell")
    ap.add_argument("--quick", action="store_true", help="small sizes: a smoke run of a few seconds each")
    ap.add_argument("--out", default=None,
                    help="where to write the JSON results (default: bench/results.json for a full run, "
                         "bench/results-partial.json when benchmarks are named or --quick is given, so that "
                         "a partial run does not replace the recorded full one)")
    ap.add_argument("--repeat", type=int, default=None, metavar="N",
                    help="runs of each module; each figure is the median run (default: the module's REPEAT, else 3)")
    ap.add_argument("--list", action="store_true", help="list the benchmarks and exit")
    args = ap.parse_args(argv)
    mods = discover(args.names)
    if args.list:
        print("\n".join(mods))
        return 0
    sys.path.insert(0, str(HERE.parent))
    machine = machine_info()  # date and load average as the run starts
    rows: list[dict] = []
    failures = 0
    for name in mods:
        t0 = time.perf_counter()
        try:
            module = importlib.import_module(f"bench.{name}")
            repeat = args.repeat or getattr(module, "REPEAT", 3)
            runs = []
            for k in range(repeat):
                print(f"bench: running {name}{' (quick)' if args.quick else ''} [{k + 1}/{repeat}] ...",
                      file=sys.stderr, flush=True)
                runs.append(module.run(quick=args.quick))
            got = merge_repeats(runs)
        except Exception as exc:  # noqa: BLE001 - one broken bench must not hide the others
            failures += 1
            traceback.print_exc()
            got = [{"figure": "bench failed", "value": None, "note": f"{type(exc).__name__}: {exc}"}]
        for row in got:
            # numpy scalars (a numpy bool is not a bool) as plain Python, for the table and the JSON
            row = {k: (v.item() if type(v).__module__ == "numpy" and hasattr(v, "item") else v)
                   for k, v in row.items()}
            row["bench"] = name.removeprefix("bench_")
            rows.append(row)
        print(f"bench: {name} done in {time.perf_counter() - t0:.1f} s", file=sys.stderr, flush=True)
    print(render(rows))
    result = {"machine": machine, "quick": args.quick, "repeat": args.repeat,
              "command": " ".join(["python -m bench", *(argv if argv is not None else sys.argv[1:])]),
              "rows": rows}
    out = args.out or str(HERE / ("results-partial.json" if args.names or args.quick else "results.json"))
    Path(out).write_text(json.dumps(result, indent=2, default=str) + "\n", encoding="utf-8")
    print(f"\nwrote {out}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
