"""Bad cell models through ``cellsup cell show --model FILE``: ``path:line:
[CM1xx] message``, exit 1, no traceback, nothing printed as if it loaded.

Each file of ``tests/cell/bad/`` starts with ``# expect: CODE LINE``.
"""
from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from cell.errors import CellModelError
from cell.model import load_cell_model
from engine.cli import main

BAD = Path(__file__).parent / "bad"
FILES = sorted(BAD.glob("*.yaml"))


def _expect(path: Path) -> tuple[str, int]:
    m = re.fullmatch(r"# expect: (CM\d{3}) (\d+)", path.read_text().split("\n", 1)[0])
    assert m, f"{path.name}: first line must be '# expect: CODE LINE'"
    return m.group(1), int(m.group(2))


@pytest.mark.parametrize("path", FILES, ids=[p.name for p in FILES])
def test_cell_show_reports_file_line_and_code(path, monkeypatch, capsys):
    code, line = _expect(path)
    monkeypatch.chdir(BAD)
    rc = main(["cell", "show", "--model", path.name])
    out, err = capsys.readouterr()
    assert rc == 1
    assert out == ""
    assert any(ln.startswith(f"{path.name}:{line}: [{code}] ") for ln in err.splitlines()), err
    assert all(re.match(r"^\S+:\d+: \[CM\d{3}\] \S", ln) for ln in err.splitlines()), err


@pytest.mark.parametrize("path", FILES, ids=[p.name for p in FILES])
def test_loader_returns_nothing_on_a_bad_model(path):
    """The whole model is checked before anything is returned: one error, all diagnostics."""
    code, line = _expect(path)
    with pytest.raises(CellModelError) as exc:
        load_cell_model([path])
    assert (line, code) in [(d.line, d.code) for d in exc.value.diagnostics]


def test_a_bad_file_among_good_ones_refuses_the_whole_model(tmp_path):
    from cell.model import builtin_cell_files

    files = builtin_cell_files() + [BAD / "unknown-isa.yaml"]
    with pytest.raises(CellModelError):
        load_cell_model(files)
    assert load_cell_model().frame("blearn_robot") is not None  # the built-in model is unaffected


def test_child_process_exit_code_and_no_traceback():
    res = subprocess.run([sys.executable, "-m", "engine", "cell", "show", "--model", "isa-cycle.yaml"],
                         capture_output=True, text=True, timeout=60, cwd=BAD,
                         env=dict(os.environ, PYTHONDONTWRITEBYTECODE="1"))
    assert res.returncode == 1
    assert "Traceback" not in res.stderr
    assert res.stderr.startswith("isa-cycle.yaml:4: [CM111] ")
