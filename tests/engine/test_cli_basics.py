"""The command line exists and behaves as documented for usage errors."""
import subprocess
import sys


def _cellsup(*args):
    return subprocess.run([sys.executable, "-m", "engine", *args], capture_output=True, text=True)


def test_no_command_is_usage_error():
    assert _cellsup().returncode == 2


def test_unknown_command_is_usage_error():
    r = _cellsup("no-such-command")
    assert r.returncode == 2
    assert "Traceback" not in r.stderr

