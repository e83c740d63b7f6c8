"""Speed of the simulated cell, side by side with the raw PyBullet step rate of the same scene.

- training episodes per second (``run_episode`` with provocations drawn as
  ``cellsup train`` draws them), per operation, against the bound set by
  physics alone: the raw ``stepSimulation`` rate of the same scene divided by
  the steps one episode takes (so the ratio is the share of an episode's time
  spent stepping the physics; the rest is sensing, monitoring and labelling);
- the raw step rate itself;
- the cost of reading a device-backed slot through the frame system against
  sending the same request to the server directly (what the abstract machine
  adds to one read).

Run ``python bench/bench_cell.py`` or ``python -m bench cell``.
"""
from __future__ import annotations

import time

OPERATIONS = ("approach-ungrasp", "approach-grasp", "transfer")


def _raw_step_rate(sim, steps: int) -> float:
    import pybullet as p

    sim.reset()
    sim.teleport(0.55, 0.0, 0.33, 0.0)
    sim.grasp(sim.part)
    t0 = time.perf_counter()
    for _ in range(steps):
        p.stepSimulation(physicsClientId=sim.client)
    return steps / (time.perf_counter() - t0)


def run(quick: bool = False) -> list[dict]:
    from cell.model import load_cell_model
    from cell.sim import SimCell
    from cell.sim.faults import draw_provocation
    from cell.sim.episodes import run_episode

    n = 10 if quick else 60
    rows: list[dict] = []
    with SimCell(seed=0) as sim:
        # best of three: the machine is shared, and the bound should not be understated
        raw = max(_raw_step_rate(sim, 300 if quick else 2000) for _ in range(3))
        rows.append({"figure": "raw PyBullet step rate, cell scene", "value": round(raw), "unit": "steps/s",
                     "note": "stepSimulation only, robot holding a part, 6 parked objects, 3 tools"})
        for op in (OPERATIONS[:1] if quick else OPERATIONS):
            steps = 0
            t0 = time.perf_counter()
            for _ in range(n):
                prov = draw_provocation(sim.rng, op)
                run_episode(sim, op, prov)
                steps += sim.sample_index * sim.steps_per_sample + 16   # samples x steps + the settle steps
            elapsed = time.perf_counter() - t0
            eps = n / elapsed
            bound = raw / (steps / n)
            rows.append({"figure": f"training episodes/s, {op}", "value": round(eps, 1), "unit": "episodes/s",
                         "baseline_name": "physics-only bound (raw step rate / steps per episode)",
                         "baseline": round(bound, 1), "ratio": round(eps / bound, 2),
                         "target": ">= 20", "ok": eps >= 20,
                         "note": f"{n} episodes, {steps / n:.0f} physics steps each, provocations as cellsup train"})
        frames = load_cell_model()
        sim.bind(frames)
        reps = 200 if quick else 2000
        t0 = time.perf_counter()
        for _ in range(reps):
            sim.server.request("GET_POSITION")
        direct = (time.perf_counter() - t0) / reps * 1e6
        t0 = time.perf_counter()
        for _ in range(reps):
            frames.get("blearn_robot", "current_position")
        via = (time.perf_counter() - t0) / reps * 1e6
        rows.append({"figure": "read current_position through the frames (if_read demon)", "value": round(via, 1),
                     "unit": "us", "baseline_name": "GET_POSITION request sent directly", "baseline": round(direct, 1),
                     "ratio": round(via / direct, 2),
                     "note": "agent -> supported_by -> robot component -> demon -> operational server"})
    return rows


if __name__ == "__main__":  # pragma: no cover
    import sys

    quick = "--quick" in sys.argv
    for row in run(quick=quick):
        extra = ""
        if "baseline" in row:
            extra = f"   vs {row['baseline_name']}: {row['baseline']} (ratio {row['ratio']})"
        print(f"{row['figure']:<60} {row['value']:>10} {row['unit']}{extra}")
