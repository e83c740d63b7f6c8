"""Red team P11: ``kb check`` of a plain folder walks it with one explicit
stack, bounded in depth and entries. ``Path.rglob`` recursed once per level
and a checkout holding 1,200 nested folders ended the command in a Python
``RecursionError`` traceback; a link to a folder is never followed."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from kb.loader import MAX_WALK_DEPTH, walk_files

ROOT = Path(__file__).resolve().parents[2]


def _deep(base: Path, levels: int) -> Path:
    """``base/d/d/.../d``, made one level at a time (mkdir's own parents= recurses too)."""
    base.mkdir(parents=True, exist_ok=True)
    fd = os.open(base, os.O_RDONLY)
    try:
        for _ in range(levels):
            os.mkdir("d", dir_fd=fd)
            inner = os.open("d", os.O_RDONLY, dir_fd=fd)
            os.close(fd)
            fd = inner
    finally:
        os.close(fd)
    return base.joinpath(*["d"] * levels)


def _remove_deep(base: Path) -> None:
    """Remove what :func:`_deep` made, bottom up, without recursion (shutil.rmtree,
    and so pytest's clean-up of old temporary folders, recurses once per level)."""
    chain = [base]
    while (chain[-1] / "d").is_dir():
        chain.append(chain[-1] / "d")
    for d in reversed(chain):
        for f in d.iterdir():
            if not f.is_dir():
                f.unlink()
        if d != base:
            d.rmdir()


@pytest.fixture
def top(tmp_path):
    yield tmp_path / "kbs"
    _remove_deep(tmp_path / "kbs")


def test_a_folder_deeper_than_the_walk_is_named_and_the_rest_checked(top):
    deep = _deep(top, 1200)   # Python's recursion limit is 1,000
    (deep / "x.clp").write_text("(deffacts zz-d (zz-a))\n")
    (top / "d" / "bad.clp").write_text('(defrule zz-r => (system "true"))\n')
    r = subprocess.run([sys.executable, "-m", "engine", "kb", "check", str(top)], capture_output=True,
                       text=True, cwd=ROOT, timeout=120)
    assert r.returncode == 1
    assert "Traceback" not in r.stdout + r.stderr and "RecursionError" not in r.stderr
    out = r.stdout + r.stderr
    assert f"{top}: [KB243] folder " in out and f"nested more than {MAX_WALK_DEPTH} levels" in out, out
    assert f"{top / 'd' / 'bad.clp'}:1: [KB401] unsafe call to 'system'" in out, out


def test_the_walk_keeps_out_of_links_to_folders_and_finds_links_to_files(tmp_path):
    (tmp_path / "a" / "b").mkdir(parents=True)
    (tmp_path / "a" / "b" / "x.clp").write_text("(deffacts zz-d (zz-a))\n")
    (tmp_path / "a" / "b" / "up").symlink_to(tmp_path)          # a loop, were it followed
    (tmp_path / "a" / "y.clp").symlink_to(tmp_path / "a" / "b" / "x.clp")
    (tmp_path / "a" / "z.yaml").write_text("x: 1\n")
    found, problems = walk_files(tmp_path / "a", (".clp",))
    assert found == [tmp_path / "a" / "b" / "x.clp", tmp_path / "a" / "y.clp"] and problems == []
    assert walk_files(tmp_path / "a", (".yaml", ".clp"))[0][-1] == tmp_path / "a" / "z.yaml"


def test_the_walk_stops_at_its_depth(tmp_path):
    deep = _deep(tmp_path, MAX_WALK_DEPTH + 3)
    (deep / "x.clp").write_text("")
    (tmp_path / "d" / "w.clp").write_text("")
    found, problems = walk_files(tmp_path, (".clp",))
    assert found == [tmp_path / "d" / "w.clp"]
    assert len(problems) == 1 and f"nested more than {MAX_WALK_DEPTH} levels below {tmp_path}" in problems[0]
    assert os.path.isdir(deep)
