"""YAML for the formats that check their mapping keys themselves: plans, operator answers and campaign mix files.

:func:`kb.yamlio.parse_yaml` refuses a repeated key as a syntax-level error
(``<prefix>04``). A plan or an answers file reports a repeated key in its own
words instead (``PL102``, ``OP104``), next to the file's other problems, and
calls a key that is a number or a list by its name. :func:`parse_yaml_pairs`
reads such a file into the same :class:`~kb.yamlio.Node` tree, with every
mapping keeping all its keys, in file order, in :attr:`~kb.yamlio.Node.pairs`;
the diagnostics are then recorded in a :class:`~kb.yamlio.Checker` like every
other reader's.
"""
from __future__ import annotations

import os

import yaml

from .errors import InputError
from .yamlio import Node, _check_size, _scalar_value

__all__ = ["parse_yaml_pairs", "TaggedScalar"]


class TaggedScalar(Node):
    """A scalar read by :func:`parse_yaml_pairs`, with PyYAML's ``tag`` (``tag:yaml.org,2002:str`` ...)
    and ``style`` (``None`` plain, ``'``/``"`` quoted, ``|``/``>`` block), for a format that tells
    ``"0.5"`` (text) from ``0.5``."""

    __slots__ = ("tag", "style")


def parse_yaml_pairs(text: str, path: str | os.PathLike, *, code: str, error: type[InputError]) -> Node | None:
    """Parse YAML ``text`` for a format that checks its mapping keys itself (plans, answers files).

    Unlike :func:`kb.yamlio.parse_yaml`, a repeated key, a key that is a number or a list,
    and a merge key (``<<``) are not errors here: every mapping keeps all its
    keys in :attr:`~kb.yamlio.Node.pairs`, for the format to report in its own words. The
    syntax errors are PyYAML's own parser's (``code``, the problem's line), and
    the document limits are those of :func:`kb.yamlio.parse_yaml`. ``None`` for an empty document.

    >>> doc = parse_yaml_pairs("id: a\\nid: b\\n1: c\\n", "p.yaml", code="PL100", error=InputError)
    >>> [(k.scalar, v.scalar, k.line) for k, v in doc.pairs]
    [('id', 'a', 1), ('id', 'b', 2), (1, 'c', 3)]
    """
    spath = str(path)
    try:
        root = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
        problem = getattr(exc, "problem", None) or str(exc)
        raise error(f"YAML syntax error: {problem}", path=spath, line=mark.line + 1 if mark is not None else None,
                    code=code) from None
    except RecursionError:  # PyYAML's composer recurses once per nesting level
        raise error("YAML nested too deeply", path=spath, line=None, code=code) from None
    if root is None:
        return None
    _check_size(root, spath, code[:-2], error)
    return _wrap_pairs(root, spath)


def _wrap_pairs(node: yaml.Node, path: str) -> Node:
    line = node.start_mark.line + 1
    if isinstance(node, yaml.ScalarNode):
        scalar = TaggedScalar("scalar", _scalar_value(node), path, line, text=node.value)
        scalar.tag, scalar.style = node.tag, node.style
        return scalar
    if isinstance(node, yaml.SequenceNode):
        return Node("sequence", [_wrap_pairs(n, path) for n in node.value], path, line)
    pairs = [(_wrap_pairs(k, path), _wrap_pairs(v, path)) for k, v in node.value]
    value: dict[str, Node] = {}
    key_lines: dict[str, int] = {}
    for k, v in pairs:
        if k.is_scalar and k.text not in value:
            value[k.text], key_lines[k.text] = v, k.line
    return Node("mapping", value, path, line, key_lines=key_lines, pairs=pairs)
