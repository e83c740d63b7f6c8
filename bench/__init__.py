"""cellsup benchmarks: ratios measured side by side in one run (not tests).

Run ``python -m bench`` from the repository root (or ``cellsup bench``). Each
``bench/bench_*.py`` module has ``run(quick=False) -> list[dict]``; the row
shape is documented in docs/interfaces.md ("Benchmarks").
"""
