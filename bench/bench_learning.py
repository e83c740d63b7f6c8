"""Learning benchmarks: accuracy on the real UCI data, fit speed, growth with N, side by side with scikit-learn.

Run: ``python -m bench learning`` (or ``python bench/bench_learning.py``).
``run(quick)`` returns rows for the bench runner (docs/interfaces.md, Benchmarks).

Figures:
- leave-one-out error on LP1 and LP4 with the default configuration (the same
  for every dataset) beside scikit-learn's entropy DecisionTreeClassifier and a
  200-tree RandomForest on the same 30 features, and SKIL on the hierarchical
  labelling of the built-in domain specs (behavior → failure_type);
- the four CONDIS variants of the paper's Table I on LP4 (nodes, decisions,
  rules, error), beside the paper's figures;
- fit time on LP4 (CONDIS, SKIL) against scikit-learn's tree; a full LOO on LP4;
- fit time at N = 1,000 / 10,000 / 100,000 synthetic examples and the ratio of
  successive times against the N log N ratio (the paper's fixed settings);
- on the simulated problems (:data:`SIM_PROBLEMS`, generated once by the cell and
  cached, see :func:`sim_cache`) and on LP1/LP4: the defaults (settings chosen
  inside each fit) against the paper's fixed settings, the rule ensemble,
  scikit-learn's entropy tree and forest; the error at 80 % coverage;
- :func:`paper_experiment`: SKIL against flat CONDIS on the seven-class simulated
  approach-ungrasp problem (``python bench/bench_learning.py --paper``).
"""
from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
UCI = ROOT.parent / "shared" / "data" / "uci-robot-failures"

# paper, Table I (Approach-Ungrasp, seven classes) and Table III
PAPER_TABLE_I = {("R1.1", "R5.1"): (108, 45, 63, 0.40), ("R1.1", "R5.2"): (91, 35, 56, 0.46),
                 ("R1.2", "R5.1"): (92, 29, 63, 0.40), ("R1.2", "R5.2"): (72, 16, 56, 0.46)}
PAPER_SKIL_ERROR = {"lp4": 0.15, "lp1": 0.30}   # Table III (Approach-Ungrasp), Table V (Approach-Grasp)
README_REF = {"lp1": {"tree": 0.182, "forest": 0.136}, "lp4": {"tree": 0.137, "forest": 0.085}}
DOMAIN = {"lp1": "approach-grasp", "lp4": "approach-ungrasp"}

#: the paper's settings, fixed: what the fit-time and growth figures time (one tree per fit)
FIXED = {"stop": "R1.2", "transform_features": "R5.2", "partition": "binary"}

#: the runner does not repeat this module: each time is the best of its own repeats (3-5, 1 at 100k)
REPEAT = 1


def _best_time(fn, repeat=3):
    best = math.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def _best_in_rounds(fns: dict, rounds: int = 3, repeat: int = 5) -> dict:
    """Best and median time of each callable: ``rounds`` rounds, each running every callable
    ``repeat`` times in a row (warm, as a tight loop of its own).

    A burst of load on the shared machine then falls on one round, not on all
    the repeats of one learner; the ratio of best times is the side-by-side figure.
    """
    times = {k: [] for k in fns}
    for _ in range(rounds):
        for k, fn in fns.items():
            for _ in range(repeat):
                t0 = time.perf_counter()
                fn()
                times[k].append(time.perf_counter() - t0)
    return {k: (min(v), float(np.median(v))) for k, v in times.items()}


def _loo_sklearn(make, X, y):
    from sklearn.model_selection import LeaveOneOut, cross_val_score

    return 1.0 - cross_val_score(make(), X, y, cv=LeaveOneOut()).mean()


def _uci(name):
    from learning.formats import read_uci
    from learning.features import FeatureExtractor

    ds = read_uci(UCI / f"{name}.data")
    return FeatureExtractor().transform(ds.traces), np.asarray(ds.labels)


def run(quick: bool = False) -> list[dict]:
    from learning.condis import Condis
    from learning.evaluate import cross_validate
    from learning.features import FeatureExtractor
    from learning.skil import Skil
    from learning.synthetic import make_traces

    try:
        from sklearn.ensemble import RandomForestClassifier
        from sklearn.tree import DecisionTreeClassifier
    except ImportError:  # the bench extra is not installed
        DecisionTreeClassifier = RandomForestClassifier = None

    rows: list[dict] = []
    have_uci = (UCI / "lp1.data").is_file() and (UCI / "lp4.data").is_file()
    if not have_uci:
        rows.append({"figure": "LOO error LP1/LP4", "value": None, "note": f"UCI data missing at {UCI}"})
    else:
        data = {n: _uci(n) for n in ("lp1", "lp4")}
        folds = 5 if quick else None
        how = "5-fold" if quick else "LOO"
        for name, (X, y) in data.items():
            t0 = time.perf_counter()
            r = cross_validate(Condis(), X, y, folds=folds)
            t_condis = time.perf_counter() - t0
            row = {"figure": f"{how} error {name.upper()}, CONDIS default", "value": round(r.error_rate, 3),
                   "unit": "", "note": f"{r.statistics['rules']} rules, {r.statistics['decisions']} decisions; "
                                       f"README forest {README_REF[name]['forest']}; {how} took {t_condis:.2f} s"}
            if not quick:  # the README references are leave-one-out figures
                slack = README_REF[name]["tree"] + 2 / len(y)
                row.update(target=f"<= {README_REF[name]['tree']} (sklearn tree, README) + 2 errors",
                           ok=r.error_rate <= slack + 1e-9)
            times = {"CONDIS": t_condis}
            if DecisionTreeClassifier is not None and not quick:
                t0 = time.perf_counter()
                base = _loo_sklearn(lambda: DecisionTreeClassifier(criterion="entropy", random_state=0), X, y)
                times["sklearn tree"] = time.perf_counter() - t0
                row.update(baseline_name="sklearn entropy tree, same 30 features", baseline=round(base, 3),
                           ratio=round(r.error_rate / base, 2),
                           ok=bool(row["ok"] and r.n_errors <= round(base * len(y)) + 2))
                row["target"] += " and <= the sklearn tree here + 2 errors"
            rows.append(row)
            if RandomForestClassifier is not None and not quick:
                t0 = time.perf_counter()
                rf = _loo_sklearn(lambda: RandomForestClassifier(n_estimators=200, random_state=0), X, y)
                times["sklearn forest(200)"] = time.perf_counter() - t0
                rows.append({"figure": f"LOO error {name.upper()}, sklearn RandomForest(200), same features",
                             "value": round(rf, 3), "unit": "", "note": "reference, not a target of one rule set"})
            t0 = time.perf_counter()
            s = cross_validate(Skil(DOMAIN[name]), X, y, folds=folds)
            times["SKIL"] = time.perf_counter() - t0
            rows.append({"figure": f"{how} error {name.upper()}, SKIL ({DOMAIN[name]} spec, hierarchical)",
                         "value": round(s.error_rate, 3), "unit": "", "baseline_name": "flat CONDIS, same data",
                         "baseline": round(r.error_rate, 3),
                         "note": f"taxonomy {s.statistics['taxonomy_nodes']} nodes "
                                 f"({s.statistics['taxonomy_interior']} interior, "
                                 f"{s.statistics['taxonomy_leaves']} leaves), {s.statistics['rules']} rules; "
                                 f"paper SKIL {PAPER_SKIL_ERROR[name]} on its finer labels"})
            row = {"figure": f"{how} time {name.upper()} ({len(y)} fits), CONDIS defaults (settings chosen in "
                             f"each fit)", "value": round(times["CONDIS"], 3),
                   "unit": "s", "note": ", ".join(f"{k} {v:.2f} s" for k, v in times.items())}
            if name == "lp4" and not quick:
                row.update(target="< 10 s", ok=times["CONDIS"] < 10.0)
            if "sklearn tree" in times:
                row.update(baseline_name="sklearn tree LOO, same data", baseline=round(times["sklearn tree"], 3),
                           ratio=round(times["CONDIS"] / times["sklearn tree"], 1))
            rows.append(row)
        X4, y4 = data["lp4"]
        if not quick:
            for stop in ("R1.1", "R1.2"):
                for tr in ("R5.1", "R5.2"):
                    for part in ("multiway", "binary"):
                        r = cross_validate(Condis(stop=stop, transform_features=tr, partition=part), X4, y4)
                        st = r.statistics
                        p = PAPER_TABLE_I[(stop, tr)]
                        rows.append({"figure": f"Table I LP4 {stop} {tr} {part}: nodes/decisions/rules/error",
                                     "value": round(r.error_rate, 3), "unit": "",
                                     "note": f"{st['tree_nodes']}/{st['decisions']}/{st['rules']}/"
                                             f"{r.error_rate:.3f}; paper (7 classes) "
                                             f"{p[0]}/{p[1]}/{p[2]}/{p[3]:.2f}"})
        for name, (X, y) in data.items():
            # best of 15 fits each, in 3 rounds of 5 in a row, the learners taking turns
            # the paper's fixed settings: one tree (the defaults grow about 20 in their inner search)
            fns = {"CONDIS R1.2/R5.2/binary": lambda: Condis(**FIXED).fit(X, y),
                   f"SKIL R1.2/R5.2/binary ({DOMAIN[name]})": lambda: Skil(DOMAIN[name], **FIXED).fit(X, y)}
            if DecisionTreeClassifier is not None:
                fns["sklearn"] = lambda: DecisionTreeClassifier(criterion="entropy", random_state=0).fit(X, y)
            med = _best_in_rounds(fns)
            t_sk = med.get("sklearn")
            for learner in list(fns)[:2]:
                t, median = med[learner]
                row = {"figure": f"fit time {name.upper()}, {learner}", "value": round(1000 * t, 2), "unit": "ms",
                       "target": "<= 5x sklearn tree", "ok": None,
                       "note": f"best of 3 rounds x 5; median {1000 * median:.2f} ms"}
                if t_sk is not None:
                    row.update(baseline_name="sklearn DecisionTreeClassifier(entropy)", baseline=round(1000 * t_sk[0], 2),
                               ratio=round(t / t_sk[0], 1), ok=t / t_sk[0] <= 5)
                    row["note"] += f" (sklearn {1000 * t_sk[1]:.2f} ms, ratio {median / t_sk[1]:.1f})"
                rows.append(row)

    # accuracy on synthetic traces (the defaults were not chosen on LP1/LP4 alone)
    fx = FeatureExtractor()
    for seed in (0, 1):
        traces, y = make_traces(400 if quick else 1500, seed=seed, noise=6.0)
        X = fx.transform(traces)
        r = cross_validate(Condis(), X, y, folds=5)
        row = {"figure": f"5-fold error, synthetic traces seed {seed} (5% label noise)",
               "value": round(r.error_rate, 3), "unit": "", "note": f"{r.statistics['rules']} rules"}
        if DecisionTreeClassifier is not None:
            from sklearn.model_selection import KFold, cross_val_score

            base = 1 - cross_val_score(DecisionTreeClassifier(criterion="entropy", random_state=0), X, y,
                                       cv=KFold(5, shuffle=True, random_state=0)).mean()
            row.update(baseline_name="sklearn entropy tree", baseline=round(base, 3),
                       ratio=round(r.error_rate / base, 2) if base else None)
        rows.append(row)

    rows += growth_rows(quick, DecisionTreeClassifier)
    if not quick and DecisionTreeClassifier is not None:
        rows += summary_rows(generalisation_rows(include_uci=have_uci))
    return rows


def summary_rows(gen: list[dict]) -> list[dict]:
    """Bench rows from :func:`generalisation_rows`: pooled errors, and the 80 %-coverage target."""
    rows = []
    sim = [g for g in gen if g["problem"] not in ("LP1", "LP4")]
    keys = ("defaults", "paper R1.2/R5.2/binary", "ensemble (boosting, 50)", "sklearn entropy tree",
            "sklearn forest(200)")
    for label, group in (("simulated problems (10-fold)", sim), ("LP1+LP4 (LOO)", [g for g in gen if g not in sim])):
        if not group:
            continue
        pooled = {k: sum(g[k] for g in group) for k in keys}
        n = sum(g["n"] for g in group)
        worst = max(g["defaults"] - g["sklearn entropy tree"] for g in group)
        rows.append({"figure": f"pooled errors over {len(group)} {label}, {n} examples: defaults",
                     "value": pooled["defaults"], "unit": "errors", "baseline_name": "sklearn entropy tree",
                     "baseline": pooled["sklearn entropy tree"],
                     "ratio": round(pooled["defaults"] / max(pooled["sklearn entropy tree"], 1), 2),
                     "target": "<= the tree pooled, never > 2 errors worse on one problem",
                     "ok": pooled["defaults"] <= pooled["sklearn entropy tree"] and worst <= 2,
                     "note": "; ".join(f"{k} {v}" for k, v in pooled.items()) + f"; worst problem +{worst}"})
        rows.append({"figure": f"pooled errors over {len(group)} {label}: rule ensemble (boosting, 50 trees)",
                     "value": pooled["ensemble (boosting, 50)"], "unit": "errors",
                     "baseline_name": "sklearn forest(200)", "baseline": pooled["sklearn forest(200)"],
                     "ratio": round(pooled["ensemble (boosting, 50)"] / max(pooled["sklearn forest(200)"], 1), 2),
                     "target": "<= the forest",
                     "ok": pooled["ensemble (boosting, 50)"] <= pooled["sklearn forest(200)"],
                     "note": "rules per problem: " + ", ".join(f"{g['problem']} {g['ensemble rules']}" for g in group)})
    for g in gen:
        for k in ("defaults", "ensemble (boosting, 50)"):
            full, at80 = g.get(f"{k} error@100%"), g.get(f"{k} error@80%")
            if full is None:
                continue
            rows.append({"figure": f"error at 80% coverage, {g['problem']}, {k}", "value": at80, "unit": "",
                         "baseline_name": "error at full coverage", "baseline": full,
                         "ratio": round(at80 / full, 2) if full else None, "target": "<= half the full-coverage error",
                         "ok": at80 <= full / 2})
    return rows


def synthetic_spec():
    """A SKIL domain for the synthetic classes: behavior, then the failure type."""
    from kb.model import DomainSpec
    from learning.synthetic import CLASSES

    failures = [c for c in CLASSES if c != "normal"]
    label_map = {c: ({"behavior": "normal"} if c == "normal" else {"behavior": "failure", "failure_type": c})
                 for c in CLASSES}
    return DomainSpec("synthetic", {"behavior": ["normal", "failure"], "failure_type": failures}, ["behavior"],
                      [("behavior", "failure", ["failure_type"])], None, label_map)


def fitted_exponent(sizes, times) -> float:
    """Least-squares slope of log(time) against log(N): time grows as N**slope."""
    return float(np.polyfit(np.log(sizes), np.log(times), 1)[0])


def growth_rows(quick: bool, DecisionTreeClassifier) -> list[dict]:
    """Fit time of CONDIS and SKIL at N synthetic examples, beside sklearn's tree on the same features.

    The growth is summarised by the fitted exponent b of time ~ N**b, beside
    the exponent N log N itself has over the same sizes (about 1.1).
    """
    from learning.condis import Condis
    from learning.features import FeatureExtractor
    from learning.skil import Skil
    from learning.synthetic import make_traces

    sizes = (1_000, 10_000) if quick else (1_000, 10_000, 100_000)
    fx = FeatureExtractor()
    spec = synthetic_spec()
    learners = {"CONDIS": lambda: Condis(**FIXED), "SKIL": lambda: Skil(spec, **FIXED)}
    if DecisionTreeClassifier is not None:
        learners["sklearn tree"] = lambda: DecisionTreeClassifier(criterion="entropy", random_state=0)
    times: dict[str, list[float]] = {k: [] for k in learners}
    for n in sizes:
        traces, y = make_traces(n, seed=0)
        X = fx.transform(traces)
        for k, make in learners.items():
            times[k].append(_best_time(lambda: make().fit(X, y), repeat=1 if n >= 100_000 else 3))
    rows = []
    nlogn = [n * math.log(n) for n in sizes]
    ref = fitted_exponent(sizes, nlogn)
    sk = times.get("sklearn tree")
    for k in ("CONDIS", "SKIL"):
        for i, n in enumerate(sizes):
            row = {"figure": f"fit time {k}, {n} synthetic examples (30 features)", "value": round(times[k][i], 3),
                   "unit": "s", "target": "<= 5x sklearn tree", "ok": None}
            if sk:
                row.update(baseline_name="sklearn tree, same features", baseline=round(sk[i], 3),
                           ratio=round(times[k][i] / sk[i], 1), ok=times[k][i] / sk[i] <= 5)
            rows.append(row)
        b = fitted_exponent(sizes, times[k])
        row = {"figure": f"{k} fit-time growth exponent b (time ~ N^b, N = {sizes[0]}..{sizes[-1]})",
               "value": round(b, 2), "unit": "", "baseline_name": "N log N over the same sizes", "baseline": round(ref, 2),
               "ratio": round(b / ref, 2), "target": f"close to N log N (b <= {ref + 0.2:.2f})", "ok": b <= ref + 0.2,
               "note": "times " + ", ".join(f"{t:.3f}" for t in times[k]) + " s"}
        if sk:
            row["note"] += f"; sklearn tree b = {fitted_exponent(sizes, sk):.2f}"
        rows.append(row)
    return rows


def main() -> None:
    import json
    import sys

    if "--paper" in sys.argv:
        print(json.dumps(paper_experiment(), indent=1, default=float))
        return
    for r in run(quick=False):
        base = f"  | {r['baseline_name']}: {r['baseline']}  ratio {r.get('ratio', '-')}" if "baseline" in r else ""
        tgt = f"  [{r['target']}: {'ok' if r.get('ok') else 'NOT MET'}]" if "target" in r else ""
        print(f"{r['figure']:70s} {r['value']!s:>8} {r.get('unit', '')}{base}{tgt}  {r.get('note', '')}")


if __name__ == "__main__":
    main()


# ------------------------------------------------------------------ simulated problems
#: (name, operation, store seed, examples): stand-ins for problems the defaults were never tuned on;
#: the sizes span the real collection's (47 to 164 examples)
SIM_PROBLEMS = (("grasp-40", "approach-grasp", 1, 40), ("grasp-100", "approach-grasp", 2, 100),
                ("grasp-200", "approach-grasp", 3, 200), ("transfer-47", "transfer", 1, 47),
                ("transfer-100", "transfer", 2, 100), ("transfer-164", "transfer", 3, 164),
                ("ungrasp-47", "approach-ungrasp", 1, 47), ("ungrasp-117", "approach-ungrasp", 2, 117),
                ("ungrasp-200", "approach-ungrasp", 3, 200))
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


def sim_problems() -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """The simulated problems of :data:`SIM_PROBLEMS`: name -> (X, y) on the 30 window features."""
    from learning.features import FeatureExtractor
    from learning.store import ExampleStore

    out = {}
    fx = FeatureExtractor()
    for name, op, seed, n in SIM_PROBLEMS:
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
def _errors_on_folds(make, X, y, ids) -> tuple[int, list]:
    """Held-out errors of a fresh ``make()`` per fold of ``ids``; also the (confidence, wrong) pairs."""
    wrong, pairs = 0, []
    for f in np.unique(ids):
        tr, te = ids != f, ids == f
        est = make().fit(X[tr], y[tr])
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


def generalisation_rows(include_uci: bool = True) -> list[dict]:
    """Errors of the defaults (settings chosen inside fit), the paper's fixed settings, the rule
    ensemble, scikit-learn's entropy tree and a 200-tree forest on every simulated problem
    (10-fold, the same folds for all) and on LP1/LP4 (leave-one-out); the error at 80 % coverage."""
    from sklearn.ensemble import RandomForestClassifier
    from sklearn.tree import DecisionTreeClassifier

    from learning.condis import Condis
    from learning.ensemble import RuleEnsemble
    from learning.evaluate import fold_ids

    learners = {
        "defaults": lambda: Condis(),
        "paper R1.2/R5.2/binary": lambda: Condis(stop="R1.2", transform_features="R5.2", partition="binary"),
        "ensemble (boosting, 50)": lambda: RuleEnsemble(),
        "sklearn entropy tree": lambda: DecisionTreeClassifier(criterion="entropy", random_state=0),
        "sklearn forest(200)": lambda: RandomForestClassifier(n_estimators=200, random_state=0),
    }
    problems = {name: (X, y, fold_ids(len(y), 10, 0), "10-fold") for name, (X, y) in sim_problems().items()}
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
            wrong, pairs = _errors_on_folds(make, X, y, ids)
            row[k] = wrong
            row[f"{k} seconds"] = round(time.perf_counter() - t0, 2)
            if pairs and not k.startswith("sklearn"):
                full, at80 = _error_at_coverage(pairs)
                row[f"{k} error@80%"] = round(at80, 3)
                row[f"{k} error@100%"] = round(full, 3)
        ens = RuleEnsemble().fit(X, y)
        row["ensemble rules"] = ens.statistics()["rules"]
        rows.append(row)
    return rows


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
