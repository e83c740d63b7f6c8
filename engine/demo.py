"""The main job (``cellsup demo``): train, learn, supervise a Pick-and-Place with provoked failures, report.

On the built-in KB and the simulated B-LEARN cell, with no other input:

1. **nominal training**: the Pick-and-Place plan runs ``nominal_runs`` times
   unmonitored by bands; each motion's trace goes into its nominal band;
2. **provoked-error training**: ``episodes`` labelled episodes per trained
   operation (approach-grasp, transfer, approach-ungrasp) with objects in the
   arm's path, as in the paper's training, into the example store;
3. **learning**: SKIL per operation, exported as ``.clp`` and hot-loaded;
4. **supervised runs**: a nominal run, then runs with provoked failures of
   different kinds, and one with a system fault, each detected, classified,
   explained and recovered or escalated; the operator (a scripted one, its
   answers written to ``operator-answers.yaml``) clears the cell when asked
   and classifies what the rules could not, and its answers are re-learned;
5. **report**: ``report.json``, the journal, the learned rules and PNG plots
   (force profiles against bands, each failure's trace against its band, the
   learned taxonomies).
"""
from __future__ import annotations

import contextlib
import json
import logging
import shutil
from dataclasses import replace
import time
from pathlib import Path
from typing import Any, Callable

import numpy as np

from kb.errors import InputError
from kb.fileio import replace_file, save_figure
from kb.loader import load_kb
from learning.store import ExampleStore

from engine.campaign import run_campaign
from engine.clips import Engine
from engine.graphdraw import draw_learned_tree
from engine.journal import Journal, plot_event
from engine.plans import builtin_plan_path, load_plan
from engine.supervisor.dispatcher import Supervisor
from engine.supervisor.harness import SimHarness
from engine.tutor import ScriptedOperator, Trainer

__all__ = ["run_demo", "SCENARIOS", "DEMO_ANSWERS", "DemoError", "OUTPUTS"]

log = logging.getLogger(__name__)


class DemoError(InputError):
    """``--out`` cannot hold the demo's files (DM1xx).

    DM101 not a folder, or it cannot be created or written; DM102 it holds files
    of the names the demo replaces (``OUTPUTS``) that a demo did not write, or a
    symbolic link under one of them.
    """


#: What the demo writes in ``--out`` (and removes there first, from an earlier demo).
OUTPUTS = ("report.json", "operator-answers.yaml", "journal.db", "journal.db-wal", "journal.db-shm",
           "examples.db", "examples.db-wal", "examples.db-shm", "plots", "learned", "campaign")

OPERATIONS = ("approach-grasp", "transfer", "approach-ungrasp")

#: The supervised runs: (title, provocations [(kind, node, params)], faults [(kind, node)]).
SCENARIOS: list[tuple[str, list[tuple[str, str, dict]], list[tuple[str, str | None]]]] = [
    ("nominal run", [], []),
    ("unexpected object stopped in the approach to the jig",
     [("object-still", "approach-ungrasp", {"size": "large", "hardness": "hard", "weight": "high", "at": 0.5})], []),
    ("part slips out of the fingers during the transfer", [("slippage", "transfer", {})], []),
    ("moving object hits the gripper during the transfer",
     [("object-moving", "transfer", {"size": "large", "hardness": "soft", "weight": "low", "body": "tool",
                                     "side": "right", "speed": 0.3, "at": 0.5})], []),
    ("the wrong gripper is on the wrist", [("wrong-tool", "pick", {})], []),
    ("object in the way of the approach to grasp",
     [("object-still", "approach-grasp", {"size": "large", "hardness": "soft", "weight": "high", "at": 0.5})], []),
    # nobody refills the feeder during the bounded wait: the operator is asked to
    ("feeder 1 runs out of parts", [("feeder-empty", "approach-grasp", {})], []),
]

#: Where the demo's system fault is injected: where that device is used next.
FAULT_NODES = {"gripper-not-closing": "grasp", "sensor-stuck": "feed-next-part"}

#: The demo's operator: clears the cell when asked; classifies what the rules cannot.
DEMO_ANSWERS = """\
# The scripted operator of `cellsup demo` (the same format as `cellsup run --operator FILE`).
answers:
  # A failure in the approach to grasp the rules cannot classify with enough support:
  # the operator says it was an obstruction caused by an object left in the way.
  - when: {kind: classify, operation: approach-grasp}
    classification: [obstruction]
    explanation: unexpected-stopped-object
    recovery: retract-ask-operator
  - when: {kind: classify, operation: approach-ungrasp}
    classification: [obstruction]
    explanation: unexpected-stopped-object
    recovery: retract-ask-operator
  - when: {kind: classify, operation: transfer}
    classification: [collision-in-tool]
    explanation: unexpected-moving-object
    recovery: retract-wait-retry
  # Asked to clear the cell (retract-ask-operator) or to refill a feeder: done, every time.
  - {when: {kind: clear}, confirm: true}
  - {when: {kind: clear}, confirm: true}
  - {when: {kind: clear}, confirm: true}
  - {when: {kind: clear}, confirm: true}
  - {when: {kind: clear}, confirm: true}
  - {when: {kind: clear}, confirm: true}
  - {when: {kind: clear}, confirm: true}
  # A replan/reschedule request from the top of the plan is acknowledged.
  - {when: {kind: escalation}, confirm: true}
  - {when: {kind: escalation}, confirm: true}
"""


class _Progress:
    def __init__(self, fn: Callable[[str], None] | None):
        self.fn = fn
        self.t0 = time.perf_counter()

    def __call__(self, text: str) -> None:
        if self.fn is not None:
            self.fn(f"[{time.perf_counter() - self.t0:6.1f}s] {text}")


def _fixed_skil(settings: dict) -> Callable:
    """A learner for the trainer: SKIL with these settings fixed."""
    from learning.skil import Skil

    fixed = dict(settings)
    return lambda spec: Skil(spec, **fixed)


def run_demo(seed: int = 0, out: str | Path = "cellsup-demo", *, fault: str = "ft-dropout",
             episodes: int = 60, nominal_runs: int = 12, progress: Callable[[str], None] | None = None,
             bar: Callable[[int, str], Any] | None = None,
             band_k: float = 6.0, min_support: float = 5.0, train_only: bool = False,
             campaign_runs: int = 20, cell: Callable[[int], Any] | None = None,
             skil_settings: dict | None = None) -> dict:
    """Run the whole demonstration; returns the report (also written to ``out/report.json``).

    ``train_only``: stop after learning (steps 1-3): ``out/learned/`` then holds the rules
    learned from the simulated training alone (how ``kb/learned/`` is made, see
    ``examples/scripts/regenerate-learned.sh``).

    ``campaign_runs``: after the scenarios, a short campaign (:func:`engine.campaign.run_campaign`,
    the default mix, seed ``90000 + seed``) of this many runs with the rules just learned,
    scored against the simulation's ground truth (``out/campaign/``; 0: none).

    ``min_support``: a learned classification whose rules rest on fewer training examples
    goes to the (scripted) operator, whose answer becomes an example and is re-learned.

    ``skil_settings``: fixed SKIL settings for the learning (``stop``, ``transform_features``,
    ``partition``, as :class:`learning.skil.Skil` takes them); default: SKIL's own, chosen by
    cross-validation on the training examples. ``kb/learned/`` is made with the paper's fixed ones.

    ``cell``: ``cell(seed)`` gives the simulated cell to run on, a
    :class:`~engine.supervisor.harness.SimHarness` (e.g. one served over OPC UA); default:
    a new in-process one.
    """
    say = _Progress(progress)
    t_start = time.perf_counter()
    out = _prepare_out(Path(out))

    # The demo trains from scratch: the KB's own learned rules (if any) are left out.
    kb = replace(load_kb(), learned_files=[])
    engine = Engine(kb)
    plan = load_plan(builtin_plan_path(), kb=kb)
    ScriptedOperator.parse(DEMO_ANSWERS, path=str(out / "operator-answers.yaml"), kb=kb)  # checked before any run
    report: dict[str, Any] = {"seed": seed, "plan": plan.name, "episodes_per_operation": episodes,
                              "nominal_runs": nominal_runs, "band_k": band_k}
    timings: dict[str, float] = {}
    with (cell or _local_cell)(seed) as harness, ExampleStore(out / "examples.db") as store:
        learner = _fixed_skil(skil_settings) if skil_settings else None
        trainer = Trainer(kb, engine, store, out / "learned", relearn_after=1, k=band_k, learner=learner)
        steps = _Steps(kb, engine, plan, harness, trainer, out, say, bar, seed)
        with _timed(timings, "nominal_training_s"):
            traces, bands = steps.nominal_training(nominal_runs, report)
        with _timed(timings, "provoked_training_s"):
            report["training_examples"] = steps.provoked_training(episodes)
        with _timed(timings, "learning_s"):
            report["learned"] = steps.learn()
        if train_only:
            report["learned_files"] = sorted(str(p.relative_to(out)) for p in (out / "learned").glob("*.clp"))
            timings["total_s"] = time.perf_counter() - t_start
            report["timings"] = {k: round(v, 2) for k, v in timings.items()}
            replace_file(out / "report.json", json.dumps(report, indent=2, default=str))
            say(f"training done in {timings['total_s']:.1f} s: {out / 'learned'}")
            return report
        with _timed(timings, "supervised_runs_s"):
            runs = steps.supervised_runs(bands, fault, min_support)
        report["runs"] = runs
        report["failures"] = [dict(f, run=r["run"], scenario=r["title"]) for r in runs for f in r["failures"]]
        report["relearned"] = [x for r in runs for x in r.get("relearned", [])]
        with _timed(timings, "plots_s"):
            report["plots"] = steps.plots(bands, traces, report["failures"])
    if campaign_runs:
        with _timed(timings, "campaign_s"):
            report["campaign"] = steps.campaign(campaign_runs, band_k, nominal_runs, cell)
    report["learned_files"] = sorted(str(p.relative_to(out)) for p in (out / "learned").glob("*.clp"))
    report["journal"] = "journal.db"
    timings["total_s"] = time.perf_counter() - t_start
    report["timings"] = {k: round(v, 2) for k, v in timings.items()}
    report["summary"] = _summary(report)
    # replaced, never written through a link planted under the name while the demo ran
    replace_file(out / "report.json", json.dumps(report, indent=2, sort_keys=False, default=str))
    say(f"done in {timings['total_s']:.1f} s: {out / 'report.json'}")
    return report


@contextlib.contextmanager
def _timed(timings: dict[str, float], key: str):
    """Time the block into ``timings[key]`` (seconds)."""
    t = time.perf_counter()
    yield
    timings[key] = time.perf_counter() - t


class _Steps:
    """The demo's steps on one KB, engine, plan, harness and trainer (see the module's docstring)."""

    def __init__(self, kb: Any, engine: Any, plan: Any, harness: Any, trainer: Any, out: Path, say: "_Progress",
                 bar: Callable[[int, str], Any] | None, seed: int) -> None:
        self.kb, self.engine, self.plan, self.harness, self.trainer = kb, engine, plan, harness, trainer
        self.out, self.say, self.bar, self.seed = out, say, bar, seed

    def nominal_training(self, nominal_runs: int, report: dict) -> tuple[dict, dict]:
        """1. Unmonitored runs of the plan; each motion's traces give its nominal band."""
        kb, engine, plan, harness = self.kb, self.engine, self.plan, self.harness
        self.say(f"nominal training: {nominal_runs} runs of plan {plan.name}")

        def bare():
            return Supervisor(kb, engine, port=harness.new_port(plan), before_node=harness.before_node)

        harness.arm()
        with _bar(self.bar, nominal_runs, "nominal runs") as b:
            traces = harness.nominal_traces(plan, bare, nominal_runs, progress=b.update if b else None)
        bands = self.trainer.fit_bands(traces)
        report["bands"] = {op: {"runs": b.n_runs, "samples": int(b.mean.shape[0])} for op, b in bands.items()}
        self.say("nominal bands: " + ", ".join(f"{op} ({b.n_runs} traces)" for op, b in bands.items()))
        return traces, bands

    def provoked_training(self, episodes: int) -> dict[str, dict[str, int]]:
        """2. Labelled episodes with provoked errors per trained operation, into the example store."""
        counts: dict[str, dict[str, int]] = {}
        for op in OPERATIONS:
            self.say(f"provoked-error training: {episodes} episodes of {op}")
            with _bar(self.bar, episodes, f"episodes of {op}") as b:
                eps = self.harness.episodes(op, episodes, progress=b.update if b else None)
            for ep in eps:
                self.trainer.add_example(op, ep.label, ep.labels, ep.window, ep.trace, source="provoked",
                                         seed=self.seed, meta={"provocation": ep.provocation})
                counts.setdefault(op, {}).setdefault(ep.label, 0)
                counts[op][ep.label] += 1
        return counts

    def learn(self) -> list[dict]:
        """3. SKIL per operation, exported as ``.clp`` and hot-loaded."""
        learned = []
        for op in OPERATIONS:
            r = self.trainer.learn(op)
            learned.append({k: v for k, v in r.items()})
            self.say(f"learned {op}: {r['rules']} rules from {r['n_examples']} examples -> {Path(r['path']).name}"
                     + ("" if r["loaded"] else " (REFUSED, old rules kept)"))
        return learned

    def supervised_runs(self, bands: dict, fault: str, min_support: float) -> list[dict]:
        """4. The scenarios (and one system fault) under the supervisor, journalled."""
        kb, plan, harness, out, say = self.kb, self.plan, self.harness, self.out, self.say
        runs = []
        scenarios = list(SCENARIOS)
        if fault:
            node = FAULT_NODES.get(fault, "approach-ungrasp")
            scenarios.append((f"system fault: {fault} at {node}", [], [(fault, node)]))

        def account(kind: str, text: str, data: dict) -> None:
            if kind not in ("dispatch", "done", "concurrent", "run"):
                say("    " + text.strip())

        with Journal(out / "journal.db") as journal:
            for title, provs, faults in scenarios:
                say(f"supervised run: {title}")
                harness.arm(provs, faults)
                harness.reset(plan)
                operator = ScriptedOperator.parse(DEMO_ANSWERS, path=str(out / "operator-answers.yaml"), kb=kb)
                sup = Supervisor(kb, self.engine, journal=journal, port=harness.new_port(plan),
                                 before_node=harness.before_node, bands=bands, operator=operator,
                                 trainer=self.trainer, seed=self.seed, observer=account, min_support=min_support)
                rep = harness.supervise(sup, plan)
                say(f"  -> {rep.status} ({len(rep.failures)} failure(s), {rep.duration_s:.2f} s)")
                runs.append({"title": title, "provoked": [{"kind": k, "node": n, **p} for k, n, p in provs],
                             "faults": [{"kind": k, "node": n} for k, n in faults], **rep.to_dict()})
        return runs

    def plots(self, bands: dict, traces: dict, failures: list[dict]) -> list[str]:
        """5. The nominal bands, the first failures' traces against their bands, the learned taxonomies."""
        out = self.out
        plots = [str(_plot_bands(bands, traces, out / "plots" / "nominal-bands.png"))]
        shown = [f for f in failures if f.get("kind") == "deviation" and f["outcome"] != "not-confirmed"]
        for f in shown[:6]:
            try:
                plots.append(str(plot_event(out / "journal.db", f["event"],
                                            out / "plots" / f"failure-event-{f['event']}.png")))
            except Exception as exc:  # a plot is a bonus, never the reason the demo fails
                log.warning("plot of event %s failed: %s", f["event"], exc)
        for op, model in self.trainer.models.items():
            plots.append(str(_plot_taxonomy(op, model, out / "plots" / f"learned-taxonomy-{op}.png",
                                            names=self.trainer.extractor(op).feature_names())))
        return [str(Path(p).relative_to(out)) for p in plots]

    def campaign(self, campaign_runs: int, band_k: float, nominal_runs: int, cell: Any = None) -> dict:
        """6. A short campaign with the rules just learned, scored against the ground truth."""
        self.say(f"campaign: {campaign_runs} runs with the default mix, scored against the ground truth")
        with (cell(90000 + self.seed) if cell is not None else contextlib.nullcontext()) as harness:
            camp = run_campaign(self.plan.path or builtin_plan_path(), runs=campaign_runs, seed=90000 + self.seed,
                                band_k=(band_k,), out=self.out / "campaign", nominal_runs=nominal_runs,
                                kb=self.kb, engine=self.engine, progress=lambda text: self.say("  " + text),
                                every=max(5, campaign_runs // 4), harness=harness)
        return {"runs": campaign_runs, "seed": 90000 + self.seed, "headline": camp["headline"],
                "report": "campaign/report.json", "summary": "campaign/summary.md"}


def _local_cell(seed: int) -> SimHarness:
    return SimHarness(seed=seed)


def _is_demo_output(out: Path) -> bool:
    """Whether ``out`` was written by a demo (its answers file, or its report, is there)."""
    answers = out / "operator-answers.yaml"
    try:
        if answers.is_file() and answers.read_text(encoding="utf-8").startswith(DEMO_ANSWERS.splitlines()[0]):
            return True
        report = json.loads((out / "report.json").read_text(encoding="utf-8"))
        return isinstance(report, dict) and {"seed", "plan", "episodes_per_operation"} <= set(report)
    except (OSError, UnicodeDecodeError, ValueError):
        return False


def _bar(factory: Callable[[int, str], Any] | None, total: int, what: str) -> Any:
    """A progress bar of ``factory`` (``engine.cli.progress.Progress``) for ``total`` steps, or
    a context that yields None when there is none."""
    return factory(total, what) if factory is not None else contextlib.nullcontext(None)


def _prepare_out(out: Path) -> Path:
    """Make ``out`` ready: created, checked writable, an earlier demo's files removed.

    Refuses (``DemoError``) a path that is a file, a folder that cannot be written, and a
    folder holding a ``learned/``, ``plots/``, ``report.json`` ... the demo did not write
    (``--out kb`` would otherwise delete ``kb/learned``), or a symbolic link under one of
    those names (the demo would write through it). Other files there are left alone.
    """
    if out.exists() and not out.is_dir():
        raise DemoError(f"--out {out}: is a file, not a folder", path=str(out), code="DM101")
    linked = sorted(n for n in OUTPUTS if (out / n).is_symlink()) if out.is_dir() else []
    if linked:
        # the demo writes these names: a link there (a prepared folder) would have a
        # file it leads to overwritten, or a folder elsewhere emptied
        what = "is a symbolic link" if len(linked) == 1 else "are symbolic links"
        raise DemoError(f"--out {out}: {', '.join(linked)} {what}, and the demo writes there; give an empty "
                        f"or new folder", path=str(out / linked[0]), code="DM102")
    if out.is_dir() and not _is_demo_output(out):
        clash = sorted(n for n in OUTPUTS if (out / n).exists())
        if clash:
            raise DemoError(f"--out {out}: holds {', '.join(clash)} that no demo wrote, and the demo replaces "
                            f"them; give an empty or new folder", path=str(out), code="DM102")
    try:
        out.mkdir(parents=True, exist_ok=True)
        # The answers file first: it marks the folder as a demo's, even if this run stops early.
        replace_file(out / "operator-answers.yaml", DEMO_ANSWERS)
        for stale in OUTPUTS[2:8] + ("report.json",):
            (out / stale).unlink(missing_ok=True)   # an old report must not pass for this run's
        for folder in ("plots", "learned", "campaign"):
            if (out / folder).is_dir():
                shutil.rmtree(out / folder)
        (out / "plots").mkdir()
    except OSError as exc:
        raise DemoError(f"--out {out}: cannot write there: {exc.strerror or exc}",
                        path=str(exc.filename or out), code="DM101") from None
    return out


def _summary(report: dict) -> dict:
    fails = report.get("failures", [])
    return {"runs": len(report.get("runs", [])),
            "failures": len(fails),
            "recovered": sum(f["outcome"] == "recovered" for f in fails),
            "escalated": sum(f["outcome"] == "escalated" for f in fails),
            "not_confirmed": sum(f["outcome"] == "not-confirmed" for f in fails),
            "run_status": {r["title"]: r["status"] for r in report.get("runs", [])}}


def _plot_bands(bands: dict, traces: dict, png: Path) -> Path:
    import matplotlib  # deliberate: matplotlib (heavy) loads only when a picture is drawn

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    ops = list(bands)
    fig, axes = plt.subplots(len(ops), 3, figsize=(11, 2.3 * len(ops) + 0.6), squeeze=False)
    ks = sorted({f"{b.k:g}" for b in bands.values()})
    for r, op in enumerate(ops):
        b = bands[op]
        for c, ch in enumerate((0, 1, 2)):
            ax = axes[r][c]
            t = np.arange(len(b.mean))
            ax.fill_between(t, b.low[:, ch], b.high[:, ch], color="tab:green", alpha=0.25,
                            label=f"band: mean ± {b.k:g}·std")
            ax.plot(t, b.mean[:, ch], color="tab:green", lw=1, label="mean")
            for i, tr in enumerate(traces.get(op, [])[:3]):
                ax.plot(np.arange(len(tr)), np.asarray(tr)[:, ch], color="tab:blue", lw=0.6, alpha=0.7,
                        label="nominal runs (3 shown)" if i == 0 else None)
            ax.set_title(f"{op}: {('Fx', 'Fy', 'Fz')[ch]} (N), {b.n_runs} runs", fontsize=8)
            ax.tick_params(labelsize=7)
            ax.xaxis.set_major_locator(MaxNLocator(integer=True))
            if r == len(ops) - 1:
                ax.set_xlabel("sample (one per motion increment)", fontsize=8)
    axes[0][0].legend(fontsize=6)
    fig.suptitle(f"nominal force profiles and their bands (mean ± k·std, k = {', '.join(ks)})", fontsize=10)
    fig.tight_layout()
    save_figure(fig, png, dpi=80)
    plt.close(fig)
    return png


def _plot_taxonomy(op: str, model: Any, png: Path, names=None) -> Path:
    kind = "SKIL concept hierarchy" if hasattr(model, "hierarchy_text") else "CONDIS tree"
    draw_learned_tree(model, png, title=f"learned {kind}: {op} ({model.tree_.n} examples)", feature_names=names)
    return png
