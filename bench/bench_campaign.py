"""Campaign figures (detection, classification, cause, recovery against the ground truth) and runs/s.

One campaign of the built-in pick-and-place with the default mix, at seeds that
no tuning used (90000 on), scored from its journal; side by side, in the same
run, the same number of plain supervised runs (nothing provoked, no truth
recorded, no scoring) give the baseline rate, so the ratio says what the truth
and the scoring cost per run. The targets are those the supervisor is held to.
"""
from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

REPEAT = 1      # one campaign per bench run: its figures are counts, not timings to take a median of

TARGETS = [  # (headline key, figure, target text, test)
    ("detection_recall_pct", "campaign: detection recall", ">= 97 %", lambda v: v >= 97.0),
    ("false_stops_per_100_motions", "campaign: false stops per 100 nominal motions", "<= 1", lambda v: v <= 1.0),
    ("failure_type_right_pct", "campaign: failure type right", ">= 90 %", lambda v: v >= 90.0),
    ("system_faults_named_pct", "campaign: system faults named as system faults", "100 %", lambda v: v >= 100.0),
    ("cause_top1_pct", "campaign: root cause top-1", ">= 85 %", lambda v: v >= 85.0),
    ("moving_vs_still_pct", "campaign: moving vs still object (cause top-1)", ">= 90 %", lambda v: v >= 90.0),
    ("recovered_or_rightly_escalated_pct", "campaign: recovered or rightly escalated", ">= 95 %",
     lambda v: v >= 95.0),
]


def _plain_runs(n: int, seed: int) -> float:
    """Seconds for ``n`` plain supervised runs (with bands from 8 nominal runs not counted)."""
    from engine.clips import Engine
    from engine.plans import load_plan
    from engine.supervisor.dispatcher import Supervisor
    from engine.plans import builtin_plan_path
    from engine.supervisor.harness import SimHarness
    from engine.tutor import Trainer
    from kb.loader import load_kb

    kb = load_kb()
    plan = load_plan(builtin_plan_path(), kb=kb)
    engine = Engine(kb)
    with SimHarness(seed=seed) as h:
        traces = h.nominal_traces(plan, lambda: Supervisor(kb, engine, port=h.new_port(plan),
                                                           before_node=h.before_node), 8)
        bands = Trainer(kb, engine, None, ".", k=6.0).fit_bands(traces)
        t = time.perf_counter()
        for i in range(n):
            h.arm()
            h.reset(plan, seed=[seed, i, 1])
            Supervisor(kb, engine, port=h.new_port(plan), before_node=h.before_node, bands=bands).run_plan(plan)
        return time.perf_counter() - t


def run(quick: bool = False) -> list[dict]:
    from engine.campaign import run_campaign

    runs = 10 if quick else 100
    seed = 90000
    with tempfile.TemporaryDirectory() as tmp:
        rep = run_campaign(runs=runs, seed=seed, out=Path(tmp) / "c")
    plain = _plain_runs(runs, seed)
    rate = rep["timing"]["runs_per_s"]
    base = runs / plain
    h = rep["headline"]
    note = f"{runs} runs, seed {seed}, default mix, band k 6"
    rows = [{"figure": "campaign: supervised runs per second (truth recorded)", "value": rate,
             "unit": "runs/s", "baseline_name": "plain supervised runs (nothing provoked, no truth)",
             "baseline": round(base, 2), "ratio": rate / base if base else None, "note": note}]
    for key, figure, target, test in TARGETS:
        v = h.get(key)
        rows.append({"figure": figure, "value": v, "unit": "%" if key.endswith("pct") else "per 100",
                     "target": target, "ok": v is not None and bool(test(v)), "note": note})
    d = rep["results"]["6"]["detection"]
    rows.append({"figure": "campaign: missed failures", "value": d["missed"], "unit": "failures",
                 "note": f"of {d['real_failures']} real failures; {d['stopped_not_confirmed']} stopped but not "
                         f"confirmed; {note}"})
    return rows


if __name__ == "__main__":  # pragma: no cover
    for row in run(quick="--quick" in sys.argv):
        print(row)
