"""Property-based fuzzing of the KB readers and the .clp safety check
(targets and strategies in ``tests/fuzz_inputs.py``): random and mutated
inputs give diagnostics or an InputError, never another exception or a hang."""
from tests.fuzz_inputs import feed, make_test

test_fuzz_taxonomy = make_test("taxonomy", 300)
test_fuzz_causal = make_test("causal", 250)
test_fuzz_operators = make_test("operators", 250)
test_fuzz_sensors = make_test("sensors", 200)
test_fuzz_domain = make_test("domain", 300)
test_fuzz_clp = make_test("clp", 600)


def test_the_contract_catches_a_reader_that_crashes(monkeypatch):
    """The harness itself can fail: a reader raising KeyError is reported, not swallowed."""
    import pytest

    import kb.readers

    def broken(*a, **k):
        raise KeyError("boom")

    monkeypatch.setattr(kb.readers, "read_sensors", broken)
    with pytest.raises(KeyError):
        feed("sensors", "sensors: {}\n")


def test_known_hostile_inputs_are_input_errors():
    bomb = "a: &a [x, x, x, x, x, x, x, x, x, x]\n" + "".join(
        f"{c}: &{c} [{', '.join(['*' + p] * 10)}]\n" for p, c in zip("abcdef", "bcdefg")) + \
        "nodes: [" + ", ".join(["*g"] * 10) + "]\n"
    assert feed("taxonomy", bomb) == "KB100"
    assert feed("taxonomy", "nodes: " + "[" * 400 + "]" * 400) == "KB100"
    assert feed("taxonomy", "nodes: &n {x: *n}\n") == "KB100"
    assert feed("clp", "(" * 5000 + ")" * 5000) == "ok"  # check_clp reports KB301, never raises
