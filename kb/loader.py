"""Read a knowledge-base folder into a :class:`~kb.model.KnowledgeBase`.

The readers of each YAML file kind are in :mod:`kb.readers`; this module puts
them together, finds KB folders and reads ``.clp`` files safely.

A KB folder holds ``taxonomy.yaml``, ``causal.yaml``, ``operators.yaml``, an
optional ``sensors.yaml`` (the built-in one is used when it is absent),
``domains/*.yaml``, ``rules/*.clp``, ``learned/*.clp`` and ``cell/*.yaml``.
:func:`load_kb` reads and checks the YAML files and lists the others; the
``.clp`` files are checked by :func:`kb.check.check_paths` and loaded into
CLIPS by the engine.

Every problem found is collected and raised at once in one :class:`KBError`,
so a user fixes a file in one go. Codes:

- ``KB100``-``KB105``: YAML syntax and schema (see :mod:`kb.yamlio`).
- ``KB201`` unknown parent, ``KB202`` taxonomy cycle, ``KB203`` family roots
  (a root that is not a family, a family with no root or two roots),
  ``KB204`` level not parent's level + 1, ``KB205`` taxonomy attribute or
  value that no domain specification knows.
- ``KB210``-``KB212``: domain specifications (see :mod:`kb.domains`).
- ``KB220`` causal link endpoint not in the taxonomy, ``KB221`` unknown sensor,
  ``KB222`` value not a value of that sensor, ``KB223`` duplicate link,
  ``KB224`` a link from a node to itself, ``KB225`` a reading that both
  supports and excludes the same link, ``KB226`` more chains of at most four
  links could explain one node than an explanation may walk.
- ``KB230`` unknown child operator, ``KB231`` unknown recovery strategy,
  ``KB232`` a strategy handles an unknown taxonomy node, ``KB233`` a strategy
  step that is not an operator, ``KB234`` a literal uses a variable that is not
  a parameter, ``KB235`` an intended effect that is neither added nor deleted,
  ``KB236`` a child whose plan level is not below its parent's, ``KB237`` a
  primitive with children or a higher-level operator without, ``KB238`` a
  malformed literal.
- ``KB240`` a required KB file is missing, ``KB241`` two domain files with
  the same name.

>>> kb = load_kb()
>>> kb.taxonomy.path("front-collision")
['execution-failure', 'deviation-detected', 'collision', 'front-collision']
>>> kb.operators["pick"].children
['move', 'approach-grasp', 'grasp', 'depart']
"""
from __future__ import annotations

import logging
import os
import stat
from importlib.resources import files
from pathlib import Path

from .domains import read_domains
from .errors import KBError
from .model import KnowledgeBase, Taxonomy
from .readers import read_causal, read_operators, read_sensors, read_taxonomy
from .yamlio import Checker

__all__ = ["builtin_root", "load_kb", "read_kb_parts", "read_clp_text", "kb_folder_of", "is_kb_root",
           "walk_files", "MAX_WALK_DEPTH", "MAX_WALK_ENTRIES",
           "KB_FILES", "REQUIRED_FILES", "MAX_CLP_BYTES"]

log = logging.getLogger(__name__)

KB_FILES = ("sensors.yaml", "taxonomy.yaml", "causal.yaml", "operators.yaml")
REQUIRED_FILES = ("taxonomy.yaml", "causal.yaml", "operators.yaml")


def builtin_root() -> Path:
    """The folder of the built-in KB (the installed ``kb`` package)."""
    return Path(str(files("kb")))


def is_kb_root(path: str | os.PathLike) -> bool:
    """Whether ``path`` is a KB folder: a folder holding one of the KB's YAML files
    (``taxonomy.yaml``, ``causal.yaml``, ``operators.yaml``).

    >>> is_kb_root(builtin_root()), is_kb_root(builtin_root() / "rules")
    (True, False)
    """
    p = Path(path)
    return p.is_dir() and any((p / name).is_file() for name in REQUIRED_FILES)


def load_kb(root: str | os.PathLike | None = None) -> KnowledgeBase:
    """Read and check the KB in ``root`` (the built-in KB when ``None``).

    Raises :class:`KBError` holding every diagnostic found in the YAML files.
    """
    base = builtin_root() if root is None else Path(root)
    chk = Checker()
    if not base.is_dir():
        raise KBError("not a KB folder", path=str(base), code="KB240")
    for name in REQUIRED_FILES:
        if not (base / name).is_file():
            chk.report(str(base / name), None, "KB240", f"KB file '{name}' is missing from {base}")
    kb = read_kb_parts(base, chk)
    chk.raise_if_any()
    log.debug("loaded KB %s: %d taxonomy nodes, %d causal links, %d operators, %d domains",
              base, len(kb.taxonomy), len(kb.causal), len(kb.operators), len(kb.domains))
    return kb


def read_kb_parts(base: Path, chk: Checker, *, fallback: bool = True) -> KnowledgeBase:
    """Read whatever KB files ``base`` has, recording problems in ``chk``.

    With ``fallback``, a missing sensors, taxonomy or domain set is taken from
    the built-in KB so that references in the files present can be checked.
    """
    builtin = builtin_root()

    def pick(name: str) -> Path | None:
        p = base / name
        if p.is_file():
            return p
        if fallback and base.resolve() != builtin.resolve() and (builtin / name).is_file():
            return builtin / name
        return None

    sensors = read_sensors(pick("sensors.yaml"), chk)
    domain_dir = base / "domains"
    if not domain_dir.is_dir() and fallback:
        domain_dir = builtin / "domains"
    domains = read_domains(sorted(domain_dir.glob("*.yaml")) if domain_dir.is_dir() else [], chk)
    tax_path = pick("taxonomy.yaml")
    taxonomy = read_taxonomy(tax_path, chk, domains=domains) if tax_path else Taxonomy([])
    causal = read_causal(base / "causal.yaml", chk, taxonomy, sensors) if (base / "causal.yaml").is_file() else []
    operators, strategies = ({}, {})
    if (base / "operators.yaml").is_file():
        operators, strategies = read_operators(base / "operators.yaml", chk, taxonomy, sensors)
    return KnowledgeBase(
        root=base,
        taxonomy=taxonomy,
        causal=causal,
        operators=operators,
        domains=domains,
        rule_files=sorted((base / "rules").glob("*.clp")),
        learned_files=sorted((base / "learned").glob("*.clp")),
        cell_files=sorted((base / "cell").glob("*.yaml")),
        strategies=strategies,
        sensors=sensors,
    )


# ------------------------------------------------------------------ .clp files
#: A .clp file larger than this is refused unread (checking runs at ~1 MB/s).
MAX_CLP_BYTES = 32 * 2**20


def read_clp_text(path: str | os.PathLike, folder: str | os.PathLike | None = None) -> str:
    """The text of the ``.clp`` file ``path``, read once, refused unread unless it is
    a regular file inside ``folder`` (the KB folder; by default the file's own).

    A FIFO or device would block or never end, and a symbolic link leading out
    of the folder would show another file's text in the diagnostics: both are
    refused before a byte is read (``KB307``). The file is opened without
    blocking and checked again on the open descriptor, so a file swapped
    between the check and the read is caught too.

    >>> read_clp_text("/dev/null")
    Traceback (most recent call last):
    ...
    kb.errors.KBError: /dev/null: [KB307] not a regular file (a character device): refused unread
    """
    p = Path(path)
    home = Path(folder) if folder is not None else p.parent
    try:
        home_real = home.resolve()
        real = p.resolve()
    except (OSError, RuntimeError) as exc:  # a loop of links
        raise KBError(f"cannot resolve the path: {exc}", path=str(p), code="KB307") from None
    if home_real not in real.parents:
        raise KBError(f"leads outside its folder {home} (to {real}): refused unread", path=str(p), code="KB307")
    try:
        fd = os.open(p, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_NOCTTY", 0))
    except OSError as exc:
        raise KBError(f"cannot read file: {exc.strerror or exc}", path=str(p), code="KB307") from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise KBError(f"not a regular file ({_file_kind(st.st_mode)}): refused unread", path=str(p),
                          code="KB307")
        if st.st_nlink > 1:
            # a hard link is the same file as another name, perhaps outside the folder:
            # where it leads cannot be told, so it is refused unread
            raise KBError(f"a file with {st.st_nlink} hard links (another name for it may lie outside "
                          f"the folder {home}): refused unread", path=str(p), code="KB307")
        opened = Path(f"/proc/self/fd/{fd}")
        if opened.exists():  # what was opened, whatever happened to the path meanwhile
            where = Path(os.path.realpath(opened))
            if home_real not in where.parents:
                raise KBError(f"leads outside its folder {home} (to {where}): refused unread",
                              path=str(p), code="KB307")
        if st.st_size > MAX_CLP_BYTES:
            raise KBError(f"file too large ({st.st_size / 2**20:.0f} MiB; the limit is "
                          f"{MAX_CLP_BYTES // 2**20} MiB)", path=str(p), code="KB307")
        chunks, total = [], 0
        while True:
            chunk = os.read(fd, 1 << 20)
            if not chunk:
                break
            total += len(chunk)
            if total > MAX_CLP_BYTES:  # grew while being read
                raise KBError(f"file too large (over {MAX_CLP_BYTES // 2**20} MiB)", path=str(p), code="KB307")
            chunks.append(chunk)
    except OSError as exc:
        raise KBError(f"cannot read file: {exc.strerror or exc}", path=str(p), code="KB307") from None
    finally:
        os.close(fd)
    try:
        return b"".join(chunks).decode("utf-8")
    except UnicodeDecodeError as exc:
        raise KBError(f"not UTF-8 text: {exc.reason}", path=str(p), code="KB307") from None


#: how deep below a folder given to ``kb check`` its files are looked for
MAX_WALK_DEPTH = 32
#: how many entries of such a folder (files and folders, at any depth) are looked at
MAX_WALK_ENTRIES = 100_000


def walk_files(folder: str | os.PathLike, suffixes: tuple[str, ...]) -> tuple[list[Path], list[str]]:
    """The files (links to files too, which the readers then judge) below
    ``folder`` whose suffix is one of ``suffixes``, sorted, and what kept
    the walk from seeing all of it.

    One explicit stack, never into a link to a folder, at most
    :data:`MAX_WALK_DEPTH` levels and :data:`MAX_WALK_ENTRIES` entries: a
    checkout can hold a tree deeper than Python's recursion (``Path.rglob``
    died of it) or millions of empty folders."""
    found: list[Path] = []
    problems: list[str] = []
    stack = [(Path(folder), 0)]
    seen = 0
    while stack:
        here, depth = stack.pop()
        try:
            with os.scandir(here) as it:
                entries = sorted(it, key=lambda e: e.name)
        except OSError as exc:
            problems.append(f"folder {here} could not be read ({exc.strerror or exc})")
            continue
        for entry in entries:
            seen += 1
            if seen > MAX_WALK_ENTRIES:
                problems.append(f"more than {MAX_WALK_ENTRIES:,} files and folders below {folder}: the rest "
                                f"is not checked")
                return sorted(found), problems
            try:
                is_dir = entry.is_dir(follow_symlinks=False)
                is_file = not is_dir and entry.is_file()
            except OSError:
                continue
            if is_dir:
                if depth + 1 >= MAX_WALK_DEPTH:
                    problems.append(f"folder {entry.path} is nested more than {MAX_WALK_DEPTH} levels below "
                                    f"{folder}: what is in it is not checked")
                else:
                    stack.append((Path(entry.path), depth + 1))
            elif is_file and Path(entry.name).suffix in suffixes:
                found.append(Path(entry.path))
    return sorted(found), problems


def kb_folder_of(path: str | os.PathLike) -> Path:
    """The KB folder a ``.clp`` file belongs to: above ``rules/`` or ``learned/``, else its own.

    >>> kb_folder_of("kb/rules/10-diagnosis.clp"), kb_folder_of("lone.clp")
    (PosixPath('kb'), PosixPath('.'))
    """
    parent = Path(path).parent
    return parent.parent if parent.name in ("rules", "learned") else parent


def _file_kind(mode: int) -> str:
    for test, name in ((stat.S_ISFIFO, "a FIFO"), (stat.S_ISCHR, "a character device"),
                       (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket"),
                       (stat.S_ISDIR, "a folder")):
        if test(mode):
            return name
    return "not a plain file"
