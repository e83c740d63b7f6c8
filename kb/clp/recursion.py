"""The call graph of a KB's functions, and the recursions that never end (``KB407``).

CLIPS has no limit on the depth of calls: a function that always calls itself
again overflows the C stack and kills the process, which no budget catches.
"""
from __future__ import annotations

from ..errors import Diagnostic
from .reader import FACT_STRING_FUNCTIONS, Atom, SList, base_name, string_fact

__all__ = ["call_graph", "named_calls", "recursion_diagnostics", "with_stand_ins", "dynamic_defaults",
           "fact_of_string", "shown_node", "CALLS_BY_NAME", "SENDS_INIT", "ANY_MESSAGE", "ANY_LINKED_MESSAGE",
           "PUT_MESSAGES",
           "ANY_TEMPLATE", "CLASS_DEFAULTS"]

_FUNCTION_CONSTRUCTS = ("deffunction", "defmethod", "defmessage-handler")


#: Calls under these may not happen: a recursion through them can end (a base case).
_CONDITIONAL = frozenset({"if", "while", "switch", "loop-for-count", "progn$", "foreach", "and", "or",
                          "do-for-fact", "do-for-all-facts", "delayed-do-for-all-facts", "do-for-instance",
                          "do-for-all-instances", "delayed-do-for-all-instances"})


#: The argument of a :data:`_CONDITIONAL` function that is always evaluated:
#: the condition of ``if``, ``while`` and ``switch``, the first operand of
#: ``and`` and ``or``, the count or range of ``loop-for-count``, the list of
#: ``foreach`` and ``progn$``.
_ALWAYS_EVALUATED = {"if": 1, "while": 1, "switch": 1, "and": 1, "or": 1, "loop-for-count": 1,
                     "foreach": 2, "progn$": 1}

#: The instance-set and fact-set queries of :data:`_CONDITIONAL`: the classes
#: (templates) their variables range over are always evaluated, the query and
#: the actions may never be (no instance, no fact).
_QUERIES = frozenset({"do-for-instance", "do-for-all-instances", "delayed-do-for-all-instances",
                      "do-for-fact", "do-for-all-facts", "delayed-do-for-all-facts"})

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
#: a message computed at run time sent to an instance read from a slot of
#: ``?self`` (``?self:next``, ``dynamic-get``): the walk of a structure of
#: linked instances (a circuit's gates), which the recursion check does not
#: follow (a reset's reach does)
ANY_LINKED_MESSAGE = "message (any, linked)"
PUT_MESSAGES = "message (put)"

#: The dynamic defaults of a template: ``"template <name>"`` calls what the
#: ``default-dynamic`` facets of template ``name``'s slots call, which CLIPS
#: evaluates at each assert of a fact of it that leaves the slot out, and at
#: ``deftemplate-slot-default-value`` (``modify`` and ``duplicate`` keep the
#: slots' values: they evaluate no default).
#: :data:`ANY_TEMPLATE` stands for any template's (a fact not known by name).
ANY_TEMPLATE = "template (any)"
#: What the ``default-dynamic`` facets of every class's slots call: CLIPS
#: evaluates them as an instance is initialised (``init``) and at
#: ``slot-default-value`` (a class's slots may come from its superclasses,
#: so the classes are not told apart).
CLASS_DEFAULTS = "default (class slots)"

#: Functions that set an instance's slots through messages (``put-<slot>``).
_SENDS_PUT = SENDS_INIT | {"message-modify-instance", "active-message-modify-instance"}
#: Functions that change a multislot through its ``put-<slot>`` message (the
#: slot named by their second argument), unlike the ``slot-direct-`` forms.
_SLOT_EDITS = frozenset({"slot-insert$", "slot-replace$", "slot-delete$"})
#: Functions that make an instance under a name that may be taken already:
#: CLIPS first deletes the instance of that name, sending it ``delete``
#: (``duplicate-instance`` deletes it directly, with no message).
_REPLACES = frozenset({"make-instance", "active-make-instance", "message-duplicate-instance",
                       "active-message-duplicate-instance"})


def fact_of_string(node: SList, head: str | None = None):
    """The fact of ``(assert-string "...")`` / ``(str-assert "...")`` as CLIPS
    reads it from the literal string (None for any other call, or a string
    that holds no one fact: the policy check refuses those)."""
    head = head if head is not None else (base_name(node.head) if node.head is not None else None)
    if head not in FACT_STRING_FUNCTIONS or len(node.items) != 2:
        return None
    literal = node.items[1]
    if not (isinstance(literal, Atom) and literal.is_string):
        return None
    return string_fact(literal)[0]


def _linked(target) -> bool:
    """Whether a send's target is read from a slot of ``?self`` (and is not
    ``?self`` itself anywhere in the expression)."""
    slot_read = False
    stack = [target]
    while stack:
        node = stack.pop()
        if isinstance(node, Atom):
            if node.text == "?self":
                return False
            slot_read = slot_read or node.text.startswith("?self:")
        else:
            slot_read = slot_read or node.head == "dynamic-get"
            stack.extend(node.items)
    return slot_read


def _template_of(fact) -> str:
    """The node of the template of ``fact`` (a fact's list), :data:`ANY_TEMPLATE` when not literal."""
    if isinstance(fact, SList) and fact.head is not None:
        return "template " + base_name(fact.head)
    return ANY_TEMPLATE


def _literal_name(items: list, at: int) -> str | None:
    """The symbol at ``items[at]``, else None (computed, or absent)."""
    if len(items) > at and isinstance(items[at], Atom) and items[at].is_symbol:
        return items[at].text
    return None


def named_calls(node: SList) -> list[str]:
    """What the list ``node`` calls besides its head: a message ``send`` sends
    by literal name (``"message <name>"``; :data:`ANY_MESSAGE` for one computed
    at run time, :data:`ANY_LINKED_MESSAGE` when sent to an instance a slot holds), the function a function of :data:`CALLS_BY_NAME` is given by
    literal name, the ``create`` and ``init`` messages of an instance made
    (:data:`SENDS_INIT`), the slot messages of one made or changed through
    messages (:data:`PUT_MESSAGES`; ``slot-insert$`` and its kin too),
    ``gensym*`` for one made without a name (CLIPS names it so), the ``delete``
    message of one deleted or replaced under its name, and the dynamic
    defaults an assert (``"template <name>"``), ``init-slots`` or a
    ``*-slot-default-value`` function evaluates (:data:`CLASS_DEFAULTS`).
    One place for every call by name, for the call graph and for what a reset
    reaches alike."""
    head = base_name(node.head) if node.head is not None else None
    items = node.items
    if head == "send" and len(items) > 2:
        if isinstance(items[2], Atom) and items[2].is_symbol:
            return ["message " + items[2].text]
        return [ANY_LINKED_MESSAGE if _linked(items[1]) else ANY_MESSAGE]
    if head in CALLS_BY_NAME and len(items) > 1 and isinstance(items[1], Atom) and items[1].is_symbol:
        return [base_name(items[1].text)]
    if head in _SENDS_PUT:
        made = ["message create", "message init", CLASS_DEFAULTS] if head in SENDS_INIT else []
        unnamed = _unnamed(head, items)
        # an instance made under a name taken already is deleted first
        deleted = ["message delete"] if head in _REPLACES and not unnamed else []
        return made + deleted + _slot_messages(head, items) + (["gensym*"] if unnamed else [])
    if head in _SLOT_EDITS:
        slot = _literal_name(items, 2)
        return ["message put-" + slot] if slot is not None else [PUT_MESSAGES]
    if head == "assert":
        return [_template_of(fact) for fact in items[1:]]
    if head in FACT_STRING_FUNCTIONS:
        fact = fact_of_string(node, head)
        return [_template_of(fact)] if fact is not None else []
    if head == "init-slots":   # in an init handler: the slots' defaults
        return [CLASS_DEFAULTS]
    if head == "deftemplate-slot-default-value":
        name = _literal_name(items, 1)
        return ["template " + base_name(name)] if name is not None else [ANY_TEMPLATE]
    if head == "slot-default-value":
        return [CLASS_DEFAULTS]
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


def _literal(item) -> bool | None:
    """The truth of a literal operand as CLIPS takes it (anything but the symbol
    FALSE is true), or None for what is known only at run time."""
    if isinstance(item, Atom) and not item.is_variable:
        return not (item.is_symbol and item.text == "FALSE")
    return None


def _decided(head: str, items: list) -> list:
    """What a conditional form always evaluates besides its first argument when
    literals decide it: the operands of ``and`` after literal true ones (of
    ``or`` after literal FALSE), the branch of ``if`` a literal condition
    takes, the body of ``while`` on a literal true condition (it runs at least
    once). ``(and 1 (f))`` always calls ``f``."""
    if head in ("and", "or"):
        out = []
        for prev, item in zip(items[1:], items[2:]):
            if _literal(prev) is not (head == "and"):
                break
            out.append(item)
        return out
    truth = _literal(items[1]) if len(items) > 1 else None
    if truth is None:
        return []
    words = [i for i, x in enumerate(items) if isinstance(x, Atom) and x.is_symbol and x.text in ("then", "else", "do")]
    if head == "if" and words and items[words[0]].text == "then":
        other = next((i for i in words[1:] if items[i].text == "else"), len(items))
        return list(items[words[0] + 1:other]) if truth else list(items[other + 1:])
    if head == "while" and truth:
        return [x for x in items[2:] if not (isinstance(x, Atom) and x.is_symbol and x.text == "do")]
    return []


def _callees(node, out: set[str], every: bool = False) -> None:
    """The calls ``node`` always makes (not those under a condition or loop;
    ``every``: those too), the fact text of ``assert-string`` included.
    Iterative: a deep text cannot exhaust Python's stack."""
    stack = [node]
    while stack:
        node = stack.pop()
        if not isinstance(node, SList):
            continue
        head = base_name(node.head) if node.head is not None else None
        if head in _CONDITIONAL and not every:
            # what decides whether (and how often) the rest runs is always evaluated
            at = _ALWAYS_EVALUATED.get(head)
            if at is not None and len(node.items) > at:
                stack.append(node.items[at])
                stack.extend(_decided(head, node.items))
            elif head in _QUERIES and len(node.items) > 1 and isinstance(node.items[1], SList):
                # the class (or template) of each query variable: ((?v CLASS-EXPR...) ...)
                stack.extend(item for spec in node.items[1].items if isinstance(spec, SList)
                             for item in spec.items[1:])
            continue
        if head is not None:
            out.add(head)
            out.update(named_calls(node))
            fact = fact_of_string(node, head)
            if fact is not None:
                stack.append(fact)
        stack.extend(node.items)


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
        kind = base_name(node.head) if isinstance(node, SList) and node.head is not None else None
        if kind == "defclass":
            # the slot's put-<slot> message is sent as the override message
            for slot, message in _override_messages(node):
                graph.setdefault("message put-" + slot, (node.line, set()))[1].add("message " + message)
            # a slot's default-dynamic is evaluated as each instance is initialised (init)
            for facet in dynamic_defaults(node):
                for item in facet.items[1:]:
                    _callees(item, graph.setdefault("message init", (node.line, set()))[1], every)
                    _callees(item, graph.setdefault(CLASS_DEFAULTS, (node.line, set()))[1], every)
        elif kind == "deftemplate" and len(node.items) > 1 and isinstance(node.items[1], Atom):
            # ... and a template's at each assert that leaves the slot out
            for facet in dynamic_defaults(node):
                name = "template " + base_name(node.items[1].text)
                for item in facet.items[1:]:
                    _callees(item, graph.setdefault(name, (node.line, set()))[1], every)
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


def dynamic_defaults(node: SList) -> list[SList]:
    """The ``(default-dynamic ...)`` facets of the slots of a deftemplate or defclass ``node``."""
    return [facet for slot in node.items[2:] if isinstance(slot, SList)
            for facet in slot.items[2:] if isinstance(facet, SList) and facet.head == "default-dynamic"]


def with_stand_ins(edges: dict[str, set[str]], *, self_messages: bool = True) -> dict[str, set[str]]:
    """``edges`` (name -> what it calls) with the nodes that stand for many:
    :data:`ANY_MESSAGE` calls every message handler, :data:`PUT_MESSAGES`
    every ``put-<slot>`` handler, :data:`ANY_TEMPLATE` every template's
    dynamic defaults. One node each, with an edge from each caller to it,
    keeps the graph linear in the text (an edge from each caller to every
    handler was quadratic). ``self_messages``: the first two as well
    (:func:`~kb.clp.reset_reach.reset_messages` follows the messages on its own)."""
    out = {name: set(calls) for name, calls in edges.items()}
    if self_messages:
        # a message computed at run time may be any handler's, whatever instance it is sent to
        # (?self, an alias of it, one a function returns), but one read from a slot
        out[ANY_MESSAGE] = {name for name in edges if name.startswith("message ")}
        out[PUT_MESSAGES] = {name for name in edges if name.startswith("message put-")}
    out[ANY_TEMPLATE] = {name for name in edges if name.startswith("template ") and name != ANY_TEMPLATE}
    return out


def shown_node(name: str) -> str:
    """A node of the call graph as a diagnostic names it."""
    if name.startswith("message "):
        return f"message '{name[8:]}'"
    if name.startswith("template "):
        return f"dynamic default of template '{name[9:]}'"
    if name == CLASS_DEFAULTS:
        return "dynamic default of a class slot"
    return f"function '{name}'"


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
    # a message named at run time may be any handler's (sent to ?self, to an alias of
    # it or to another instance alike: any instance may be of any class)
    edges = with_stand_ins(edges)
    known = set(edges)
    for name in edges:
        edges[name] &= known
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
            if name not in where:
                continue  # a node that stands for many (its members are named)
            path, line = where[name]
            what = shown_node(name)
            diags.append(Diagnostic(path, line, "KB407",
                                    f"recursive {what} with no base case (calls: {cycle}, whatever the "
                                    f"arguments): the recursion never ends, and CLIPS, which has no limit on "
                                    f"the depth of calls, dies of it (put the recursive call under an 'if')"))
    return diags
