"""Property-based fuzzing of the UCI and paper-format readers (see ``tests/fuzz_inputs.py``)."""
import pytest

from tests.fuzz_inputs import make_test

test_fuzz_uci = pytest.mark.slow(make_test("uci", 500))
test_fuzz_paper = pytest.mark.slow(make_test("paper", 500))
