"""The CLIPS-level part of ``cellsup kb check``: each group of checked .clp
files loaded into a throwaway engine, in a child process a guardian watches."""
from __future__ import annotations

import json
import os
from pathlib import Path

from engine.errors import ClipsError
from kb.errors import Diagnostic, KBError
from kb.loader import is_kb_root

__all__ = ["clips_loads"]


def _real_path(path) -> Path:
    return Path(os.path.realpath(path))


def _facts_kb(group: list[Path]):
    """The knowledge base whose facts (taxonomy, causal links) load with the
    .clp ``group``: the KB folder its files are in, or the built-in KB when it
    loads after the built-in rules; None for a program of its own (or a KB whose
    YAML files do not load: they are reported on their own)."""
    from engine.clips import builtin_rule_files
    from kb.loader import load_kb

    builtin = {_real_path(b) for b in builtin_rule_files()}
    root = None
    for f in group:
        parent = f.parent
        if _real_path(f) in builtin:
            root = root or "builtin"
        elif parent.name in ("rules", "learned") and is_kb_root(parent.parent):
            root = parent.parent
    if root is None:
        return None
    try:
        return load_kb(None if root == "builtin" else root)
    except KBError:
        return None


def clips_loads(groups: list[list[Path]], trust: bool) -> list[tuple[list[Diagnostic], dict]] | None:
    """CLIPS's diagnostics and the rules of each file of each group, each group
    loaded into a throwaway engine, all in a child process watched by a
    guardian: a crash of CLIPS's C code while loading (a load that differs from
    its trial, or a file given with --trust) is a ``KB310`` fault of the files
    the guardian prints, and None comes back, never a check that dies with
    nothing printed."""
    import argparse
    import tempfile

    from engine.cli import report_error
    from engine.clips import Engine, budget, sandbox

    if not groups:
        return []
    with tempfile.TemporaryFile("w+", encoding="utf-8") as out:
        def load_all() -> int:
            results = []
            for group in groups:
                engine = Engine(trust=trust, record=False)
                try:
                    # with the facts of the KB the group loads with, as the real load asserts them
                    engine.reload_rules(group, trust=trust, kb=_facts_kb(group))
                except ClipsError as exc:
                    results.append([[[d.path, d.line, d.code, d.message] for d in exc.diagnostics], {}])
                else:
                    results.append([[], {str(f): list(names) for f, names in engine.rules_by_file.items()}])
            json.dump(results, out)
            out.flush()
            return 0

        status = sandbox.guarded(load_all, run_seconds=budget.RUN_SECONDS + 5,
                                 report=lambda exc: report_error(exc, argparse.Namespace(debug=False)),
                                 then="the check stopped", during="the kb check")
        if status:
            return None
        out.seek(0)
        return [([Diagnostic(*d) for d in found], rules) for found, rules in json.load(out)]
