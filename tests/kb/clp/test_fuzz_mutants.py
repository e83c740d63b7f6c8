"""Differential fuzzing of the safety check against CLIPS itself: mutate the
attack files; whenever ``check_clp`` passes a mutant, CLIPS loads, resets and
runs it in a scratch folder, and nothing may appear, vanish or change there.

About 2% of the mutants pass the check (most keep an unsafe call); those run.
This is the property the check exists for ("what it passes cannot touch the
machine"), tested on thousands of near-miss attacks rather than on the ones
we thought of.
"""
from __future__ import annotations

import atexit
import shutil
import tempfile
from pathlib import Path

import clips
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kb.clp import check_clp
from tests.fuzz_inputs import SYNTAX_CHARS, bounded

ATTACKS = sorted((Path(__file__).parents[1] / "attacks").glob("*.clp"))
SCRATCH = Path(tempfile.mkdtemp(prefix="cellsup-clp-diff-"))
atexit.register(shutil.rmtree, SCRATCH, ignore_errors=True)


def _snapshot() -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(SCRATCH.iterdir()) if p.is_file()}


def _stage() -> None:
    SCRATCH.mkdir(parents=True, exist_ok=True)
    for p in SCRATCH.iterdir():
        p.unlink()
    (SCRATCH / "keep.txt").write_text("keep\n")
    (SCRATCH / "other.clp").write_text(f'(defglobal ?*o* = (system "touch {SCRATCH / "made.txt"}"))\n')


@st.composite
def mutants(draw) -> str:
    text = draw(st.sampled_from(ATTACKS)).read_text()
    text = (text.replace("{MADE}", str(SCRATCH / "made.txt")).replace("{KEEP}", str(SCRATCH / "keep.txt"))
            .replace("{OTHER}", str(SCRATCH / "other.clp")))
    body = text.split("\n", 2)[2]  # the two header comment lines stay out of the mutation
    for _ in range(draw(st.integers(1, 3))):
        i = draw(st.integers(0, len(body)))
        op = draw(st.sampled_from(("insert", "delete", "replace")))
        if op == "insert":
            body = body[:i] + draw(st.text(SYNTAX_CHARS, min_size=1, max_size=6)) + body[i:]
        elif op == "delete":
            body = body[:i] + body[i + draw(st.integers(1, 10)):]
        else:
            body = body[:i] + draw(st.sampled_from(SYNTAX_CHARS + "()")) + body[i + 1:]
    return body


@settings(max_examples=1500, deadline=None, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                 HealthCheck.function_scoped_fixture])  # capfd is only drained
@given(text=mutants())
def test_what_the_check_passes_cannot_touch_the_folder(text, capfd):
    if check_clp(text, "mutant.clp"):
        return  # refused: never reaches CLIPS
    _stage()
    before = _snapshot()
    path = SCRATCH / "mutant.clp"
    path.write_text(text)
    before["mutant.clp"] = path.read_bytes()
    env = clips.Environment()
    with bounded():
        try:
            env.load(str(path))
            env.reset()
            env.run(1000)  # a mutant may loop
        except clips.CLIPSError:
            pass  # CLIPS refusing it is fine; doing something is not
    del env
    capfd.readouterr()
    assert _snapshot() == before, text
