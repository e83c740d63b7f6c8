"""Causal-link evidence must discriminate: no link of the built-in KB is
"supported" by a reading that also holds when nothing went wrong.

The nominal readings are derived from the KB itself, not written here: during
an operation, the readings its operator lists under ``sensors`` in
operators.yaml (a parameter such as ``tool-attached=?tool`` stands for any
tool); a sensor the operator does not name may read any value some operator
expects of it; a sensor no operator names reads its first value in
sensors.yaml (the convention that file documents).
"""
from __future__ import annotations


from engine.causal import CausalGraph, explain




def _named_values(kb, value: str, sensor: str) -> set[str]:
    if value.startswith("?"):
        return {v for v in kb.sensors[sensor] if v != "none"}
    return {value}


def nominal_states(kb) -> dict[str, dict[str, set[str]]]:
    """operator -> sensor -> the readings that are nominal while it runs."""
    anywhere: dict[str, set[str]] = {}
    for op in kb.operators.values():
        for e in op.sensors or []:
            anywhere.setdefault(e.sensor, set()).update(_named_values(kb, str(e.value), e.sensor))
    out = {}
    for name, op in kb.operators.items():
        state = {s: set(anywhere.get(s) or {vals[0]}) for s, vals in kb.sensors.items()}
        own: dict[str, set[str]] = {}
        for e in op.sensors or []:
            own.setdefault(e.sensor, set()).update(_named_values(kb, str(e.value), e.sensor))
        state.update(own)
        out[name] = state
    return out


def test_nominal_state_is_derived_from_the_kb(kb):
    states = nominal_states(kb)
    assert states["transfer"]["gripper-state"] == {"clamping"}
    assert states["approach-grasp"]["gripper-state"] == {"open"}
    assert states["transfer"]["jig-present"] == {"true"}
    assert states["transfer"]["ft-signal"] == {"ok"}


def test_no_link_is_supported_by_a_nominal_reading(kb):
    states = nominal_states(kb)
    bad = []
    for link in kb.causal:
        for op, state in states.items():
            # The link cannot apply where one of its excludes certainly holds.
            if any(state.get(e.sensor) == {str(e.value)} for e in link.excludes):
                continue
            for e in link.supports:
                if str(e.value) in state.get(e.sensor, set()):
                    bad.append(f"{link.cause} -> {link.effect} (line {link.line}): "
                               f"supports {e.sensor}={e.value}, nominal during {op}")
                    break
    assert not bad, "non-discriminating evidence:\n" + "\n".join(sorted(set(bad)))


def test_a_collision_with_no_discriminating_evidence_falls_back_on_the_priors(kb):
    """A carried part clamped during a transfer says nothing about the cause of a
    collision: the documented priors decide, and an unexpected object leads."""
    g = CausalGraph.from_kb(kb)
    nominal = {"gripper-state": "clamping", "jig-present": "true", "ft-signal": "ok", "controller": "ok"}
    for failure in ("collision", "front-collision", "obstruction"):
        exp = explain(g, failure, nominal)
        top = exp.chains[0]
        assert kb.taxonomy[top.root].parent in ("unexpected-object", "external-exception"), top.nodes
        assert top.root.startswith("unexpected-"), top.nodes
        assert all(l.status == "unknown" for l in top.links)
        mis = [c for c in exp.chains if c.root == "misplaced-part"]
        assert all(c.score < top.score for c in mis)
        assert all(l.status != "supported" for c in mis for l in c.links)

