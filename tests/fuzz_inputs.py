"""Fuzz targets and input strategies shared by the ``test_fuzz_*`` tests and
``bench/bench_reliability.py`` (which runs the same targets for longer).

A *target* takes one input text and feeds it to one of cellsup's readers the
way a user's file would reach it. The contract every reader must keep: it
returns, or it raises an :class:`~kb.errors.InputError` (the project's own
error, printed as ``path:line: [CODE] message``), within a bounded time.
Anything else (``KeyError``, ``RecursionError``, ``UnicodeDecodeError``, a
hang) is a bug. :func:`feed` enforces that contract.

Inputs are drawn two ways: *mutations* of real files (the built-in KB, the
example plans, the corpora; cut into slices of a few lines so that each
example is small and fast) and plain random text over an alphabet rich in the
characters that matter to YAML, CLIPS and the data formats.
"""
from __future__ import annotations

import atexit
import contextlib
import functools
import shutil
import signal
import tempfile
from pathlib import Path
from typing import Callable

from hypothesis import strategies as st

from kb.errors import Diagnostic, InputError

ROOT = Path(__file__).resolve().parent.parent
KB = ROOT / "kb"

#: Seconds one input may take before it counts as a hang.
TIME_LIMIT = 5.0

SYNTAX_CHARS = ' \n\t:-[]{},#&*!|>\'"%@`?()<=;~$.0123456789eE+/\\\x00\r\u00e9abcnxyz_'


class Hang(Exception):
    """An input took longer than :data:`TIME_LIMIT`."""


@contextlib.contextmanager
def bounded(seconds: float = TIME_LIMIT):
    """Raise :class:`Hang` in the main thread if the block runs past ``seconds``."""
    def on_alarm(signum, frame):
        raise Hang(f"input took more than {seconds} s")

    old = signal.signal(signal.SIGALRM, on_alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


# ------------------------------------------------------------------ seeds
def _slices(text: str, sizes=(3, 8, 20)) -> list[str]:
    """Windows of a few lines over ``text``: small, valid-looking inputs."""
    lines = text.splitlines(keepends=True)
    out = []
    for size in sizes:
        for start in range(0, max(1, len(lines) - size + 1), max(1, size)):
            out.append("".join(lines[start:start + size]))
    return out


def _read(paths) -> list[str]:
    return [p.read_text(encoding="utf-8", errors="replace") for p in paths if p.is_file()]


@functools.lru_cache(maxsize=None)
def seeds(kind: str) -> tuple[str, ...]:
    """Seed texts of ``kind`` (whole small files and slices of big ones)."""
    tests = ROOT / "tests"
    if kind == "taxonomy":
        texts = _read([KB / "taxonomy.yaml", *sorted((tests / "kb" / "bad" / "taxonomy").glob("*.yaml"))])
        head = "nodes:\n"
        return tuple({t if t.startswith("nodes") else head + t for t in _slices(texts[0])} | set(texts[1:]))
    if kind == "causal":
        return tuple(_slices(_read([KB / "causal.yaml"])[0], (6, 12)) + _read([tests / "kb" / "bad" / "kb-refs" / "causal.yaml"]))
    if kind == "operators":
        return tuple(_slices(_read([KB / "operators.yaml"])[0], (12, 24)))
    if kind == "sensors":
        return tuple(_read([KB / "sensors.yaml", tests / "kb" / "bad" / "kb-refs" / "sensors.yaml"]))
    if kind == "domain":
        return tuple(_read(sorted((KB / "domains").glob("*.yaml")) + sorted((tests / "kb" / "bad" / "domains").glob("*.yaml"))))
    if kind == "cell":
        return tuple(_slices(_read([KB / "cell" / "frames.yaml"])[0], (10, 25)) + _read(sorted((tests / "cell" / "bad").glob("*.yaml"))))
    if kind == "plan":
        return tuple(_read(sorted((ROOT / "examples" / "plans").glob("*.yaml")) + sorted((tests / "engine" / "bad" / "plans").glob("*.yaml"))))
    if kind == "answers":
        doc = (ROOT / "engine" / "tutor" / "answers.py").read_text()
        example = doc[doc.index("    answers:\n"):doc.index(":func:`parse_answers`")].replace("\n    ", "\n").strip() + "\n"
        return tuple([example] + _read(sorted((tests / "engine" / "bad" / "answers").glob("*.yaml"))))
    if kind == "mix":
        doc = (ROOT / "docs" / "usage-supervisor.md").read_text()
        example = doc[doc.index("### Mix files"):]
        example = example[example.index("```yaml\n") + 8:example.index("```\n", example.index("```yaml"))]
        return tuple([example] + _read(sorted((tests / "engine" / "bad" / "mix").glob("*.yaml"))))
    if kind == "clp":
        rules = sorted((KB / "rules").glob("*.clp"))
        texts = _read(sorted((tests / "kb" / "attacks").glob("*.clp")) + sorted((tests / "engine" / "clp").glob("*.clp")))
        for t in _read(rules):
            texts.extend(_slices(t, (6, 15)))
        return tuple(texts)
    if kind == "uci":
        ok = "normal\n" + "\t-1\t-1\t63\t-3\t-1\t0\n" * 15 + "\n\ncollision\n" + "\t0\t2\t-61\t1\t-3\t0\n" * 15 + "\n"
        return (ok,) + tuple(_read(sorted((tests / "learning" / "bad").glob("uci-*.data"))))
    if kind == "paper":
        ok = "# features: a b c\nbehavior = normal\n1 2 3.\nbehavior = failure\nfailure_type = collision\n-4 5e1 6 .\n"
        return (ok,) + tuple(_read(sorted((tests / "learning" / "bad").glob("paper-*.txt"))))
    raise KeyError(kind)


# ------------------------------------------------------------------ strategies
@st.composite
def mutated(draw, kind: str) -> str:
    """A seed of ``kind`` with one to four random edits."""
    text = draw(st.sampled_from(seeds(kind)))
    for _ in range(draw(st.integers(1, 4))):
        op = draw(st.sampled_from(("insert", "delete", "replace", "dup-line", "swap-lines", "truncate")))
        n = len(text)
        i = draw(st.integers(0, n))
        if op == "insert":
            text = text[:i] + draw(st.text(SYNTAX_CHARS, min_size=1, max_size=8)) + text[i:]
        elif op == "delete" and n:
            j = draw(st.integers(i, min(n, i + 12)))
            text = text[:i] + text[j:]
        elif op == "replace" and n:
            text = text[:i] + draw(st.sampled_from(SYNTAX_CHARS)) + text[i + 1:]
        elif op in ("dup-line", "swap-lines"):
            lines = text.splitlines(keepends=True)
            if lines:
                a = draw(st.integers(0, len(lines) - 1))
                b = draw(st.integers(0, len(lines) - 1))
                if op == "dup-line":
                    lines.insert(b, lines[a])
                else:
                    lines[a], lines[b] = lines[b], lines[a]
                text = "".join(lines)
        elif op == "truncate":
            text = text[:i]
    return text


def inputs(kind: str):
    """Mutated seeds most of the time, and sometimes random text."""
    return st.one_of(mutated(kind), mutated(kind), mutated(kind), st.text(SYNTAX_CHARS, max_size=200))


# ------------------------------------------------------------------ targets
_WORK = Path(tempfile.mkdtemp(prefix="cellsup-fuzz-"))
atexit.register(shutil.rmtree, _WORK, ignore_errors=True)


def _file(name: str, text: str) -> Path:
    p = _WORK / name
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(text, encoding="utf-8", errors="surrogatepass")
    return p


@functools.lru_cache(maxsize=None)
def _kb():
    from kb.loader import load_kb

    return load_kb()


def _checker_target(reader: Callable) -> Callable[[str], None]:
    def run(text: str) -> None:
        from kb.yamlio import Checker

        chk = Checker()
        reader(text, chk)
        for d in chk.diagnostics:  # collected problems must be well-formed too
            assert isinstance(d, Diagnostic) and d.code[:2].isalpha(), d
        if chk.diagnostics:
            raise InputError(diagnostics=chk.diagnostics)
    return run


def _taxonomy(text, chk):
    from kb.readers import read_taxonomy

    read_taxonomy(_file("taxonomy.yaml", text), chk, domains=_kb().domains)


def _causal(text, chk):
    from kb.readers import read_causal

    read_causal(_file("causal.yaml", text), chk, _kb().taxonomy, _kb().sensors)


def _operators(text, chk):
    from kb.readers import read_operators

    read_operators(_file("operators.yaml", text), chk, _kb().taxonomy, _kb().sensors)


def _sensors(text, chk):
    from kb.readers import read_sensors

    read_sensors(_file("sensors.yaml", text), chk)


def _domain(text, chk):
    from kb.domains import parse_domain
    from kb.yamlio import parse_yaml

    parse_domain(parse_yaml(text, "domain.yaml"), chk)


def _clp(text: str) -> None:
    from kb.clp import assert_safe, check_clp

    diags = check_clp(text, "fuzz.clp")  # must never raise
    assert all(d.code.startswith("KB") for d in diags)
    if diags:
        try:
            assert_safe(text, "fuzz.clp")
        except InputError:
            pass
        else:
            raise AssertionError("assert_safe accepted what check_clp refused")


def _cell(text: str) -> None:
    from cell.model import load_cell_model

    load_cell_model([_file("cell.yaml", text)])


def _plan(text: str) -> None:
    from engine.plans import parse_plan

    parse_plan(text, path="plan.yaml", operators=_kb().operators)


def _answers(text: str) -> None:
    from engine.tutor import ScriptedOperator

    ScriptedOperator.parse(text, path="answers.yaml", kb=_kb())


@functools.lru_cache(maxsize=1)
def _plan_tree():
    from engine.plans import builtin_plan_path, load_plan

    return load_plan(builtin_plan_path(), kb=_kb())


def _mix(text: str) -> None:
    from engine.campaign import Mix

    Mix.parse(text, path="mix.yaml", plan=_plan_tree())


def _uci(text: str) -> None:
    from learning.formats import read_uci

    read_uci(_file("x.data", text))


def _paper(text: str) -> None:
    from learning.formats import read_paper

    read_paper(_file("x.txt", text))


#: name -> (seed kind, target)
TARGETS: dict[str, tuple[str, Callable[[str], None]]] = {
    "taxonomy": ("taxonomy", _checker_target(_taxonomy)),
    "causal": ("causal", _checker_target(_causal)),
    "operators": ("operators", _checker_target(_operators)),
    "sensors": ("sensors", _checker_target(_sensors)),
    "domain": ("domain", _checker_target(_domain)),
    "clp": ("clp", _clp),
    "cell-model": ("cell", _cell),
    "plan": ("plan", _plan),
    "answers": ("answers", _answers),
    "mix": ("mix", _mix),
    "uci": ("uci", _uci),
    "paper": ("paper", _paper),
}


def feed(name: str, text: str) -> str:
    """Run target ``name`` on ``text`` under the contract; returns ``"ok"`` or the error code."""
    _, target = TARGETS[name]
    with bounded():
        try:
            target(text)
        except InputError as exc:
            assert exc.diagnostics and all(isinstance(d, Diagnostic) for d in exc.diagnostics)
            str(exc)  # must format
            return exc.code
    return "ok"


def make_test(name: str, max_examples: int):
    """A hypothesis test of target ``name`` (used by the ``test_fuzz_*`` modules)."""
    from hypothesis import HealthCheck, given, settings

    kind, _ = TARGETS[name]

    @settings(max_examples=max_examples, deadline=None, database=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
    @given(text=inputs(kind))
    def test(text):
        feed(name, text)

    test.__name__ = f"test_fuzz_{name.replace('-', '_')}"
    test.__doc__ = f"Random and mutated {kind} inputs: only InputError, never a crash or a hang."
    return test
