"""Exact plane geometry for polygon clipping: points, areas, containment, crossings.

Everything is exact (``int`` and :class:`~fractions.Fraction`); a result is
never rounded, so "on the boundary" is a yes-or-no question.

Glossary: a *polygon* is a sequence of vertices, the last joined to the
first; *cross(o, a, b)* is the z-component of (a − o) × (b − o), positive
when o → a → b turns counter-clockwise; *signed area* is positive for a
counter-clockwise polygon (the shoelace formula).

Examples
--------
>>> square = [(0, 0), (4, 0), (4, 4), (0, 4)]
>>> signed_area(square), locate((2, 2), square), locate((4, 1), square)
(16, 'inside', 'boundary')
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from itertools import chain
from math import gcd

from cgkit.core.exact import EXACT, Number, normalize

Point = tuple[Number, Number]
"""An exact point (x, y)."""

_INTEGERS, _RATIONALS = frozenset({int}), frozenset({int, Fraction})


def point(x: Number, y: Number) -> Point:
    """A point with integral fractions turned into ``int`` (``(10, 29/11)``).

    Examples
    --------
    >>> point(Fraction(20, 2), Fraction(29, 11))
    (10, Fraction(29, 11))
    """
    return normalize(x), normalize(y)


def number_text(v: Number) -> str:
    """A coordinate as exams write it (``10``, ``2.5``, ``29/11``)."""
    return EXACT.format(v)


def text(p: Point) -> str:
    """A point as exams write it.

    Examples
    --------
    >>> text((10, Fraction(29, 11)))
    '(10, 29/11)'
    """
    return f"({EXACT.format(p[0])}, {EXACT.format(p[1])})"


def cross(o: Point, a: Point, b: Point) -> Number:
    """(a − o) × (b − o): > 0 if o, a, b turn left, 0 if collinear."""
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def twice_area(poly: Sequence[Point]) -> Number:
    """The shoelace sum, twice the signed area (its sign is the orientation; no division).

    Examples
    --------
    >>> twice_area([(0, 0), (0, 2), (3, 0)])
    -6
    """
    twice: Number = 0
    for i, (x0, y0) in enumerate(poly):
        x1, y1 = poly[(i + 1) % len(poly)]
        twice += x0 * y1 - x1 * y0
    return twice


def signed_area(poly: Sequence[Point]) -> Number:
    """Shoelace area, positive for counter-clockwise vertices.

    Examples
    --------
    >>> signed_area([(0, 0), (0, 2), (3, 0)])
    -3
    """
    return normalize(Fraction(twice_area(poly)) / 2)


def is_convex(poly: Sequence[Point]) -> bool:
    """A convex polygon with non-zero area (collinear vertices allowed).

    Examples
    --------
    >>> is_convex([(0, 0), (4, 0), (4, 4), (0, 4)]), is_convex([(0, 0), (4, 0), (1, 1), (0, 4)])
    (True, False)
    """
    n = len(poly)
    turns = {(c > 0) - (c < 0) for i in range(n)
             if (c := cross(poly[i], poly[(i + 1) % n], poly[(i + 2) % n]))}
    return len(turns) == 1 and twice_area(poly) != 0


def area(polys: Sequence[Sequence[Point]]) -> Number:
    """Total unsigned area of several polygons."""
    return normalize(sum((abs(Fraction(signed_area(p))) for p in polys), Fraction(0)))


def on_segment(p: Point, a: Point, b: Point) -> bool:
    """Does ``p`` lie on the closed segment ab?

    Examples
    --------
    >>> on_segment((2, 1), (0, 0), (4, 2)), on_segment((5, 2.5), (0, 0), (4, 2))
    (True, False)
    """
    # The box test first: it is cheap and rejects almost every edge.
    return (min(a[0], b[0]) <= p[0] <= max(a[0], b[0])
            and min(a[1], b[1]) <= p[1] <= max(a[1], b[1]) and cross(a, b, p) == 0)


def locate(p: Point, poly: Sequence[Point]) -> str:
    """``"inside"``, ``"outside"`` or ``"boundary"``: exact even–odd crossing test.

    Examples
    --------
    >>> tri = [(0, Fraction(-1, 2)), (4, Fraction(3, 2)), (0, Fraction(1, 2))]
    >>> locate((Fraction(1, 6), Fraction(1, 6)), tri), locate((2, Fraction(1, 2)), tri)
    ('inside', 'boundary')
    """
    grid = _on_integers(p, poly)
    if grid is not None:
        return _locate_integers(*grid)
    n = len(poly)
    inside = False
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        if on_segment(p, a, b):
            return "boundary"
        if (a[1] > p[1]) != (b[1] > p[1]):
            # x where the edge meets the horizontal line through p
            x = a[0] + Fraction(p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
            if x > p[0]:
                inside = not inside
    return "inside" if inside else "outside"


def _on_integers(p: Point, poly: Sequence[Point]) -> tuple[Point, Sequence[Point]] | None:
    """``p`` and ``poly`` scaled to integers (by the common denominator: the test's answer
    does not change), or None when a coordinate is not rational."""
    # The coordinates' types are gathered by map (no Python-level loop): every point of
    # a pixel grid is tested, and integers, the usual exam case, need nothing more.
    kinds = {*map(type, p), *map(type, chain.from_iterable(poly))}
    if kinds == _INTEGERS:
        return p, poly
    if not kinds <= _RATIONALS:
        return None
    scale = 1
    for c in chain(p, chain.from_iterable(poly)):
        if type(c) is Fraction and scale % c.denominator:
            scale = scale * c.denominator // gcd(scale, c.denominator)
    ints = [int(c * scale) for c in chain(p, chain.from_iterable(poly))]
    return (ints[0], ints[1]), [(ints[i], ints[i + 1]) for i in range(2, len(ints), 2)]


def _locate_integers(p: Point, poly: Sequence[Point]) -> str:
    """:func:`locate` on integer coordinates, the crossing compared without dividing:
    a + (py − ay)(bx − ax)/(by − ay) > px  ⇔  (py − ay)(bx − ax) ≷ (px − ax)(by − ay)."""
    inside = False
    px, py = p
    for (ax, ay), (bx, by) in zip(poly, (*poly[1:], *poly[:1]), strict=True):
        # In the edge's box (chained comparisons: min and max are calls) and on its line.
        if ((ax <= px <= bx or bx <= px <= ax) and (ay <= py <= by or by <= py <= ay)
                and (bx - ax) * (py - ay) == (by - ay) * (px - ax)):
            return "boundary"
        if (ay > py) != (by > py):
            left, right = (py - ay) * (bx - ax), (px - ax) * (by - ay)
            if (left > right) if by > ay else (left < right):
                inside = not inside
    return "inside" if inside else "outside"


def meeting_points(a: Point, b: Point, c: Point, d: Point) -> list[Point]:
    """Where the closed segments ab and cd meet: none, one point, or an overlap's ends.

    Examples
    --------
    >>> meeting_points((0, 0), (4, 4), (0, 4), (4, 0))
    [(2, 2)]
    >>> meeting_points((0, 0), (4, 0), (2, 0), (6, 0))
    [(2, 0), (4, 0)]
    """
    if (max(a[0], b[0]) < min(c[0], d[0]) or max(c[0], d[0]) < min(a[0], b[0])
            or max(a[1], b[1]) < min(c[1], d[1]) or max(c[1], d[1]) < min(a[1], b[1])):
        return []  # the bounding boxes are apart
    r = (b[0] - a[0], b[1] - a[1])
    s = (d[0] - c[0], d[1] - c[1])
    denom = r[0] * s[1] - r[1] * s[0]
    if denom != 0:
        qa = (c[0] - a[0], c[1] - a[1])
        t = Fraction(qa[0] * s[1] - qa[1] * s[0]) / denom
        u = Fraction(qa[0] * r[1] - qa[1] * r[0]) / denom
        if 0 <= t <= 1 and 0 <= u <= 1:
            return [point(a[0] + t * r[0], a[1] + t * r[1])]
        return []
    if cross(a, b, c) != 0:
        return []  # parallel, on different lines
    ends = [p for p in (a, b) if on_segment(p, c, d)] + [p for p in (c, d) if on_segment(p, a, b)]
    return sorted(set(ends), key=lambda p: along(p, a, b))


def along(p: Point, a: Point, b: Point) -> Number:
    """A number increasing from a to b for points on the line ab (for sorting)."""
    return (p[0] - a[0]) * (b[0] - a[0]) + (p[1] - a[1]) * (b[1] - a[1])


def simplicity_problem(poly: Sequence[Point]) -> str | None:
    """Why ``poly`` is not a simple polygon of positive area, or None if it is.

    Examples
    --------
    >>> simplicity_problem([(0, 0), (4, 0), (4, 4), (0, 4)]) is None
    True
    >>> simplicity_problem([(0, 0), (4, 4), (4, 0), (0, 4)])
    'edges 1-2 and 3-4 cross at (2, 2)'
    """
    n = len(poly)
    for i in range(n):
        if poly[i] == poly[(i + 1) % n]:
            return f"vertices {_edge(i, n).replace('-', ' and ')} coincide at {text(poly[i])}"
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        for j in range(i + 1, n):
            c, d = poly[j], poly[(j + 1) % n]
            meet = meeting_points(a, b, c, d)
            adjacent = j == i + 1 or (i == 0 and j == n - 1)
            shared = b if j == i + 1 else a
            if adjacent and meet == [shared]:
                continue
            if meet:
                verb = ("overlap" if adjacent or len(meet) > 1
                        else "touch" if meet[0] in (a, b, c, d) else "cross")
                return f"edges {_edge(i, n)} and {_edge(j, n)} {verb} at {text(meet[0])}"
    if signed_area(poly) == 0:
        return "it has zero area"
    return None


def _edge(i: int, n: int) -> str:
    return f"{i + 1}-{(i + 1) % n + 1}"
