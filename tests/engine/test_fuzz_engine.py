"""Property-based fuzzing of the plan, operator-answers and campaign-mix loaders (see ``tests/fuzz_inputs.py``)."""
from tests.fuzz_inputs import feed, make_test

test_fuzz_plan = make_test("plan", 250)
test_fuzz_answers = make_test("answers", 400)
test_fuzz_mix = make_test("mix", 300)


def test_deep_and_aliased_yaml_are_input_errors():
    assert feed("plan", "root: " + "[" * 600 + "]" * 600) == "PL100"
    assert feed("answers", "answers: " + "[" * 600 + "]" * 600) == "OP100"
    assert feed("mix", "provoke: " + "[" * 600 + "]" * 600) == "CP100"


def test_a_recursive_alias_is_an_input_error():
    # a node that contains itself once made the plan walk recurse until Python gave up
    recursive = "plan: p\nroot: &r {id: a, operator: pick, children: [*r, *r]}\n"
    assert feed("plan", recursive) == "PL100"
    assert feed("answers", "answers: &a [*a]\n") == "OP100"
    assert feed("mix", "provoke: &a [*a]\n") == "CP100"
