"""Exact surds: the cosines of standard angles and the lengths of integer vectors.

A transformation matrix holds ``cos 45° = √2/2``, ``cos θ = √5/5`` for the
line y = 2x + 1, or ``1/√3`` for the axis (1, 1, 1).  Hand methods keep these
exact, and so does cgkit: a :class:`Surd` is a sum ``Σ q·√k`` of rational
multiples of square roots of square-free integers k.  Sums and products of
surds are surds (√a·√b = g·√(ab/g²) with g = gcd(a, b)), so every product of
rotation, scaling and translation matrices stays exact.

Decisions stated once
    *Scalars* are ``int``, ``Fraction``, ``float`` or :class:`Surd`; a surd
    whose irrational part vanishes is returned as its rational value, so
    ``√2·√2`` is the integer 2 and ``rotate 30`` three times equals
    ``rotate 90`` entry for entry.
    *Exact angles* are the multiples of 15° (cos 15° = (√2+√6)/4); any other
    angle is evaluated in floating point, and a float anywhere makes a result
    a float.  Square roots of rationals are exact when the numerator times
    the denominator is below 10¹⁵ (beyond it, floats).
    *Division* by a rational or by one term q·√k is exact; cgkit never needs
    to divide by a sum of surds (that gives a float).
    *Text* (what a trace holds and JSON carries) puts the terms over a common
    denominator, rational part first, radicands ascending: ``√2/2``,
    ``-√3/2``, ``2√5/5``, ``(√2+√6)/4``, ``(1+2√3)/2``.

Glossary: *radicand* k, the square-free integer under √; *term* (k, q), the
summand q·√k (k = 1 is the rational part).

Examples
--------
>>> c = cos_deg(30)
>>> text(c), text(mul(c, c)), text(sqrt(Fraction(1, 5)))
('√3/2', '3/4', '√5/5')
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import TypeAlias

from cgkit.core.exact import Number, normalize


@dataclass(frozen=True, slots=True)
class Surd:
    """``Σ q·√k`` with at least one irrational term; terms sorted by radicand, none zero."""

    terms: tuple[tuple[int, Fraction], ...]

    def __float__(self) -> float:
        return math.fsum(float(q) * math.sqrt(k) for k, q in self.terms)


Scalar: TypeAlias = int | Fraction | float | Surd
"""A matrix entry: exact rational, exact surd or (for other angles) float."""

_MAX_RADICAND = 10**15


def _make(terms: dict[int, Fraction]) -> Scalar:
    kept = tuple(sorted((k, q) for k, q in terms.items() if q))
    if not kept:
        return 0
    if kept[0][0] == 1 and len(kept) == 1:
        return normalize(kept[0][1])
    return Surd(kept)


def _terms(a: int | Fraction | Surd) -> dict[int, Fraction]:
    return dict(a.terms) if isinstance(a, Surd) else {1: Fraction(a)}


def add(a: Scalar, b: Scalar) -> Scalar:
    """``a + b``.

    Examples
    --------
    >>> text(add(Fraction(1, 2), sqrt(3)))
    '(1+2√3)/2'
    """
    if isinstance(a, float) or isinstance(b, float):
        return float(a) + float(b)
    # Fast paths, the same values as the general sum below: a matrix product adds many
    # integers and zeros (cold start of ``transform 3d``).
    if not isinstance(a, Surd) and not isinstance(b, Surd):
        if type(a) is int and type(b) is int:
            return a + b
        return normalize(Fraction(a) + Fraction(b))
    if not isinstance(a, Surd) and not a:
        return b
    if not isinstance(b, Surd) and not b:
        return a
    out = _terms(a)
    for k, q in _terms(b).items():
        out[k] = out.get(k, Fraction(0)) + q
    return _make(out)


def neg(a: Scalar) -> Scalar:
    """``-a``."""
    if isinstance(a, Surd):
        return Surd(tuple((k, -q) for k, q in a.terms))
    return -a


def sub(a: Scalar, b: Scalar) -> Scalar:
    """``a - b``."""
    return add(a, neg(b))


def mul(a: Scalar, b: Scalar) -> Scalar:
    """``a·b``: √a·√b = g·√(ab/g²) with g = gcd(a, b).

    Examples
    --------
    >>> mul(sqrt(6), sqrt(2)) == mul(2, sqrt(3))
    True
    """
    if isinstance(a, float) or isinstance(b, float):
        return float(a) * float(b)
    if not isinstance(a, Surd) and not isinstance(b, Surd):
        if type(a) is int and type(b) is int:
            return a * b
        return normalize(Fraction(a) * Fraction(b))
    if not isinstance(a, Surd) or not isinstance(b, Surd):
        # A rational times a surd scales its terms: still sorted, square-free and
        # non-zero, the same surd the general product makes.
        s, r = (a, b) if isinstance(a, Surd) else (b, a)
        assert isinstance(s, Surd) and not isinstance(r, (Surd, float))
        if not r:
            return 0
        f = r if type(r) is Fraction else Fraction(r)
        return Surd(tuple((k, q * f) for k, q in s.terms))
    out: dict[int, Fraction] = {}
    for k1, q1 in _terms(a).items():
        for k2, q2 in _terms(b).items():
            g = math.gcd(k1, k2)
            k = (k1 // g) * (k2 // g)
            out[k] = out.get(k, Fraction(0)) + q1 * q2 * g
    return _make(out)


def div(a: Scalar, b: Scalar) -> Scalar:
    """``a / b``, exact when b is rational or a single term q·√k.

    Examples
    --------
    >>> text(div(1, sqrt(3)))
    '√3/3'
    """
    if isinstance(b, Surd) and len(b.terms) == 1:
        k, q = b.terms[0]
        return mul(a, Surd(((k, 1 / (q * k)),)))  # 1/(q√k) = √k/(qk)
    if isinstance(b, Surd) or isinstance(a, float) or isinstance(b, float):
        return float(a) / float(b)
    if b == 0:
        raise ZeroDivisionError("division by zero")
    return mul(a, 1 / Fraction(b))


def _square_free(n: int) -> tuple[int, int] | None:
    """``(s, k)`` with n = s²·k and k square-free, or None when n is too large to factor."""
    if n > _MAX_RADICAND:
        return None
    s, k, p = 1, 1, 2
    while p * p * p <= n:
        e = 0
        while n % p == 0:
            n //= p
            e += 1
        s *= p ** (e // 2)
        k *= p ** (e % 2)
        p += 1 if p == 2 else 2
    # What is left has no prime factor <= its cube root: it is 1, p, pq or p².
    r = math.isqrt(n)
    if r * r == n:
        return s * r, k
    return s, k * n


def sqrt(v: Number) -> Scalar:
    """√v for v >= 0: exact for rationals (√(n/d) = √(nd)/d), else a float.

    Examples
    --------
    >>> sqrt(8), text(sqrt(8)), sqrt(Fraction(9, 4))
    (Surd(terms=((2, Fraction(2, 1)),)), '2√2', Fraction(3, 2))
    """
    if v < 0:
        raise ValueError(f"square root of {v}")
    if isinstance(v, float):
        return math.sqrt(v)
    f = Fraction(v)
    split = _square_free(f.numerator * f.denominator)
    if split is None:
        return math.sqrt(f)
    s, k = split
    return _make({k: Fraction(s, f.denominator)})


_COS15: tuple[Scalar, ...] = (
    1,
    _make({2: Fraction(1, 4), 6: Fraction(1, 4)}),
    _make({3: Fraction(1, 2)}),
    _make({2: Fraction(1, 2)}),
    Fraction(1, 2),
    _make({2: Fraction(-1, 4), 6: Fraction(1, 4)}),
    0,
)
"""cos 0°, 15°, ..., 90°."""


def cos_deg(theta: Number) -> Scalar:
    """cos θ for θ in degrees: exact for multiples of 15°, else a float.

    Examples
    --------
    >>> text(cos_deg(135)), cos_deg(-240), cos_deg(90)
    ('-√2/2', Fraction(-1, 2), 0)
    """
    if isinstance(theta, float) or Fraction(theta) % 15:
        c = math.cos(math.radians(theta))
        return 0.0 if c == 0 else c
    n = int(Fraction(theta) / 15) % 24  # the angle as n·15° in [0°, 360°)
    if n > 12:
        n = 24 - n  # cos(360° − x) = cos x
    return _COS15[n] if n <= 6 else neg(_COS15[12 - n])  # cos(180° − x) = −cos x


def sin_deg(theta: Number) -> Scalar:
    """sin θ = cos(90° − θ).

    Examples
    --------
    >>> text(sin_deg(60)), sin_deg(-90)
    ('√3/2', -1)
    """
    if isinstance(theta, float):
        s = math.sin(math.radians(theta))
        return 0.0 if s == 0 else s
    return cos_deg(90 - theta)


def is_exact(a: Scalar) -> bool:
    """Is ``a`` exact (not a float)?"""
    return not isinstance(a, float)


def shown(a: Scalar) -> Number | str:
    """What a trace holds: a rational or float as it is, a surd as its :func:`text`."""
    return text(a) if isinstance(a, Surd) else a


def text(a: Scalar) -> str:
    """Exact text of a scalar (see the module docstring for the form).

    Examples
    --------
    >>> text(sqrt(Fraction(2, 3))), text(neg(cos_deg(15))), text(Fraction(-3, 4))
    ('√6/3', '(-√2-√6)/4', '-3/4')
    """
    if not isinstance(a, Surd):
        return str(a) if not isinstance(a, Fraction) else str(normalize(a))
    den = math.lcm(*(q.denominator for _, q in a.terms))
    parts = []
    for i, (k, q) in enumerate(a.terms):
        c = int(q * den)
        sign = "-" if c < 0 else ("+" if i else "")
        magnitude = str(abs(c)) if k == 1 or abs(c) != 1 else ""
        parts.append(sign + magnitude + (f"√{k}" if k != 1 else ""))
    num = "".join(parts)
    if den == 1:
        return num
    return f"{num}/{den}" if len(parts) == 1 else f"({num})/{den}"
