"""Over OPC UA too, the ground truth stays on the harness's side.

The truth of a served simulated cell is labelled in the server and reaches the
harness through the simulation-only control object (``simulation``). These
checks show that the supervisor's path to a served cell (the frames bound to the
link, the port's reads and the deviation's snapshot) cannot reach that object,
and that no supervisor module names it (tests/engine/test_campaign.py checks the
truth itself the same way).
"""
from __future__ import annotations

import ast
import tempfile
from pathlib import Path

import pytest

from cell.model import load_cell_model
from cell.opcua import Credentials, OpcuaLink
from cell.opcua.mapping import builtin_mapping, load_mappings
from engine.supervisor.frameport import SENSOR_SLOTS
from engine.supervisor.linkreads import ask_snapshot

ROOT = Path(__file__).resolve().parents[2]
HARNESS_SIDE = {"supervisor/harness", "supervisor/truth", "supervisor/remote"}
SUPERVISOR_MODULES = sorted(
    f"{p.parent.name}/{p.stem}" for d in ("supervisor", "tutor") for p in (ROOT / "engine" / d).glob("*.py")
    if f"{d}/{p.stem}" not in HARNESS_SIDE and p.stem != "__init__")
#: What reaches the control object or the truth it labels: names no supervisor module uses.
CONTROL = ("simulation", "remotesim", "remotecell", "node_run", "node_truth")


@pytest.mark.parametrize("name", SUPERVISOR_MODULES)
def test_no_supervisor_module_reaches_the_control_object(name):
    tree = ast.parse((ROOT / "engine" / f"{name}.py").read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            mods = [a.name for a in node.names] if isinstance(node, ast.Import) else [node.module or ""]
            for m in mods:
                assert not m.startswith(("engine.supervisor.remote", "cell.opcua.control", "cell.sim")), (name, m)
            for a in node.names:
                assert not any(c in a.name.lower() for c in CONTROL), (name, a.name)
        if isinstance(node, ast.Attribute):
            assert not any(c in node.attr.lower() for c in CONTROL), (name, node.attr)
        if isinstance(node, ast.Name):
            assert not any(c in node.id.lower() for c in CONTROL), (name, node.id)


def test_no_mapping_binds_a_frame_to_the_control_object():
    # the frames the supervisor reads and calls are bound through a mapping: none names the
    # simulation object's nodes, so no slot, method or server proxy reaches it
    for name, m in load_mappings().items():
        nodes = [node for _what, node in m.nodes()]
        assert nodes and not any("simulation" in str(n).lower() for n in nodes), name
        assert not any(server == "simulation" for server, _service in m.services), name


def test_the_deviation_snapshot_asks_for_sensors_and_the_monitor_only():
    # what the port asks a served cell to send with a deviation: the sensor slots it reads and
    # the low-level monitor's trace and health, all through the mapping
    link = OpcuaLink("opc.tcp://127.0.0.1:4840/cellsup", credentials=Credentials(insecure=True),
                     pki=tempfile.mkdtemp(prefix="cellsup-pki-"))
    frames = load_cell_model()
    link.bind(frames)   # binding needs no connection
    assert ask_snapshot(frames, "low_level_monitor", "gripper_1") is link
    spec = link.deviation_snapshot
    m = builtin_mapping("blearn-sim")
    assert [tuple(s) for s in spec["slots"]] == [("gripper_1" if f == "$tool" else f, s)
                                                for f, s in SENSOR_SLOTS.values()]
    assert all(tuple(s) in m.slots for s in spec["slots"])
    assert [(srv, svc) for srv, svc, _p in spec["requests"]] == [("low_level_monitor", "GET_BEHAVIOR"),
                                                                ("low_level_monitor", "CONSULT_SENSOR")]
    assert all((srv, svc) in m.services for srv, svc, _p in spec["requests"])
    assert "simulation" not in str(spec).lower()
