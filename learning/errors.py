"""Errors of the learning package.

``DataError`` codes (stable; tests assert them):

LD1xx, readers (``learning.formats``)
    LD101 file missing or unreadable; LD102 a label line was expected;
    LD103 a sample line does not hold 6 integers/numbers; LD104 an example has
    the wrong number of samples; LD105 the file holds no example; LD106 paper
    format: malformed ``attribute = value`` line; LD107 paper format: bad
    number in a feature vector; LD108 paper format: vectors of different
    lengths or a vector not terminated by ``.``; LD109 unknown or undetectable
    format; LD110 inconsistent arrays given to :class:`~learning.dataset.Dataset`;
    LD111 a label or attribute value the domain spec does not know; LD112 no
    such domain spec, or SKIL without one; LD113 bad evaluation option; LD114 a
    class, attribute, value, operation or feature name holding a control or
    invisible character; LD115 a class or attribute name that is no CLIPS symbol,
    so learned rules cannot be written.
LD2xx, example store (``learning.store``)
    LD201 not an example store / unreadable SQLite file; LD202 schema version
    newer than this code knows; LD203 bad example (shape, label, types);
    LD204 no examples for the requested operation, or a store of several
    operations read without one chosen; LD205 a stored example is
    corrupt (its bytes do not fit its shape, or its JSON does not parse); LD206 the
    store's path is a symbolic link or not a regular file (refused, not opened).
"""
from __future__ import annotations

from kb.errors import CellsupError, InputError

__all__ = ["DataError", "NotFittedError"]


class DataError(InputError):
    """Bad training data: a malformed file, a broken store, an unusable example.

    >>> str(DataError("expected 15 samples, got 14", path="lp1.data", line=17, code="LD104"))
    'lp1.data:17: [LD104] expected 15 samples, got 14'
    """


class NotFittedError(CellsupError, ValueError):
    """A learner was asked to predict (or export) before ``fit``.

    Derives from ``ValueError`` as scikit-learn's own ``NotFittedError`` does,
    so code written against scikit-learn catches it.
    """
