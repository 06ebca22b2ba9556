"""Triangles in the screen plane: scan-line crossings, edge interpolation, barycentric weights.

Decisions stated once
    *Vertices* keep the numbers they are given (V₁, V₂, V₃), so a worksheet's
    formulas use the student's own indices.
    *Edge interpolation* in Hearn & Baker's form, for a value (intensity,
    normal, x) carried by the edge ViVj at the scan line y = y_s::

        Q = Q_i (y_s − y_j)/(y_i − y_j) + Q_j (y_i − y_s)/(y_i − y_j)

    *Crossings.*  The scan line meets the non-horizontal edges whose y range
    holds y_s; a is the leftmost crossing and b the rightmost (the first edge
    in the order V₁V₂, V₂V₃, V₃V₁ wins a tie, as at a vertex the scan line
    passes through).  A horizontal edge on the scan line is not crossed: its
    endpoints are the crossings of the two edges beside it.
    *Barycentric weights* λ_i = (signed area of the triangle with P in place
    of V_i) / (signed area of V₁V₂V₃); they sum to 1 and reproduce P.

Glossary: y_s scan line; x_a, x_b its crossings (left, right); D = twice the
signed area of V₁V₂V₃; λ₁, λ₂, λ₃ barycentric weights.
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from typing import Any, NamedTuple

from cgkit.core.errors import ParamError
from cgkit.core.exact import Number, normalize
from cgkit.core.kinds import Kind, as_list, parse_polygon

Point = tuple[Number, Number]


def parse_triangle(text: str) -> tuple[Point, Point, Point]:
    """``"X,Y X,Y X,Y"``: exactly three vertices, exact coordinates.

    Examples
    --------
    >>> parse_triangle("0,0 10,0 5,1/2")
    ((0, 0), (10, 0), (5, Fraction(1, 2)))
    """
    vertices = parse_polygon(text)
    if len(vertices) != 3:
        raise ValueError(text)
    a, b, c = vertices
    return a, b, c


TRIANGLE = as_list(Kind("polygon",  # a polygon of three vertices, spelled as one by specs
                        "'X,Y X,Y X,Y'", "a triangle of three vertices 'X,Y X,Y X,Y'",
                        parse_triangle))


def doubled_area(a: Point, b: Point, c: Point) -> Number:
    """D = (x_b − x_a)(y_c − y_a) − (x_c − x_a)(y_b − y_a), twice the signed area.

    Examples
    --------
    >>> doubled_area((0, 0), (4, 0), (0, 3))
    12
    """
    return normalize(Fraction((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])))


def check_triangle(tri: Sequence[Point] | None, flag: str = "--triangle") -> None:
    """Refuse a missing or degenerate (zero-area) triangle."""
    if tri is None or len(tri) != 3:
        raise ParamError(flag, TRIANGLE.expected, "(missing)" if tri is None else len(tri))
    if doubled_area(*tri) == 0:
        raise ParamError(flag, "a triangle of non-zero area",
                         " ".join(f"{p[0]},{p[1]}" for p in tri))


def barycentric(tri: Sequence[Point], p: Point) -> tuple[Number, Number, Number]:
    """(λ₁, λ₂, λ₃): λ_i is the signed area with P in place of V_i over the whole.

    Examples
    --------
    >>> barycentric(((0, 0), (4, 0), (0, 4)), (1, 1))
    (Fraction(1, 2), Fraction(1, 4), Fraction(1, 4))
    """
    v1, v2, v3 = tri
    d = Fraction(doubled_area(v1, v2, v3))
    return (normalize(doubled_area(p, v2, v3) / d), normalize(doubled_area(v1, p, v3) / d),
            normalize(doubled_area(v1, v2, p) / d))


def edge_value(qi: Any, qj: Any, yi: Number, yj: Number, ys: Number) -> Any:
    """Q_i (y_s − y_j)/(y_i − y_j) + Q_j (y_i − y_s)/(y_i − y_j), for numbers or vectors.

    Examples
    --------
    >>> edge_value(Fraction(1, 5), 1, 10, 0, 5), edge_value((0, 0, 1), (1, 0, 0), 2, 0, 1)
    (Fraction(3, 5), (Fraction(1, 2), 0, Fraction(1, 2)))
    """
    wi = Fraction(ys - yj) / (yi - yj)
    wj = Fraction(yi - ys) / (yi - yj)
    if isinstance(qi, tuple):
        return tuple(normalize(wi * a + wj * b) for a, b in zip(qi, qj, strict=True))
    return normalize(wi * qi + wj * qj)


def span_value(qa: Any, qb: Any, xa: Number, xb: Number, xp: Number) -> Any:
    """Q_a (x_b − x_p)/(x_b − x_a) + Q_b (x_p − x_a)/(x_b − x_a); Q_a when the span is a point."""
    if xa == xb:
        return qa
    return edge_value(qa, qb, xa, xb, xp)


class Crossing(NamedTuple):
    """Where the scan line meets edge V_iV_j (1-based vertex numbers).

    A named tuple, not a dataclass: it is a plain record of the span's ends, and a
    dataclass costs every cold start of ``shade`` its class creation.
    """

    i: int
    j: int
    x: Number


def crossings(tri: Sequence[Point], ys: Number) -> tuple[Crossing, Crossing] | None:
    """The left (a) and right (b) crossings of the scan line y = y_s, or None if it misses.

    Examples
    --------
    >>> crossings(((0, 0), (10, 0), (5, 10)), 5)
    (Crossing(i=3, j=1, x=Fraction(5, 2)), Crossing(i=2, j=3, x=Fraction(15, 2)))
    """
    found = []
    for i, j in ((1, 2), (2, 3), (3, 1)):
        (xi, yi), (xj, yj) = tri[i - 1], tri[j - 1]
        if yi != yj and min(yi, yj) <= ys <= max(yi, yj):
            found.append(Crossing(i, j, edge_value(xi, xj, yi, yj, ys)))
    if not found:
        return None
    # By position in ``found`` (equal crossings are equal tuples); min/max keep the first
    # of equals.
    order = range(len(found))
    left = min(order, key=lambda n: found[n].x)
    right = max(order, key=lambda n: found[n].x)
    if left == right and len(found) > 1:  # the scan line only touches a vertex
        right = next(n for n in order if n != left)
    return found[left], found[right]
