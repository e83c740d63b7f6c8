"""Condis(members=...): one tree or a vote of bagged trees, chosen inside fit on the training examples only."""
from __future__ import annotations

import numpy as np
import pytest

from learning.condis import AUTO_MEMBERS, MIN_BAGGED, Condis
from learning.evaluate import cross_validate, fold_ids
from learning.export import export_rules
from learning.features import FeatureExtractor
from learning.synthetic import make_traces

pytest.importorskip("engine.clips")
from engine.learned_rules import classify  # noqa: E402


@pytest.fixture(scope="module")
def traces():
    T, y = make_traces(160, seed=4, noise=9.0)
    fx = FeatureExtractor()
    return fx.transform(T), np.asarray(y), fx.transform(make_traces(40, seed=8, noise=9.0)[0]), fx.names_


def test_auto_answers_by_a_vote_from_enough_examples_and_says_so(traces):
    X, y, _, names = traces
    m = Condis(feature_names=names).fit(X, y)
    c = m.members_choice_
    assert c["members"] == AUTO_MEMBERS and c["n_examples"] == len(y) and c["chosen"] == "vote"
    assert m.members_ == AUTO_MEMBERS and m.ensemble_ is not None
    assert c["oob_errors"] == round(float(m.ensemble_.oob_errors_), 1)
    assert "out-of-bag errors" in m.settings_text() and m.settings()["members"] == m.members_
    # the one tree beside the vote is grown with the members' settings, not searched for
    assert m.search_ is None and m.settings()["transform_features"] == "midpoints"
    # too few examples to bag: the one tree, its settings chosen by the inner search
    few = Condis(feature_names=names).fit(X[:MIN_BAGGED - 1], y[:MIN_BAGGED - 1])
    assert few.members_ == 1 and few.ensemble_ is None and few.members_choice_ is None
    assert few.search_ is not None


def test_a_chosen_vote_answers_and_its_rule_file_decides_as_predict(traces, tmp_path):
    X, y, X2, names = traces
    m = Condis(feature_names=names, members=6).fit(X, y)
    assert m.members_ == 6 and m.members_choice_ is None
    assert list(m.predict(X2)) == list(m.ensemble_.predict(X2))
    assert m.statistics()["members"] == 6
    clp = tmp_path / "learned-toy.clp"
    text = export_rules(m, "toy", names)
    clp.write_text(text)
    assert "(defrule learned-toy-tally" in text and "Condis(members=6)" in text
    for rows in (X, X2):   # training examples and examples never seen
        got = classify([clp], rows, names)
        assert [g["attributes"]["class"] for g in got] == list(m.predict(rows))
    assert m.export_text(names).count("⇒ vote") == m.statistics()["rules"]


def test_one_member_or_a_given_setting_grows_one_tree(traces):
    X, y, _, _ = traces
    for m in (Condis(members=1).fit(X, y), Condis(stop="R1.2").fit(X, y)):
        assert m.members_ == 1 and m.ensemble_ is None and m.members_choice_ is None
        assert list(m.predict(X)) == list(m.classes_[[m._leaf_class[i] for i in m.apply(X)]])
    with pytest.raises(ValueError, match="members"):
        Condis(members=0).fit(X, y)
    with pytest.raises(ValueError, match="members"):
        Condis(members="many").fit(X, y)


def test_the_members_choice_does_not_see_a_label_leak_in_the_held_out_fold(traces):
    """Fold 0's examples get a feature that gives their class away; in the training folds it is
    noise. Fold 0's choice between tree and vote (and every figure of it) is the one made without
    the leak."""
    X, y, _, _ = traces
    rng = np.random.default_rng(2)
    ids = fold_ids(len(y), 5, 0)
    held = ids == 0
    clean = np.c_[X, rng.normal(size=len(y))]
    leaky = clean.copy()
    leaky[held, -1] = 10.0 * np.unique(y, return_inverse=True)[1][held]
    a = Condis().fit(clean[~held], y[~held])
    b = Condis().fit(leaky[~held], y[~held])
    assert a.members_choice_ == b.members_choice_ and a.members_choice_ is not None
    a5 = cross_validate(Condis(), clean, y, folds=5)
    b5 = cross_validate(Condis(), leaky, y, folds=5)
    assert a5.fold_settings[0] == b5.fold_settings[0]
    # with the leak in the training examples the figures change: the choice sees what it is given
    assert Condis().fit(leaky, y).members_choice_ != Condis().fit(clean, y).members_choice_
