"""``cellsup run --operator interactive`` asks at a real terminal and acts on the answer.

The command runs in a pseudo-terminal (as a person at a terminal would see
it); the test waits for the question, types the answer and checks the run
went on with it.
"""
from __future__ import annotations

import os
import pty
import select
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
CELLSUP = str(Path(sys.executable).parent / "cellsup")
COMMAND = [CELLSUP, "run", "examples/plans/pick-and-place.yaml", "--provoke", "object-still@approach-grasp",
           "--seed", "3", "--operator", "interactive"]


def converse(argv: list[str], answers: dict[str, str], cwd: Path, timeout: float = 90.0) -> tuple[int, str]:
    """Run ARGV in a pseudo-terminal; type ANSWERS[prompt] when the prompt shows. (rc, transcript)."""
    master, slave = pty.openpty()
    env = dict(os.environ, COLUMNS="100", CELLSUP_PROGRESS="off")
    proc = subprocess.Popen(argv, cwd=cwd, stdin=slave, stdout=slave, stderr=slave, env=env, close_fds=True)
    os.close(slave)
    out = b""
    answered = 0  # the transcript length when the last answer was typed
    deadline = time.monotonic() + timeout
    try:
        while time.monotonic() < deadline:
            ready, _, _ = select.select([master], [], [], 0.5)
            if ready:
                try:
                    chunk = os.read(master, 4096)
                except OSError:  # the child closed the terminal
                    break
                if not chunk:
                    break
                out += chunk
                text = out.decode("utf-8", "replace")
                for prompt, answer in answers.items():
                    if len(text) > answered and text.rstrip().endswith(prompt):
                        os.write(master, answer.encode() + b"\n")
                        answered = len(text)
            elif proc.poll() is not None:
                break
        rc = proc.wait(timeout=max(deadline - time.monotonic(), 1))
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        os.close(master)
    return rc, out.decode("utf-8", "replace").replace("\r\n", "\n")


# What the supervisor proposes at each question of its classification dialogue
PROPOSED = ("execution-failure", "deviation-detected", "obstruction", "unexpected-stopped-object",
            "retract-wait-retry")


@pytest.mark.slow
def test_interactive_operator_asks_at_the_terminal(tmp_path):
    # The learned rules are not confident enough about this obstruction: the supervisor asks the
    # operator to classify it, level by level; Enter takes each proposal, and the run goes on with it
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    rc, transcript = converse(COMMAND + ["--journal", str(tmp_path / "run.db")],
                              {f"choice [{p}]:": "" for p in PROPOSED}, tmp_path)
    assert rc == 0, transcript
    assert "--- the supervisor asks about failure e1 at node approach-grasp" in transcript
    assert "classification, level 1:" in transcript and "recovery strategy:" in transcript
    assert ("operator says execution-failure > deviation-detected > obstruction, caused by "
            "unexpected-stopped-object") in transcript
    assert "pick-and-place: recovered" in transcript


@pytest.mark.slow
def test_declining_at_the_terminal_escalates(tmp_path):
    # declining the classification leaves the supervisor's own diagnosis; declining to clear the
    # cell leaves nothing at any level of the plan: the run escalates with a replan request
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    rc, transcript = converse(COMMAND + ["--journal", str(tmp_path / "run.db")],
                              {"choice [execution-failure]:": "?", "done? [y/n]:": "n", "choice:": "?"}, tmp_path)
    assert rc == 0, transcript
    assert "the operator gives no answer" in transcript
    assert "done? [y/n]: n" in transcript
    assert "pick-and-place: recovered" not in transcript
    assert "replan/reschedule requested" in transcript
