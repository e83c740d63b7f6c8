"""A PKI folder from elsewhere (a checkout, a shared disk) may hold symbolic links under
the names cellsup writes: the private key, the certificate, a server's fingerprint kept
on first use. Each is refused (UA113) before anything is written through it."""
from __future__ import annotations

import asyncio

import pytest

pytest.importorskip("asyncua")

from cell.opcua.errors import OpcuaInputError  # noqa: E402
from cell.opcua.security import Pki  # noqa: E402


@pytest.mark.parametrize("name", ["client-key.pem", "client-cert.der"])
def test_a_key_or_certificate_name_that_is_a_link_is_refused_unwritten(tmp_path, name):
    pki, stolen = tmp_path / "pki", tmp_path / "attacker" / "stolen"
    pki.mkdir()
    stolen.parent.mkdir()
    (pki / name).symlink_to(stolen)   # dangling: the key would be created there
    with pytest.raises(OpcuaInputError) as info:
        asyncio.run(Pki(pki, "client").ensure())
    assert str(info.value).startswith(f"{pki / name}: [UA113] a symbolic link (to {stolen})")
    assert not stolen.exists() and list(stolen.parent.iterdir()) == []


def test_a_pki_folder_that_is_a_link_is_refused(tmp_path):
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    (tmp_path / "pki").symlink_to(elsewhere, target_is_directory=True)
    with pytest.raises(OpcuaInputError) as info:
        asyncio.run(Pki(tmp_path / "pki", "server").ensure())
    assert info.value.code == "UA113" and list(elsewhere.iterdir()) == []


def test_a_planted_fingerprint_link_is_refused_and_a_real_one_is_kept(tmp_path, victim):
    pki = Pki(tmp_path / "pki", "client")
    asyncio.run(pki.ensure())
    servers = tmp_path / "pki" / "servers"
    servers.mkdir()
    (servers / "127.0.0.1_4840.sha256").symlink_to(victim)
    with pytest.raises(OpcuaInputError) as info:
        pki.check_server("opc.tcp://127.0.0.1:4840/cellsup", "ab" * 32)
    assert info.value.code == "UA113" and victim.read_text() == "precious user data"
    pki.check_server("opc.tcp://127.0.0.1:4841/cellsup", "cd" * 32)   # first use: kept, a regular file
    kept = servers / "127.0.0.1_4841.sha256"
    assert kept.read_text() == "cd" * 32 + "\n" and not kept.is_symlink()
    pki.check_server("opc.tcp://127.0.0.1:4841/cellsup", "cd" * 32)   # the same again: accepted


def test_the_key_is_private_from_its_creation_even_under_a_permissive_umask(tmp_path):
    """The key is created 0600 by the call that creates it (an open with that mode), not
    chmod-ed afterwards: under umask 000 a chmod-after writer would leave it 0666 first."""
    import os
    import stat

    old = os.umask(0)
    try:
        asyncio.run(Pki(tmp_path / "pki", "server").ensure())
    finally:
        os.umask(old)
    mode = lambda p: stat.S_IMODE(os.stat(p).st_mode)  # noqa: E731
    assert mode(tmp_path / "pki") == 0o700 and mode(tmp_path / "pki" / "trusted") == 0o700
    assert mode(tmp_path / "pki" / "server-key.pem") == 0o600
    assert (tmp_path / "pki" / "server-cert.der").read_bytes()[:1] == b"\x30"   # a DER certificate


def test_a_key_others_may_read_or_a_folder_others_may_write_is_refused(tmp_path):
    import os

    pki = Pki(tmp_path / "pki", "client")
    asyncio.run(pki.ensure())
    first = pki.fingerprint()
    asyncio.run(pki.ensure())                      # a second use keeps the key and the certificate
    assert pki.fingerprint() == first
    os.chmod(pki.key_path, 0o644)
    with pytest.raises(OpcuaInputError) as info:
        asyncio.run(pki.ensure())
    assert str(info.value) == (f"{pki.key_path}: [UA114] mode 0644: others may read the private key: "
                               f"refused (chmod 600 it, or give another --pki folder)")
    os.chmod(pki.key_path, 0o600)
    os.chmod(pki.trusted_dir, 0o777)               # anyone could plant a trusted client certificate
    with pytest.raises(OpcuaInputError) as info:
        asyncio.run(pki.ensure())
    assert info.value.code == "UA114" and "others may write in it" in str(info.value)


def test_a_servers_folder_others_may_write_is_refused(tmp_path):
    import os

    pki = Pki(tmp_path / "pki", "client")
    asyncio.run(pki.ensure())
    pki.check_server("opc.tcp://127.0.0.1:4840/cellsup", "ab" * 32)
    os.chmod(tmp_path / "pki" / "servers", 0o777)      # anyone could pin a server certificate of theirs
    with pytest.raises(OpcuaInputError) as info:
        pki.check_server("opc.tcp://127.0.0.1:4840/cellsup", "ab" * 32)
    assert info.value.code == "UA114" and str(info.value).startswith(f"{tmp_path / 'pki' / 'servers'}: [UA114]")


@pytest.mark.parametrize("name", ["server-key.pem", "server-cert.der"])
def test_a_damaged_key_or_certificate_is_refused_with_a_diagnostic(tmp_path, name, capsys):
    import os

    from engine.cli import main

    pki = tmp_path / "pki"
    asyncio.run(Pki(pki, "server").ensure())
    (pki / name).write_bytes(b"garbage\n")
    os.chmod(pki / name, 0o600)
    with pytest.raises(OpcuaInputError) as info:
        asyncio.run(Pki(pki, "server").ensure())
    assert info.value.code == "UA115" and str(info.value).startswith(f"{pki / name}: [UA115] not a ")
    assert main(["cell", "serve", "--pki", str(pki), "--endpoint", "opc.tcp://127.0.0.1:4/cellsup",
                 "--insecure"]) == 1
    err = capsys.readouterr().err
    assert "[UA115]" in err and "Traceback" not in err
    assert (pki / name).read_bytes() == b"garbage\n"   # left for the user to look at


def test_a_trusted_certificate_that_is_damaged_or_a_link_is_left_out(tmp_path):
    from cell.sim.opcua_server import _Users

    pki = tmp_path / "pki"
    asyncio.run(Pki(pki, "server").ensure())
    client = tmp_path / "client"
    asyncio.run(Pki(client, "client").ensure())
    (pki / "trusted" / "good.der").write_bytes((client / "client-cert.der").read_bytes())
    (pki / "trusted" / "bad.pem").write_bytes(b"garbage\n")
    (pki / "trusted" / "zero.der").symlink_to("/dev/zero")
    os_fifo = pki / "trusted" / "fifo.der"
    __import__("os").mkfifo(os_fifo)
    users = _Users({}, Pki(pki, "server"), anonymous=False)
    assert users.trusted == [(client / "client-cert.der").read_bytes()]
