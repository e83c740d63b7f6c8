"""load_kb and check_paths: the built-in KB, and the bad-input corpus with exact file, line, code."""
from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from kb import FAMILIES, KBError, check_paths, check_report, load_kb
from kb.loader import builtin_root
from kb.readers import parse_literal

BAD = Path(__file__).parent / "bad"


def _triples(diags):
    return [(Path(d.path).name, d.line, d.code) for d in diags]


# ----------------------------------------------------------------- built-in KB


def test_builtin_kb_is_clean():
    assert check_paths([]) == []
    assert check_paths([builtin_root()]) == []


def test_taxonomy_families_and_levels(kb):
    tax = kb.taxonomy
    assert tax.roots() == list(FAMILIES)
    for node in tax:
        assert node.level == len(tax.ancestors(node.name))
        assert node.family == tax.path(node.name)[0]
    # the refinements the paper names exist under the right family
    for name, family in [("front-collision", "execution-failure"), ("collision-in-left-finger", "execution-failure"),
                         ("part-slightly-moved", "execution-failure"), ("unexpected-moving-object", "external-exception"),
                         ("feeder-empty", "external-exception"), ("ft-frozen", "system-fault"),
                         ("connection-lost", "system-fault"), ("gripper-does-not-close", "system-fault")]:
        assert tax[name].family == family
    assert set(tax.children("collision")) == {"collision-in-part", "collision-in-tool", "front-collision"}


def test_diagnosis_depth_follows_the_evidence(kb):
    tax = kb.taxonomy
    # "deviation detected" < "approach-ungrasp failure" < "front collision, part moved"
    assert tax["deviation-detected"].level < tax["approach-ungrasp-failure"].level < tax["front-collision"].level
    assert tax.match({"behavior": "failure"}) == ["deviation-detected"]
    assert tax.match({"behavior": "failure", "part_status": "moved", "failure_type": "collision",
                      "collision_type": "front"}) == ["front-collision", "part-moved"]
    # the Approach-Grasp vocabulary reaches the same node, and deeper ones
    assert tax.match({"behavior": "failure", "failure_type": "fr_collision"}) == ["front-collision"]
    assert tax.match({"behavior": "failure", "failure_type": "collision", "affected_body": "fingers",
                      "fingers_region": "both"}) == ["collision-in-both-fingers"]


def test_every_failure_label_maps_to_a_taxonomy_node(kb):
    for domain in kb.domains.values():
        for label in domain.labels:
            values = domain.decompose(label)
            hits = kb.taxonomy.match(values)
            if values["behavior"] == "normal":
                assert hits == [], (domain.name, label)   # normal behaviour is no error
            else:
                assert hits and all(kb.taxonomy[h].family == "execution-failure" for h in hits), (domain.name, label)


def test_causal_links_cross_families(kb):
    fam = {l.cause: kb.taxonomy[l.cause].family for l in kb.causal}
    effects = {(l.cause, l.effect) for l in kb.causal}
    assert ("unexpected-object", "collision") in effects
    assert ("misplaced-part", "obstruction") in effects
    assert {("collision-in-part", "part-moved"), ("collision-in-part", "part-lost")} <= effects
    assert ("part-slippage", "part-lost") in effects and ("gripper-fault", "part-lost") in effects
    assert set(fam.values()) == set(FAMILIES)
    moved = next(l for l in kb.causal if (l.cause, l.effect) == ("collision-in-part", "part-moved"))
    # Clamping holds in every nominal transfer, so it is no evidence for the link (see
    # test_causal_evidence.py); a gripper closed on nothing or open rules the link out.
    assert moved.supports == []
    assert sorted(str(e) for e in moved.excludes) == ["gripper-state=closed", "gripper-state=open"]
    dropout = next(l for l in kb.causal if (l.cause, l.effect) == ("ft-dropout", "deviation-detected"))
    assert dropout.inherit is False and moved.inherit is True
    assert moved.path.endswith("causal.yaml") and moved.line > 1


def test_operators_three_levels_and_recovery(kb):
    ops = kb.operators
    assert {o.level for o in ops.values()} == {1, 2, 3}
    assert ops["pick-and-place"].children == ["pick", "place"]
    for name in ("move", "approach-grasp", "grasp", "depart", "transfer", "approach-ungrasp", "ungrasp",
                 "peg-into-hole", "exchange-tool", "feed-part"):
        assert ops[name].is_primitive
    assert ops["grasp"].intended_effects == [("holding", "?robot", "?part")]
    assert [str(e) for e in ops["grasp"].sensors] == ["gripper-state=clamping"]
    assert ops["transfer"].recovery[0] == "regrasp-after-calibration"
    assert ops["approach-ungrasp"].profile == "approach-ungrasp"
    assert set(kb.strategies) == {"regrasp-after-calibration", "repick-from-feeder", "retract-wait-retry",
                                  "retract-ask-operator", "exchange-tool", "wait-for-feeder", "ask-operator"}
    assert kb.strategies["regrasp-after-calibration"].handles == ["part-moved"]


def test_kb_lists_rule_files_in_name_order(kb):
    assert kb.rule_files == sorted(kb.rule_files)
    assert all(p.suffix == ".clp" for p in kb.rule_files + kb.learned_files)


def test_literals():
    assert parse_literal("(at ?r ?p)") == ("at", "?r", "?p")
    assert parse_literal("(not (holding ?r ?p))") == ("not", "holding", "?r", "?p")
    for bad in ("at ?r", "(?r at)", "()", "(not holding)", "(a (b))"):
        with pytest.raises(ValueError):
            parse_literal(bad)


# ----------------------------------------------------------------- bad corpus
def test_taxonomy_cycle():
    assert _triples(check_paths([BAD / "taxonomy" / "cycle.yaml"])) == [("cycle.yaml", 5, "KB202")]


def test_taxonomy_roots_parents_levels_attributes():
    assert _triples(check_paths([BAD / "taxonomy" / "roots.yaml"])) == [
        ("roots.yaml", 2, "KB203"),    # no external-exception root
        ("roots.yaml", 4, "KB203"),    # stray-root
        ("roots.yaml", 6, "KB201"),    # unknown parent 'execution-failur'
        ("roots.yaml", 11, "KB204"),   # level 2 at depth 1
        ("roots.yaml", 13, "KB205"),   # failure_type 'obstuction'
    ]


def test_taxonomy_schema():
    diags = check_paths([BAD / "taxonomy" / "schema.yaml"])
    assert _triples(diags) == [("schema.yaml", 3, "KB101"), ("schema.yaml", 4, "KB102"), ("schema.yaml", 9, "KB103")]
    assert "unknown key 'colour'" in diags[2].message


def test_references_of_a_kb_root():
    diags = check_paths([BAD / "kb-refs"])
    got = _triples(diags)
    assert got == [
        ("causal.yaml", 6, "KB220"), ("causal.yaml", 7, "KB220"), ("causal.yaml", 12, "KB105"),
        ("causal.yaml", 14, "KB101"), ("causal.yaml", 14, "KB221"), ("causal.yaml", 14, "KB222"),
        ("causal.yaml", 16, "KB223"), ("causal.yaml", 20, "KB224"), ("causal.yaml", 25, "KB225"),
        ("operators.yaml", 4, "KB232"), ("operators.yaml", 5, "KB233"),
        ("operators.yaml", 13, "KB234"), ("operators.yaml", 13, "KB235"), ("operators.yaml", 13, "KB235"),
        ("operators.yaml", 15, "KB222"), ("operators.yaml", 16, "KB231"),
        ("operators.yaml", 17, "KB230"), ("operators.yaml", 17, "KB237"),
        ("operators.yaml", 20, "KB101"), ("operators.yaml", 21, "KB238"), ("operators.yaml", 26, "KB230"),
        ("operators.yaml", 27, "KB237"), ("operators.yaml", 51, "KB236"),
    ]
    msgs = {(Path(d.path).name, d.line, d.code): d.message for d in diags}
    assert "quote it" in msgs[("operators.yaml", 20, "KB101")]
    assert "'colision'" in msgs[("causal.yaml", 7, "KB220")]


def test_load_kb_raises_every_problem_at_once():
    with pytest.raises(KBError) as info:
        load_kb(BAD / "kb-refs")
    assert len(info.value.diagnostics) == len(check_paths([BAD / "kb-refs"]))
    assert str(info.value).splitlines()[0].startswith(str(BAD / "kb-refs" / "causal.yaml") + ":6: [KB220]")


def test_missing_kb_files_and_paths(tmp_path):
    (tmp_path / "taxonomy.yaml").write_text((builtin_root() / "taxonomy.yaml").read_text())
    with pytest.raises(KBError) as info:
        load_kb(tmp_path)
    assert sorted((Path(d.path).name, d.code) for d in info.value.diagnostics) == [
        ("causal.yaml", "KB240"), ("operators.yaml", "KB240")]
    assert _triples(check_paths([tmp_path / "nope"])) == [("nope", None, "KB240")]


def test_a_copy_of_the_builtin_kb_with_one_typo(tmp_path):
    """What a user does: copy the KB, edit it, check it."""
    root = tmp_path / "kb"
    shutil.copytree(builtin_root(), root, ignore=shutil.ignore_patterns("*.py", "__pycache__"))
    assert load_kb(root).root == root
    text = (root / "causal.yaml").read_text()
    line = next(i for i, l in enumerate(text.splitlines(), 1) if "effect: part-lost" in l)
    (root / "causal.yaml").write_text(text.replace("effect: part-lost", "effect: part-lots", 1))
    assert _triples(check_paths([root])) == [("causal.yaml", line, "KB220")]
    # the single file checked alone resolves references against its siblings
    assert _triples(check_paths([root / "causal.yaml"])) == [("causal.yaml", line, "KB220")]


def test_yaml_syntax_error_in_a_kb_file(tmp_path):
    root = tmp_path / "kb"
    shutil.copytree(builtin_root(), root, ignore=shutil.ignore_patterns("*.py", "__pycache__"))
    text = (root / "operators.yaml").read_text().splitlines()
    n = next(i for i, l in enumerate(text) if l.startswith("  pick:"))
    text[n + 1] = "    level: [1"
    (root / "operators.yaml").write_text("\n".join(text) + "\n")
    diags = check_paths([root])
    assert [(Path(d.path).name, d.code) for d in diags] == [("operators.yaml", "KB100")]
    assert diags[0].line in (n + 2, n + 3)


def test_folder_of_mixed_files_and_report(tmp_path):
    (tmp_path / "rules.clp").write_text('(defrule r => (half 2))\n')
    (tmp_path / "lib.clp").write_text('(deffunction half (?x) (/ ?x 2))\n')
    (tmp_path / "plan.yaml").write_text("steps: [a, b\n")
    (tmp_path / "notes.txt").write_text("ignored in a folder\n")
    report = check_report([tmp_path])
    assert _triples(report.diagnostics) == [("plan.yaml", 1, "KB100")]
    assert len(report.clp_files) == 2 and len(report.yaml_files) == 1
    assert _triples(check_paths([tmp_path / "notes.txt"])) == [("notes.txt", None, "KB242")]


def test_causal_link_inherit_must_be_a_boolean(tmp_path):
    root = tmp_path / "kb"
    shutil.copytree(builtin_root(), root)
    text = (root / "causal.yaml").read_text()
    line = text.splitlines().index("    inherit: false") + 1
    (root / "causal.yaml").write_text(text.replace("    inherit: false", "    inherit: sometimes", 1))
    assert ("causal.yaml", line, "KB101") in _triples(check_paths([root]))


def test_huge_and_special_files_are_refused_unread(tmp_path):
    """A runaway export or a link to a device must not fill the memory or hang the check."""
    import os

    from kb.loader import MAX_CLP_BYTES
    from kb.yamlio import MAX_BYTES
    big_yaml, big_clp = tmp_path / "taxonomy.yaml", tmp_path / "big.clp"
    for p, limit in ((big_yaml, MAX_BYTES), (big_clp, MAX_CLP_BYTES)):
        with open(p, "wb") as f:
            f.truncate(limit + 1)   # sparse: no disk used, nothing worth reading
    fifo = tmp_path / "pipe.clp"
    os.mkfifo(fifo)                 # reading it would block for ever
    diags = check_paths([big_yaml, big_clp, fifo])
    assert sorted(_triples(diags)) == [("big.clp", None, "KB307"), ("pipe.clp", None, "KB307"),
                                       ("taxonomy.yaml", None, "KB100")]
    assert all("too large" in d.message or "regular file" in d.message for d in diags)


def test_a_nan_weight_is_refused(tmp_path):
    root = tmp_path / "kb"
    shutil.copytree(builtin_root(), root, ignore=shutil.ignore_patterns("*.py", "__pycache__"))
    text = (root / "causal.yaml").read_text()
    line = text.splitlines().index("    weight: 0.6") + 1
    (root / "causal.yaml").write_text(text.replace("    weight: 0.6", "    weight: .nan", 1))
    with pytest.raises(KBError) as info:
        load_kb(root)
    assert _triples(info.value.diagnostics) == [("causal.yaml", line, "KB105")]


def test_yaml_reached_through_a_linked_folder_or_a_hard_link_is_refused_unread(tmp_path):
    """A KB's domains/ linked to a folder outside it, or a YAML file with a second
    name outside it, once had its content shown in the diagnostics."""
    import os
    import subprocess
    import sys

    outside = tmp_path / "outside"
    outside.mkdir()
    (outside / "secret.yaml").write_text("SECRET-LINE: hunter2\n")
    (outside / "hl.yaml").write_text("HARDLINK-SECRET: hunter3\n")
    for name, link in (("linked", "domains"), ("hard", "sensors.yaml")):
        kb = tmp_path / name
        kb.mkdir()
        for f in ("taxonomy.yaml", "causal.yaml", "operators.yaml"):
            shutil.copy(builtin_root() / f, kb / f)
        if link == "domains":
            shutil.copytree(builtin_root() / "domains", outside / "domains")
            (kb / "domains").symlink_to(outside)
        else:
            os.link(outside / "hl.yaml", kb / "sensors.yaml")
        res = subprocess.run([sys.executable, "-m", "engine", "kb", "check", str(kb)], capture_output=True,
                             text=True, timeout=120)
        assert res.returncode == 1, res.stdout
        assert "[KB100]" in res.stderr and "refused unread" in res.stderr, res.stderr
        assert "hunter" not in res.stderr + res.stdout and "SECRET" not in res.stderr + res.stdout
