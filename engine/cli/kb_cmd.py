"""``cellsup kb``: check, load, show and explore a knowledge base.

* ``kb check [PATH...] [--trust]``: static checks (YAML, schema, references,
  .clp syntax and safety) and a CLIPS-level load of the .clp files into a
  throwaway engine, one ``path:line: [CODE] message`` line per problem.
* ``kb load [PATH] [--json] [--trust]``: what the loaded environment holds.
* ``kb show taxonomy|causal|rules [--kb PATH] [--format text|dot|json]``.
* ``kb shell [PATH] [--trust]``: a CLIPS prompt with the KB loaded.

PATH is a KB folder (``taxonomy.yaml``, ``rules/``...) or a single ``.clp``
program; without PATH, the built-in KB.
"""
from __future__ import annotations

import json
import os
import re
import sys
import time
from pathlib import Path

from kb.check import sibling_definition, unique_diagnostics
from kb.errors import Diagnostic, KBError, escape_name
from kb.loader import is_kb_root, walk_files

from .kb_loads import clips_loads

__all__ = ["register"]


def register(sub) -> None:
    p = sub.add_parser("kb", help="check, load, show and explore a knowledge base",
                       description="Check, load, show and explore a knowledge base (KB folder or .clp file).")
    kbsub = p.add_subparsers(dest="kb_command", metavar="ACTION")

    c = kbsub.add_parser("check", help="validate KB folders, YAML and .clp files")
    c.add_argument("paths", nargs="*", metavar="PATH", help="KB folders or files (default: the built-in KB)")
    c.add_argument("--trust", action="store_true", help="skip the .clp safety check (files you vouch for)")
    c.set_defaults(func=cmd_check)

    lo = kbsub.add_parser("load", help="load into CLIPS and summarise what the environment holds")
    lo.add_argument("path", nargs="?", metavar="PATH", help="KB folder or .clp file (default: built-in KB)")
    lo.add_argument("--json", action="store_true", help="print JSON")
    lo.add_argument("--trust", action="store_true", help="skip the .clp safety check")
    lo.set_defaults(func=cmd_load)

    sh = kbsub.add_parser("show", help="print the taxonomy, the causal graph or the rules")
    sh.add_argument("what", choices=("taxonomy", "causal", "rules"))
    sh.add_argument("--kb", dest="path", metavar="PATH", help="KB folder (default: built-in KB)")
    sh.add_argument("--format", choices=("text", "dot", "json", "png"), default="text",
                    help="png: a picture (taxonomy, causal), with Graphviz if installed, else a built-in layout")
    sh.add_argument("--out", metavar="FILE.png", help="with --format png: the file to write (default: WHAT.png)")
    sh.add_argument("--trust", action="store_true", help="skip the .clp safety check (rules)")
    sh.set_defaults(func=cmd_show)

    s = kbsub.add_parser("shell", help="a CLIPS prompt with the KB loaded")
    s.add_argument("path", nargs="?", metavar="PATH", help="KB folder or .clp file (default: built-in KB)")
    s.add_argument("--trust", action="store_true", help="skip the safety check, also for what you type")
    s.set_defaults(func=cmd_shell)

    def usage(args):
        p.print_help()
        return 2

    p.set_defaults(func=usage)


# ---------------------------------------------------------------------------
# helpers


def _real(path) -> Path:
    """``path`` with its links followed as far as they go (a loop of links is
    left as it is: the engine refuses that file with a diagnostic)."""
    return Path(os.path.realpath(path))


def _kb_clp_set(folder: Path) -> list[Path]:
    from engine.clips import builtin_rule_files

    rules = sorted((folder / "rules").glob("*.clp"))
    learned = sorted((folder / "learned").glob("*.clp"))
    if not rules and learned:
        rules = builtin_rule_files()
    return rules + learned


_BUILTIN_TEMPLATE_RE = re.compile(
    r"\((?:taxonomy-node|taxonomy-attribute|causal-link|sensor|world|plan-node|condition|"
    r"monitor-request|deviation|feature|classification|diagnosis|recovery-proposal)[\s)]")


def _standalone_set(path: Path) -> list[Path]:
    """A lone .clp file; one that uses the KB's templates without defining any
    (a learned-rule file, say) loads after the built-in rules."""
    from engine.clips import builtin_rule_files
    from kb.clp import scan_definitions

    from kb.loader import read_clp_text

    try:
        text = read_clp_text(path)
    except KBError:
        return [path]
    builtin = builtin_rule_files()
    if _real(path) in {_real(b) for b in builtin}:
        return builtin
    if not scan_definitions(text).templates and _BUILTIN_TEMPLATE_RE.search(text):
        return builtin + [path]
    return [path]


def clp_sets(paths: list[Path]) -> list[list[Path]]:
    """The groups of .clp files that load together: a KB folder's rules then its
    learned rules; any other .clp file alone (after the built-in rules when it
    uses their templates)."""
    sets: list[list[Path]] = []

    def add(group: list[Path]) -> None:
        if group and group not in sets:
            sets.append(group)

    for path in paths:
        if path.is_dir():
            if is_kb_root(path):
                add(_kb_clp_set(path))
            else:
                for f in walk_files(path, (".clp",))[0]:   # what keeps it from all: check_report says
                    add(_standalone_set(f))
        elif path.suffix == ".clp":
            parent = path.parent
            if parent.name in ("rules", "learned") and is_kb_root(parent.parent):
                add(_kb_clp_set(parent.parent))
            else:
                add(_standalone_set(path))
    return sets


def _load_engine(path: str | None, trust: bool):
    """An Engine with the KB (folder) or the .clp program at ``path`` loaded, and the KB."""
    from engine.clips import Engine
    from kb.loader import load_kb

    if path is not None and (Path(path).is_symlink() or (Path(path).exists() and not Path(path).is_dir())):
        # a file (a FIFO or a link too: the engine refuses those unread)
        p = Path(path)
        if p.suffix != ".clp":
            raise KBError("expected a KB folder or a .clp file", path=str(p), code="KB240")
        engine = Engine(trust=trust, record=False)
        engine.load_rules([p])
        return engine, None
    if path is not None and not Path(path).exists():
        raise KBError("no such file or folder", path=str(path), code="KB240")
    kb = load_kb(path)
    engine = Engine(kb, trust=trust, record=False)
    return engine, kb


# ---------------------------------------------------------------------------
# kb check


def check(paths: list[Path], *, trust: bool = False) -> tuple[list[Diagnostic], dict]:
    """All diagnostics for ``paths`` and counts for the summary line.

    The static checks of :func:`kb.check.check_report` first; then each group
    of .clp files that loads together goes into a throwaway engine, so CLIPS
    itself reports undefined templates, slots and functions with its file and
    line. CLIPS never sees a file the static check refused, nor a group with
    one: the engine reads each file of the group once, checks that text (the
    siblings of a checked file too) and loads exactly that text (``--trust``
    alone skips the check). ``stats["rules"]`` counts the rules of the files
    asked about, not those of the built-in rules they load after.
    """
    from kb.check import check_report

    report = check_report(paths)
    diags = list(report.diagnostics)
    if trust:
        diags = [d for d in diags if not d.code.startswith("KB4")]
    refused = {_real(d.path) for d in diags if d.code.startswith(("KB3", "KB4"))}
    static_lines = {(os.path.normpath(d.path), d.line) for d in diags if d.line is not None}
    asked = {_real(p) for p in report.clp_files}
    stats = {"rules": 0, "skipped": 0, "yaml": len(set(report.yaml_files)),
             "clp": len(set(report.clp_files))}
    known: dict[str, frozenset[str]] = {}  # the functions each file defines, read once
    groups = []
    for group in clp_sets([p for p in paths if p.exists()]):
        # Never hand CLIPS a file the static check refused, not even to check it:
        # the rest of its group goes in without it (and is checked again, as a
        # set of its own, by the engine).
        kept = [f for f in group if _real(f) not in refused]
        if len(kept) < len(group):
            stats["skipped"] += 1
        if kept:
            groups.append(kept)
    loaded = clips_loads(groups, trust)
    if loaded is None:
        stats["crashed"] = True   # the guardian has reported the fault
        loaded = []
    for group, (clips_diags, rules_by_file) in zip(groups, loaded):
        # One line per problem: CLIPS's word on a line the static check already
        # reported is the same problem.
        diags.extend(sibling_definition(d, group, report.clp_files, known) for d in clips_diags
                     if (os.path.normpath(d.path), d.line) not in static_lines)
        if not clips_diags:
            stats["rules"] += sum(len(names) for f, names in rules_by_file.items() if _real(f) in asked)
    return unique_diagnostics(diags), stats


def cmd_check(args) -> int:
    t0 = time.perf_counter()
    paths = [Path(p) for p in args.paths]
    if not paths:
        from kb.loader import builtin_root

        paths = [builtin_root()]
    diags, stats = check(paths, trust=args.trust)
    if diags:
        raise KBError(diagnostics=diags)
    if stats.get("crashed"):
        return 1
    where = "built-in KB" if not args.paths else ", ".join(args.paths)
    extra = " (safety check skipped: --trust)" if args.trust else ""
    _say(f"kb check: OK, {where}: {stats['yaml']} YAML and {stats['clp']} .clp files, "
          f"{stats['rules']} rules loaded in CLIPS, no problems{extra} "
          f"({time.perf_counter() - t0:.2f} s)")
    return 0


# ---------------------------------------------------------------------------
# kb load


def load_summary(engine, kb) -> dict:
    out = engine.summary()
    out["rules_by_file"] = {k: v for k, v in engine.rules_by_file.items()}
    if kb is not None:
        fam: dict[str, int] = {}
        for node in kb.taxonomy.nodes.values():
            fam[node.family] = fam.get(node.family, 0) + 1
        out["kb"] = str(kb.root)
        out["taxonomy_nodes"] = len(kb.taxonomy.nodes)
        out["taxonomy_by_family"] = fam
        out["causal_links"] = len(kb.causal)
        out["operators"] = len(kb.operators)
    return out


def _say(text: str) -> None:
    """Print one line that may hold file names or CLIPS names: escapes, line
    feeds and tabs shown escaped, so that a name cannot print a line of its own."""
    print(escape_name(text))


def cmd_load(args) -> int:
    engine, kb = _load_engine(args.path, args.trust)
    summary = load_summary(engine, kb)
    if args.json:
        print(json.dumps(summary, indent=2))
        return 0
    title = f"KB {summary['kb']}" if kb is not None else f"CLIPS program {args.path}"
    _say(f"{title}: loaded into CLIPS")
    _say(f"  files ({len(summary['files'])}):")
    for f, rules in summary["rules_by_file"].items():
        _say(f"    {f}  ({len(rules)} rules)")
    _say(f"  templates ({len(summary['templates'])}): {', '.join(summary['templates']) or '-'}")
    _say(f"  rules ({len(summary['rules'])})")
    if summary["functions"]:
        _say(f"  deffunctions ({len(summary['functions'])}): {', '.join(summary['functions'])}")
    if summary["globals"]:
        _say(f"  globals ({len(summary['globals'])}): {', '.join(summary['globals'])}")
    total = sum(summary["facts"].values())
    _say(f"  facts ({total}):")
    for name, n in summary["facts"].items():
        _say(f"    {name:<22} {n}")
    if kb is not None:
        fams = ", ".join(f"{k} {v}" for k, v in summary["taxonomy_by_family"].items())
        _say(f"  taxonomy nodes: {summary['taxonomy_nodes']} ({fams})")
        _say(f"  causal links: {summary['causal_links']}")
        _say(f"  operators: {summary['operators']}")
    return 0


# ---------------------------------------------------------------------------
# kb show


def _dot_quote(s: str) -> str:
    return '"' + str(s).replace("\\", "\\\\").replace('"', '\\"') + '"'


def show_taxonomy(kb, fmt: str) -> str:
    tax = kb.taxonomy
    if fmt == "json":
        return json.dumps([{"name": n.name, "parent": n.parent, "family": n.family, "level": n.level,
                            "label": n.label, "description": n.description,
                            "attributes": [dict(s) for s in (n.attribute_sets or ())]}
                           for n in tax.nodes.values()], indent=2) + "\n"
    if fmt == "dot":
        out = ["digraph taxonomy {", "  rankdir=LR;", "  node [shape=box, fontsize=10];"]
        for n in tax.nodes.values():
            out.append(f"  {_dot_quote(n.name)} [tooltip={_dot_quote(n.description)}];")
        for n in tax.nodes.values():
            if n.parent:
                out.append(f"  {_dot_quote(n.parent)} -> {_dot_quote(n.name)};")
        out.append("}")
        return "\n".join(out) + "\n"
    lines = []

    # depth first, in the children's order, without recursion (a taxonomy may be deep)
    stack = [(root, 0) for root in reversed(list(tax.roots()))]
    while stack:
        name, depth = stack.pop()
        n = tax.nodes[name]
        attrs = "; ".join(", ".join(f"{a}={v}" for a, v in s.items()) for s in (n.attribute_sets or ()) if s)
        lines.append(f"{'  ' * depth}{n.name} [{n.level}]  {n.description}" + (f"  {{{attrs}}}" if attrs else ""))
        stack.extend((child, depth + 1) for child in reversed(list(tax.children(name))))
    return "\n".join(lines) + "\n"


def show_causal(kb, fmt: str) -> str:
    from engine.causal import CausalGraph, to_dot

    if fmt == "dot":
        return to_dot(CausalGraph.from_kb(kb))
    if fmt == "json":
        return json.dumps([{"cause": l.cause, "effect": l.effect, "weight": l.weight,
                            "description": l.description,
                            "supports": [str(e) for e in l.supports],
                            "excludes": [str(e) for e in l.excludes],
                            "inherit": l.inherit} for l in kb.causal], indent=2) + "\n"
    lines = []
    width = max((len(l.cause) + len(l.effect) for l in kb.causal), default=0) + 4
    for l in kb.causal:
        edge = f"{l.cause} -> {l.effect}"
        ev = ""
        if l.supports:
            ev += "  supports " + ", ".join(str(e) for e in l.supports)
        if l.excludes:
            ev += "  excludes " + ", ".join(str(e) for e in l.excludes)
        if not l.inherit:
            ev += f"  (explains {l.effect} only, not its refinements)"
        lines.append(f"{edge:<{width}} w={l.weight:<4g} {l.description}{ev}")
    return "\n".join(lines) + "\n"


_DOC_RE = re.compile(r'\(defrule \S+\s+"((?:[^"\\]|\\.)*)"')
#: a rule's salience: CLIPS prints its declare right after the name and comment
#: (matched there only: searched for anywhere, a long run of the words in a
#: string made the search quadratic)
_SALIENCE_RE = re.compile(r"\s*\(declare \(salience ([^)]+)\)\)")
_NAME_RE = re.compile(r"\(defrule \S+")


def rule_table(engine) -> dict[str, list[dict]]:
    """Rules per file with their documentation string and salience."""
    out: dict[str, list[dict]] = {}
    texts = {r.name: str(r) for r in engine.env.rules()}
    for path, names in engine.rules_by_file.items():
        rows = []
        for name in names:
            text = texts.get(name, "")
            doc = _DOC_RE.match(text)
            head = doc or _NAME_RE.match(text)
            sal = _SALIENCE_RE.match(text, head.end()) if head else None
            lhs, _, rhs = text.partition(" => ")
            reads = sorted(set(re.findall(r"(?:^|\s|<-\s)\((?!declare|not |test |and |or |exists |forall )([a-z][\w-]*)[\s)]",
                                          lhs.split('"', 2)[-1] if doc else lhs)))
            writes = sorted(set(re.findall(r"\(assert \(([a-z][\w-]*)", rhs)))
            rows.append({"name": name, "doc": " ".join(doc.group(1).split()) if doc else "",
                         "salience": sal.group(1) if sal else "0", "reads": reads, "asserts": writes})
        out[path] = rows
    return out


def show_rules(engine, fmt: str) -> str:
    table = rule_table(engine)
    if fmt == "json":
        return json.dumps(table, indent=2) + "\n"
    if fmt == "dot":
        out = ["digraph rules {", "  rankdir=LR;", "  node [fontsize=10];"]
        templates: set[str] = set()
        for i, (path, rows) in enumerate(table.items()):
            out.append(f"  subgraph cluster_{i} {{")
            out.append(f"    label={_dot_quote(Path(path).name)};")
            for row in rows:
                out.append(f"    {_dot_quote(row['name'])} [shape=ellipse, tooltip={_dot_quote(row['doc'])}];")
            out.append("  }")
            for row in rows:
                for t in row["reads"]:
                    templates.add(t)
                    out.append(f"  {_dot_quote('T:' + t)} -> {_dot_quote(row['name'])} [color=gray];")
                for t in row["asserts"]:
                    templates.add(t)
                    out.append(f"  {_dot_quote(row['name'])} -> {_dot_quote('T:' + t)};")
        for t in sorted(templates):
            out.append(f"  {_dot_quote('T:' + t)} [shape=box, label={_dot_quote(t)}];")
        out.append("}")
        return "\n".join(out) + "\n"
    lines = []
    for path, rows in table.items():
        lines.append(f"{path} ({len(rows)} rules)")
        for row in rows:
            lines.append(f"  {row['name']}  [salience {row['salience']}]")
            if row["doc"]:
                lines.append(f"      {row['doc']}")
    return "\n".join(lines) + "\n"


def cmd_show(args) -> int:
    from kb.loader import load_kb

    if args.format == "png" and args.what == "rules":
        args._parser.error("--format png draws the taxonomy or the causal graph, not the rules (use --format dot)")
    if args.out and args.format != "png":
        args._parser.error("--out goes with --format png")
    if args.what == "rules":
        engine, _ = _load_engine(args.path, args.trust)
        # rule comments and names are the file's text: the command line shows their controls escaped
        sys.stdout.write(show_rules(engine, args.format))
        return 0
    if args.path is not None and not Path(args.path).is_dir():
        raise KBError("expected a KB folder", path=str(args.path), code="KB240")
    kb = load_kb(args.path)
    if args.format == "png":
        from engine import graphdraw

        out = args.out or f"{args.what}.png"
        draw = graphdraw.draw_taxonomy if args.what == "taxonomy" else graphdraw.draw_causal
        how = draw(kb, out)
        what = (f"taxonomy: {len(kb.taxonomy.nodes)} nodes" if args.what == "taxonomy"
                else f"causal graph: {len(kb.causal)} links")
        print(f"wrote {out} ({what}, drawn with {'Graphviz' if how == 'graphviz' else 'the built-in layout'})")
        return 0
    text = show_taxonomy(kb, args.format) if args.what == "taxonomy" else show_causal(kb, args.format)
    sys.stdout.write(text)
    return 0


# ---------------------------------------------------------------------------
# kb shell

def cmd_shell(args) -> int:
    if args.trust:
        return _shell(args)
    from engine.cli import report_error
    from engine.clips import budget, sandbox

    # Untrusted files: the shell runs in a child watched by a guardian, so that a
    # crash of CLIPS in a rule action is a KB310 fault of the files, not a dead
    # terminal. The engine's own time budget stops a run first; the guardian's,
    # a little longer, is the backstop.
    return sandbox.guarded(lambda: _shell(args), run_seconds=budget.RUN_SECONDS + 5,
                           report=lambda exc: report_error(exc, args), then="the shell stopped",
                           during="the kb shell session")


def _shell(args) -> int:
    from engine.clips.shell import Shell

    engine, kb = _load_engine(args.path, args.trust)
    what = f"KB {kb.root}" if kb is not None else f"{args.path}"
    interactive = sys.stdin.isatty()
    if interactive:
        print(f"cellsup kb shell: {what} loaded ({len(engine.rules())} rules, "
              f"{len(engine.facts())} facts). (exit) or end of input to leave.")
    shell = Shell(engine, trust=args.trust)
    shell.loop(sys.stdin)
    # piped input (a script) with a refused or failed form fails as a whole
    return 1 if shell.errors and not interactive else 0
