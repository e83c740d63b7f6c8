"""The learning benchmarks' problems: simulated example stores, LP1/LP4, and the experiments run on them.

- :func:`sim_store`: an example store of simulated episodes, made once by ``cellsup train`` and cached
  (:func:`sim_cache`); :data:`SIM_PROBLEMS` the problems the bench reports, :data:`DEV_PROBLEMS` the
  ones the defaults are developed on, :data:`HELDOUT_PROBLEMS` and :data:`HELDOUT2_PROBLEMS` the same
  operations and sizes at seeds used for nothing else (a check of the defaults on unseen data);
- :func:`generalisation_rows`: the defaults, the paper's fixed settings, the rule ensemble,
  scikit-learn's entropy tree and forest on every problem, and the error at 80 % coverage;
- :func:`paper_experiment`: SKIL against flat CONDIS on the seven-class simulated approach-ungrasp problem.
"""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
UCI = ROOT.parent / "shared" / "data" / "uci-robot-failures"

# paper, Table I (Approach-Ungrasp, seven classes) and Table III
PAPER_TABLE_I = {("R1.1", "R5.1"): (108, 45, 63, 0.40), ("R1.1", "R5.2"): (91, 35, 56, 0.46),
                 ("R1.2", "R5.1"): (92, 29, 63, 0.40), ("R1.2", "R5.2"): (72, 16, 56, 0.46)}


def _uci(name):
    from learning.formats import read_uci
    from learning.features import FeatureExtractor

    ds = read_uci(UCI / f"{name}.data")
    return FeatureExtractor().transform(ds.traces), np.asarray(ds.labels)




# ------------------------------------------------------------------ simulated problems
#: (name, operation, store seed, examples): stand-ins for problems the defaults were never tuned on;
#: the sizes span the real collection's (47 to 164 examples)
SIM_PROBLEMS = (("grasp-40", "approach-grasp", 1, 40), ("grasp-100", "approach-grasp", 2, 100),
                ("grasp-200", "approach-grasp", 3, 200), ("transfer-47", "transfer", 1, 47),
                ("transfer-100", "transfer", 2, 100), ("transfer-164", "transfer", 3, 164),
                ("ungrasp-47", "approach-ungrasp", 1, 47), ("ungrasp-117", "approach-ungrasp", 2, 117),
                ("ungrasp-200", "approach-ungrasp", 3, 200))
#: the same operations and sizes at store seeds never used to develop or choose anything
HELDOUT_PROBLEMS = tuple((name + "-heldout", op, seed + 30, n) for name, op, seed, n in SIM_PROBLEMS)
#: a second such set, at store seeds 61-63, for one last look
HELDOUT2_PROBLEMS = tuple((name + "-heldout2", op, seed + 60, n) for name, op, seed, n in SIM_PROBLEMS)
#: a third, at store seeds 91-93, for one last look after the second was looked at
HELDOUT3_PROBLEMS = tuple((name + "-heldout3", op, seed + 90, n) for name, op, seed, n in SIM_PROBLEMS)
#: a fourth, at store seeds 121-123, kept for one look at the defaults after they change
HELDOUT4_PROBLEMS = tuple((name + "-heldout4", op, seed + 120, n) for name, op, seed, n in SIM_PROBLEMS)
#: a fifth, at store seeds 151-153, kept for one look after the vote weighting and confidence change
HELDOUT5_PROBLEMS = tuple((name + "-heldout5", op, seed + 150, n) for name, op, seed, n in SIM_PROBLEMS)
#: a sixth, at store seeds 181-183, kept for one look after the faster growth of the vote's trees
HELDOUT6_PROBLEMS = tuple((name + "-heldout6", op, seed + 180, n) for name, op, seed, n in SIM_PROBLEMS)
#: where the defaults are developed: SIM_PROBLEMS' operations, each size at every third store seed 1-12
#: (seeds 1-3 are SIM_PROBLEMS themselves), 36 problems, 4,060 examples
DEV_PROBLEMS = tuple((f"{name.rsplit('-', 1)[0]}-{n}-s{seed + 3 * k}", op, seed + 3 * k, n)
                     for k in range(4) for name, op, seed, n in SIM_PROBLEMS)
SIM_EPISODES = 200
PAPER7_SEEDS = (11, 12, 13)
PAPER7_EPISODES = 500
PAPER7_OBSTRUCTIONS = 60  # of each store: the cell provokes mostly obstructions; the paper's classes are mixed


def sim_cache() -> Path:
    """Where generated example stores are kept between runs (``CELLSUP_SIM_CACHE``, default a temp folder)."""
    import os
    import tempfile

    return Path(os.environ.get("CELLSUP_SIM_CACHE") or Path(tempfile.gettempdir()) / "cellsup-sim-stores")


def sim_store(operation: str, seed: int, episodes: int, nominal_share: float = 0.25) -> Path:
    """An example store of ``episodes`` simulated episodes (made once, then read from the cache)."""
    import contextlib
    import io

    from engine.cli import main

    folder = sim_cache()
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{operation}-s{seed}-n{episodes}-p{nominal_share:g}.db"
    if path.is_file():
        return path
    tmp = path.with_name(path.stem + "-part.db")
    tmp.unlink(missing_ok=True)
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        rc = main(["train", operation, "--episodes", str(episodes), "--seed", str(seed),
                   "--nominal-share", str(nominal_share), "--store", str(tmp), "--json"])
    if rc != 0:
        raise RuntimeError(f"cellsup train {operation} failed ({rc})")
    tmp.rename(path)
    return path


def sim_problems(problems=None) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """The simulated ``problems`` (default :data:`SIM_PROBLEMS`): name -> (X, y) on the 30 window features."""
    from learning.features import FeatureExtractor
    from learning.store import ExampleStore

    out = {}
    fx = FeatureExtractor()
    for name, op, seed, n in problems or SIM_PROBLEMS:
        with ExampleStore(sim_store(op, seed, SIM_EPISODES), create=False) as store:
            ds = store.dataset(op).subset(np.arange(n))
        out[name] = (fx.transform(ds.traces), np.asarray(ds.labels))
    return out


def paper7_examples(seed: int) -> tuple[np.ndarray, np.ndarray]:
    """The simulated approach-ungrasp examples of one store with the paper's seven classes (``paper_label``)."""
    from learning.features import FeatureExtractor
    from learning.store import ExampleStore

    with ExampleStore(sim_store("approach-ungrasp", seed, PAPER7_EPISODES, 0.15), create=False) as store:
        rows = store.examples("approach-ungrasp")
    keep, obstructions = [], 0
    for r in rows:
        label = r.meta.get("paper_label")
        if label is None:
            continue
        if label == "obstruction":
            obstructions += 1
            if obstructions > PAPER7_OBSTRUCTIONS:
                continue
        keep.append(r)
    X = FeatureExtractor().transform(np.stack([r.window for r in keep]))
    return X, np.asarray([r.meta["paper_label"] for r in keep])


# ------------------------------------------------------------------ generalisation, ensembles, abstention
def _errors_on_folds(make, X, y, ids, votes: list | None = None) -> tuple[int, list]:
    """Held-out errors of a fresh ``make()`` per fold of ``ids``; also the (confidence, wrong) pairs.
    ``votes`` collects, per fold, whether a Condis answered by a vote of trees (``ensemble_``)."""
    wrong, pairs = 0, []
    for f in np.unique(ids):
        tr, te = ids != f, ids == f
        est = make().fit(X[tr], y[tr])
        if votes is not None:
            votes.append(getattr(est, "ensemble_", None) is not None)
        pred = est.predict(X[te])
        bad = pred != y[te]
        wrong += int(bad.sum())
        if hasattr(est, "prediction_confidence"):
            pairs += list(zip(est.prediction_confidence(X[te]).tolist(), bad.tolist()))
    return wrong, pairs


def _error_at_coverage(pairs, coverage=0.8) -> tuple[float, float]:
    """(error at full coverage, error among the ``coverage`` most confident)."""
    conf = np.asarray([c for c, _ in pairs])
    bad = np.asarray([b for _, b in pairs], dtype=float)
    order = np.argsort(-conf, kind="stable")
    k = int(np.ceil(coverage * len(conf) - 1e-9))
    return float(bad.mean()), float(bad[order[:k]].mean())


def _make(name: str):
    """A fresh learner of :data:`LEARNERS` (imported on first use)."""
    from sklearn.ensemble import RandomForestClassifier
    from sklearn.tree import DecisionTreeClassifier

    from learning.condis import Condis
    from learning.ensemble import RuleEnsemble

    return {"defaults": lambda: Condis(),
            "paper R1.2/R5.2/binary": lambda: Condis(stop="R1.2", transform_features="R5.2", partition="binary"),
            "ensemble (boosting, 50)": lambda: RuleEnsemble(),
            "ensemble (bagging, 100)": lambda: RuleEnsemble(**FOREST),
            "sklearn entropy tree": lambda: DecisionTreeClassifier(criterion="entropy", random_state=0),
            "sklearn forest(200)": lambda: RandomForestClassifier(n_estimators=200, random_state=0)}[name]()


#: the rule ensemble grown as a forest is: bagged, grown-out (R1.1) trees, a random √f features per node
FOREST = {"n_estimators": 100, "method": "bagging", "stop": "R1.1", "max_features": "sqrt"}

#: the learners compared on every problem, by the name of their column
LEARNERS = {name: (lambda name=name: _make(name)) for name in
            ("defaults", "paper R1.2/R5.2/binary", "ensemble (boosting, 50)", "ensemble (bagging, 100)",
             "sklearn entropy tree", "sklearn forest(200)")}


def generalisation_rows(include_uci: bool = True, problems=None) -> list[dict]:
    """Errors of the defaults (settings chosen inside fit), the paper's fixed settings, the rule
    ensemble, scikit-learn's entropy tree and a 200-tree forest on every simulated problem
    (10-fold, the same folds for all) and on LP1/LP4 (leave-one-out); the error at 80 % coverage."""
    from learning.ensemble import RuleEnsemble
    from learning.evaluate import fold_ids

    learners = LEARNERS
    sim = problems
    problems = {name: (X, y, fold_ids(len(y), 10, 0), "10-fold")
                for name, (X, y) in (sim_problems(sim).items() if sim != () else ())}
    if sim is None:
        X7, y7 = paper7_examples(PAPER7_SEEDS[0])
        problems["paper7-164"] = (X7[:164], y7[:164], fold_ids(164, 10, 0), "10-fold")
    if include_uci and (UCI / "lp1.data").is_file():
        for name in ("lp1", "lp4"):
            X, y = _uci(name)
            problems[name.upper()] = (X, y, np.arange(len(y)), "LOO")
    rows = []
    for name, (X, y, ids, how) in problems.items():
        row = {"problem": name, "n": len(y), "classes": len(set(y.tolist())), "method": how}
        for k, make in learners.items():
            t0 = time.perf_counter()
            votes: list = []
            wrong, pairs = _errors_on_folds(make, X, y, ids, votes)
            row[k] = wrong
            if any(votes):
                row[f"{k} folds answered by a vote"] = f"{sum(votes)}/{len(votes)}"
            row[f"{k} seconds"] = round(time.perf_counter() - t0, 2)
            if pairs and not k.startswith("sklearn"):
                full, at80 = _error_at_coverage(pairs)
                row[f"{k} error@80%"] = round(at80, 3)
                row[f"{k} error@100%"] = round(full, 3)
        row["ensemble rules"] = RuleEnsemble(**FOREST).fit(X, y).statistics()["rules"]
        rows.append(row)
    return rows


def ensemble_export_rows(X, y, names, label: str) -> list[dict]:
    """The bagged ensemble (:data:`FOREST`) on all of ``X``: its rules, the time to export them as CLIPS
    rules, and the time to load them in CLIPS (checked as the supervisor loads them) and classify ``X``,
    decided as ``predict`` decides."""
    import tempfile

    from engine.learned_rules import classify
    from learning.ensemble import RuleEnsemble
    from learning.export import export_ensemble

    ens = RuleEnsemble(**FOREST, feature_names=names).fit(X, y)
    t0 = time.perf_counter()
    text = export_ensemble(ens, "bench", names)
    t_export = time.perf_counter() - t0
    with tempfile.TemporaryDirectory() as tmp:
        clp = Path(tmp) / "learned-bench.clp"
        clp.write_text(text)
        t0 = time.perf_counter()
        got = classify([clp], X, names)
        t_load = time.perf_counter() - t0
    same = [g["attributes"].get("class") for g in got] == [str(c) for c in ens.predict(X)]
    stats = ens.statistics()
    return [{"figure": f"bagged ensemble (100 trees) on {label}: export to CLIPS", "value": round(t_export, 3),
             "unit": "s", "note": f"{stats['rules']} voting rules + 1 tally, {len(text) / 1e6:.2f} MB"},
            {"figure": f"bagged ensemble (100 trees) on {label}: check, load in CLIPS, classify {len(y)} examples",
             "value": round(t_load, 3), "unit": "s", "target": "decides as predict", "ok": same}]


def paper_experiment(sizes=(40, 80, 160), seeds=PAPER7_SEEDS) -> dict:
    """SKIL with the Table II hierarchy against flat CONDIS on the simulated seven-class
    approach-ungrasp examples (``paper_label``), leave-one-out, at several sizes and seeds; scored
    the paper's way (an example is wrong when its description misses or contradicts a known value)
    and per attribute; and Table I the paper's way (multiway partition) at the largest size."""
    from learning.condis import Condis
    from learning.evaluate import cross_validate
    from learning.skil import Skil, load_spec

    spec = load_spec("approach-ungrasp")
    runs = []
    for seed in seeds:
        X, y = paper7_examples(seed)
        for n in sizes:
            Xs, ys = X[:n], y[:n]
            row = {"seed": seed, "n": n, "classes": len(set(ys.tolist()))}
            configs = {"SKIL (defaults)": Skil(spec), "SKIL R1.2/R5.2 multiway":
                       Skil(spec, stop="R1.2", transform_features="R5.2", partition="multiway"),
                       "CONDIS (defaults)": Condis(), "CONDIS R1.2/R5.2 multiway":
                       Condis(stop="R1.2", transform_features="R5.2", partition="multiway")}
            for k, est in configs.items():
                r = cross_validate(est, Xs, ys)
                if k.startswith("CONDIS"):
                    # the flat class decomposed by the label map: the same per-attribute scoring as SKIL
                    truth = [dict(spec.label_map[t["class"]]) for t in r.truth]
                    pred = [dict(spec.label_map[p["class"]]) for p in r.predicted]
                else:
                    truth, pred = r.truth, r.predicted
                row[k] = round(r.error_rate, 3)
                per = {}
                for t, p in zip(truth, pred):
                    for a, v in t.items():
                        c = per.setdefault(a, [0, 0])
                        c[0] += 1
                        c[1] += int(p.get(a) != v)
                row[f"{k} per attribute"] = {a: round(w / c, 3) for a, (c, w) in sorted(per.items())}
                row[f"{k} rules"] = r.statistics["rules"]
            runs.append(row)
    X, y = paper7_examples(seeds[0])
    Xs, ys = X[:max(sizes)], y[:max(sizes)]
    table = {}
    for stop in ("R1.1", "R1.2"):
        for tr in ("R5.1", "R5.2"):
            r = cross_validate(Condis(stop=stop, transform_features=tr, partition="multiway"), Xs, ys)
            st = r.statistics
            table[f"{stop} {tr}"] = {"tree_nodes": st["tree_nodes"], "decisions": st["decisions"],
                                     "rules": st["rules"], "error_rate": round(r.error_rate, 3),
                                     "paper": PAPER_TABLE_I[(stop, tr)]}
    r = cross_validate(Skil(spec, stop="R1.2", transform_features="R5.2", partition="multiway"), Xs, ys)
    table["SKIL R1.2 R5.2"] = {"tree_nodes": r.statistics["tree_nodes"], "decisions": r.statistics["decisions"],
                               "rules": r.statistics["rules"], "error_rate": round(r.error_rate, 3),
                               "taxonomy_nodes": r.statistics["taxonomy_nodes"], "paper_error": 0.15}
    return {"runs": runs, "table_i": table, "n_table": len(ys), "classes": sorted(set(ys.tolist()))}
