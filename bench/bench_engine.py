"""Engine vs raw clipspy: assertion + rule firing throughput, firing-record cost, KB load.

The workload is the supervisor's: Python asserts a batch of template facts
(a numeric slot, a symbol slot), a rule fires on part of them and asserts a
fact of its own. The raw baseline does the same with clipspy's own API
(``Template.assert_fact`` + ``Environment.run``) on an environment holding the
same constructs, measured in the same process, best of several repeats.

Run: ``python -m bench engine`` (or ``python bench/bench_engine.py``).
"""
from __future__ import annotations

import tempfile
import time
from pathlib import Path

import clips

from engine.clips import Engine
from kb.clp import top_level_forms

CONSTRUCTS = """
(deftemplate reading (slot id (type INTEGER)) (slot kind (type SYMBOL)) (slot value (type INTEGER)))
(deftemplate alarm (slot id (type INTEGER)) (slot kind (type SYMBOL)))
(defrule high-reading
  (reading (id ?i) (kind ?k) (value ?v&:(> ?v 50)))
  =>
  (assert (alarm (id ?i) (kind ?k))))
"""


def _raw(n: int) -> float:
    env = clips.Environment()
    for c in _constructs():
        env.build(c)
    tpl = env.find_template("reading")
    kinds = [clips.Symbol("force"), clips.Symbol("torque")]
    t0 = time.perf_counter()
    for i in range(n):
        tpl.assert_fact(id=i, kind=kinds[i & 1], value=i % 100)
    fired = env.run()
    dt = time.perf_counter() - t0
    assert fired == n // 2 - (n // 100), fired
    return dt


def _engine(n: int, record: bool, path: Path) -> float:
    eng = Engine(record=record)
    eng.load_rules([path])
    kinds = ["force", "torque"]
    t0 = time.perf_counter()
    eng.assert_facts(("reading", {"id": i, "kind": kinds[i & 1], "value": i % 100}) for i in range(n))
    fired = eng.run()
    dt = time.perf_counter() - t0
    assert fired == n // 2 - (n // 100), fired
    if record:
        assert len(eng.firings) == fired and eng.firings[0].matched[0]["__template"] == "reading"
    return dt


def _constructs() -> list[str]:
    text = CONSTRUCTS.strip()
    return [text[start:end] for start, end, _, _ in top_level_forms(text)]


def _best(fn, repeat: int) -> float:
    return min(fn() for _ in range(repeat))


def run(quick: bool = False) -> list[dict]:
    n = 2000 if quick else 20000
    repeat = 2 if quick else 5
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench.clp"
        path.write_text(CONSTRUCTS)
        raw = _best(lambda: _raw(n), repeat)
        off = _best(lambda: _engine(n, False, path), repeat)
        on = _best(lambda: _engine(n, True, path), repeat)

    from kb.loader import load_kb

    kb = load_kb()
    n_files = len(kb.rule_files) + len(kb.learned_files)
    t0 = time.perf_counter()
    eng = Engine(kb, record=False)
    load = time.perf_counter() - t0
    eng.assert_facts([("world", {"relation": "holding", "args": ["robot-1", f"part-{i}"]}) for i in range(200)])
    t0 = time.perf_counter()
    eng.reload_rules()
    reload = time.perf_counter() - t0

    raw_rate, off_rate, on_rate = n / raw, n / off, n / on
    return [
        {"figure": f"Engine assert+fire throughput, record=False ({n} facts)", "value": off_rate,
         "unit": "facts/s", "baseline_name": "raw clipspy Template.assert_fact + run", "baseline": raw_rate,
         "ratio": off_rate / raw_rate, "target": ">= 0.8 of raw clipspy", "ok": off_rate / raw_rate >= 0.8,
         "note": "ratio = Engine rate / raw rate"},
        {"figure": f"Engine assert+fire throughput, record=True ({n} facts)", "value": on_rate,
         "unit": "facts/s", "baseline_name": "raw clipspy Template.assert_fact + run", "baseline": raw_rate,
         "ratio": on_rate / raw_rate,
         "note": "firing records from CLIPS's before-firing, assert and retract callbacks; ratio = Engine rate / raw rate"},
        {"figure": f"Engine(kb) load of the built-in KB (safety check, {n_files} .clp files, KB facts)",
         "value": load * 1000, "unit": "ms"},
        {"figure": "Engine.reload_rules() with 200 world facts carried over", "value": reload * 1000,
         "unit": "ms"},
    ]


if __name__ == "__main__":  # pragma: no cover
    for row in run():
        ratio = f"  ratio {row['ratio']:.2f}" if row.get("ratio") is not None else ""
        base = f"  (baseline {row['baseline']:.0f} {row['unit']})" if row.get("baseline") else ""
        print(f"{row['figure']}: {row['value']:.1f} {row['unit']}{base}{ratio}")
