"""One YAML file of a KB folder, read as a checked node tree.

The readers of each file kind (:mod:`kb.readers.taxonomy`, ...) start from
:func:`load_node`, which refuses a link leading out of the KB folder.
"""
from __future__ import annotations

import stat
from pathlib import Path

from ..errors import KBError
from ..yamlio import Checker, Node, load_yaml

__all__ = ["load_node"]


def load_node(path: Path, chk: Checker) -> Node | None:
    """The YAML document of a KB file, or None with the problem recorded in ``chk``.

    A file leading out of its KB folder (a symbolic link, or a link of its
    ``domains/`` or ``cell/`` folder) or with more than one hard link is
    refused unread (``KB100``).
    """
    home = path.parent.parent if path.parent.name in ("domains", "cell") else path.parent
    try:
        real = path.resolve()
        # a link anywhere on the way (the file, or its domains/ or cell/ folder)
        if home.resolve() not in real.parents:
            chk.report(str(path), None, "KB100", f"leads outside its folder {home} (to {real}): "
                                                 f"refused unread")
            return None
        st = real.stat()
        if st.st_nlink > 1 and stat.S_ISREG(st.st_mode):
            # another name of the same file may lie outside the folder
            chk.report(str(path), None, "KB100", f"a file with {st.st_nlink} hard links (another name for "
                                                 f"it may lie outside the folder {home}): refused unread")
            return None
    except (OSError, RuntimeError) as exc:
        chk.report(str(path), None, "KB100", f"cannot resolve the path: {exc}")
        return None
    try:
        return load_yaml(path, inside=home)  # checked again on what is opened
    except KBError as exc:
        chk.diagnostics.extend(exc.diagnostics)
        return None
