"""Property-based fuzzing of the plan and operator-answers loaders (see ``tests/fuzz_inputs.py``)."""
from tests.fuzz_inputs import feed, make_test

test_fuzz_plan = make_test("plan", 250)
test_fuzz_answers = make_test("answers", 400)


def test_deep_and_aliased_yaml_are_input_errors():
    assert feed("plan", "root: " + "[" * 600 + "]" * 600) == "PL100"
    assert feed("answers", "answers: " + "[" * 600 + "]" * 600) == "OP100"
