"""Classic-style CLIPS programs (tests/engine/clp/) load unchanged and run to their answer.

A new user tries the kind of program the CLIPS manuals and textbooks show
(identification systems, planners, deffunction/defglobal utilities); they must
pass the safety check without ``--trust`` and behave as in plain CLIPS.
"""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from engine.clips import Engine

CLP = Path(__file__).resolve().parent / "clp"

EXPECTED = {
    "animal.clp": "The animal is a cheetah.\n",
    "monkey.clp": ("Monkey walks from the door to the window.\n"
                   "Monkey pushes the chest from the window to the middle.\n"
                   "Monkey climbs onto the chest.\n"
                   "Monkey grabs the bananas.\n"
                   "Monkey has the bananas.\n"),
    "sort-stack.clp": "sorted: 3 4 5 9 15 26 31\nreversed: 31 26 15 9 5 4 3\ncomparisons: 12\n",
    "hanoi.clp": "solved 4 disks in 15 moves\n",
}


def cellsup(*args):
    return subprocess.run([sys.executable, "-m", "engine", *map(str, args)], capture_output=True,
                          text=True, timeout=60)


def test_every_program_has_an_expected_answer():
    assert sorted(p.name for p in CLP.glob("*.clp")) == sorted(EXPECTED)


def test_programs_pass_kb_check_unchanged():
    r = cellsup("kb", "check", CLP)
    assert r.returncode == 0, r.stderr
    assert f"{len(EXPECTED)} .clp files" in r.stdout


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_program_loads_and_runs_to_its_answer(name):
    eng = Engine(record=True)                 # safe loading: no --trust
    eng.load_rules([CLP / name])
    eng.run()
    assert eng.take_output() == EXPECTED[name]
    assert eng.firings and all(f.rule in eng.rules() for f in eng.firings)


def test_kb_load_summarises_a_program():
    r = cellsup("kb", "load", CLP / "monkey.clp", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert set(d["templates"]) == {"monkey", "thing", "goal"}
    assert d["facts"] == {"goal": 1, "monkey": 1, "thing": 2}      # the deffacts after (reset)
    assert "grab" in d["rules"]


def test_hanoi_moves_are_facts_in_order():
    eng = Engine(record=False)
    eng.load_rules([CLP / "hanoi.clp"])
    eng.run()
    moves = sorted(eng.facts("move"), key=lambda f: f["number"])
    assert len(moves) == 15 and moves[7]["disk"] == 4
    assert (moves[7]["from"], moves[7]["to"]) == ("left", "right")
    assert eng.eval("?*moves*") == 15
