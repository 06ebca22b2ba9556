"""What the fractal commands share: input checks, the initial triangle's area, and when exact
fractions give way to floats.

Decisions stated once
    *Exact while small.*  Iterated maps (escape time, IFS) square or multiply
    denominators at every step; a table cell with 40 decimals helps nobody.
    Values stay exact fractions while each is spelled with at most
    :data:`MAX_PLACES` decimal places (a terminating fraction such as
    0.3708648681640625) or, if it does not terminate (4036/6561), has a
    denominator of at most that many digits; from the first row that would
    exceed it the iteration continues in floating point (about as many
    significant digits), and the trace's notes say from which k.

Examples
--------
>>> from fractions import Fraction
>>> exact_enough(Fraction(1, 4), 3), exact_enough(Fraction(1, 2**17)), places(Fraction(4, 81))
(True, False, 2)
"""

from __future__ import annotations

import math
from fractions import Fraction

from cgkit.core.errors import ParamError
from cgkit.core.exact import EXACT, Number
from cgkit.core.trace import Constant, Expr

MAX_PLACES = 16
"""Most decimal places (or denominator digits) kept exact in iterated maps."""



def places(v: Fraction) -> int:
    """Decimal places of a terminating fraction, else the digits of its denominator."""
    d, twos, fives = v.denominator, 0, 0
    while d % 2 == 0:
        d, twos = d // 2, twos + 1
    while d % 5 == 0:
        d, fives = d // 5, fives + 1
    return max(twos, fives) if d == 1 else len(str(v.denominator))


def exact_enough(*values: Number) -> bool:
    """Are all ``values`` exact and at most :data:`MAX_PLACES` places long?"""
    return all(isinstance(v, int) or (isinstance(v, Fraction) and places(v) <= MAX_PLACES)
               for v in values)


def triangle_area(side: Number, note: str) -> Constant:
    """A₀ = (√3/4)·L², the area of the equilateral triangle of side L.

    The value is a float (√3); for a rational L the derivation also shows it
    exactly, as the notes write it (√3/4 for L = 1).

    Examples
    --------
    >>> a0 = triangle_area(2, "the initial triangle")
    >>> a0.formula, round(a0.value, 6), a0.substituted
    ('(√3/4)·L²', 1.732051, Expr(template='(√3/4)·{L}² = √3', bindings=(('L', 2),)))
    >>> triangle_area(1, "").substituted.template
    '(√3/4)·{L}² = √3/4'
    """
    template = "(√3/4)·{L}²"
    if not isinstance(side, float):  # exact: (L²/4)·√3, a surd
        from cgkit.maths import surds

        template += " = " + surds.text(surds.mul(surds.sqrt(3), Fraction(side) ** 2 / 4))
    return Constant("A0", "A₀", "A_0", "(√3/4)·L²", math.sqrt(3) / 4 * float(side) ** 2,
                    Expr(template, (("L", side),)), note=note)


def check_positive(value: Number, flag: str, what: str = "a positive length") -> None:
    """Refuse a non-positive length, side or scale."""
    if value <= 0:
        raise ParamError(flag, what, EXACT.format(value))


def check_iterations(n: int, flag: str, least: int, most: int) -> None:
    """An iteration count (or order) from ``least`` to ``most``."""
    if not least <= n <= most:
        raise ParamError(flag, f"an integer from {least} to {most}", n)
