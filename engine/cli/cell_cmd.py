"""``cellsup cell show|snapshot`` and ``cellsup train``: the cell model and the simulated cell.

``cell show`` prints the frames, their slots with facets (inherited slots
marked with where they come from) and the relations; ``cell snapshot`` writes
a picture of the simulated cell; ``train`` runs labelled training episodes with
provoked errors and appends each to an example store as soon as it is done.
"""
from __future__ import annotations

import json
import time
from collections import Counter

from kb.errors import InputError

__all__ = ["register"]


class TrainArgumentError(InputError):
    """A ``cellsup train`` argument is wrong (codes CT1xx)."""


def register(sub) -> None:
    p = sub.add_parser("cell", help="the cell model (frames, relations) and the simulated cell")
    csub = p.add_subparsers(dest="cell_command", metavar="SUBCOMMAND")
    q = csub.add_parser("show", help="frames, slots with facets, relations; inherited slots marked")
    q.add_argument("frames", nargs="*", metavar="FRAME", help="only these frames (default: all)")
    q.add_argument("--model", nargs="+", metavar="PATH", help="cell model YAML files or folders (default: built-in)")
    q.add_argument("--json", action="store_true", help="machine-readable output")
    from engine.cli.cell_link import add_cell_options

    add_cell_options(q, cell_help="browse the live OPC UA server at this endpoint through the mapping and "
                                  "report the mapped nodes it lacks (instead of printing the frames)")
    q.set_defaults(func=run_show)
    q = csub.add_parser("snapshot", help="a PNG picture of the simulated cell (works headless)")
    q.add_argument("--png", required=True, metavar="FILE", help="the picture to write")
    q.add_argument("--seed", type=int, default=0, help="simulation seed")
    q.add_argument("--operation", choices=("approach-grasp", "transfer", "approach-ungrasp"),
                   help="show the cell at the start of this operation")
    q.add_argument("--provoke", metavar="KIND", help="with --operation: arm this provocation too")
    q.add_argument("--size", default="640x480", metavar="WxH")
    q.add_argument("--labels", action="store_true",
                   help="name the devices (feeders, fixture, jig, tools, part, robot) on the picture, "
                        "and ring a provoked object in red")
    q.set_defaults(func=run_snapshot)
    q = csub.add_parser("serve", help="serve the simulated cell over OPC UA until stopped (docs/usage-opcua.md)")
    q.add_argument("--endpoint", default="opc.tcp://127.0.0.1:4840/cellsup", metavar="URL",
                   help="where to listen (default opc.tcp://127.0.0.1:4840/cellsup)")
    q.add_argument("--seed", type=int, default=0)
    q.add_argument("--gui", action="store_true", help="open the PyBullet window to watch")
    q.add_argument("--pki", default="cellsup-pki", metavar="DIR",
                   help="folder of the server certificate (created on first use) and of trusted/ client "
                        "certificates for certificate login (default ./cellsup-pki)")
    q.add_argument("--user", action="append", default=[], metavar="NAME",
                   help="accept this user; the password is read from CELLSUP_OPCUA_PASSWORD; repeatable")
    q.add_argument("--insecure", action="store_true",
                   help="also accept security mode None and anonymous logins (loopback endpoints only)")
    q.set_defaults(func=run_serve)
    p.set_defaults(func=lambda args: (p.print_help(), 2)[1])

    t = sub.add_parser("train", help="collect labelled examples of an operation from the simulated cell")
    t.add_argument("operation", metavar="OPERATION", help="approach-grasp, transfer or approach-ungrasp")
    t.add_argument("--episodes", type=int, required=True, metavar="N")
    t.add_argument("--seed", type=int, default=0)
    t.add_argument("--provoke", nargs="+", metavar="KIND",
                   help="kinds of provoked errors to draw from (default: object); see docs/usage-cell.md")
    t.add_argument("--nominal-share", type=float, default=0.25, metavar="F",
                   help="share of nominal (unprovoked) episodes (default 0.25)")
    t.add_argument("--store", required=True, metavar="PATH.db", help="example store to append to (created if missing)")
    t.add_argument("--gui", action="store_true", help="open the PyBullet window to watch")
    t.add_argument("--json", action="store_true", help="print the summary as JSON")
    add_cell_options(t, cell_help="run the episodes on the simulated cell served at this OPC UA endpoint "
                                  "(`cellsup cell serve`), through its simulation control object")
    t.set_defaults(func=run_train)


def _facet_text(facets: dict) -> str:
    parts = []
    for key in ("value", "default", "if_read", "if_write", "method"):
        if key in facets:
            v = facets[key]
            parts.append(f"{key}: {json.dumps(v) if key in ('value', 'default') else v}")
    return "; ".join(parts) if parts else "(empty)"


def _say(line: str) -> None:
    """Print a line of ``cell show``: names, docs and node ids come from files
    and servers the user may not control; the command line shows their control
    and invisible characters escaped (:func:`engine.cli.main`)."""
    print(line)


def run_show(args) -> int:
    from cell.model import load_cell_model

    if getattr(args, "cell", None):
        return run_browse(args)
    fs = load_cell_model(args.model)
    names = args.frames or None
    if names:
        for n in names:
            fs.frame(n)
    d = fs.describe(names)
    if args.json:
        print(json.dumps(d, indent=2, sort_keys=False, default=str))
        return 0
    for name, f in d["frames"].items():
        head = f"frame {name}"
        if f["is_a"]:
            head += f"  (is_a {', '.join(f['is_a'])})"
        _say(head)
        if f["doc"]:
            _say(f"  # {f['doc']}")
        for rel, targets in f["relations"].items():
            _say(f"  {rel} -> {', '.join(targets)}")
        for slot, s in f["slots"].items():
            mark = ""
            if s["inherited"]:
                mark = "  [inherited from " + s["from"] + ("" if not s.get("via") else " via " + " / ".join(s["via"])) + "]"
            _say(f"  {slot}: {_facet_text(s['facets'])}{mark}")
    print()
    print("relations")
    for name, r in d["relations"].items():
        extra = f", inherits inclusion({', '.join(r['inherits'])})" if r["inherits"] else ""
        inv = f", inverse {r['inverse_relation']}" if r["inverse_relation"] else ""
        _say(f"  {name}: {r['type']}{inv}{extra}")
    return 0


def run_serve(args) -> int:
    import os
    import signal
    import threading

    from cell.opcua.errors import OpcuaInputError
    from cell.opcua.security import PASSWORD_ENV, check_endpoint
    from cell.sim.opcua_server import serve

    check_endpoint(args.endpoint, insecure=args.insecure, option="--endpoint")
    if args.gui and _no_display():
        raise TrainArgumentError(f"no display: --gui opens a PyBullet window, but {_no_display()}; "
                                 "serve without --gui (headless), or where a display is available",
                                 path="--gui", code="CT106")
    users = {}
    if args.user:
        password = os.environ.get(PASSWORD_ENV)
        if not password:
            raise OpcuaInputError(f"--user: set the password in the environment variable {PASSWORD_ENV}",
                                  path="--user", code="UA103")
        users = {u: password for u in args.user}
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())

    def ready(cs) -> None:
        logins = ["user " + u for u in users] + ["trusted client certificates (" + str(cs.pki.trusted_dir) + ")"]
        if args.insecure:
            logins.append("anonymous (insecure)")
        print(f"serving the simulated cell (seed {args.seed}) at {args.endpoint}", flush=True)
        print(f"security: Basic256Sha256 Sign&Encrypt{' and None (insecure)' if args.insecure else ''}; "
              f"logins: {', '.join(logins)}", flush=True)
        print(f"server certificate {cs.pki.cert_path} SHA-256 {cs.fingerprint()}", flush=True)
        print("stop with Ctrl-C", flush=True)

    serve(args.endpoint, ready=ready, stop=stop, seed=args.seed, gui=args.gui, pki=args.pki, users=users,
          insecure=args.insecure)
    return 0


def run_browse(args) -> int:
    from cell.model import load_cell_model
    from engine.cli.cell_link import open_link

    link = open_link(args)
    try:
        from cell.opcua.mapping import check_against_model

        check_against_model(link.mapping, load_cell_model(args.model))
        missing = link.missing_nodes()
        total = len({n for _w, n in link.mapping.nodes()})
    finally:
        link.close()
    report = {"endpoint": args.cell, "mapping": link.mapping.name, "server_certificate": link.server_fingerprint,
              "nodes": total, "missing": [{"slot": w, "node": n} for w, n in missing]}
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        _say(f"{args.cell}: mapping {link.mapping.name}, {total} nodes, {len(missing)} missing "
              f"(server certificate SHA-256 {link.server_fingerprint})")
        for w, n in missing:
            _say(f"  missing: {w} -> {n}")
    return 0


def run_snapshot(args) -> int:
    from cell.sim import SimCell

    try:
        width, height = (int(v) for v in args.size.lower().split("x"))
    except ValueError:
        raise TrainArgumentError(f"--size must read WxH, e.g. 640x480, not '{args.size}'", path="--size",
                                 code="CT105") from None
    with SimCell(seed=args.seed) as sim:
        if args.operation:
            _arm_scene(sim, args.operation, args.provoke)
        elif args.provoke:
            raise TrainArgumentError("--provoke needs --operation", path="--provoke", code="CT104")
        if args.labels:
            from cell.sim.render import labelled_snapshot

            what = f"{args.operation}" + (f", {args.provoke} provoked" if args.provoke else "") if args.operation else ""
            named = labelled_snapshot(sim, args.png, width, height, title=what)
            ringed = "provoked object" in named
            print(f"wrote {args.png} ({width}x{height}; {len(named) - ringed} devices labelled"
                  + ("; the provoked object ringed in red" if ringed else "") + ")")
            return 0
        sim.snapshot(args.png, width, height)
    print(f"wrote {args.png} ({width}x{height})")
    return 0


def _arm_scene(sim, operation: str, provoke: str | None) -> None:
    """Set the scene up as at the start of ``operation`` (with its provocation armed)."""
    from cell.sim.episodes import plan_operation
    from cell.sim.faults import Provocation, arm_object
    from cell.sim.geometry import TOOL_LENGTH

    sim.reset()
    start, target, speed = plan_operation(sim, operation)
    sim.teleport(*start)
    if operation == "approach-grasp":
        sim.put_part_in_feeder()
    else:
        sim.grasp(sim.part)
    sim.step(16)
    if provoke:
        try:
            prov = Provocation.make(provoke).resolved(sim.rng, operation)
        except ValueError as exc:
            raise TrainArgumentError(str(exc), path="--provoke", code="CT102") from None
        if prov.is_object:
            steps = sim.server.plan(start, target, speed)
            arm_object(sim, prov, steps, operation != "approach-grasp",
                       sim.dt * sim.steps_per_sample, sim.tips_below_mount() / TOOL_LENGTH)


def _check_train_args(args):
    from cell.sim.faults import PROVOKE_KINDS
    from cell.sim.episodes import OPERATIONS

    if args.operation not in OPERATIONS:
        raise TrainArgumentError(f"unknown operation '{args.operation}' (known: {', '.join(OPERATIONS)})",
                                 path="OPERATION", code="CT101")
    for k in args.provoke or ():
        if k not in PROVOKE_KINDS:
            raise TrainArgumentError(f"unknown provocation '{k}' (known: {', '.join(PROVOKE_KINDS)})",
                                     path="--provoke", code="CT102")
    if args.episodes < 1:
        raise TrainArgumentError(f"--episodes must be at least 1, not {args.episodes}", path="--episodes", code="CT103")
    if not 0.0 <= args.nominal_share <= 1.0:
        raise TrainArgumentError(f"--nominal-share must be in [0, 1], not {args.nominal_share}",
                                 path="--nominal-share", code="CT103")
    if args.gui and getattr(args, "cell", None):
        raise TrainArgumentError("--gui with --cell: the served cell's window is the server's "
                                 "(`cellsup cell serve --gui`)", path="--gui", code="CT107")
    if args.gui:
        missing = _no_display()
        if missing:
            raise TrainArgumentError(f"no display: --gui opens a PyBullet window, but {missing}; "
                                     "run without --gui (headless), or where a display is available",
                                     path="--gui", code="CT106")


def _served_sim(args):
    """The simulated cell served at ``--cell``, restarted from ``--seed`` (its control object)."""
    from engine.cli.cell_link import check_simulated, open_link
    from engine.supervisor.remote import RemoteCell

    link = open_link(args)
    try:
        remote = RemoteCell(link)
        check_simulated(args, remote.simulated, "training episodes")
        return remote.sim(args.seed)
    except BaseException:
        link.close()
        raise


def _no_display() -> str | None:
    """Why no window can open here (None when one may): only X11/Wayland need a variable."""
    import os
    import sys

    if not sys.platform.startswith("linux"):
        return None
    display = os.environ.get("DISPLAY", "")
    if not display and not os.environ.get("WAYLAND_DISPLAY"):
        return "neither DISPLAY nor WAYLAND_DISPLAY is set"
    # a local X display (":N" or "unix:N") has a socket; without it PyBullet's C code exits the process
    host, _, number = display.partition(":")
    if display and host in ("", "unix") and not os.environ.get("WAYLAND_DISPLAY"):
        n = number.split(".")[0]
        if n.isdigit() and not os.path.exists(f"/tmp/.X11-unix/X{n}"):
            return f"DISPLAY={display} names no running X server"
    return None


def _domain_attributes(operation: str) -> dict[str, list[str]] | None:
    """The classification attributes of the operation's learning domain (``kb/domains``)."""
    import kb

    for spec in kb.load_kb().domains.values():
        if getattr(spec, "operation", spec.name) == operation:
            return {a: list(v) for a, v in spec.attributes.items()}
    return None


def _in_domain(labels: dict[str, str], domain: dict[str, list[str]] | None) -> dict[str, str]:
    """The labels the learners of the domain know (all labels go to ``meta["ground_truth"]``)."""
    if domain is None:
        return dict(labels)
    return {a: v for a, v in labels.items() if v in domain.get(a, ())}


def run_train(args) -> int:
    _check_train_args(args)
    import numpy as np

    from cell.sim import SimCell
    from cell.sim.faults import APPLIES, draw_provocation
    from cell.sim.episodes import run_episode
    from engine.cli.progress import Progress
    from learning.store import Example, ExampleStore

    kinds = args.provoke or ["object"]
    usable = [k for k in kinds if args.operation in APPLIES.get(k, (args.operation,))]
    if not usable:
        raise TrainArgumentError(f"none of --provoke {' '.join(kinds)} applies to {args.operation}",
                                 path="--provoke", code="CT102")
    domain = _domain_attributes(args.operation)
    counts: Counter[str] = Counter()
    provoked = 0
    start = time.perf_counter()
    if getattr(args, "cell", None):
        sim = _served_sim(args)
        from cell.sim.episodes import Episode

        def episode():
            return Episode(**sim.episode(args.operation, kinds=usable, nominal_share=args.nominal_share))
    else:
        try:
            sim = SimCell(seed=args.seed, gui=args.gui)
        except Exception as exc:  # PyBullet could not open its window (no or unusable display)
            if not args.gui:
                raise
            raise TrainArgumentError(f"no display: PyBullet could not open its window ({exc})",
                                     path="--gui", code="CT106") from exc

        def episode():
            prov = draw_provocation(sim.rng, args.operation, kinds=usable, nominal_share=args.nominal_share)
            return run_episode(sim, args.operation, prov)
    # the cell first: a run that cannot start leaves no empty store behind
    with sim, ExampleStore(args.store) as store, \
            Progress(args.episodes, "episodes", plain_every_s=0) as bar:  # each line reports a stored example
        for i in range(args.episodes):
            ep = episode()
            provoked += ep.provocation is not None
            counts[ep.label] += 1
            meta = dict(ep.meta)
            meta.update({"provocation": ep.provocation, "deviation": ep.deviation, "window_start": ep.window_start,
                         "episode": i})
            meta["ground_truth"] = dict(ep.labels)
            store.add(Example(operation=args.operation, label=ep.label, attributes=_in_domain(ep.labels, domain),
                              window=np.asarray(ep.window), trace=np.asarray(ep.trace), source="sim",
                              seed=args.seed, meta=json.loads(json.dumps(meta, default=str))))
            bar.update(note=f"{provoked} failures provoked")
    elapsed = time.perf_counter() - start
    summary = {"operation": args.operation, "episodes": args.episodes, "provoked": provoked,
               "seconds": round(elapsed, 2), "episodes_per_s": round(args.episodes / elapsed, 1),
               "classes": dict(sorted(counts.items())), "store": str(args.store)}
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        print(f"{args.episodes} {args.operation} episodes ({provoked} provoked) in {elapsed:.1f} s "
              f"-> {args.store}")
        for label, n in sorted(counts.items(), key=lambda kv: (-kv[1], kv[0])):
            print(f"  {label:<16} {n}")
    return 0
