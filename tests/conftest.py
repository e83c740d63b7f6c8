"""Shared fixtures. The UCI data lives outside the repository; tests skip without it."""
from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
UCI_DIR = ROOT.parent / "shared" / "data" / "uci-robot-failures"


@pytest.fixture
def uci_dir() -> Path:
    if not (UCI_DIR / "lp1.data").is_file() or not (UCI_DIR / "lp4.data").is_file():
        pytest.skip(f"shared UCI robot-failure data not found at {UCI_DIR}")
    return UCI_DIR
