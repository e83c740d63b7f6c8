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
