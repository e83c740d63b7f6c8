"""Campaigns: many supervised runs on the simulated cell, scored against the ground truth.

:func:`run_campaign` runs a plan ``runs`` times under the supervisor. Each run
draws, from its own seed, what to provoke and which system faults to inject at
which nodes (a :class:`Mix`), runs the plan through the simulation harness,
and leaves in one journal what the supervisor did (its events) and what really
happened (the harness's ``truth`` table). :func:`score_journal` then computes
every figure from those two tables alone, never from the supervisor's own run
reports:

- **detection**: recall (real failures whose failure event the supervisor
  confirmed), missed failures, false stops (deviations raised where nothing
  really failed, confirmed or not) per 100 nominal motions, detection delay
  in samples (breach sample minus the first contact of the real failure);
- **classification**: failure type and affected body against the labels, a
  confusion matrix per operation, system faults named as system faults;
- **cause**: top-1/top-3 of the explanation's root causes against the
  provoked cause (:data:`engine.supervisor.harness.TRUE_CAUSE`), and moving
  versus still objects;
- **recovery**: recovered (with a strategy that suits the real cause, or
  not), escalated rightly (a system fault, or no strategy that suits the
  cause is listed anywhere from the failed node up), escalated wrongly, left
  unresolved; retries used; simulated time lost per failure.

With several ``band_k`` values the whole campaign is run once per value, on
the same draws, giving one point of the monitor's operating curve (recall
against false stops) per value. Same arguments, same report.

>>> mix = Mix.parse("nominal: 0.5\\nprovoke:\\n  - {kind: slippage, nodes: [transfer]}\\n", path="m.yaml")
>>> mix.nominal, mix.provoke[0].kind
(0.5, 'slippage')
"""
from __future__ import annotations

import json
import logging
import math
import sqlite3
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np
import yaml

from kb.errors import Diagnostic, InputError

__all__ = ["run_campaign", "score_journal", "Mix", "MixItem", "CampaignError", "default_mix",
           "SUITABLE", "ACCEPTED_CAUSES"]

log = logging.getLogger(__name__)


class CampaignError(InputError):
    """A campaign's arguments or mix file are wrong (CP1xx).

    CP100 the mix file cannot be read or is not YAML; CP101 structure (not a mapping, nothing
    to draw); CP102 unknown key; CP103 wrong type or out of range; CP110 unknown kind;
    CP111 a node the plan does not have; CP112 a kind that cannot be provoked at that node;
    CP120 a bad command-line value (runs, band-k); CP121 ``--out`` cannot be written.
    """


#: Strategies that suit each real cause (what a person would do); a recovery by another
#: strategy still counts as recovered, "with an unsuitable strategy".
SUITABLE = {
    "unexpected-moving-object": ("retract-wait-retry",),
    "unexpected-stopped-object": ("retract-ask-operator",),
    "gripper-weak-grip": ("regrasp-after-calibration", "repick-from-feeder"),
    "misplaced-part": ("retract-ask-operator", "regrasp-after-calibration", "repick-from-feeder"),
    "part-missing": ("wait-for-feeder", "ask-operator"),
    "feeder-empty": ("ask-operator", "wait-for-feeder"),
    "wrong-tool-attached": ("exchange-tool",),
}
#: Strategies that suit any failure that left the part moved in the gripper or lost.
PART_STRATEGIES = ("regrasp-after-calibration", "repick-from-feeder")
#: Taxonomy nodes taken as the right root cause for each real cause (besides the cause itself).
ACCEPTED_CAUSES = {
    "gripper-weak-grip": ("gripper-weak-grip", "part-slippage"),
    "part-missing": ("part-missing", "feeder-empty"),
}
OBJECT_CAUSES = ("unexpected-moving-object", "unexpected-stopped-object")


# ---------------------------------------------------------------- the mix

@dataclass
class MixItem:
    kind: str
    nodes: list[str]
    weight: float = 1.0
    fault: bool = False
    line: int | None = None


@dataclass
class Mix:
    """What a campaign run may provoke and inject, and how often.

    ``nominal``: share of runs with nothing provoked; every other run draws ``per_run``
    items (provocations and faults together, by ``weight``), each at one of its nodes.
    """

    nominal: float = 0.2
    per_run: int = 1
    provoke: list[MixItem] = field(default_factory=list)
    faults: list[MixItem] = field(default_factory=list)
    path: str = "<default mix>"

    @property
    def items(self) -> list[MixItem]:
        return self.provoke + self.faults

    def to_dict(self) -> dict:
        return {"nominal": self.nominal, "per_run": self.per_run,
                "provoke": [{"kind": i.kind, "nodes": i.nodes, "weight": i.weight} for i in self.provoke],
                "faults": [{"kind": i.kind, "nodes": i.nodes, "weight": i.weight} for i in self.faults]}

    def draw(self, rng: np.random.Generator) -> tuple[list[tuple[str, str]], list[tuple[str, str]]]:
        """``(provocations, faults)`` for one run, each ``[(kind, node)]``."""
        if rng.random() < self.nominal or not self.items:
            return [], []
        items = self.items
        w = np.array([i.weight for i in items], dtype=float)
        provs, faults, used = [], [], set()
        for _ in range(self.per_run):
            item = items[int(rng.choice(len(items), p=w / w.sum()))]
            free = [n for n in item.nodes if n not in used] or item.nodes
            node = free[int(rng.integers(len(free)))]
            used.add(node)
            (faults if item.fault else provs).append((item.kind, node))
        return provs, faults

    @classmethod
    def load(cls, path: str | Path, plan: Any) -> "Mix":
        p = Path(path)
        try:
            text = p.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise CampaignError(f"cannot read the mix file: {getattr(exc, 'strerror', None) or exc}",
                                path=str(p), code="CP100") from None
        return cls.parse(text, path=str(p), plan=plan)

    @classmethod
    def parse(cls, text: str, *, path: str = "<mix>", plan: Any = None) -> "Mix":
        """Read a mix file (see ``docs/usage-supervisor.md``); ``plan`` checks its nodes.

        Raises :class:`CampaignError` with every problem found, each ``path:line: [CPxxx]``.
        """
        from engine.supervisor.harness import (OBJECT_PROVOCATIONS, SUPERVISED_PROVOCATIONS, SimHarness)
        from engine.supervisor.cellport import MOTIONS

        diags: list[Diagnostic] = []

        def err(node: Any, code: str, msg: str) -> None:
            diags.append(Diagnostic(path, node.start_mark.line + 1 if node is not None else None, code, msg))

        try:
            root = yaml.compose(text)
        except yaml.YAMLError as exc:
            mark = getattr(exc, "problem_mark", None)
            raise CampaignError(f"not YAML: {getattr(exc, 'problem', None) or exc}", path=path,
                                line=mark.line + 1 if mark else None, code="CP100") from None
        mix = cls(provoke=[], faults=[], path=path)
        if root is None or not isinstance(root, yaml.MappingNode):
            raise CampaignError("a mix file is a mapping with nominal:, per_run:, provoke: and faults:",
                                path=path, line=root.start_mark.line + 1 if root is not None else None,
                                code="CP101")
        ids = [n.id for n in plan.walk()] if plan is not None else None
        fault_kinds = SimHarness.fault_kinds()
        seen = set()
        for k, v in root.value:
            key = k.value if isinstance(k, yaml.ScalarNode) else None
            if key in seen:
                err(k, "CP102", f"key {key!r} given twice")
                continue
            seen.add(key)
            if key == "nominal":
                x = _number(v)
                if x is None or not 0.0 <= x <= 1.0:
                    err(v, "CP103", "nominal: a share of runs between 0 and 1")
                else:
                    mix.nominal = x
            elif key == "per_run":
                x = _number(v)
                if x is None or x != int(x) or not 1 <= x <= 4:
                    err(v, "CP103", "per_run: a whole number of draws per run, 1 to 4")
                else:
                    mix.per_run = int(x)
            elif key in ("provoke", "faults"):
                if not isinstance(v, yaml.SequenceNode):
                    err(v, "CP103", f"{key}: a list of {{kind:, nodes:, weight:}}")
                    continue
                for entry in v.value:
                    item = _item(entry, key == "faults", err, ids, plan,
                                 fault_kinds if key == "faults" else SUPERVISED_PROVOCATIONS,
                                 OBJECT_PROVOCATIONS, MOTIONS)
                    if item is not None:
                        (mix.faults if item.fault else mix.provoke).append(item)
            else:
                err(k, "CP102", f"unknown key {key!r} (known: nominal, per_run, provoke, faults)")
        if not diags and not mix.items and mix.nominal < 1.0:
            diags.append(Diagnostic(path, 1, "CP101", "nothing to provoke or inject: give provoke: or faults:, "
                                    "or nominal: 1"))
        if diags:
            raise CampaignError(diagnostics=diags)
        return mix


def _number(v: Any) -> float | None:
    if not isinstance(v, yaml.ScalarNode) or v.tag.endswith(":str") and v.style:
        return None
    try:
        x = float(v.value)
    except ValueError:
        return None
    return x if math.isfinite(x) else None


def _item(entry: Any, fault: bool, err: Callable, ids: list[str] | None, plan: Any, kinds, objects,
          motions) -> MixItem | None:
    if not isinstance(entry, yaml.MappingNode):
        err(entry, "CP103", "an entry is a mapping {kind: KIND, nodes: [NODE, ...], weight: W}")
        return None
    got: dict[str, Any] = {}
    for k, v in entry.value:
        key = k.value if isinstance(k, yaml.ScalarNode) else None
        if key not in ("kind", "nodes", "weight"):
            err(k, "CP102", f"unknown key {key!r} in an entry (known: kind, nodes, weight)")
            return None
        got[key] = v
    kind_n = got.get("kind")
    if kind_n is None or not isinstance(kind_n, yaml.ScalarNode):
        err(entry, "CP103", "an entry needs kind:")
        return None
    kind = kind_n.value
    if kind not in kinds:
        err(kind_n, "CP110", f"unknown {'fault' if fault else 'provocation'} kind {kind!r} "
                             f"(known: {', '.join(kinds)})")
        return None
    weight = 1.0
    if "weight" in got:
        w = _number(got["weight"])
        if w is None or w <= 0:
            err(got["weight"], "CP103", "weight: a positive number")
            return None
        weight = w
    nodes_n = got.get("nodes")
    if nodes_n is None or not isinstance(nodes_n, yaml.SequenceNode) or not nodes_n.value \
            or not all(isinstance(n, yaml.ScalarNode) for n in nodes_n.value):
        err(nodes_n if nodes_n is not None else entry, "CP103", f"{kind}: nodes: a non-empty list of plan nodes")
        return None
    nodes = []
    for n in nodes_n.value:
        if ids is not None and n.value not in ids:
            err(n, "CP111", f"{kind}: the plan has no node {n.value!r} (nodes: {', '.join(ids)})")
            return None
        if ids is not None and not fault and kind in objects:
            target = next(x for x in plan.walk() if x.id == n.value)
            how = motions.get(target.operator)
            if target.children or how is None or how[0] != "move":
                err(n, "CP112", f"{kind}: {n.value} ({target.operator}) is not a motion; an object is put "
                                f"in the path of one")
                return None
        nodes.append(n.value)
    return MixItem(kind, nodes, weight, fault, entry.start_mark.line + 1)


def default_mix(plan: Any) -> Mix:
    """Every supervised provocation kind and every fault kind, plus nominal runs (a share of 0.2).

    Objects go in the paths of the trained motions (approach-grasp, transfer,
    approach-ungrasp), each exception where it can happen, each fault where its
    device is used (a gripper at a grasp, a feeder sensor at a feed, the others at
    a motion).
    """
    from engine.supervisor.harness import SUPERVISED_PROVOCATIONS, SimHarness

    by_op: dict[str, list[str]] = {}
    for n in plan.walk():
        by_op.setdefault(n.operator, []).append(n.id)
    trained = [i for op in ("approach-grasp", "transfer", "approach-ungrasp") for i in by_op.get(op, [])]
    where = {"object": trained, "object-still": trained, "object-moving": trained,
             "slippage": by_op.get("transfer", []) + by_op.get("approach-ungrasp", []),
             "missing-part": by_op.get("approach-grasp", []), "feeder-empty": by_op.get("approach-grasp", []),
             "misplaced-part": by_op.get("approach-grasp", []), "wrong-tool": by_op.get("pick", [])}
    weight = {"object-still": 3.0, "object-moving": 3.0}
    provoke = [MixItem(k, where[k], weight.get(k, 1.0)) for k in SUPERVISED_PROVOCATIONS
               if k != "object" and where.get(k)]
    fault_where = {"gripper-not-closing": by_op.get("grasp", []), "sensor-stuck": by_op.get("feed-part", [])}
    faults = [MixItem(k, fault_where.get(k) or trained, 0.5, True) for k in SimHarness.fault_kinds()
              if fault_where.get(k) or trained]
    return Mix(nominal=0.2, per_run=1, provoke=provoke, faults=faults)


# ---------------------------------------------------------------- the operator's hands

class _CellHand:
    """The campaign's operator: does what the cell needs done by hand (clears it, refills a
    feeder, acknowledges a replan) and classifies nothing, so every classification and
    cause scored is the supervisor's own."""

    def ask(self, question: Any) -> Any:
        from engine.tutor import OperatorAnswer

        if question.kind in ("clear", "escalation"):
            return OperatorAnswer(confirmed=True, source="campaign")
        return OperatorAnswer(declined=True, source="campaign")


# ---------------------------------------------------------------- running

def _progress_printer(stream=None) -> Callable[[str, bool], None]:
    stream = stream or sys.stderr
    tty = hasattr(stream, "isatty") and stream.isatty()

    def say(text: str, final: bool = False) -> None:
        if tty:
            stream.write("\r" + text.ljust(78) + ("\n" if final else ""))
        else:
            stream.write(text + "\n")
        stream.flush()
    return say


def run_campaign(plan: str | Path | None = None, *, runs: int = 100, seed: int = 0, mix: str | Path | Mix | None = None,
                 band_k: tuple[float, ...] | list[float] = (6.0,), out: str | Path = "cellsup-campaign",
                 nominal_runs: int = 8, max_retries: int = 2, progress: Callable[[str], None] | None = None,
                 every: int = 10, kb: Any = None, engine: Any = None) -> dict:
    """Run a campaign and write ``out/report.json``, ``out/summary.md``, PNGs and ``out/journal.db``.

    ``plan``: a plan file (default: the built-in pick-and-place); ``mix``: a mix file or
    :class:`Mix` (default :func:`default_mix`); ``band_k``: one campaign per value, on the
    same draws. ``kb``/``engine``: the knowledge base and a loaded engine to supervise with
    (default: the built-in KB with its learned rules). Returns the report (what ``report.json`` holds, plus ``timing``, which
    the file leaves out so that the same arguments give the same file).

    Raises :class:`CampaignError` (CP1xx) and the plan's ``PlanError`` for bad input,
    before the cell starts.
    """
    from engine.clips_engine import Engine
    from engine.journal import Journal
    from engine.plans import load_plan
    from engine.supervisor.cellport import check_positions
    from engine.supervisor.demo import builtin_plan_path
    from engine.supervisor.dispatch import Supervisor
    from engine.supervisor.harness import SimHarness
    from engine.tutor import Trainer
    from engine.errors import PlanError
    from kb.loader import load_kb

    if int(runs) < 1:
        raise CampaignError("give at least 1 run", path="--runs", code="CP120")
    ks = [float(k) for k in band_k]
    if not ks or any(not math.isfinite(k) or k <= 0 for k in ks):
        raise CampaignError("band half-widths are positive numbers of standard deviations", path="--band-k",
                            code="CP120")
    if nominal_runs < 2:
        raise CampaignError("at least 2 nominal runs (a band needs them)", path="--nominal-runs",
                            code="CP120")
    kb = kb if kb is not None else load_kb()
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
    out = Path(out)
    _prepare_out(out)
    say = progress or (lambda text: None)

    engine = engine if engine is not None else Engine(kb)
    t0 = time.perf_counter()
    index: list[dict] = []
    with SimHarness(seed=seed) as harness, Journal(out / "journal.db") as journal:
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
    (out / "report.json").write_text(json.dumps(report, indent=2, sort_keys=True), encoding="utf-8")
    (out / "summary.md").write_text(render_summary(report), encoding="utf-8")
    report["plots"] = _plots(report, out)
    # runs/s of the supervised runs (their truth recorded), nominal training and scoring not counted
    report["timing"] = {"wall_s": round(time.perf_counter() - t0, 2),
                        "runs_per_s": round(total / supervised, 2) if supervised > 0 else None}
    return report


#: Files a campaign writes in ``out`` (an earlier campaign's are replaced).
OUTPUTS = ("report.json", "summary.md", "journal.db", "journal.db-wal", "journal.db-shm")


def _prepare_out(out: Path) -> None:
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


# ---------------------------------------------------------------- scoring (from the journal only)

def _rows(db: sqlite3.Connection, q: str, args=()) -> list[tuple]:
    return db.execute(q, args).fetchall()


def _load(db: sqlite3.Connection) -> tuple[dict, dict, dict]:
    """Per run: the truth rows; per (run, event id): the failure's journal record; run -> band k."""
    from engine.journal import read_truth

    truth: dict[int, list[dict]] = {}
    for t in read_truth(db):
        truth.setdefault(t["run"], []).append(t)
    failures: dict[int, dict] = {}
    for ev, run, node, episode, data in _rows(db, "SELECT id, run, node, episode, data FROM events "
                                                  "WHERE kind='failure' ORDER BY id"):
        d = json.loads(data)
        failures[ev] = {"event": ev, "run": run, "node": node, "episode": episode, "symptom": d.get("symptom"),
                        "detection": d.get("detection") or {}, "diagnosis": {}, "recoveries": [], "outcome": None}
    by_ep = {(f["run"], f["episode"]): f for f in failures.values()}
    for run, episode, kind, data in _rows(db, "SELECT run, episode, kind, data FROM events WHERE kind IN "
                                              "('diagnosis', 'outcome') ORDER BY id"):
        f = by_ep.get((run, episode))
        if f is None:
            continue
        d = json.loads(data)
        if kind == "outcome":
            f["outcome"] = d.get("outcome")
        elif not f["diagnosis"]:
            f["diagnosis"] = d.get("diagnosis") or {}
    for run, episode, strategy, outcome, data in _rows(db, "SELECT run, episode, strategy, outcome, data FROM "
                                                           "recoveries ORDER BY id"):
        f = by_ep.get((run, episode))
        if f is not None:
            f["recoveries"].append({"strategy": strategy, "outcome": outcome, "node": json.loads(data).get("node")})
    # diagnoses table: the attributes and causes (the event's data has no payload)
    for run, episode, failure, family, data in _rows(db, "SELECT run, episode, failure, family, data FROM "
                                                         "diagnoses ORDER BY id"):
        f = by_ep.get((run, episode))
        if f is not None and not f["diagnosis"]:
            f["diagnosis"] = dict(json.loads(data), failure=failure, family=family)
    kmap = {}
    for run, data in _rows(db, "SELECT run, data FROM events WHERE kind='campaign-run'"):
        kmap[run] = json.loads(data).get("band_k")
    return truth, failures, kmap


def _type_of(diag: dict, operation: str | None, kb: Any) -> str | None:
    """The supervisor's failure type in the labels' vocabulary (collision, fr_collision, obstruction)."""
    attrs = diag.get("attributes") or {}
    if attrs.get("failure_type"):
        return str(attrs["failure_type"])
    name = diag.get("failure")
    if not name or kb is None or name not in kb.taxonomy:
        return name
    # the primary diagnosis, then what else holds ("part lost, collision in tool": a collision)
    for candidate in [name] + [a for a in diag.get("also") or [] if a in kb.taxonomy]:
        chain = kb.taxonomy.path(candidate)
        if "obstruction" in chain:
            return "obstruction"
        if "front-collision" in chain:
            return "collision" if operation == "approach-ungrasp" else "fr_collision"
        if "collision" in chain:
            return "collision"
    return name


def _kind_of(t: dict) -> str:
    if t["faults"]:
        return t["faults"][0]["kind"]
    if t["provoked"]:
        p = t["provoked"][0]
        return f"object-{p['motion']}" if p.get("motion") else p["kind"]
    return "unprovoked"


def _pct(a: float, b: float) -> float | None:
    return round(100.0 * a / b, 2) if b else None


def score_journal(journal: str | Path, *, plan: Any = None, kb: Any = None) -> dict:
    """Every campaign figure from a journal's ``truth`` and event tables (see the module doc).

    Returns ``{"results": {band_k: figures}, "headline": figures of the first band k}``;
    a journal without campaign runs is scored as one group (band k ``None``).
    """
    from engine.journal import open_readonly

    db = open_readonly(journal)
    try:
        truth, failures, kmap = _load(db)
    finally:
        db.close()
    groups: dict[Any, list[int]] = {}
    for run in sorted(truth):
        groups.setdefault(kmap.get(run), []).append(run)
    results = {("none" if k is None else f"{k:g}"): _score(runs, truth, failures, plan, kb)
               for k, runs in groups.items()}
    first = next(iter(results.values()), None)
    curve = [{"band_k": k, "recall": r["detection"]["recall_pct"],
              "false_stops_per_100": r["detection"]["false_stops_per_100_motions"]} for k, r in results.items()]
    return {"results": results, "headline": _headline(first) if first else {}, "operating_curve": curve}


def _headline(r: dict) -> dict:
    return {"detection_recall_pct": r["detection"]["recall_pct"],
            "false_stops_per_100_motions": r["detection"]["false_stops_per_100_motions"],
            "failure_type_right_pct": r["classification"]["failure_type_pct"],
            "system_faults_named_pct": r["classification"]["system_fault_named_pct"],
            "cause_top1_pct": r["cause"]["top1_pct"], "cause_top3_pct": r["cause"]["top3_pct"],
            "moving_vs_still_pct": r["cause"]["moving_vs_still_pct"],
            "recovered_or_rightly_escalated_pct": r["recovery"]["recovered_or_rightly_escalated_pct"]}


def _ladder(plan: Any, node_id: str) -> list[str]:
    if plan is None:
        return [node_id]
    n = next((x for x in plan.walk() if x.id == node_id), None)
    return [node_id] + ([a.id for a in n.ancestors()] if n is not None else [])


def _score(runs: list[int], truth: dict, failures: dict, plan: Any, kb: Any) -> dict:
    # A recovery step starts from a failure state (pressed against what stopped the move, the
    # part between closing fingers): its node runs are recorded but not scored on their own.
    rows = [t for r in runs for t in truth[r] if not t["in_recovery"]]
    real = [t for t in rows if t["failure"]]
    linked = {t["event"] for t in real if t["event"] is not None}
    ops = {n.id: n.operator for n in plan.walk()} if plan is not None else {}
    # -- detection
    nominal_motions = [t for t in rows if t["motion"] and not t["failure"] and not t["faults_active"]]
    false_stops = []
    for t in rows:
        if t["failure"] or t["faults_active"]:
            continue
        for ev in t.get("events") or []:
            f = failures.get(ev)
            if f is not None and ev not in linked and f["symptom"] == "deviation":
                false_stops.append(f)
    false_confirmed = sum(bool((f["diagnosis"] or {}).get("confirmed")) for f in false_stops)
    other_alarms = sum(1 for t in rows if not t["failure"] and not t["faults_active"]
                       for ev in t.get("events") or [] if ev not in linked
                       and (failures.get(ev) or {}).get("symptom") != "deviation")
    confirmed, stopped_only, missed, delays = [], [], [], []
    for t in real:
        f = failures.get(t["event"]) if t["event"] is not None else None
        if f is None:
            missed.append(t)
        elif (f["diagnosis"] or {}).get("confirmed", True) is False:
            stopped_only.append(t)
        else:
            confirmed.append((t, f))
            s = (f["detection"] or {}).get("sample")
            if t["link"] == "same-node" and s is not None and t.get("onset") is not None:
                delays.append(int(s) - int(t["onset"]))
    provoked_no_failure = sum(1 for t in rows if t["provoked"] and not t["failure"])
    detection = {
        "real_failures": len(real), "confirmed": len(confirmed), "stopped_not_confirmed": len(stopped_only),
        "missed": len(missed), "recall_pct": _pct(len(confirmed), len(real)),
        "detected_later": sum(1 for t, _ in confirmed if t["link"] == "later"),
        "nominal_motions": len(nominal_motions), "false_stops": len(false_stops),
        "false_stops_confirmed": false_confirmed,
        "false_stops_per_100_motions": round(100.0 * len(false_stops) / len(nominal_motions), 2)
        if nominal_motions else None,
        "other_false_alarms": other_alarms,
        "provoked_without_failure": provoked_no_failure,
        "delay_samples_mean": round(float(np.mean(delays)), 2) if delays else None,
        "delay_samples_max": int(max(delays)) if delays else None,
        "missed_examples": [{"run": t["run"], "node": t["node"], "kind": _kind_of(t), "label": t["label"]}
                            for t in missed[:10]],
    }
    # -- classification
    typed = [(t, f) for t, f in confirmed if t.get("failure_type")]
    type_right = 0
    confusion: dict[str, dict[str, dict[str, int]]] = {}
    for t, f in confirmed:
        op = t["operation"] or ops.get(t["node"])
        got = _type_of(f["diagnosis"] or {}, op, kb) or "none"
        real_c = t.get("failure_type") or t["label"]
        row = confusion.setdefault(op, {}).setdefault(real_c, {})
        row[got] = row.get(got, 0) + 1
        if t.get("failure_type") and got == t["failure_type"]:
            type_right += 1
    body = [(t, f) for t, f in typed if (t["attributes"] or {}).get("affected_body")
            and ((f["diagnosis"] or {}).get("attributes") or {}).get("affected_body")]
    body_right = sum(1 for t, f in body if t["attributes"]["affected_body"] == f["diagnosis"]["attributes"]["affected_body"])
    fault_rows = [(t, f) for t, f in confirmed if t["faults"]]
    fault_named = sum(1 for t, f in fault_rows if (f["diagnosis"] or {}).get("family") == "system-fault")
    all_fault_rows = [t for t in real if t["faults"]]
    not_fault = [(t, f) for t, f in confirmed if not t["faults"]]
    wrongly_fault = sum(1 for t, f in not_fault if (f["diagnosis"] or {}).get("family") == "system-fault")
    classification = {
        "failure_type_n": len(typed), "failure_type_right": type_right,
        "failure_type_pct": _pct(type_right, len(typed)),
        "affected_body_n": len(body), "affected_body_pct": _pct(body_right, len(body)),
        "system_faults": len(all_fault_rows), "system_faults_named": fault_named,
        "system_fault_named_pct": _pct(fault_named, len(all_fault_rows)),
        "named_system_fault_wrongly": wrongly_fault,
        "confusion": confusion,
    }
    # -- cause
    caused = [(t, f) for t, f in confirmed if t.get("cause")]
    top1 = top3 = 0
    mv_n = mv_ok = 0
    cause_rows = []
    for t, f in caused:
        d = f["diagnosis"] or {}
        # a failure diagnosed as a system fault or an external exception is its own root cause
        cands = ([d["failure"]] if d.get("family") in ("system-fault", "external-exception")
                 and d.get("failure") else []) + \
            [c["nodes"][0] for c in d.get("causes") or [] if c.get("nodes")]
        if not cands and d.get("failure"):
            cands = [d["failure"]]      # nothing deeper to explain it by: the failure is its own account
        cands = list(dict.fromkeys(cands))
        ok = set(ACCEPTED_CAUSES.get(t["cause"], (t["cause"],)))
        h1 = bool(cands) and cands[0] in ok
        h3 = bool(ok & set(cands[:3]))
        top1 += h1
        top3 += h3
        if t["cause"] in OBJECT_CAUSES:
            mv_n += 1
            mv_ok += h1
        cause_rows.append((t, h1, h3, cands[0] if cands else None))
    cause = {"n": len(caused), "top1": top1, "top3": top3, "top1_pct": _pct(top1, len(caused)),
             "top3_pct": _pct(top3, len(caused)), "moving_vs_still_n": mv_n,
             "moving_vs_still_pct": _pct(mv_ok, mv_n)}
    # -- recovery
    cats = {"recovered": 0, "recovered_unsuitable": 0, "escalated_rightly": 0, "escalated_wrongly": 0,
            "unresolved": 0}
    retries = []
    for t, f in confirmed:
        used = [r for r in f["recoveries"] if r["strategy"]]
        retries.append(len(used))
        won = next((r["strategy"] for r in reversed(used) if r["outcome"] == "sub-plan done"), None)
        fit = SUITABLE.get(t.get("cause") or "", ())
        if fit and (t["attributes"] or {}).get("part_status") in ("moved", "lost"):
            fit = fit + PART_STRATEGIES     # the collision displaced the part: putting it right suits
        if f["outcome"] == "recovered":
            cats["recovered" if (not fit or won in fit) else "recovered_unsuitable"] += 1
        elif f["outcome"] == "escalated":
            listed = set()
            for nid in _ladder(plan, f["node"]):
                op = kb.operators.get(ops.get(nid)) if kb is not None and ops.get(nid) else None
                listed |= set(getattr(op, "recovery", []) or [])
            right = bool(t["faults"]) or not (set(fit) & listed) if fit else bool(t["faults"])
            cats["escalated_rightly" if right else "escalated_wrongly"] += 1
        else:
            cats["unresolved"] += 1
    n_rec = len(confirmed)
    # simulated time lost: a run's simulated duration beyond that of the clean runs
    def duration(run: int) -> float:
        rs = truth[run]
        return float(rs[-1]["sim_t1"] - rs[0]["sim_t0"]) if rs else 0.0
    clean = [duration(r) for r in runs if not any(t["failure"] or t.get("events") for t in truth[r])]
    base = float(np.median(clean)) if clean else None
    lost = []
    for r in runs:
        n = sum(t["failure"] for t in truth[r])
        if n and base is not None:
            lost.append((duration(r) - base) / n)
    recovery = {"n": n_rec, **cats,
                **{f"{k}_pct": _pct(v, n_rec) for k, v in cats.items()},
                "recovered_or_rightly_escalated_pct": _pct(cats["recovered"] + cats["recovered_unsuitable"]
                                                           + cats["escalated_rightly"], n_rec),
                "retries_mean": round(float(np.mean(retries)), 2) if retries else None,
                "sim_time_lost_per_failure_s": round(float(np.mean(lost)), 3) if lost else None,
                "clean_run_sim_s": round(base, 3) if base is not None else None}
    # -- per kind of truth
    per_kind: dict[str, dict] = {}
    for t in real:
        k = per_kind.setdefault(_kind_of(t), {"real": 0, "confirmed": 0, "missed": 0, "type_n": 0, "type_right": 0,
                                              "cause_n": 0, "cause_top1": 0, "recovered_or_rightly": 0})
        k["real"] += 1
        f = failures.get(t["event"]) if t["event"] is not None else None
        if f is None:
            k["missed"] += 1
    for t, f in confirmed:
        k = per_kind[_kind_of(t)]
        k["confirmed"] += 1
        if t.get("failure_type"):
            k["type_n"] += 1
            k["type_right"] += _type_of(f["diagnosis"] or {}, t["operation"], kb) == t["failure_type"]
    for t, h1, _, _ in cause_rows:
        k = per_kind[_kind_of(t)]
        k["cause_n"] += 1
        k["cause_top1"] += h1
    return {"runs": len(runs), "node_runs": len(rows), "detection": detection, "classification": classification,
            "cause": cause, "recovery": recovery, "per_kind": dict(sorted(per_kind.items()))}


# ---------------------------------------------------------------- summary and plots

def _f(v: Any) -> str:
    return "-" if v is None else (f"{v:g}" if isinstance(v, (int, float)) else str(v))


def render_summary(report: dict) -> str:
    """``summary.md``: the campaign's tables."""
    lines = [f"# Campaign: {report['plan']}, {report['runs']} runs, seed {report['seed']}", ""]
    lines += ["Figures from the journal's ground truth (what the simulation labelled) against the "
              "supervisor's events.", ""]
    lines += ["| band k | recall % | missed | false stops /100 motions | failure type % | system faults named % "
              "| cause top-1 % | top-3 % | moving vs still % | recovered or rightly escalated % |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for k, r in report["results"].items():
        d, c, ca, rc = r["detection"], r["classification"], r["cause"], r["recovery"]
        lines.append(f"| {k} | {_f(d['recall_pct'])} | {d['missed']} | {_f(d['false_stops_per_100_motions'])} | "
                     f"{_f(c['failure_type_pct'])} | {_f(c['system_fault_named_pct'])} | {_f(ca['top1_pct'])} | "
                     f"{_f(ca['top3_pct'])} | {_f(ca['moving_vs_still_pct'])} | "
                     f"{_f(rc['recovered_or_rightly_escalated_pct'])} |")
    k0, r = next(iter(report["results"].items()))
    d, rc = r["detection"], r["recovery"]
    lines += ["", f"## Detection (band k {k0})", "",
              f"- real failures {d['real_failures']}: confirmed {d['confirmed']} (of which found at a later node "
              f"{d['detected_later']}), stopped but not confirmed {d['stopped_not_confirmed']}, missed {d['missed']}",
              f"- provoked but nothing really failed (no contact above the labeller's threshold): "
              f"{d['provoked_without_failure']}",
              f"- false stops {d['false_stops']} (confirmed {d['false_stops_confirmed']}) in {d['nominal_motions']} "
              f"nominal motions; other false alarms {d['other_false_alarms']}",
              f"- detection delay: mean {_f(d['delay_samples_mean'])} samples, max {_f(d['delay_samples_max'])}",
              "", f"## Recovery (band k {k0})", "",
              "| recovered | recovered, unsuitable strategy | escalated rightly | escalated wrongly | unresolved "
              "| retries (mean) | simulated time lost per failure (s) |", "|---|---|---|---|---|---|---|",
              f"| {rc['recovered']} | {rc['recovered_unsuitable']} | {rc['escalated_rightly']} | "
              f"{rc['escalated_wrongly']} | {rc['unresolved']} | {_f(rc['retries_mean'])} | "
              f"{_f(rc['sim_time_lost_per_failure_s'])} |",
              "", f"## Per kind of truth (band k {k0})", "",
              "| kind | real failures | confirmed | missed | failure type right | cause top-1 |",
              "|---|---|---|---|---|---|"]
    for kind, x in r["per_kind"].items():
        lines.append(f"| {kind} | {x['real']} | {x['confirmed']} | {x['missed']} | "
                     f"{x['type_right']}/{x['type_n']} | {x['cause_top1']}/{x['cause_n']} |")
    lines += ["", f"## Confusion per operation (band k {k0}; rows: real, columns: the supervisor's class)", ""]
    for op, m in sorted(r["classification"]["confusion"].items(), key=lambda x: str(x[0])):
        cols = sorted({c for row in m.values() for c in row})
        lines += [f"### {op}", "", "| real \\ supervisor | " + " | ".join(cols) + " |",
                  "|---" * (len(cols) + 1) + "|"]
        for real_c in sorted(m):
            lines.append(f"| {real_c} | " + " | ".join(str(m[real_c].get(c, 0)) for c in cols) + " |")
        lines.append("")
    return "\n".join(lines) + "\n"


def _plots(report: dict, out: Path) -> list[str]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    r = next(iter(report["results"].values()))
    for op, m in sorted(r["classification"]["confusion"].items(), key=lambda x: str(x[0])):
        rows_ = sorted(m)
        cols = sorted({c for row in m.values() for c in row})
        a = np.array([[m[i].get(j, 0) for j in cols] for i in rows_], dtype=float)
        fig, ax = plt.subplots(figsize=(1.2 + 1.1 * len(cols), 1.2 + 0.6 * len(rows_)))
        ax.imshow(a, cmap="Blues")
        ax.set_xticks(range(len(cols)), cols, rotation=35, ha="right", fontsize=8)
        ax.set_yticks(range(len(rows_)), rows_, fontsize=8)
        for i in range(len(rows_)):
            for j in range(len(cols)):
                ax.text(j, i, int(a[i, j]), ha="center", va="center", fontsize=8)
        ax.set_xlabel("supervisor's class", fontsize=8)
        ax.set_ylabel("real", fontsize=8)
        ax.set_title(f"{op}", fontsize=9)
        fig.tight_layout()
        png = out / f"confusion-{op}.png"
        fig.savefig(png, dpi=80)
        plt.close(fig)
        written.append(png.name)
    curve = [c for c in report["operating_curve"] if c["recall"] is not None]
    fig, ax = plt.subplots(figsize=(4.5, 3.5))
    ax.plot([c["false_stops_per_100"] or 0 for c in curve], [c["recall"] for c in curve], "o-")
    for c in curve:
        ax.annotate(f"k={c['band_k']}", (c["false_stops_per_100"] or 0, c["recall"]), fontsize=7)
    ax.set_xlabel("false stops per 100 nominal motions")
    ax.set_ylabel("detection recall (%)")
    ax.set_title("monitor operating curve", fontsize=9)
    fig.tight_layout()
    fig.savefig(out / "operating-curve.png", dpi=80)
    plt.close(fig)
    written.append("operating-curve.png")
    return written
