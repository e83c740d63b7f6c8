"""The cell boundary over OPC UA: the client link, the mapping, certificates and logins.

Only ``cell`` imports asyncua. The simulated cell's OPC UA server lives with
the simulation, in :mod:`cell.sim.opcua_server`.
"""
from .errors import OpcuaInputError
from .link import OpcuaLink
from .mapping import Mapping, builtin_mapping, generate_mapping, load_mappings
from .security import Credentials, Pki

__all__ = ["OpcuaLink", "Mapping", "builtin_mapping", "generate_mapping", "load_mappings", "Credentials", "Pki",
           "OpcuaInputError"]
