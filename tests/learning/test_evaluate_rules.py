"""`cellsup evaluate --rules FILE.clp DATA`: rules scored on data they were not learned from, through CLIPS."""
from __future__ import annotations

import json
import subprocess
import sys
from importlib.resources import files

import numpy as np
import pytest

from learning.condis import Condis
from learning.dataset import Dataset
from learning.formats import write_uci
from learning.features import FeatureExtractor
from learning.store import Example, ExampleStore
from learning.synthetic import make_traces

pytest.importorskip("engine.clips")
from engine.learned_rules import classify, score  # noqa: E402


def _cellsup(*args):
    return subprocess.run([sys.executable, "-m", "engine", *args], capture_output=True, text=True, timeout=120)


@pytest.fixture(scope="module")
def two_sets(tmp_path_factory):
    d = tmp_path_factory.mktemp("rules")
    T1, y1 = make_traces(120, seed=3, noise=4.0)
    T2, y2 = make_traces(80, seed=4, noise=4.0)
    train, new = d / "train.data", d / "new.data"
    write_uci(Dataset(np.round(T1), list(y1)), train)
    write_uci(Dataset(np.round(T2), list(y2)), new)
    return d, train, new, (T2, y2)


def test_rules_learned_on_one_set_are_scored_on_another(two_sets):
    d, train, new, (T2, y2) = two_sets
    clp = d / "learned-toy.clp"
    assert _cellsup("learn", str(train), "--out", str(clp)).returncode == 0
    r = _cellsup("evaluate", "--rules", str(clp), str(new), "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    # the same errors as the model's own predictions on the new set (the rules are the model)
    from learning.formats import read_uci

    ds = read_uci(train)
    fx = FeatureExtractor()
    model = Condis().fit(fx.transform(ds.traces), ds.labels)
    X2 = fx.transform(np.round(T2))
    assert out["n_errors"] == int((model.predict(X2) != np.asarray(y2)).sum())
    assert out["n_examples"] == 80 and out["attributes"] == ["class"] and out["n_unclassified"] == 0
    text = _cellsup("evaluate", "--rules", str(clp), str(new)).stdout
    assert f"({out['n_errors']}/80)" in text and "attribute value" in text


def test_shipped_rules_are_scored_on_a_store_of_their_operation(tmp_path):
    """The built-in learned rules, scoped to their operation, on simulated-looking examples of a store."""
    clp = files("kb") / "learned" / "learned-approach-ungrasp.clp"
    rng = np.random.default_rng(0)
    db = tmp_path / "ex.db"
    with ExampleStore(db) as store:
        for i in range(6):
            w = rng.normal(scale=5.0, size=(15, 6))
            store.add(Example("approach-ungrasp", "normal", {"behavior": "normal", "part_status": "ok"}, w, None))
    r = _cellsup("evaluate", "--rules", str(clp), str(db), "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["n_examples"] == 6 and "behavior" in out["attributes"]
    # what the rules concluded is what CLIPS concludes for the same features
    X = FeatureExtractor().transform(ExampleStore(db).dataset().traces)
    got = classify([clp], X, FeatureExtractor().names_)
    wrong = sum(g["attributes"].get("behavior") != "normal" or g["attributes"].get("part_status") != "ok"
                for g in got)
    assert out["n_errors"] == wrong


def test_rules_testing_a_feature_the_data_lacks_are_refused_at_their_line(two_sets, tmp_path):
    d, train, new, _ = two_sets
    clp = tmp_path / "learned-odd.clp"
    X = np.r_[np.zeros((5, 1)), np.ones((5, 1))]
    from learning.export import export_rules

    clp.write_text(export_rules(Condis(stop="R1.1").fit(X, ["a"] * 5 + ["b"] * 5), "odd", ["mean_Qz_1of3"]))
    r = _cellsup("evaluate", "--rules", str(clp), str(new))
    assert r.returncode == 1 and "Traceback" not in r.stderr
    line = next(i for i, t in enumerate(clp.read_text().splitlines(), 1) if "mean_Qz_1of3" in t and "(feature" in t)
    assert f"{clp}:{line}: [LD121]" in r.stderr
    with pytest.raises(Exception) as e:
        score([clp], np.zeros((2, 30)), FeatureExtractor().names_, labels=["a", "b"])
    assert getattr(e.value, "code", None) == "LD121"


def test_a_domain_that_does_not_fit_the_data_is_refused_at_the_spec_line(tmp_path):
    db = tmp_path / "transfer.db"
    rng = np.random.default_rng(1)
    with ExampleStore(db) as store:
        for i in range(4):
            store.add(Example("transfer", "collision", {"behavior": "failure", "failure_type": "collision",
                                                       "affected_body": "fingers"}, rng.normal(size=(15, 6)), None))
    spec = files("kb") / "domains" / "approach-ungrasp.yaml"
    attr_line = next(i for i, t in enumerate(spec.read_text().splitlines(), 1) if t.startswith("attributes:"))
    for cmd in (["evaluate", str(db), "--spec", "approach-ungrasp", "--folds", "2"],
                ["learn", str(db), "--spec", "approach-ungrasp", "--out", str(tmp_path / "x.clp")]):
        r = _cellsup(*cmd)
        assert r.returncode == 1 and "Traceback" not in r.stderr
        assert f"approach-ungrasp.yaml:{attr_line}: [LD111]" in r.stderr and "affected_body" in r.stderr
    assert not (tmp_path / "x.clp").exists()
    # a label the label map does not know, on an example without attribute values
    data = tmp_path / "odd.data"
    write_uci(Dataset(rng.normal(size=(4, 15, 6)).round(), ["normal", "normal", "wobble", "wobble"]), data)
    r = _cellsup("evaluate", str(data), "--spec", "approach-ungrasp", "--folds", "2")
    map_line = next(i for i, t in enumerate(spec.read_text().splitlines(), 1) if t.startswith("label_map:"))
    assert r.returncode == 1 and f"approach-ungrasp.yaml:{map_line}: [LD111]" in r.stderr and "wobble" in r.stderr
