"""Interoperability: node-opcua (Node.js), an OPC UA client independent of asyncua, drives the
served cell: browses it, reads sensor variables, calls a guarded move.

Needs Node.js and ``tests/interop/node_modules`` (``.ci/run`` installs it: ``cd tests/interop
&& npm install``); skips with a message without them.
"""
from __future__ import annotations

import json
import shutil
import subprocess

import pytest

from .opcua_helpers import ROOT, Served

INTEROP = ROOT / "tests" / "interop"
pytestmark = pytest.mark.slow


def test_node_opcua_browses_reads_and_moves(tmp_path):
    node = shutil.which("node")
    if node is None or not (INTEROP / "node_modules" / "node-opcua").is_dir():
        pytest.skip("node-opcua not installed (cd tests/interop && npm install)")
    server = Served(tmp_path / "pki", insecure=True, users=())
    try:
        out = subprocess.run([node, str(INTEROP / "drive_cell.js"), server.endpoint], capture_output=True, text=True,
                             timeout=120)
    finally:
        server.stop()
    assert out.returncode == 0, out.stderr
    line = next(x for x in out.stdout.splitlines() if x.startswith("RESULT "))
    got = json.loads(line[len("RESULT "):])
    # an object per device, the controller servers and the simulation-only control object
    for name in ("scara_ctrl_1", "feeder_1", "gripper_1", "ft_sensor_1", "low_level_monitor", "simulation"):
        assert name in got["objects"]
    assert {"part_present", "stock", "problem", "feed"} <= set(got["feeder"])
    assert got["reads"]["feeder_1.part_present"] is True
    assert got["reads"]["tool_magazine_1.tool_on_wrist"] == "gripper-1"
    assert got["reads"]["ft_sensor_1.signal"] == "ok"
    assert len(got["reads"]["scara_1.current_position"]) == 4
    assert got["call_status"] == "Good" and got["answer"]["status"] == "done" and got["answer"]["samples"] > 0
    assert got["after"][:3] == pytest.approx([0.35, 0.1, 0.38], abs=2e-3)
