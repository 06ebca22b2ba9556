"""Similarity (fractal) dimension D = ln N / ln(1/s) of a self-similar shape.

Decisions stated once
    *Formula.*  A shape made of N copies of itself, each scaled by s
    (0 < s < 1), has similarity dimension D with N·sᴰ = 1, i.e.
    D = ln N / ln(1/s) (Hearn & Baker's D = ln n / ln(1/s)).
    *Exact form.*  The worksheet gives the exact log ratio (``ln 4 / ln 3``)
    and, because logarithms are irrational, a float value.  When N and 1/s
    are powers of one integer b (N = bᵖ, 1/s = b^q) the ratio is the exact
    fraction p/q (4 copies at 1/2: D = 2; 8 at 1/4: D = 3/2), and D is that
    fraction.  N = 1 gives D = 0.
    *Input.*  N an integer ≥ 1; s an exact number with 0 < s < 1.

Glossary: N number of copies; s scale factor of each copy; 1/s the
magnification; D the similarity dimension.

Examples
--------
>>> t = dimension(4, Fraction(1, 3))
>>> t.result["exact"], round(t.result["D"], 4)
('ln 4 / ln 3', 1.2619)
>>> dimension(8, Fraction(1, 4)).result["D"]
Fraction(3, 2)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated

from cgkit.core.errors import ParamError
from cgkit.core.exact import EXACT, Number, normalize
from cgkit.core.kinds import Positive, Real
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import algorithm
from cgkit.core.trace import Trace

KNOWN: dict[tuple[int, Number], str] = {
    (2, Fraction(1, 3)): "the Cantor set",
    (4, Fraction(1, 3)): "the Koch curve",
    (3, Fraction(1, 2)): "the Sierpinski triangle",
    (4, Fraction(1, 2)): "a filled square (or the Hilbert curve's limit)",
    (8, Fraction(1, 3)): "the Sierpinski carpet",
    (20, Fraction(1, 3)): "the Menger sponge",
    (5, Fraction(1, 3)): "the Vicsek fractal",
}
"""Well-known (N, s) pairs, named in a note."""

MAX_COPIES = 10**9


@dataclass(frozen=True, slots=True)
class DimensionStep:
    """One worksheet line: quantity, symbol, formula, the exact form substituted, the value."""

    k: int  # the line's number; the worksheet shows no k column
    name: str = column("quantity", r"\text{quantity}", kind="text", aliases=("name", "what"),
                       meaning="what the line works out")
    symbol: str = column("symbol", r"\text{symbol}", kind="text", aliases=("sym",),
                         meaning="the quantity's symbol")
    formula: str = column("formula", r"\text{formula}", kind="text", aliases=("rule",),
                          meaning="the formula it is worked out by")
    exact: str = column("exact", r"\text{exact}", kind="text",
                        aliases=("exactform", "substituted", "working"),
                        meaning="the formula with N and s substituted")
    value: Number = column("value", r"\text{value}", aliases=("v", "result", "≈", "approx"),
                           meaning="the quantity's value")


def perfect_power(m: int) -> tuple[int, int]:
    """``(b, e)`` with m = bᵉ and b as small as possible (m ≥ 2).

    Examples
    --------
    >>> perfect_power(8), perfect_power(12), perfect_power(81)
    ((2, 3), (12, 1), (3, 4))
    """
    for e in range(m.bit_length(), 1, -1):
        b = round(m ** (1 / e))
        for c in (b - 1, b, b + 1):  # the float root may be one off
            if c >= 2 and c**e == m:
                return perfect_power(c)[0], e * perfect_power(c)[1]
    return m, 1


def rational_ratio(copies: int, magnification: Number) -> Fraction | None:
    """ln N / ln M as an exact fraction when N and M are powers of one integer, else None.

    Examples
    --------
    >>> rational_ratio(4, 2), rational_ratio(4, 3), rational_ratio(1, 3)
    (Fraction(2, 1), None, Fraction(0, 1))
    """
    if copies == 1:
        return Fraction(0)
    if not isinstance(magnification, int) or magnification < 2:
        return None
    (bn, en), (bm, em) = perfect_power(copies), perfect_power(magnification)
    return Fraction(en, em) if bn == bm else None


def _ln(v: Number) -> str:
    return f"ln {EXACT.format(v)}" if not isinstance(v, Fraction) else f"ln({EXACT.format(v)})"


@algorithm("fractal", "dimension", "Similarity dimension",
           summary="Fractal dimension D = ln N / ln(1/s) of N copies scaled by s: exact log "
                   "ratio and value.",
           example="4 1/3")
def dimension(n: Annotated[Positive, Arg("N, the number of self-similar copies")],
              s: Annotated[Real, Arg("S, the scale factor of each copy (0 < S < 1)")]) -> Trace:
    """The similarity dimension worksheet: 1/s, ln N, ln(1/s), D.

    A worksheet of four formulas, not a recurrence: it has no step function,
    and its cells are checked one by one.

    Parameters
    ----------
    n : int
        N, the number of self-similar copies.
    s : Number
        The scale factor of each copy (0 < s < 1).

    Examples
    --------
    The Sierpinski triangle:

    >>> t = dimension(3, Fraction(1, 2))
    >>> [(s.symbol, s.exact) for s in t.steps]
    [('1/s', '2'), ('ln N', 'ln 3'), ('ln(1/s)', 'ln 2'), ('D', 'ln 3 / ln 2')]
    >>> round(t.steps[-1].value, 4)
    1.585
    """
    copies = n
    if not 1 <= copies <= MAX_COPIES:
        raise ParamError("N", f"an integer from 1 to {MAX_COPIES}", copies)
    if not 0 < s < 1:
        raise ParamError("S", "a scale factor 0 < S < 1 such as 1/3", EXACT.format(s))
    scale = normalize(Fraction(s))
    mag = normalize(1 / Fraction(scale))
    ln_n, ln_m = math.log(copies), math.log(mag)
    exact_d = rational_ratio(copies, mag)
    ratio_text = f"{_ln(copies)} / {_ln(mag)}"
    d: Number = normalize(exact_d) if exact_d is not None else ln_n / ln_m
    d_text = ratio_text if exact_d is None else f"{ratio_text} = {EXACT.format(d)}"
    rows = [
        ("magnification", "1/s", "1 / s", EXACT.format(mag), mag),
        ("log of the copies", "ln N", "ln N", _ln(copies), ln_n),
        ("log of the magnification", "ln(1/s)", "ln(1/s)", _ln(mag), ln_m),
        ("dimension", "D", "ln N / ln(1/s)", d_text, d),
    ]
    steps = tuple(DimensionStep(k, *row) for k, row in enumerate(rows))
    notes = [f"D = {d_text} ≈ {float(d):.4f}: N·sᴰ = 1 (each of the {copies} copies is "
             f"{EXACT.format(scale)} the size)."]
    if (copies, scale) in KNOWN:
        notes.append(f"N = {copies}, s = {EXACT.format(scale)} is {KNOWN[copies, scale]}.")
    return Trace.of(
        f"Similarity dimension, N = {copies}, s = {EXACT.format(scale)}",
        {"n": copies, "s": scale}, columns=columns(DimensionStep), steps=steps,
        result={"D": d, "exact": ratio_text, "rational": exact_d is not None,
                "magnification": mag},
        notes=tuple(notes))
