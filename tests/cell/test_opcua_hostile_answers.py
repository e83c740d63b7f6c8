"""Whatever a server on the endpoint answers, the client raises a controller fault
or a clear error, never a Python traceback: nested JSON past the decoder's limit,
text that is no JSON, an answer of the wrong shape."""
from __future__ import annotations

import subprocess
import sys
import textwrap
import time

import pytest

from cell.errors import ControllerFault
from cell.opcua import codec

from .opcua_helpers import ROOT, free_port

# The project's own simulated server, every answer replaced by one nested 50,000 deep:
# what any program listening on the endpoint could send.
HOSTILE = textwrap.dedent("""
    import signal, sys, threading
    from cell.opcua import codec
    import cell.sim.opcua_server as srv
    srv.codec.dumps = codec.dumps = lambda value: "[" * 50000 + "]" * 50000
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    srv.serve(sys.argv[1], ready=lambda cs: print("ready", flush=True), stop=stop, insecure=True, pki=sys.argv[2])
    """)


def test_the_decoder_refuses_deep_long_and_broken_text():
    for text, words in (("[" * 50000 + "]" * 50000, "nested too deeply"), ("{\"a\": ", "not JSON"),
                        (" " * (codec.MAX_TEXT + 1), "characters long")):
        with pytest.raises(ControllerFault, match=words) as info:
            codec.loads(text)
        assert info.value.fault == "controller-fault"
    with pytest.raises(ControllerFault, match="a JSON list, not an object"):
        codec.loads_mapping("[1, 2]")
    assert codec.loads('{"ok": [1.5, true]}') == {"ok": [1.5, True]}
    # plain text that opens with a bracket stays text; a JSON slot must be JSON
    assert codec.from_plain("[not json") == "[not json"
    with pytest.raises(ControllerFault):
        codec.from_plain("[" * 50000, "json")


def test_run_against_a_server_answering_deep_json_ends_with_a_clear_error(tmp_path):
    endpoint = f"opc.tcp://127.0.0.1:{free_port()}/cellsup"
    script = tmp_path / "hostile.py"
    script.write_text(HOSTILE)
    server = subprocess.Popen([sys.executable, str(script), endpoint, str(tmp_path / "pki")], cwd=ROOT,
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        deadline = time.monotonic() + 90
        while time.monotonic() < deadline and (line := server.stdout.readline()) and not line.startswith("ready"):
            pass
        res = subprocess.run([sys.executable, "-m", "engine", "run", "examples/plans/pick-and-place.yaml",
                              "--cell", endpoint, "--insecure", "--pki", str(tmp_path / "client-pki"),
                              "--journal", str(tmp_path / "j.db"), "--nominal-runs", "0"],
                             cwd=ROOT, capture_output=True, text=True, timeout=240)
    finally:
        server.terminate()
        try:
            server.wait(15)
        except subprocess.TimeoutExpired:
            server.kill()
        server.stdout.close()
    out = res.stdout + res.stderr
    assert res.returncode == 1, out
    assert "Traceback" not in out and "RecursionError" not in out, out
    assert "is JSON nested too deeply to read" in out, out
