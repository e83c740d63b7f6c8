"""Reliability under longer runs than CI affords (issue 6), side by side with a
reference where one exists:

- **fuzzing**: every reader (KB YAML files, domains, .clp safety check, cell
  model, plans, operator answers, UCI and paper data) on thousands of mutated
  and random inputs; value: inputs per second, ``ok`` when none raised
  anything but an ``InputError`` or ran past its time limit;
- **hard kills**: ``cellsup train`` and ``cellsup run`` SIGKILLed at random
  moments (20 each in a full run); value: kills after which a reported
  example or a committed journal event was missing (target 0);
- **load**: 1,000+ supervised primitives in a row on one engine (pick-and-place
  plans, a provoked failure every third plan); CLIPS facts and resident memory
  after the first plan (baseline) and at the end;
- **1 kHz monitoring**: how many cells' force/torque streams one core checks
  against their nominal bands in real time (``NominalBand.check_sample`` per
  sample), next to a bare numpy comparison of the same samples, and a check
  that that many streams interleaved really keep up for one second of data.

The fuzz targets and the kill checks are the ones the CI tests use
(``tests/fuzz_inputs.py``, ``tests/learning/test_store_durability.py``,
``tests/engine/test_journal_kill.py``).
"""
from __future__ import annotations

import collections
import os
import random
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:  # the test helpers live in the source checkout
    sys.path.insert(0, str(ROOT))


def _rss_mb() -> float:
    with open("/proc/self/statm") as fh:
        return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def fuzz_rows(per_target: int) -> list[dict]:
    from hypothesis import HealthCheck, given, settings

    from tests.fuzz_inputs import TARGETS, feed, inputs

    total, failures, codes = 0, [], collections.Counter()
    t0 = time.perf_counter()
    for name, (kind, _) in TARGETS.items():
        @settings(max_examples=per_target, deadline=None, database=None,
                  suppress_health_check=list(HealthCheck))
        @given(text=inputs(kind))
        def one(text):
            nonlocal total
            total += 1
            codes[feed(name, text)] += 1

        try:
            one()
        except Exception as exc:  # noqa: BLE001 - a finding, reported in the row
            failures.append(f"{name}: {type(exc).__name__}: {str(exc)[:200]}")
    seconds = time.perf_counter() - t0
    refused = total - codes.get("ok", 0)
    return [{"figure": f"fuzzed inputs, {len(TARGETS)} readers ({per_target} each)", "value": round(total / seconds, 1),
             "unit": "inputs/s", "target": "0 crashes or hangs", "ok": not failures,
             "note": (f"{total} inputs in {seconds:.1f} s, {refused} refused with an InputError, "
                      f"{len(set(codes) - {'ok'})} distinct codes; "
                      + ("; ".join(failures) if failures else "no crash, no hang"))}]


def train_kill_rows(kills: int, seed: int = 0) -> list[dict]:
    from tests.learning.test_store_durability import check_store_after_kill, kill_train_at

    rng = random.Random(seed)
    lost, reported, extra, problems = 0, [], 0, []
    for i in range(kills):
        with tempfile.TemporaryDirectory() as d:
            db = Path(d) / "store.db"
            r = kill_train_at(db, rng.uniform(0.8, 4.0), episodes=2000, seed=i)
            try:
                n = check_store_after_kill(db, r)
            except AssertionError as exc:
                lost += 1
                problems.append(str(exc).splitlines()[0][:120])
                continue
            reported.append(r)
            extra += n - r
    return [{"figure": "SIGKILLed `cellsup train`: kills that lost a reported example", "value": lost,
             "unit": f"of {kills}", "target": "0", "ok": lost == 0,
             "note": (f"killed after {min(reported, default=0)}-{max(reported, default=0)} reported examples; "
                      f"{extra} kill(s) caught an example committed but not yet reported; integrity_check ok"
                      + ("; " + "; ".join(problems) if problems else ""))}]


def journal_kill_rows(kills: int, seed: int = 0) -> list[dict]:
    from tests.engine.test_journal_kill import check_journal_after_kill, kill_run_after_first_event

    rng = random.Random(seed)
    lost, kept, problems = 0, [], []
    for _ in range(kills):
        with tempfile.TemporaryDirectory() as d:
            journal = Path(d) / "journal.db"
            seen = kill_run_after_first_event(journal, rng.uniform(0.0, 0.8))
            try:
                kept.append(check_journal_after_kill(journal, seen))
            except AssertionError as exc:
                lost += 1
                problems.append(str(exc).splitlines()[0][:120])
    return [{"figure": "SIGKILLed `cellsup run`: kills that lost a committed journal event", "value": lost,
             "unit": f"of {kills}", "target": "0", "ok": lost == 0,
             "note": (f"journals of {min(kept, default=0)}-{max(kept, default=0)} events, each a gap-free "
                      "prefix with every event a reader saw" + ("; " + "; ".join(problems) if problems else ""))}]


def load_rows(primitives: int) -> list[dict]:
    import logging

    from engine.clips import Engine
    from engine.journal import Journal
    from engine.plans import load_plan
    from engine.supervisor.dispatcher import Supervisor
    from engine.supervisor.harness import SimHarness
    from kb.loader import load_kb

    logging.getLogger("engine").setLevel(logging.ERROR)  # the provoked failures are expected
    kb = load_kb()
    engine = Engine(kb, record=False)
    plan = load_plan(ROOT / "examples" / "plans" / "pick-and-place.yaml", kb=kb)
    per_plan = sum(1 for n in plan.walk() if not n.children)
    statuses: collections.Counter[str] = collections.Counter()
    done = 0
    rss_first = None
    # Facts after a plan, by the kind of plan (a plan with a provoked failure
    # ends holding its diagnosis facts): growth is a later plan of one kind
    # ending with more than the first plan of that kind.
    first: dict[str, int] = {}
    latest: dict[str, int] = {}
    peak_facts = 0
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as d, SimHarness(seed=0) as harness, Journal(Path(d) / "j.db") as journal:
        i = 0
        while done < primitives:
            kind = "failure" if i % 3 == 2 else "clean"
            harness.arm(provocations=[("object", "approach-ungrasp")] if kind == "failure" else [], faults=[])
            harness.reset(plan)
            sup = Supervisor(kb, engine, journal=journal, port=harness.new_port(plan), before_node=harness.before_node)
            statuses[sup.run_plan(plan).status] += 1
            done += per_plan
            n_facts = len(engine.facts())
            peak_facts = max(peak_facts, n_facts)
            first.setdefault(kind, n_facts)
            latest[kind] = n_facts
            if rss_first is None:
                rss_first = _rss_mb()
            i += 1
        rss_end = _rss_mb()
    seconds = time.perf_counter() - t0
    kb_facts = len(kb.taxonomy.nodes) + len(kb.causal) + sum(
        len(s) for n in kb.taxonomy.nodes.values() for s in (n.attribute_sets or [n.attributes] if n.attributes else []))
    facts_end, facts_first = latest["clean"], first["clean"]
    growth = max(latest[k] / first[k] for k in first)
    return [
        {"figure": f"CLIPS facts after {done} supervised primitives ({i} plans)", "value": facts_end, "unit": "facts",
         "baseline_name": "after the first clean plan", "baseline": facts_first, "ratio": round(facts_end / facts_first, 3),
         "target": "no growth (ratio <= 1.05 for clean and failure plans)", "ok": growth <= 1.05,
         "note": f"after plans with a provoked failure: first {first.get('failure')}, last {latest.get('failure')}; "
                 f"peak {peak_facts}; about {kb_facts} are the KB's own; plans {dict(statuses)}; {seconds:.0f} s"},
        {"figure": f"resident memory after {done} supervised primitives", "value": round(rss_end, 1), "unit": "MB",
         "baseline_name": "after the first plan", "baseline": round(rss_first, 1),
         "ratio": round(rss_end / rss_first, 3), "target": "<= +10 MB", "ok": rss_end - rss_first <= 10.0,
         "note": "one engine, one simulated cell, one journal for the whole series"},
    ]


def monitoring_rows(quick: bool) -> list[dict]:
    import numpy as np

    from learning.band import NominalBand

    rng = np.random.default_rng(0)
    T = 1000  # one second of a 1 kHz stream
    nominal = rng.normal(0.0, 1.0, size=(12, T, 6)) + np.linspace(0, 5, T)[None, :, None]
    band = NominalBand.fit(nominal, k=3.0)
    stream = nominal.mean(axis=0) + rng.normal(0.0, 0.3, size=(T, 6))
    low, high = band.low, band.high

    def per_sample(fn, n):
        t0 = time.perf_counter()
        for j in range(n):
            fn(j % T)
        return (time.perf_counter() - t0) / n

    n = 5_000 if quick else 50_000
    cost = per_sample(lambda i: band.check_sample(i, stream[i]), n)
    bare = per_sample(lambda i: bool(((stream[i] < low[i]) | (stream[i] > high[i])).any()), n)
    cells = int(1.0 / (cost * T))
    # many cells at once: that many bands and streams, interleaved sample by sample
    k = max(1, int(cells * 0.8))
    bands = [band] * k
    streams = [stream + rng.normal(0.0, 0.05, size=stream.shape) for _ in range(min(k, 50))]
    span = 200 if quick else T
    t0 = time.perf_counter()
    breaches = 0
    for i in range(span):
        for c in range(k):
            if bands[c].check_sample(i, streams[c % len(streams)][i]) is not None:
                breaches += 1
    wall = (time.perf_counter() - t0) * (T / span)
    return [
        {"figure": "F/T sample checked against its nominal band", "value": round(cost * 1e6, 2), "unit": "us",
         "baseline_name": "bare numpy comparison of the same sample", "baseline": round(bare * 1e6, 2),
         "ratio": round(cost / bare, 2), "target": "<= 10 us", "ok": cost * 1e6 <= 10.0,
         "note": "learning.band.NominalBand.check_sample, 6 channels"},
        {"figure": "cells monitored at 1 kHz on one core", "value": cells, "unit": "cells",
         "baseline_name": "cells by the bare numpy check", "baseline": int(1.0 / (bare * T)),
         "ratio": round(cells / max(1, int(1.0 / (bare * T))), 2), "target": ">= 100", "ok": cells >= 100 and wall <= 1.0,
         "note": f"{k} streams interleaved: 1 s of data checked in {wall:.2f} s ({breaches} breaches in "
                 f"{span * k} samples)"},
    ]


def isolation_rows(quick: bool) -> list[dict]:
    """What keeping CLIPS from taking the supervisor down costs, side by side.

    The deviation -> recovery latency (``bench_supervisor._latency``: diagnosis
    and recovery proposal of a provoked failure, records on) with the engine
    reporting each run to a guardian over a pipe, as under ``cellsup run``,
    and without, in alternating calls; then a load of the built-in KB with its
    trial in a confined child process and without.
    """
    import statistics
    import subprocess

    from bench.bench_supervisor import _latency
    from engine import guardian
    from engine.clips import Engine, sandbox
    from kb.loader import load_kb

    # the guardian is another process reading the pipe (a thread here would
    # contend for the GIL, which the real guardian does not)
    reader = subprocess.Popen(["cat"], stdin=subprocess.PIPE, stdout=subprocess.DEVNULL)
    guarded, bare = [], []
    try:
        for _ in range(1 if quick else 3):
            for on in (False, True):
                guardian.WATCH_FD = reader.stdin.fileno() if on else None
                median, _ = _latency(quick, record=True)
                (guarded if on else bare).append(round(median["value"], 3))
        # the guardian's part of one run alone, many times: the two notes
        guardian.WATCH_FD = reader.stdin.fileno()
        n = 2_000 if quick else 20_000
        t0 = time.perf_counter()
        for _ in range(n):
            guardian.run_started()
            guardian.run_ended()
        notes_us = (time.perf_counter() - t0) / n * 1e6
    finally:
        guardian.WATCH_FD = None
        reader.stdin.close()
        reader.wait()
    kb = load_kb()
    trial, plain = [], []
    for _ in range(3 if quick else 10):
        for budget, out in ((sandbox.LoadBudget(), trial), (None, plain)):
            t0 = time.perf_counter()
            Engine(kb, record=False, load_budget=budget)
            out.append((time.perf_counter() - t0) * 1000)
    g, b = statistics.median(guarded), statistics.median(bare)
    lt, lp = statistics.median(trial), statistics.median(plain)
    return [
        {"figure": "deviation -> recovery latency under the guardian (median)", "value": round(g, 3), "unit": "ms",
         "baseline_name": "same, no guardian", "baseline": round(b, 3), "ratio": round(g / b, 3),
         "target": "cost <= 5 % of the latency", "ok": g <= b * 1.05,
         "note": f"records on; alternating calls, medians {guarded} vs {bare} ms; the guardian cost is one "
                 f"pipe write when a run starts and one when it ends"},
        {"figure": "the guardian's notes for one run of the rules", "value": round(notes_us, 2), "unit": "us",
         "baseline_name": "deviation -> recovery latency, no guardian (median)", "baseline": round(b * 1000, 1),
         "ratio": round(notes_us / (b * 1000), 5), "target": "<= 1 % of the latency per run", "ok": notes_us <= b * 10,
         "note": "run_started() and run_ended(): one pipe write each, read by another process"},
        {"figure": "loading the built-in KB with its trial in a confined child", "value": round(lt, 1), "unit": "ms",
         "baseline_name": "same load, no trial", "baseline": round(lp, 1), "ratio": round(lt / lp, 2),
         "target": "a load, not the latency path: reported", "ok": True,
         "note": "fork, load and reset in the child under time and memory budgets, then the load itself"},
    ]


# one run is minutes long (kills, fuzzing, 1,000 primitives): the runner repeats it once
REPEAT = 1


def run(quick: bool = False) -> list[dict]:
    """All rows; ``quick`` (a few seconds) skips the kills, which start child processes."""
    rows = monitoring_rows(quick)
    rows += fuzz_rows(10 if quick else 2000)
    if quick:
        rows += [{"figure": f"SIGKILLed `cellsup {c}`: kills that lost data", "value": None, "unit": "of 20",
                  "note": "full run only (python -m bench reliability)"} for c in ("train", "run")]
    else:
        rows += train_kill_rows(20)
        rows += journal_kill_rows(20)
    rows += load_rows(18 if quick else 1000)
    rows += isolation_rows(quick)
    return rows


if __name__ == "__main__":  # pragma: no cover
    import json

    quick = "--quick" in sys.argv
    for row in run(quick=quick):
        print(json.dumps(row))
