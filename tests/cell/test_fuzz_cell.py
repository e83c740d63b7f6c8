"""Property-based fuzzing of the cell model loader (see ``tests/fuzz_inputs.py``)."""
from tests.fuzz_inputs import make_test

test_fuzz_cell_model = make_test("cell-model", 400)
