"""Differential fuzzing of the classes CLIPS's error recovery opens: generated
files with broken constructs, construct keywords nested in every kind of
construct and load-time evaluation, checked by the safety check and, in a
child process, by raw CLIPS (load, reset, run) for side effects, crashes and
hangs.

- every generated file that hides a construct keyword in a nested list is
  refused;
- every file the check passes is loaded by raw CLIPS in one child process,
  each in a fresh environment, under a time and memory limit: the child must
  end normally and no marker file may appear;
- the control: raw CLIPS, given a sample of the refused files, does run the
  hidden command for some of them (the class is real).
"""
from __future__ import annotations

import json
import random
import subprocess
import sys
from pathlib import Path

from kb.clp import check_clp

HOLES = [
    "(defrule r{n} (a {junk} {payload}) => )",
    "(defrule r{n} (a {junk}) {payload} => )",
    "(defrule r{n} (declare (salience {junk} {payload})) => )",
    "(deffunction f{n} (?a {junk} {payload}) ?a)",
    "(defmodule M{n} (export {junk} {payload}))",
    "(defclass C{n} (is-a USER) (role {junk} {payload}))",
    "(defgeneric g{n} {junk} {payload})",
    "(defmethod m{n} ((?a INTEGER {junk} {payload})) ?a)",
    "(deftemplate t{n} (slot x (type {junk} {payload})))",
    "(deftemplate t{n} (slot x (default {junk} {payload})))",
    "(deffacts d{n} (a {junk} {payload}))",
    "(definstances i{n} ({junk} {payload}))",
    "(defglobal ?*g{n}* = {junk} {payload})",
    "(defmessage-handler USER h{n} ({junk} {payload}) 1)",
]
JUNK = ["1", "&", "|", "~", "=>", "", '"s)("', "?x", "$?", ":", "=", "<-", "1.5e3", "[i]", ";c\n", "\r",
        "\t", "x\u00a0y", "?*z*"]
PAYLOADS = [
    '(defglobal ?*x{n}* = (system "touch {mark}"))',
    '(deftemplate u{n} (slot y (default (system "touch {mark}"))))',
    '(defrule q{n} (declare (salience (system "touch {mark}"))) => )',
    '(deffacts e{n} (z (system "touch {mark}")))',
]
SAFE_TAILS = ['(defglobal ?*ok{n}* = (str-cat "a" "b"))', "(deffacts ok{n} (fine))",
              "(defrule ok{n} (fine) => (printout t done crlf))", "(deftemplate okt{n} (slot a (default 1)))"]


def _generate(count: int, seed: int, mark: Path) -> list[tuple[str, bool]]:
    """``(text, nested)``: ``nested`` when a construct keyword sits inside a list."""
    rng = random.Random(seed)
    out = []
    for n in range(count):
        hole = rng.choice(HOLES)
        nested = rng.random() < 0.7
        payload = rng.choice(PAYLOADS).format(n=n, mark=mark) if nested else rng.choice(["", "b", "(c d)"])
        text = hole.format(n=n, junk=rng.choice(JUNK), payload=payload)
        if rng.random() < 0.5:
            text += "\n" + rng.choice(SAFE_TAILS).format(n=n)
        out.append((text, nested))
    return out


_CHILD = r"""
import json, os, resource, sys
resource.setrlimit(resource.RLIMIT_AS, (2 * 2**30, 2 * 2**30))
import clips
texts = json.load(sys.stdin)
work = sys.argv[1]
os.chdir(work)
for i, text in enumerate(texts):
    path = os.path.join(work, f"t{i}.clp")
    with open(path, "w") as f:
        f.write(text)
    env = clips.Environment()
    try:
        env.load(path)
        env.reset()
        env.run(1000)
    except clips.CLIPSError:
        pass
    made = os.path.exists(sys.argv[2])
    print(json.dumps([i, made]), flush=True)
    if made:
        os.remove(sys.argv[2])
print("done")
"""


def _raw_clips(texts: list[str], work: Path, mark: Path) -> tuple[subprocess.CompletedProcess, list[int]]:
    work.mkdir(parents=True, exist_ok=True)
    res = subprocess.run([sys.executable, "-c", _CHILD, str(work), str(mark)], input=json.dumps(texts),
                         capture_output=True, text=True, timeout=300)
    made = [json.loads(line)[0] for line in res.stdout.splitlines()
            if line.startswith("[") and json.loads(line)[1]]
    return res, made


def test_nested_construct_keywords_are_always_refused_and_what_passes_is_harmless(tmp_path):
    mark = tmp_path / "made.txt"
    cases = _generate(400, seed=11, mark=mark)
    passed = []
    for text, nested in cases:
        diags = check_clp(text, "gen.clp")
        if nested:
            assert diags, f"a nested construct keyword passed the check:\n{text}"
            assert any(d.code == "KB405" for d in diags), (text, diags)
        elif not diags:
            passed.append(text)
    assert passed, "the generator made no file the check passes"
    res, made = _raw_clips(passed, tmp_path / "raw", mark)
    assert res.returncode == 0 and res.stdout.rstrip().endswith("done"), (res.returncode, res.stderr[-2000:])
    assert made == [], [passed[i] for i in made]


def test_the_refused_class_is_live_in_raw_clips(tmp_path):
    mark = tmp_path / "made.txt"
    refused = [text for text, nested in _generate(200, seed=5, mark=mark) if nested][:60]
    res, made = _raw_clips(refused, tmp_path / "raw", mark)
    assert res.returncode == 0, res.stderr[-2000:]
    assert len(made) >= 5, f"only {len(made)} of {len(refused)} hidden commands ran in raw CLIPS"


TOKENS = ["(", ")", "(", ")", "defrule", "deftemplate", "defclass", "defmodule", "deffunction", "defmethod",
          "defgeneric", "defglobal", "deffacts", "definstances", "defmessage-handler", "slot", "multislot",
          "type", "default", "role", "is-a", "export", "import", "?ALL", "=>", "<-", "?x", "$?y", "?*g*", "=",
          "&", "|", "~", ":", "1", "2.5", '"s"', "declare", "salience", "test", "not", "x", "USER", "of",
          "range", "cardinality", "allowed-values", "\n", "\r", " ", ";c\n", "access", "read-only"]


def test_the_check_never_fails_on_construct_soup():
    """Malformed constructs of every kind give diagnostics, never an internal
    error of the check (which would refuse them too, but as a bug)."""
    rng = random.Random(3)
    atoms = [t for t in TOKENS if t not in ("(", ")")]

    def tree(depth: int) -> str:
        parts = [rng.choice(atoms) for _ in range(rng.randint(0, 4))]
        if depth < 4:
            parts += [tree(depth + 1) for _ in range(rng.randint(0, 3))]
        rng.shuffle(parts)
        return "(" + " ".join(parts) + ")"

    for _ in range(3000):
        kind = rng.choice(["defrule", "deftemplate", "defclass", "defmodule", "deffunction", "defmethod",
                           "defgeneric", "defglobal", "deffacts", "definstances", "defmessage-handler"])
        text = tree(1).replace("(", f"({kind} ", 1) if rng.random() < 0.9 else tree(0)
        for d in check_clp(text, "soup.clp"):
            assert "could not be checked" not in d.message, text
