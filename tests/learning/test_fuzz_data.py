"""Property-based fuzzing of the UCI and paper-format readers (see ``tests/fuzz_inputs.py``)."""
from tests.fuzz_inputs import make_test

test_fuzz_uci = make_test("uci", 500)
test_fuzz_paper = make_test("paper", 500)
