"""Hot reload: a rejected or broken rule file leaves the previous rules active
(and the supervisor running); a good file takes effect at once and whole.

Two levels: the engine's own ``load_rules``/``reload_rules`` (atomic: a fresh
CLIPS environment is swapped in only on success), and the supervisor's
hot-load of learned rules (``Trainer.install``), which must also keep the
file on disk in step with the rules that run.
"""
from __future__ import annotations


from pathlib import Path

import pytest

from engine.clips import Engine
from engine.errors import ClipsError
from engine.tutor import Trainer
from kb.errors import InputError
from kb.loader import load_kb

HERE = Path(__file__).parent
BAD_CLP = sorted((HERE.parent / "kb" / "bad" / "input").glob("clp-*.clp"))

RULE_V1 = """(defrule learned-approach-ungrasp-1
  "leaf 1: support 9, training error 0.00"
  (feature (episode ?e) (name mean_Fz_2of3) (value ?v1&:(< ?v1 -200.0)))
  =>
  (assert (classification (episode ?e) (attribute behavior) (value failure)
                          (rule learned-approach-ungrasp-1) (support 9) (error 0.0))))
"""
RULE_V2 = RULE_V1.replace("learned-approach-ungrasp-1", "learned-approach-ungrasp-2").replace(
    "(value failure)", "(value normal)")
BROKEN = RULE_V2.rstrip()[:-2] + "\n"  # one ')' short
UNSAFE = RULE_V2.replace("(assert (classification", '(system "touch {marker}") (assert (classification')


def _classify(engine: Engine, episode: str) -> list[tuple[str, str]]:
    """Feed one trace's feature (and its deviation) and let the rules classify it."""
    engine.assert_fact("deviation", episode=episode, node="n1", operation="approach-ungrasp", kind="sensory",
                       channel="Fz", sample=5, amount=3.0)
    engine.assert_fact("feature", episode=episode, name="mean_Fz_2of3", value=-300.0)
    engine.run()
    return sorted((f["rule"], f["value"]) for f in engine.facts("classification") if f["episode"] == episode)


# The rules under test are the ones these tests learn or write; the KB's shipped
# kb/learned/ rules would classify the same deviations too (see the kb fixture, tests/conftest.py).
KB_LEARNED_RULES = False


def _state(engine: Engine):
    return sorted(engine.rules()), sorted(engine.templates()), list(engine.files)


def test_engine_keeps_its_rules_and_facts_after_a_failed_reload(kb, tmp_path):
    engine = Engine(kb)
    good = tmp_path / "learned.clp"
    good.write_text(RULE_V1)
    engine.load_rules([good])
    world = engine.assert_fact("world", relation="holding", args=["robot-1", "part-1"])
    before, facts = _state(engine), engine.facts()
    for bad in BAD_CLP:
        with pytest.raises(InputError) as exc:
            engine.load_rules([bad])
        assert all(d.path == str(bad) for d in exc.value.diagnostics), exc.value
        assert _state(engine) == before, bad.name
        assert engine.facts() == facts, bad.name
    # the same file edited into something broken and reloaded in place
    good.write_text(BROKEN)
    with pytest.raises(ClipsError):
        engine.reload_rules()
    assert _state(engine) == before and engine.facts() == facts
    assert world in [f["__index"] for f in engine.facts("world")]
    assert _classify(engine, "e1") == [("learned-approach-ungrasp-1", "failure")]  # the old rule still fires


def test_a_good_reload_replaces_the_rules_at_once_and_keeps_the_world(kb, tmp_path):
    engine = Engine(kb)
    f = tmp_path / "learned.clp"
    f.write_text(RULE_V1)
    engine.load_rules([f])
    engine.assert_fact("world", relation="holding", args=["robot-1", "part-1"])
    f.write_text(RULE_V2)
    engine.reload_rules()
    rules = engine.rules()
    assert "learned-approach-ungrasp-2" in rules and "learned-approach-ungrasp-1" not in rules
    assert [f_["args"] for f_ in engine.facts("world")] == [["robot-1", "part-1"]]
    assert len(engine.facts("taxonomy-node")) == len(kb.taxonomy.nodes)  # the KB facts once, not twice
    assert _classify(engine, "e2") == [("learned-approach-ungrasp-2", "normal")]


def test_supervisor_hot_load_refuses_broken_and_unsafe_rules_and_keeps_the_old(kb, tmp_path):
    engine = Engine(kb)
    trainer = Trainer(kb, engine, store=None, out_dir=tmp_path / "learned")
    assert trainer.install("approach-ungrasp", RULE_V1)["loaded"]
    on_disk = (tmp_path / "learned" / "learned-approach-ungrasp.clp").read_text()
    marker = tmp_path / "pwned"
    for text in (BROKEN, UNSAFE.format(marker=marker)):
        result = trainer.install("approach-ungrasp", text)
        assert not result["loaded"] and result["diagnostics"]
        assert (tmp_path / "learned" / "learned-approach-ungrasp.clp").read_text() == on_disk
        assert not list((tmp_path / "learned").glob(".*.new"))  # no temporary left behind
        assert "learned-approach-ungrasp-1" in engine.rules()
    assert _classify(engine, "e3") == [("learned-approach-ungrasp-1", "failure")]
    assert not marker.exists()
    assert trainer.install("approach-ungrasp", RULE_V2)["loaded"]
    assert "learned-approach-ungrasp-1" not in engine.rules()
    assert _classify(engine, "e4") == [("learned-approach-ungrasp-2", "normal")]


def test_supervisor_keeps_running_after_a_refused_hot_load(kb, tmp_path):
    """A refused hot-load between two plans does not stop the next plan."""
    from engine.journal import Journal
    from engine.plans import load_plan
    from engine.supervisor.dispatcher import Supervisor
    from engine.supervisor.harness import SimHarness

    engine = Engine(kb)
    trainer = Trainer(kb, engine, store=None, out_dir=tmp_path / "learned")
    assert trainer.install("approach-ungrasp", RULE_V1)["loaded"]
    plan = load_plan(Path(__file__).resolve().parents[2] / "examples" / "plans" / "pick-and-place.yaml", kb=kb)
    with SimHarness(seed=0) as harness, Journal(tmp_path / "journal.db") as journal:
        harness.reset(plan)
        assert not trainer.install("approach-ungrasp", BROKEN)["loaded"]
        sup = Supervisor(kb, engine, journal=journal, port=harness.new_port(plan), before_node=harness.before_node)
        report = sup.run_plan(plan)
    assert report.status == "succeeded", report.to_dict()
    assert "learned-approach-ungrasp-1" in engine.rules()


def test_loading_a_kb_with_a_broken_rule_file_keeps_the_kb_that_was_loaded(kb, tmp_path):
    import shutil

    root = tmp_path / "my-kb"
    shutil.copytree(kb.root, root, ignore=shutil.ignore_patterns("__pycache__", "*.py"))
    diag = root / "rules" / "30-diagnosis.clp"
    diag.write_text(diag.read_text() + "\n(defrule diag-half-written\n  (deviation (episode ?e))\n  =>\n")
    other = load_kb(root)  # the YAML is fine; rule files are only listed here
    engine = Engine(kb)
    engine.assert_fact("world", relation="holding", args=["robot-1", "part-1"])
    before, facts = _state(engine), engine.facts()
    with pytest.raises(ClipsError) as exc:
        engine.load_kb(other)
    assert any(d.path == str(diag) and d.line for d in exc.value.diagnostics), exc.value
    assert _state(engine) == before and engine.facts() == facts
    assert engine.kb is kb


def test_relearning_never_writes_through_a_link_planted_in_the_learned_folder(tmp_path):
    """A link at the temporary name of a relearn once had the new rules written
    into the file it pointed at (red team)."""
    from engine.clips import Engine
    from engine.tutor import Trainer
    from kb.loader import load_kb

    kb = load_kb()
    learned, victim = tmp_path / "learned", tmp_path / "victim.txt"
    learned.mkdir()
    victim.write_text("precious user data\n")
    (learned / ".learned-approach-ungrasp.clp.new").symlink_to(victim)
    trainer = Trainer(kb, Engine(kb), None, learned)
    out = trainer.install("approach-ungrasp", "; learned rules\n(defrule zz-learned (deviation) => )\n")
    assert out["loaded"], out
    assert victim.read_text() == "precious user data\n"
    final = learned / "learned-approach-ungrasp.clp"
    assert not final.is_symlink() and "zz-learned" in final.read_text()
