"""Numbers as students write them, and when a hand-rounded decimal is accepted.

Decisions
    *Spellings.*  ``−`` (U+2212) and ``–`` are minus signs; a trailing ``°``
    (or ``deg``) is dropped, so degrees read with or without it; thousands
    separators are dropped (``1,024``, ``1 024`` with a thin or no-break
    space, ``1_024`` is not one); mixed numbers (``2 1/2``, ``-2 1/2``,
    ``2½``) are exact.  Surds (``3√3/2``, ``3*sqrt(3)/2``, ``1.5√3``,
    ``√2/2``) are irrational: they read as a :class:`Surd`, a float that
    remembers its text, compared like any float.
    *A decimal remembers how it was written* (:class:`Written`: places and
    significant digits), so a hand-rounded value can be judged.
    *Rounded decimals are accepted* when they are the reference rounded to
    the places written -- ``|written − reference| ≤ ½·10⁻ᵈ`` for d places --
    and d is at least :attr:`Rules.places` (2 by default, a question's
    ``places``); for a float reference (an irrational value) two significant
    digits also do.  A question's ``tolerance`` accepts any value that close.
    Truncating (``0.3678`` for 0.36787944…) is not rounding.
    *The rules in force* are a context variable (:func:`rules`), set once per
    check: cells are compared deep inside points, matrices and formulas, and
    threading a parameter through every comparison would touch all of them.
"""

from __future__ import annotations

import contextlib
import contextvars
import math
import re
from collections.abc import Iterator
from fractions import Fraction
from typing import Any, NamedTuple

from cgkit.core.exact import Number, NumberStyle, parse_number

PRINTED_PLACES = 4
"""Decimal places a decimal view prints by default (``NumberStyle().precision``)."""

DEFAULT_PLACES = 2
"""Fewest decimal places a rounded decimal needs, unless a question says otherwise."""


class Rules(NamedTuple):
    """How close a written number must be: ``places`` at least, or within ``tolerance``."""

    places: int = DEFAULT_PLACES
    tolerance: Fraction | None = None


_DEFAULT = Rules()
_RULES: contextvars.ContextVar[Rules | None] = contextvars.ContextVar("cgkit_check_rules",
                                                                      default=None)


@contextlib.contextmanager
def rules(places: int = DEFAULT_PLACES, tolerance: Fraction | None = None) -> Iterator[Rules]:
    """Compare numbers under these rules inside the ``with`` block.

    Examples
    --------
    >>> with rules(places=4):
    ...     rounded_note(Written.read("0.33"), Fraction(1, 3)) is None
    True
    >>> rounded_note(Written.read("0.33"), Fraction(1, 3))
    'accepted as rounded to 2 decimal places'
    """
    rule = Rules(places, tolerance)
    token = _RULES.set(rule)
    try:
        yield rule
    finally:
        _RULES.reset(token)


def current() -> Rules:
    """The rules in force.

    Examples
    --------
    >>> current().places
    2
    >>> with rules(places=3):
    ...     current().places
    3
    """
    return _RULES.get() or _DEFAULT


_DECIMAL = re.compile(r"[+-]?(\d*)(?:\.(\d*))?(?:e([+-]?\d+))?")
_THOUSANDS = re.compile(r"[+-]?\d{1,3}(?:([,\u2009\u202f\u00a0 ])\d{3})(?:\1\d{3})*(?:\.\d+)?")
_MIXED = re.compile(r"([+-]?)(\d+)\s+(\d+)/(\d+)")
_VULGAR = {"½": Fraction(1, 2), "⅓": Fraction(1, 3), "⅔": Fraction(2, 3), "¼": Fraction(1, 4),
           "¾": Fraction(3, 4), "⅕": Fraction(1, 5), "⅛": Fraction(1, 8), "⅜": Fraction(3, 8),
           "⅝": Fraction(5, 8), "⅞": Fraction(7, 8), "⅙": Fraction(1, 6), "⅚": Fraction(5, 6)}


def canonical(text: str) -> str:
    """A number's text with minus signs, degrees and thousands separators made plain.

    Examples
    --------
    >>> [canonical(t) for t in ("−3", "45°", "30 deg", "1,024", "1 000 000", "2,5")]
    ['-3', '45', '30', '1024', '1000000', '2,5']
    """
    s = text.strip().replace("\u2212", "-").replace("\u2013", "-")
    s = re.sub(r"\s*(?:°|deg|degrees)$", "", s)
    if _THOUSANDS.fullmatch(s):
        s = re.sub(r"[,\u2009\u202f\u00a0 ]", "", s)
    return s


def mixed(text: str) -> Fraction | None:
    """A mixed number's exact value (``2 1/2``, ``-2 1/2``, ``2½``), else None.

    Examples
    --------
    >>> mixed("2 1/2"), mixed("-1 3/4"), mixed("2½"), mixed("5/2") is None
    (Fraction(5, 2), Fraction(-7, 4), Fraction(5, 2), True)
    """
    s = canonical(text)
    if s[-1:] in _VULGAR and re.fullmatch(r"[+-]?\d*", s[:-1]):
        sign = -1 if s.startswith("-") else 1
        whole = int(s[:-1].lstrip("+-") or 0)
        return sign * (whole + _VULGAR[s[-1]])
    m = _MIXED.fullmatch(s)
    if m is None or int(m[4]) == 0 or len(s) > 40:
        return None
    value = int(m[2]) + Fraction(int(m[3]), int(m[4]))
    return -value if m[1] == "-" else value


class Written(Fraction):
    """An exact decimal with the precision it was written with.

    ``places`` is the number of decimal places written (``0.3679`` has 4,
    ``3.2e-3`` has 4, ``1.2e3`` has -2); ``significant`` counts the digits
    from the first nonzero one (written trailing zeros count).  Arithmetic
    gives plain fractions.

    Examples
    --------
    >>> w = Written.read("0.36790")
    >>> w, w.places, w.significant, str(w)
    (Written(3679, 10000), 5, 5, '0.36790')
    >>> w + 1
    Fraction(13679, 10000)
    """

    __slots__ = ("places", "significant")
    places: int
    significant: int

    def __str__(self) -> str:
        """The decimal with the places written (``0.70710``), for feedback."""
        if self.places <= 0:
            return NumberStyle().format(Fraction(self))
        return NumberStyle("decimal", self.places).format(Fraction(self))

    @classmethod
    def read(cls, text: str) -> Number:
        """A number as written: a :class:`Written` for decimals, else an exact number.

        Raises ``ValueError`` for anything that is not a number (a surd is
        read by :func:`surd`).

        Examples
        --------
        >>> Written.read("2.50").places, Written.read("−3"), Written.read("-35/4")
        (2, -3, Fraction(-35, 4))
        >>> Written.read("1,024.5").places, Written.read("2 1/4"), Written.read("30°")
        (1, Fraction(9, 4), 30)

        A percentage is its hundredth, two more places than written:

        >>> Written.read("50%"), Written.read("28.125 %").places
        (Written(1, 2), 5)
        """
        s = canonical(text)
        if s.endswith("%") and len(s) > 1:
            return cls._percent(s[:-1].rstrip())
        whole = mixed(s)
        if whole is not None:
            return whole.numerator if whole.denominator == 1 else whole
        value = parse_number(s)
        s = s.lower()
        m = _DECIMAL.fullmatch(s)
        if m is None or ("." not in s and "e" not in s) or isinstance(value, float):
            return value
        digits, frac, exp = m[1], m[2] or "", int(m[3] or 0)
        w = cls(value)
        w.places = len(frac) - exp
        w.significant = len((digits + frac).lstrip("0"))
        return w


    @classmethod
    def _percent(cls, text: str) -> Number:
        """``N%`` as N/100: an intensity, a share or t as a table shows it in per cent."""
        inner = cls.read(text)
        if isinstance(inner, float):
            return inner / 100
        w = cls(Fraction(inner) / 100)
        places = inner.places if isinstance(inner, Written) else 0
        w.places = places + 2  # 12.5% is 0.125: written to three places
        w.significant = (inner.significant if isinstance(inner, Written)
                         else len(str(abs(Fraction(inner).numerator)).rstrip("0")) or 1)
        return w


class Surd(float):
    """An irrational value as written (``3√3/2``): a float that keeps its text for feedback."""

    __slots__ = ("text",)
    text: str

    def __str__(self) -> str:
        """The surd as the student wrote it."""
        return self.text


_SURD_TOKEN = re.compile(r"\s*(sqrt|√|\d+(?:\.\d*)?|\.\d+|[-+*/×·()])")


def surd(text: str) -> Surd | None:
    """The value of a surd as written (``3√3/2``, ``3*sqrt(3)/2``, ``1.5√3``), else None.

    Only text with a root is read here; products may be implicit (``3√3``).

    Examples
    --------
    >>> [round(surd(t), 6) for t in ("3√3/2", "3*sqrt(3)/2", "1.5√3", "-√2/2", "(1+√3)/3")]
    [2.598076, 2.598076, 2.598076, -0.707107, 0.910684]
    >>> surd("3/2") is None, surd("√") is None
    (True, True)
    """
    s = canonical(text)
    if ("√" not in s and "sqrt" not in s) or len(s) > 200:
        return None
    tokens: list[str] = []
    pos = 0
    while pos < len(s):
        m = _SURD_TOKEN.match(s, pos)
        if m is None:
            return None
        tokens.append(m[1])
        pos = m.end()
        if pos < len(s) and not s[pos:].strip():
            break
    try:
        value, rest = _sum(tokens, 0)
    except (ValueError, IndexError, ZeroDivisionError, OverflowError):
        return None
    if rest != len(tokens) or not math.isfinite(value):
        return None
    out = Surd(value)
    out.text = text.strip()
    return out


def _sum(t: list[str], i: int) -> tuple[float, int]:
    value, i = _product(t, i)
    while i < len(t) and t[i] in "+-":
        rhs, j = _product(t, i + 1)
        value, i = (value + rhs if t[i] == "+" else value - rhs), j
    return value, i


def _product(t: list[str], i: int) -> tuple[float, int]:
    value, i = _factor(t, i)
    while i < len(t) and (t[i] in ("*", "/", "×", "·") or t[i] in ("(", "√", "sqrt")):
        if t[i] == "/":
            rhs, i = _factor(t, i + 1)
            value /= rhs
        else:  # an explicit sign, or a product written without one: 3√3, 2(1 + √3)
            rhs, i = _factor(t, i + 1 if t[i] in ("*", "×", "·") else i)
            value *= rhs
    return value, i


def _factor(t: list[str], i: int) -> tuple[float, int]:
    tok = t[i]
    if tok in "+-":
        value, i = _factor(t, i + 1)
        return (-value if tok == "-" else value), i
    if tok in ("√", "sqrt"):
        value, i = _factor(t, i + 1)
        if value < 0:
            raise ValueError("root of a negative number")
        return math.sqrt(value), i
    if tok == "(":
        value, i = _sum(t, i + 1)
        if t[i] != ")":
            raise ValueError("unclosed bracket")
        return value, i + 1
    return float(tok), i + 1


def decimal_precision(v: Any) -> tuple[int, int] | None:
    """``(places, significant digits)`` of a value written as a decimal, else None.

    Integers count as written with 0 places; fractions such as 1/3 are not decimals.

    Examples
    --------
    >>> decimal_precision(Written.read("0.0012")), decimal_precision(120)
    ((4, 2), (0, 3))
    >>> decimal_precision(Fraction(1, 3)) is None
    True
    """
    if isinstance(v, Written):
        return v.places, v.significant
    if isinstance(v, int) and not isinstance(v, bool):
        return 0, len(str(abs(v)).lstrip("0"))
    return None


def rounded_note(got: Any, reference: Number) -> str | None:
    """Why ``got`` is accepted for ``reference`` as a hand-rounded decimal, or None.

    A float reference (irrational) also accepts two significant digits.

    Examples
    --------
    >>> rounded_note(Written.read("0.3679"), math.exp(-1))
    'accepted as rounded to 4 decimal places'
    >>> rounded_note(Written.read("0.3678"), math.exp(-1)) is None  # truncated
    True
    >>> rounded_note(Written.read("0.4"), math.exp(-1)) is None  # one significant digit
    True
    >>> rounded_note(Written.read("0.3333"), Fraction(1, 3))
    'accepted as rounded to 4 decimal places'
    >>> rounded_note(Written.read("0.3"), Fraction(1, 3)) is None  # one place: too few
    True
    """
    rule = current()
    if rule.tolerance is not None and isinstance(got, int | Fraction | float) and (
            not isinstance(got, bool)) and math.isfinite(float(got)) and (
            abs(Fraction(got) - Fraction(reference)) <= rule.tolerance):
        return f"accepted within the tolerance {NumberStyle().format(rule.tolerance)}"
    precision = decimal_precision(got)
    if precision is None or not math.isfinite(float(reference)):
        return None
    places, significant = precision
    if places < rule.places and not (isinstance(reference, float) and (
            significant >= 2 or places >= PRINTED_PLACES)):
        return None
    if abs(Fraction(got) - Fraction(reference)) * 2 * Fraction(10) ** places > 1:
        return None
    if places < 0:
        return f"accepted as rounded to {significant} significant digits"
    return f"accepted as rounded to {places} decimal place{'' if places == 1 else 's'}"
