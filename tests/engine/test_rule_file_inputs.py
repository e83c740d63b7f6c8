"""Rule files given to ``cellsup evaluate --rules`` are read as the engine reads them.

The command read each rule file with a plain read, before any check, to find
the rules' attributes and operation: a rule file that is a link to
``/dev/zero`` read until the memory ran out (a traceback, or the machine's
whole memory), and a FIFO blocked for ever. Now a link leading out of the
file's folder, a FIFO, a device or a file over the size limit is refused
unread (``KB307``), exit 1, no traceback. Each command runs in a child with
an address-space limit and a timeout.
"""
from __future__ import annotations

import os
import resource
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from learning.dataset import Dataset
from learning.formats import write_uci
from learning.synthetic import make_traces

ROOT = Path(__file__).resolve().parents[2]


def _limit() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))


def _evaluate(rules: Path, data: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "engine", "evaluate", "--rules", str(rules), str(data)],
                          capture_output=True, text=True, timeout=60, cwd=ROOT, preexec_fn=_limit)


@pytest.fixture
def data(tmp_path) -> Path:
    T, y = make_traces(10, seed=4)
    path = tmp_path / "new.data"
    write_uci(Dataset(np.round(T), list(y)), path)
    return path


def test_a_rule_file_linked_to_a_device_is_refused_unread(tmp_path, data):
    link = tmp_path / "z.clp"
    link.symlink_to("/dev/zero")
    res = _evaluate(link, data)
    assert res.returncode == 1 and f"{link}: [KB307]" in res.stderr, (res.returncode, res.stderr[-2000:])
    assert "Traceback" not in res.stderr and "refused unread" in res.stderr


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs here")
def test_a_fifo_rule_file_is_refused_without_blocking(tmp_path, data):
    fifo = tmp_path / "f.clp"
    os.mkfifo(fifo)
    res = _evaluate(fifo, data)
    assert res.returncode == 1 and f"{fifo}: [KB307] not a regular file (a FIFO)" in res.stderr, res.stderr


def test_a_missing_rule_file_is_still_ld101(tmp_path, data):
    res = _evaluate(tmp_path / "none.clp", data)
    assert res.returncode == 1 and "none.clp: [LD101] no such rule file" in res.stderr, res.stderr
