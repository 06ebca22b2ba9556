"""The Cox–de Boor recursion: every basis value N_{i,k}(u), level by level, exactly.

    N_{i,1}(u) = 1 if u_i ≤ u < u_{i+1}, else 0,
    N_{i,k}(u) = a·N_{i,k−1}(u) + b·N_{i+1,k−1}(u),
                 a = (u − u_i)/(u_{i+k−1} − u_i),  b = (u_{i+k} − u)/(u_{i+k} − u_{i+1}).

Decisions stated once
    *0/0 := 0.*  A weight whose denominator is zero (a repeated knot) is
    left blank and its term is 0: its N factor is 0 as well.  The row's note
    says which weight.
    *The last span* (:mod:`cgkit.algorithms.curve.knots`): at u = u_{n+1}
    the last non-empty span is closed on the right.
    *Level numbers* follow ``bspline_d`` (conventions row 19): the order k
    = 1 … d (Hearn & Baker) or the degree p = 0 … d − 1 (Piegl–Tiller), and
    the headings say N_i,k or N_i,p accordingly.
    *Rows.*  A row of level k works out a, takes N_{i,k−1} and N_{i+1,k−1}
    from the level below, works out b, then the value from those four
    cells; so a student's slip in a weight, or in a value copied from the
    level below, is carried into the value of the same row.
    *Pieces.*  The same recursion done on polynomials gives every level's
    N_{i,k}(u) on each span (:func:`level_polynomials`), the top level's
    being :func:`basis_polynomials`.

Glossary: k (the table's first column) the row; level the order k of
N_{i,k} (or the degree); i the basis index; a, b the weights of the two
terms; left = N_{i,k−1}(u), right = N_{i+1,k−1}(u).

Examples
--------
>>> _, rows = basis_rows(Basis((0, 0, 0, 1, 2, 2, 2), 3, 3, 2))
>>> [(r.i, r.value) for r in rows if r.level == 3]
[(0, 0), (1, 0), (2, 0), (3, 1)]
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import NamedTuple

from cgkit.algorithms.curve.conventions import BSPLINE_D, level
from cgkit.algorithms.curve.knots import last_span
from cgkit.algorithms.curve.poly import Poly, linear, padd, pmul, quotient, sum_of_products
from cgkit.core.conventions import HB, Convention
from cgkit.core.exact import Number, normalize
from cgkit.core.records import column, columns
from cgkit.core.steps import PLAIN, Work
from cgkit.core.trace import Column

_VALUE = ("n", "nik", "nik(u)", "value", "basis", "b")
"""What students head the basis value with (normalised)."""


@dataclass(frozen=True, slots=True)
class CoxDeBoorStep:
    """One basis value N_{i,level}(u): its two weighted terms and the value."""

    k: int = column("row", r"\text{row}", aliases=("k", "row", "step", "#"))
    level: int = column("level", r"\text{level}", aliases=("level", "order", "degree", "k", "p"),
                        meaning="the level: the order k of N_i,k (or the degree p)")
    i: int = column("i", aliases=("i", "index"), meaning="the basis index i")
    a: Number | None = column("a", aliases=("a", "w1", "alpha"),
                              meaning="the weight (u − u_i)/(u_i+k−1 − u_i) of N_i,k−1")
    left: Number | None = column("N_i,k−1", "N_{i,k-1}", aliases=("ni,k-1", "ni,k-1(u)", "left"),
                                 meaning="N_i,k−1(u), from the level below")
    b: Number | None = column("b", aliases=("b", "w2", "beta"),
                              meaning="the weight (u_i+k − u)/(u_i+k − u_i+1) of N_i+1,k−1")
    right: Number | None = column("N_i+1,k−1", "N_{i+1,k-1}",
                                  aliases=("ni+1,k-1", "ni+1,k-1(u)", "right"),
                                  meaning="N_i+1,k−1(u), from the level below")
    value: Number = column("N_i,k(u)", "N_{i,k}(u)", aliases=_VALUE,
                           meaning="the basis value N_i,k(u)")
    note: str | None = column("note", r"\text{note}", kind="text", aliases=("note", "rule"),
                              meaning="which rule decided the row (span, 0/0 := 0)")


def headings(conv: Convention) -> tuple[Column, ...]:
    """The table's columns, N_i,k or N_i,p as ``bspline_d`` numbers the levels."""
    if conv[BSPLINE_D] == "order":
        return columns(CoxDeBoorStep)
    return columns(CoxDeBoorStep, left=("N_i,p−1", "N_{i,p-1}"),
                   right=("N_i+1,p−1", "N_{i+1,p-1}"), value=("N_i,p(u)", "N_{i,p}(u)"))


def recursion_note(conv: Convention) -> str:
    """The recursion with its weights, in the level numbers ``bspline_d`` uses."""
    if conv[BSPLINE_D] == "order":
        return ("N_i,k(u) = a·N_i,k−1(u) + b·N_i+1,k−1(u) with a = (u − u_i)/(u_i+k−1 − u_i) "
                "and b = (u_i+k − u)/(u_i+k − u_i+1); level = k, the order.")
    return ("N_i,p(u) = a·N_i,p−1(u) + b·N_i+1,p−1(u) with a = (u − u_i)/(u_i+p − u_i) "
            "and b = (u_i+p+1 − u)/(u_i+p+1 − u_i+1); level = p, the degree.")


def weight(num: Number, den: Number) -> Number | None:
    """num/den, or None for the 0/0 := 0 rule (the term it multiplies is zero).

    Examples
    --------
    >>> weight(1, 2), weight(0, 0)
    (Fraction(1, 2), None)
    """
    return None if den == 0 else quotient(num, den)


class Basis(NamedTuple):
    """Cox–de Boor's context: knots, n, order d, u, the convention, the levels built so far.

    ``levels[k − 1]`` holds N_{0,k}(u), N_{1,k}(u), … as the table's rows
    work them out; a row of level k reads level k − 1 there.
    """

    knots: tuple[Number, ...]
    n: int
    order: int
    u: Number
    conv: Convention = HB
    levels: tuple[tuple[Number, ...], ...] = ()

    def place(self, k: int) -> tuple[int, int]:
        """Row k's order (1 … d) and basis index i (order k has len(knots) − k values).

        A row past the table (a checked table longer than the reference) has none: an
        IndexError, not a loop over ever smaller levels.

        Examples
        --------
        >>> b = Basis((0, 0, 0, 1, 2, 2, 2), 3, 3, 1)
        >>> b.place(8), b.place(14)
        ((2, 2), (3, 3))
        >>> b.place(15)
        Traceback (most recent call last):
        ...
        IndexError: row 15 is past the last level
        """
        row, order, size = k, 1, len(self.knots) - 1
        while k >= size:
            if order >= self.order:
                raise IndexError(f"row {row} is past the last level")
            k, order, size = k - size, order + 1, size - 1
        return order, k

    def span(self, i: int) -> tuple[bool, str | None]:
        """Is u in span i (N_{i,1} = 1), and the note that says why or why not."""
        u, t = self.u, self.knots
        if u == t[self.n + 1]:
            on = i == last_span(t, self.n)
            note = "last span, closed" if on else None
        else:
            on = t[i] <= u < t[i + 1]
            note = "u_i ≤ u < u_i+1" if on else None
        return on, "empty span" if t[i] == t[i + 1] else note

    def weights(self, i: int, order: int) -> tuple[Number | None, Number | None]:
        """a and b of N_{i,k}: (u − u_i)/(u_{i+k−1} − u_i), (u_{i+k} − u)/(u_{i+k} − u_{i+1})."""
        t, u = self.knots, self.u
        return (weight(u - t[i], t[i + order - 1] - t[i]),
                weight(t[i + order] - u, t[i + order] - t[i + 1]))


def coxdeboor_step(basis: Basis, prev: CoxDeBoorStep | None, k: int,
                   work: Work) -> CoxDeBoorStep:
    """Row k: N_{i,1} from the spans; above that a, N_{i,k−1}, b, N_{i+1,k−1}, then the value.

    Examples
    --------
    >>> b = Basis((0, 0, 0, 1, 2, 2, 2), 3, 3, Fraction(3, 2), HB, ((0, 0, 0, 1, 0, 0),))
    >>> coxdeboor_step(b, None, 8, PLAIN)
    CoxDeBoorStep(k=8, level=2, i=2, a=Fraction(3, 2), left=0, b=Fraction(1, 2), right=1, \
value=Fraction(1, 2), note=None)
    """
    order, i = basis.place(k)
    lv = work("level", lambda: level(basis.conv, order))
    index = work("i", lambda: i)
    if order == 1:
        on, why = basis.span(i)
        a1, l1, b1, r1 = (work(key, lambda: None) for key in ("a", "left", "b", "right"))
        one: Number = work("value", lambda: 1 if on else 0)
        return CoxDeBoorStep(k, lv, index, a1, l1, b1, r1, one, work("note", lambda: why))
    a_w, b_w = basis.weights(i, order)
    a = work("a", lambda: a_w)
    left = work("left", lambda: basis.levels[order - 2][i])
    b = work("b", lambda: b_w)
    right = work("right", lambda: basis.levels[order - 2][i + 1])
    value = work("value", lambda: _combine(a or 0, left, b or 0, right))
    zero = [name for name, w in (("a", a_w), ("b", b_w)) if w is None]
    note = work("note", lambda: f"0/0 := 0 ({', '.join(zero)})" if zero else None)
    return CoxDeBoorStep(k, lv, index, a, left, b, right, value, note)


def _combine(a: Number, left: Number, b: Number, right: Number) -> Number:
    """a·left + b·right, exactly (one reduction), or as floats when a student's cell is one."""
    if all(type(v) is int or type(v) is Fraction for v in (a, left, b, right)):
        return sum_of_products((a, b), (left, right))
    return normalize(Fraction(a) * left + Fraction(b) * right)


def basis_rows(basis: Basis) -> tuple[Basis, tuple[CoxDeBoorStep, ...]]:
    """The table level by level: each level's rows, then its values for the level above.

    Returns the context with every level filled in (the checker's) and the rows.
    """
    rows: list[CoxDeBoorStep] = []
    for order in range(1, basis.order + 1):
        first = len(rows)
        for _ in range(len(basis.knots) - order):
            rows.append(coxdeboor_step(basis, rows[-1] if rows else None, len(rows), PLAIN))
        basis = basis._replace(levels=(*basis.levels, tuple(r.value for r in rows[first:])))
    return basis, tuple(rows)


def basis_polynomials(knots: Sequence[Number], d: int, span: int) -> dict[int, Poly]:
    """N_{i,d}(u) on [u_span, u_span+1) as polynomials in u, for each i where it is not 0.

    Examples
    --------
    On [1, 2) of the open-uniform quadratic: (2 − u)²/2, −2 + 4u − 3u²/2 and (u − 1)²,
    constant term first (they add up to 1):

    >>> basis_polynomials((0, 0, 0, 1, 2, 2, 2), 3, 3)
    {1: (2, -2, Fraction(1, 2)), 2: (-2, 4, Fraction(-3, 2)), 3: (1, -2, 1)}
    """
    return level_polynomials(knots, d, span)[-1]


def level_polynomials(knots: Sequence[Number], d: int, span: int) -> list[dict[int, Poly]]:
    """Every level's N_{i,k}(u) on [u_span, u_span+1), k = 1 … d: ``[k − 1][i]``, nonzero only.

    The recursion of :func:`coxdeboor_step` done on polynomials, as the notes
    derive it by hand: level 1 is 1 on its own span, each level above is
    a·N_{i,k−1} + b·N_{i+1,k−1} with a, b linear in u (0/0 := 0).

    Examples
    --------
    On [0, 1) of the open-uniform quadratic: N_2,1 = 1; N_1,2 = 1 − u, N_2,2 = u;
    then (1 − u)², 2u − 3u²/2 and u²/2:

    >>> level_polynomials((0, 0, 0, 1, 2, 2, 2), 3, 2)  # doctest: +NORMALIZE_WHITESPACE
    [{2: (1,)}, {1: (1, -1), 2: (0, 1)},
     {0: (1, -2, 1), 1: (0, 2, Fraction(-3, 2)), 2: (0, 0, Fraction(1, 2))}]
    """
    m = len(knots) - 1
    below: list[Poly] = [(1,) if i == span else () for i in range(m)]
    levels = [{i: p for i, p in enumerate(below) if p}]
    for order in range(2, d + 1):
        nxt: list[Poly] = []
        for i in range(m - order + 1):
            term: Poly = ()
            den = knots[i + order - 1] - knots[i]
            if den != 0 and below[i]:
                term = pmul(linear(quotient(-knots[i], den), quotient(1, den)), below[i])
            den = knots[i + order] - knots[i + 1]
            if den != 0 and below[i + 1]:
                term = padd(term, pmul(linear(quotient(knots[i + order], den),
                                              quotient(-1, den)), below[i + 1]))
            nxt.append(term)
        below = nxt
        levels.append({i: p for i, p in enumerate(below) if p})
    return levels
