"""Untrusted rules scored by ``cellsup evaluate --rules`` run in a child watched by the
command: rules that crash CLIPS, hang it or never come to rest are a KB310 fault naming
the rule file (exit 1, no traceback), and the process that asked goes on; ``--trust``
runs them unchecked in the process.

Real parts: the CLIPS engine, the guardian's child processes, UCI files in tmp folders;
every command runs in a child process with a timeout.
"""
from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from learning.dataset import Dataset
from learning.formats import write_uci
from learning.synthetic import make_traces

pytest.importorskip("engine.clips")

ROOT = Path(__file__).resolve().parents[2]
CRASH = """
(deffunction zz-deep (?n) (if (> ?n -1) then (+ 1 (zz-deep (+ ?n 1))) else 0))
(defrule zz-crash (feature (episode 0)) => (zz-deep 0))
"""
HANG = """
(deffunction zz-spin () (while TRUE (bind ?x 1)) TRUE)
(defrule zz-hang (feature (episode 0)) (test (zz-spin)) => )
"""
RESTLESS = """
(deftemplate zz-tick (slot n))
(defrule zz-start (feature (episode 0) (name mean_Fz_1of3)) => (assert (zz-tick (n 0))))
(defrule zz-again ?f <- (zz-tick (n ?n)) => (retract ?f) (assert (zz-tick (n (+ ?n 1)))))
"""


def _cellsup(*args, timeout=120, cwd=None):
    return subprocess.run([sys.executable, "-m", "engine", *args], capture_output=True, text=True,
                          timeout=timeout, cwd=cwd)


@pytest.fixture(scope="module")
def toy(tmp_path_factory):
    """Rules `cellsup learn` made from one data set, and another set to score them on."""
    d = tmp_path_factory.mktemp("guarded")
    T, y = make_traces(40, seed=4)
    data = d / "new.data"
    write_uci(Dataset(np.round(T), list(y)), data)
    clp = d / "learned-toy.clp"
    r = _cellsup("learn", str(data), "--out", str(clp))
    assert r.returncode == 0, r.stderr
    return d, data, clp.read_text()


def _with(d: Path, base: str, extra: str, name: str) -> Path:
    p = d / name
    p.write_text(base + extra)
    return p


def test_rules_that_crash_clips_are_a_kb310_fault_of_their_file(toy):
    d, data, base = toy
    evil = _with(d, base, CRASH, "evil.clp")
    r = _cellsup("evaluate", "--rules", str(evil), str(data))
    assert r.returncode == 1 and "Traceback" not in r.stderr, r.stderr[-2000:]
    assert r.stderr.strip() == (f"{evil}: [KB310] the rules crashed CLIPS with a segmentation fault while "
                                f"classifying the examples (in a separate process): nothing was scored")
    assert r.stdout == ""


def test_rules_that_never_come_to_rest_are_stopped_by_the_firing_budget(toy):
    d, data, base = toy
    restless = _with(d, base, RESTLESS, "restless.clp")
    r = _cellsup("evaluate", "--rules", str(restless), str(data))
    assert r.returncode == 1 and "Traceback" not in r.stderr, r.stderr[-2000:]
    assert r.stderr.startswith(f"{restless}: [KB310] the rules went past a budget (the run was stopped after")
    assert "zz-again" in r.stderr and "nothing was scored" in r.stderr


def test_a_spinning_test_ce_is_stopped_and_the_caller_goes_on(toy, tmp_path):
    # The test CE spins while the examples' facts are asserted (no run yet): the
    # guardian times the assertions too. The caller, here a script using the Python
    # API, gets the KB310 error and scores good rules after it.
    d, data, base = toy
    hang = _with(d, base, HANG, "hang.clp")
    good = _with(d, base, "", "good.clp")
    marker = tmp_path / "went-on"
    script = textwrap.dedent(f"""
        import json, sys
        from engine.clips import ClipsError
        from engine.learned_rules import score
        from learning.features import FeatureExtractor
        from learning.formats import read_uci
        ds = read_uci({str(data)!r})
        fx = FeatureExtractor()
        X = fx.transform(ds.traces)
        try:
            score([{str(hang)!r}], X, fx.names_, labels=ds.labels, seconds=3)
        except ClipsError as exc:
            print(json.dumps([str(d) for d in exc.diagnostics]))
        r = score([{str(good)!r}], X, fx.names_, labels=ds.labels)
        open({str(marker)!r}, "w").write(str(r.n_examples))
    """)
    r = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=90, cwd=str(ROOT))
    assert r.returncode == 0, r.stderr[-2000:]
    (diag,) = json.loads(r.stdout)
    assert diag == (f"{hang}: [KB310] a run of the rules did not end within its time budget of 3 s (the "
                    f"guardian stopped it) while classifying the examples (in a separate process): "
                    f"nothing was scored")
    assert marker.read_text() == "40" and "Traceback" not in r.stderr


def test_trust_runs_the_rules_unchecked_in_the_process(toy, tmp_path):
    # A rule that writes a file: refused unread by the safety check, run with --trust.
    d, data, base = toy
    marker = tmp_path / "MARKER"
    writer = _with(d, base, f'(defrule zz-mark (feature (episode 0) (name mean_Fz_1of3)) => '
                            f'(open "{marker}" zz-out "w") (printout zz-out "x") (close zz-out))\n', "writer.clp")
    r = _cellsup("evaluate", "--rules", str(writer), str(data))
    assert r.returncode == 1 and "[KB4" in r.stderr and "Traceback" not in r.stderr, r.stderr[-2000:]
    assert not marker.exists()
    r = _cellsup("evaluate", "--trust", "--rules", str(writer), str(data), "--json")
    assert r.returncode == 0, r.stderr[-2000:]
    assert marker.read_text() == "x" and json.loads(r.stdout)["n_examples"] == 40


def test_guarded_and_trusted_scores_are_the_same(toy):
    d, data, base = toy
    good = _with(d, base, "", "same.clp")
    guarded = _cellsup("evaluate", "--rules", str(good), str(data), "--json")
    trusted = _cellsup("evaluate", "--trust", "--rules", str(good), str(data), "--json")
    assert guarded.returncode == trusted.returncode == 0, guarded.stderr + trusted.stderr
    a, b = json.loads(guarded.stdout), json.loads(trusted.stdout)
    assert a == b and a["n_examples"] == 40 and a["rules_fired"]
