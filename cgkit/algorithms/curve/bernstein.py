"""The Bernstein polynomials and the matrix form of a Bézier curve, exactly.

A Bézier curve of degree n has n + 1 control points P₀ … Pₙ and is

    C(t) = Σₖ B_{k,n}(t)·Pₖ,   B_{k,n}(t) = C(n, k)·tᵏ·(1 − t)ⁿ⁻ᵏ,   0 ≤ t ≤ 1.

Decisions stated once
    *Matrix form.*  C(t) = T·M_B·G with the row T = [tⁿ … t 1], the basis
    matrix M_B (row i, column k: the coefficient of tⁿ⁻ⁱ in
    B_{k,n}(t) = C(n, k)·C(n − k, n − i − k)·(−1)ⁿ⁻ⁱ⁻ᵏ, or 0 when n − i < k)
    and the geometry G = [P₀; …; Pₙ], one point a row -- Hearn & Baker's
    order, as for Hermite's M_H (notes that write T = [1 t … tⁿ] flip M_B
    upside down; the curve is the same).  T·M_B is the row of Bernstein
    values and M_B·G the power-form coefficients; the matrix product is
    computed on its own, exactly, and equals Σ B_{k,n}(t)·Pₖ.

Glossary: n degree; k (in a table) the row, one per parameter t; B_{j,n}
the Bernstein blending function of control point j; M_B the basis matrix;
T the row of powers of t; G the geometry matrix.

Examples
--------
>>> bernstein(3, 1, Fraction(1, 2)), power_form(((0, 0), (1, 2), (2, 0)))
(Fraction(3, 8), ((0, 2), (0, 4, -4)))
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from typing import Any

from cgkit.algorithms.curve.poly import (
    Poly,
    Vec,
    binomial,
    poly_expr,
    sum_of_products,
    times,
    trim,
)
from cgkit.core.exact import EXACT, Number, normalize
from cgkit.core.trace import Column, Expr, Table

SUB = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")
"""Digits as subscripts (``B₁,₃``)."""



def bernstein(n: int, k: int, t: Number) -> Number:
    """B_{k,n}(t) = C(n, k)·tᵏ·(1 − t)ⁿ⁻ᵏ, exactly.

    Examples
    --------
    >>> [bernstein(3, k, Fraction(1, 3)) for k in range(4)]
    [Fraction(8, 27), Fraction(4, 9), Fraction(2, 9), Fraction(1, 27)]
    """
    f = Fraction(t)
    # t = p/q: C(n, k)·pᵏ·(q − p)ⁿ⁻ᵏ/qⁿ in integers, reduced once (not a fraction per power).
    p, q = f.numerator, f.denominator
    return normalize(Fraction(binomial(n, k) * p**k * (q - p) ** (n - k), q**n))


def bernstein_poly(n: int, k: int) -> Poly:
    """B_{k,n} expanded in powers of t.

    Examples
    --------
    >>> bernstein_poly(3, 1)  # 3t − 6t² + 3t³
    (0, 3, -6, 3)
    """
    return trim([_power_coefficient(n, k, p) for p in range(n + 1)])


def _power_coefficient(n: int, k: int, p: int) -> int:
    """The coefficient of tᵖ in B_{k,n}(t) = C(n, k)·tᵏ·Σⱼ C(n − k, j)·(−t)ʲ (0 below k)."""
    return binomial(n, k) * binomial(n - k, p - k) * (-1) ** (p - k) if p >= k else 0


def power_form(points: Sequence[Vec]) -> tuple[Poly, Poly]:
    """The curve as (x(t), y(t)) in powers of t: Σ B_{k,n}(t)·Pₖ expanded."""
    n = len(points) - 1
    # The coefficient of tᵖ is Σₖ (that of B_{k,n})·Pₖ: one exact sum per power and axis.
    powers = [[_power_coefficient(n, k, p) for k in range(n + 1)] for p in range(n + 1)]
    return (trim([sum_of_products(row, [q[0] for q in points]) for row in powers]),
            trim([sum_of_products(row, [q[1] for q in points]) for row in powers]))


def basis_matrix(n: int) -> tuple[tuple[int, ...], ...]:
    """M_B of degree n: row i, column k is the coefficient of tⁿ⁻ⁱ in B_{k,n}(t).

    B_{k,n}(t) = C(n, k)·tᵏ·Σⱼ C(n − k, j)·(−t)ʲ, so the coefficient of tᵖ is
    C(n, k)·C(n − k, p − k)·(−1)ᵖ⁻ᵏ for p ≥ k, and 0 below.

    Examples
    --------
    >>> basis_matrix(3)
    ((-1, 3, -3, 1), (3, -6, 3, 0), (-3, 3, 0, 0), (1, 0, 0, 0))
    >>> basis_matrix(2)
    ((1, -2, 1), (-2, 2, 0), (1, 0, 0))
    """
    return tuple(tuple(_power_coefficient(n, k, n - i) for k in range(n + 1))
                 for i in range(n + 1))


def row_times(row: Sequence[Number], matrix: Sequence[Sequence[Number]]) -> tuple[Number, ...]:
    """The row vector ``row`` times ``matrix``, exactly.

    Examples
    --------
    >>> row_times((1, 2), ((1, 0), (3, 1)))
    (7, 2)
    """
    return tuple(sum_of_products(row, [m[j] for m in matrix]) for j in range(len(matrix[0])))


def _pair(v: Sequence[Number]) -> Vec:
    x, y = v
    return x, y


def powers_text(n: int, sep: str = " ") -> str:
    """``[t^3 t^2 t 1]`` for n = 3 (``sep`` between the entries).

    Examples
    --------
    >>> powers_text(3), powers_text(1)
    ('[t^3 t^2 t 1]', '[t 1]')
    """
    return "[" + sep.join([*(f"t^{p}" for p in range(n, 1, -1)), "t", "1"][-(n + 1):]) + "]"


def _blend_formula(n: int, k: int) -> Expr:
    """C(n, k)·tᵏ·(1 − t)ⁿ⁻ᵏ as the textbook writes it (3t(1 − t)^2)."""
    c = binomial(n, k)
    t_part = "" if k == 0 else "t" if k == 1 else f"t^{k}"
    u_part = "" if k == n else "(1 − t)" if n - k == 1 else f"(1 − t)^{n - k}"
    body = t_part + u_part
    if c == 1:
        return Expr(body or "1")
    return Expr("{c}" + body, (("c", c),))


def coefficients(points: Sequence[Vec]) -> tuple[Vec, ...]:
    """M_B·G: the power-form coefficients of the curve, tⁿ first.

    Examples
    --------
    >>> coefficients(((0, 0), (1, 2), (3, 2), (4, 0)))
    ((-2, 0), (3, -6), (3, 6), (0, 0))
    """
    return tuple(_pair(row_times(row, points)) for row in basis_matrix(len(points) - 1))


def matrix_tables(ts: Sequence[Number], pts: Sequence[Vec]) -> tuple[Table, Table]:
    """M_B, G and M_B·G in Hermite's layout, then T, T·M_B and C(t) = T·M_B·G per t."""
    n = len(pts) - 1
    m_b = basis_matrix(n)
    sub = str(n).translate(SUB)
    powers = powers_text(n)
    matrix_columns = (Column("name", "matrix", r"\text{matrix}", "text"),
                      Column("value", "value", r"\text{value}", "matrix"))
    names = "; ".join(f"P{str(j).translate(SUB)}" for j in range(n + 1))
    matrix = Table("matrix", f"Matrix form C(t) = {powers}·M_B·G", matrix_columns,
                   ({"name": f"M_B (row: power of t; column: B₀,{sub} … B{sub},{sub})",
                     "value": tuple(m_b)},
                    {"name": f"G = [{names}]", "value": tuple(pts)},
                    {"name": f"M_B·G (coefficients of t^{n} … t^0)",
                     "value": coefficients(pts)}))
    rows = []
    for k, tk in enumerate(ts):
        f = Fraction(tk)
        power_row = tuple(normalize(f ** (n - i)) for i in range(n + 1))
        weights = row_times(power_row, m_b)
        x, y = _pair(row_times(weights, pts))
        rows.append({"k": k, "t": tk, "T": (power_row,), "TM": (weights,), "point": (x, y)})
    columns = (Column("k", "k", "k"), Column("t", "t", "t"),
               Column("T", f"T = {powers}", "T = " + powers_text(n, r"\; "), "matrix"),
               Column("TM", "T·M_B", r"T M_B", "matrix"),
               Column("point", "C(t) = T·M_B·G", r"C(t) = T M_B G", "point"))
    return matrix, Table("matrix_points", f"C(t) = {powers}·M_B·G at each t (T·M_B are "
                         "the Bernstein values)", columns, tuple(rows))


def bernstein_table(n: int) -> Table:
    """The blending functions of degree n: C(n, k), the formula and its expansion."""
    rows = tuple({"k": k, "c": binomial(n, k), "formula": _blend_formula(n, k),
                  "expanded": poly_expr(bernstein_poly(n, k))} for k in range(n + 1))
    columns = (Column("k", "k", "k"), Column("c", "C(n, k)", r"\binom{n}{k}"),
               Column("formula", "B_{k,n}(t)", "B_{k,n}(t)", "expr"),
               Column("expanded", "expanded", r"\text{expanded}", "expr"))
    return Table("bernstein", f"Bernstein blending functions of degree {n}: "
                 "B_{k,n}(t) = C(n, k)·t^k·(1 − t)^(n−k)", columns, rows)


def weighted_table(k: int, t: Number, pts: Sequence[Vec], weights: Sequence[Number],
                   c: Vec) -> Table:
    """Row k's sum C(t) = Σ B_{j,n}(t)·Pⱼ term by term."""
    n = str(len(pts) - 1).translate(SUB)
    rows: list[dict[str, Any]] = [
        {"term": f"B{str(j).translate(SUB)},{n}·P{str(j).translate(SUB)}",
         "b": b, "p": p, "w": (times(p[0], b), times(p[1], b))}
        for j, (p, b) in enumerate(zip(pts, weights, strict=True))]
    rows.append({"term": "C(t) = Σ", "b": sum_of_products(weights, [1] * len(weights)),
                 "p": None, "w": c})
    columns = (Column("term", "term", r"\text{term}", "text"),
               Column("b", "B_{k,n}(t)", "B_{k,n}(t)"),
               Column("p", "Pₖ", "P_k", "point"),
               Column("w", "B_{k,n}(t)·Pₖ", r"B_{k,n}(t)\,P_k", "point"))
    return Table(f"weighted_{k}", f"C(t) at t = {EXACT.format(t)}", columns, tuple(rows))
