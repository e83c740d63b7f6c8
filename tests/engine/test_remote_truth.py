"""Over OPC UA too, the ground truth stays on the harness's side.

The truth of a served simulated cell is labelled in the server and reaches the
harness through the simulation-only control object (``simulation``). These
checks show that the supervisor's path to a served cell (the frames bound to the
link, the port's reads and the deviation's snapshot) cannot reach that object,
and tests/engine/test_campaign.py checks that no supervisor module names it or
the truth.
"""
from __future__ import annotations

import tempfile

from cell.model import load_cell_model
from cell.opcua import Credentials, OpcuaLink
from cell.opcua.mapping import builtin_mapping, load_mappings
from engine.supervisor.frameport import SENSOR_SLOTS
from engine.supervisor.linkreads import ask_snapshot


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
