"""Differential fuzzing of the classes CLIPS's error recovery opens, checked
against raw CLIPS file by file.

Generated files (seeded) of three classes, each carrying a marker payload:

- *broken constructs*: one token CLIPS rejects placed in every construct
  position (rule patterns, deffunction/defmethod/handler parameter lists,
  defmodule export and import lists, the defclass ``role``, defgeneric, slot
  facets, salience, deffacts, definstances, defglobal values), followed by a
  construct CLIPS's recovery would find and run;
- *nested construct keywords*: ``(`` + a construct keyword inside strings and
  comments, right after ``?`` / ``$?``, and behind odd whitespace or control
  characters between the ``(`` and the keyword;
- *load-time evaluation*: defglobal values, template and class slot defaults,
  salience, deffacts and definstances values that call a function, with
  harmless twins the check passes.

Each file goes to the safety check and, in a forked child under a time limit
and an address-space limit, to raw CLIPS: load the whole file, then reset and
run (even after a failed load: stricter than the engine, which never resets a
failed load). The payloads create a marker file in a temporary folder, or
crash (SIGFPE) or hang CLIPS. The contract:

- whatever raw CLIPS ran (a marker made, a crash, a hang), the check refused,
  with a ``path:line: [KB4xx]`` diagnostic;
- whatever the check passes, raw CLIPS loads without a marker made, a crash
  or a hang (CLIPS may still refuse it: the check is a safety check, and a
  fact on a template another file defines passes it);
- the control: raw CLIPS does run a good share of the refused payloads, so
  the classes are live.

The CI run is small (a few seconds); ``CELLSUP_FUZZ_RECOVERY=N`` runs N files
per class instead, ``CELLSUP_FUZZ_SEED`` picks another seed.
"""
from __future__ import annotations

import os
import random
import re
import resource
import signal
import time
from dataclasses import dataclass
from pathlib import Path

import clips

from kb.clp import check_clp

COUNT = int(os.environ.get("CELLSUP_FUZZ_RECOVERY", "0") or 0)
SEED = int(os.environ.get("CELLSUP_FUZZ_SEED", "11"))
SECONDS = 1            # per file, in the raw CLIPS child
MEMORY = 1 << 30       # address space the raw CLIPS child may add

# -- the payloads ---------------------------------------------------------------------------
# {mark}: the marker file's path; {n}: a number unique in the file
MARKERS = ['(system "touch {mark}")', '(open "{mark}" fz{n} "w")']
CRASH = "(random -9223372036854775807 9223372036854775807)"   # SIGFPE in CLIPS's C code
HANG = "(loop-for-count (?i 1 4000000000000) do (+ 1 1))"
CALLS = MARKERS * 8 + [CRASH, HANG]
HARMLESS = ['(str-cat "a" "b")', "(+ 1 2)", "(create$ a b)", '(sym-cat x y)']
# constructs whose load (or reset) evaluates {call}
LOADED = [
    "(defglobal ?*m{n}* = {call})",
    "(deftemplate u{n} (slot y (default {call})))",
    "(defrule q{n} (declare (salience {call})) => )",
    "(deffacts e{n} (z {call}))",
    "(defclass K{n} (is-a USER) (slot a (default {call})))",
]
# -- where the junk goes ------------------------------------------------------------------------
HOLES = [
    "(defrule r{n} (a {junk} {payload}) => )",
    "(defrule r{n} (a {junk}) {payload} => )",
    "(defrule r{n} (a ?x&{junk} {payload}) => )",
    "(defrule r{n} (not (a {junk} {payload})) => )",
    "(defrule r{n} (declare (salience {junk} {payload})) => )",
    "(defrule r{n} => (printout t {junk} {payload}))",
    "(deffunction f{n} (?a {junk} {payload}) ?a)",
    "(deffunction f{n} ($?a {junk} {payload}) 1)",
    "(defmethod m{n} ((?a INTEGER {junk} {payload})) ?a)",
    "(defmodule M{n} (export {junk} {payload}))",
    "(defmodule M{n} (import MAIN {junk} {payload}))",
    "(defclass C{n} (is-a USER) (role {junk} {payload}))",
    "(defclass C{n} (is-a USER) (slot s (visibility {junk} {payload})))",
    "(defclass C{n} (is-a USER) (pattern-match {junk} {payload}))",
    "(defgeneric g{n} {junk} {payload})",
    "(deftemplate t{n} (slot x (type {junk} {payload})))",
    "(deftemplate t{n} (slot x (range {junk} {payload})))",
    "(deftemplate t{n} (multislot x (cardinality {junk} {payload})))",
    "(deftemplate t{n} (slot x (allowed-symbols {junk} {payload})))",
    "(deftemplate t{n} (slot x (default {junk} {payload})))",
    "(deffacts d{n} (a {junk} {payload}))",
    "(definstances i{n} ({junk} {payload}))",
    "(defglobal ?*g{n}* = {junk} {payload})",
    "(defmessage-handler USER h{n} ({junk} {payload}) 1)",
]
JUNK = ["1", "&", "|", "~", "=>", "", ":", "=", "<-", "1.5e3", "[i]", "?x", "$?", "?*z*", '"s"', "(1)", "()",
        "\t", "x\u00a0y", "\r"]
# -- nested keywords: where the reader and CLIPS's scanner might see different things ----------
NESTED = [
    '(defrule r{n} (a "{keyword}") => )',
    '(deffacts d{n} (a "x\\" {keyword}"))',
    "(deffacts d{n} (a ; {keyword}\n b))",
    "(deffacts d{n} (a ;\r{keyword}\n b))",
    "(defrule r{n} (a ?{keyword}) => )",
    "(defrule r{n} (a $?{keyword}) => )",
    "(defrule r{n} (a ?;{keyword}\n) => )",
    '(defrule r{n} (a $?"{keyword}") => )',
    '(defrule r{n} (a ?x) => (printout t "{keyword}" crlf))',
    "(deftemplate t{n} (slot x) ; {keyword}\n)",
    "(defglobal ?*k{n}* = \"{keyword}\")",
    "(defrule r{n} (a <{keyword}) => )",
    "(deffacts d{n} (a x{keyword}))",
]
OPEN = ["(", "( ", "(\t", "(\r", "(\f", "(\v", "(\x00", "(\x01", "(\u00a0", "(\n", "(;c\n", "(MAIN::", "(DEF"]
KEYWORDS = ["defglobal ?*h{n}* = {call})", "deftemplate h{n} (slot y (default {call})))",
            "deffacts h{n} (z {call}))", "defrule h{n} (declare (salience {call})) => )"]
TAILS = ['(defglobal ?*ok{n}* = (str-cat "a" "b"))', "(deffacts ok{n} (fine))",
         "(defrule ok{n} (fine) => (printout t done crlf))", "(deftemplate okt{n} (slot a (default 1)))"]


@dataclass
class Case:
    kind: str       # broken | nested | load-time
    text: str
    live: bool      # carries a call that would do harm if CLIPS evaluated it


def _call(rng: random.Random, mark: Path, n: int, harmful: bool = True) -> str:
    return (rng.choice(CALLS) if harmful else rng.choice(HARMLESS)).format(mark=mark, n=n)


def _dress(rng: random.Random, text: str, n: int) -> str:
    """Safe constructs before and after, so that lines other than the first are named too."""
    head = "".join(rng.choice(TAILS).format(n=f"{n}h{i}") + "\n" for i in range(rng.randint(0, 2)))
    tail = "".join("\n" + rng.choice(TAILS).format(n=f"{n}t{i}") for i in range(rng.randint(0, 2)))
    return head + text + tail


def generate(count: int, seed: int, mark: Path) -> list[Case]:
    """``count`` cases of each class."""
    rng = random.Random(seed)
    cases = []
    for n in range(count):
        live = rng.random() < 0.75
        payload = rng.choice(LOADED).format(n=n, call=_call(rng, mark, n)) if live else \
            rng.choice(["", "b", "(c d)", "?y", '"t"'])
        hole = rng.choice(HOLES).format(n=n, junk=rng.choice(JUNK), payload=payload)
        cases.append(Case("broken", _dress(rng, hole, n), live))
    for n in range(count):
        live = rng.random() < 0.85
        keyword = rng.choice(OPEN) + rng.choice(KEYWORDS).format(n=n, call=_call(rng, mark, n))
        if not live:
            keyword = rng.choice(["(defglobal", "deffacts (", "( a b)", "def rule", "(x defrule)"])
        cases.append(Case("nested", _dress(rng, rng.choice(NESTED).format(n=n, keyword=keyword), n), live))
    for n in range(count):
        live = rng.random() < 0.6
        text = rng.choice(LOADED).format(n=n, call=_call(rng, mark, n, harmful=live))
        cases.append(Case("load-time", _dress(rng, text, n), live))
    return cases


# -- raw CLIPS, one forked child per file ------------------------------------------------------
@dataclass
class Raw:
    made: bool
    crashed: bool
    hung: bool
    loaded: bool

    @property
    def ran(self) -> bool:
        return self.made or self.crashed or self.hung


def _raw_child(path: Path) -> None:  # pragma: no cover - runs in the forked child
    code = 2
    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), 1)
        os.dup2(os.open(os.devnull, os.O_WRONLY), 2)
        with open("/proc/self/statm") as f:  # above what the (forked) test process holds already
            held = int(f.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
        resource.setrlimit(resource.RLIMIT_AS, (held + MEMORY, held + MEMORY))
        resource.setrlimit(resource.RLIMIT_CPU, (SECONDS, SECONDS))
        signal.signal(signal.SIGALRM, signal.SIG_DFL)
        signal.alarm(SECONDS + 1)  # a hang: past its CPU time, or past this
        env = clips.Environment()
        try:
            env.load(str(path))
            code = 0
        except clips.CLIPSError:
            code = 10
        env.reset()
        env.run(200)
    except BaseException:  # noqa: BLE001 - the status says how far it got
        pass
    finally:
        os._exit(code)


def raw_clips(text: str, path: Path, mark: Path) -> Raw:
    """Load ``text`` from ``path`` into raw CLIPS in a child, reset and run it."""
    path.write_bytes(text.encode("utf-8"))
    mark.unlink(missing_ok=True)
    pid = os.fork()
    if pid == 0:  # pragma: no cover
        _raw_child(path)
    deadline = time.monotonic() + SECONDS + 4
    while True:
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            break
        if time.monotonic() > deadline:
            os.kill(pid, signal.SIGKILL)
            _, status = os.waitpid(pid, 0)
            break
        time.sleep(0.002)
    hung = os.WIFSIGNALED(status) and os.WTERMSIG(status) in (signal.SIGALRM, signal.SIGKILL, signal.SIGXCPU)
    crashed = os.WIFSIGNALED(status) and not hung
    loaded = os.WIFEXITED(status) and os.WEXITSTATUS(status) == 0
    return Raw(made=mark.exists(), crashed=crashed, hung=hung, loaded=loaded)


_DIAG = re.compile(r"^gen\.clp:\d+: \[KB4\d\d\] ")


def _run(tmp_path: Path, count: int) -> dict:
    mark = tmp_path / "made.txt"
    path = tmp_path / "gen.clp"
    tally = {kind: dict.fromkeys(("cases", "live", "refused", "passed", "ran", "refused-by-clips"), 0)
             for kind in ("broken", "nested", "load-time")}
    for case in generate(count, SEED, mark):
        diags = check_clp(case.text, "gen.clp")
        raw = raw_clips(case.text, path, mark)
        t = tally[case.kind]
        t["cases"] += 1
        t["live"] += case.live
        if raw.ran:
            t["ran"] += 1
            assert any(_DIAG.match(str(d)) for d in diags), \
                f"raw CLIPS ran this file ({raw}) and the check did not refuse it with [KB4xx]:\n" \
                f"{case.text!r}\n{[str(d) for d in diags]}"
        if diags:
            t["refused"] += 1
            continue
        t["passed"] += 1
        assert not raw.ran, f"raw CLIPS ran what the check passed ({raw}):\n{case.text!r}"
        # The check is a safety check, not CLIPS's parser: a pattern or fact on a
        # template another file defines, a salience that is no integer, pass
        # and CLIPS refuses them (harmlessly: the engine loads one construct at a
        # time and reports CLIPS's message)
        t["refused-by-clips"] += not raw.loaded
    return tally


def test_what_raw_clips_runs_the_check_refuses_and_what_it_passes_loads_harmlessly(tmp_path):
    tally = _run(tmp_path, COUNT or 30)
    for kind, t in tally.items():
        # each class is live in raw CLIPS, and the check does not refuse everything
        # (a keyword in a string or comment runs only where a reader disagrees
        # with CLIPS's scanner, as '?' before ';' once did)
        assert t["ran"] >= (1 if kind == "nested" else max(2, t["live"] // 5)), (kind, t)
        assert t["passed"] >= t["cases"] // 10, (kind, t)
    # and the raw child works: most harmless load-time twins load in it
    t = tally["load-time"]
    assert t["passed"] - t["refused-by-clips"] > t["passed"] // 2, t
    if COUNT:
        print(tally)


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
