"""3-D vectors for lighting and texturing: exact where no square root is irrational.

Decisions stated once
    *Exactness.*  Components are ``int`` or ``Fraction`` as given.  A length
    √(v·v) is exact when v·v is the square of a rational (|(1, 2, 2)| = 3,
    |(3/5, 0, 4/5)| = 1); otherwise it is a float, and so is everything
    computed from it (Python turns Fraction·float into float).  The exact
    surd (``√3``, ``2√2``) is kept beside the decimal for the worksheet.
    *Words.*  A vector is written ``X,Y,Z`` (parentheses allowed), as
    :func:`~cgkit.core.kinds.parse_point3` reads it: components as
    :func:`~cgkit.core.exact.parse_number` reads them (``1/3``, ``0.6``).

Glossary: v·w dot product; |v| length; v̂ = v/|v| the unit vector.

Examples
--------
>>> unit((1, 2, 2))
(Fraction(1, 3), Fraction(2, 3), Fraction(2, 3))
>>> length((1, 1, 0))
1.4142135623730951
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Sequence
from fractions import Fraction

from cgkit.core.exact import Number, normalize, parse_number
from cgkit.core.kinds import Kind, one_of, parse_point3

Vec = tuple[Number, Number, Number]


def vec(*xs: Number) -> Vec:
    """Three components, each normalised (integral fractions become ``int``)."""
    a, b, c = (x if isinstance(x, float) else normalize(Fraction(x)) for x in xs)
    return a, b, c


def add(a: Sequence[Number], b: Sequence[Number]) -> Vec:
    """a + b."""
    return vec(*(x + y for x, y in zip(a, b, strict=True)))


def sub(a: Sequence[Number], b: Sequence[Number]) -> Vec:
    """a − b."""
    return vec(*(x - y for x, y in zip(a, b, strict=True)))


def scale(s: Number, a: Sequence[Number]) -> Vec:
    """s·a."""
    return vec(*(s * x for x in a))


def dot(a: Sequence[Number], b: Sequence[Number]) -> Number:
    """a·b = a_x b_x + a_y b_y + a_z b_z.

    Examples
    --------
    >>> dot((1, 2, 3), (Fraction(1, 2), 0, -1))
    Fraction(-5, 2)
    """
    s = sum((x * y for x, y in zip(a, b, strict=True)), start=Fraction(0))
    return s if isinstance(s, float) else normalize(s)


def div(a: Number, b: Number) -> Number:
    """a / b, exact unless either is a float.

    Examples
    --------
    >>> div(3, 4), div(1, 2.0)
    (Fraction(3, 4), 0.5)
    """
    if isinstance(a, float) or isinstance(b, float):
        return a / b
    return normalize(Fraction(a) / Fraction(b))


def exact_sqrt(q: Number) -> Number:
    """√q: a Fraction when q is the square of a rational, else a float.

    Examples
    --------
    >>> exact_sqrt(Fraction(9, 4)), exact_sqrt(2)
    (Fraction(3, 2), 1.4142135623730951)
    """
    if isinstance(q, float):
        return math.sqrt(q)
    f = Fraction(q)
    n, d = math.isqrt(f.numerator), math.isqrt(f.denominator)
    if n * n == f.numerator and d * d == f.denominator:
        return normalize(Fraction(n, d))
    return math.sqrt(f)


def surd_text(q: Number) -> str:
    """The exact text of √q (``√3``, ``2√2``, ``3/2``); a float's square root as a decimal.

    Examples
    --------
    >>> surd_text(8), surd_text(Fraction(1, 3)), surd_text(9)
    ('2√2', '√3/3', '3')
    """
    if isinstance(q, float):
        return repr(math.sqrt(q))
    # Imported here: most users of this module (every 2-D and 3-D point kind) never write a
    # surd, and importing cgkit.maths.surds costs a cold start its Surd class.
    from cgkit.maths import surds

    return surds.text(surds.sqrt(q))


def length(v: Sequence[Number]) -> Number:
    """|v| = √(v·v), exact when possible."""
    return exact_sqrt(dot(v, v))


def unit(v: Sequence[Number]) -> Vec:
    """v̂ = v / |v| (v must not be zero)."""
    n = length(v)
    return vec(*(div(x, n) for x in v))


def is_exact(v: Sequence[Number] | Number) -> bool:
    """No float anywhere in ``v``."""
    if isinstance(v, tuple | list):
        return all(is_exact(x) for x in v)
    return not isinstance(v, float)


def choice(name: str, names: tuple[str, ...]) -> Kind:
    """A kind accepting one of ``names`` (a model choice such as ``phong`` or ``blinn``)."""
    return Kind(name, "|".join(names).upper(), "one of " + ", ".join(names), one_of(names))


def numbers(count: int, what: str) -> Kind:
    """A kind for ``count`` exact numbers separated by commas or spaces (``0.2,0.6,1``)."""
    def parse(text: str) -> tuple[Number, ...]:
        parts = [p for p in re.split(r"[\s,]+", text.strip().strip("()")) if p]
        if len(parts) != count:
            raise ValueError(text)
        return tuple(parse_number(p) for p in parts)

    return Kind(f"numbers{count}", ",".join(["V"] * count), what, parse)


VEC3 = Kind("vec3", "X,Y,Z", "a 3-D vector X,Y,Z such as 0,0,1 or 0.6,0,4/5", parse_point3)


def words(parse: Callable[[str], object], lo: int, hi: int) -> Callable[[str], tuple[object, ...]]:
    """A parser of ``lo``..``hi`` space-separated words, each read by ``parse``."""
    def read(text: str) -> tuple[object, ...]:
        items = text.split()
        if not lo <= len(items) <= hi:
            raise ValueError(text)
        return tuple(parse(w) for w in items)

    return read
