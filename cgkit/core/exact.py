"""Exact numbers: the value type of every trace, and how views spell it.

Hand methods in this course are exact (integers, halves, quarters), so traces
hold ``int`` and :class:`fractions.Fraction`; ``float`` appears only where a
convention deliberately simulates floating-point code.  Turning a value into
text is a view concern, decided by a :class:`NumberStyle`.

JSON encoding (the ``cgkit.trace/1`` contract): integers are JSON integers,
non-integer fractions are strings ``"n/d"`` (``"-35/4"``; read them back with
``fractions.Fraction``), floats are JSON numbers.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from fractions import Fraction
from typing import NamedTuple, TypeAlias

Number: TypeAlias = int | Fraction | float
"""A scalar value held in a trace."""


def normalize(v: Number) -> Number:
    """Return ``v`` as an ``int`` when it is an integral fraction.

    Examples
    --------
    >>> normalize(Fraction(6, 3)), normalize(Fraction(5, 2))
    (2, Fraction(5, 2))
    """
    if isinstance(v, Fraction) and v.denominator == 1:
        return int(v.numerator)
    return v


def _terminating(f: Fraction) -> bool:
    d = f.denominator
    for p in (2, 5):
        while d % p == 0:
            d //= p
    return d == 1


class NumberStyle(NamedTuple):
    """How a view spells numbers.

    ``mode`` is ``"exact"`` (integers; terminating fractions as exact decimals,
    others as ``n/d``), ``"fractions"`` (always ``n/d``) or ``"decimal"``
    (rounded to ``precision`` places).  A float (an irrational value the
    algorithm could not keep exact) is never spelled with its 16 digits: in
    every mode it has at most ``precision`` places (``0.8660``), or its own
    shorter spelling (``0.5``); :data:`FLOAT_NOTE` says so under a view.
    """

    mode: str = "exact"
    precision: int = 4
    unicode_minus: bool = False

    def format(self, v: Number | None) -> str:
        """Spell one value.

        Examples
        --------
        >>> s = NumberStyle()
        >>> s.format(Fraction(5, 2)), s.format(Fraction(-1, 3)), s.format(7)
        ('2.5', '-1/3', '7')
        >>> NumberStyle("fractions").format(Fraction(5, 2))
        '5/2'
        >>> NumberStyle("decimal", 3).format(Fraction(1, 3))
        '0.333'
        """
        if v is None:
            return ""
        text = self._plain(v)
        if self.unicode_minus:
            text = text.replace("-", "\u2212")
        return text

    def _plain(self, v: Number) -> str:
        if isinstance(v, bool):
            return str(v)
        if isinstance(v, int):
            return str(v)
        if isinstance(v, float):
            if not math.isfinite(v):
                return str(v)
            if "e" in repr(v):
                return f"{v:.{self.precision}g}"  # 1.5e-10, not 0.0000
            if self.mode == "decimal" or len(repr(v).partition(".")[2]) > self.precision:
                return f"{v:.{self.precision}f}"
            return repr(v)
        if v.denominator == 1:
            return str(v.numerator)
        if self.mode == "fractions":
            return f"{v.numerator}/{v.denominator}"
        if self.mode == "decimal":
            if v and abs(v) < Fraction(1, 10**self.precision):
                return f"{float(v):.{max(self.precision - 1, 0)}e}"  # 1/18432000 → 5.425e-08
            return _decimal(round(v, self.precision), self.precision)
        if _terminating(v):
            # Exact: a terminating fraction has a finite decimal expansion.
            digits = 0
            while (v * 10**digits).denominator != 1:
                digits += 1
            return _decimal(v, digits)
        return f"{v.numerator}/{v.denominator}"


EXACT = NumberStyle()
"""The exact spelling the algorithms' titles and notes use (``2.5``, ``-1/3``)."""


def spell_number(v: Number | None) -> str:
    """One value as a title or note writes it, exactly (:data:`EXACT`).

    Examples
    --------
    >>> spell_number(Fraction(5, 2)), spell_number(Fraction(-1, 3)), spell_number(None)
    ('2.5', '-1/3', '')
    """
    return EXACT.format(v)


def spell_point(p: Sequence[Number]) -> str:
    """A point as a title or note writes it, each coordinate exactly.

    Examples
    --------
    >>> spell_point((Fraction(5, 2), Fraction(-1, 3))), spell_point((1, 2, 3))
    ('(2.5, -1/3)', '(1, 2, 3)')
    """
    return "(" + ", ".join(EXACT.format(c) for c in p) + ")"


FLOAT_NOTE = "Values that are not exact (floats) are rounded to {places} decimal places."
"""The note a view prints when it rounded a float."""


def rounds(v: object, style: NumberStyle) -> bool:
    """Whether ``style`` shows float ``v`` (or one inside a tuple or list) rounded.

    Examples
    --------
    >>> rounds(0.8660254037844386, NumberStyle()), rounds((0.5, 1), NumberStyle())
    (True, False)
    """
    if isinstance(v, float):
        return (math.isfinite(v) and "e" not in repr(v)
                and len(repr(v).partition(".")[2]) > style.precision)
    if isinstance(v, tuple | list):
        return any(rounds(x, style) for x in v)
    return False


def _decimal(v: Fraction, digits: int) -> str:
    """Exact decimal text of ``v``, which has at most ``digits`` decimals."""
    scaled = abs(v.numerator * 10**digits // v.denominator)
    sign = "-" if v < 0 else ""
    if digits == 0:
        return f"{sign}{scaled}"
    whole, frac = divmod(scaled, 10**digits)
    return f"{sign}{whole}.{frac:0{digits}d}"


def to_json(v: object) -> object:
    """Encode a trace value (possibly nested) for JSON.

    Examples
    --------
    >>> to_json({"p": Fraction(-35, 4), "xy": (3, 4)})
    {'p': '-35/4', 'xy': [3, 4]}
    """
    if isinstance(v, Fraction):
        return int(v.numerator) if v.denominator == 1 else f"{v.numerator}/{v.denominator}"
    if isinstance(v, dict):
        return {str(k): to_json(x) for k, x in v.items()}
    if isinstance(v, list | tuple):
        return [to_json(x) for x in v]
    return v


_EXPONENT = re.compile(r"^[^e]*e[+-]?\d{1,3}$")


MAX_MAGNITUDE = 10**15
"""Largest magnitude a typed number may have (a transfer rate in bit/s is far below it)."""


def parse_number(text: str) -> Number:
    """Read an exact number as people write it: ``7``, ``-2.5``, ``-35/4``, ``−3``, ``1e-3``.

    Raises ``ValueError`` for anything else (including NaN, infinities and
    magnitudes above :data:`MAX_MAGNITUDE`).

    Examples
    --------
    >>> parse_number("−35/4"), parse_number("2.5"), parse_number("12")
    (Fraction(-35, 4), Fraction(5, 2), 12)
    """
    s = text.strip().replace("\u2212", "-").replace("\u2013", "-")
    if not s or len(s) > 64:
        raise ValueError(f"not a number: {text!r}")
    low = s.lower()
    # Exponents as programs print them (1.1e-16), but short: 1e99999999 is no table value.
    if any(bad in low for bad in ("nan", "inf", "_")) or (
            "e" in low and not _EXPONENT.search(low)):
        raise ValueError(f"not a number: {text!r}")
    try:
        value = Fraction(s)
    except ZeroDivisionError:
        raise ValueError(f"not a number: {text!r} divides by zero") from None
    if abs(value) > MAX_MAGNITUDE:
        # 1e999 is exact as a Fraction, but no table value, and float views would overflow
        raise ValueError(f"not a number of magnitude at most 1e15: {text!r}")
    return normalize(value)
