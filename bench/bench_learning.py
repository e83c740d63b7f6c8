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
  approach-ungrasp problem (``python bench/bench_learning.py --paper``);
- ``--dev``, ``--heldout``, ``--heldout2``, ``--heldout3``, ``--heldout4`` (store seeds 121-123),
  ``--heldout5`` (store seeds 151-153), ``--heldout6`` (store seeds 181-183):
  those learners on the development problems (:data:`~bench.learning_problems.DEV_PROBLEMS`) or on
  one of the held-out sets.
"""
from __future__ import annotations

import math
import time

import numpy as np

if __package__ in (None, ""):  # run as a script (python bench/bench_learning.py): the repository root on the path
    import sys

    sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parent.parent))
from bench.learning_problems import (DEV_PROBLEMS, HELDOUT2_PROBLEMS, HELDOUT3_PROBLEMS, HELDOUT4_PROBLEMS,
                                     HELDOUT5_PROBLEMS, HELDOUT6_PROBLEMS, HELDOUT_PROBLEMS, LEARNERS,
                                     PAPER_TABLE_I, UCI, _uci, ensemble_export_rows, generalisation_rows,
                                     paper_experiment)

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


def _uci_rows(quick: bool, DecisionTreeClassifier, RandomForestClassifier) -> list[dict]:
    """LP1 and LP4: errors of CONDIS and SKIL beside scikit-learn, LOO times, Table I, fit times."""
    from learning.condis import Condis
    from learning.evaluate import cross_validate
    from learning.skil import Skil

    rows: list[dict] = []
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
    rows += _fit_time_rows(data, DecisionTreeClassifier)
    return rows


def _fit_time_rows(data: dict, DecisionTreeClassifier) -> list[dict]:
    """Fit time on LP1 and LP4 of CONDIS and SKIL at the paper's settings, beside scikit-learn's tree."""
    from learning.condis import Condis
    from learning.skil import Skil

    rows: list[dict] = []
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
    return rows


def run(quick: bool = False) -> list[dict]:
    from learning.condis import Condis
    from learning.evaluate import cross_validate
    from learning.features import FeatureExtractor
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
        rows += _uci_rows(quick, DecisionTreeClassifier, RandomForestClassifier)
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
    if have_uci and not quick:
        X, y = _uci("lp4")
        rows += ensemble_export_rows(X, y, fx.names_, "LP4")
    return rows


def summary_rows(gen: list[dict]) -> list[dict]:
    """Bench rows from :func:`generalisation_rows`: pooled errors, and the 80 %-coverage target."""
    rows = []
    sim = [g for g in gen if g["problem"] not in ("LP1", "LP4")]
    keys = ("defaults", "paper R1.2/R5.2/binary", "ensemble (boosting, 50)", "ensemble (bagging, 100)",
            "sklearn entropy tree", "sklearn forest(200)")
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
        for ens in ("ensemble (boosting, 50)", "ensemble (bagging, 100)"):
            rows.append({"figure": f"pooled errors over {len(group)} {label}: rule {ens}",
                         "value": pooled[ens], "unit": "errors",
                         "baseline_name": "sklearn forest(200)", "baseline": pooled["sklearn forest(200)"],
                         "ratio": round(pooled[ens] / max(pooled["sklearn forest(200)"], 1), 2),
                         "target": "<= the forest", "ok": pooled[ens] <= pooled["sklearn forest(200)"]})
        rows[-1]["note"] = "rules per problem: " + ", ".join(f"{g['problem']} {g['ensemble rules']}" for g in group)
    for g in gen:
        for k in ("defaults", "ensemble (bagging, 100)"):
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
    sets = {"--heldout": HELDOUT_PROBLEMS, "--heldout2": HELDOUT2_PROBLEMS, "--heldout3": HELDOUT3_PROBLEMS,
            "--heldout4": HELDOUT4_PROBLEMS, "--heldout5": HELDOUT5_PROBLEMS,
            "--heldout6": HELDOUT6_PROBLEMS, "--dev": DEV_PROBLEMS, "--uci": ()}
    chosen = [flag for flag in sets if flag in sys.argv]
    if chosen:  # the learners on the development problems, a held-out set, or LP1/LP4 (--uci, leave-one-out)
        gen = generalisation_rows(problems=sets[chosen[0]], include_uci=chosen[0] == "--uci")
        _print_generalisation(gen)
        for r in summary_rows(gen):
            _print_row(r)
        if chosen[0] == "--uci" and (UCI / "lp4.data").is_file():
            from learning.features import FeatureExtractor

            X, y = _uci("lp4")
            for r in ensemble_export_rows(X, y, FeatureExtractor().names_, "LP4"):
                _print_row(r)
        return
    for r in run(quick=False):
        _print_row(r)


def _print_generalisation(gen: list[dict]) -> None:
    """The errors table (Markdown), the pooled row, and each problem's error at full and 80 % coverage."""
    keys = [k for k in gen[0] if k in LEARNERS]
    print("| problem | examples | classes | " + " | ".join(keys) + " | bagged ensemble rules |")
    print("|---" * (len(keys) + 4) + "|")
    for g in gen:
        print(f"| {g['problem']} | {g['n']} | {g['classes']} | " + " | ".join(str(g[k]) for k in keys)
              + f" | {g['ensemble rules']} |")
    print(f"| **pooled** | {sum(g['n'] for g in gen)} | | " + " | ".join(str(sum(g[k] for g in gen)) for k in keys)
          + " | |")
    print()
    ranked = [k for k in keys if f"{k} error@80%" in gen[0]]
    print("| problem | " + " | ".join(f"{k}: 100 % -> 80 %" for k in ranked) + " |")
    print("|---" * (len(ranked) + 1) + "|")
    for g in gen:
        print(f"| {g['problem']} | " + " | ".join(f"{100 * g[f'{k} error@100%']:.1f} % -> {100 * g[f'{k} error@80%']:.1f} %"
                                                for k in ranked) + " |")
    print()


def _print_row(r: dict) -> None:
    base = f"  | {r['baseline_name']}: {r['baseline']}  ratio {r.get('ratio', '-')}" if "baseline" in r else ""
    tgt = f"  [{r['target']}: {'ok' if r.get('ok') else 'NOT MET'}]" if "target" in r else ""
    print(f"{r['figure']:70s} {r['value']!s:>8} {r.get('unit', '')}{base}{tgt}  {r.get('note', '')}")


if __name__ == "__main__":
    main()
