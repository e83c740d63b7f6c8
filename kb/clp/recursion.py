"""The call graph of a KB's functions, and the recursions that never end (``KB407``).

CLIPS has no limit on the depth of calls: a function that always calls itself
again overflows the C stack and kills the process, which no budget catches.
"""
from __future__ import annotations

from collections import deque

from typing import Iterable

from ..errors import Diagnostic
from .policy import RESET_TIME_REFUSED
from .reader import Atom, SList, base_name

__all__ = ["call_graph", "named_calls", "recursion_diagnostics", "reset_time_calls", "reset_call_diagnostics",
           "reset_messages", "CALLS_BY_NAME", "SENDS_INIT", "ANY_MESSAGE", "PUT_MESSAGES"]

_FUNCTION_CONSTRUCTS = ("deffunction", "defmethod", "defmessage-handler")


#: Calls under these may not happen: a recursion through them can end (a base case).
_CONDITIONAL = frozenset({"if", "while", "switch", "loop-for-count", "progn$", "foreach", "and", "or",
                          "do-for-fact", "do-for-all-facts", "delayed-do-for-all-facts", "do-for-instance",
                          "do-for-all-instances", "delayed-do-for-all-instances"})


#: Functions whose first argument names a function or generic function that
#: CLIPS calls (``sort``: the comparison; ``call-specific-method``: a method;
#: ``preview-generic``: the methods' parameter queries).
CALLS_BY_NAME = frozenset({"sort", "call-specific-method", "preview-generic"})

#: Functions that make an instance, to which CLIPS sends ``init`` (and the
#: instance's ``init`` handlers run). Handlers are keyed by message alone:
#: which class's they are is not followed.
SENDS_INIT = frozenset({"make-instance", "active-make-instance", "initialize-instance",
                        "active-initialize-instance", "duplicate-instance", "active-duplicate-instance",
                        "message-duplicate-instance", "active-message-duplicate-instance"})


#: What stands, in :func:`named_calls`, for messages no literal name gives:
#: any message at all (a ``send`` of a message computed at run time), and the
#: slot-writing messages CLIPS sends for the slot values of an instance made or
#: changed through messages (``put-<slot>``, or a slot's ``override-message``).
#: Neither can be a handler's name (a symbol holds no parenthesis).
ANY_MESSAGE = "message (any)"
#: a message computed at run time sent to the instance itself (``?self``)
ANY_SELF_MESSAGE = "message (any, self)"
PUT_MESSAGES = "message (put)"

#: Functions that set an instance's slots through messages (``put-<slot>``).
_SENDS_PUT = SENDS_INIT | {"message-modify-instance", "active-message-modify-instance"}


def named_calls(node: SList) -> list[str]:
    """What the list ``node`` calls besides its head: a message ``send`` sends
    by literal name (``"message <name>"``; :data:`ANY_MESSAGE` for one computed
    at run time), the function a function of :data:`CALLS_BY_NAME` is given by
    literal name, the ``create`` and ``init`` messages of an instance made
    (:data:`SENDS_INIT`), the slot messages of one made or changed through
    messages (:data:`PUT_MESSAGES`), ``gensym*`` for one made without a name
    (CLIPS names it so) and the ``delete`` message of one deleted.
    One place for every call by name, for the call graph and for what a reset
    reaches alike."""
    head = base_name(node.head) if node.head is not None else None
    items = node.items
    if head == "send" and len(items) > 2:
        if isinstance(items[2], Atom) and items[2].is_symbol:
            return ["message " + items[2].text]
        to_self = isinstance(items[1], Atom) and items[1].text == "?self"
        return [ANY_MESSAGE] + ([ANY_SELF_MESSAGE] if to_self else [])
    if head in CALLS_BY_NAME and len(items) > 1 and isinstance(items[1], Atom) and items[1].is_symbol:
        return [base_name(items[1].text)]
    if head in _SENDS_PUT:
        made = ["message create", "message init"] if head in SENDS_INIT else []
        return made + _slot_messages(head, items) + (["gensym*"] if _unnamed(head, items) else [])
    if head in ("unmake-instance", "delete-instance"):
        return ["message delete"]
    if head == "ppinstance":
        return ["message print"]
    return []


def _unnamed(head: str, items: list) -> bool:
    """Whether the call makes an instance it gives no name: CLIPS then names
    it from ``gensym*``'s counter (which a reset does not set back)."""
    if head in ("make-instance", "active-make-instance"):
        return len(items) > 1 and isinstance(items[1], Atom) and items[1].text == "of"
    if head in ("duplicate-instance", "active-duplicate-instance", "message-duplicate-instance",
                "active-message-duplicate-instance"):
        return not any(isinstance(x, Atom) and x.text == "to" for x in items[2:])
    return False


def _slot_messages(head: str, items: list) -> list[str]:
    """The slot messages a call of :data:`_SENDS_PUT` sends: ``put-<slot>``
    for each slot value it gives (a slot's ``override-message`` stands for it
    in :func:`call_graph`), :data:`PUT_MESSAGES` for a slot named at run time.
    ``duplicate-instance`` and ``modify-instance`` put the values directly."""
    if head in ("duplicate-instance", "active-duplicate-instance"):
        return []
    rest = items[2:]
    if head in ("make-instance", "active-make-instance"):
        at = next((i for i, x in enumerate(items) if isinstance(x, Atom) and x.text == "of"), None)
        rest = items[at + 2:] if at is not None else items[1:]
    elif head in ("message-duplicate-instance", "active-message-duplicate-instance"):
        rest = [x for i, x in enumerate(rest) if not (isinstance(x, Atom) or
                                                      (i and isinstance(rest[i - 1], Atom) and rest[i - 1].text == "to"))]
    out = []
    for override in rest:
        if not isinstance(override, SList) or not override.items:
            continue
        slot = override.items[0]
        if isinstance(slot, Atom) and slot.is_symbol:
            out.append("message put-" + slot.text)
        elif PUT_MESSAGES not in out:
            out.append(PUT_MESSAGES)
    return out


def _override_messages(node: SList) -> list[tuple[str, str]]:
    """``(slot, message)`` of each slot of the defclass ``node`` whose
    ``override-message`` facet names the message CLIPS sends for it instead of
    ``put-<slot>``."""
    out = []
    for slot in node.items[2:]:
        if not isinstance(slot, SList) or len(slot.items) < 2 or not isinstance(slot.items[1], Atom):
            continue
        for facet in slot.items[2:]:
            if isinstance(facet, SList) and facet.head == "override-message" and len(facet.items) > 1 \
                    and isinstance(facet.items[1], Atom) and facet.items[1].is_symbol:
                out.append((slot.items[1].text, facet.items[1].text))
    return out


def _callees(node, out: set[str], every: bool = False) -> None:
    """The calls ``node`` always makes (not those under a condition or loop;
    ``every``: those too)."""
    if not isinstance(node, SList):
        return
    head = node.head
    if head is not None and base_name(head) in _CONDITIONAL and not every:
        if base_name(head) in ("if", "while", "switch") and len(node.items) > 1:
            _callees(node.items[1], out)  # the condition itself is always evaluated
        return
    if head is not None:
        out.add(base_name(head))
        out.update(named_calls(node))
    for item in node.items:
        _callees(item, out, every)


def call_graph(items: list, *, every: bool = False) -> dict[str, tuple[int, set[str]]]:
    """What each deffunction, generic function (its methods) and message (its
    handlers) of parsed ``items`` always calls, whatever its arguments: name ->
    (line defined, callee names).
    A message is named ``"message <name>"``; what ``send`` sends with a literal
    message name is an edge to it, as is every other call by name
    (:func:`named_calls`: a comparison of ``sort``, a generic function of
    ``call-specific-method``, ``init`` of an instance made). ``every``: the calls it may make, under
    conditions and loops too."""
    graph: dict[str, tuple[int, set[str]]] = {}
    for node in items:
        if isinstance(node, SList) and node.head is not None and base_name(node.head) == "defclass":
            # the slot's put-<slot> message is sent as the override message
            for slot, message in _override_messages(node):
                graph.setdefault("message put-" + slot, (node.line, set()))[1].add("message " + message)
            # a slot's default-dynamic is evaluated as each instance is initialised (init)
            for slot in node.items[2:]:
                for facet in (slot.items[2:] if isinstance(slot, SList) else []):
                    if isinstance(facet, SList) and facet.head == "default-dynamic":
                        for item in facet.items[1:]:
                            _callees(item, graph.setdefault("message init", (node.line, set()))[1], every)
        if not isinstance(node, SList) or node.head is None or base_name(node.head) not in _FUNCTION_CONSTRUCTS:
            continue
        kind = base_name(node.head)
        at = 2 if kind == "defmessage-handler" else 1
        if len(node.items) <= at or not isinstance(node.items[at], Atom):
            continue
        name = node.items[at].text if kind != "defmessage-handler" else "message " + node.items[at].text
        name = name if kind == "defmessage-handler" else base_name(name)
        line, calls = graph.setdefault(name, (node.line, set()))
        for item in node.items[at + 1:]:
            _callees(item, calls, every)
    return graph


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
        if not isinstance(node, SList):
            return
        if node.head is not None:
            out.append((node.line, base_name(node.head), lhs))
            out.extend((node.line, name, lhs) for name in named_calls(node))
        for item in node.items:
            heads(item, lhs)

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
            for slot in node.items[2:]:
                for facet in (slot.items[2:] if isinstance(slot, SList) else []):
                    if isinstance(facet, SList) and facet.head == "default-dynamic":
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
        if name == ANY_MESSAGE:
            queue.extend(handlers)
        elif name == PUT_MESSAGES:
            queue.extend(puts)
        queue.extend(edges.get(name, ()))
    return frozenset(name for name in seen if name.startswith("message "))


def reset_call_diagnostics(sources: list[tuple[str, list]],
                           engine_functions: Iterable[str] = frozenset(), *,
                           every_handler: bool = False) -> list[Diagnostic]:
    """``KB404`` for every call, in what a reset evaluates, to a function or
    message of the KB that may call (through any chain of the KB's functions)
    what differs from one reset to the next (:data:`~kb.clp.policy.RESET_TIME_REFUSED`)
    or a function of the engine (``engine_functions``), and for every such call
    in the body of a message handler a reset may run (:func:`reset_messages`;
    ``every_handler``: every handler, for text added to an engine whose
    instances the check does not see): the load trial resets the same text in
    a child, and that reset must come out as the engine's.
    ``sources``: ``(path, items)`` of the files that load together."""
    edges: dict[str, set[str]] = {}
    for _, items in sources:
        for name, (_, calls) in call_graph(items, every=True).items():
            edges.setdefault(name, set()).update(calls)
    engine = frozenset(base_name(f) for f in engine_functions)
    # what each KB function may reach: in the rule conditions the engine's own
    # functions are allowed (the trial's stand-ins answer for them)
    reach = {False: _reaching(edges, frozenset(RESET_TIME_REFUSED) | engine),
             True: _reaching(edges, frozenset(RESET_TIME_REFUSED))}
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
                what = f"message '{name[8:]}'" if name.startswith("message ") else f"function '{name}'"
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


#: how many members of a cycle of calls a KB407 message names
_CYCLE_SHOWN = 5


def recursion_diagnostics(graphs: list[tuple[str, dict[str, tuple[int, set[str]]]]]) -> list[Diagnostic]:
    """``KB407`` for every function, generic function or message on a cycle of
    calls it always makes (no condition, loop or base case on the way), across
    the ``(path, call_graph)`` of the files that load together: such a
    recursion never ends. CLIPS has no limit on the depth of calls: it
    overflows the C stack and kills the process, which no budget can catch.
    A recursion with a base case is not refused (it may still go too deep)."""
    where: dict[str, tuple[str, int]] = {}
    edges: dict[str, set[str]] = {}
    for path, graph in graphs:
        for name, (line, calls) in graph.items():
            where.setdefault(name, (path, line))
            edges.setdefault(name, set()).update(calls)
    known = set(edges)
    handlers = {name for name in known if name.startswith("message ")}
    for name in edges:
        # a message named at run time and sent to the instance itself may be any of its handlers'
        # (one sent to another instance is not followed: it may well be another class's)
        edges[name] = (edges[name] & known) | (handlers if ANY_SELF_MESSAGE in edges[name] else set())
    # Tarjan's strongly connected components, iteratively
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    cyclic: list[list[str]] = []
    counter = 0
    for root in sorted(edges):
        if root in index:
            continue
        work = [(root, iter(sorted(edges[root])))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on.add(root)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = counter
                    counter += 1
                    stack.append(child)
                    on.add(child)
                    work.append((child, iter(sorted(edges[child]))))
                elif child in on:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                members = []
                while True:
                    m = stack.pop()
                    on.discard(m)
                    members.append(m)
                    if m == node:
                        break
                if len(members) > 1 or node in edges[node]:
                    cyclic.append(sorted(members))
    diags = []
    for members in cyclic:
        # each member's message names a few of the cycle, not all: n messages
        # of n names each were quadratic in the text (gigabytes for a long chain)
        shown = members[:_CYCLE_SHOWN] + ([f"... ({len(members)} in all)"] if len(members) > _CYCLE_SHOWN else [])
        cycle = " -> ".join(shown + [members[0]]) if len(members) > 1 else f"{members[0]} -> {members[0]}"
        for name in members:
            path, line = where[name]
            what = f"message '{name[8:]}'" if name.startswith("message ") else f"function '{name}'"
            diags.append(Diagnostic(path, line, "KB407",
                                    f"recursive {what} with no base case (calls: {cycle}, whatever the "
                                    f"arguments): the recursion never ends, and CLIPS, which has no limit on "
                                    f"the depth of calls, dies of it (put the recursive call under an 'if')"))
    return diags
