"""Static checks of KB folders, YAML files and ``.clp`` files (``cellsup kb check``).

:func:`check_paths` takes folders and files and returns every problem found,
as :class:`~kb.errors.Diagnostic` objects (``path:line: [CODE] message``);
nothing is loaded into CLIPS (the engine adds the CLIPS-level check on top).

What a path is checked as:

- a **KB root** (a folder with ``taxonomy.yaml``, ``causal.yaml`` or
  ``operators.yaml``): the whole KB as :func:`kb.loader.load_kb` reads it,
  plus YAML syntax of ``cell/*.yaml`` and the safety check of
  ``rules/*.clp`` and ``learned/*.clp``;
- any **other folder**: each ``.yaml``/``.yml``/``.clp`` file below it;
- a **file**, by its name (``taxonomy.yaml``, ``causal.yaml``,
  ``operators.yaml``, ``sensors.yaml``) or else by its top-level key
  (``nodes``, ``links``, ``operators``, ``sensors``): schema and references
  (resolved against the sibling KB files, else the built-in ones); a domain
  specification (in a ``domains`` folder, or a mapping with ``attributes`` and
  ``top_level``); any other YAML file for syntax; a ``.clp`` file with
  :func:`kb.clp.check_clp`, knowing the deffunctions and templates of all
  the ``.clp`` files checked together and of the built-in rules.

>>> check_paths([])   # the built-in KB
[]
"""
from __future__ import annotations

import logging
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable

from .clp import MAX_SET_TOKENS, ClpDefinitions, ReadText, builtin_definitions, check_read, scan_definitions
from .clp import safety
from .clp.safety import Clock
from .domains import parse_domain, read_domains
from .errors import Diagnostic, KBError
from .loader import (
    KB_FILES, REQUIRED_FILES, builtin_root, is_kb_root, kb_folder_of, read_clp_text, read_kb_parts, walk_files,
)
from .readers import load_node, read_causal, read_operators, read_sensors, read_taxonomy
from .model import Taxonomy
from .yamlio import Checker, load_yaml, sort_diagnostics

__all__ = ["check_paths", "check_report", "CheckReport", "unique_diagnostics", "sibling_definition"]

log = logging.getLogger(__name__)

YAML_SUFFIXES = (".yaml", ".yml")


@dataclass
class CheckReport:
    """What :func:`check_report` looked at and what it found."""

    diagnostics: list[Diagnostic] = field(default_factory=list)
    yaml_files: list[Path] = field(default_factory=list)
    clp_files: list[Path] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.diagnostics


def check_paths(paths: Iterable[str | os.PathLike], *, allowed: Iterable[str] = frozenset()) -> list[Diagnostic]:
    """Every diagnostic for ``paths`` (the built-in KB when empty), sorted by file and line.

    ``allowed`` names the Python functions the engine registers, which ``.clp``
    files may call. Never raises for bad input: problems are diagnostics.
    """
    return check_report(paths, allowed=allowed).diagnostics


def check_report(paths: Iterable[str | os.PathLike], *, allowed: Iterable[str] = frozenset()) -> CheckReport:
    """:func:`check_paths` with the lists of files checked, for a summary line."""
    report = CheckReport()
    chk = Checker()
    targets = [Path(p) for p in paths] or [builtin_root()]
    roots: list[Path] = []
    files: list[Path] = []
    for t in targets:
        if not t.exists():
            chk.report(str(t), None, "KB240", "no such file or folder")
        elif is_kb_root(t):
            roots.append(t)
        elif t.is_dir():
            found, problems = walk_files(t, YAML_SUFFIXES + (".clp",))
            files.extend(found)
            for problem in problems:
                chk.report(str(t), None, "KB243", problem)
        else:
            files.append(t)

    clp_files: list[Path] = []
    for root in roots:
        for name in REQUIRED_FILES:
            if not (root / name).is_file():
                chk.report(str(root / name), None, "KB240", f"KB file '{name}' is missing from {root}")
        kb = read_kb_parts(root, chk)
        report.yaml_files.extend(root / n for n in KB_FILES if (root / n).is_file())
        report.yaml_files.extend(sorted((root / "domains").glob("*.yaml")))
        for cell_file in kb.cell_files:
            load_node(cell_file, chk)  # syntax only
            report.yaml_files.append(cell_file)
        clp_files.extend(kb.rule_files + kb.learned_files)

    for f in files:
        if f.suffix == ".clp":
            clp_files.append(f)
        elif f.suffix in YAML_SUFFIXES:
            _check_yaml_file(f, chk)
            report.yaml_files.append(f)
        else:
            chk.report(str(f), None, "KB242", "not a KB file (expected .yaml, .yml or .clp)")

    _check_clp_files(clp_files, chk, frozenset(allowed))
    report.clp_files = clp_files
    report.diagnostics = unique_diagnostics(chk.diagnostics)
    return report


def unique_diagnostics(diags: Iterable[Diagnostic]) -> list[Diagnostic]:
    """``diags`` sorted by file, line and code, each problem once: two diagnostics
    are the same when their file (as :func:`os.path.normpath` writes it), line,
    code and message are.

    >>> d = Diagnostic("a/./b.clp", 3, "KB401", "x")
    >>> unique_diagnostics([d, Diagnostic("a/b.clp", 3, "KB401", "x")]) == [d]
    True
    """
    seen: set[tuple] = set()
    out = []
    for d in sort_diagnostics(diags):
        key = (os.path.normpath(d.path), d.line, d.code, d.message)
        if key not in seen:
            seen.add(key)
            out.append(d)
    return out


def _context_file(path: Path, name: str) -> Path | None:
    """The sibling KB file ``name`` of ``path``, else the built-in one."""
    for base in (path.parent, builtin_root()):
        if (base / name).is_file():
            return base / name
    return None


_KIND_BY_KEY = {"nodes": "taxonomy.yaml", "links": "causal.yaml", "operators": "operators.yaml",
                "sensors": "sensors.yaml"}


def _kind(path: Path) -> str:
    """The KB file kind of ``path``: by name, else by its top-level key."""
    if path.name in KB_FILES:
        return path.name
    try:
        doc = load_yaml(path)
    except KBError:
        return ""
    if doc.is_mapping:
        for key, kind in _KIND_BY_KEY.items():
            if key in doc:
                return kind
    return ""


def _check_yaml_file(path: Path, chk: Checker) -> None:
    name = _kind(path)
    quiet = Checker()  # context files are not what the user asked about
    if name == "sensors.yaml":
        read_sensors(path, chk)
        return
    if name in ("taxonomy.yaml", "causal.yaml", "operators.yaml"):
        sensors = read_sensors(_context_file(path, "sensors.yaml"), quiet)
        dom_dir = path.parent / "domains"
        if not dom_dir.is_dir():
            dom_dir = builtin_root() / "domains"
        domains = read_domains(sorted(dom_dir.glob("*.yaml")), quiet)
        if name == "taxonomy.yaml":
            read_taxonomy(path, chk, domains=domains)
            return
        tax_file = _context_file(path, "taxonomy.yaml")
        taxonomy = read_taxonomy(tax_file, quiet, domains=domains) if tax_file else Taxonomy([])
        if name == "causal.yaml":
            read_causal(path, chk, taxonomy, sensors)
        else:
            read_operators(path, chk, taxonomy, sensors)
        return
    doc = load_node(path, chk)
    if doc is None:
        return
    if path.parent.name == "domains" or (doc.is_mapping and "attributes" in doc and "top_level" in doc):
        parse_domain(doc, chk)


def _check_clp_files(paths: list[Path], chk: Checker, allowed: frozenset[str]) -> None:
    texts: list[tuple[Path, str, ReadText | None]] = []
    defs = ClpDefinitions()
    defs.update(builtin_definitions())
    held = 0
    for p in paths:
        try:
            text = read_clp_text(p, kb_folder_of(p))
        except KBError as exc:
            chk.diagnostics.extend(exc.diagnostics)
            continue
        read = ReadText(text)
        defs.update(read.definitions)
        # each tree is kept for its check, as long as the trees kept stay
        # within one set's worth (past it a file is read again: time, not memory)
        held += read.tokens
        texts.append((p, text, read if held <= MAX_SET_TOKENS else None))
        del read
    clock = Clock(safety.CHECK_SECONDS)   # one budget for every file one check is given, not one each
    for p, text, read in texts:
        chk.diagnostics.extend(check_read(read or ReadText(text), str(p), allowed, defs.functions,
                                          templates=defs.templates, clock=clock))


_UNKNOWN_CALL = re.compile(r"unsafe call to '([^']+)' .*: not a safe CLIPS function")


def sibling_definition(d: Diagnostic, group: Iterable[Path], checked: Iterable[Path],
                       known: dict[str, frozenset[str]] | None = None) -> Diagnostic:
    """``d``, or, for a ``KB402`` on a function that one of the ``checked`` files
    defines but that does not load with ``d``'s file (the ``group`` loaded), a
    diagnostic that says so: each file of a plain folder loads on its own.
    ``known``: the functions each file defines, filled in as files are read
    (pass one dict for all the diagnostics of a check: each file is then read
    once, not once per diagnostic)."""
    m = _UNKNOWN_CALL.search(d.message) if d.code == "KB402" else None
    if m is None:
        return d
    known = {} if known is None else known
    loaded = {os.path.realpath(f) for f in group}
    for other in checked:
        real = os.path.realpath(other)
        if real in loaded:
            continue
        if real not in known:
            try:
                known[real] = frozenset(scan_definitions(read_clp_text(other, kb_folder_of(other))).functions)
            except KBError:
                known[real] = frozenset()
        if m.group(1).split("::")[-1] in known[real]:
            return Diagnostic(d.path, d.line, d.code,
                              f"call to '{m.group(1)}', which {other} defines, but that file does not load "
                              f"with this one: each .clp file outside a KB folder's rules/ and learned/ "
                              f"loads on its own (after the built-in rules when it uses their templates); "
                              f"define '{m.group(1)}' in this file, or put both files in a KB folder's rules/")
    return d
