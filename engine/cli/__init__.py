"""The ``cellsup`` command line.

Each command group lives in its own module with a ``register(subparsers)``
function; handlers take the parsed ``args`` and return an exit code. Modules
import heavy dependencies (pybullet, matplotlib, clips) inside their handlers
so that ``cellsup kb check`` starts fast.

Exit codes: 0 success, 1 a problem in the user's input (``path:line: [CODE]
message`` on stderr, no traceback; ``--debug`` shows it), 2 bad usage.

The global flags (``--debug``, ``-v``, ``-q``) may come before or after the
command; ``--json`` before the command means the command's own ``--json``.
A misspelt command or option gets the nearest one suggested, and every
command's ``--help`` shows its defaults and an example from :data:`EXAMPLES`.
"""
from __future__ import annotations

import argparse
import difflib
import importlib
import logging
import re
import sys

from kb.errors import CellsupError, InputError, escape_controls

__all__ = ["main", "build_parser", "EXAMPLES", "version"]

#: Flags of the whole program, accepted anywhere on the command line.
GLOBAL_FLAGS = ("--debug", "-v", "--verbose", "-q", "--quiet")

#: One real example per command (shown at the end of its --help; tests/test_cli_help.py runs the parser on each).
EXAMPLES = {
    "demo": "cellsup demo --seed 0 --out cellsup-demo",
    "kb check": "cellsup kb check examples/clp/typo.clp",
    "kb load": "cellsup kb load --json",
    "kb show": "cellsup kb show causal --format png --out causal.png",
    "kb shell": "echo '(facts)' | cellsup kb shell",
    "explain": "cellsup explain part-lost -e gripper-state=closed --top 3",
    "cell show": "cellsup cell show scara_1",
    "cell serve": "cellsup cell serve --endpoint opc.tcp://127.0.0.1:4840/cellsup --user operator --pki cellsup-pki",
    "cell snapshot": "cellsup cell snapshot --png cell.png --operation approach-ungrasp --provoke object-moving",
    "train": "cellsup train approach-ungrasp --episodes 20 --seed 1 --store sim.db",
    "learn": "cellsup learn sim.db --algorithm skil --spec approach-ungrasp --out learned.clp",
    "evaluate": "cellsup evaluate sim.db --folds 5",
    "dataset info": "cellsup dataset info sim.db",
    "dataset import": "cellsup dataset import ../shared/data/uci-robot-failures/lp4.data --spec approach-ungrasp "
                      "--out examples.db",
    "dataset export": "cellsup dataset export sim.db --format uci --out sim.data",
    "campaign": "cellsup campaign --runs 100 --seed 90000 --band-k 4 6 8 --out campaign",
    "learn-contact": "cellsup campaign --runs 20 --out c && cellsup learn-contact c/journal.db --out contact-motion.yaml",
    "run": "cellsup run examples/plans/pick-and-place.yaml --provoke slippage@transfer --journal run.db",
    "bench": "cellsup bench kb",
}


def version() -> str:
    from importlib.metadata import PackageNotFoundError
    from importlib.metadata import version as _version

    try:
        return _version("cellsup")
    except PackageNotFoundError:  # a source tree that is not installed
        return "unknown"


class HelpFormatter(argparse.RawDescriptionHelpFormatter):
    """Shows each option's default unless its help already says it."""

    def _get_help_string(self, action):
        text = action.help or ""
        default = action.default
        if ("default" in text or default is None or default is False or default is argparse.SUPPRESS
                or action.nargs == 0 or not action.option_strings or default == []):
            return text
        return f"{text} (default: %(default)s)".lstrip()


class CellsupParser(argparse.ArgumentParser):
    """An ArgumentParser that suggests the nearest command for a misspelt one."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("formatter_class", HelpFormatter)
        super().__init__(*args, **kwargs)

    def error(self, message: str):
        m = re.search(r"invalid choice: '([^']*)' \(choose from (.*)\)", message)
        if m:
            choices = re.findall(r"'([^']*)'", m.group(2)) or [c.strip() for c in m.group(2).split(",")]
            near = difflib.get_close_matches(m.group(1), choices, n=1, cutoff=0.5)
            if near:
                message += f"; did you mean '{near[0]}'?"
        super().error(message)


def _hoist_global_flags(argv: list[str]) -> list[str]:
    """Move the global flags to the front, wherever they are (up to a ``--``)."""
    end = argv.index("--") if "--" in argv else len(argv)
    flags = [a for a in argv[:end] if a in GLOBAL_FLAGS]
    rest = [a for a in argv[:end] if a not in GLOBAL_FLAGS]
    return flags + rest + argv[end:]


def _leaves(parser: argparse.ArgumentParser, path: tuple[str, ...] = ()):
    subs = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    if not subs:
        yield path, parser
    for action in subs:
        for name, child in action.choices.items():
            yield from _leaves(child, path + (name,))

# Command-group modules, in the order their commands appear in --help.
COMMAND_MODULES = (
    "engine.cli.demo_cmd",
    "engine.cli.kb_cmd",
    "engine.cli.explain_cmd",
    "engine.cli.cell_cmd",
    "engine.cli.learn_cmd",
    "engine.cli.evaluate_cmd",
    "engine.cli.dataset_cmd",
    "engine.cli.run_cmd",
    "engine.cli.campaign_cmd",
    "engine.cli.contact_cmd",
    "engine.cli.bench_cmd",
)


def build_parser() -> argparse.ArgumentParser:
    parser = CellsupParser(
        prog="cellsup",
        description="Evolutive execution supervisor for robotized assembly cells.",
        epilog="The flags above may also follow the command (cellsup kb load --debug).\n"
               "example: cellsup demo, then cellsup explain --event 86 --journal cellsup-demo/journal.db",
    )
    parser.add_argument("--version", action="version", version=f"cellsup {version()}")
    parser.add_argument("--debug", action="store_true", help="show tracebacks and debug logging")
    parser.add_argument("-v", "--verbose", action="store_true", help="info-level logging")
    parser.add_argument("-q", "--quiet", action="store_true",
                        help="no progress on stderr (also: environment CELLSUP_PROGRESS=off)")
    parser.add_argument("--json", dest="global_json", action="store_true",
                        help="the command's own --json (for the commands that have one)")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name != name:  # a real missing dependency, not a command group not written yet
                raise
            continue
        module.register(sub)
    for path, leaf in _leaves(parser):
        if not path:
            continue
        leaf.set_defaults(_parser=leaf)
        for action in leaf._actions:  # an option with no help text still shows its default
            if action.help is None and action.option_strings and action.nargs != 0 \
                    and not (action.default is None or action.default is False or action.default == []):
                action.help = "default: %(default)s"
        example = EXAMPLES.get(" ".join(path))
        if example and not leaf.epilog:
            leaf.epilog = f"example:\n  {example}"
    return parser


def _parse(parser: argparse.ArgumentParser, argv: list[str]) -> argparse.Namespace:
    args, extra = parser.parse_known_args(argv)
    if extra:
        leaf = getattr(args, "_parser", parser)
        options = [o for a in leaf._actions for o in a.option_strings]
        hints = []
        for token in extra:
            if token.startswith("-"):
                near = difflib.get_close_matches(token.split("=")[0], options + list(GLOBAL_FLAGS), n=1, cutoff=0.6)
                if near:
                    hints.append(near[0] if len(extra) == 1 else f"{near[0]} for {token}")
        leaf.error(f"unrecognized arguments: {' '.join(extra)}" + (f"; did you mean {', '.join(hints)}?" if hints else ""))
    if args.global_json:
        if not hasattr(args, "json"):
            getattr(args, "_parser", parser).error("--json: this command has no JSON output")
        args.json = True
    return args


class _Escaped:
    """A text stream that shows control characters written to it as escapes
    (:func:`kb.errors.escape_controls`): a file's name or a rule's text printed
    by any command cannot drive the terminal. ``keep`` are the controls a stream
    may write itself (a progress bar's carriage return on stderr)."""

    def __init__(self, stream, keep: str = "") -> None:
        self._stream = stream
        self._keep = keep

    def write(self, text: str) -> int:
        if self._keep and self._keep in text:
            shown = self._keep.join(escape_controls(part) for part in text.split(self._keep))
        else:
            shown = escape_controls(text)
        self._stream.write(shown)
        return len(text)

    def __getattr__(self, name):
        return getattr(self._stream, name)


def main(argv: list[str] | None = None) -> int:
    out, err = sys.stdout, sys.stderr
    sys.stdout, sys.stderr = _Escaped(out), _Escaped(err, keep="\r")
    try:
        return _main(argv)
    finally:
        sys.stdout, sys.stderr = out, err


def _main(argv: list[str] | None) -> int:
    parser = build_parser()
    argv = _hoist_global_flags(list(sys.argv[1:] if argv is None else argv))
    args = _parse(parser, argv)
    from engine.cli import progress

    progress.configure(False if args.quiet else None)
    level = logging.DEBUG if args.debug else (logging.INFO if args.verbose else logging.WARNING)
    logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s")
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except BaseException as exc:  # noqa: BLE001 - report_error re-raises what is not ours
        return report_error(exc, args)


def report_error(exc: BaseException, args) -> int:
    """Print ``exc`` as the command line does and give its exit status (re-raise
    what is no error of the user's, or everything under --debug)."""
    if isinstance(exc, InputError) and not args.debug:
        for diag in exc.diagnostics:
            print(str(diag), file=sys.stderr)
        return 1
    if isinstance(exc, CellsupError) and not args.debug:
        print(f"cellsup: error: {exc}", file=sys.stderr)
        return 1
    if isinstance(exc, KeyboardInterrupt):
        print("cellsup: interrupted", file=sys.stderr)
        return 130
    if isinstance(exc, BrokenPipeError):
        return 0
    raise exc


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
