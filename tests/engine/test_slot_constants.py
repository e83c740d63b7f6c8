"""The values of a template's slot that the loaded constructs can read
(``engine.clips.patterns.slot_constants``, which the diagnoser asks before it
asserts a deviation's features): a pattern's name is found after its
parenthesis over any blanks, and a mention that is no pattern means any
value. The search walks back from each mention instead of copying the text
before it, which made a rule mentioning the template many times quadratic."""
from __future__ import annotations

import clips

from engine.clips.loading import builtin_rule_files
from engine.clips.patterns import slot_constants


def _env(*constructs: str) -> clips.Environment:
    env = clips.Environment()
    env.load(str(next(f for f in builtin_rule_files() if f.name.startswith("00"))))
    for c in constructs:
        env.build(c)
    return env


def test_patterns_after_blanks_and_many_mentions_give_their_constants():
    body = " ".join(f"(assert (feature (episode 0) (name zz-v{i % 50}) (value 0)))" for i in range(2000))
    env = _env(f"(deffunction zz-f () {body} TRUE)",
               "(defrule zz-r (\n   feature (episode ?e) (name zz-other)) => )")
    assert slot_constants(env, "feature", "name") == frozenset({f"zz-v{i}" for i in range(50)} | {"zz-other"})


def test_a_mention_that_is_no_pattern_means_any_value():
    env = _env("(deffunction zz-f () (find-all-facts ((?f feature)) TRUE))")
    assert slot_constants(env, "feature", "name") is None
