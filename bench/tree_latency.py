"""The supervisor's deviation -> recovery latency measured with another
checkout's code, for before/after comparisons in one series of runs.

    git archive <rev> | tar -x -C /tmp/before
    python bench/tree_latency.py /tmp/before     # that tree's code
    python bench/tree_latency.py .               # this tree's code

Each call runs ``bench_supervisor._latency`` (full size) of the tree given,
with that tree first on ``sys.path``, records on and off; alternate the calls
to compare on a shared machine.
"""
from __future__ import annotations

import sys


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    root = argv[0]
    sys.path.insert(0, root)
    from bench.bench_supervisor import _latency  # the tree's own bench and code

    for record in (True, False):
        median, p99 = _latency(False, record=record)
        print(f"{root}: records {'on' if record else 'off'}: median {median['value']:.2f} ms, "
              f"p99 {p99['value']:.2f} ms; engine assert+run median {median['baseline']:.2f} ms", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
