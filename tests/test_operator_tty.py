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


@pytest.mark.slow
def test_interactive_operator_asks_at_the_terminal(tmp_path):
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    rc, transcript = converse(COMMAND + ["--journal", str(tmp_path / "run.db")], {"done? [y/n]:": "y"}, tmp_path)
    assert rc == 0, transcript
    assert "--- the supervisor asks (clear) at node approach-grasp" in transcript
    assert "done? [y/n]: y" in transcript  # the terminal echoes what was typed
    assert "pick-and-place: recovered" in transcript


@pytest.mark.slow
def test_declining_at_the_terminal_escalates(tmp_path):
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    rc, transcript = converse(COMMAND + ["--journal", str(tmp_path / "run.db")],
                              {"done? [y/n]:": "n", "choice:": "?"}, tmp_path)
    assert rc == 0, transcript
    assert "done? [y/n]: n" in transcript
    assert "pick-and-place: recovered" not in transcript
    assert "replan/reschedule requested" in transcript
