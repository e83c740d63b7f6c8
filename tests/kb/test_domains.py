"""Domain specifications: the paper's Tables II and IV, label maps for flat data, bad specs."""
from __future__ import annotations

from importlib.resources import files
from pathlib import Path

import pytest

from kb.domains import load_domain
from kb.errors import KBError

BAD = Path(__file__).parent / "bad" / "domains"
BUILTIN = files("kb") / "domains"


def _codes(path):
    with pytest.raises(KBError) as info:
        load_domain(path)
    return [(Path(d.path).name, d.line, d.code) for d in info.value.diagnostics]


def test_approach_ungrasp_is_table_ii():
    d = load_domain(BUILTIN / "approach-ungrasp.yaml")
    assert d.attributes == {
        "behavior": ["normal", "failure"],
        "part_status": ["ok", "moved", "lost"],
        "failure_type": ["collision", "obstruction"],
        "collision_type": ["part", "tool", "front"],
    }
    assert d.top_level == ["behavior", "part_status"]
    assert d.enabling == [("behavior", "failure", ["failure_type"]),
                          ("failure_type", "collision", ["collision_type"])]
    assert d.operation == "approach-ungrasp"
    assert (d.features.n_windows, d.features.slopes, d.features.monotonicity) == (3, True, True)


def test_approach_ungrasp_label_map_covers_paper_and_uci_classes():
    d = load_domain(BUILTIN / "approach-ungrasp.yaml")
    paper = ["normal", "collision_in_part_part_moved", "collision_in_part_part_lost", "collision_in_tool",
             "front_collision_part_moved", "front_collision_part_lost", "obstruction"]
    uci_lp4 = ["normal", "collision", "obstruction"]
    for label in paper + uci_lp4:
        values = d.decompose(label)
        # every value the label gives is one SKIL would ask for
        assert set(values) <= set(d.relevant_attributes(values))
    assert d.decompose("front_collision_part_lost") == {
        "behavior": "failure", "part_status": "lost", "failure_type": "collision", "collision_type": "front"}
    assert d.label_for({"behavior": "failure", "failure_type": "obstruction"}) == "obstruction"
    with pytest.raises(KeyError, match="no label 'fr_collision'"):
        d.decompose("fr_collision")


def test_approach_grasp_is_table_iv():
    d = load_domain(BUILTIN / "approach-grasp.yaml")
    # the paper: "10 attributes, 28 values and 8 enabling triples"
    assert len(d.attributes) == 10
    assert sum(len(v) for v in d.attributes.values()) == 28
    assert len(d.enabling) == 8
    assert d.top_level == ["behavior"]
    assert d.enabled("affected_body", "tool") == ["tool_region"]
    assert d.relevant_attributes({"behavior": "failure", "affected_body": "tool", "tool_region": "bottom"}) == [
        "behavior", "failure_type", "affected_body", "tool_region", "bottom_subregion"]
    for label in ("normal", "collision", "fr_collision", "obstruction"):  # UCI LP1 classes
        assert d.decompose(label)["behavior"] == ("normal" if label == "normal" else "failure")


def test_uci_labels_all_decompose(uci_dir):
    """Every class that occurs in the real UCI files has a decomposition."""
    for fname, domain in (("lp1.data", "approach-grasp"), ("lp4.data", "approach-ungrasp")):
        d = load_domain(BUILTIN / f"{domain}.yaml")
        labels = set()
        for line in (uci_dir / fname).read_text().splitlines():
            tok = line.strip()
            if tok and not tok[0].isdigit() and not tok.startswith("-"):
                labels.add(tok)
        assert labels, fname
        for label in labels:
            d.decompose(label)


def test_unknown_attributes_and_values_are_reported_each_with_its_line():
    assert _codes(BAD / "unknown-attribute.yaml") == [
        ("unknown-attribute.yaml", 5, "KB210"),   # top_level part_status
        ("unknown-attribute.yaml", 8, "KB210"),   # enabling 'behaviour'
        ("unknown-attribute.yaml", 9, "KB210"),   # enabling value 'failed'
        ("unknown-attribute.yaml", 12, "KB210"),  # label value 'colision'
    ]


def test_unreachable_attribute_and_irrelevant_label_value():
    assert _codes(BAD / "unreachable.yaml") == [
        ("unreachable.yaml", 5, "KB212"),
        ("unreachable.yaml", 10, "KB211"),
    ]


def test_schema_errors():
    assert _codes(BAD / "schema.yaml") == [
        ("schema.yaml", 3, "KB101"), ("schema.yaml", 4, "KB101"), ("schema.yaml", 6, "KB101"),
        ("schema.yaml", 8, "KB101"), ("schema.yaml", 9, "KB103"), ("schema.yaml", 10, "KB101"),
    ]


def test_syntax_error():
    assert _codes(BAD / "syntax.yaml") == [("syntax.yaml", 4, "KB100")]
