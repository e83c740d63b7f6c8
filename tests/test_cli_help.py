"""The command line a new user meets: help, examples, suggestions, flags, progress."""
from __future__ import annotations

import io
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

from engine.cli import EXAMPLES, _leaves, build_parser, main
from engine.cli.progress import Progress

CELLSUP = str(Path(sys.executable).parent / "cellsup")


def leaf_commands():
    return {" ".join(path): leaf for path, leaf in _leaves(build_parser()) if path}


def test_every_command_has_an_example_that_parses():
    leaves = leaf_commands()
    assert set(EXAMPLES) == set(leaves), "EXAMPLES and the commands differ"
    parser = build_parser()
    for name, example in EXAMPLES.items():
        # every cellsup command of the example parses (`... | cellsup kb shell`, `A && B`);
        # the last one is the command the example is for
        parts = [p.strip() for p in re.split(r"&&|\|", example.split("<")[0])]
        commands = [shlex.split(p)[1:] for p in parts if p.startswith("cellsup ")]
        assert commands, example
        for argv in commands:
            args = parser.parse_args(argv)
        assert args._parser.prog == leaves[name].prog, example


def test_help_shows_defaults_and_the_example(capsys):
    for name, leaf in leaf_commands().items():
        text = leaf.format_help()
        assert f"example:\n  {EXAMPLES[name]}" in text, name
    train = leaf_commands()["train"].format_help()
    assert "--seed SEED           default: 0" in train
    assert "(default 0.25)" in train  # a default the help text states itself is not repeated
    assert train.count("0.25") == 1


def run(argv):
    return subprocess.run([CELLSUP, *argv], capture_output=True, text=True, timeout=120)


def test_misspelt_command_and_option_get_a_suggestion():
    r = run(["dmeo"])
    assert r.returncode == 2 and "did you mean 'demo'?" in r.stderr
    r = run(["kb", "lod"])
    assert r.returncode == 2 and "did you mean 'load'?" in r.stderr
    r = run(["kb", "load", "--jsn"])
    assert r.returncode == 2
    assert "unrecognized arguments: --jsn; did you mean --json?" in r.stderr
    assert "Traceback" not in r.stderr


def test_global_flags_before_or_after_the_command(capsys):
    assert main(["kb", "load", "--json"]) == 0
    after = capsys.readouterr().out
    assert main(["--json", "kb", "load"]) == 0
    assert capsys.readouterr().out == after
    # --debug after the command: the traceback is shown instead of the one-line diagnostic
    r = run(["kb", "check", "nothere", "--debug"])
    assert r.returncode == 1 and "Traceback" in r.stderr and "KBError" in r.stderr
    r = run(["kb", "check", "nothere"])
    assert r.returncode == 1 and r.stderr.strip() == "nothere: [KB240] no such file or folder"
    # a command without JSON output says so
    r = run(["--json", "kb", "check"])
    assert r.returncode == 2 and "this command has no JSON output" in r.stderr


def test_version():
    r = run(["--version"])
    from engine.cli import version

    assert r.returncode == 0 and r.stdout.strip() == f"cellsup {version()}" and version() != "unknown"


def test_progress_plain_lines_when_not_a_terminal(monkeypatch):
    monkeypatch.setattr("engine.cli.progress.PLAIN_EVERY_S", 0.0)
    out = io.StringIO()
    with Progress(4, "episodes", stream=out, tty=False) as bar:
        for i in range(4):
            bar.update(note=f"{i} failures provoked")
    lines = out.getvalue().splitlines()
    assert "\r" not in out.getvalue()
    assert lines[-1].startswith("episodes: 4/4 (100%), 3 failures provoked")
    assert len(lines) == 4


def test_progress_bar_redraws_on_a_terminal():
    out = io.StringIO()
    with Progress(3, "folds", stream=out, tty=True) as bar:
        for _ in range(3):
            bar.update()
    text = out.getvalue()
    assert text.startswith("\r[") and text.endswith("\n") and "3/3 folds" in text


def test_progress_off(monkeypatch):
    monkeypatch.setenv("CELLSUP_PROGRESS", "off")
    out = io.StringIO()
    with Progress(3, "runs", stream=out, tty=True) as bar:
        bar.update(3)
    assert out.getvalue() == ""


def test_train_progress_in_a_log_is_plain_lines(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "CELLSUP_PROGRESS"}
    r = subprocess.run([CELLSUP, "train", "approach-ungrasp", "--episodes", "3", "--store", str(tmp_path / "s.db")],
                       capture_output=True, text=True, timeout=120, env=env)
    assert r.returncode == 0, r.stderr
    assert "\r" not in r.stderr
    # one plain line per stored episode: each is a report that the example is in the store
    assert [ln.split(",")[0] for ln in r.stderr.splitlines()] == [
        "episodes: 1/3 (33%)", "episodes: 2/3 (66%)", "episodes: 3/3 (100%)"]
    q = subprocess.run([CELLSUP, "-q", "train", "approach-ungrasp", "--episodes", "3", "--store",
                        str(tmp_path / "q.db")], capture_output=True, text=True, timeout=120, env=env)
    assert q.returncode == 0 and q.stderr == ""


def test_campaign_progress_goes_quiet_with_q(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "CELLSUP_PROGRESS"}
    argv = ["campaign", "--runs", "1", "--seed", "5", "--nominal-runs", "2"]
    loud = subprocess.run([CELLSUP, *argv, "--out", str(tmp_path / "a")], capture_output=True, text=True,
                          timeout=300, env=env)
    assert loud.returncode == 0, loud.stderr
    assert "nominal training" in loud.stderr and "run 1/1" in loud.stderr
    quiet = subprocess.run([CELLSUP, "-q", *argv, "--out", str(tmp_path / "b")], capture_output=True, text=True,
                           timeout=300, env=env)
    assert quiet.returncode == 0 and quiet.stderr == "", quiet.stderr
    assert quiet.stdout.startswith("campaign pick-and-place: 1 runs")


def test_gui_without_a_display_says_so_and_leaves_no_store(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    store = tmp_path / "s.db"
    r = subprocess.run([CELLSUP, "train", "approach-ungrasp", "--episodes", "2", "--store", str(store), "--gui"],
                       capture_output=True, text=True, timeout=120, env=env)
    assert r.returncode == 1
    assert r.stderr.startswith("--gui: [CT106] no display:")
    assert not store.exists()
    r = subprocess.run([CELLSUP, "train", "approach-ungrasp", "--episodes", "2", "--store", str(store), "--gui"],
                       capture_output=True, text=True, timeout=120, env=dict(env, DISPLAY=":97"))
    assert r.returncode == 1 and "[CT106]" in r.stderr and "DISPLAY=:97" in r.stderr
    assert not store.exists()


def test_serve_with_gui_and_no_display_says_so_and_creates_no_certificates(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    pki = tmp_path / "pki"
    r = subprocess.run([CELLSUP, "cell", "serve", "--gui", "--insecure", "--pki", str(pki),
                        "--endpoint", "opc.tcp://127.0.0.1:4999/cellsup"],
                       capture_output=True, text=True, timeout=60, env=env)
    assert r.returncode == 1
    assert r.stderr.startswith("--gui: [CT106] no display:")
    assert not pki.exists()
