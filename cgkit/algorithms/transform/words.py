"""The words of the transformation language: what a spec's operations are read into.

:mod:`cgkit.algorithms.transform.transform_spec` parses a spec with these: an
operation's words read left to right (:class:`Words`, whose errors name the
bad word), numbers, angles and points, and the elementary matrices and
derived quantities they make.

Glossary: *elementary* one basic matrix (T, R, S, Rf, SH); *derived* a
quantity the hand method computes on the way (cos θ, d).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from fractions import Fraction
from typing import NamedTuple

from cgkit.core.errors import ParamError
from cgkit.core.exact import EXACT, Number, parse_number
from cgkit.maths import matrices as mx
from cgkit.maths.surds import Scalar, text


# A named tuple, not a dataclass: a plain record, built once and never changed, and a
# dataclass costs every cold start that imports it its class creation.
class Elementary(NamedTuple):
    """One elementary matrix: what it does, its symbol and its column-vector form."""

    op: str
    name: str
    matrix: mx.Matrix


# A named tuple, not a dataclass: a plain record, built once and never changed, and a
# dataclass costs every cold start that imports it its class creation.
class Derived(NamedTuple):
    """A quantity computed on the way, with the operation it belongs to."""

    item: str
    symbol: str
    formula: str
    value: Scalar | tuple[Scalar, ...]


def num(v: Scalar) -> str:
    """A scalar as symbols and prose spell it (``-4``, ``0.5``, ``-1/3``, ``√2/2``)."""
    return EXACT.format(v) if isinstance(v, int | Fraction | float) else text(v)


def vec(v: Sequence[Scalar]) -> str:
    """``(4, 2)``."""
    return "(" + ", ".join(num(x) for x in v) + ")"


def args(v: Sequence[Scalar]) -> str:
    """``4, 2``: a matrix symbol's arguments."""
    return ", ".join(num(x) for x in v)


class Words:
    """The words of one operation, read left to right; errors name the bad word."""

    def __init__(self, item: str) -> None:
        self.item = item
        self.words = item.split()
        self.i = 0

    def peek(self) -> str | None:
        return self.words[self.i] if self.i < len(self.words) else None

    def take(self, expected: str) -> str:
        word = self.peek()
        if word is None:
            raise ParamError("SPEC", expected, self.item)
        self.i += 1
        return word

    def rest(self, expected: str) -> str:
        joined = "".join(self.words[self.i:])
        if not joined:
            raise ParamError("SPEC", expected, self.item)
        self.i = len(self.words)
        return joined

    def done(self) -> None:
        word = self.peek()
        if word is not None:
            seen = " ".join(self.words[:self.i])
            raise ParamError("SPEC", f"';' or the end after '{seen}'", word)


def number(word: str, expected: str) -> Number:
    """A number, or the error naming ``word``."""
    try:
        return parse_number(word)
    except ValueError:
        raise ParamError("SPEC", expected, word) from None


def angle(word: str) -> Number:
    """An angle in degrees (``30``, ``-45°``)."""
    return number(re.sub(r"(°|deg|degrees)$", "", word),
                   "an angle in degrees after 'rotate', such as 30 or -45")


def vector(word: str, n: int, expected: str) -> tuple[Number, ...]:
    """A point of ``n`` coordinates (``4,2`` or ``(4,2)``)."""
    inner = word[1:-1] if word.startswith("(") and word.endswith(")") else word
    parts = inner.split(",")
    if len(parts) != n:
        raise ParamError("SPEC", expected, word)
    return tuple(number(p, expected) for p in parts)


def names(n: int) -> str:
    """How a point of ``n`` coordinates is written."""
    return "X,Y" if n == 2 else "X,Y,Z"
