"""The facts of one CLIPS environment, read and written through C pointers.

:class:`FactList` is the engine's part that asserts, modifies, retracts and
reads facts: it walks CLIPS's fact list directly and writes slots with fact
builders and modifiers (clipspy's ``Fact`` objects cost more than the dicts
the engine hands out). Facts come out as plain dicts
``{"__template", "__index", **slots}``; an ordered fact has its values under
``"implied"``. Also here: asserting a knowledge base's own facts (taxonomy
nodes, attributes, causal links) and carrying world-model facts into a
reloaded environment.
"""
from __future__ import annotations

import weakref
from typing import Iterable, Sequence

import clips
from clips.common import environment_builder

from kb.errors import Diagnostic

from ..errors import ClipsError, EngineError
from . import _capi
from ._capi import call_function, ffi, lib
from .values import Writer, format_value, plain, slot_mode, unpin

__all__ = ["FactList", "find_fact", "fact_dict", "assert_kb_facts", "assert_carried"]


def find_fact(env_ptr, index: int):
    """The C fact of index ``index`` in the environment's fact list, or None."""
    ptr = lib.GetNextFact(env_ptr, ffi.NULL)
    while ptr != ffi.NULL:
        if lib.FactIndex(ptr) == index:
            return ptr
        ptr = lib.GetNextFact(env_ptr, ptr)
    return None


def fact_ptrs(env_ptr):
    """C pointers of the environment's facts, in fact-list order."""
    ptr = lib.GetNextFact(env_ptr, ffi.NULL)
    while ptr != ffi.NULL:
        yield ptr
        ptr = lib.GetNextFact(env_ptr, ptr)


def template_slots(cache: dict, tpl_ptr) -> tuple[str, list[tuple[str, bytes]] | None]:
    """Name and slot names of a deftemplate, from ``cache`` (keyed by its C
    pointer; the engine empties it whenever constructs may have changed, since
    a freed template's address may be reused)."""
    key = int(ffi.cast("uintptr_t", tpl_ptr))
    got = cache.get(key)
    if got is None:
        name = ffi.string(lib.DeftemplateName(tpl_ptr)).decode()
        if lib.ImpliedDeftemplate(tpl_ptr):
            slots = None
        else:
            v = ffi.new("CLIPSValue *")
            lib.DeftemplateSlotNames(tpl_ptr, v)
            mf = v.multifieldValue
            names = [ffi.string((mf.contents + i).lexemeValue.contents).decode() for i in range(mf.length)]
            slots = [(n, n.encode()) for n in names]
        got = cache[key] = (name, slots)
    return got


def fact_dict(env_ptr, ptr, cache: dict, value=None) -> dict:
    """The fact at C pointer ``ptr`` as ``{"__template", "__index", **slots}``."""
    name, slots = template_slots(cache, lib.FactDeftemplate(ptr))
    d = {"__template": name, "__index": lib.FactIndex(ptr)}
    v = value if value is not None else ffi.new("CLIPSValue *")
    seen: dict = {}   # each distinct string of the fact decoded once, whatever its slots
    if slots is None:
        lib.GetFactSlot(ptr, ffi.NULL, v)
        d["implied"] = plain(env_ptr, v, seen)
    else:
        for slot, key in slots:
            lib.GetFactSlot(ptr, key, v)
            d[slot] = plain(env_ptr, v, seen)
    return d


def template_name(ptr) -> str:
    """The name of the template of the C fact ``ptr``."""
    return ffi.string(lib.DeftemplateName(lib.FactDeftemplate(ptr))).decode()


# The fact lists that keep an index (FactList.track), by their environment's
# address: one pair of callbacks serves them all, and holds no fact list alive.
_TRACKED: dict[int, "weakref.ref[FactList]"] = {}


def _tracked(env):
    ref = _TRACKED.get(int(ffi.cast("uintptr_t", env)))
    return ref() if ref is not None else None


def _changed(env, fact, asserted: bool) -> None:
    """A fact CLIPS asserted (or is about to retract) in a tracked environment."""
    table = _tracked(env)
    if table is None:
        return
    ptr = ffi.cast("Fact *", fact)
    index = lib.FactIndex(ptr)
    rec = table.recorder
    if asserted:
        table.live[index] = ptr
        table.dicts.pop(index, None)      # a new fact at this index
        if rec is not None:
            rec.asserted(index, ptr)
    else:
        table.live.pop(index, None)
        if rec is not None:
            rec.retracted(index, ptr)     # read (or taken from dicts) before it goes
        table.dicts.pop(index, None)


_on_assert = ffi.callback(_capi.FACT_CHANGES, lambda env, fact, _context: _changed(env, fact, True))
_on_retract = ffi.callback(_capi.FACT_CHANGES, lambda env, fact, _context: _changed(env, fact, False))


class FactList:
    """The facts of environment ``env``: assert, modify, retract and read them.

    ``capture`` is the environment's :class:`~engine.clips.messages.Capture`
    (its stderr text explains a refusal). Once :meth:`track` is called,
    :attr:`live` maps the index of every fact in the fact list to its C fact,
    kept by CLIPS's assert and retract callbacks (whoever asserts or retracts:
    Python, a rule, a reset), and ``recorder``, when set, hears of each change.
    """

    def __init__(self, env: clips.Environment, capture, recorder=None):
        self.env = env
        self.capture = capture
        self.recorder = recorder
        self.writer = Writer(env)
        self.slot_modes: dict[str, dict[str, int]] = {}
        self.slot_keys: dict[str, dict[str, tuple[bytes, int]]] = {}
        self._builder = None    # the environment's fact builder (clipspy's, made with it)
        self.tpl_slots: dict = {}
        self.multi_cache: dict[str, frozenset[str]] = {}
        #: index -> C fact of the facts in the fact list, in its order (with :meth:`track`)
        self.live: dict[int, object] = {}
        #: index -> the dict of a fact in the list, once read (with :meth:`track`)
        self.dicts: dict[int, dict] = {}
        self._hooks: tuple = ()

    # -- the index of the fact list ------------------------------------------------------

    def track(self) -> None:
        """Keep :attr:`live` from now on (CLIPS's callbacks, named ``cellsup-facts``)."""
        e = self.env._env
        self.live.clear()
        self.dicts.clear()
        for ptr in fact_ptrs(e):
            self.live[lib.FactIndex(ptr)] = ptr
        key = _capi.addr(e)
        _TRACKED[key] = weakref.ref(self, lambda _ref, key=key: _TRACKED.pop(key, None))
        for kind, hook in (("Assert", _on_assert), ("Retract", _on_retract)):
            if not _capi.add_hook(e, kind, b"cellsup-facts", hook):
                raise EngineError("CLIPS refused the fact list's callbacks")
        self._hooks = ("Assert", "Retract")

    def untrack(self) -> None:
        """Take the callbacks of :meth:`track` away; :attr:`live` is emptied."""
        for kind in self._hooks:
            _capi.remove_hook(self.env._env, kind, b"cellsup-facts")
        if self._hooks:
            _TRACKED.pop(_capi.addr(self.env._env), None)
        self._hooks = ()
        self.live.clear()
        self.dicts.clear()

    # -- templates -------------------------------------------------------------------

    def forget_templates(self) -> None:
        """Drop what is cached about templates: they may have been redefined."""
        self.tpl_slots.clear()
        # (the facts read are those of live facts, whose templates are still there)
        self.multi_cache.clear()
        self.slot_keys.clear()

    def modes(self, template: str) -> dict[str, int]:
        modes = self.slot_modes.get(template)
        if modes is None:
            tpl = self.env.find_template(template)  # LookupError if unknown
            modes = {s.name: slot_mode(s.types) for s in tpl.slots}
            self.slot_modes[template] = modes
        return modes

    def multislots(self, template: str) -> frozenset[str]:
        multi = self.multi_cache.get(template)
        if multi is None:
            tpl = self.env.find_template(template)
            multi = self.multi_cache[template] = frozenset(s.name for s in tpl.slots if s.multifield)
        return multi

    # -- writing ---------------------------------------------------------------------

    def _slot_keys(self, template: str) -> dict[str, tuple[bytes, int]]:
        """Slot name -> (its name in C, its mode), per template (as :meth:`modes`)."""
        keys = self.slot_keys.get(template)
        if keys is None:
            keys = self.slot_keys[template] = {s: (s.encode(), m) for s, m in self.modes(template).items()}
        return keys

    def assert_fact(self, template: str, slots: dict, set_template: bool = True) -> int:
        """Assert one template fact; its index. LookupError (unknown template),
        KeyError (unknown slot), TypeError/ValueError (value refused)."""
        keys = self._slot_keys(template)
        builder = self._builder
        if builder is None:
            builder = self._builder = environment_builder(self.env._env, "fact")
        # A fact builder keeps its template after FBAssert: a batch of facts of
        # one template sets it once (set_template=False for the next ones).
        if set_template and lib.FBSetDeftemplate(builder, template.encode()) != lib.FBE_NO_ERROR:
            raise LookupError(f"template '{template}' not found")
        value_of = self.writer.value
        for slot, value in slots.items():
            key = keys.get(slot)
            if key is None:
                lib.FBAbort(builder)
                raise KeyError(f"template '{template}' has no slot '{slot}'")
            ret = lib.FBPutSlot(builder, key[0], value_of(value, key[1]))
            if ret != lib.PSE_NO_ERROR:
                lib.FBAbort(builder)
                err = clips.common.PUT_SLOT_ERROR[ret](slot)
                raise type(err)(f"{template}: {err.args[0]} (value {value!r})")
        fact = lib.FBAssert(builder)
        if fact == ffi.NULL:
            raise EngineError(f"CLIPS refused the {template} fact {slots!r}: "
                              f"{''.join(self.capture.errors).strip()}")
        return lib.FactIndex(fact)

    def assert_facts(self, facts: Iterable[tuple[str, dict]]) -> list[int]:
        """Assert many ``(template, slots)`` facts; returns their indices."""
        put = self.assert_fact
        out, last = [], None
        for t, s in facts:
            out.append(put(t, s, t != last))
            last = t
        return out

    def assert_string(self, text: str) -> int:
        """Assert a fact written in CLIPS syntax (unchecked); its index."""
        fact = self.env.assert_string(text)
        index = fact.index
        unpin(fact)
        return index

    def _ptr(self, index: int):
        """The C fact of ``index``, or None (from :attr:`live` when tracked)."""
        if self._hooks:
            return self.live.get(index)
        return find_fact(self.env._env, index)

    def find(self, index: int):
        ptr = self._ptr(index)
        if ptr is None:
            raise LookupError(f"no fact f-{index}")
        return ptr

    def retract(self, wanted: set[int]) -> None:
        """Retract the facts of indices ``wanted`` in one pass (LookupError if one is missing)."""
        if self._hooks:
            # in fact-list order (the order retractions change the agenda in):
            # the order of :attr:`live`, whose facts go in as CLIPS appends them
            live = self.live
            if len(wanted) == 1:
                found = [live[i] for i in wanted if i in live]
            else:
                found = [ptr for i, ptr in live.items() if i in wanted]
        else:
            found = []
            for ptr in fact_ptrs(self.env._env):
                if len(found) >= len(wanted):
                    break
                if lib.FactIndex(ptr) in wanted:
                    found.append(ptr)
        if len(found) < len(wanted):
            missing = sorted(wanted - {lib.FactIndex(p) for p in found})
            raise LookupError(f"no fact f-{missing[0]}")
        # Held while retracting: one retraction may retract (and let CLIPS free)
        # another of them through logical support; Retract skips a retracted fact.
        for ptr in found:
            lib.RetainFact(ptr)
        failed = None
        try:
            for ptr in found:
                if lib.Retract(ptr) != lib.RE_NO_ERROR and failed is None:
                    failed = lib.FactIndex(ptr)
        finally:
            for ptr in found:
                lib.ReleaseFact(ptr)
            flush_garbage(self.env)
        if failed is not None:
            raise EngineError(f"CLIPS could not retract f-{failed}: "
                              f"{''.join(self.capture.errors).strip()}")

    def modify(self, index: int, slots: dict) -> int:
        """Change slots of a template fact in place (CLIPS 6.4 keeps its index)."""
        ptr = self.find(index)
        name = template_name(ptr)
        modes = self.modes(name)
        # A modifier of its own for each modify, not clipspy's one per environment:
        # re-pointing that one (FMSetFact) at a fact of a template with another
        # slot count corrupts CLIPS's memory accounting, which DestroyEnvironment
        # then reports as "not fully deallocated". Creating one costs ~0.3 us.
        mod = lib.CreateFactModifier(self.env._env, ptr)
        if mod == ffi.NULL:
            raise EngineError(f"cannot modify f-{index}")
        try:
            for slot, value in slots.items():
                if slot not in modes:
                    raise KeyError(f"template '{name}' has no slot '{slot}'")
                ret = lib.FMPutSlot(mod, slot.encode(), self.writer.value(value, modes[slot]))
                if ret != lib.PSE_NO_ERROR:
                    err = clips.common.PUT_SLOT_ERROR[ret](slot)
                    raise type(err)(f"{name}: {err.args[0]} (value {value!r})")
            new = lib.FMModify(mod)
        finally:
            lib.FMDispose(mod)
        if new == ffi.NULL:
            raise EngineError(f"CLIPS refused to modify f-{index}: {''.join(self.capture.errors).strip()}")
        return lib.FactIndex(new)

    # -- reading ---------------------------------------------------------------------

    def read(self, ptr) -> dict:
        """The dict of the C fact ``ptr`` (a fact in the fact list, or one being
        retracted): read once while :meth:`track` keeps :attr:`dicts`. A fact
        never changes in place (a modify makes a new fact), so it holds until the
        fact is retracted. Shared: whoever changes it copies it first."""
        if not self._hooks:
            return fact_dict(self.env._env, ptr, self.tpl_slots)
        index = lib.FactIndex(ptr)
        fact = self.dicts.get(index)
        if fact is None:
            fact = self.dicts[index] = fact_dict(self.env._env, ptr, self.tpl_slots)
        return fact

    def facts(self, template: str | None = None) -> list[dict]:
        """The facts (of ``template``, or all) as dicts, in fact-list order; the
        caller's own copies."""
        e = self.env._env
        read = self.read
        out = []
        if template is None:
            ptr = lib.GetNextFact(e, ffi.NULL)
            while ptr != ffi.NULL:
                out.append(read(ptr))
                ptr = lib.GetNextFact(e, ptr)
        else:
            tpl = lib.FindDeftemplate(e, template.encode())
            if tpl == ffi.NULL:
                return []
            ptr = lib.GetNextFactInTemplate(tpl, ffi.NULL)
            while ptr != ffi.NULL:
                out.append(read(ptr))
                ptr = lib.GetNextFactInTemplate(tpl, ptr)
            if not lib.ImpliedDeftemplate(tpl) and not self.multislots(template):
                return [dict(f) for f in out]   # single-field slots only: nothing shared below the dict
        return [{k: list(v) if type(v) is list else v for k, v in f.items()} for f in out]

    def counts(self) -> dict[str, int]:
        """How many facts of each template there are."""
        counts: dict[str, int] = {}
        for ptr in fact_ptrs(self.env._env):
            name = template_name(ptr)
            counts[name] = counts.get(name, 0) + 1
        return counts


def flush_garbage(env: clips.Environment) -> None:
    """Let CLIPS free the facts retracted while something held them.

    A fact retracted while held (``RetainFact``) is kept as garbage after
    it is released, until a later top-level call runs CLIPS's garbage
    collection; ``DestroyEnvironment`` frees such facts but not their
    multislot values. clipspy exposes no call for the collection itself, so a
    side-effect-free function call stands in for it (~1 us, no parsing).
    """
    call_function(env._env, b"time")


def assert_kb_facts(env: clips.Environment, kb) -> None:
    """Assert the facts of knowledge base ``kb`` (every taxonomy node, its
    classification attributes, every causal link) into ``env``."""
    try:
        node_t = env.find_template("taxonomy-node")
        link_t = env.find_template("causal-link")
    except LookupError as exc:
        raise ClipsError("the rule files define no taxonomy-node/causal-link template "
                         "(is 00-templates.clp among them?)", path=str(getattr(kb, "root", "<kb>")),
                         code="KB302") from exc
    try:
        attr_t = env.find_template("taxonomy-attribute")
    except LookupError:
        attr_t = None
    sym = clips.Symbol
    for node in kb.taxonomy.nodes.values():
        unpin(node_t.assert_fact(name=sym(node.name), parent=sym(node.parent or "nil"),
                                 family=sym(node.family), level=int(node.level),
                                 description=str(node.description or "")))
        sets = list(getattr(node, "attribute_sets", ()) or ())
        if not sets and getattr(node, "attributes", None):
            sets = [node.attributes]
        if attr_t is not None:
            for number, attrs in enumerate(sets, start=1):
                for attribute, value in sorted(attrs.items()):
                    unpin(attr_t.assert_fact(node=sym(node.name), set=number,
                                             attribute=sym(str(attribute)), value=sym(str(value))))
    for link in kb.causal:
        unpin(link_t.assert_fact(
            cause=sym(link.cause), effect=sym(link.effect), weight=float(link.weight),
            supports=[sym(f"{e.sensor}={e.value}") for e in link.supports],
            excludes=[sym(f"{e.sensor}={e.value}") for e in link.excludes]))


def assert_carried(env: clips.Environment, capture, facts: Sequence[dict]) -> None:
    """Assert world-model ``facts`` (dicts as :meth:`FactList.facts` gives) into
    the new environment ``env``; ClipsError (KB308) for those that do not fit."""
    problems = []
    table = FactList(env, capture)
    for fact in facts:
        name = fact["__template"]
        slots = {k: v for k, v in fact.items() if not k.startswith("__")}
        try:
            if "implied" in slots and len(slots) == 1:
                unpin(env.assert_string(f"({name} {format_value(slots['implied'])})"))
            else:
                table.assert_fact(name, slots)
        except (LookupError, KeyError, TypeError, ValueError, clips.CLIPSError) as exc:
            problems.append(Diagnostic("<world model>", None, "KB308",
                                       f"fact {name} f-{fact['__index']} cannot be carried "
                                       f"into the reloaded rules: {exc}"))
    if problems:
        raise ClipsError(diagnostics=problems)
