"""Exact 3-D vectors and planes (the worksheet row is :mod:`cgkit.maths.worksheet`).

Decisions stated once
    *Plane from three vertices* (Hearn & Baker's determinant form)::

        A = y₁(z₂ − z₃) + y₂(z₃ − z₁) + y₃(z₁ − z₂)
        B = z₁(x₂ − x₃) + z₂(x₃ − x₁) + z₃(x₁ − x₂)
        C = x₁(y₂ − y₃) + x₂(y₃ − y₁) + x₃(y₁ − y₂)
        D = −x₁(y₂z₃ − y₃z₂) − x₂(y₃z₁ − y₁z₃) − x₃(y₁z₂ − y₂z₁)

    which is (A, B, C) = (V₂ − V₁) × (V₃ − V₁) and D = −N·V₁.  Three
    collinear first vertices give no plane (an error); so does a polygon whose
    other vertices are off that plane.

Glossary: V₁, V₂, V₃ the first three vertices; N = (A, B, C) the plane
normal; D the plane constant; ``side(plane, p)`` = A·x + B·y + C·z + D.

Examples
--------
>>> plane_of(((1, 0, 0), (0, 1, 0), (0, 0, 1)))
(1, 1, 1, -1)
>>> side((1, 1, 1, -1), (1, 1, 1))
2
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction

from cgkit.core.errors import ParamError
from cgkit.core.exact import Number, normalize
from cgkit.core.trace import Expr
from cgkit.maths.polygons import is_convex

Vec3 = tuple[Number, Number, Number]
Plane = tuple[Number, Number, Number, Number]
Polygon3 = tuple[Vec3, ...]


def vec(x: Number, y: Number, z: Number) -> Vec3:
    """A vector with integral fractions as ``int``."""
    return normalize(x), normalize(y), normalize(z)


def polygon3(poly: Sequence[Sequence[Number]]) -> Polygon3:
    """The vertices as exact 3-D points (the CLI gives tuples; tests may give lists)."""
    return tuple(vec(v[0], v[1], v[2]) for v in poly)


def projection(poly: Sequence[Vec3]) -> list[tuple[Number, Number]]:
    """The polygon projected on the view (xy) plane."""
    return [(v[0], v[1]) for v in poly]


def sub(a: Vec3, b: Vec3) -> Vec3:
    """a − b."""
    return vec(a[0] - b[0], a[1] - b[1], a[2] - b[2])


def dot(a: Sequence[Number], b: Sequence[Number]) -> Number:
    """a·b over the first three components (a plane's (A, B, C) is its normal)."""
    return normalize(Fraction(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]))


def cross(a: Vec3, b: Vec3) -> Vec3:
    """a × b (right-handed).

    Examples
    --------
    >>> cross((1, 0, 0), (0, 1, 0))
    (0, 0, 1)
    """
    return vec(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def plane_of(poly: Sequence[Vec3]) -> Plane:
    """(A, B, C, D) of the plane through the first three vertices (H&B's formulas)."""
    (x1, y1, z1), (x2, y2, z2), (x3, y3, z3) = poly[:3]
    a = y1 * (z2 - z3) + y2 * (z3 - z1) + y3 * (z1 - z2)
    b = z1 * (x2 - x3) + z2 * (x3 - x1) + z3 * (x1 - x2)
    c = x1 * (y2 - y3) + x2 * (y3 - y1) + x3 * (y1 - y2)
    d = -x1 * (y2 * z3 - y3 * z2) - x2 * (y3 * z1 - y1 * z3) - x3 * (y1 * z2 - y2 * z1)
    return normalize(a), normalize(b), normalize(c), normalize(d)


def side(plane: Plane, p: Vec3) -> Number:
    """A·x + B·y + C·z + D: 0 on the plane, > 0 on the side N points to."""
    return normalize(Fraction(plane[0] * p[0] + plane[1] * p[1] + plane[2] * p[2] + plane[3]))


def checked_plane(poly: Sequence[Vec3], flag: str) -> Plane:
    """The polygon's plane, or a one-line error when the vertices give none or are not planar."""
    plane = plane_of(poly)
    if plane[:3] == (0, 0, 0):
        raise ParamError(flag, "a polygon whose first three vertices are not collinear",
                         _words(poly))
    if any(side(plane, v) != 0 for v in poly[3:]):
        raise ParamError(flag, "a planar polygon (every vertex on the plane of the first three)",
                         _words(poly))
    return plane


def surface_planes(surfaces: Sequence[Polygon3], convex: bool = False) -> list[Plane]:
    """The planes of the surfaces S1, S2, …, refusing one seen edge-on (C = 0).

    Parameters
    ----------
    surfaces : sequence of polygons
        Planar polygons, in drawing order (the argument ``SURFACES``).
    convex : bool
        Also refuse a surface whose projection on the view plane is not convex.

    Examples
    --------
    >>> surface_planes([((0, 0, 1), (4, 0, 1), (0, 4, 1))])
    [(0, 0, 16, -16)]
    >>> surface_planes([((0, 0, 0), (4, 0, 0), (4, 0, 4))])
    Traceback (most recent call last):
    cgkit.core.errors.ParamError: SURFACES (S1): expected a surface not seen edge-on (C ≠ 0),
    got '0,0,0 4,0,0 4,0,4'
    """
    planes = []
    for i, s in enumerate(surfaces, 1):
        name = f"SURFACES (S{i})"
        plane = checked_plane(s, name)
        if plane[2] == 0 or (convex and not is_convex(projection(s))):
            raise ParamError(name, "a surface not seen edge-on whose projection is convex"
                             if convex else "a surface not seen edge-on (C ≠ 0)", _words(s))
        planes.append(plane)
    return planes


def _words(poly: Sequence[Vec3]) -> str:
    return " ".join(",".join(str(c) for c in v) for v in poly)


def plane_exprs(poly: Sequence[Vec3]) -> tuple[Expr, Expr, Expr, Expr]:
    """The four determinant formulas with the vertices substituted (for the worksheet)."""
    (x1, y1, z1), (x2, y2, z2), (x3, y3, z3) = poly[:3]
    b = {"x1": x1, "y1": y1, "z1": z1, "x2": x2, "y2": y2, "z2": z2, "x3": x3, "y3": y3,
         "z3": z3}

    def e(template: str) -> Expr:
        used = tuple((k, v) for k, v in b.items() if "{" + k + "}" in template)
        return Expr(template, used)

    return (e("{y1}·({z2} − {z3}) + {y2}·({z3} − {z1}) + {y3}·({z1} − {z2})"),
            e("{z1}·({x2} − {x3}) + {z2}·({x3} − {x1}) + {z3}·({x1} − {x2})"),
            e("{x1}·({y2} − {y3}) + {x2}·({y3} − {y1}) + {x3}·({y1} − {y2})"),
            e("−{x1}·({y2}·{z3} − {y3}·{z2}) − {x2}·({y3}·{z1} − {y1}·{z3}) "
              "− {x3}·({y1}·{z2} − {y2}·{z1})"))


PLANE_FORMULAS = ("y₁(z₂ − z₃) + y₂(z₃ − z₁) + y₃(z₁ − z₂)",
                  "z₁(x₂ − x₃) + z₂(x₃ − x₁) + z₃(x₁ − x₂)",
                  "x₁(y₂ − y₃) + x₂(y₃ − y₁) + x₃(y₁ − y₂)",
                  "−x₁(y₂z₃ − y₃z₂) − x₂(y₃z₁ − y₁z₃) − x₃(y₁z₂ − y₂z₁)")
