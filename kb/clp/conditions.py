"""Rule conditions and the engine's registered functions at a reset.

The load trial resets checked text in a child where the engine's Python
functions are stand-ins answering nil; the engine's own reset calls the real
ones. Whatever a rule condition does with such a value must not make the two
resets go different ways through the KB's own code.
"""
from __future__ import annotations

from typing import Iterable

from .policy import LOAD_TIME_REFUSED, SAFE_FUNCTIONS
from .reader import Atom, SList, base_name
from .recursion import named_calls

__all__ = ["engine_allowed_in", "global_binds"]


#: What writes state another condition (of the rule or of another rule) may
#: read back while the same reset matches: facts, instances, slots, the
#: engine's settings, its error flag, the focus stack, the agenda.
_STATE_WRITERS = frozenset(name for name, why in LOAD_TIME_REFUSED.items()
                           if why in ("changes the facts", "changes instances or sends a message")) | \
    frozenset(name for name in SAFE_FUNCTIONS if name.startswith("set-")) | \
    {"setgen", "clear-error", "focus", "pop-focus", "clear-focus-stack", "refresh", "refresh-agenda", "halt"}


def _writes_state(node) -> bool:
    """Whether the expression ``node`` calls one of :data:`_STATE_WRITERS`."""
    stack = [node]
    while stack:
        node = stack.pop()
        if isinstance(node, SList):
            if node.head is not None and base_name(node.head) in _STATE_WRITERS:
                return True
            stack.extend(node.items)
    return False


def global_binds(node):
    """The ``(bind ?*global* ...)`` lists in the expression ``node``."""
    stack = [node]
    while stack:
        node = stack.pop()
        if isinstance(node, SList):
            if node.head == "bind" and len(node.items) > 1 and isinstance(node.items[1], Atom) \
                    and node.items[1].text.startswith("?*"):
                yield node
            stack.extend(node.items)


def _condition_exprs(node):
    """The expressions of a rule's condition ``node``: a ``test`` CE's, and
    those after a ``:`` or ``=`` constraint in its patterns, nested CEs too."""
    stack = [node]
    while stack:
        node = stack.pop()
        if not isinstance(node, SList):
            continue
        if node.head == "test":
            yield from node.items[1:]
            continue
        for i, item in enumerate(node.items):
            prev = node.items[i - 1] if i else None
            if isinstance(item, SList) and isinstance(prev, Atom) and prev.text in (":", "="):
                yield item
            elif isinstance(item, SList):
                stack.append(item)



def engine_allowed_in(conditions: list, functions: Iterable[str]) -> bool:
    """Whether the engine's functions may be called in a rule's
    ``conditions``: only when none of them runs the KB's own code (a
    function or generic of the KB, ``functions``, or what CLIPS calls by
    itself: a message sent, a comparison of ``sort``,
    :func:`~kb.clp.recursion.named_calls`). The load trial's stand-ins answer
    nil where the real function answers something else, so the two resets may
    match other facts, in a ``not`` CE as anywhere, and the KB's code, given
    other values than the trial gave it, may go another way (a deep recursion,
    a long loop). Nor when one of them writes state (an instance's slot, a
    setting, :data:`_STATE_WRITERS`): another rule's condition could read the
    engine's value back."""
    functions = frozenset(functions)
    return not any(_reaches_kb(expr, functions) or _writes_state(expr)
                   for item in conditions for expr in _condition_exprs(item))


def _reaches_kb(node, functions: frozenset[str]) -> bool:
    stack = [node]
    while stack:
        node = stack.pop()
        if isinstance(node, SList):
            head = base_name(node.head) if node.head is not None else None
            if head in functions or named_calls(node):   # the KB's code, or what CLIPS calls
                return True
            stack.extend(node.items)
    return False
