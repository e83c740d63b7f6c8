"""Certificates, endpoints and logins of the OPC UA boundary.

Secure by default: the server offers only Basic256Sha256 with Sign&Encrypt
and refuses anonymous sessions; a client logs in with a user name and
password or with its certificate. Both sides create a self-signed
application certificate on first use, in a folder the user names (the
*PKI folder*), and keep it there. ``insecure=True`` (security mode None,
anonymous login) is allowed only on a loopback endpoint.

>>> parse_endpoint("opc.tcp://127.0.0.1:4840/cellsup")
('127.0.0.1', 4840, '/cellsup')
>>> is_loopback("localhost"), is_loopback("10.0.0.7")
(True, False)
"""
from __future__ import annotations

import hashlib
import ipaddress
import logging
import os
import socket
import stat
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import urlparse

from kb.fileio import folder_refusal, refusal, replace_file

from .errors import OpcuaInputError

__all__ = ["parse_endpoint", "is_loopback", "check_endpoint", "Pki", "Credentials", "fingerprint",
           "PASSWORD_ENV", "APP_URI_SERVER", "APP_URI_CLIENT"]

log = logging.getLogger(__name__)

PASSWORD_ENV = "CELLSUP_OPCUA_PASSWORD"
APP_URI_SERVER = "urn:cellsup:server"
APP_URI_CLIENT = "urn:cellsup:client"


def parse_endpoint(endpoint: str) -> tuple[str, int, str]:
    """``opc.tcp://HOST:PORT/PATH`` → ``(host, port, path)``; UA101 when it is not one."""
    u = urlparse(endpoint)
    try:
        port = u.port
    except ValueError:
        port = None
    if u.scheme != "opc.tcp" or not u.hostname or port is None:
        raise OpcuaInputError(f"endpoint {endpoint!r} is not opc.tcp://HOST:PORT[/PATH]", path="--cell",
                              code="UA101")
    return u.hostname, port, u.path or "/"


def is_loopback(host: str) -> bool:
    """Whether ``host`` names this machine's loopback interface (127.0.0.0/8, ::1, localhost)."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def check_endpoint(endpoint: str, *, insecure: bool, option: str = "--cell") -> tuple[str, int, str]:
    """Parse ``endpoint``; refuse ``insecure`` unless it is a loopback endpoint (UA102)."""
    host, port, path = parse_endpoint(endpoint)
    if insecure and not is_loopback(host):
        raise OpcuaInputError(f"--insecure (no encryption, anonymous login) is allowed only on a loopback "
                              f"endpoint, not {host}", path=option, code="UA102")
    return host, port, path


def fingerprint(der: bytes) -> str:
    """SHA-256 fingerprint of a DER certificate, as colon-separated hex pairs."""
    digest = hashlib.sha256(der).hexdigest().upper()
    return ":".join(digest[i:i + 2] for i in range(0, len(digest), 2))


@dataclass(frozen=True)
class Credentials:
    """How a client logs in: ``user`` with ``password``, or its certificate (``certificate=True``),
    or anonymously (only with ``insecure``)."""

    user: str | None = None
    password: str | None = None
    certificate: bool = False
    insecure: bool = False

    @classmethod
    def from_options(cls, user: str | None, login: str | None, insecure: bool) -> "Credentials":
        """From command-line options; the password is read from ``CELLSUP_OPCUA_PASSWORD``."""
        if login == "certificate":
            return cls(certificate=True, insecure=insecure)
        if user:
            password = os.environ.get(PASSWORD_ENV)
            if password is None:
                raise OpcuaInputError(f"--user {user}: set the password in the environment variable {PASSWORD_ENV}",
                                      path="--user", code="UA103")
            return cls(user=user, password=password, insecure=insecure)
        if insecure:
            return cls(insecure=True)
        raise OpcuaInputError(f"no credentials: give --user NAME (password in {PASSWORD_ENV}) or --login "
                              f"certificate (or --insecure on a loopback endpoint)", path="--user", code="UA103")


def _refuse(path: Path, why: str | None) -> None:
    """A PKI file or folder that is a link (or not what it should be) is refused (UA113):
    a folder from elsewhere must not have cellsup write a key or a trust through it."""
    if why is not None:
        raise OpcuaInputError(f"{why}: refused, nothing written (remove it, or give another --pki folder)",
                              path=str(path), code="UA113")


def _refuse_shared(path: Path, *, folder: bool) -> None:
    """UA114 when ``path`` belongs to another user, or others may write it (a folder)
    or read it (the private key)."""
    st = os.stat(path)
    loose = st.st_mode & (0o022 if folder else 0o077)
    if hasattr(os, "geteuid") and st.st_uid != os.geteuid():
        why = f"owned by user {st.st_uid}, not by you"
    elif loose:
        why = (f"mode {stat.S_IMODE(st.st_mode):04o}: " +
               ("others may write in it" if folder else "others may read the private key"))
    else:
        return
    fix = f"chmod {'700' if folder else '600'} it" if not why.startswith("owned") else "use a folder of your own"
    raise OpcuaInputError(f"{why}: refused ({fix}, or give another --pki folder)", path=str(path), code="UA114")


def _write_private(path: Path, data: bytes) -> None:
    """Create ``path`` with mode 0600 from the start (never through a link, never over a file)."""
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0), 0o600)
    with os.fdopen(fd, "wb") as out:
        out.write(data)


async def _unreadable_is_refused(path: Path, what: str, load):
    """``load(path)``, or UA115 when the file does not hold ``what`` (a damaged or
    foreign file in the PKI folder ended the command in a traceback)."""
    try:
        return await load(path)
    except (ValueError, TypeError, OSError) as exc:
        raise OpcuaInputError(f"not {what} ({type(exc).__name__}): remove it to have a new one made",
                              path=str(path), code="UA115") from None


class Pki:
    """A PKI folder: this side's key and self-signed certificate (made on first use) and
    ``trusted/``, the client certificates a server accepts for certificate login.

    >>> import tempfile
    >>> pki = Pki(tempfile.mkdtemp(), "client")
    >>> pki.cert_path.name, pki.trusted_dir.name
    ('client-cert.der', 'trusted')
    """

    def __init__(self, folder: str | os.PathLike, role: str) -> None:
        self.folder = Path(folder)
        self.role = role
        self.cert_path = self.folder / f"{role}-cert.der"
        self.key_path = self.folder / f"{role}-key.pem"
        self.trusted_dir = self.folder / "trusted"

    @property
    def app_uri(self) -> str:
        return APP_URI_SERVER if self.role == "server" else APP_URI_CLIENT

    async def ensure(self) -> None:
        """Create the folder, the key and the certificate when missing (or no longer valid).

        The folder is made readable by its owner only, and the key is created with mode
        0600 in the same call that creates it, so there is no moment when another user
        could open it. A folder or key that someone else owns or can write, or a key
        others can read, is refused (UA114): its key may be known, its trust planted.
        """
        from asyncua.crypto import cert_gen
        from cryptography import x509
        from cryptography.hazmat.primitives.serialization import Encoding
        from cryptography.x509.oid import ExtendedKeyUsageOID

        for p in (self.folder, self.trusted_dir):
            _refuse(p, folder_refusal(p))
        for p in (self.key_path, self.cert_path):
            _refuse(p, refusal(p))  # the key would be written wherever a link leads
        for p in (self.folder, self.trusted_dir):
            if not p.exists():
                p.mkdir(mode=0o700, parents=p is self.folder)
            _refuse_shared(p, folder=True)
        if self.key_path.exists():
            _refuse_shared(self.key_path, folder=False)
            key = await _unreadable_is_refused(self.key_path, "a PEM private key", cert_gen.load_private_key)
            fresh = not self.cert_path.exists()
        else:
            key = cert_gen.generate_private_key()
            _write_private(self.key_path, cert_gen.dump_private_key_as_pem(key))
            fresh = True
        if not fresh:
            cert = await _unreadable_is_refused(self.cert_path, "a DER or PEM certificate", cert_gen.load_certificate)
            fresh = cert_gen.check_certificate(cert, self.app_uri, socket.gethostname())
        if fresh:
            use = [ExtendedKeyUsageOID.SERVER_AUTH if self.role == "server" else ExtendedKeyUsageOID.CLIENT_AUTH]
            cert = cert_gen.generate_self_signed_app_certificate(
                key, self.app_uri, {"commonName": f"cellsup {self.role}"},
                [x509.UniformResourceIdentifier(self.app_uri), x509.DNSName(socket.gethostname())],
                extended=use, days=365)
            replace_file(self.cert_path, cert.public_bytes(encoding=Encoding.DER))
            log.info("created %s certificate %s (%s)", self.role, self.cert_path, self.fingerprint())

    def fingerprint(self) -> str:
        return fingerprint(self.cert_path.read_bytes())

    def check_server(self, endpoint: str, seen: str) -> None:
        """Trust on first use: the first certificate a server shows at ``endpoint`` is kept
        (``servers/HOST_PORT.sha256``); a different one later is refused (UA107)."""
        host, port, _path = parse_endpoint(endpoint)
        known = self.folder / "servers" / f"{host}_{port}.sha256"
        _refuse(known.parent, folder_refusal(known.parent))
        _refuse(known, refusal(known))
        if not known.parent.exists():
            known.parent.mkdir(mode=0o700, parents=True)
        _refuse_shared(known.parent, folder=True)   # whoever can write it can pin a server of theirs
        if not known.exists():
            replace_file(known, seen + "\n")
            log.info("trusting the server certificate of %s on first use: %s", endpoint, seen)
            return
        expected = known.read_text().strip()
        if expected != seen:
            raise OpcuaInputError(f"the server at {endpoint} shows another certificate than the first time "
                                  f"(SHA-256 {seen}, expected {expected}); if the server's certificate was "
                                  f"renewed on purpose, delete {known}", path=str(known), code="UA107")

    def trusted_certificates(self) -> list[Path]:
        """Client certificates accepted for certificate login: ``trusted/*.der|*.pem``, and this
        folder's own client certificate (a server and a client sharing one folder trust each other)."""
        out = sorted(p for p in self.trusted_dir.glob("*") if p.suffix in (".der", ".pem"))
        own = self.folder / "client-cert.der"
        if own.exists():
            out.append(own)
        return out
