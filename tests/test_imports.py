"""The import direction of ARCHITECTURE.md, read from the source with ast."""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PROJECT = {"kb", "engine", "cell", "learning"}
ALLOWED = {
    "kb": set(),
    "learning": {"kb"},
    "cell": {"kb"},
    "engine": {"kb", "cell", "learning"},
}


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module.split(".")[0])
    return names


def _sources(package: str):
    return sorted((ROOT / package).rglob("*.py"))


@pytest.mark.parametrize("package", sorted(PROJECT))
def test_project_imports_go_one_way(package):
    for path in _sources(package):
        bad = (_imports(path) & PROJECT) - ALLOWED[package] - {package}
        assert not bad, f"{path.relative_to(ROOT)} imports {sorted(bad)}"


@pytest.mark.parametrize(
    "module, owner",
    [("clips", "engine"), ("networkx", "engine"), ("pybullet", "cell/sim"), ("pybullet_data", "cell/sim"),
     ("asyncua", "cell")],
)
def test_only_owner_imports(module, owner):
    for package in sorted(PROJECT):
        for path in _sources(package):
            rel = path.relative_to(ROOT).as_posix()
            if module in _imports(path):
                assert rel.startswith(owner + "/"), f"{rel} imports {module}; only {owner} may"


def test_kb_imports_only_stdlib_and_yaml():
    import sys

    stdlib = set(sys.stdlib_module_names)
    for path in _sources("kb"):
        extra = _imports(path) - stdlib - {"yaml", "kb", "__future__"}
        assert not extra, f"{path.relative_to(ROOT)} imports {sorted(extra)}"


def test_supervisor_does_not_know_the_link():
    """The supervisor cannot tell the two links apart: nothing in engine/supervisor (but the
    module that gives the harness a served cell) names the OPC UA link."""
    for path in _sources("engine/supervisor"):
        if path.name == "remote.py":
            continue
        text = path.read_text(encoding="utf-8")
        assert "cell.opcua" not in text and "asyncua" not in text, f"{path.relative_to(ROOT)} knows the OPC UA link"
