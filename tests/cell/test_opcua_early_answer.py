"""A stopped move over OPC UA goes on from its deviation notification: the notification names
the call and carries its answer, and the call's own answer is joined at the link's next use.
A served cell on 127.0.0.1 (the real asyncua client and server); the server's control object
holds a stopped move's answer behind its notification, as a server that hangs between the two.
"""
from __future__ import annotations

import threading

import pytest

from cell.errors import ControllerFault
from cell.model import load_cell_model
from cell.opcua import Credentials, OpcuaLink
from engine.supervisor.linkreads import ask_snapshot

from .opcua_helpers import Served

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    s = Served(tmp_path_factory.mktemp("pki") / "server", insecure=True)
    yield s
    s.stop()


def _link(endpoint, tmp_path, **kw):
    return OpcuaLink(endpoint, credentials=Credentials(insecure=True), pki=tmp_path / "client", **kw)


def _stopping(link):
    """Frames bound to ``link`` and a monitor condition that stops the next move at once."""
    fs = load_cell_model(request_timeout=2.0)
    link.bind(fs)
    mon = fs.server("low_level_monitor")
    mon.request("DEFINE_CONDITION", name="always", channel="force", op=">", threshold=-1.0)
    ask_snapshot(fs, "low_level_monitor", "gripper_1")   # as the supervisor's port does before a move
    return fs, mon


def test_the_notification_answers_the_move_and_the_late_answer_is_joined(served, tmp_path):
    with _link(served.endpoint, tmp_path) as link:
        fs, mon = _stopping(link)
        mon.request("START_EVALUATION", name="always")
        normal = fs.call("scara_1", "move_wc", 0.35, 0.1, 0.38, 0.0)
        assert normal["status"] == "interrupted"
        link.join()
        # the next stopped move's answer leaves the server 0.4 s after its notification (held
        # longer, the server answers no request of the session meanwhile, and it lapses)
        link.simulation({"op": "hold-stopped-answer", "seconds": 0.4})
        early = fs.call("scara_1", "move_wc", 0.35, 0.05, 0.38, 0.0)
        assert link.answer_pending     # the supervisor has the answer; the call's own is still on its way
        assert early["status"] == "interrupted" and early["deviation"]["name"] == "always"
        assert set(early) == set(normal) and early["snapshot"]["requests"][0]["trace"]
        assert link.last_deviation["deviation"] == early["deviation"]
        # the next request joins the late answer first, then goes out
        assert fs.get("feeder_1", "part_present") in (True, False)
        assert not link.answer_pending
        mon.request("STOP_EVALUATION", name="always")


def test_a_stopped_moves_answer_that_never_comes_is_a_named_fault_of_the_next_request(served, tmp_path):
    with _link(served.endpoint, tmp_path, call_timeout=1.5) as link:
        fs, mon = _stopping(link)
        link.simulation({"op": "hold-stopped-answer", "seconds": 4.0})
        mon.request("START_EVALUATION", name="always")
        try:
            early = fs.call("scara_1", "move_wc", 0.35, 0.1, 0.38, 0.0)
            assert early["status"] == "interrupted" and link.answer_pending
            # the move's answer does not come within its 1.5 s (and the session lapses meanwhile):
            # the next request says so, as the move's system fault, never as a motion failure
            with pytest.raises(ControllerFault) as e:
                fs.get("feeder_1", "part_present")
            assert e.value.fault in ("controller-not-answering", "connection-lost") and "move_wc" in str(e.value)
            assert not link.answer_pending
            threading.Event().wait(2.6)   # the held answer is gone; the link reconnects and goes on
            assert fs.get("feeder_1", "part_present") in (True, False) and link.reconnects >= 1
        finally:
            mon.request("STOP_EVALUATION", name="always")
