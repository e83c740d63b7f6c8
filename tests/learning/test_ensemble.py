"""Rule ensembles: CONDIS trees whose rules vote, exported as CLIPS rules that decide as predict does."""
from __future__ import annotations

from importlib.resources import files

import numpy as np
import pytest

from learning.ensemble import RuleEnsemble
from learning.export import export_ensemble
from learning.features import FeatureExtractor
from learning.synthetic import make_traces

pytest.importorskip("engine.clips")
from engine.learned_rules import classify  # noqa: E402


@pytest.fixture(scope="module")
def data():
    T, y = make_traces(150, seed=11, noise=7.0)
    fx = FeatureExtractor()
    X2 = fx.transform(make_traces(60, seed=12, noise=9.0)[0])
    return fx.transform(T), np.asarray(y), X2, fx.names_


@pytest.mark.parametrize("method,weighting", [("boosting", "nearness"), ("bagging", "nearness"),
                                              ("bagging", "shares")])
def test_ensemble_round_trips_through_clips(tmp_path, data, method, weighting):
    X, y, X2, names = data
    ens = RuleEnsemble(n_estimators=8, method=method, random_state=3, weighting=weighting).fit(X, y)
    clp = tmp_path / "learned-toy.clp"
    text = export_ensemble(ens, "toy", names)
    clp.write_text(text)
    for rows in (X, X2):   # training examples and examples never seen
        got = classify([clp], rows, names)
        assert [g["attributes"]["class"] for g in got] == list(ens.predict(rows))
        # every member votes once per episode (one leaf each), named and weighted
        tally = ens.tally(rows)
        for i, g in enumerate(got):
            assert sorted({v["member"] for v in g["votes"]}) == list(range(1, 9))
            summed = {}
            for v in g["votes"]:
                assert v["rule"].startswith(f"learned-toy-m{v['member']}-")
                summed[v["value"]] = summed.get(v["value"], 0) + v["weight"]
            # (a vote right on a member's cut weighs 0 with nearness weighting)
            assert {c: w for c, w in summed.items() if w} == {str(c): int(w) for c, w in zip(ens.classes_, tally[i])
                                                              if w}
    assert text.count("(defrule ") == ens.statistics()["rules"] + 1
    assert ("(bind ?near" in text) == (method == "bagging" and weighting == "nearness")


def test_a_bagged_members_vote_counts_less_near_its_cuts():
    """An example close to where the members cut is uncertain: their votes weigh less there."""
    rng = np.random.default_rng(1)
    X = rng.uniform(-1, 1, size=(200, 2))
    y = np.where(X[:, 0] > 0, "a", "b")
    ens = RuleEnsemble(n_estimators=15, method="bagging", random_state=0).fit(X, y)
    near, far = np.array([[0.03, 0.0]]), np.array([[0.9, 0.0]])
    assert ens.predict(near)[0] == ens.predict(far)[0] == "a"
    assert ens.tally(near).sum() < 0.5 * ens.tally(far).sum()
    # by plain shares, every member's vote weighs its leaf's share wherever the example lies
    flat = RuleEnsemble(n_estimators=15, method="bagging", random_state=0, weighting="shares").fit(X, y)
    assert flat.tally(near).sum() == flat.tally(far).sum() == 15 * 1000
    with pytest.raises(ValueError, match="weighting"):
        RuleEnsemble(method="bagging", weighting="distance").fit(X, y)
    with pytest.raises(ValueError, match="nearness"):
        RuleEnsemble(method="bagging", nearness=0).fit(X, y)


@pytest.mark.slow
def test_ensemble_with_a_label_map_asserts_attribute_values_and_hot_loads(tmp_path, data):
    from kb.domains import load_domain

    import kb as kbmod
    from engine.clips import Engine
    from engine.tutor import Trainer

    spec = load_domain(files("kb") / "domains" / "approach-grasp.yaml")
    X, y, X2, names = data
    ens = RuleEnsemble(n_estimators=6).fit(X, y)
    text = export_ensemble(ens, "approach-grasp", names, label_map=spec.label_map, operation="approach-grasp")
    clp = tmp_path / "learned-approach-grasp.clp"
    clp.write_text(text)
    got = classify([clp], X2, names)
    assert [g["attributes"] for g in got] == [dict(spec.label_map[c]) for c in ens.predict(X2)]
    assert all(g["rules"] == ["learned-approach-grasp-tally"] for g in got)
    # hot-loaded into the running engine with the whole knowledge base, as learned rules are
    k = kbmod.load_kb()
    eng = Engine(k)
    res = Trainer(k, eng, store=None, out_dir=tmp_path / "out").install("approach-grasp", text)
    assert res["loaded"], res
    assert "learned-approach-grasp-tally" in {r.name for r in eng.env.rules()}


def test_margin_and_votes():
    rng = np.random.default_rng(0)
    X = rng.normal(size=(120, 3))
    y = np.where(X[:, 0] > 0, "a", "b")
    ens = RuleEnsemble(n_estimators=10).fit(X, y)
    m = ens.margin(X)
    assert ((0 <= m) & (m <= 1)).all()
    far = np.array([[5.0, 0, 0], [-5.0, 0, 0]])
    assert (ens.margin(far) > 0.5).all() and m.mean() < ens.margin(far).mean()  # far from the boundary: agreement
    # abstention ranks by the winner's share of the vote: 1 unanimous, 1/classes at worst
    t = ens.tally(X)
    np.testing.assert_allclose(ens.prediction_confidence(X), t.max(axis=1) / t.sum(axis=1))
    assert (ens.prediction_confidence(far) > 0.75).all()
    assert ens.statistics()["members"] == 10 and len(ens.votes()) == ens.statistics()["rules"]
    with pytest.raises(ValueError):
        RuleEnsemble(method="stacking").fit(X, y)


@pytest.mark.slow
def test_explain_event_shows_which_rules_voted_for_what(tmp_path):
    """Learn an ensemble from the simulated cell's examples, supervise a run with it, explain the failure."""
    import json
    import re
    import subprocess
    import sys
    from pathlib import Path

    def cellsup(*args):
        r = subprocess.run([sys.executable, "-m", "engine", *args], capture_output=True, text=True, timeout=300,
                           cwd=tmp_path)
        assert r.returncode == 0, r.stderr
        return r.stdout

    plan = Path(__file__).resolve().parents[2] / "examples" / "plans" / "pick-and-place.yaml"
    cellsup("train", "approach-ungrasp", "--episodes", "40", "--seed", "1", "--store", "ex.db", "--json")
    cellsup("learn", "ex.db", "--ensemble", "boosting", "--members", "6", "--spec", "approach-ungrasp",
            "--out", "ens.clp")
    out = cellsup("run", str(plan), "--provoke", "object-still@approach-ungrasp", "--journal", "run.db",
                  "--rules", "ens.clp")
    event = re.search(r"cellsup explain --event (\d+)", out).group(1)
    text = cellsup("explain", "--event", event, "--journal", "run.db")
    assert "votes of the ensemble (6 rules" in text
    assert "by rule learned-approach-ungrasp-tally" in text
    ex = json.loads(cellsup("explain", "--event", event, "--journal", "run.db", "--json"))
    votes = ex["votes"]
    assert sorted(v["member"] for v in votes) == [1, 2, 3, 4, 5, 6]
    assert all(re.fullmatch(r"learned-approach-ungrasp-m\d+-\d+", v["rule"]) and v["weight"] > 0 for v in votes)
    # the tally's winner is the value with the largest summed weight
    summed = {}
    for v in votes:
        summed[v["value"]] = summed.get(v["value"], 0) + v["weight"]
    winner = max(summed, key=summed.get)
    tallied = {c["attribute"]: c["value"] for c in ex["classification"]
               if c["rule"] == "learned-approach-ungrasp-tally"}
    from kb.domains import load_domain
    from importlib.resources import files

    spec = load_domain(files("kb") / "domains" / "approach-ungrasp.yaml")
    assert tallied == dict(spec.label_map[winner])


def test_the_clips_tally_gives_as_error_one_minus_the_confidence(tmp_path, data):
    """The supervisor's abstention reads the tally's error: the same confidence as prediction_confidence."""
    from engine.clips import Engine
    from engine.learned_rules import _templates

    X, y, X2, names = data
    ens = RuleEnsemble(n_estimators=7, method="bagging", random_state=5).fit(X, y)
    clp = tmp_path / "learned-toy.clp"
    clp.write_text(export_ensemble(ens, "toy", names))
    eng = Engine(record=False)
    eng.load_rules([_templates(), clp])
    eng.assert_facts([("feature", {"episode": i, "name": n, "value": float(v)})
                      for i, row in enumerate(X2) for n, v in zip(names, row)])
    eng.run()
    error = {int(f["episode"]): float(f["error"]) for f in eng.facts("classification")}
    conf = ens.prediction_confidence(X2)
    assert len(error) == len(X2) and conf.min() < 1.0  # some votes split: the figure is not trivially 0
    np.testing.assert_allclose([1.0 - error[i] for i in range(len(X2))], conf, atol=1e-9)
    # and the supervisor's abstention trusts each tallied answer exactly that far
    from engine.supervisor.abstention import confidence

    facts = {int(f["episode"]): f for f in eng.facts("classification")}
    np.testing.assert_allclose([confidence(facts[i]) for i in range(len(X2))], conf, atol=1e-9)
