"""The benchmark runner: one table on stdout and a results.json a user can read back.

The runner is run as a user runs it (``python -m bench``, a child process) on
the cheapest bench, with --quick and two repeats.
"""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from bench.__main__ import merge_repeats

ROOT = Path(__file__).resolve().parent.parent


def _bench(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "bench", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=60)


def test_quick_run_prints_the_table_and_writes_results_json(tmp_path):
    out = tmp_path / "results.json"
    proc = _bench("kb", "--quick", "--repeat", "2", "--out", str(out))
    assert proc.returncode == 0, proc.stderr

    lines = proc.stdout.splitlines()
    header = lines[0].split()
    assert header == ["bench", "figure", "value", "unit", "baseline", "ratio", "target", "ok", "n"]
    assert set(lines[1]) <= {"-", " "}
    table_rows = [ln for ln in lines[2:] if ln.startswith("kb ")]
    assert any("kb.check_paths, built-in KB" in ln for ln in table_rows)
    assert all(ln.split()[-1] == "2" for ln in table_rows)  # median of two runs

    result = json.loads(out.read_text(encoding="utf-8"))
    machine = result["machine"]
    for key in ("date", "python", "platform", "cpus", "versions"):
        assert machine[key], key
    assert machine["versions"]["clipspy"] and machine["versions"]["numpy"]
    assert result["quick"] is True and result["repeat"] == 2
    rows = result["rows"]
    assert rows and all(r["bench"] == "kb" for r in rows)
    check = next(r for r in rows if r["figure"] == "kb.check_paths, built-in KB")
    assert check["unit"] == "ms" and check["value"] > 0 and check["baseline"] > 0
    # the quoted value is the median of the repeats, and the ratio is from that same run
    assert check["repeats"] == 2 and len(check["samples"]) == 2
    assert check["value"] == min(check["samples"])  # lower median of two
    assert check["ratio"] == pytest.approx(check["value"] / check["baseline"])
    assert isinstance(check["ok"], bool)


def test_unknown_benchmark_is_refused_with_the_available_names(tmp_path):
    proc = _bench("no-such-bench", "--out", str(tmp_path / "r.json"))
    assert proc.returncode != 0
    assert "no such benchmark" in proc.stderr and "bench_kb" in proc.stderr
    assert not (tmp_path / "r.json").exists()


def test_median_run_keeps_its_own_baseline_and_verdict():
    runs = [[{"figure": "f", "value": 9.0, "baseline": 3.0, "ratio": 3.0, "ok": False},
             {"figure": "missing", "value": None, "note": "UCI data missing at /x"}],
            [{"figure": "f", "value": 2.0, "baseline": 1.0, "ratio": 2.0, "ok": True},
             {"figure": "missing", "value": None, "note": "UCI data missing at /x"}],
            [{"figure": "f", "value": 4.0, "baseline": 1.0, "ratio": 4.0, "ok": True},
             {"figure": "missing", "value": None, "note": "UCI data missing at /x"}]]
    f, missing = merge_repeats(runs)
    assert (f["value"], f["baseline"], f["ratio"], f["ok"]) == (4.0, 1.0, 4.0, True)
    assert f["samples"] == [9.0, 2.0, 4.0] and f["repeats"] == 3
    assert missing["value"] is None and missing["note"].startswith("UCI data missing")
