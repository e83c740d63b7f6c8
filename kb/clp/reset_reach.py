"""What a reset may reach (``KB404``): the calls a reset evaluates, through the
KB's functions, handlers and dynamic defaults (the call graph of
:mod:`kb.clp.recursion`).

The engine first loads and resets checked text in a disposable child (the load
trial), then resets it again in its own process: what a reset evaluates must
come out the same both times, or the trial proves nothing.
"""
from __future__ import annotations

from collections import deque
from typing import Iterable

from ..errors import Diagnostic
from .policy import RESET_TIME_REFUSED
from .reader import Atom, SList, base_name
from .recursion import (ANY_LINKED_MESSAGE, ANY_MESSAGE, PUT_MESSAGES, call_graph, dynamic_defaults,
                        fact_of_string, named_calls, shown_node, with_stand_ins)

__all__ = ["reset_time_calls", "reset_messages", "reset_call_diagnostics"]


def reset_time_calls(items: list, handlers: Iterable[str] = (), *,
                     only_handlers: bool = False) -> list[tuple[int, str, bool]]:
    """``(line, name, in_conditions)`` of what the constructs of ``items`` may call at a reset:
    the heads of the lists in deffacts and definstances values, dynamic
    defaults and rule conditions, a message sent by literal name as
    ``"message <name>"``, and every other call by name (:func:`named_calls`).
    The bodies of the message handlers of ``handlers``
    (``"message <name>"``: those a reset reaches, :func:`reset_messages`) count
    as well (``only_handlers``: those alone). Over-approximate: a template's
    name counts as well."""
    out: list[tuple[int, str, bool]] = []
    handlers = frozenset(handlers)

    def heads(node, lhs: bool = False) -> None:
        stack = [node]
        while stack:
            node = stack.pop()
            if not isinstance(node, SList):
                continue
            if node.head is not None:
                out.append((node.line, base_name(node.head), lhs))
                out.extend((node.line, name, lhs) for name in named_calls(node))
                fact = fact_of_string(node)
                if fact is not None:  # the fact text of assert-string: evaluated as well
                    stack.append(fact)
            stack.extend(reversed(node.items))

    for node in items:
        if not isinstance(node, SList) or node.head is None:
            continue
        kind = base_name(node.head)
        if only_handlers and kind != "defmessage-handler":
            continue
        if kind in ("deffacts", "definstances"):
            for item in node.items[2:]:
                heads(item)
        elif kind == "defmessage-handler":
            if len(node.items) > 3 and isinstance(node.items[2], Atom) and "message " + node.items[2].text in handlers:
                for item in node.items[3:]:
                    heads(item)
        elif kind in ("deftemplate", "defclass"):
            for facet in dynamic_defaults(node):
                heads(facet)
        elif kind == "defrule":
            for item in node.items[2:]:
                if isinstance(item, Atom) and item.text == "=>":
                    break
                if isinstance(item, SList) and item.head != "declare":
                    heads(item, True)
    return out


def reset_messages(sources: list[tuple[str, list]], edges: dict[str, set[str]],
                   roots: Iterable[str] | None = None) -> frozenset[str]:
    """The messages (``"message <name>"``) whose handlers a reset may run: a
    reset deletes every instance (``delete``), and what it evaluates
    (:func:`reset_time_calls`) may make instances or send messages, directly
    or through any chain of the KB's functions and handlers (``edges``: the
    calls each may make). A message computed at run time may be any message;
    the slot messages are every ``put-<slot>`` and every slot's
    ``override-message``."""
    handlers = {name for name in edges if name.startswith("message ")}
    puts = {name for name in handlers if name.startswith("message put-")}
    # the reset makes the instances of definstances: create, init and the slot messages
    made = ["message create", "message init", PUT_MESSAGES] if any(
        isinstance(node, SList) and node.head is not None and base_name(node.head) == "definstances"
        for _, items in sources for node in items) else []
    seen: set[str] = set()
    if roots is None:
        roots = [name for _, items in sources for _, name, _ in reset_time_calls(items)]
    queue = deque(["message delete"] + made + list(roots))
    while queue:
        name = queue.popleft()
        if name in seen:
            continue
        seen.add(name)
        if name in (ANY_MESSAGE, ANY_LINKED_MESSAGE):
            queue.extend(handlers)
        elif name == PUT_MESSAGES:
            queue.extend(puts)
        queue.extend(edges.get(name, ()))
    return frozenset(name for name in seen if name.startswith("message "))


def reset_call_diagnostics(sources: list[tuple[str, list]],
                           engine_functions: Iterable[str] = frozenset(), *,
                           every_handler: bool = False, graphs: list | None = None,
                           roots: list | None = None) -> list[Diagnostic]:
    """``KB404`` for every call, in what a reset evaluates, to a function or
    message of the KB that may call (through any chain of the KB's functions)
    what differs from one reset to the next (:data:`~kb.clp.policy.RESET_TIME_REFUSED`)
    or a function of the engine (``engine_functions``), and for every such call
    in the body of a message handler a reset may run (:func:`reset_messages`;
    ``every_handler``: every handler, for text added to an engine whose
    instances the check does not see): the load trial resets the same text in
    a child, and that reset must come out as the engine's.
    ``sources``: ``(path, items)`` of the files that load together;
    ``graphs`` and ``roots``, when given, their ``call_graph(items, every=True)``
    and ``reset_time_calls(items)``, worked out before."""
    if graphs is None:
        graphs = [call_graph(items, every=True) for _, items in sources]
    edges: dict[str, set[str]] = {}
    for graph in graphs:
        for name, (_, calls) in graph.items():
            edges.setdefault(name, set()).update(calls)
    # (a message computed at run time is followed by reset_messages)
    edges = with_stand_ins(edges, self_messages=False)
    engine = frozenset(base_name(f) for f in engine_functions)
    # what each KB function may reach. A rule condition may call an engine
    # function itself (the trial's stand-in answers nil, which holds as a
    # constraint does), but not a KB function that calls one: the stand-in's
    # value would steer the KB's code another way than the real one's
    reaching = _reaching(edges, frozenset(RESET_TIME_REFUSED) | engine)
    reach = {False: reaching, True: reaching}
    if roots is None:
        roots = [reset_time_calls(items) for _, items in sources]
    messages = frozenset(n for n in edges if n.startswith("message ")) if every_handler \
        else reset_messages(sources, edges, (name for calls in roots for _, name, _ in calls))
    diags = []
    sites = []
    for (path, items), calls in zip(sources, roots):
        in_handlers = reset_time_calls(items, messages, only_handlers=True)
        sites.append(calls + in_handlers)
        for line, name, lhs, handler in [c + (False,) for c in calls] + [c + (True,) for c in in_handlers]:
            if name.startswith("message ") and handler:
                continue  # a handler a reset runs is refused in its own body
            if name in reach[lhs]:
                what = shown_node(name)
                diags.append(Diagnostic(path, line, "KB404",
                                        f"unsafe call to {what} at a reset: it may call '{reach[lhs][name]}', "
                                        f"which differs from one reset to the next or is the engine's, and "
                                        f"the load trial resets too, so the two must come out the same "
                                        f"(call it from a rule action)"))
            elif handler and name not in edges and \
                    (name in RESET_TIME_REFUSED or name in engine):
                what = "differs from one reset to the next" if name in RESET_TIME_REFUSED else \
                    "a function of the engine, which the load trial cannot call"
                if name == "gensym*":
                    what += "; an instance made without a name is named by it"
                diags.append(Diagnostic(path, line, "KB404",
                                        f"unsafe call to '{name}' ({what}) in a message handler a reset may "
                                        f"run (the reset deletes instances, and makes those of definstances), "
                                        f"which the load trial makes too, and the two must come out the same "
                                        f"(call it from a handler only rule actions reach)"))
    diags.extend(_unnamed_instance_diagnostics(sources, edges, messages, sites))
    return diags


#: What reads an instance's name (or writes it out) in evaluated code.
_NAME_READERS = frozenset({"instance-name", "instance-name-to-symbol", "instance-address", "instance-existp",
                           "symbol-to-instance-name", "find-instance", "find-all-instances", "any-instancep",
                           "do-for-instance", "do-for-all-instances", "delayed-do-for-all-instances",
                           "format", "implode$", "ppinstance"})


def _unnamed_instance_diagnostics(sources: list[tuple[str, list]], edges: dict[str, set[str]],
                                  messages: frozenset[str], sites: list[list]) -> list[Diagnostic]:
    """``KB404`` for each instance a ``definstances`` makes without a name when
    what the reset evaluates can see instance names: CLIPS names it from
    gensym*'s counter (gen1, gen2 ...), which a reset does not set back, so a
    later reset makes it under another name than the load trial's. Names are
    seen by a message handler the reset runs (``?self``), by a rule
    condition binding an object's ``name``, and by a call, at a reset or
    through the KB's functions, of what reads names (:data:`_NAME_READERS`)."""
    unnamed = [(path, inst.line, base_name(node.items[1].text) if isinstance(node.items[1], Atom) else "?")
               for path, items in sources for node in items
               if isinstance(node, SList) and node.head is not None and base_name(node.head) == "definstances"
               and len(node.items) > 1
               for inst in node.items[2:]
               if isinstance(inst, SList) and inst.items and isinstance(inst.items[0], Atom)
               and inst.items[0].text == "of"]
    if not unnamed:
        return []
    readers = _reaching(edges, _NAME_READERS)
    seen = None
    for (_, items), calls in zip(sources, sites):
        for line, name, _ in calls:
            if name in _NAME_READERS or name in readers:
                seen = f"'{name}'"
        for node in items:
            if not isinstance(node, SList) or node.head is None:
                continue
            kind = base_name(node.head)
            if kind == "defmessage-handler" and len(node.items) > 3 and isinstance(node.items[2], Atom) \
                    and "message " + node.items[2].text in messages:
                seen = f"the '{node.items[2].text}' handler"
            elif kind == "defrule" and _binds_name(node):
                seen = f"rule '{node.items[1].text if isinstance(node.items[1], Atom) else '?'}'"
    if seen is None:
        return []
    return [Diagnostic(path, line, "KB404",
                       f"an instance without a name in definstances '{what}': CLIPS names it from gensym*'s "
                       f"counter (gen1, gen2 ...), which a reset does not set back, and what the reset "
                       f"evaluates can see its name ({seen}), so a later reset may do otherwise than the "
                       f"load trial's (give the instance a name)")
            for path, line, what in unnamed]


def _binds_name(rule: SList) -> bool:
    """Whether a rule's conditions hold an object pattern that matches its ``name`` slot."""
    def walk(node) -> bool:
        if not isinstance(node, SList):
            return False
        if node.head == "object":
            return any(isinstance(x, SList) and x.head == "name" for x in node.items[1:])
        return any(walk(x) for x in node.items)
    for item in rule.items[2:]:
        if isinstance(item, Atom) and item.text == "=>":
            return False
        if walk(item):
            return True
    return False


def _reaching(edges: dict[str, set[str]], differs: frozenset[str]) -> dict[str, str]:
    """KB function -> a function of ``differs`` it may call, through any chain of the KB's functions.

    One breadth-first walk back along the calls from the functions that call one
    of ``differs`` themselves, so the work is linear in the call graph (a fixed
    point over all functions took quadratic time on a long chain of calls)."""
    callers: dict[str, set[str]] = {}
    for name, calls in edges.items():
        for callee in calls:
            if callee in edges:
                callers.setdefault(callee, set()).add(name)
    reaches: dict[str, str] = {}
    queue: deque[str] = deque()
    for name in sorted(edges):
        hit = next((c for c in sorted(edges[name]) if c in differs and c not in edges), None)
        if hit is not None:
            reaches[name] = hit
            queue.append(name)
    while queue:
        callee = queue.popleft()
        for caller in sorted(callers.get(callee, ())):
            if caller not in reaches:
                reaches[caller] = reaches[callee]
                queue.append(caller)
    return reaches
