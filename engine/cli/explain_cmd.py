"""``cellsup explain``: explanation queries.

* ``cellsup explain FAILURE [--evidence NAME=VALUE ...] [--kb PATH] [--top N] [--json]``:
  what could have caused FAILURE given the evidence, from the causal graph
  (:func:`engine.causal.explain`).
* ``cellsup explain --event ID [--journal PATH] [--json] [--plot PNG]``: why a
  journal event happened, across all layers (:func:`engine.journal.explain_event`).
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

__all__ = ["register"]

DEFAULT_JOURNAL = "cellsup-journal.db"


def register(sub) -> None:
    p = sub.add_parser(
        "explain", help="explain a failure class given evidence, or a journal event",
        description="What could have caused FAILURE given the evidence (ranked causal chains "
                    "back to root causes), or why a recorded journal event happened.")
    p.add_argument("failure", nargs="?", metavar="FAILURE", help="a taxonomy node, e.g. part-moved")
    p.add_argument("--evidence", "-e", action="append", default=[], metavar="NAME=VALUE",
                   help="a discrete sensor reading, e.g. gripper-state=clamping (repeatable)")
    p.add_argument("--kb", dest="kb_path", metavar="PATH", help="KB folder (default: built-in KB)")
    p.add_argument("--top", type=int, default=10, help="chains to print (text output; default 10)")
    p.add_argument("--event", type=int, metavar="ID", help="explain this journal event instead")
    p.add_argument("--journal", metavar="PATH", default=None,
                   help=f"journal file for --event (default: {DEFAULT_JOURNAL})")
    p.add_argument("--plot", metavar="PNG", help="with --event: plot the trace against its band")
    p.add_argument("--png", metavar="PNG", help="draw the causal chains (the --top most plausible) to PNG, "
                                                 "with Graphviz if installed, else a built-in layout")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=run, _parser=p)


def parse_evidence(items: list[str]) -> dict[str, str]:
    """``["gripper-state=clamping", ...]`` -> dict; ExplainError EX104 on a bad item."""
    from engine.errors import ExplainError

    out: dict[str, str] = {}
    for item in items:
        name, sep, value = item.partition("=")
        if not sep or not name.strip() or not value.strip():
            raise ExplainError(f"evidence must be NAME=VALUE, got '{item}'", path="<command line>", code="EX104")
        out[name.strip()] = value.strip()
    return out


def run(args) -> int:
    if args.event is not None:
        if args.failure is not None or args.evidence:
            args._parser.error("give either FAILURE (with --evidence) or --event ID, not both")
        return _explain_event(args)
    if args.failure is None:
        args._parser.error("give a FAILURE to explain, or --event ID")
    if args.plot or args.journal:
        args._parser.error("--plot and --journal go with --event")
    from engine.causal import CausalGraph, explain, format_explanation
    from kb.loader import load_kb

    kb = load_kb(args.kb_path)
    graph = CausalGraph.from_kb(kb)
    exp = explain(graph, args.failure, parse_evidence(args.evidence))
    if args.json:
        print(json.dumps(exp.to_dict(), indent=2))
    else:
        sys.stdout.write(format_explanation(exp, top=args.top))
    if args.png:
        _draw(exp, args.png, args.top)
    return 0


def _recorded_explanation(answer: dict, event: int):
    """The causes the journal recorded for the event, shaped as the chains of an explanation."""
    from types import SimpleNamespace

    from engine.errors import ExplainError

    failure = (answer.get("diagnosis") or {}).get("failure")
    causes = [c for c in answer.get("causes") or [] if c.get("nodes")]
    if not failure or not causes:
        raise ExplainError(f"event {event} has no recorded causes to draw", path="--event", code="EX105")
    chains = [SimpleNamespace(nodes=list(c["nodes"]), score=float(c.get("score") or 0.0),
                              links=[SimpleNamespace(status=link.get("status", "unknown"), weight=link.get("weight"))
                                     for link in c.get("links") or []])
              for c in causes]
    return SimpleNamespace(failure=failure, chains=chains)


def _draw(exp, png: str, top: int) -> None:
    from engine.graphdraw import draw_explanation

    how = draw_explanation(exp, png, top=top)
    print(f"chains drawn to {png} ({'Graphviz' if how == 'graphviz' else 'built-in layout'})", file=sys.stderr)


def _explain_event(args) -> int:
    from engine.errors import EngineError

    try:
        from engine import journal
    except ModuleNotFoundError as exc:
        if exc.name != "engine.journal":
            raise
        raise EngineError("explain --event needs the journal (engine.journal), which this "
                          "installation does not have yet") from exc
    for name in ("explain_event", "render_explanation"):
        if not hasattr(journal, name):
            raise EngineError(f"explain --event needs engine.journal.{name}, which is not there yet")
    path = Path(args.journal or DEFAULT_JOURNAL)
    answer = journal.explain_event(path, args.event)
    if args.plot:
        if not hasattr(journal, "plot_event"):
            raise EngineError("--plot needs engine.journal.plot_event, which is not there yet")
        png = journal.plot_event(path, args.event, args.plot)
        print(f"plot written to {png}", file=sys.stderr)
    if args.png:
        _draw(_recorded_explanation(answer, args.event), args.png, args.top)
    if args.json:
        print(json.dumps(answer, indent=2, default=str))
    else:
        # what rules wrote into the journal may hold control characters: the command line shows them escaped
        text = journal.render_explanation(answer)
        print(text if not text.endswith("\n") else text[:-1])
    return 0
