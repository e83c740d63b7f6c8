"""Supervisor figures, measured side by side (not tests).

- **monitoring cost per F/T sample**: the low-level monitor's profile check of
  one sample (the check the cell runs on every sample of a guarded move)
  against a bare numpy band check of the same samples, one by one; and how
  many 1 kHz cells one core could watch at that cost (1e6 µs / (cost × 1000));
- **latency from deviation to chosen recovery**: diagnosis (features, facts,
  learned + hand rules, taxonomy levels), causal explanation and the recovery
  choice for real failure windows of the simulated cell, median and 99th
  percentile (targets ≤ 2 ms / ≤ 10 ms), beside the CLIPS engine's own
  assert+run of the same facts with no Python around it;
- **detection within one sample**: supervised approach-ungrasp motions with a
  stopped object in the way, monitored by the band only; the sample where the
  monitor stopped the move against the first sample of the recorded trace
  outside the band (computed afterwards): the largest difference, in samples;
- **concurrent nodes**: the Pick-and-Place plan's concurrent stage (the transfer
  beside the feeder's next part) in simulated time against the sum of its
  branches' times, and the whole plan's simulated time with the stage run
  concurrently against the same plan with the stage's nodes in sequence.

Run ``python bench/bench_supervisor.py [--quick]`` or ``python -m bench supervisor``.
"""
from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:  # runnable as a script from anywhere
    sys.path.insert(0, str(ROOT))


def _per_sample(fn, trace, repeat: int) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        for i in range(len(trace)):
            fn(i, trace[i])
        best = min(best, (time.perf_counter() - t0) / len(trace))
    return best * 1e6


def monitoring_rows(quick: bool) -> list[dict]:
    from cell.sim.low_level_monitor import LowLevelMonitor
    from learning.band import NominalBand

    rng = np.random.default_rng(0)
    nominal = rng.normal(0.0, 1.0, size=(12, 60, 6)) + np.array([0, 0, 20, 0, 0, 0])
    band = NominalBand.fit(nominal, k=6.0)
    n = 2000 if quick else 20000
    trace = rng.normal(0.0, 1.0, size=(n, 6)) + np.array([0, 0, 20, 0, 0, 0])
    llm = LowLevelMonitor(None)
    llm.svc_define_profile("p", band.low.tolist(), band.high.tolist())
    llm.svc_monitor_profile("p")
    lo, hi, T = band.low, band.high, len(band.low)

    def bare(i, s):
        r = i if i < T else T - 1
        return bool(np.any((s < lo[r]) | (s > hi[r])))

    repeat = 3 if quick else 7
    cost_llm = _per_sample(llm._check_profile, trace, repeat)
    cost_bare = _per_sample(bare, trace, repeat)
    cost_band = _per_sample(lambda i, s: band.check_sample(min(i, T - 1), s), trace, repeat)
    rows = [
        {"figure": "monitoring cost per F/T sample (low-level monitor profile check)", "value": cost_llm,
         "unit": "us", "baseline_name": "bare numpy band check, per sample", "baseline": cost_bare,
         "ratio": cost_llm / cost_bare, "note": f"{n} samples, 6 channels"},
        {"figure": "monitoring cost per F/T sample (NominalBand.check_sample)", "value": cost_band, "unit": "us",
         "baseline_name": "bare numpy band check, per sample", "baseline": cost_bare,
         "ratio": cost_band / cost_bare, "target": "<= 10 us", "ok": cost_band <= 10.0},
        {"figure": "1 kHz cells one core could watch (low-level monitor)", "value": 1000.0 / cost_llm,
         "unit": "cells", "baseline_name": "with the bare numpy check", "baseline": 1000.0 / cost_bare,
         "ratio": cost_bare / cost_llm, "target": ">= 100 cells (<= 10 us/sample)", "ok": 1000.0 / cost_llm >= 100},
    ]
    return rows


def latency_rows(quick: bool) -> list[dict]:
    return _latency(quick, record=True) + _latency(quick, record=False)


def _latency(quick: bool, record: bool) -> list[dict]:
    import tempfile

    from cell.sim import SimCell
    from cell.sim.episodes import run_episode
    from engine.clips import Engine
    from engine.plans import PlanNode
    from engine.supervisor.diagnoser import Diagnoser
    from engine.supervisor.monitor import Symptom
    from engine.supervisor.recovery import Recoverer
    from engine.tutor import Trainer
    from engine.supervisor.world import WorldModel
    from kb.loader import load_kb
    from learning.store import ExampleStore

    kb = load_kb()
    engine = Engine(kb, record=record)
    op = "approach-ungrasp"
    n_train = 20 if quick else 60
    failures = []
    with tempfile.TemporaryDirectory() as tmp, SimCell(seed=11) as sim, ExampleStore(Path(tmp) / "ex.db") as store:
        trainer = Trainer(kb, engine, store, Path(tmp) / "learned")
        from cell.sim.faults import draw_provocation

        rng = np.random.default_rng(3)
        for _ in range(n_train):
            ep = run_episode(sim, op, draw_provocation(rng, op, nominal_share=0.2))
            trainer.add_example(op, ep.label, ep.labels, ep.window, ep.trace, source="bench")
            if ep.labels.get("behavior") == "failure":
                failures.append(ep)
        trainer.learn(op)
    world = WorldModel(engine)
    world.add([("holding", "robot-1", "part-1")])
    world.add_node("n1", op, "place", 1, "running")
    diag, rec = Diagnoser(kb, engine), Recoverer(kb, engine)
    node = PlanNode(id="n1", operator=op, operands={"robot": "robot-1", "part": "part-1", "place": "fixture-1"})
    sensors = {"gripper-state": "clamping", "ft-signal": "ok", "controller": "ok", "jig-present": "true"}
    world.sync_sensors(sensors)
    times, clips_only, no_watchdog, no_memory = [], [], [], []
    run_seconds, run_memory = engine.max_seconds, engine.max_memory_mib
    reps = max(20, len(failures)) if quick else max(200, 4 * len(failures))
    for k in range(reps):
        ep = failures[k % len(failures)]
        e = f"b{k}"
        sym = Symptom(kind="deviation", node=node, operation=op,
                      breach={"channel": "Fz", "sample": 5, "amount": 40.0}, window=ep.window, sensors=sensors)
        t0 = time.perf_counter()
        d = diag.diagnose(e, sym)
        failures_ = ([d.failure] if d.failure else []) + d.also
        rec.propose(e, node, failures_)
        times.append(time.perf_counter() - t0)
        world.clear_episode([e], "n1")
        if record:  # the same diagnosis with the run's budgets (its watchdog) off, then the memory one only
            for tag, off, into in (("w", ("max_seconds", "max_memory_mib"), no_watchdog),
                                   ("m", ("max_memory_mib",), no_memory)):
                for name in off:
                    setattr(engine, name, None)
                t0 = time.perf_counter()
                d2 = diag.diagnose(e + tag, sym)
                rec.propose(e + tag, node, ([d2.failure] if d2.failure else []) + d2.also)
                into.append(time.perf_counter() - t0)
                engine.max_seconds, engine.max_memory_mib = run_seconds, run_memory
                world.clear_episode([e + tag], "n1")
        # the engine alone: the same facts asserted and run, no Python diagnosis around it
        facts = [("deviation", {"episode": e + "c", "node": "n1", "operation": op, "kind": "sensory",
                                "channel": "Fz", "sample": 5, "amount": 40.0})]
        facts += [("feature", {"episode": e + "c", "name": n, "value": v}) for n, v in d.features.items()]
        t0 = time.perf_counter()
        engine.assert_facts(facts)
        engine.run()
        clips_only.append(time.perf_counter() - t0)
        world.clear_episode([e + "c"], "n1")
    ms = sorted(t * 1000 for t in times)
    base = sorted(t * 1000 for t in clips_only)
    med, p99 = statistics.median(ms), ms[min(len(ms) - 1, int(0.99 * len(ms)))]
    how = "firing records on" if record else "firing records off"
    return [
        {"figure": f"latency deviation -> classification -> explanation -> recovery (median, {how})", "value": med,
         "unit": "ms", "baseline_name": "engine assert+run of the same facts", "baseline": statistics.median(base),
         "ratio": med / statistics.median(base), "target": "<= 2 ms", "ok": med <= 2.0,
         "note": f"{len(ms)} failures of {op}, {len(failures)} distinct windows"},
        {"figure": f"latency deviation -> chosen recovery (99th percentile, {how})", "value": p99, "unit": "ms",
         "baseline_name": "engine assert+run (99th percentile)", "baseline": base[min(len(base) - 1, int(0.99 * len(base)))],
         "target": "<= 10 ms", "ok": p99 <= 10.0},
    ] + ([_watchdog_row(med, no_watchdog, f"time budget of {run_seconds:g} s and memory budget of "
                                           f"{run_memory:g} MiB", "both budgets off", len(ms)),
          _watchdog_row(med, no_memory, f"memory budget of {run_memory:g} MiB", "the memory budget off "
                                        "(time budget on)", len(ms))] if record else [])


def _watchdog_row(med: float, without: list[float], what: str, off_name: str, n: int) -> dict:
    """What the run's budgets (a watchdog armed and disarmed per run, reading
    CLIPS's memory while it lasts) cost the latency."""
    off = statistics.median(t * 1000 for t in without)
    return {"figure": f"latency deviation -> chosen recovery, run {what} on "
                      "(median, firing records on)", "value": med, "unit": "ms",
            "baseline_name": f"the same with {off_name}", "baseline": off, "ratio": med / off,
            "target": "<= 1.05 (no measurable cost)", "ok": med / off <= 1.05,
            "note": f"{n} diagnoses each way, interleaved"}


def detection_rows(quick: bool) -> list[dict]:
    from engine.clips import Engine
    from engine.plans import load_plan
    from engine.supervisor.dispatcher import Supervisor
    from engine.plans import builtin_plan_path
    from engine.supervisor.harness import SimHarness
    from engine.tutor import Trainer
    from kb.loader import load_kb

    import tempfile

    from engine.journal import Journal, explain_event

    kb = load_kb()
    plan = load_plan(builtin_plan_path(), kb=kb)
    engine = Engine(kb)
    diffs = []
    runs = 4 if quick else 16
    with tempfile.TemporaryDirectory() as tmp, SimHarness(seed=21) as h:
        traces = h.nominal_traces(plan, lambda: Supervisor(kb, engine, port=h.new_port(plan),
                                                           before_node=h.before_node), 6 if quick else 10)
        bands = Trainer(kb, engine, None, ".", k=6.0).fit_bands(traces)
        band = bands["approach-ungrasp"]
        jpath = Path(tmp) / "journal.db"
        for r in range(runs):
            h.arm([("object-still", "approach-ungrasp", {"size": "large", "hardness": "hard", "weight": "high",
                                                          "at": 0.5})])
            h.reset(plan)
            # band only: the collision guard would otherwise stop some moves first
            h.frames.server("low_level_monitor").request("STOP_EVALUATION", name="collision-guard")
            with Journal(jpath) as journal:
                sup = Supervisor(kb, engine, port=h.new_port(plan), before_node=h.before_node, bands=bands,
                                 journal=journal, max_retries=0)
                rep = sup.run_plan(plan)
            for f in rep.failures:
                if f.kind != "deviation" or (f.detection or {}).get("kind") != "profile":
                    continue
                # the trace of the very move that was stopped, as the journal recorded it
                tr = explain_event(jpath, f.event, include_trace=True)["trace"]
                trace = np.asarray(tr["trace"], dtype=float)
                T = len(band.low)
                rows = np.minimum(np.arange(len(trace)), T - 1)
                out = np.any((trace < band.low[rows]) | (trace > band.high[rows]), axis=1)
                if out.any():
                    diffs.append(int(f.detection["sample"]) - int(np.argmax(out)))
    worst = max((abs(d) for d in diffs), default=None)
    return [{"figure": "detection delay after the band breach (worst case)", "value": worst, "unit": "samples",
             "target": "<= 1", "ok": worst is not None and worst <= 1,
             "note": f"{len(diffs)} band breaches in {runs} provoked runs; delays seen {sorted(set(diffs))}"}]


def _sequential(plan_path: Path, out: Path) -> Path:
    """The plan with every ``concurrent:`` group written as consecutive nodes."""
    import yaml

    doc = yaml.safe_load(plan_path.read_text(encoding="utf-8"))

    def flatten(node: dict) -> None:
        kids = []
        for child in node.get("children", []):
            kids.extend(child["concurrent"] if "concurrent" in child else [child])
        if "children" in node:
            node["children"] = kids
        for child in kids:
            flatten(child)
    flatten(doc["root"])
    out.write_text(yaml.safe_dump(doc, sort_keys=False), encoding="utf-8")
    return out


def concurrency_rows(quick: bool) -> list[dict]:
    import tempfile

    from engine.clips import Engine
    from engine.journal import Journal
    from engine.plans import builtin_plan_path, load_plan
    from engine.supervisor.dispatcher import Supervisor
    from engine.supervisor.harness import SimHarness
    from kb.loader import load_kb

    kb = load_kb()
    runs = 1 if quick else 3
    stage, branches, plan_t = [], [], {"concurrent": [], "sequential": []}
    with tempfile.TemporaryDirectory() as tmp, SimHarness(seed=4) as h:
        plans = {"concurrent": load_plan(builtin_plan_path(), kb=kb),
                 "sequential": load_plan(_sequential(Path(builtin_plan_path()), Path(tmp) / "seq.yaml"), kb=kb)}
        for r in range(runs):
            for how, plan in plans.items():      # side by side: the same seed for both
                h.arm([])
                h.reset(plan, seed=100 + r)
                with Journal(Path(tmp) / f"{how}{r}.db") as journal:
                    rep = Supervisor(kb, Engine(kb), port=h.new_port(plan), before_node=h.before_node,
                                     journal=journal).run_plan(plan)
                    events = list(journal.events())
                if rep.status != "succeeded":
                    continue
                plan_t[how].append(h.sim.scene_time)
                for e in events:
                    if e["kind"] == "stage-finished":
                        stage.append(e["data"]["sim_duration_s"])
                        branches.append(e["data"]["sum_sim_s"])
    if not stage or not plan_t["sequential"]:
        return [{"figure": "concurrent nodes: stage simulated time", "value": None, "unit": "s",
                 "note": "no nominal run succeeded"}]
    med = statistics.median
    return [
        {"figure": "concurrent nodes: stage simulated time", "value": med(stage), "unit": "s",
         "baseline": med(branches), "baseline_name": "sum of the nodes' times", "ratio": med(stage) / med(branches),
         "note": f"transfer beside feed-next-part, {len(stage)} runs"},
        {"figure": "concurrent nodes: plan simulated time", "value": med(plan_t["concurrent"]), "unit": "s",
         "baseline": med(plan_t["sequential"]), "baseline_name": "the stage's nodes in sequence",
         "ratio": med(plan_t["concurrent"]) / med(plan_t["sequential"]),
         "note": f"pick-and-place, {len(plan_t['concurrent'])}/{len(plan_t['sequential'])} runs"},
    ]


def run(quick: bool = False) -> list[dict]:
    return monitoring_rows(quick) + latency_rows(quick) + detection_rows(quick) + concurrency_rows(quick)


if __name__ == "__main__":  # pragma: no cover
    quick = "--quick" in sys.argv
    for row in run(quick=quick):
        v = row["value"]
        base = row.get("baseline")
        print(f"{row['figure']}: {v:.3f} {row['unit']}" if isinstance(v, float) else f"{row['figure']}: {v} {row['unit']}",
              f"| {row.get('baseline_name')}: {base:.3f}" if isinstance(base, float) else "",
              f"| ratio {row['ratio']:.2f}" if row.get("ratio") else "",
              f"| target {row['target']} ok={row.get('ok')}" if row.get("target") else "",
              f"| {row.get('note', '')}")
