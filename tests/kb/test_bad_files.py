"""Bad KB input through the command line: a clear ``path:line: [CODE] message``,
exit 1, no traceback.

The corpus is ``tests/kb/bad/input/``: each file's first line says what it
must give, ``# expect: CODE LINE`` (YAML) or ``; expect: CODE LINE`` (.clp);
``LINE`` ``-`` means a file-level problem with no line, and a short ``CODE``
such as ``KB3`` accepts any code of that family (``kb check`` and ``kb load``
may word one problem with different codes of the family).
"""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from kb.loader import builtin_root

INPUT = Path(__file__).parent / "bad" / "input"
FILES = sorted(p for p in INPUT.iterdir() if p.suffix in (".yaml", ".clp"))


def _cellsup(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "engine", *args], capture_output=True, text=True,
                          timeout=60, cwd=cwd, env=dict(os.environ, PYTHONDONTWRITEBYTECODE="1"))


def expectation(path: Path) -> tuple[str, str]:
    """The ``(code, line)`` a corpus file's header asks for."""
    head = path.read_bytes().split(b"\n", 1)[0].decode("ascii")
    m = re.fullmatch(r"[#;] expect: ([A-Z]{2}\d{1,3}) (\d+|-)", head)
    assert m, f"{path.name}: first line must be '# expect: CODE LINE'"
    return m.group(1), m.group(2)


def expected_prefix(path: Path, shown: str | Path | None = None) -> str:
    code, line = expectation(path)
    where = str(shown or path) if line == "-" else f"{shown or path}:{line}"
    return f"{where}: [{code}"


def assert_clean_failure(res: subprocess.CompletedProcess) -> None:
    assert res.returncode == 1, f"exit {res.returncode}\n{res.stdout}\n{res.stderr}"
    assert "Traceback" not in res.stderr, res.stderr
    for ln in res.stderr.splitlines():
        assert re.match(r"^\S.*?(:\d+)?: \[[A-Z]{2}\d{3}\] \S", ln), f"not a diagnostic line: {ln!r}"


@pytest.fixture(scope="module")
def check_all():
    """One ``kb check`` over the whole corpus (every file keeps its own lines)."""
    return _cellsup("kb", "check", *(p.name for p in FILES), cwd=INPUT)


def test_corpus_covers_the_issue():
    names = " ".join(p.stem for p in FILES)
    for needed in ("yaml-syntax", "yaml-duplicate-key", "taxonomy-schema", "taxonomy-unknown-parent",
                   "taxonomy-cycle", "causal-unknown-node", "operators-unknown-strategy", "clp-unbalanced",
                   "clp-unknown-template", "clp-unknown-slot", "clp-unsafe", "yaml-alias-bomb",
                   "yaml-deep-nesting", "domain-unknown-top-level", "domain-label-map"):
        assert needed in names


@pytest.mark.parametrize("path", FILES, ids=[p.name for p in FILES])
def test_kb_check_reports_file_line_and_code(path, check_all):
    assert_clean_failure(check_all)
    mine = [ln for ln in check_all.stderr.splitlines() if ln.startswith(f"{path.name}:")]
    want = expected_prefix(path, path.name)
    assert any(ln.startswith(want) for ln in mine), f"want {want!r}, got {mine}"


CLP = [p for p in FILES if p.suffix == ".clp"]


@pytest.mark.parametrize("path", CLP, ids=[p.name for p in CLP])
def test_kb_load_refuses_a_bad_rule_file(path):
    res = _cellsup("kb", "load", path.name, cwd=INPUT)
    assert_clean_failure(res)
    want = expected_prefix(path, path.name)
    assert any(ln.startswith(want) for ln in res.stderr.splitlines()), res.stderr
    assert res.stdout == "", "a refused file must not print a summary of what was loaded"


def _kb_copy(tmp_path: Path) -> Path:
    root = tmp_path / "my-kb"  # not "kb": python -m puts the cwd on sys.path
    shutil.copytree(builtin_root(), root, ignore=shutil.ignore_patterns("__pycache__", "*.py"))
    return root


def test_kb_folder_with_a_taxonomy_cycle_is_not_loaded(tmp_path):
    root = _kb_copy(tmp_path)
    tax = root / "taxonomy.yaml"
    lines = tax.read_text().splitlines()
    # make a level-1 node the child of one of its own refinements
    n = next(i for i, ln in enumerate(lines) if re.match(r"^  collision:", ln))
    assert lines[n + 1].strip().startswith("parent:")
    lines[n + 1] = "    parent: front-collision"
    tax.write_text("\n".join(lines) + "\n")
    for args in (("kb", "load", str(root)), ("kb", "check", str(root))):
        res = _cellsup(*args, cwd=tmp_path)
        assert_clean_failure(res)
        assert re.search(rf"^{re.escape(str(tax))}:\d+: \[KB20\d\] .*cycle", res.stderr, re.M), res.stderr
        assert res.stdout == ""


def test_kb_folder_reports_every_broken_file_at_once(tmp_path):
    """A KB is checked whole: problems in several files come back in one run."""
    root = _kb_copy(tmp_path)
    (root / "causal.yaml").write_text((root / "causal.yaml").read_text().replace("    weight: 0.6", "    weight: high", 1))
    (root / "sensors.yaml").write_text("sensors: [\n")
    res = _cellsup("kb", "load", str(root), cwd=tmp_path)
    assert_clean_failure(res)
    assert f"{root / 'sensors.yaml'}:" in res.stderr
    assert re.search(rf"^{re.escape(str(root / 'causal.yaml'))}:\d+: \[KB101\]", res.stderr, re.M), res.stderr


def test_empty_taxonomy_in_a_kb_folder_is_an_error(tmp_path):
    root = _kb_copy(tmp_path)
    (root / "taxonomy.yaml").write_text("# nothing here\n")
    res = _cellsup("kb", "load", str(root), cwd=tmp_path)
    assert_clean_failure(res)
    assert f"{root / 'taxonomy.yaml'}" in res.stderr
