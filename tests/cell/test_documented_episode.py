"""The Python example of docs/usage-cell.md ("labels of an episode") shows what it really gives:
one seed gives bit-identical traces and labels, so the documented values are exact."""
from __future__ import annotations

import ast
import re
from pathlib import Path

from cell.sim import SimCell, run_episode

DOC = Path(__file__).resolve().parents[2] / "docs" / "usage-cell.md"


def _documented():
    """The values the example's comments show, by the expression they follow."""
    text = DOC.read_text()
    block = text[text.index("ep = run_episode(sim, \"approach-ungrasp\", \"object-still\")"):]
    block = block[:block.index("```")]
    shown, current = {}, None
    for line in block.splitlines():
        code, _, comment = line.partition("#")
        if code.strip():
            current = code.strip()
            shown[current] = comment.strip()
        elif current and comment:
            shown[current] += " " + comment.strip()
    return {k: ast.literal_eval(re.sub(r"\s+", " ", v)) for k, v in shown.items() if v}


def test_the_documented_episode_gives_the_documented_values():
    shown = _documented()
    ep = run_episode(SimCell(seed=0), "approach-ungrasp", "object-still")
    assert (ep.label, ep.status, ep.deviation["name"]) == shown['ep.label, ep.status, ep.deviation["name"]']
    assert ep.labels == shown["ep.labels"]
    assert ep.window[:4, :3].tolist() == shown["ep.window[:4, :3].tolist()"]
