"""Run the command blocks of README.md and docs/*.md and compare their output.

A *command block* is a fenced block with no language (or ``console``) whose
first line starts with ``$ ``. Every ``$ `` line (with ``\\`` continuations) is
run by bash, stdout and stderr together, in one scratch folder per document,
block after block, so later blocks see the files earlier ones wrote. The lines
after a command, up to the next ``$ ``, are its expected output. A line that
is only ``...`` stands for any number of lines.

HTML comments right above a block steer it (several may be stacked)::

    <!-- doc-test: skip: REASON -->        not run; the reason is for readers
    <!-- doc-test: needs uci -->           skipped without the UCI data
    <!-- doc-test: needs graphviz -->      skipped without Graphviz's ``dot``
    <!-- doc-test: setup: COMMAND -->      run first, output not compared
    <!-- doc-test: omit: REGEX -->         drop output lines that match (say so
                                           in the text)
    <!-- doc-test: cache -->               share the run (and the files it
                                           wrote) with identical commands
    <!-- doc-test: file NAME -->           (above any block) write its text
                                           to NAME in the scratch folder

The scratch folder holds links to the checkout's ``examples/``, ``tests/`` and
``kb/``, and ``../shared/data/uci-robot-failures`` points at the UCI data, so
the documented paths work as written. Before comparing, both sides are masked:
durations and rates (``0.08 s``, ``6 ms``, ``30.8/s``, ``3.7 runs/s``) become ``#``; the
checkout's path is shown as ``~/cellsup`` and the scratch folder as ``.``;
"drawn with Graphviz" reads as "drawn with the built-in layout".

``python -m tests.docblocks --update [FILE...]`` (or
``CELLSUP_UPDATE_DOCS=1 python -m pytest tests/test_docs.py``) rewrites the
outputs in the documents from real runs, keeping each ``...`` elision where it
is.
"""
from __future__ import annotations

import argparse
import atexit
import difflib
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
UCI_DIR = ROOT.parent / "shared" / "data" / "uci-robot-failures"
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
SHOWN_ROOT = "~/cellsup"
END = "\x1e--doc-test-end--\x1e"
TIMEOUT_S = 600  # the demo (training, learning, eight runs and a short campaign) on a loaded 2-core machine

_WITH_COLON = ("skip", "setup", "omit")
_FENCE = re.compile(r"^```(\w*)\s*$")
_MARKER = re.compile(r"^<!--\s*doc-test:\s*(.*?)\s*-->\s*$")
_DURATION = re.compile(r"(?<![\w.])\d+(?:\.\d+)?(?=\s?(?:s|ms|µs|us|min)\b|/s\b|\s(?:runs|episodes)/s\b)")


@dataclass
class Command:
    text: str  # the command as bash gets it (continuations joined)
    shown: list[str]  # the command's lines as written
    expected: list[str]  # expected output lines


@dataclass
class Block:
    doc: Path
    line: int  # 1-based line of the opening fence
    end: int  # 0-based index of the closing fence
    body: list[str]
    markers: list[str] = field(default_factory=list)
    commands: list[Command] = field(default_factory=list)

    @property
    def is_command_block(self) -> bool:
        return bool(self.commands)

    @property
    def name(self) -> str:
        return f"{self.doc.relative_to(ROOT)}:{self.line}"

    def marker(self, key: str) -> list[str]:
        out = []
        for m in self.markers:
            if key in _WITH_COLON:
                head, _, rest = m.partition(":")
                if head.strip() == key:
                    out.append(rest.strip())
            elif m.split()[0] == key:
                out.append(m[len(key):].strip())
        return out


def parse(doc: Path) -> list[Block]:
    """Every fenced block of DOC, with the markers right above it."""
    lines = doc.read_text(encoding="utf-8").split("\n")
    blocks: list[Block] = []
    i = 0
    while i < len(lines):
        m = _FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        lang = m.group(1)
        j = i + 1
        while j < len(lines) and lines[j].rstrip() != "```":
            j += 1
        markers = []
        k = i - 1
        while k >= 0 and _MARKER.match(lines[k]):
            markers.insert(0, _MARKER.match(lines[k]).group(1))
            k -= 1
        block = Block(doc, i + 1, j, lines[i + 1:j], markers)
        if lang in ("", "console") and block.body and block.body[0].startswith("$ "):
            block.commands = _commands(block.body)
        blocks.append(block)
        i = j + 1
    return blocks


def _commands(body: list[str]) -> list[Command]:
    cmds: list[Command] = []
    i = 0
    while i < len(body):
        line = body[i]
        if not line.startswith("$ "):
            cmds[-1].expected.append(line)
            i += 1
            continue
        shown = [line]
        while shown[-1].endswith("\\") and i + 1 < len(body):
            i += 1
            shown.append(body[i])
        text = "\n".join(shown)[2:]
        cmds.append(Command(text, shown, []))
        i += 1
    return cmds


# ---------------------------------------------------------------- running


def missing_need(block: Block) -> str | None:
    """Why BLOCK cannot run here, or None."""
    for need in block.marker("needs"):
        if need == "uci" and not ((UCI_DIR / "lp1.data").is_file() and (UCI_DIR / "lp4.data").is_file()):
            return f"the UCI robot-failure data is not at {UCI_DIR}"
        if need == "graphviz" and shutil.which("dot") is None:
            return "Graphviz's `dot` is not installed"
    return None


def _env() -> dict[str, str]:
    env = dict(os.environ)
    bindir = str(Path(sys.executable).parent)
    env["PATH"] = bindir + os.pathsep + env.get("PATH", "")
    env["PYTHONUNBUFFERED"] = "1"
    env["CELLSUP_PROGRESS"] = "off"
    env["COLUMNS"] = "100"
    env.pop("DISPLAY", None)
    env.pop("CELLSUP_UPDATE_DOCS", None)
    return env


def scratch_dir(base: Path) -> Path:
    """A scratch folder laid out like a checkout beside ../shared/data."""
    cwd = base / "cellsup"
    cwd.mkdir(parents=True)
    for name in ("examples", "tests", "kb"):
        (cwd / name).symlink_to(ROOT / name)
    data = base / "shared" / "data"
    data.mkdir(parents=True)
    if UCI_DIR.is_dir():
        (data / "uci-robot-failures").symlink_to(UCI_DIR)
    return cwd


def run_script(cwd: Path, texts: list[str]) -> list[str]:
    """Run TEXTS one after the other in one bash; the output of each."""
    script = ["set +e", "__rc=0"]
    for text in texts:
        script.append(f"(exit $__rc); {{ {text}\n}} 2>&1; __rc=$?; printf '\\n{END}\\n'")
    # its own process group: whatever a documented command leaves running is ended with it
    proc = subprocess.Popen(["bash", "-c", "\n".join(script)], cwd=cwd, env=_env(),
                            stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, start_new_session=True)
    try:
        out, _ = proc.communicate(timeout=TIMEOUT_S)
    finally:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        proc.wait()
    parts = out.decode("utf-8", "replace").split(f"\n{END}\n")
    return parts[: len(texts)]


class Session:
    """Runs the blocks of one document in order, in one scratch folder."""

    cache: dict[str, tuple[str, Path]] = {}

    def __init__(self, doc: Path, base: Path):
        self.doc = doc
        self.cwd = scratch_dir(base)
        self.results: dict[int, list[str] | str] = {}  # block line -> outputs, or skip reason

    def run_all(self) -> None:
        for block in parse(self.doc):
            if not block.is_command_block:
                for name in block.marker("file"):
                    (self.cwd / name).write_text("\n".join(block.body) + "\n", encoding="utf-8")
                continue
            skip = block.marker("skip")
            if skip:
                self.results[block.line] = f"marked skip: {skip[0]}"
                continue
            need = missing_need(block)
            if need:
                self.results[block.line] = need
                continue
            for setup in block.marker("setup"):
                run_script(self.cwd, [setup + "; exit $?"])  # its output is not compared
            if block.marker("cache"):
                outputs = [self._cached(cmd.text) for cmd in block.commands]
            else:
                outputs = run_script(self.cwd, [cmd.text for cmd in block.commands])
            omit = [re.compile(rx) for rx in block.marker("omit")]
            self.results[block.line] = [_omit(self.mask_paths(o), omit) for o in outputs]

    def _cached(self, text: str) -> str:
        if text not in Session.cache:
            base = Path(tempfile.mkdtemp(prefix="cellsup-doc-cache-"))
            atexit.register(shutil.rmtree, base, True)
            cwd = scratch_dir(base)
            out = run_script(cwd, [text])[0].replace(str(cwd), "\0cwd\0")
            Session.cache[text] = (out, cwd)
        out, cwd = Session.cache[text]
        out = out.replace("\0cwd\0", str(self.cwd))
        for item in cwd.iterdir():
            if item.is_symlink():
                continue
            dest = self.cwd / item.name
            if item.is_dir():
                shutil.copytree(item, dest, dirs_exist_ok=True)
            else:
                shutil.copy2(item, dest)
        return out

    def mask_paths(self, out: str) -> str:
        out = out.replace(str(self.cwd.parent / "shared"), "../shared")
        out = out.replace(str(self.cwd) + "/", "").replace(str(self.cwd), ".")
        return out.replace(str(ROOT), SHOWN_ROOT)


def _omit(out: str, patterns: list[re.Pattern]) -> str:
    if not patterns:
        return out
    return "\n".join(ln for ln in out.split("\n") if not any(p.search(ln) for p in patterns))


# ---------------------------------------------------------------- comparing


def mask(line: str) -> str:
    # a picture is drawn by Graphviz where it is installed, by the built-in layout elsewhere
    line = line.replace("drawn with Graphviz", "drawn with the built-in layout").replace("(Graphviz)", "(built-in layout)")
    return _DURATION.sub("#", line.rstrip())


def _lines(out: str) -> list[str]:
    lines = out.split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    return [ln.rstrip() for ln in lines]


def is_elision(line: str) -> bool:
    return line.strip() == "..."


def matches(expected: list[str], actual: list[str]) -> bool:
    """EXPECTED (with ``...`` lines) against ACTUAL, both masked."""
    exp = [None if is_elision(e) else mask(e) for e in expected]
    act = [mask(a) for a in actual]
    # dynamic programming over (expected prefix, actual prefix)
    reach = [[False] * (len(act) + 1) for _ in range(len(exp) + 1)]
    reach[0][0] = True
    for i in range(len(exp) + 1):
        for j in range(len(act) + 1):
            if not reach[i][j] or i == len(exp):
                continue
            if exp[i] is None:
                reach[i + 1][j] = True
                if j < len(act):
                    reach[i][j + 1] = True
            elif j < len(act) and exp[i] == act[j]:
                reach[i + 1][j + 1] = True
    return reach[len(exp)][len(act)]


def check(block: Block, outputs: list[str]) -> list[str]:
    """Problems of BLOCK's outputs against its text (empty when it matches)."""
    problems = []
    for cmd, out in zip(block.commands, outputs):
        actual = _lines(out)
        if not matches(cmd.expected, actual):
            diff = difflib.unified_diff([mask(e) for e in cmd.expected], [mask(a) for a in actual],
                                        "documented", "actual", lineterm="", n=2)
            problems.append(f"{block.name}: `{cmd.text}` prints something else:\n" + "\n".join(diff))
    return problems


# ---------------------------------------------------------------- updating


def refreshed(expected: list[str], actual: list[str]) -> list[str] | None:
    """ACTUAL shaped like EXPECTED: its ``...`` lines kept, or None if they cannot be placed."""
    if matches(expected, actual):
        return expected  # only masked parts differ: keep the text as it is
    segments: list[list[str]] = [[]]
    elisions: list[str] = []
    for e in expected:
        if is_elision(e):
            elisions.append(e)
            segments.append([])
        else:
            segments[-1].append(e)
    if not elisions:
        return actual
    out: list[str] = []
    pos = 0
    last = len(segments) - 1
    for n, seg in enumerate(segments):
        if n == 0:
            start = 0
        elif n == last:
            start = max(pos, len(actual) - len(seg))
        else:
            start = _anchor(seg, actual, pos)
            if start is None:
                return None
        take = actual[start:start + len(seg)]
        pos = start + len(take)
        out.extend(take)
        if n < last:
            out.append(elisions[n])
    return out


def _anchor(seg: list[str], actual: list[str], pos: int) -> int | None:
    if not seg:
        return pos
    first = mask(seg[0])
    for j in range(pos, len(actual)):
        if mask(actual[j]) == first:
            return j
    key = first.split()[0] if first.split() else first
    for j in range(pos, len(actual)):
        words = mask(actual[j]).split()
        if words and words[0] == key:
            return j
    return None


def update(doc: Path, results: dict[int, list[str] | str]) -> list[str]:
    """Rewrite DOC's outputs from RESULTS; problems that need a hand edit."""
    lines = doc.read_text(encoding="utf-8").split("\n")
    problems = []
    for block in reversed(parse(doc)):
        res = results.get(block.line)
        if not block.is_command_block or not isinstance(res, list):
            continue
        body: list[str] = []
        for cmd, out in zip(block.commands, res):
            new = refreshed(cmd.expected, _lines(out))
            if new is None:
                problems.append(f"{block.name}: `{cmd.text}`: cannot place the `...` lines; edit by hand")
                new = cmd.expected
            body.extend(cmd.shown)
            body.extend(new)
        lines[block.line:block.end] = body
    doc.write_text("\n".join(lines), encoding="utf-8")
    return problems


def run_docs(docs: list[Path], base: Path) -> dict[Path, Session]:
    sessions = {}
    for n, doc in enumerate(docs):
        s = Session(doc, base / f"doc{n}")
        s.run_all()
        sessions[doc] = s
    return sessions


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m tests.docblocks", description=__doc__.split("\n")[0])
    p.add_argument("files", nargs="*", type=Path, help="documents (default: README.md and docs/*.md)")
    p.add_argument("--update", action="store_true", help="rewrite the outputs in the documents")
    args = p.parse_args(argv)
    docs = [f.resolve() for f in args.files] or DOCS
    with tempfile.TemporaryDirectory(prefix="cellsup-docs-") as tmp:
        sessions = run_docs(docs, Path(tmp))
        problems = []
        for doc, s in sessions.items():
            for block in parse(doc):
                res = s.results.get(block.line)
                if isinstance(res, str):
                    print(f"{block.name}: skipped ({res})")
                elif res is not None:
                    problems += check(block, res)
            if args.update:
                problems = [p for p in problems if not p.startswith(str(doc.relative_to(ROOT)) + ":")]
                problems += update(doc, s.results)
    for p_ in problems:
        print(p_)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
