"""The learned rules the built-in KB ships (kb/learned/): generated, scoped to their
operation, loaded with the hand-written rules, and replaced when an operation is re-learned."""
from __future__ import annotations

import re

import numpy as np

from engine.clips import Engine
from engine.plans import PlanNode
from engine.supervisor.diagnoser import Diagnoser
from engine.supervisor.monitor import Symptom
from engine.tutor import Trainer
from kb.loader import load_kb
from learning.store import ExampleStore

OPERATIONS = ("approach-grasp", "transfer", "approach-ungrasp")


def test_kb_ships_generated_rules_for_each_trained_operation():
    kb = load_kb()
    names = sorted(p.name for p in kb.learned_files)
    assert names == sorted(f"learned-{op}.clp" for op in OPERATIONS)
    for path in kb.learned_files:
        op = path.stem[len("learned-"):]
        text = path.read_text()
        assert "never edit by hand" in text and "regenerate-learned.sh" in text
        rules = text.split("(defrule ")[1:]
        assert rules
        for rule in rules:
            first = next(l.strip() for l in rule.splitlines() if l.strip().startswith("("))
            assert first == f"(deviation (episode ?e) (operation {op}))", (path.name, rule[:80])
    engine = Engine(kb)
    assert {r for r in engine.rules() if r.startswith("learned-")} == {
        m for p in kb.learned_files for m in re.findall(r"\(defrule (learned-[\w-]+)", p.read_text())}


def _window(rng, n=40):
    w = np.zeros((n, 6))
    w[:, 2] = 12.0 + rng.normal(0, 0.5, n)
    w[n // 2:, 0] += 40.0          # a hard contact half way
    return w


def test_shipped_rules_classify_only_deviations_of_their_operation():
    kb = load_kb()
    engine = Engine(kb)
    rng = np.random.default_rng(0)
    w = _window(rng)
    seen = {}
    for op in OPERATIONS + ("depart",):
        d = Diagnoser(kb, engine).diagnose(f"ep-{op}", Symptom(
            kind="deviation", node=PlanNode(id=f"n-{op}", operator=op), operation=op,
            breach={"channel": "Fx", "sample": 20, "amount": 30.0}, window=w, sensors={}))
        seen[op] = {str(c["rule"]) for c in d.classifications}
    for op in OPERATIONS:
        assert seen[op] and all(r.startswith(f"learned-{op}-") for r in seen[op]), seen
    assert seen["depart"] == set()          # no operation's rules classify another's trace


def test_relearning_an_operation_replaces_its_shipped_rules(tmp_path):
    kb = load_kb()
    engine = Engine(kb)
    shipped = {r for r in engine.rules() if r.startswith("learned-transfer-")}
    rng = np.random.default_rng(1)
    with ExampleStore(tmp_path / "examples.db") as store:
        trainer = Trainer(kb, engine, store, tmp_path / "learned")
        for _ in range(6):
            trainer.add_example("transfer", "normal", {"behavior": "normal"}, _window(rng), None, source="test")
        assert trainer.learn("transfer")["loaded"]
    files = [p.name for p in engine.files]
    assert files.count("learned-transfer.clp") == 1
    assert str(tmp_path / "learned" / "learned-transfer.clp") in [str(p) for p in engine.files]
    now = {r for r in engine.rules() if r.startswith("learned-transfer-")}
    assert now and len(now) < len(shipped)    # one-class data: one rule, the shipped ones gone
    # the other operations' shipped rules are still there
    assert any(r.startswith("learned-approach-ungrasp-") for r in engine.rules())


def test_the_regeneration_script_makes_exactly_the_shipped_rules(tmp_path):
    # kb/learned/ is documented as made by examples/scripts/regenerate-learned.sh: same seed, same files
    import os
    import shutil
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    work = tmp_path / "checkout"
    (work / "examples" / "scripts").mkdir(parents=True)
    shutil.copy(root / "examples" / "scripts" / "regenerate-learned.sh", work / "examples" / "scripts")
    cellsup = Path(sys.executable).with_name("cellsup")     # the installed command, as the script runs it
    assert cellsup.exists(), cellsup
    env = dict(os.environ, CELLSUP=str(cellsup), CELLSUP_PROGRESS="off")
    r = subprocess.run(["sh", "examples/scripts/regenerate-learned.sh"], cwd=work, env=env,
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr[-2000:]
    for op in OPERATIONS:
        name = f"learned-{op}.clp"
        assert (work / "kb" / "learned" / name).read_text() == (root / "kb" / "learned" / name).read_text(), name
