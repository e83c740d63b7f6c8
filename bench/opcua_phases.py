"""The path from a stopped move to its recovery, phase by phase, in process and over
OPC UA in one process (runs alternate between the two links), with a tree's own code.

    git archive <rev> | tar -x -C /tmp/before
    python bench/opcua_phases.py /tmp/before     # that tree's code
    python bench/opcua_phases.py .               # this tree's code

Per failure (the pick-and-place plan, a stopped object in the transfer's way), the
median wall and supervisor-thread CPU time (ms) of: the notification's arrival ->
the stopped move's answer back in the port (OPC UA only), -> the deviation
announced, -> the diagnosis, -> the recovery chosen; and the OPC UA client thread's
own CPU time from the deviation announced to the recovery chosen. ``--nap S``
sleeps S seconds in the supervisor's thread at the in-process stop (it then
resumes from a wait, as over OPC UA). Alternate the calls to compare trees on a
shared machine; the CPU times are what a loaded machine inflates least.
"""
from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

PHASES = (("arrived", "answered"), ("answered", "announced"), ("announced", "diagnosed"),
          ("diagnosed", "chosen"), ("announced", "chosen"))


def _one(harness, mode: str, plan, kb, engine, path: Path, nap: float, link, clock) -> dict:
    """One supervised run; the phase stamps (perf_counter, thread_time) of its first failure."""
    from engine.journal import Journal
    from engine.supervisor.dispatcher import Supervisor

    harness.arm([("object-still", "transfer", {"size": "large", "hardness": "hard", "at": 0.5})])
    harness.reset(plan)
    st: dict[str, tuple] = {}

    def stamp(name: str) -> None:
        st.setdefault(name, (time.perf_counter(), time.thread_time(),
                             time.clock_gettime(clock) if clock is not None else 0.0))

    def observe(kind, text, data):
        if kind == "deviation":
            stamp("announced")
        elif kind == "diagnosis" and "announced" in st:
            stamp("diagnosed")
        elif kind in ("recovery", "escalate") and "announced" in st:
            stamp("chosen")
    with Journal(path) as journal:
        port = harness.new_port(plan)
        execute = port.execute

        def timed(*args, **kwargs):
            ex = execute(*args, **kwargs)
            if not ex.ok:
                if mode == "local" and nap:
                    time.sleep(nap)
                stamp("answered")
            return ex
        port.execute = timed
        Supervisor(kb, engine, journal=journal, port=port, before_node=harness.before_node, max_retries=1,
                   seed=0, observer=observe).run_plan(plan)
    if mode == "ua" and link.last_deviation and "answered" in st:
        ago = time.time() - link.last_deviation["received_at"]
        st["arrived"] = (time.perf_counter() - ago, None, None)
    return st


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("tree")
    ap.add_argument("--runs", type=int, default=12)
    ap.add_argument("--nap", type=float, default=0.0)
    args = ap.parse_args(argv)
    root = Path(args.tree).resolve()
    sys.path.insert(0, str(root))
    import logging

    from bench.bench_opcua import _link, _Served
    from engine.clips import Engine
    from engine.plans import load_plan
    from engine.supervisor.harness import SimHarness
    from engine.supervisor.remote import RemoteCell
    from kb.loader import load_kb

    logging.getLogger("asyncua").setLevel(logging.ERROR)
    kb = load_kb()
    plan = load_plan(root / "examples" / "plans" / "pick-and-place.yaml", kb=kb)
    out: dict[str, dict[str, list[float]]] = {"local": {}, "ua": {}}
    with tempfile.TemporaryDirectory() as tmp:
        served = _Served(Path(tmp) / "server")
        link = _link(served.endpoint, Path(tmp) / "client")
        clock = time.pthread_getcpuclockid(link._thread.ident)
        harnesses = {"local": SimHarness(seed=5), "ua": SimHarness(seed=5, remote=RemoteCell(link))}
        engines = {m: Engine(kb) for m in harnesses}
        try:
            for r in range(args.runs):
                for mode in (("local", "ua") if r % 2 else ("ua", "local")):
                    st = _one(harnesses[mode], mode, plan, kb, engines[mode], Path(tmp) / f"{mode}{r}.db",
                              args.nap, link, clock)
                    _add(out[mode], st)
        finally:
            for h in harnesses.values():
                h.close()
            served.stop()
    _print(root, args, out)
    return 0


def _add(into: dict[str, list[float]], st: dict) -> None:
    if "chosen" not in st:
        return
    for a, b in PHASES:
        if a in st and b in st:
            into.setdefault(f"{a} -> {b} wall", []).append((st[b][0] - st[a][0]) * 1000.0)
            if st[a][1] is not None:
                into.setdefault(f"{a} -> {b} cpu", []).append((st[b][1] - st[a][1]) * 1000.0)
    into.setdefault("OPC UA client thread cpu, announced -> chosen", []).append(
        (st["chosen"][2] - st["announced"][2]) * 1000.0)


def _print(root: Path, args, out: dict) -> None:
    print(f"{root}: {args.runs} runs each way" + (f", in-process nap {args.nap:g} s" if args.nap else ""))
    for key in out["ua"]:
        local = out["local"].get(key)
        left = f"{statistics.median(local):7.3f}" if local and not key.startswith("OPC UA") else "      -"
        print(f"  {key:48s} in process {left}   OPC UA {statistics.median(out['ua'][key]):7.3f} ms"
              f"  (n={len(out['ua'][key])})")


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
