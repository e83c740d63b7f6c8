"""The trial load: checked text loaded and reset in a confined, disposable child first.

A segfault or SIGFPE in CLIPS's C code cannot be caught inside the process
that runs it, a ``(while TRUE)`` in a defglobal value never gives control
back, and a deffacts of many facts against a rule of many patterns can fill
the memory without one function call. So before the engine loads checked
text into its own process it loads the same text, construct by construct,
and resets it (which asserts the deffacts) in a forked child under budgets:
a wall-clock time limit, a memory limit (``RLIMIT_AS``) and a CPU limit. The
child defines the engine's Python functions as stand-ins that answer nil
(the check lets them be called, at a reset, only in rule conditions), and
never touches the parent's state: what it does is lost when it exits.

The child is confined as well as the platform allows (see :func:`_confine`):
it cannot write a file or start a process, and run as root it sees an empty
folder as its whole file system and runs as nobody.

A child that dies by a signal, runs past its time or its memory, or stops
for any other reason is a knowledge-base fault (``KB310``) naming the file it
was loading (or, for the reset, the file of the function that was running,
else the last file), and the engine loads nothing.

Where the platform has no ``fork`` the probe is skipped (:data:`AVAILABLE`).

>>> probe_load([("ok.clp", ["(deffacts d (a))"])], seconds=10, memory_mib=256)
"""
from __future__ import annotations

import os
import re
import resource
import select
import shutil
import signal
import tempfile
import time
from dataclasses import dataclass

from kb.errors import Diagnostic

from ..errors import ClipsError
from .guards import install_guards
from .loading import defined_rule
from . import _capi
from .messages import capture_of, fresh_env

__all__ = ["AVAILABLE", "LoadBudget", "probe_load"]

AVAILABLE = hasattr(os, "fork")

#: a trial child's exit status when the engine's own facts could not be asserted there
_UNTRIED = 5
#: a trial child's exit status when it could not read the copy of a construct
_UNREAD = 6

_SIGNALS = {signal.SIGSEGV: "a segmentation fault", signal.SIGFPE: "an arithmetic fault (SIGFPE)",
            signal.SIGBUS: "a bus error", signal.SIGABRT: "an abort", signal.SIGILL: "an illegal instruction",
            signal.SIGXCPU: "its CPU time budget"}


@dataclass(frozen=True)
class LoadBudget:
    """What one load (and the reset after it) may take: wall-clock seconds and
    memory above what the process already uses, in MiB."""

    seconds: float = 20.0
    memory_mib: int = 1024


def _vm_bytes() -> int:
    try:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError):
        return 0


def _confine(jail: str) -> str:  # pragma: no cover - runs in the forked child
    """Take from the child what it could touch: no file may grow (``RLIMIT_FSIZE``
    0, SIGXFSZ ignored so a write fails), no process may start (``RLIMIT_NPROC``
    0); run as root, the child also moves into the folder holding the copies
    of the constructs (nothing else) as its root (``chroot``) and drops to
    user and group 65534 (nobody). Returns where the child sees that folder."""
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    resource.setrlimit(resource.RLIMIT_FSIZE, (0, 0))
    seen = jail
    if os.geteuid() == 0:
        os.chroot(jail)
        os.chdir("/")
        os.setgroups([])
        os.setgid(65534)
        os.setuid(65534)
        seen = "/"
    resource.setrlimit(resource.RLIMIT_NPROC, (0, 0))
    return seen


def _limit_memory(limit: int) -> None:
    """Cap this process's address space at ``limit`` bytes (never above a cap it
    already has: an unprivileged process cannot raise its hard limit)."""
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    if hard != resource.RLIM_INFINITY:
        limit = min(limit, hard)
    if soft != resource.RLIM_INFINITY:
        limit = min(limit, soft)
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))


def _child(pieces: list[tuple[str, list[str]]], functions: list[str], seconds: float, memory: int,
           report: int, jail: str, populate=None, per_file: bool = False,
           trace: bool = False) -> None:  # pragma: no cover - runs in the forked child
    code = 4
    try:
        import faulthandler

        faulthandler.disable()  # a crash here is the expected outcome, reported by the parent
        quiet = os.open(os.devnull, os.O_WRONLY)
        os.dup2(quiet, 1)  # CLIPS's own messages (out of memory...) are the engine load's to give
        os.dup2(quiet, 2)
        # Nothing to read: the terminal's input is the command's (a piped kb shell
        # session), and the engine's own load reads none either.
        os.dup2(os.open(os.devnull, os.O_RDONLY), 0)
        signal.signal(signal.SIGALRM, signal.SIG_DFL)
        signal.alarm(max(1, int(seconds) + 1))
        cpu = max(1, int(seconds) + 1)
        resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu))
        base = _vm_bytes()
        if base:
            _limit_memory(base + memory)
        import clips

        env = fresh_env([None])  # the engine's routers (what asserts its facts needs them) and format check
        install_guards(env)
        answered = _stand_ins(env, functions)   # the stand-ins that answered since the reset began
        if trace:
            _trace_calls(env, report)
        seen = _confine(jail)
        failed = False
        last = len(pieces) - 1
        copy = 0
        for number, (_, texts) in enumerate(pieces):
            os.write(report, f"{number}\n".encode())
            env.current_module = env.find_module("MAIN")  # as the engine's load: each file starts in MAIN
            for _text in texts:
                copy += 1
                where = os.path.join(seen, f"{copy}.clp")
                code = _UNREAD   # a copy the child cannot read is no refusal of the text by CLIPS:
                os.close(os.open(where, os.O_RDONLY))   # never pass (nor skip the reset of) what was not tried
                code = 4
                try:
                    # the copy _trial wrote, loaded as the engine loads its own (a build reads
                    # the text through every router's Python query, character by character)
                    env.load(where)
                except clips.CLIPSError:
                    failed = True  # the engine's own load reports it, after loading the rest as here
            if failed:  # the engine never resets rules whose load failed
                continue
            if (per_file and populate is not None) or number == last:
                # per_file: after each file, to name the file whose rules met the
                # facts the engine asserts after its reset (a second trial, made
                # only to blame a fault of the first, which resets as the engine does)
                os.write(report, f"reset {number}\n".encode())
                answered.clear()
                capture_of(env).errors.clear()
                env.reset()
                _tell_stand_in_error(env, answered, report)
                if populate is not None:
                    try:
                        populate(env)
                    except (MemoryError, RecursionError):
                        raise
                    except ClipsError:  # facts that do not fit: the engine's own load says which
                        pass
                    except Exception:  # noqa: BLE001
                        if number == last:
                            # the facts were not all tried: fail, never pass what was not tried
                            code = _UNTRIED
                            raise
                        # per file: templates not all loaded yet
                    _tell_stand_in_error(env, answered, report)
        os.write(report, b"done\n")
        code = 0
    except MemoryError:
        code = 3
    except BaseException:  # noqa: BLE001 - whatever it was, the child must exit here
        code = code if code in (_UNTRIED, _UNREAD) else 4
    finally:
        os._exit(code)


def _stand_ins(env, functions: list[str]) -> list[str]:  # pragma: no cover - in the child
    """Define the engine's ``functions`` in ``env`` as stand-ins answering nil;
    the list each one's name is added to when it answers."""
    import clips

    answered: list[str] = []
    for name in functions:
        def stand_in(*_args, _name=name):
            answered.append(_name)
            return clips.Symbol("nil")
        stand_in.__name__ = name
        env.define_function(stand_in, name)
    return answered


#: CLIPS's own heading of the rule whose conditions an error stopped ("Of pattern #1 in rule r")
_IN_RULE = re.compile(r"in rule (\S+)")


def _tell_stand_in_error(env, answered: list[str], report: int) -> None:  # pragma: no cover - in the child
    """After the reset (or the engine's facts asserted after it): when a CLIPS
    error stopped it (its halt flag is set) and a stand-in of the engine's
    functions had answered, say so on ``report`` (``standin RULE FUNCTION``).

    The stand-in's ``nil`` is no value the real function answers: an error it
    makes (``(> nil 0)``) stops CLIPS's assertions here, where the engine's own
    reset goes on and matches what this trial never saw. Without a stand-in's
    answer the trial is the engine's reset, error and all."""
    if not answered or not _capi.halt_execution(_capi.addr(env._env)):
        return
    said = "".join(capture_of(env).errors)
    rules = _IN_RULE.findall(said[-4096:])
    heading = next((ln.strip() for ln in said.splitlines() if ln.startswith("[")), "")
    rule = rules[-1] if rules else "?"
    os.write(report, f"standin {rule} {answered[-1]} {heading[:200]}\n".encode(errors="replace"))
    answered.clear()


def _trace_calls(env, report: int) -> None:  # pragma: no cover - runs in the forked child
    """Have CLIPS tell, on the ``report`` pipe, each call of a deffunction or
    generic function (its ``watch`` trace): the last one before a fault names
    the function that was running."""
    import clips

    class Trace(clips.Router):  # CLIPS writes "DFN ", ">> ", the name, ... one token a call
        want = 0

        def query(self, name):
            return name == "stdout"

        def write(self, name, message):
            if message in ("DFN ", "GNC ", "MTH "):
                self.want = 1
            elif message == ">> " and self.want == 1:
                self.want = 2
            else:
                if self.want == 2:
                    os.write(report, f"call {message.strip()}\n".encode(errors="replace"))
                self.want = 0

    env.add_router(Trace("cellsup-trace", 60))
    for item in ("deffunctions", "generic-functions"):
        env.eval(f"(watch {item})")


def _running_file(lines: list[str], pieces: list[tuple[str, list[str]]]) -> tuple[str, str] | None:
    """The file defining the function the trace of a trial child named last, and its name."""
    from kb.clp import ClpSyntaxError, scan_definitions

    calls = [ln[5:] for ln in lines if ln.startswith("call ") and ln[5:]]
    if not calls:
        return None
    name = calls[-1].split("::")[-1]
    for path, texts in pieces:
        try:
            if name in scan_definitions("\n".join(texts)).functions:
                return path, name
        except ClpSyntaxError:
            continue
    return None


def probe_load(pieces: list[tuple[str, list[str]]], *, functions: tuple[str, ...] = (),
               seconds: float = 20.0, memory_mib: int = 1024, populate=None) -> Diagnostic | None:
    """Load ``pieces`` (``(path, [construct text, ...])`` per file) and reset, in a
    child; None when that ended well, else the ``KB310`` diagnostic of the fault.

    The child does what the engine's load does, in the same order: each file
    from module MAIN, every file loaded even after one CLIPS refused, one reset
    after the last file (none after a refusal), then ``populate(env)``, when
    given, which asserts the facts the engine asserts after its reset (the KB's
    taxonomy and causal links, the carried world facts). When that one reset
    faults, a second child resets and populates after each file, only to name
    the file whose rules met those facts (loaded into a network that holds them
    already, a file can fault while it loads); if the second does not fault, the
    fault of the first stands, named on the last file."""
    if not AVAILABLE or not pieces:
        return None
    lines, status, timed_out = _trial(pieces, functions, seconds, memory_mib, populate, per_file=False)
    stood = next((ln for ln in lines if ln.startswith("standin ")), None)
    if stood is not None:
        return _stand_in_fault(stood, pieces)
    if lines and lines[-1] == "done" and os.WIFEXITED(status) and os.WEXITSTATUS(status) == 0:
        return None
    stage = lines[-1] if lines else "0"
    after_facts = False     # the stage is a file loaded into a network that holds the engine's facts
    if stage.startswith("reset ") and populate is not None and len(pieces) > 1:
        again, again_status, again_timed_out = _trial(pieces, functions, seconds, memory_mib, populate,
                                                      per_file=True)
        if again and not (again[-1] == "done" and os.WIFEXITED(again_status)
                          and os.WEXITSTATUS(again_status) == 0):
            lines, status, timed_out, stage = again, again_status, again_timed_out, again[-1]
            after_facts = True
    if stage.startswith("reset "):
        number = int(stage.split()[1])
        facts = " and the knowledge base's own facts" if populate is not None else ""
        path, doing = pieces[number][0], f"the reset after loading this file and those before it (their " \
                                         f"deffacts and definstances{facts}, and the rules they match)"
        # the file of the function that was running, told by a third child that traces the calls
        traced, _, _ = _trial(pieces, functions, seconds, memory_mib, populate, per_file=False, trace=True)
        running = _running_file(traced, pieces)
        if running is not None:
            path = running[0]
            doing = (f"the reset after loading the files (their deffacts and definstances{facts}, and the "
                     f"rules they match), in function '{running[1]}' of this file,")
    else:
        path = pieces[int(stage) if stage.isdigit() else 0][0]
        doing = "loading this file into CLIPS" + (
            ", its rules matched against the facts the engine asserts after its reset (the knowledge "
            "base's, the carried world facts)," if after_facts and stage.isdigit() and int(stage) > 0 else "")
    if timed_out or (os.WIFSIGNALED(status) and os.WTERMSIG(status) in (signal.SIGALRM, signal.SIGKILL)):
        why = f"did not end within its time budget of {seconds:g} s"
    elif os.WIFSIGNALED(status):
        sig = os.WTERMSIG(status)
        why = f"crashed CLIPS with {_SIGNALS.get(sig, signal.Signals(sig).name)}"
        if sig == signal.SIGXCPU:
            why = f"ran past its CPU time budget of {seconds:g} s"
    elif os.WEXITSTATUS(status) in (1, 3):
        why = f"ran out of its memory budget of {memory_mib} MiB"
    elif os.WEXITSTATUS(status) == _UNTRIED:
        why = "could not be tried: the facts the engine asserts after its reset failed to assert there"
    elif os.WEXITSTATUS(status) == _UNREAD:
        why = "could not be tried: the trial could not read its copy of the text"
    else:
        why = f"stopped CLIPS (exit status {os.WEXITSTATUS(status)})"
    return Diagnostic(str(path), None, "KB310",
                      f"{doing} {why} (tried in a separate process first); nothing was loaded")


def _stand_in_fault(line: str, pieces: list[tuple[str, list[str]]]) -> Diagnostic:
    """The refusal of a set whose reset a stand-in's ``nil`` stopped on a CLIPS
    error (``line``: the child's ``standin RULE FUNCTION HEADING``), on the file
    of the rule CLIPS named (the last file when none of them defines it)."""
    _, rule, function, *heading = line.split(" ", 3)
    path = pieces[-1][0]
    base = rule.split("::")[-1]
    for file, texts in pieces:
        if any((defined_rule(t) or "").rsplit("::", 1)[-1] == base for t in texts):
            path = file  # the last file defining it: CLIPS keeps the last definition
    said = f" ({heading[0]})" if heading and heading[0] else ""
    return Diagnostic(str(path), None, "KB310", (
        f"the reset after the load stopped on a CLIPS error in the conditions of rule '{rule}'{said} where "
        f"the engine's function '{function}' answered the trial's stand-in nil: the engine's own reset, with "
        f"the real value, would go on past it to match what was never tried, so the set is refused (tried in "
        f"a separate process first; call the engine's functions in rule actions, or test the value's type "
        f"before comparing it); nothing was loaded"))


def _trial(pieces, functions, seconds: float, memory_mib: int, populate,
           per_file: bool, trace: bool = False) -> tuple[list[str], int, bool]:
    """One trial child: the stages it reported, its wait status, whether it timed out."""
    jail = tempfile.mkdtemp(prefix="cellsup-probe-")
    copy = 0
    for _, texts in pieces:  # each construct in a file of its own, as the engine loads them
        for text in texts:
            copy += 1
            # readable by the child once it runs as nobody, whatever the umask (a new
            # file, never through a link)
            fd = os.open(os.path.join(jail, f"{copy}.clp"),
                         os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0), 0o644)
            with os.fdopen(fd, "w", encoding="utf-8") as f:
                os.fchmod(fd, 0o644)
                f.write(text)
    os.chmod(jail, 0o555)
    read, write = os.pipe()
    pid = os.fork()
    if pid == 0:  # pragma: no cover - the child
        os.close(read)
        _child(pieces, list(functions), seconds, memory_mib * 2**20, write, jail, populate, per_file, trace)
    os.close(write)
    said = b""
    deadline = time.monotonic() + seconds
    timed_out = False
    try:
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                timed_out = True
                break
            ready, _, _ = select.select([read], [], [], left)
            if not ready:
                continue
            chunk = os.read(read, 4096)
            if not chunk:
                break
            said += chunk
    finally:
        os.close(read)
        if timed_out:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        _, status = os.waitpid(pid, 0)
        os.chmod(jail, 0o700)
        shutil.rmtree(jail, ignore_errors=True)
    return said.decode(errors="replace").splitlines(), status, timed_out
