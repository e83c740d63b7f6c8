"""The ``cellsup`` command line.

Each command group lives in its own module with a ``register(subparsers)``
function; handlers take the parsed ``args`` and return an exit code. Modules
import heavy dependencies (pybullet, matplotlib, clips) inside their handlers
so that ``cellsup kb check`` starts fast.

Exit codes: 0 success, 1 a problem in the user's input (``path:line: [CODE]
message`` on stderr, no traceback; ``--debug`` shows it), 2 bad usage.
"""
from __future__ import annotations

import argparse
import importlib
import logging
import sys

from kb.errors import CellsupError, InputError

__all__ = ["main", "build_parser"]

# Command-group modules, in the order their commands appear in --help.
COMMAND_MODULES = (
    "engine.cli.demo_cmd",
    "engine.cli.kb_cmd",
    "engine.cli.explain_cmd",
    "engine.cli.cell_cmd",
    "engine.cli.learn_cmd",
    "engine.cli.run_cmd",
    "engine.cli.campaign_cmd",
    "engine.cli.bench_cmd",
)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="cellsup",
        description="Evolutive execution supervisor for robotized assembly cells.",
    )
    parser.add_argument("--debug", action="store_true", help="show tracebacks and debug logging")
    parser.add_argument("-v", "--verbose", action="store_true", help="info-level logging")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name != name:  # a real missing dependency, not a command group not written yet
                raise
            continue
        module.register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    level = logging.DEBUG if args.debug else (logging.INFO if args.verbose else logging.WARNING)
    logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s")
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except InputError as exc:
        if args.debug:
            raise
        for diag in exc.diagnostics:
            print(str(diag), file=sys.stderr)
        return 1
    except CellsupError as exc:
        if args.debug:
            raise
        print(f"cellsup: error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("cellsup: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
