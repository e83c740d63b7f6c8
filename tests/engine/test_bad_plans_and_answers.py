"""Bad plans and operator-answer files: ``path:line: [PLxxx|OPxxx] message``,
all problems at once, nothing returned.

Each file of ``tests/engine/bad/plans/`` and ``tests/engine/bad/answers/``
starts with ``# expect: CODE LINE`` (``-``: a file-level problem, no line).
``cellsup run PLAN`` is checked too when the command exists.
"""
from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from engine.errors import PlanError
from engine.plans import load_plan
from engine.tutor import OperatorAnswersError, ScriptedOperator

BAD = Path(__file__).parent / "bad"
PLANS = sorted((BAD / "plans").glob("*.yaml"))
ANSWERS = sorted((BAD / "answers").glob("*.yaml"))


def _expect(path: Path) -> tuple[str, int | None]:
    head = path.read_bytes().split(b"\n", 1)[0].decode("ascii")
    m = re.fullmatch(r"# expect: ([A-Z]{2}\d{3}) (\d+|-)", head)
    assert m, f"{path.name}: first line must be '# expect: CODE LINE'"
    return m.group(1), None if m.group(2) == "-" else int(m.group(2))




@pytest.mark.parametrize("path", PLANS, ids=[p.name for p in PLANS])
def test_bad_plan_is_refused_with_its_line(path, kb):
    code, line = _expect(path)
    with pytest.raises(PlanError) as exc:
        load_plan(path, kb=kb)
    got = [(d.path, d.line, d.code) for d in exc.value.diagnostics]
    assert (str(path), line, code) in got, got
    assert all(d.code.startswith("PL") for d in exc.value.diagnostics)


@pytest.mark.parametrize("path", ANSWERS, ids=[p.name for p in ANSWERS])
def test_bad_answers_file_is_refused_with_its_line(path, kb):
    code, line = _expect(path)
    with pytest.raises(OperatorAnswersError) as exc:
        ScriptedOperator.load(path, kb)
    got = [(d.path, d.line, d.code) for d in exc.value.diagnostics]
    assert (str(path), line, code) in got, got


def _run_refused(args: list[str], tmp_path: Path, bad: Path) -> subprocess.CompletedProcess:
    """Run ``cellsup ARGS``; it must exit 1 with the diagnostic ``bad``'s first line expects, no traceback."""
    code, line = _expect(bad)
    res = subprocess.run([sys.executable, "-m", "engine", *args],
                         capture_output=True, text=True, timeout=120, cwd=tmp_path,
                         env=dict(os.environ, PYTHONDONTWRITEBYTECODE="1"))
    assert res.returncode == 1, res.stderr
    assert "Traceback" not in res.stderr
    where = str(bad) if line is None else f"{bad}:{line}"
    assert f"{where}: [{code}]" in res.stderr
    return res


@pytest.mark.parametrize("path", [p for p in PLANS if p.name in ("syntax.yaml", "unknown-operator.yaml",
                                                                 "duplicate-id.yaml", "not-utf8.yaml")],
                         ids=lambda p: p.name)
def test_cellsup_run_refuses_a_bad_plan(path, tmp_path):
    _run_refused(["run", str(path), "--journal", str(tmp_path / "j.db")], tmp_path, path)


@pytest.mark.parametrize("path", [p for p in ANSWERS if p.name in ("syntax.yaml", "unknown-node.yaml",
                                                                   "not-utf8.yaml")], ids=lambda p: p.name)
def test_cellsup_run_refuses_a_bad_answers_file_before_the_cell_starts(path, tmp_path):
    plan = Path(__file__).resolve().parents[2] / "examples" / "plans" / "pick-and-place.yaml"
    res = _run_refused(["run", str(plan), "--operator", str(path), "--journal", str(tmp_path / "j.db")],
                       tmp_path, path)
    assert "nominal training" not in res.stderr  # refused before any run of the cell
    assert not (tmp_path / "j.db").exists()
