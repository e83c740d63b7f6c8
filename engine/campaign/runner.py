"""Running a campaign: nominal training, then many supervised runs of drawn provocations and faults.

:func:`run_campaign` is what ``cellsup campaign`` runs; it writes the journal,
``report.json`` (:mod:`.scoring`), ``summary.md`` and the PNGs (:mod:`.report`).
"""
from __future__ import annotations

import contextlib
import json
import math
import sys
import time
from pathlib import Path
from typing import Any, Callable

import numpy as np

from kb.fileio import replace_file
from kb.loader import load_kb

from engine.clips import Engine
from engine.errors import PlanError
from engine.journal import Journal
from engine.plans import builtin_plan_path, load_plan
from engine.supervisor.cellport import check_positions
from engine.supervisor.dispatcher import Supervisor
from engine.supervisor.harness import SimHarness
from engine.tutor import OperatorAnswer, Trainer

from .mix import CampaignError, Mix, default_mix
from .report import render_summary, write_plots
from .scoring import score_journal

__all__ = ["run_campaign", "check_campaign", "progress_printer", "OUTPUTS"]


class _CellHand:
    """The campaign's human operator: does what the cell needs done by hand (clears it, refills a
    feeder, acknowledges a replan) and classifies nothing, so every classification and
    cause scored is the supervisor's own."""

    def ask(self, question: Any) -> Any:
        if question.kind in ("clear", "escalation"):
            return OperatorAnswer(confirmed=True, source="campaign")
        return OperatorAnswer(declined=True, source="campaign")


# ---------------------------------------------------------------- running

def progress_printer(stream=None) -> Callable[[str, bool], None]:
    """``say(text, final=False)``: progress on one rewritten line on a terminal, one line each otherwise."""
    stream = stream or sys.stderr
    tty = hasattr(stream, "isatty") and stream.isatty()

    def say(text: str, final: bool = False) -> None:
        if tty:
            stream.write("\r" + text.ljust(78) + ("\n" if final else ""))
        else:
            stream.write(text + "\n")
        stream.flush()
    return say


def _check_counts(runs: int, band_k, nominal_runs: int) -> list[float]:
    """The band half-widths as floats; CP120 for a count or half-width that cannot be run."""
    if int(runs) < 1:
        raise CampaignError("give at least 1 run", path="--runs", code="CP120")
    ks = [float(k) for k in band_k]
    if not ks or any(not math.isfinite(k) or k <= 0 for k in ks):
        raise CampaignError("band half-widths are positive numbers of standard deviations", path="--band-k",
                            code="CP120")
    if nominal_runs < 2:
        raise CampaignError("at least 2 nominal runs (a band needs them)", path="--nominal-runs",
                            code="CP120")
    return ks


def run_campaign(plan: str | Path | None = None, *, runs: int = 100, seed: int = 0, mix: str | Path | Mix | None = None,
                 band_k: tuple[float, ...] | list[float] = (6.0,), out: str | Path = "cellsup-campaign",
                 nominal_runs: int = 8, max_retries: int = 2, progress: Callable[[str], None] | None = None,
                 every: int = 10, kb: Any = None, engine: Any = None,
                 harness: SimHarness | None = None) -> dict:
    """Run a campaign and write ``out/report.json``, ``out/summary.md``, PNGs and ``out/journal.db``.

    ``plan``: a plan file (default: the built-in pick-and-place); ``mix``: a mix file or
    :class:`Mix` (default :func:`default_mix`); ``band_k``: one campaign per value, on the
    same draws. ``kb``/``engine``: the knowledge base and a loaded engine to supervise with
    (default: the built-in KB with its learned rules). ``harness``: the simulated cell to run
    on, e.g. one served over OPC UA (``SimHarness(seed, remote=RemoteCell(link))``; the
    caller closes it); default: a new in-process one from ``seed``. Returns the report (what ``report.json`` holds, plus ``timing``, which
    the file leaves out so that the same arguments give the same file).

    Raises :class:`CampaignError` (CP1xx) and the plan's ``PlanError`` for bad input,
    before the cell starts.
    """
    kb = kb if kb is not None else load_kb()
    ks, plan_obj, the_mix = _checked(plan, runs, band_k, nominal_runs, mix, out, kb)
    out = Path(out)
    _prepare_out(out)
    say = progress or (lambda text: None)

    engine = engine if engine is not None else Engine(kb)
    t0 = time.perf_counter()
    index: list[dict] = []
    own = harness is None
    with (SimHarness(seed=seed) if own else contextlib.nullcontext(harness)) as harness, \
            Journal(out / "journal.db") as journal:
        say(f"nominal training: {nominal_runs} runs of {plan_obj.name}")
        traces = harness.nominal_traces(
            plan_obj, lambda: Supervisor(kb, engine, port=harness.new_port(plan_obj),
                                         before_node=harness.before_node), nominal_runs)
        draws = [the_mix.draw(np.random.default_rng([seed, i])) for i in range(int(runs))]
        t_runs = time.perf_counter()
        total = len(ks) * int(runs)
        done = 0
        for k in ks:
            bands = Trainer(kb, engine, store=None, out_dir=str(out), k=k).fit_bands(traces)
            for i, (provs, faults) in enumerate(draws):
                harness.arm(provs, faults)
                harness.reset(plan_obj, seed=[seed, i, 1])
                sup = Supervisor(kb, engine, journal=journal, port=harness.new_port(plan_obj),
                                 before_node=harness.before_node, bands=bands, operator=_CellHand(),
                                 max_retries=max_retries, seed=seed)
                rep = harness.supervise(sup, plan_obj)
                journal.record("campaign-run", run=rep.run, index=i, band_k=k)
                index.append({"run": rep.run, "index": i, "band_k": k,
                              "provoked": [f"{a}@{b}" for a, b in provs], "faults": [f"{a}@{b}" for a, b in faults]})
                done += 1
                if done % max(1, every) == 0 or done == total:
                    rate = done / max(time.perf_counter() - t_runs, 1e-9)
                    say(f"run {done}/{total} (band k {k:g}): {rate:.1f} runs/s")
    supervised = time.perf_counter() - t_runs
    report = score_journal(out / "journal.db", plan=plan_obj, kb=kb)
    report = {"plan": plan_obj.name, "runs": int(runs), "seed": int(seed), "band_k": ks,
              "nominal_runs": int(nominal_runs), "max_retries": int(max_retries),
              "mix": the_mix.to_dict(), **report, "runs_index": index}
    # replaced, never written through a link planted under the name while the campaign ran
    replace_file(out / "report.json", json.dumps(report, indent=2, sort_keys=True))
    replace_file(out / "summary.md", render_summary(report))
    report["plots"] = write_plots(report, out)
    # runs/s of the supervised runs (their truth recorded), nominal training and scoring not counted
    report["timing"] = {"wall_s": round(time.perf_counter() - t0, 2),
                        "runs_per_s": round(total / supervised, 2) if supervised > 0 else None}
    return report


def check_campaign(plan: str | Path | None = None, *, runs: int = 100, mix: str | Path | Mix | None = None,
                   band_k=(6.0,), out: str | Path = "cellsup-campaign", nominal_runs: int = 8,
                   kb: Any = None, **_ignored: Any) -> None:
    """Check a campaign's arguments as :func:`run_campaign` does, without running it or touching
    ``out`` (before connecting to a served cell)."""
    _checked(plan, runs, band_k, nominal_runs, mix, out, kb if kb is not None else load_kb())


def _checked(plan, runs, band_k, nominal_runs, mix, out, kb) -> tuple[list[float], Any, Mix]:
    ks = _check_counts(runs, band_k, nominal_runs)
    plan_path = Path(plan) if plan is not None else builtin_plan_path()
    plan_obj = load_plan(plan_path, kb=kb)
    missing = check_positions(plan_obj)
    if missing:
        raise PlanError(diagnostics=missing)
    if isinstance(mix, Mix):
        the_mix = mix
    elif mix is not None:
        the_mix = Mix.load(mix, plan_obj)
    else:
        the_mix = default_mix(plan_obj)
    _check_out(Path(out))
    return ks, plan_obj, the_mix


#: Files a campaign writes in ``out`` (an earlier campaign's are replaced).
OUTPUTS = ("report.json", "summary.md", "journal.db", "journal.db-wal", "journal.db-shm")


def _check_out(out: Path) -> None:
    if out.exists() and not out.is_dir():
        raise CampaignError(f"--out {out}: is a file, not a folder", path=str(out), code="CP121")
    if out.is_dir():
        rep = out / "report.json"
        mine = False
        try:
            mine = rep.is_file() and "runs_index" in json.loads(rep.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, ValueError):
            mine = False
        clash = [n for n in OUTPUTS if (out / n).exists()]
        if clash and not mine:
            raise CampaignError(f"--out {out}: holds {', '.join(clash)} that no campaign wrote; give an empty "
                                f"or new folder", path=str(out), code="CP121")


def _prepare_out(out: Path) -> None:
    _check_out(out)
    try:
        out.mkdir(parents=True, exist_ok=True)
        for n in OUTPUTS:
            (out / n).unlink(missing_ok=True)
        for png in out.glob("confusion-*.png"):
            png.unlink()
        (out / "operating-curve.png").unlink(missing_ok=True)
    except OSError as exc:
        raise CampaignError(f"--out {out}: cannot write there: {exc.strerror or exc}", path=str(out),
                            code="CP121") from None
