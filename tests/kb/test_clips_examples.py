"""The example programs distributed with CLIPS 6.4 pass ``kb check``
unchanged (``read``/``readline`` on the terminal and engine-only settings such
as ``set-fact-duplication`` are allowed; see docs/usage-kb.md).

The examples are third-party files and are not shipped with cellsup: point
``CELLSUP_CLIPS_EXAMPLES`` at a folder holding them (for instance the
``examples`` folder of a CLIPS 6.4 source distribution); every ``.clp`` file
directly in it is checked on its own, as ``cellsup kb check FILE`` does.
Without the variable the test is skipped; nothing is fetched at test time.
"""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

FOLDER = os.environ.get("CELLSUP_CLIPS_EXAMPLES")
ROOT = Path(__file__).resolve().parents[2]


def _examples() -> list[Path]:
    if not FOLDER or not Path(FOLDER).is_dir():
        return []
    return sorted(p for p in Path(FOLDER).iterdir() if p.suffix == ".clp" and p.is_file())


@pytest.mark.skipif(not _examples(), reason="set CELLSUP_CLIPS_EXAMPLES to a folder of the CLIPS 6.4 example "
                                            "programs (.clp) to check them")
@pytest.mark.parametrize("example", _examples(), ids=lambda p: p.name)
def test_a_clips_example_passes_kb_check_unchanged(example):
    res = subprocess.run([sys.executable, "-m", "engine", "kb", "check", str(example)], capture_output=True,
                         text=True, timeout=120, cwd=ROOT)
    assert res.returncode == 0, res.stdout + res.stderr
    assert "no problems" in res.stdout
