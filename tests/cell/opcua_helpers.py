"""Start and stop `cellsup cell serve` processes on loopback for the OPC UA tests."""
from __future__ import annotations

import os
import socket
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PASSWORD = "test-password-1"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Served:
    """A `cellsup cell serve` subprocess; stopped (killed if it must) on ``stop``."""

    def __init__(self, pki: Path, *, insecure: bool = True, users: tuple[str, ...] = ("op",), seed: int = 0,
                 port: int | None = None) -> None:
        self.port = port or free_port()
        self.endpoint = f"opc.tcp://127.0.0.1:{self.port}/cellsup"
        self.pki = pki
        cmd = [sys.executable, "-m", "engine", "cell", "serve", "--endpoint", self.endpoint, "--pki", str(pki),
               "--seed", str(seed)]
        for u in users:
            cmd += ["--user", u]
        if insecure:
            cmd.append("--insecure")
        env = dict(os.environ, CELLSUP_OPCUA_PASSWORD=PASSWORD)
        self.proc = subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                     text=True)
        self.banner: list[str] = []
        deadline = time.monotonic() + 90
        while time.monotonic() < deadline:
            line = self.proc.stdout.readline()
            if not line:
                raise RuntimeError("cellsup cell serve exited: " + "".join(self.banner))
            self.banner.append(line)
            if line.startswith("stop with"):
                return
        self.stop()
        raise RuntimeError("cellsup cell serve did not start within 90 s")

    def kill(self) -> None:
        self.proc.kill()
        self.proc.wait(10)

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(15)
            except subprocess.TimeoutExpired:
                self.kill()
        if self.proc.stdout:
            self.proc.stdout.close()
