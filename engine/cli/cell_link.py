"""``--cell ENDPOINT`` and its options, shared by the commands that drive a cell.

Without ``--cell`` a command builds the simulated cell in its own process (the
in-process link). With ``--cell opc.tcp://HOST:PORT/PATH`` it supervises
through OPC UA (see docs/usage-opcua.md): the frames are bound to the
server's nodes through ``--mapping``, and a simulated cell's provocations go
through the server's simulation-only control object.
"""
from __future__ import annotations

__all__ = ["add_cell_options", "open_harness", "open_link", "check_simulated"]


def add_cell_options(p, *, cell_help: str | None = None) -> None:
    g = p.add_argument_group("OPC UA cell (docs/usage-opcua.md)")
    g.add_argument("--cell", metavar="ENDPOINT",
                   help=cell_help or "supervise the cell served at this OPC UA endpoint (opc.tcp://HOST:PORT/PATH) "
                                     "instead of a simulated cell in this process")
    g.add_argument("--mapping", default="blearn-sim", metavar="NAME",
                   help="the OPC UA mapping that binds the frames: a name in the cell model (default blearn-sim) "
                        "or a YAML file with one opcua: section")
    g.add_argument("--pki", default="cellsup-pki", metavar="DIR",
                   help="folder of this client's certificate, created on first use (default ./cellsup-pki)")
    g.add_argument("--user", metavar="NAME", help="log in as NAME; the password is read from CELLSUP_OPCUA_PASSWORD")
    g.add_argument("--login", choices=("password", "certificate"), default=None,
                   help="certificate: log in with this client's certificate (the server must trust it)")
    g.add_argument("--insecure", action="store_true",
                   help="no encryption, anonymous login: allowed only on a loopback endpoint")


def open_link(args):
    """The connected :class:`cell.opcua.OpcuaLink` the options name."""
    import logging

    from cell.opcua import Credentials, OpcuaLink

    if logging.getLogger("asyncua").level == logging.NOTSET:
        # asyncua reports revised subscription values and reconnects as warnings; the
        # link reports what matters itself (see --debug for everything)
        logging.getLogger("asyncua").setLevel(logging.ERROR)
    from cell.opcua.mapping import mapping_from_arg

    creds = Credentials.from_options(args.user, args.login, args.insecure)
    return OpcuaLink(args.cell, mapping=mapping_from_arg(args.mapping), credentials=creds, pki=args.pki).connect()


def open_harness(args, *, needs_simulation: str | None = None, **kwargs):
    """A :class:`~engine.supervisor.harness.SimHarness`: in process, or over ``--cell``.

    ``needs_simulation`` (what the command does, e.g. "a campaign"): refuse (UA106) a
    ``--cell`` that is not a served simulated cell, since that needs its control object."""
    from engine.supervisor.harness import SimHarness

    if not getattr(args, "cell", None):
        return SimHarness(seed=args.seed, **kwargs)
    from engine.supervisor.remote import RemoteCell

    link = open_link(args)
    try:
        remote = RemoteCell(link)
        check_simulated(args, remote.simulated, needs_simulation)
        return SimHarness(seed=args.seed, remote=remote, **kwargs)
    except BaseException:
        link.close()
        raise


def check_simulated(args, simulated: bool, needs_simulation: str | None = None) -> None:
    """UA106 when what the command asks of ``--cell`` needs a served simulated cell and it is not one."""
    from cell.opcua.errors import OpcuaInputError

    if simulated:
        return
    if needs_simulation:
        raise OpcuaInputError(f"{args.cell} is not a simulated cell (it has no simulation control object): "
                              f"{needs_simulation} needs `cellsup cell serve`", path="--cell", code="UA106")
    if getattr(args, "provoke", None) or getattr(args, "fault", None):
        raise OpcuaInputError(f"{args.cell} is not a simulated cell (it has no simulation control object): "
                              f"--provoke and --fault work only with `cellsup cell serve`",
                              path="--provoke" if args.provoke else "--fault", code="UA106")
