"""One YAML file of a KB folder, read as a checked node tree.

The readers of each file kind (:mod:`kb.readers.taxonomy`, ...) start from
:func:`load_node`, which refuses a link leading out of the KB folder.
"""
from __future__ import annotations

from pathlib import Path

from ..errors import KBError
from ..yamlio import Checker, Node, load_yaml

__all__ = ["load_node"]


def load_node(path: Path, chk: Checker) -> Node | None:
    """The YAML document of a KB file, or None with the problem recorded in ``chk``.

    A symbolic link leading out of the file's KB folder is refused unread (``KB100``).
    """
    home = path.parent.parent if path.parent.name in ("domains", "cell") else path.parent
    try:
        if path.is_symlink() and home.resolve() not in path.resolve().parents:
            chk.report(str(path), None, "KB100", f"leads outside its folder {home} (to {path.resolve()}): "
                                                 f"refused unread")
            return None
    except (OSError, RuntimeError) as exc:
        chk.report(str(path), None, "KB100", f"cannot resolve the path: {exc}")
        return None
    try:
        return load_yaml(path)
    except KBError as exc:
        chk.diagnostics.extend(exc.diagnostics)
        return None
