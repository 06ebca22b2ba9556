"""Exact cosines and sines for the projections: a + b·√n where the angle allows it.

cos φ and sin φ are exact (int or Fraction) when they are rational:
multiples of 90°, and the halves at 30° and 60°.  The irrational ones at
multiples of 30° and 45° are q·√2 or q·√3 (:class:`Surd`); other angles are
floats from math.cos.

Glossary: φ an angle in degrees; a + b·√n a :class:`Surd`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

from cgkit.core.exact import Number, NumberStyle, normalize

_TEXT = NumberStyle("fractions", unicode_minus=True)


@dataclass(frozen=True, slots=True)
class Surd:
    """a + b·√n with rational a, b and n in {1, 2, 3}: an exact cos/sin, or a coordinate.

    Examples
    --------
    >>> c, s = exact_cos_sin(45)
    >>> str(c), str(c.times(2).plus(1)), str(s.times(Fraction(-1, 2)))
    ('√2/2', '1 + √2', '−√2/4')
    """

    a: Fraction
    b: Fraction = Fraction(0)
    n: int = 1

    @staticmethod
    def of(a: Number, b: Number = 0, n: int = 1) -> Surd:
        """Normalised: √1 is folded into the rational part."""
        if n == 1:
            return Surd(Fraction(a) + Fraction(b))
        return Surd(Fraction(a), Fraction(b), n)

    def times(self, q: Number) -> Surd:
        """q·(a + b√n) for a rational q."""
        return Surd.of(self.a * Fraction(q), self.b * Fraction(q), self.n)

    def plus(self, q: Number) -> Surd:
        """(a + q) + b√n for a rational q."""
        return Surd.of(self.a + Fraction(q), self.b, self.n)

    @property
    def rational(self) -> bool:
        """Is the value rational (no √ term)?"""
        return self.b == 0

    def value(self) -> Number:
        """The exact value if rational, else the float q·math.sqrt(n) (+ a)."""
        if self.rational:
            return normalize(self.a)
        root = float(self.b) * math.sqrt(self.n)
        return root if self.a == 0 else float(self.a) + root

    def __str__(self) -> str:
        terms = [_TEXT.format(normalize(self.a))] if self.a or self.rational else []
        if not self.rational:
            p, q = abs(self.b.numerator), self.b.denominator
            root = ("" if p == 1 else str(p)) + f"√{self.n}" + ("" if q == 1 else f"/{q}")
            sign = "−" if self.b < 0 else ("+" if terms else "")
            terms.append(f"{sign} {root}" if terms else f"{sign}{root}")
        return " ".join(terms)


_FIRST_QUADRANT: dict[int, tuple[tuple[Fraction, int], tuple[Fraction, int]]] = {
    0: ((Fraction(1), 1), (Fraction(0), 1)),
    30: ((Fraction(1, 2), 3), (Fraction(1, 2), 1)),
    45: ((Fraction(1, 2), 2), (Fraction(1, 2), 2)),
    60: ((Fraction(1, 2), 1), (Fraction(1, 2), 3)),
    90: ((Fraction(0), 1), (Fraction(1), 1)),
}


def exact_cos_sin(degrees: Number) -> tuple[Surd, Surd] | None:
    """cos and sin of a multiple of 30° or 45°, exactly; None for other angles.

    Examples
    --------
    >>> [str(v) for v in exact_cos_sin(150)]
    ['−√3/2', '1/2']
    >>> exact_cos_sin(20) is None
    True
    """
    if isinstance(degrees, float):
        return None
    t = Fraction(degrees) % 360
    if t.denominator != 1:
        return None
    d = int(t)
    # Reference angle in the first quadrant and the signs of cos and sin there.
    ref, sc, ss = ((d, 1, 1) if d <= 90 else (180 - d, -1, 1) if d <= 180
                   else (d - 180, -1, -1) if d <= 270 else (360 - d, 1, -1))
    if ref not in _FIRST_QUADRANT:
        return None
    (cb, cn), (sb, sn) = _FIRST_QUADRANT[ref]
    return Surd.of(0, sc * cb, cn), Surd.of(0, ss * sb, sn)


Real = Surd | float
"""An exact cos/sin (a :class:`Surd`) or a float one."""


def cos_sin(degrees: Number) -> tuple[Real, Real]:
    """cos and sin: exact :class:`Surd` values where known, else floats."""
    known = exact_cos_sin(degrees)
    if known is not None:
        return known
    r = math.radians(float(degrees))
    return math.cos(r), math.sin(r)


def real_value(r: Real) -> Number:
    """The number a trace holds for ``r``."""
    return r.value() if isinstance(r, Surd) else r
