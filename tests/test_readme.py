"""The README's Python tour runs as written, and its commands exist."""
from __future__ import annotations

import re
from pathlib import Path

import pytest

from tests.conftest import UCI_DIR

ROOT = Path(__file__).resolve().parent.parent
README = (ROOT / "README.md").read_text(encoding="utf-8")


def test_python_tour_runs(monkeypatch):
    if not (UCI_DIR / "lp4.data").is_file():
        pytest.skip(f"shared UCI robot-failure data not found at {UCI_DIR}")
    block = re.search(r"## From Python.*?```python\n(.*?)```", README, re.S)
    assert block, "README has no Python tour"
    monkeypatch.chdir(ROOT)
    scope: dict = {}
    exec(compile(block.group(1), "README.md", "exec"), scope)
    # the values the README shows in its comments
    assert len(scope["engine"].facts("taxonomy-node")) == 69
    assert scope["answer"].chains[0].nodes == ["gripper-weak-grip", "part-slippage", "part-lost"]
    # the default answers by a vote of trees: one rule per member leaf, and the tally
    assert "(defrule learned-approach-ungrasp-m1-1" in scope["clp"]
    assert "(defrule learned-approach-ungrasp-tally" in scope["clp"]


def test_readme_commands_are_real_commands():
    from engine.cli import build_parser

    sub = next(a for a in build_parser()._actions if a.dest == "command")
    listed = set(re.findall(r"^\| `cellsup ([\w-]+)", README, re.M))
    assert listed, "README has no command table"
    assert listed <= set(sub.choices), f"README lists unknown commands: {sorted(listed - set(sub.choices))}"
    assert set(sub.choices) <= listed, f"README does not list: {sorted(set(sub.choices) - listed)}"


def test_readme_says_how_to_get_the_optional_parts():
    # the real data: where from, where to put it, what uses it; Graphviz: how to install it
    assert "10.24432/C5M89N" in README and "lp1.data" in README and "lp5.data" in README
    assert "../shared/data/uci-robot-failures/" in README and "python -m bench learning" in README
    assert "apt-get install graphviz" in README and "brew install graphviz" in README
