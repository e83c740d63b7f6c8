"""CONDIS: the inductive learning kit of §IV-B, with its six pluggable rules.

A decision-tree inducer (Cheng et al.'s four rules plus the two CONDIS adds):

========  ===============================  =========================================
rule      parameter                        implementations
========  ===============================  =========================================
R1 stop   ``stop``                         ``"R1.1"`` pure node or no feature left;
                                           ``"R1.2"`` R1.1 or the chi-square test of
                                           independence does not show the best
                                           feature relevant (see below); a callable
                                           ``stop(X_node, Y_node) -> bool``
R2        ``classify``                     None: majority class (ties: the parent's
                                           majority); a callable ``counts -> index``
R3        ``select``, ``feature_cost``     ``"entropy"``: ID3 information gain,
                                           divided by the feature's cost when
                                           costs are given; a callable
                                           ``(table, feature) -> score``
R4        ``partition``                    ``"multiway"``: one branch per
                                           qualitative value, a feature used once
                                           per path (ID3, the paper);
                                           ``"binary"``: the best single cut among
                                           the qualitative values' bounds, a
                                           feature may be tested again below
R5        ``transform_features``           ``"R5.1"`` equal width / Sturges;
                                           ``"R5.2"`` class-interval method
                                           (Fig. 12), recomputed at every node;
                                           a callable ``(X, y, n_classes) -> cuts``
R6 init   ``init``                         None, or a callable ``X -> X``
                                           applied before induction and before
                                           every predict (e.g. a feature
                                           extractor's ``transform`` on raw traces)
========  ===============================  =========================================

Reading of R1.2. The paper stops "if the chi-square test ... returns a
confidence on the irrelevance of the best feature higher than 97.5%". Read
literally (stop when the p-value exceeds 0.975) the test almost never fires
(measured: never on LP1/LP4), while the paper's Table I shows R1.2 cutting
the decisions from 45 to 29. We implement the working reading, usual
chi-square pre-pruning: **stop unless the test is at least 97.5 % confident
that the feature is relevant**, i.e. stop when ``p > 1 − confidence`` =
0.025 (``irrelevance="relevance"``, the default). ``irrelevance="literal"``
gives the literal reading (stop when ``p > confidence``).

Discrete features (``discrete_features``: column indices) are not
transformed; they branch on each value seen in training.

By default (``"auto"``) R1, R5 and R4 are chosen on each training set by an
inner cross-validation (:mod:`learning.tune`), among R5.1 and midpoints cuts,
binary partition. Then ``members="auto"`` (with all three ``"auto"``; a tree
setting given grows the one tree asked for) answers by a vote of
:data:`AUTO_MEMBERS` bagged trees (:class:`~learning.ensemble.RuleEnsemble`,
R1.1: grown out, midpoint cuts, a random √f of the features at each node,
each member's vote weighed by how far the example lies from its cuts)
whenever there are :data:`MIN_BAGGED` training examples or more and no rule of
the user's own (``init``, ``classify``, costs, discrete features, a depth limit)
to honour; below that, by the one tree. The vote's out-of-bag errors are kept
in ``members_choice_``. (Weighing the vote's out-of-bag errors against the
tree's cross-validated errors was tried and dropped: out of bag, each example
is voted on by about a third of the members, so the figure is pessimistic for
the vote, and the choice kept the tree where the vote was better; on the 36
development problems 780 errors against 689 for always taking a vote of 10.
Grown-out members made 621 errors there, members stopped by R1.2 at 97.5 % 634.)
``members=1`` always grows one tree, ``members=N`` always the vote of N
(its members grown with the settings given, else those above).

>>> import numpy as np
>>> rng = np.random.default_rng(0)
>>> X = rng.normal(size=(60, 3)); y = np.where(X[:, 1] > 0.2, "collision", "normal")
>>> clf = Condis(members=1).fit(X, y)
>>> clf.score(X, y)
1.0
>>> clf.tree_.feature, clf.statistics()["decisions"]
(1, 1)
>>> vote = Condis().fit(X, y)
>>> vote.members_, vote.score(X, y)
(25, 1.0)
"""
from __future__ import annotations

import numpy as np

from learning.discretize import DEFAULT_SIGNIFICANCE
from learning.ensemble import RuleEnsemble
from learning.learner import CondisTree, Rule, _check_X
from learning.tune import AUTO

__all__ = ["AUTO_MEMBERS", "Condis", "Rule"]

#: the members of the vote ``members="auto"`` answers by
AUTO_MEMBERS = 25
#: below this many training examples ``members="auto"`` grows one tree (too few to bag)
MIN_BAGGED = 20


class Condis(CondisTree):
    """Flat decision-tree learner with the pluggable rules R1–R6 (see the module docstring), that
    may answer by a vote of bagged trees (``members``).

    Learned attributes: ``tree_`` (the root :class:`~learning.Node` of the one tree),
    ``classes_``, ``n_features_in_``, ``feature_names_in_`` (when ``feature_names`` is given
    or ``X`` is a DataFrame); ``members_`` (1, or the size of the vote), ``ensemble_``
    (the :class:`~learning.ensemble.RuleEnsemble` that answers, or None) and ``members_choice_``
    (what ``members="auto"`` weighed: the vote's out-of-bag errors, the tree's errors).
    """

    _param_names = CondisTree._param_names + ("members",)

    def __init__(self, stop=AUTO, transform_features=AUTO, partition: str = AUTO, select="entropy",
                 confidence: float = 0.975, irrelevance: str = "relevance", significance: float = DEFAULT_SIGNIFICANCE,
                 feature_cost=None, discrete_features=None, classify=None, init=None, min_split: int = 2,
                 max_depth: int | None = None, feature_names=None, attribute: str = "class", inner_folds: int = 4,
                 random_state: int = 0, members: int | str = AUTO):
        super().__init__(stop=stop, transform_features=transform_features, partition=partition, select=select,
                         confidence=confidence, irrelevance=irrelevance,
                         significance=significance,
                         feature_cost=feature_cost, discrete_features=discrete_features, classify=classify,
                         init=init, min_split=min_split, max_depth=max_depth, feature_names=feature_names,
                         attribute=attribute, inner_folds=inner_folds, random_state=random_state)
        self.members = members

    def _members_asked(self) -> int | str:
        m = self.members
        if m == AUTO:
            return m
        if isinstance(m, bool) or not isinstance(m, (int, np.integer)) or m < 1:
            raise ValueError(f"members must be 'auto' or an integer >= 1, got {m!r}")
        return int(m)

    def _can_bag(self) -> bool:
        """The vote's members are plain trees: none of the user's own rules or costs to honour."""
        return (self.init is None and self.feature_cost is None and self.discrete_features is None
                and self.classify is None and self.select == "entropy" and self.max_depth is None)

    def fit(self, X, y):
        """Grow the tree on ``X`` (n, f) and class labels ``y`` (n,), and the vote where
        ``members`` asks for it (see the module docstring). Returns self."""
        asked = self._members_asked()
        if asked == AUTO and not (self.stop == self.transform_features == self.partition == AUTO):
            asked = 1  # a setting of the tree given: the tree the user asked for
        n = len(X) if hasattr(X, "__len__") else 0  # the examples (checked by the tree's fit)
        voting = asked != 1 and not (asked == AUTO and (not self._can_bag() or n < MIN_BAGGED))
        # the members' settings: those the user gave, else R1.1 (grown out), midpoints, binary
        given = {k: v for k, v in (("stop", self.stop), ("transform_features", self.transform_features),
                                   ("partition", self.partition)) if v != AUTO}
        member = {"stop": "R1.1", "confidence": float(self.confidence), "transform_features": "midpoints", "partition": "binary",
                  **given}
        # when the vote answers, the one tree beside it is grown with the members' settings (no search)
        self._fixed_tree = ((member["stop"], member["confidence"], member["transform_features"],
                             member["partition"]) if voting and asked == AUTO else None)
        try:
            super().fit(X, y)
        finally:
            self._fixed_tree = None
        self.ensemble_, self.members_, self.members_choice_ = None, 1, None
        if not voting:
            return self
        Xc = _check_X(self._prepare(X))
        n = Xc.shape[0]
        k = AUTO_MEMBERS if asked == AUTO else asked
        names = getattr(self, "feature_names_in_", None)
        vote = RuleEnsemble(n_estimators=k, method="bagging", max_features="sqrt", **member,
                            min_split=self.min_split, random_state=self.random_state,
                            feature_names=None if names is None else list(names), attribute=self.attribute)
        vote.fit(Xc, np.asarray(y).reshape(-1))
        if asked == AUTO:
            self.members_choice_ = {"members": k, "oob_errors": round(float(vote.oob_errors_), 1),
                                    "n_examples": n, "chosen": "vote"}
        self.ensemble_, self.members_ = vote, k
        return self

    # -- the vote answers when it was chosen
    def predict(self, X) -> np.ndarray:
        if getattr(self, "ensemble_", None) is None:
            return super().predict(X)
        return self.ensemble_.predict(self._checked(X))

    def predict_proba(self, X) -> np.ndarray:
        if getattr(self, "ensemble_", None) is None:
            return super().predict_proba(X)
        return self.ensemble_.predict_proba(self._checked(X))

    def prediction_confidence(self, X) -> np.ndarray:
        """The leaf's Laplace estimate (one tree) or the winner's share of the vote (see :class:`RuleEnsemble`)."""
        if getattr(self, "ensemble_", None) is None:
            return super().prediction_confidence(X)
        return self.ensemble_.prediction_confidence(self._checked(X))

    def _checked(self, X) -> np.ndarray:
        self._check_fitted()
        return _check_X(self._prepare(X), self.n_features_in_, type(self).__name__)

    def statistics(self) -> dict:
        """The tree's figures (Tables I, III, V), or the vote's (members, rules, decisions) when it answers."""
        if getattr(self, "ensemble_", None) is None:
            return super().statistics()
        return self.ensemble_.statistics()

    def settings(self) -> dict:
        out = super().settings()
        out["members"] = self.members_
        c = self.members_choice_
        if c is not None:
            out["members_chosen_by"] = (f"vote of {c['members']} ({MIN_BAGGED} examples or more): "
                                        f"{c['oob_errors']:g}/{c['n_examples']} out-of-bag errors")
        return out

    def settings_text(self) -> str:
        """The fitted settings in one line; with a vote, what it is and why it was chosen."""
        text = super().settings_text()
        s = self.settings()
        if self.members_ > 1:
            e = self.ensemble_
            stop = e.stop if e.stop != "R1.2" else f"R1.2 (confidence {e.confidence:g})"
            near = ", votes weighed by nearness to the cuts" if getattr(e, "near_", False) else ""
            text = (f"vote of {self.members_} bagged trees ({stop}, {e.transform_features}, {e.partition}, "
                    f"sqrt of the features per node{near}) instead of one tree ({text})")
        if "members_chosen_by" in s:
            text += f"; {s['members_chosen_by']}"
        return text

    def export_text(self, feature_names=None) -> str:
        """The rules, one a line: the tree's leaves, or every member's leaves and their votes."""
        if getattr(self, "ensemble_", None) is None:
            return super().export_text(feature_names)
        lines = []
        for v in self.ensemble_.votes(feature_names):
            lhs = " ∧ ".join(f"{f}(x, {Rule._interval(lo, hi)})" for f, (lo, hi) in v.conditions.items()) or "true"
            votes = ", ".join(f"{c} {w}" for c, w in v.weights.items())
            lines.append(f"m{v.member}.{v.leaf}. ∀x: {lhs} ⇒ vote {votes}   [support {v.support}]")
        return "\n".join(lines)
