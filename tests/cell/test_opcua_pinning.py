"""The client checks the server's certificate against the one it trusted on first use
before it opens a session: a server showing another certificate (an impostor answering on
the cell's endpoint) is refused (UA107) without ever receiving the operator's password.
The impostor is a plain asyncua server on 127.0.0.1 that writes down every login it gets."""
from __future__ import annotations

import asyncio
import threading

import pytest

pytest.importorskip("asyncua")

from asyncua import Server, ua  # noqa: E402
from asyncua.crypto.permission_rules import User, UserRole  # noqa: E402
from asyncua.server.user_managers import UserManager  # noqa: E402

from cell.opcua.errors import OpcuaInputError  # noqa: E402
from cell.opcua.security import Credentials, Pki  # noqa: E402
from cell.opcua.session import Session  # noqa: E402
from tests.cell.opcua_helpers import free_port  # noqa: E402


class _Recorder(UserManager):
    def __init__(self):
        self.logins = []

    def get_user(self, iserver, username=None, password=None, certificate=None):
        self.logins.append((username, password))
        return User(role=UserRole.User, name=username)


def _serve(pki_dir, endpoint, users, ready, stop, policy=ua.SecurityPolicyType.Basic256Sha256_SignAndEncrypt):
    async def main():
        pki = Pki(pki_dir, "server")
        await pki.ensure()
        server = Server(user_manager=users)
        await server.init()
        server.set_endpoint(endpoint)
        server.set_security_policy([policy])
        server.set_identity_tokens([ua.UserNameIdentityToken])
        await server.load_certificate(str(pki.cert_path))
        await server.load_private_key(str(pki.key_path))
        async with server:
            ready.set()
            while not stop.is_set():
                await asyncio.sleep(0.05)
    asyncio.run(main())


@pytest.fixture
def impostor(tmp_path, request):
    endpoint = f"opc.tcp://127.0.0.1:{free_port()}/cellsup"
    users, ready, stop = _Recorder(), threading.Event(), threading.Event()
    policy = getattr(request, "param", ua.SecurityPolicyType.Basic256Sha256_SignAndEncrypt)
    thread = threading.Thread(target=_serve, args=(tmp_path / "spki", endpoint, users, ready, stop, policy),
                              daemon=True)
    thread.start()
    assert ready.wait(30), "the test server did not start"
    yield endpoint, users
    stop.set()
    thread.join(15)


def test_a_server_with_another_certificate_gets_no_password(tmp_path, impostor):
    endpoint, users = impostor
    client_pki = Pki(tmp_path / "cpki", "client")
    asyncio.run(client_pki.ensure())
    port = endpoint.split(":")[2].split("/")[0]
    client_pki.check_server(endpoint, "AA:" * 31 + "AA")      # the genuine cell's, trusted on first use
    session = Session(endpoint, credentials=Credentials(user="operator", password="the-operators-secret"),
                      pki=tmp_path / "cpki", connect_timeout=20)
    with pytest.raises(OpcuaInputError) as info:
        session.connect()
    assert info.value.code == "UA107" and f"127.0.0.1_{port}.sha256" in str(info.value)
    assert users.logins == []                                  # no session was opened: no password went out


def test_the_first_connection_trusts_the_certificate_and_logs_in(tmp_path, impostor):
    endpoint, users = impostor
    session = Session(endpoint, credentials=Credentials(user="operator", password="pw"), pki=tmp_path / "cpki",
                      connect_timeout=20)
    try:
        session.connect()
    except Exception:  # noqa: BLE001 - a plain server lacks the cell's nodes; the login is what is looked at
        pass
    finally:
        session.close()
    assert users.logins == [("operator", "pw")]
    assert list((tmp_path / "cpki" / "servers").iterdir())[0].read_text().strip() == session.server_fingerprint


@pytest.mark.parametrize("impostor", [ua.SecurityPolicyType.NoSecurity], indirect=True)
def test_a_password_is_never_sent_in_clear_even_with_insecure(tmp_path, impostor):
    """--insecure allows an anonymous session; with --user the password still goes only
    through Sign&Encrypt, so a server offering security mode None gets no password."""
    endpoint, users = impostor
    session = Session(endpoint, credentials=Credentials(user="operator", password="pw", insecure=True),
                      pki=tmp_path / "cpki", connect_timeout=20)
    with pytest.raises(OpcuaInputError) as info:
        session.connect()
    session.close()
    assert info.value.code == "UA104" and "no endpoint with security mode Basic256Sha256 Sign&Encrypt" in str(info.value)
    assert users.logins == []
