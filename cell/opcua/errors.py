"""Errors of the OPC UA boundary.

:class:`OpcuaInputError` is something the user gave that cannot work: a
malformed endpoint, ``--insecure`` on an endpoint that is not loopback,
missing credentials, a mapping file that is wrong. It prints as
``path:line: [UA1xx] message``. Run-time problems of the link itself are the
cell's :class:`~cell.errors.ControllerFault` subclasses (a controller that
does not answer, a lost connection), so the supervisor diagnoses them as
system faults.

====== ==================================================================
UA101  the endpoint is not ``opc.tcp://HOST:PORT[/PATH]``
UA102  ``--insecure`` on an endpoint that is not a loopback address
UA103  no credentials: give ``--user`` (password in ``CELLSUP_OPCUA_PASSWORD``) or ``--login certificate``
UA104  the server refused the connection (security mode, identity, password, certificate)
UA105  no OPC UA server answers at the endpoint
UA106  ``--provoke``/``--fault`` on a cell that is not a served simulation
UA107  the server shows another certificate than the one trusted on first use
UA110  a mapping file or section is malformed (keys, node ids)
UA111  a mapping names a frame or slot the cell model does not have
UA112  no mapping of that name
UA113  a file of the PKI folder is a symbolic link or not a regular file (refused, nothing written)
UA114  the PKI folder or its key belongs to another user, or others may write the folder or read the key
UA115  the PKI folder's key or certificate is not one (damaged, or another kind of file)
====== ==================================================================

>>> str(OpcuaInputError("--insecure needs a loopback endpoint", path="--insecure", code="UA102"))
'--insecure: [UA102] --insecure needs a loopback endpoint'
"""
from __future__ import annotations

from kb.errors import InputError

__all__ = ["OpcuaInputError"]


class OpcuaInputError(InputError):
    """An OPC UA endpoint, security option or mapping the user gave cannot work (UA1xx)."""
