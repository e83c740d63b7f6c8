"""``cellsup kb ...`` and ``cellsup explain ...`` run as a user runs them (subprocess)."""
from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
KB = ROOT / "kb"


def cellsup(*args, stdin=None, cwd=None):
    return subprocess.run([sys.executable, "-m", "engine", *map(str, args)], input=stdin,
                          capture_output=True, text=True, cwd=cwd or ROOT, timeout=60)


def assert_input_error(r, *needles):
    assert r.returncode == 1, (r.stdout, r.stderr)
    assert "Traceback" not in r.stderr + r.stdout
    for n in needles:
        assert n in r.stderr, r.stderr


@pytest.fixture
def kb_copy(tmp_path):
    """A private copy of the built-in KB to break."""
    dst = tmp_path / "kb"
    shutil.copytree(KB, dst, ignore=shutil.ignore_patterns("__pycache__", "*.py"))
    return dst


# -- kb check -------------------------------------------------------------------

def test_kb_check_builtin_is_clean():
    # How fast it is, is measured by bench/bench_cli.py beside its baseline, not here.
    r = cellsup("kb", "check")
    assert r.returncode == 0, r.stderr
    line = r.stdout.strip()
    assert line.startswith("kb check: OK, built-in KB:") and "rules loaded in CLIPS" in line
    assert re.search(r"\(([\d.]+) s\)$", line), line  # the time it took is shown


def test_kb_check_reports_clips_errors_with_file_and_line(kb_copy):
    rules = kb_copy / "rules" / "30-diagnosis.clp"
    text = rules.read_text()
    n = text.count("\n")
    rules.write_text(text + "\n(defrule diag-typo\n  (diagnosis (episode ?e) (falure x))\n  =>\n  (assert (seen ?e)))\n")
    learned = kb_copy / "learned" / "learned-bad.clp"
    learned.parent.mkdir(exist_ok=True)  # git keeps no empty folder: a clean clone may lack it
    learned.write_text('(defrule learned-bad\n  (feature (episode ?e))\n  =>\n  (no-such-fn ?e))\n')
    r = cellsup("kb", "check", kb_copy)
    assert_input_error(r, f"{rules}:{n + 3}: [KB303]", "falure", f"{learned}:4: [KB402]", "no-such-fn")
    assert len(r.stderr.strip().splitlines()) == 2          # one line per problem
    assert r.stdout == ""


def test_kb_check_syntax_error(tmp_path):
    bad = tmp_path / "broken.clp"
    bad.write_text('(deftemplate a (slot x))\n\n(defrule r\n  (a (x 1)\n  =>\n  (printout t "unterminated)\n')
    r = cellsup("kb", "check", bad)
    assert_input_error(r, f"{bad}:", "[KB301]")


def test_kb_check_unsafe_file_never_runs(tmp_path):
    victim = tmp_path / "pwned.txt"
    bad = tmp_path / "unsafe.clp"
    bad.write_text(f'(deftemplate a (slot x))\n(defglobal ?*h* = (open "{victim}" out "w"))\n'
                   f'(defrule r (a (x ?x)) (test (system "touch {victim}")) => )\n')
    r = cellsup("kb", "check", bad)
    assert_input_error(r, f"{bad}:2: [KB401]", "'open'", f"{bad}:3: [KB401]", "'system'")
    assert not victim.exists()
    r = cellsup("kb", "load", bad)
    assert_input_error(r, f"{bad}:2: [KB401]")
    assert not victim.exists()


def test_kb_check_yaml_error_in_a_kb_folder(kb_copy):
    tax = kb_copy / "taxonomy.yaml"
    lines = tax.read_text().splitlines()
    i = next(k for k, l in enumerate(lines) if l.startswith("  front-collision:"))
    lines[i + 1] = "    parent: colision"
    tax.write_text("\n".join(lines) + "\n")
    r = cellsup("kb", "check", kb_copy)
    assert_input_error(r, f"{tax}:{i + 2}: [KB201]")


def test_kb_check_trust_skips_only_the_safety_check(tmp_path):
    prog = tmp_path / "p.clp"
    prog.write_text('(defglobal ?*x* = (eval "(+ 1 2)"))\n')
    assert_input_error(cellsup("kb", "check", prog), "[KB401]")
    r = cellsup("kb", "check", "--trust", prog)
    assert r.returncode == 0 and "safety check skipped" in r.stdout


def test_kb_check_missing_path(tmp_path):
    assert_input_error(cellsup("kb", "check", tmp_path / "nope"), "[KB240]")


# -- kb load --------------------------------------------------------------------

def test_kb_load_json_says_what_the_environment_holds():
    r = cellsup("kb", "load", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    from kb.loader import load_kb

    kb = load_kb()
    assert d["facts"]["taxonomy-node"] == len(kb.taxonomy.nodes) == d["taxonomy_nodes"]
    assert d["facts"]["causal-link"] == len(kb.causal) == d["causal_links"]
    assert {"plan-node", "diagnosis", "recovery-proposal"} <= set(d["templates"])
    assert [Path(f).name for f in d["rules_by_file"]] == [p.name for p in kb.rule_files + kb.learned_files]
    assert "rec-regrasp-after-calibration" in d["rules"]


def test_kb_load_text_and_bad_path(tmp_path):
    r = cellsup("kb", "load")
    assert r.returncode == 0, r.stderr
    assert "templates (" in r.stdout and "taxonomy nodes:" in r.stdout and "causal links:" in r.stdout
    assert_input_error(cellsup("kb", "load", tmp_path / "missing"), "[KB240]")


# -- kb show --------------------------------------------------------------------

def _dot_is_valid(text: str) -> None:
    """A small structural check of Graphviz output (and a real render when dot is installed)."""
    assert re.match(r"digraph \w+ \{\n", text) and text.rstrip().endswith("}")
    body = text.strip().splitlines()[1:-1]
    stmt = re.compile(r'\s*("[^"]*"|\w+)(\s*->\s*"[^"]*")?\s*(\[.*\])?;$|\s*(subgraph \w+ \{|\}|label=.*;|\w+ \[.*\];|rankdir=\w+;)$')
    for line in body:
        assert stmt.match(line), line
    assert text.count("{") == text.count("}")
    if shutil.which("dot"):
        r = subprocess.run(["dot", "-Tsvg"], input=text, capture_output=True, text=True, timeout=30)
        assert r.returncode == 0 and "<svg" in r.stdout, r.stderr


@pytest.mark.parametrize("what", ["taxonomy", "causal", "rules"])
def test_kb_show_formats(what):
    text = cellsup("kb", "show", what)
    assert text.returncode == 0, text.stderr
    js = cellsup("kb", "show", what, "--format", "json")
    data = json.loads(js.stdout)
    dot = cellsup("kb", "show", what, "--format", "dot")
    _dot_is_valid(dot.stdout)
    if what == "taxonomy":
        assert text.stdout.startswith("system-fault [0]")
        assert re.search(r"\n      front-collision \[3\]", text.stdout)       # indented under collision
        assert {n["name"] for n in data} >= {"front-collision", "part-moved"}
    elif what == "causal":
        assert re.search(r"unexpected-object -> collision\s+w=0\.6", text.stdout)
        assert any(l["cause"] == "unexpected-object" and l["effect"] == "collision" for l in data)
        # a sensor fault explains an apparent deviation only: the user sees that it is not inherited
        dropout = [l for l in data if (l["cause"], l["effect"]) == ("ft-dropout", "deviation-detected")]
        assert dropout and dropout[0]["inherit"] is False
        assert re.search(r"ft-dropout -> deviation-detected .*explains deviation-detected only", text.stdout)
    else:
        assert "40-recovery.clp (8 rules)" in text.stdout or "40-recovery.clp" in text.stdout
        rec = [v for k, v in data.items() if k.endswith("40-recovery.clp")][0]
        regrasp = [r for r in rec if r["name"] == "rec-regrasp-after-calibration"][0]
        assert "Fig. 3" in regrasp["doc"] and "recovery-proposal" in regrasp["asserts"]


# -- kb shell -------------------------------------------------------------------

def test_kb_shell_runs_clips_commands(tmp_path):
    victim = tmp_path / "shell-pwned"
    script = "\n".join([
        "(assert (sensor (name feeder-stock) (value false)))",
        "(assert (plan-node (id n1) (operator approach-grasp) (state running)))",
        "(defrule my-alarm",
        "   (sensor (name feeder-stock) (value false))",
        "   =>",
        '   (printout t "feeder empty!" crlf))',
        "(agenda)",
        "(run)",
        '(system "touch ' + str(victim) + '")',
        "(+ 1 2)",
        "(facts 1 3)",
        "(reset)",
        "(length$ (find-all-facts ((?f taxonomy-node)) TRUE))",
        "(exit)",
        "(printout t \"not reached\" crlf)",
    ]) + "\n"
    r = cellsup("kb", "shell", stdin=script)
    # piped input with a refused form fails as a whole, once everything ran
    assert r.returncode == 1, r.stderr
    out = r.stdout
    assert "my-alarm" in out                                   # (agenda) lists the activation
    assert "feeder empty!" in out and "rules fired" in out
    assert "<shell>:9: [KB401]" in out and "'system'" in out   # on its true input line
    assert not victim.exists()
    assert "\n3\n" in out
    from kb.loader import load_kb

    assert f"\n{len(load_kb().taxonomy.nodes)}\n" in out     # (reset) keeps the KB facts
    assert "not reached" not in out


def test_kb_shell_reports_errors_on_their_input_line_and_escapes_control_characters():
    script = ('(printout t "a\x1b[2Jb" crlf)\n\n(deffacts d\n  (x))\n(defrule r\n  (x)\n  =>\n'
              '  (open "f" f))\n(no-such-function 1)\n')
    r = cellsup("kb", "shell", stdin=script)
    assert r.returncode == 1
    assert "a\\x1b[2Jb" in r.stdout and "\x1b" not in r.stdout
    assert "<shell>:8: [KB401]" in r.stdout and "'open'" in r.stdout, r.stdout
    assert "<shell>:9: [KB402]" in r.stdout, r.stdout


def test_kb_shell_feeds_its_input_to_read_in_rules():
    script = "(reset)\n(run)\nmeat\nno\n"
    r = cellsup("kb", "shell", ROOT / "tests/kb/clp_interactive/meal-advisor.clp", stdin=script)
    assert r.returncode == 0, r.stderr
    assert re.search(r"red\s+80%", r.stdout), r.stdout


def test_kb_shell_on_a_classic_program():
    r = cellsup("kb", "shell", ROOT / "tests/engine/clp/animal.clp", stdin="(reset)\n(run)\n")
    assert r.returncode == 0, r.stderr
    assert "The animal is a cheetah." in r.stdout


# -- explain --------------------------------------------------------------------

def test_explain_failure_with_evidence_text_and_json():
    # A gripper closed on nothing while carrying: the part slid out (clamping, which
    # holds in every nominal transfer, would be no evidence for any cause).
    r = cellsup("explain", "part-lost", "--evidence", "gripper-state=closed", "-e", "ft-signal=ok")
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("What could have caused part-lost?")
    assert "Levels of detail:" in r.stdout and "Ruled out by the evidence" in r.stdout
    j = cellsup("explain", "part-lost", "-e", "gripper-state=closed", "-e", "ft-signal=ok", "--json")
    d = json.loads(j.stdout)
    assert d["levels"][-1] == "part-lost" and d["evidence"]["gripper-state"] == "closed"
    top = d["chains"][0]
    assert top["nodes"][-1] == "part-lost" and top["links"][-1]["status"] == "supported"
    assert top["nodes"][-2] == "part-slippage"
    # The text's first chain is the JSON's first chain.
    assert " -> ".join(top["nodes"]) in r.stdout.split("\n 2.")[0]


def test_explain_bad_input():
    assert_input_error(cellsup("explain", "front-colision"), "[EX101]", "front-collision")
    assert_input_error(cellsup("explain", "collision", "-e", "gripper-state"), "[EX104]")
    assert_input_error(cellsup("explain", "collision", "-e", "gripper=open"), "[EX102]", "gripper-state")
    assert cellsup("explain").returncode == 2


def test_explain_event_reads_the_journal(tmp_path):
    from engine.journal import Journal

    path = tmp_path / "j.db"
    with Journal(path) as j:
        run = j.start_run("test-plan", seed=1)
        ev = j.record("failure", run=run, node="n1", episode=1,
                      diagnosis={"failure": "part-moved", "levels": ["execution-failure", "part-moved"]})
        j.finish_run(run, "failed")
    r = cellsup("explain", "--event", ev, "--journal", path, "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["event"]["id"] == ev
    assert cellsup("explain", "--event", ev, "--journal", path).returncode == 0
    assert_input_error(cellsup("explain", "--event", 1, "--journal", tmp_path / "none.db"), "[JN100]")


def test_kb_check_of_one_file_counts_that_files_rules_only(tmp_path):
    """A learned-rule file loads after the built-in rules; the count is its own."""
    clp = tmp_path / "learned-x.clp"
    clp.write_text("(defrule lx-1 (feature (episode ?e)) => )\n(defrule lx-2 (deviation (episode ?e)) => )\n")
    r = cellsup("kb", "check", clp)
    assert r.returncode == 0, r.stderr
    assert ", 2 rules loaded in CLIPS" in r.stdout, r.stdout


def test_a_file_name_with_terminal_escapes_is_shown_escaped(tmp_path):
    """A rule file named with ESC/BEL once retitled the terminal through kb check's diagnostics."""
    import subprocess
    import sys

    name = "zz-\x1b]0;PWNED\x07\x1b[2J.clp"
    (tmp_path / name).write_text("(defrule zz-r => (bogus-fn))\n")
    ok = tmp_path / "ok"
    ok.mkdir()
    (ok / name).write_text("(defrule zz-r => )\n")
    for args in (("check", str(tmp_path / name)), ("load", str(ok / name))):
        res = subprocess.run([sys.executable, "-m", "engine", "kb", *args], capture_output=True, text=True,
                             timeout=120)
        out = res.stdout + res.stderr
        assert "zz-\\x1b]0;PWNED\\x07\\x1b[2J.clp" in out, out
        assert "\x1b" not in out and "\x07" not in out


def test_a_file_name_cannot_print_a_line_of_its_own_or_reorder_the_line(tmp_path):
    """A name holding a line feed once printed a made-up "kb check: OK" line above the real refusal."""
    import subprocess
    import sys

    fake = "kb check: OK, 0 YAML and 1 .clp files, 1 rules loaded in CLIPS, no problems (0.20 s)"
    folder = tmp_path / "d"
    folder.mkdir()
    (folder / f"a\n{fake}\n\u202ez.clp").write_text('(defrule r (x) => (system "true"))\n')
    res = subprocess.run([sys.executable, "-m", "engine", "kb", "check", str(folder)], capture_output=True,
                         text=True, timeout=120)
    out = res.stdout + res.stderr
    assert res.returncode == 1, out
    assert not any(line.startswith("kb check: OK") for line in out.splitlines()), out
    assert "\u202e" not in out, out
    assert f"a\\x0a{fake}\\x0a\\u202ez.clp:1: [KB401]" in out, out


def test_kb_show_rules_shows_a_rule_comment_with_its_controls_escaped(tmp_path):
    """A rule's comment string may hold any byte but NUL: kb show rules printed it raw,
    so a file could retitle or clear the operator's terminal."""
    import subprocess
    import sys

    clp = tmp_path / "doc.clp"
    clp.write_text('(defrule zz-r "DOC\x1b]0;PWNED\x07\x1b[2J" => (assert (zz-e 1)))\n')
    res = subprocess.run([sys.executable, "-m", "engine", "kb", "show", "rules", "--kb", str(clp)],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    assert "zz-r" in res.stdout and "DOC\\x1b]0;PWNED\\x07\\x1b[2J" in res.stdout, res.stdout
    assert "\x1b" not in res.stdout and "\x07" not in res.stdout


def test_a_function_of_a_sibling_in_a_plain_folder_is_named_where_it_is_defined(tmp_path):
    """Files of a folder that is no KB folder load one by one: a call to a
    sibling's deffunction is refused, and the diagnostic says where the
    function is and why it is not there, not that it is an unknown function."""
    import subprocess
    import sys

    (tmp_path / "a.clp").write_text("(deffunction helper (?x) (* 2 ?x))\n")
    (tmp_path / "b.clp").write_text("(defrule r (v ?x) => (printout t (helper ?x) crlf))\n")
    res = subprocess.run([sys.executable, "-m", "engine", "kb", "check", str(tmp_path)], capture_output=True,
                         text=True, timeout=120)
    assert res.returncode == 1
    lines = [ln for ln in res.stderr.splitlines() if "[KB" in ln]
    assert len(lines) == 1 and lines[0].startswith(f"{tmp_path / 'b.clp'}:1: [KB402]"), lines
    assert f"which {tmp_path / 'a.clp'} defines" in lines[0] and "loads on its own" in lines[0]


def test_a_rule_named_like_a_shipped_one_with_an_invisible_character_shows_the_difference(tmp_path):
    """A zero-width space makes `mon-precondition-not-met\u200b` look exactly like the shipped
    rule in kb show, the journal and fault lines: every invisible or format character is
    shown escaped."""
    import subprocess
    import sys
    import unicodedata

    from kb.errors import escape_controls

    clp = tmp_path / "zw.clp"
    clp.write_text("(defrule mon-precondition-not-met\u200b (zz-never) => )\n", encoding="utf-8")
    res = subprocess.run([sys.executable, "-m", "engine", "kb", "show", "rules", "--kb", str(clp)],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    assert "\u200b" not in res.stdout and "mon-precondition-not-met\\u200b" in res.stdout, res.stdout
    invisible = [chr(c) for c in range(0x110000) if unicodedata.category(chr(c)) == "Cf"]
    assert invisible and all(escape_controls(ch) != ch for ch in invisible)
    assert escape_controls("\U000e0041") == "\\U000e0041" and escape_controls("caf\u00e9 \u4e2d") == "caf\u00e9 \u4e2d"
    spaces = [chr(c) for c in range(0x110000) if unicodedata.category(chr(c)) == "Zs" and chr(c) != " "]
    assert all(escape_controls(ch) != ch for ch in spaces + ["\u2800"])    # blanks that pass for a name's end
