"""Loading ``.clp`` text into a CLIPS environment, checked and construct by construct.

Every file is read once (what is checked is what CLIPS gets), checked by the
knowledge base's static safety check unless trusted, and handed to CLIPS one
top-level construct at a time from a private copy, so that CLIPS's error
recovery after a refused construct (it scans on for the next construct
keyword, even inside the broken one, and runs load-time code) finds nothing
more to read. CLIPS's messages are turned back into diagnostics naming the
file and line of the original.
"""
from __future__ import annotations

import dataclasses
import re
import secrets
import tempfile
from importlib.resources import files as _resources
from pathlib import Path
from typing import Iterable

import clips

from kb.errors import Diagnostic, KBError
from kb.loader import kb_folder_of, read_clp_text

from ..errors import ClipsError
from . import _capi
from ._capi import ffi, lib
from .blame import qualified
from .budget import load_fault
from .guards import install_guards
from .joins import REFUSED
from .messages import clips_diagnostics

__all__ = ["builtin_rule_files", "read_texts", "safety_diagnostics", "check_typed", "construct_pieces", "load_texts",
           "rule_names", "defined_rule"]


def builtin_rule_files() -> list[Path]:
    """The built-in ``kb/rules/*.clp``, in load order."""
    return sorted(Path(str(_resources("kb"))).joinpath("rules").glob("*.clp"))


#: the most rule files one load reads (the built-in rules are 6 files)
MAX_SET_FILES = 1000
#: the most text, in characters, of all the rule files one load reads (each file may
#: hold 32 MiB): the static check of a set holds every file's tree at once
MAX_SET_CHARS = 64 << 20


def read_texts(files: Iterable[Path]) -> tuple[list[tuple[Path, str]], list[Diagnostic]]:
    """Each file's text (read once, refused unread when it is no regular file),
    and the diagnostics of those that could not be read. A set of more than
    :data:`MAX_SET_FILES` files, or of more than :data:`MAX_SET_CHARS`
    characters in all, is refused (``KB307``) on the file that goes past, and
    no file after it is read."""
    texts: list[tuple[Path, str]] = []
    diags: list[Diagnostic] = []
    total = 0
    for number, path in enumerate(files, 1):
        if number > MAX_SET_FILES:
            diags.append(Diagnostic(str(path), None, "KB307", (
                f"more than {MAX_SET_FILES} rule files in one load: refused unread, with the files after it")))
            break
        try:
            text = read_clp_text(path, kb_folder_of(path))
        except KBError as exc:
            diags.extend(exc.diagnostics)
            continue
        total += len(text)
        if total > MAX_SET_CHARS:
            diags.append(Diagnostic(str(path), None, "KB307", (
                f"the rule files of one load hold more than {MAX_SET_CHARS >> 20} Mi characters with this one "
                f"({number} files): refused, with the files after it")))
            break
        texts.append((path, text))
    return texts, diags


def safety_diagnostics(texts: list[tuple[Path, str]], functions: Iterable[str]) -> list[Diagnostic]:
    """The static safety check of a set of files loaded together (``functions``:
    the Python functions the engine registered, allowed as well)."""
    from kb.clp import check_set  # kb's static checker: each text read once, one budget for the set

    return check_set([(str(path), text) for path, text in texts], functions)


def check_typed(env: clips.Environment, text: str, path: str, allowed: frozenset[str]) -> list[Diagnostic]:
    """The safety check of ``text`` typed into ``env`` (at the shell, or built):
    its functions, generics and templates count as defined."""
    from kb.clp import check_clp

    own = {f.name for f in env.functions()} | _generic_names(env)
    templates = {t.name: {sl.name for sl in t.slots} for t in env.templates() if not t.implied}
    # the loaded templates exist before this text is read: their slots are slots
    return check_clp(text, path, allowed=allowed, deffunctions=frozenset(own), templates=templates,
                     present=frozenset(templates), every_handler_at_reset=True)


def _generic_names(env: clips.Environment) -> set[str]:
    """The generic functions of the current module (clipspy 1.0.6's
    ``generics()`` fails once there is one: it hands a name back to CLIPS where
    a pointer is due)."""
    names: set[str] = set()
    generic = lib.GetNextDefgeneric(env._env, ffi.NULL)
    while generic != ffi.NULL:
        names.add(ffi.string(lib.DefgenericName(generic)).decode())
        generic = lib.GetNextDefgeneric(env._env, generic)
    return names


def construct_pieces(text: str) -> list[tuple[int, str]]:
    """Checked ``text`` cut into its top-level constructs, each with the line it
    starts on (the text of each costs its own length, whatever its line)."""
    from kb.clp import top_level_forms

    return [(line, text[start:end]) for start, end, line, _ in top_level_forms(text)]


def load_texts(env: clips.Environment, capture, texts: list[tuple[Path, str]], *,
               trust: bool, watch=None) -> tuple[list[Diagnostic], dict[str, list[str]]]:
    """Load ``texts`` into ``env``; the diagnostics of what CLIPS refused, and
    the names of the rules each file defined (``capture``: the environment's
    :class:`~engine.clips.messages.Capture`, whose stderr text is read).
    ``watch``: the token of the load's budgets (:func:`engine.clips.budget.loading`);
    once the watchdog has halted it, the load stops with that error (a
    ClipsError, KB310, naming the file it was in).

    CLIPS loads the very text that was checked, from a private copy: the
    file itself may change between the check and the load. Its messages name
    the copy; they are given the file's own path back. Checked text goes in
    one construct at a time, each alone in its copy (CLIPS's line numbers in
    it are moved by the line it starts on in the file, back to the file's
    own); trusted text goes in whole.
    """
    diags: list[Diagnostic] = []
    by_file: dict[str, list[str]] = {}
    seen: dict[str, int] = {}
    install_guards(env)  # one call of them can make gigabytes
    with tempfile.TemporaryDirectory(prefix="cellsup-load-") as tmp:
        number = 0
        token = secrets.token_hex(16)  # unknown to the text: see _load_diagnostics
        for path, text in texts:
            # each file starts in MAIN, as the check reads it (CLIPS would carry
            # over the module the previous file ended in)
            env.current_module = env.find_module("MAIN")
            pieces = [(1, text)] if trust else construct_pieces(text)
            defined: list[str] = []   # the rules this file's checked constructs defined
            for first, piece in pieces:
                number += 1  # a new file each time: truncating one is slow on some file systems
                copy = Path(tmp) / f"{number}-{token}.clp"
                copy.write_text(piece, encoding="utf-8")
                capture.errors.clear()
                REFUSED.pop(_capi.addr(env._env), None)
                try:
                    env.load(str(copy))
                except clips.CLIPSError as exc:
                    diags.extend(_load_diagnostics(exc, "".join(capture.errors), copy, path, first))
                if watch is not None and watch.expired:
                    raise load_fault(watch, str(path))
                refused = REFUSED.pop(_capi.addr(env._env), None)
                if refused is not None:   # one call would have made too much: the load stops here
                    raise ClipsError(diagnostics=[Diagnostic(str(path), first, "KB310", (
                        f"the load of the rule files was stopped on a call CLIPS evaluated: {refused} (a "
                        "memory budget); nothing was loaded"))])
                if not trust:
                    defined += _found_rule(env, piece)
            # a rule is the last file's that defined it: CLIPS replaces a rule of the
            # same name without a word, and a fault of the new one is that file's
            if trust:
                # trusted text may make rules by itself (build, eval): a rule new or moved since
                # the last file is this one's, and so is one whose name its text defines (CLIPS may
                # put a redefined rule where the old one was)
                now = _rule_pointers(env)
                named = {(defined_rule(piece) or "").rsplit("::", 1)[-1] for _, piece in construct_pieces(text)}
                mine = [n for n in now if seen.get(n) != now[n] or n.rsplit("::", 1)[-1] in named]
                seen = now
            else:   # checked text defines rules only by its defrules, one construct at a time
                mine = _in_module_order(env, list(dict.fromkeys(defined)))
            if mine:
                taken = set(mine)
                for other in by_file.values():
                    if not taken.isdisjoint(other):
                        other[:] = [n for n in other if n not in taken]
            by_file[str(path)] = mine
    return diags, by_file


def _in_module_order(env: clips.Environment, names: list[str]) -> list[str]:
    """Engine rule names in CLIPS's order of their modules (MAIN first), each
    module's in the order given."""
    order: dict[str, int] = {}
    module = lib.GetNextDefmodule(env._env, ffi.NULL)
    while module != ffi.NULL:
        order[ffi.string(lib.DefmoduleName(module)).decode()] = len(order)
        module = lib.GetNextDefmodule(env._env, module)
    return sorted(names, key=lambda n: order.get(n.rsplit("::", 1)[0] if "::" in n else "MAIN", len(order)))


def _found_rule(env: clips.Environment, piece: str) -> list[str]:
    """The rule the construct ``piece``, just loaded, defined: its engine name
    (module-qualified outside MAIN), or nothing (no defrule, or CLIPS refused it)."""
    name = defined_rule(piece)
    if name is None:
        return []
    rule = lib.FindDefrule(env._env, name.encode())
    if rule == ffi.NULL:
        return []
    return [qualified(ffi.string(lib.DefruleModule(rule)).decode(), ffi.string(lib.DefruleName(rule)).decode())]


def _every_rule(env: clips.Environment):
    """Each rule of every module (clipspy's ``rules()`` lists the current module's
    only), in module order; the current module is left as it was."""
    current = env.current_module
    try:
        for module in env.modules():
            env.current_module = module
            yield from env.rules()
    finally:
        env.current_module = current


def _rule_pointers(env: clips.Environment) -> dict[str, int]:
    """Each rule's name, module-qualified outside MAIN -> where CLIPS keeps it, in
    every module, read through CLIPS's C API (no rule's text is printed: a load of
    many files asks this after each)."""
    e = env._env
    found: dict[str, int] = {}
    current = lib.GetCurrentModule(e)
    try:
        module = lib.GetNextDefmodule(e, ffi.NULL)
        while module != ffi.NULL:
            lib.SetCurrentModule(e, module)
            name = ffi.string(lib.DefmoduleName(module)).decode()
            rule = lib.GetNextDefrule(e, ffi.NULL)
            while rule != ffi.NULL:
                found.setdefault(qualified(name, ffi.string(lib.DefruleName(rule)).decode()),
                                 int(ffi.cast("uintptr_t", rule)))
                rule = lib.GetNextDefrule(e, rule)
            module = lib.GetNextDefmodule(e, module)
    finally:
        lib.SetCurrentModule(e, current)
    return found


def defined_rule(text: str) -> str | None:
    """The name of the rule a construct's text defines, as written (None: no defrule)."""
    from kb.clp import ClpSyntaxError, tokenize

    head: list[str] = []
    try:
        for _, value, _ in tokenize(text):
            head.append(value)
            if len(head) == 3:
                break
    except ClpSyntaxError:
        return None
    if len(head) == 3 and head[0] == "(" and head[1] == "defrule":
        return head[2]
    return None


def rule_names(env: clips.Environment) -> list[str]:
    """The names of the rules of every module, each once; the current module is left as it was."""
    return list(dict.fromkeys(r.name for r in _every_rule(env)))


#: how much text after the heading of one of CLIPS's load messages is read as that message
_MESSAGE_TAIL = 1 << 16


def _load_diagnostics(exc: Exception, said: str, copy: Path, path: Path, first: int) -> list[Diagnostic]:
    """CLIPS's refusal of the construct copied from line ``first`` of ``path``
    into ``copy``, as diagnostics on ``path``.

    Only messages whose heading is ``[ID] COPY, Line N:`` count (CLIPS names
    the file it loads in every message it gives while loading): the rest of
    ``said`` is what the construct printed, or strings CLIPS echoed, and is
    no diagnostic, however much it looks like one."""
    heading = re.compile(r"\[[A-Z]+\d+\] " + re.escape(str(copy)) + r", Line \d+: ")
    diags: list[Diagnostic] = []
    for m in heading.finditer(said):
        # the message runs from its heading to the next one (read no further
        # than a message of CLIPS's could be: what follows may be huge)
        nxt = heading.search(said, m.end(), m.end() + _MESSAGE_TAIL)
        chunk = said[m.start():nxt.start() if nxt else m.end() + _MESSAGE_TAIL]
        d = clips_diagnostics(chunk, str(copy))[0]  # the heading is the chunk's first line
        diags.append(dataclasses.replace(d, path=str(path), line=d.line + first - 1,
                                         message=d.message.replace(str(copy), str(path))))
    return diags or [Diagnostic(str(path), first, "KB300",
                                f"CLIPS refused the construct on this line ({type(exc).__name__}, no message "
                                "of its own)")]
