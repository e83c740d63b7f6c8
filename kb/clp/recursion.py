"""The call graph of a KB's functions, and the recursions that never end (``KB407``).

CLIPS has no limit on the depth of calls: a function that always calls itself
again overflows the C stack and kills the process, which no budget catches.
"""
from __future__ import annotations

from ..errors import Diagnostic
from .reader import Atom, SList, base_name

__all__ = ["call_graph", "recursion_diagnostics"]

_FUNCTION_CONSTRUCTS = ("deffunction", "defmethod", "defmessage-handler")


#: Calls under these may not happen: a recursion through them can end (a base case).
_CONDITIONAL = frozenset({"if", "while", "switch", "loop-for-count", "progn$", "foreach", "and", "or",
                          "do-for-fact", "do-for-all-facts", "delayed-do-for-all-facts", "do-for-instance",
                          "do-for-all-instances", "delayed-do-for-all-instances"})


def _callees(node, out: set[str]) -> None:
    """The calls ``node`` always makes (not those under a condition or loop)."""
    if not isinstance(node, SList):
        return
    head = node.head
    if head is not None and base_name(head) in _CONDITIONAL:
        if base_name(head) in ("if", "while", "switch") and len(node.items) > 1:
            _callees(node.items[1], out)  # the condition itself is always evaluated
        return
    if head is not None:
        out.add(base_name(head))
        if base_name(head) == "send" and len(node.items) > 2 and isinstance(node.items[2], Atom) \
                and node.items[2].is_symbol:
            out.add("message " + node.items[2].text)
    for item in node.items:
        _callees(item, out)


def call_graph(items: list) -> dict[str, tuple[int, set[str]]]:
    """What each deffunction, generic function (its methods) and message (its
    handlers) of parsed ``items`` always calls, whatever its arguments: name ->
    (line defined, callee names).
    A message is named ``"message <name>"``; what ``send`` sends with a literal
    message name is an edge to it."""
    graph: dict[str, tuple[int, set[str]]] = {}
    for node in items:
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
            _callees(item, calls)
    return graph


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
    for name in edges:
        edges[name] &= set(edges)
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
        cycle = " -> ".join(members + [members[0]]) if len(members) > 1 else f"{members[0]} -> {members[0]}"
        for name in members:
            path, line = where[name]
            what = name if name.startswith("message ") else f"function '{name}'"
            diags.append(Diagnostic(path, line, "KB407",
                                    f"recursive {what} with no base case (calls: {cycle}, whatever the "
                                    f"arguments): the recursion never ends, and CLIPS, which has no limit on "
                                    f"the depth of calls, dies of it (put the recursive call under an 'if')"))
    return diags
