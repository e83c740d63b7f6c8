"""``cellsup bench``: run the benchmark suite of a source checkout (bench/)."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from kb.errors import CellsupError


def register(sub) -> None:
    p = sub.add_parser("bench", help="run the benchmarks in bench/ (source checkout) and print ratios")
    p.add_argument("names", nargs="*", help="benchmarks to run (default: all)")
    p.add_argument("--quick", action="store_true", help="small sizes, a few seconds each")
    p.add_argument("--out", help="JSON results file (default bench/results.json)")
    p.add_argument("--repeat", type=int, metavar="N", help="runs of each bench; each figure is the median run")
    p.set_defaults(func=run)


def _find_bench() -> Path:
    for base in (Path.cwd(), Path(__file__).resolve().parents[2]):
        if (base / "bench" / "__main__.py").is_file():
            return base
    raise CellsupError("bench/ not found: run `cellsup bench` from a cellsup source checkout")


def run(args) -> int:
    root = _find_bench()
    cmd = [sys.executable, "-m", "bench", *args.names]
    if args.quick:
        cmd.append("--quick")
    if args.repeat:
        cmd += ["--repeat", str(args.repeat)]
    if args.out:
        cmd += ["--out", args.out]
    return subprocess.call(cmd, cwd=root)
