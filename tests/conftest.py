"""Shared fixtures. The UCI data lives outside the repository; tests skip without it."""
from __future__ import annotations

import dataclasses

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
UCI_DIR = ROOT.parent / "shared" / "data" / "uci-robot-failures"


@pytest.fixture(scope="module")
def kb(request):
    """The built-in KB. A test module that sets ``KB_LEARNED_RULES = False`` gets it
    without the shipped kb/learned/ rules (its tests learn or write their own)."""
    from kb.loader import load_kb

    loaded = load_kb()
    if not getattr(request.module, "KB_LEARNED_RULES", True):
        loaded = dataclasses.replace(loaded, learned_files=[])
    return loaded


@pytest.fixture
def uci_dir() -> Path:
    if not (UCI_DIR / "lp1.data").is_file() or not (UCI_DIR / "lp4.data").is_file():
        pytest.skip(f"shared UCI robot-failure data not found at {UCI_DIR}")
    return UCI_DIR


@pytest.fixture
def victim(tmp_path) -> Path:
    """A file of the user's outside the folder under test, which a link planted there leads to."""
    v = tmp_path / "victim" / "important.txt"
    v.parent.mkdir()
    v.write_text("precious user data")
    return v
