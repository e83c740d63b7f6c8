"""Read the source tree and report what makes it hard to find one's way.

The rules (the contributor guide, docs/contributing.md, says why):

- a module of the four packages holds at most ``MAX_MODULE_LINES`` lines, a
  function at most ``MAX_FUNCTION_LINES``, unless a ``# long-module: why`` or
  ``# long-function: why`` comment gives the reason (the module's first 40
  lines, or the line above the ``def`` / its first body lines);
- no module imports a ``_private`` name, or a ``_private`` module, from
  outside its own folder (clipspy's private ``clips._clips`` is reached by
  ``engine/clips/_capi.py`` alone);
- no import cycle between modules, counting imports inside functions (imports
  under ``if TYPE_CHECKING:`` are not run, so they do not count).

``python -m tests.structure`` prints every finding; tests/test_structure.py
asserts there are none.
"""
from __future__ import annotations

import ast
import sys
from dataclasses import dataclass
from pathlib import Path

import networkx as nx

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("kb", "engine", "cell", "learning")
MAX_MODULE_LINES = 500
MAX_FUNCTION_LINES = 80
#: importer -> the private third-party modules it alone may import
PRIVATE_ALLOWED = {"engine.clips._capi": {"clips._clips"}}


@dataclass(frozen=True)
class Finding:
    path: str
    line: int
    code: str
    message: str

    def __str__(self):
        return f"{self.path}:{self.line}: [{self.code}] {self.message}"


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def package_modules(packages=PACKAGES) -> dict[str, Path]:
    found = {}
    for pkg in packages:
        for path in sorted((ROOT / pkg).rglob("*.py")):
            found[module_name(path)] = path
    return found


def _folder(mod: str, path: Path) -> str:
    """The dotted folder a module sits in (a package's own folder for __init__)."""
    return mod if path.name == "__init__.py" else mod.rpartition(".")[0]


def _resolve(mod: str, path: Path, node: ast.ImportFrom) -> str:
    if not node.level:
        return node.module or ""
    base = _folder(mod, path).split(".")
    if node.level > 1:
        base = base[: len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def _type_checking_nodes(tree: ast.AST) -> set[int]:
    skip = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If):
            test = node.test
            name = getattr(test, "id", None) or getattr(test, "attr", None)
            if name == "TYPE_CHECKING":
                for sub in node.body:
                    skip.update(id(n) for n in ast.walk(sub))
    return skip


def imports(mod: str, path: Path, tree: ast.AST, known: dict[str, Path]):
    """Yield (line, imported module, imported name or None) for every run import."""
    skip = _type_checking_nodes(tree)
    for node in ast.walk(tree):
        if id(node) in skip:
            continue
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield node.lineno, alias.name, None
        elif isinstance(node, ast.ImportFrom):
            target = _resolve(mod, path, node)
            for alias in node.names:
                sub = f"{target}.{alias.name}"
                if sub in known:
                    yield node.lineno, sub, None
                else:
                    yield node.lineno, target, alias.name


def _private_owner(full: str, known: dict[str, Path]) -> str | None:
    """The folder that owns the first private part of ``full``, or None.

    A private module (``a.b._c``) belongs to its folder ``a.b``; a private
    name (``a.b.mod._f``) to the folder of ``a.b.mod``.
    """
    parts = full.split(".")
    for i, part in enumerate(parts):
        if part.startswith("_") and not part.startswith("__"):
            parent = ".".join(parts[:i])
            if parent in known:
                return _folder(parent, known[parent])
            return parent
    return None


def _within(folder: str, owner: str) -> bool:
    return folder == owner or folder.startswith(owner + ".")


def _waived(lines: list[str], start: int, end: int, tag: str) -> bool:
    return any(tag in lines[i] for i in range(max(start, 0), min(end, len(lines))))


def check(packages=PACKAGES) -> list[Finding]:
    known = package_modules(packages)
    findings: list[Finding] = []
    graph = nx.DiGraph()
    for mod, path in known.items():
        rel = str(path.relative_to(ROOT))
        text = path.read_text(encoding="utf-8")
        lines = text.splitlines()
        tree = ast.parse(text, filename=rel)
        graph.add_node(mod)
        if len(lines) > MAX_MODULE_LINES and not _waived(lines, 0, 40, "# long-module:"):
            findings.append(Finding(rel, 1, "ST1", f"module of {len(lines)} lines (over {MAX_MODULE_LINES})"))
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                first = min([node.lineno] + [d.lineno for d in node.decorator_list])
                size = node.end_lineno - first + 1
                body0 = node.body[0].lineno if node.body else node.lineno
                if size > MAX_FUNCTION_LINES and not _waived(lines, first - 2, body0 + 2, "# long-function:"):
                    findings.append(Finding(rel, node.lineno, "ST2",
                                            f"function {node.name}() of {size} lines (over {MAX_FUNCTION_LINES})"))
        folder = _folder(mod, path)
        for line, target, name in imports(mod, path, tree, known):
            full = f"{target}.{name}" if name else target
            ours = full.split(".")[0] in packages
            owner = _private_owner(full, known)
            if owner is not None and not (ours and _within(folder, owner)) \
                    and full not in PRIVATE_ALLOWED.get(mod, ()):
                findings.append(Finding(rel, line, "ST3", f"imports the private {full} from outside {owner}"))
            if target in known and target != mod:
                graph.add_edge(mod, target, line=line)
    for cycle in sorted(nx.simple_cycles(graph), key=lambda c: (len(c), c))[:200]:
        start = min(range(len(cycle)), key=lambda i: cycle[i])
        cycle = cycle[start:] + cycle[:start]
        first = cycle[0]
        line = graph.edges[first, cycle[1 % len(cycle)]]["line"]
        findings.append(Finding(str(known[first].relative_to(ROOT)), line, "ST4",
                                "import cycle: " + " -> ".join(cycle + [first])))
    return findings


def main(argv=None) -> int:
    packages = tuple(argv or sys.argv[1:]) or PACKAGES
    found = check(packages)
    for f in found:
        print(f)
    print(f"{len(found)} finding(s)", file=sys.stderr)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
