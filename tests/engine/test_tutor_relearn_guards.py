"""Review of tutoring: an operator's answer becomes one example with the right labels, and
re-learning never stops a supervised run nor replaces working rules with worse ones.

Real parts: the KB, SKIL, the rule export, the CLIPS engine, SQLite stores in tmp_path,
and for the end-to-end case the `cellsup run` command on the simulated cell.
"""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np

from engine.clips import Engine
from engine.tutor import Trainer
from learning.store import ExampleStore

ROOT = Path(__file__).resolve().parents[2]
OP = "approach-ungrasp"
OBSTRUCTION = {"behavior": "failure", "failure_type": "obstruction"}


# The rules under test are the ones these tests learn or write; the KB's shipped
# kb/learned/ rules would classify the same deviations too (see the kb fixture, tests/conftest.py).
KB_LEARNED_RULES = False


def _window(rng, kind="normal"):
    w = rng.normal(0.0, 1.0, (15, 6))
    w[:, 2] += 20.0
    if kind == "obstruction":
        w[5:, 2] += np.linspace(40, 300, 10)
    return w


def _trained(kb, tmp_path, rng, out_dir=None, relearn_after=1):
    engine = Engine(kb)
    store = ExampleStore(tmp_path / "examples.db")
    trainer = Trainer(kb, engine, store, out_dir or tmp_path / "learned", relearn_after=relearn_after)
    for i in range(12):
        kind = "obstruction" if i % 2 else "normal"
        trainer.add_example(OP, kind, dict(OBSTRUCTION, part_status="ok") if i % 2 else
                            {"behavior": "normal", "part_status": "ok"}, _window(rng, kind), None, source="test")
    return engine, store, trainer


def test_a_classification_without_the_domains_attributes_adds_nothing(kb, tmp_path):
    # The operator calls a force deviation a system fault: no attribute of the operation's
    # domain. It used to be stored as label "operator" with no attributes, and re-learning
    # from it replaced the learned tree by a single leaf.
    rng = np.random.default_rng(5)
    engine, store, trainer = _trained(kb, tmp_path, rng)
    assert trainer.learn(OP)["loaded"]
    rules = {r for r in engine.rules() if r.startswith("learned-")}
    info = trainer.add_operator_example(OP, {}, _window(rng, "obstruction"), None, episode="e1")
    assert info["added"] is False and "attributes" in info["reason"]
    assert len(store.examples(OP)) == 12 and "relearned" not in info
    assert {r for r in engine.rules() if r.startswith("learned-")} == rules
    store.close()


def test_one_answer_is_one_example_with_the_domains_labels(kb, tmp_path):
    rng = np.random.default_rng(6)
    engine, store, trainer = _trained(kb, tmp_path, rng, relearn_after=0)
    info = trainer.add_operator_example(OP, dict(OBSTRUCTION, colour="red"), _window(rng, "obstruction"), None,
                                        episode="e7")
    ops = [e for e in store.examples(OP) if e.source == "operator"]
    assert len(ops) == 1 and ops[0].attributes == OBSTRUCTION and ops[0].label == "obstruction"
    assert ops[0].meta["episode"] == "e7" and info["dropped"] == {"colour": "red"}
    store.close()


def test_an_operation_without_a_domain_keeps_the_example_and_does_not_stop(kb, tmp_path):
    # depart has a nominal band but no classification domain: re-learning it raised
    # ValueError("Skil needs a domain spec") in the middle of the supervised run.
    rng = np.random.default_rng(7)
    engine = Engine(kb)
    with ExampleStore(tmp_path / "examples.db") as store:
        trainer = Trainer(kb, engine, store, tmp_path / "learned", relearn_after=1)
        info = trainer.add_operator_example("depart", {"behavior": "failure", "failure_type": "collision"},
                                            _window(rng, "obstruction"), None)
        assert info["added"] and "relearned" not in info and "domain" in info["not_learned"]
        assert [e.attributes for e in store.examples("depart")] == [{"behavior": "failure",
                                                                     "failure_type": "collision"}]
        assert not (tmp_path / "learned").exists()


def test_an_unwritable_learned_folder_keeps_the_old_rules_and_the_run_going(kb, tmp_path):
    rng = np.random.default_rng(8)
    blocker = tmp_path / "not-a-folder"
    blocker.write_text("a file where the learned folder should be")
    engine, store, trainer = _trained(kb, tmp_path, rng, out_dir=blocker / "learned")
    files = list(engine.files)
    info = trainer.add_operator_example(OP, OBSTRUCTION, _window(rng, "obstruction"), None)
    assert info["added"] and info["relearned"]["loaded"] is False
    assert "cannot write" in info["relearned"]["diagnostics"][0]
    assert list(engine.files) == files and OP not in trainer.models   # nothing claims to be running
    store.close()


def test_rules_that_could_not_be_loaded_do_not_replace_the_running_model(kb, tmp_path):
    rng = np.random.default_rng(9)
    engine, store, trainer = _trained(kb, tmp_path, rng)
    assert trainer.learn(OP)["loaded"]
    model, running = trainer.models[OP], (tmp_path / "learned" / f"learned-{OP}.clp").read_text()
    blocker = tmp_path / "blocker"
    blocker.write_text("")
    trainer.out_dir = blocker / "learned"
    trainer.add_example(OP, "obstruction", OBSTRUCTION, _window(rng, "obstruction"), None, source="test")
    r = trainer.learn(OP)
    assert r["loaded"] is False and trainer.models[OP] is model   # the demo plots what runs
    assert (tmp_path / "learned" / f"learned-{OP}.clp").read_text() == running
    store.close()


def test_cli_run_where_the_operator_classifies_a_depart_failure(tmp_path):
    answers = tmp_path / "answers.yaml"
    answers.write_text("answers:\n  - when: {kind: classify}\n    classification: [collision]\n"
                       "    recovery: retract-wait-retry\n  - {when: {kind: clear}, confirm: true}\n")
    store = tmp_path / "s.db"
    r = subprocess.run([sys.executable, "-m", "engine", "run", str(ROOT / "examples/plans/pick-and-place.yaml"),
                        "--provoke", "object-still@depart-feeder", "--operator", str(answers), "--store", str(store),
                        "--relearn-after", "1", "--nominal-runs", "3", "--journal", str(tmp_path / "j.db"),
                        "--learned-dir", str(tmp_path / "learned")],
                       capture_output=True, text=True, timeout=180, cwd=str(tmp_path))
    assert r.returncode == 0 and "Traceback" not in r.stderr, r.stderr[-2000:]
    with ExampleStore(store) as s:
        ex = s.examples("depart")
    assert len(ex) == 1 and ex[0].source == "operator" and ex[0].attributes.get("failure_type") == "collision"


# ------------------------------------------------------------------ links planted in the learned folder
RULES = "; learned rules\n(defrule zz-learned (deviation) => )\n"


def test_a_link_planted_under_the_temporary_name_is_never_written_through(kb, tmp_path, victim):
    # The old install wrote learned/.learned-OP.clp.new with write_text, which follows a
    # link planted under that name: the victim file got the rules, and the final file
    # was left a link to it.
    learned = tmp_path / "learned"
    learned.mkdir()
    (learned / f".learned-{OP}.clp.new").symlink_to(victim)
    trainer = Trainer(kb, Engine(kb), None, learned)
    assert trainer.install(OP, RULES)["loaded"] is True
    final = learned / f"learned-{OP}.clp"
    assert victim.read_text() == "precious user data"
    assert final.is_file() and not final.is_symlink() and final.read_text() == RULES
    assert (learned / f".learned-{OP}.clp.new").is_symlink()   # left alone, not followed


def test_a_final_file_that_is_a_link_is_refused_unwritten(kb, tmp_path, victim):
    learned = tmp_path / "learned"
    learned.mkdir()
    final = learned / f"learned-{OP}.clp"
    final.symlink_to(victim)
    engine = Engine(kb)
    files = list(engine.files)
    result = Trainer(kb, engine, None, learned).install(OP, RULES)
    assert result["loaded"] is False
    assert result["diagnostics"][0].startswith(f"{final}: [KB307] a symbolic link (to {victim})")
    assert victim.read_text() == "precious user data" and final.is_symlink()
    assert list(engine.files) == files and list(learned.iterdir()) == [final]   # no temporary left


def test_a_dangling_link_as_the_final_file_creates_nothing_where_it_leads(kb, tmp_path):
    learned = tmp_path / "learned"
    learned.mkdir()
    target = tmp_path / "elsewhere" / "planted.clp"
    target.parent.mkdir()
    (learned / f"learned-{OP}.clp").symlink_to(target)
    result = Trainer(kb, Engine(kb), None, learned).install(OP, RULES)
    assert result["loaded"] is False and "[KB307]" in result["diagnostics"][0]
    assert not target.exists()


def test_a_learned_folder_that_is_a_link_or_a_fifo_name_is_refused(kb, tmp_path):
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    (tmp_path / "learned").symlink_to(elsewhere, target_is_directory=True)
    result = Trainer(kb, Engine(kb), None, tmp_path / "learned").install(OP, RULES)
    assert result["loaded"] is False
    assert result["diagnostics"][0].startswith(f"{tmp_path / 'learned'}: [KB307] a symbolic link")
    assert list(elsewhere.iterdir()) == []
    real = tmp_path / "real"
    real.mkdir()
    os.mkfifo(real / f"learned-{OP}.clp")
    result = Trainer(kb, Engine(kb), None, real).install(OP, RULES)
    assert result["loaded"] is False and "[KB307] a FIFO, not a regular file" in result["diagnostics"][0]

