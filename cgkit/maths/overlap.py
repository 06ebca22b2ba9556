"""Exact overlap of convex polygons projected on the view plane.

Depth sorting asks whether two projections overlap, area subdivision how a
polygon meets a rectangular area; both reduce to the exact area of the
intersection of two convex polygons (Sutherland–Hodgman against each edge of
the convex clipper).  Touching along an edge or at a point has zero area and
is *not* an overlap: nothing of one hides anything of the other.

Glossary: *subject* the polygon clipped, *clipper* the convex polygon it is
clipped by; both counter-clockwise after :func:`ccw`.

Examples
--------
>>> overlap_area([(0, 0), (4, 0), (0, 4)], [(1, 1), (5, 1), (1, 5)])
2
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction

from cgkit.core.exact import Number, normalize
from cgkit.maths.polygons import Point, cross, signed_area, twice_area


def ccw(poly: Sequence[Point]) -> list[Point]:
    """The vertices counter-clockwise."""
    return list(poly) if twice_area(poly) > 0 else list(reversed(poly))


def clip_convex(subject: Sequence[Point], clipper: Sequence[Point]) -> list[Point]:
    """``subject`` ∩ ``clipper`` (convex clipper; inside = on or left of each edge)."""
    out = list(subject)
    ring = ccw(clipper)
    for i, a in enumerate(ring):
        b = ring[(i + 1) % len(ring)]
        given, out = out, []
        for j, q in enumerate(given):
            p = given[j - 1]
            cp, cq = cross(a, b, p), cross(a, b, q)
            if (cp >= 0) != (cq >= 0):
                t = Fraction(cp) / (cp - cq)  # where pq crosses the line ab
                out.append((normalize(p[0] + t * (q[0] - p[0])),
                            normalize(p[1] + t * (q[1] - p[1]))))
            if cq >= 0:
                out.append(q)
        if not out:
            break
    return out


def overlap_area(p: Sequence[Point], q: Sequence[Point]) -> Number:
    """Exact area of the intersection of two convex polygons (0 when they only touch)."""
    inter = clip_convex(p, q)
    return normalize(abs(Fraction(signed_area(inter)))) if len(inter) >= 3 else 0


def overlaps(p: Sequence[Point], q: Sequence[Point]) -> bool:
    """Do two convex polygons of non-zero area share a region of non-zero area?

    The answer of ``overlap_area(p, q) != 0`` from signs alone, with no intersection
    point made: the interiors are disjoint exactly when the line of some edge of one
    polygon has the whole of the other on its outer side or on the line (the separating
    axis theorem; touching is not overlapping).

    Examples
    --------
    >>> tri = [(0, 0), (4, 0), (0, 4)]
    >>> overlaps(tri, [(1, 1), (5, 1), (1, 5)]), overlaps(tri, [(2, 2), (4, 2), (4, 4)])
    (True, False)
    """
    for ring, other in ((ccw(p), q), (ccw(q), p)):
        for i, a in enumerate(ring):
            b = ring[(i + 1) % len(ring)]
            # A repeated vertex gives no edge, and no line to separate by.
            if a != b and all(cross(a, b, v) <= 0 for v in other):
                return False
    return True
