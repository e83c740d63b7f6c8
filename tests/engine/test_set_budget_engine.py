"""The engine's load refuses a set of rule files past kb.clp.check_set's budget
of tokens (needs engine/clips/loading.py's safety_diagnostics to call check_set:
w11j-to-w11k-safety-diagnostics.patch)."""
from __future__ import annotations

import pytest

import kb.clp.sets as sets
from engine.clips import ClipsError, Engine


def _facts(name: str, n: int) -> str:
    return f"(deffacts {name} (zz-a " + "a " * n + "))\n"


def test_the_engine_refuses_the_set_and_keeps_its_rules(monkeypatch, tmp_path):
    a, b = tmp_path / "a.clp", tmp_path / "b.clp"
    a.write_text(_facts("zz-da", 100))
    b.write_text(_facts("zz-db", 100))
    monkeypatch.setattr(sets, "MAX_SET_TOKENS", 150)
    engine = Engine(trust=False, record=False)
    with pytest.raises(ClipsError) as err:
        engine.load_rules([a, b])
    assert [(d.path, d.code) for d in err.value.diagnostics] == [(str(b), "KB301")]
    engine.load_rules([a])   # alone it loads
    assert any(f["__template"] == "zz-a" for f in engine.facts())
