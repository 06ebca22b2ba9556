"""Polygon surfaces: the plane equation Ax + By + Cz + D = 0 of a polygon, from three vertices.

Hearn & Baker's polygon tables keep each polygon's plane coefficients; the
visible-surface methods work them out inside (:mod:`cgkit.maths.space`), and
this command exposes them as the exam asks: "find the plane equation of the
polygon through V₁, V₂, V₃, and say on which side of it the point P lies".

Decisions stated once
    *Formulas.*  Hearn & Baker's determinant forms, from the first three
    vertices: A = y₁(z₂ − z₃) + y₂(z₃ − z₁) + y₃(z₁ − z₂), B and C
    cyclically, D = −x₁(y₂z₃ − y₃z₂) − x₂(y₃z₁ − y₁z₃) − x₃(y₁z₂ − y₂z₁).
    *Second form.*  N = (A, B, C) equals (V₂ − V₁) × (V₃ − V₁) and
    D = −N·V₁ (the form many notes use); the worksheet's last lines work
    them out so a student can match either.
    *Orientation.*  Vertices counter-clockwise as seen from outside give N
    pointing out, so a point P with A·x + B·y + C·z + D < 0 is *inside*
    (behind the plane), > 0 *outside* (in front), 0 on it (H&B 10-1).
    *Planarity.*  Further vertices are put into the equation (a vertex table);
    a non-zero value means the polygon is not planar, which a note says —
    it is an answer, not an input error.  Three collinear first vertices
    give no plane and are refused.
    *Exactness.*  Every value is an exact integer or fraction.

Glossary: V₁, V₂, V₃ the first three vertices; A, B, C, D the plane
coefficients; N = (A, B, C) the normal; P a point tested against the plane.

Examples
--------
>>> t = plane(((1, 2, 3), (4, 0, 1), (2, 5, 2)))
>>> t.result["plane"], t.result["normal"]
((8, 1, 11, -43), (8, 1, 11))
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Annotated, Any

from cgkit.core.errors import ParamError
from cgkit.core.kinds import POINTS3, POLYGON3, Kind, Polygon3
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import Column, Expr, Table, Trace
from cgkit.maths.space import (
    PLANE_FORMULAS,
    Plane,
    Vec3,
    cross,
    dot,
    plane_exprs,
    plane_of,
    polygon3,
    side,
    sub,
    vec,
)
from cgkit.maths.worksheet import WorkRow

LINES = (("plane coefficient", "A", PLANE_FORMULAS[0]),
         ("plane coefficient", "B", PLANE_FORMULAS[1]),
         ("plane coefficient", "C", PLANE_FORMULAS[2]),
         ("plane constant", "D", PLANE_FORMULAS[3]),
         ("edge vector", "V₂ − V₁", "(x₂ − x₁, y₂ − y₁, z₂ − z₁)"),
         ("edge vector", "V₃ − V₁", "(x₃ − x₁, y₃ − y₁, z₃ − z₁)"),
         ("normal (second form)", "N", "(V₂ − V₁) × (V₃ − V₁)"),
         ("constant (second form)", "−N·V₁", "−(A·x₁ + B·y₁ + C·z₁)"))
"""The worksheet's lines: H&B's four formulas, then the cross-product form."""


@dataclass(frozen=True, slots=True)
class PlaneRow(WorkRow):
    """A worksheet line: a coefficient in ``value`` or a vector in ``vector``."""

    vector: Vec3 | None = column("vector", r"\text{vector}", kind="point",
                                 aliases=("components", "normal"),
                                 meaning="an edge vector's or the normal's components")


@dataclass(frozen=True, slots=True)
class Polygon:
    """The worksheet's context: the polygon (its first three vertices decide the plane)."""

    vertices: tuple[Vec3, ...]

    @property
    def plane(self) -> Plane:
        """(A, B, C, D) by Hearn & Baker's formulas."""
        return plane_of(self.vertices)


def _edge(v: tuple[Vec3, ...], i: int) -> Expr:
    names = ("xa", "ya", "za", "x1", "y1", "z1")
    return Expr("({xa} − {x1}, {ya} − {y1}, {za} − {z1})",
                tuple(zip(names, (*v[i], *v[0]), strict=True)))


def _blank() -> None:
    """The cell of a line that has none (worked all the same, so a row is whole)."""
    return None


def plane_step(p: Polygon, prev: Any, k: int, work: Work) -> PlaneRow:
    """Line k: A, B, C, D from the vertices, the two edge vectors, their cross product
    (from the line before's V₃ − V₁) and −N·V₁ (from the line before's N).

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> p = Polygon(((1, 0, 0), (0, 1, 0), (0, 0, 1)))
    >>> [plane_step(p, None, k, PLAIN).value for k in range(4)]
    [1, 1, 1, -1]
    """
    name, symbol, formula = LINES[k]
    what = work("name", lambda: name)
    sym = work("symbol", lambda: symbol)
    form = work("formula", lambda: formula)
    v = p.vertices
    nothing: Callable[[], Any] = _blank
    if k < 4:
        cells = (lambda: plane_exprs(v)[k], lambda: p.plane[k], nothing)
    elif k < 6:
        cells = (lambda: _edge(v, k - 3), nothing, lambda: sub(v[k - 3], v[0]))
    elif k == 6:
        e1, e2 = sub(v[1], v[0]), tuple(prev.vector)
        cells = (lambda: Expr("({ax}, {ay}, {az}) × ({bx}, {by}, {bz})",
                              tuple(zip(("ax", "ay", "az", "bx", "by", "bz"), (*e1, *e2),
                                        strict=True))),
                 nothing, lambda: cross(e1, (e2[0], e2[1], e2[2])))
    else:
        n = tuple(prev.vector)
        cells = (lambda: Expr("−({a}·{x} + {b}·{y} + {c}·{z})", (
            ("a", n[0]), ("x", v[0][0]), ("b", n[1]), ("y", v[0][1]), ("c", n[2]),
            ("z", v[0][2]))), lambda: -dot(n, v[0]), nothing)
    subst = work("substituted", cells[0])
    value = work("value", cells[1])
    vector = work("vector", cells[2])
    return PlaneRow(k, what, sym, form, subst, value, vector)


def equation(pl: Plane) -> str:
    """``8x + y + 11z − 43 = 0``: the plane as the notes write it.

    Examples
    --------
    >>> equation((1, -1, 0, -4)), equation((0, 0, 2, 0))
    ('x − y − 4 = 0', '2z = 0')
    """
    out = ""
    for coef, name in zip(pl, ("x", "y", "z", ""), strict=True):
        if coef == 0:
            continue
        size = abs(coef)
        term = f"{'' if size == 1 and name else size}{name}"
        sign = ("−" if coef < 0 else "") if not out else (" − " if coef < 0 else " + ")
        out += sign + term
    return f"{out or 0} = 0"


def _read(kind: Kind, name: str, value: Any) -> Any:
    """A Python caller's text read as the command line reads it (ParamError naming it)."""
    if not isinstance(value, str):
        return value
    try:
        return kind.parse(value)
    except (ValueError, ArithmeticError):
        raise ParamError(name, kind.expected, value) from None


def where(value: Any) -> str:
    """Which side of the plane A·x + B·y + C·z + D = value puts a point (H&B 10-1)."""
    return "on the plane" if value == 0 else "inside (behind)" if value < 0 else \
        "outside (in front)"


def _side_table(key: str, title: str, pl: Plane, points: tuple[Vec3, ...]) -> Table:
    return Table(key, title,
                 (Column("i", "i", "i"), Column("point", "point", r"\text{point}", "point"),
                  Column("value", "A·x + B·y + C·z + D", "Ax + By + Cz + D"),
                  Column("side", "side", r"\text{side}", "text")),
                 tuple({"i": i, "point": q, "value": side(pl, q), "side": where(side(pl, q))}
                       for i, q in enumerate(points, 1)))


@algorithm("surface", "plane", "Plane equation of a polygon",
           summary="Plane equation Ax + By + Cz + D = 0 from three vertices (Hearn & Baker's "
                   "formulas and N = (V₂ − V₁) × (V₃ − V₁), D = −N·V₁), every vertex checked "
                   "in it, and points classified inside/outside.",
           example="'1,2,3 4,0,1 2,5,2' --points 0,0,0 5,5,5", step=plane_step)
def plane(polygon: Annotated[Polygon3, Arg(
              "the polygon's vertices in order, 'X,Y,Z X,Y,Z X,Y,Z ...'")], *,
          points: Annotated[tuple[Vec3, ...] | None, POINTS3,
                            Arg("points to classify: inside, outside or on the plane")]
          = None) -> Trace:
    """The plane equation of a polygon, worked out from its first three vertices.

    Parameters
    ----------
    polygon : sequence of (x, y, z)
        The vertices in order (counter-clockwise seen from outside for N to point out).
    points : sequence of (x, y, z), optional
        Points to classify by the sign of A·x + B·y + C·z + D.

    Examples
    --------
    The plane through (1, 0, 0), (0, 1, 0), (0, 0, 1) is x + y + z − 1 = 0; the
    origin is inside (−1 < 0).

    >>> t = plane(((1, 0, 0), (0, 1, 0), (0, 0, 1)), points=((0, 0, 0),))
    >>> t.result["plane"], t.result["sides"]
    ((1, 1, 1, -1), ['inside (behind)'])
    """
    poly = polygon3(_read(POLYGON3, "POLYGON", polygon))
    ctx = Polygon(poly)
    pl = ctx.plane
    if pl[:3] == (0, 0, 0):
        raise ParamError("POLYGON", "a polygon whose first three vertices are not collinear",
                         " ".join(",".join(map(str, v)) for v in poly))
    steps = unfold(plane_step, ctx, len(LINES))
    pts = () if points is None else tuple(vec(*q) for q in _read(POINTS3, "--points", points))
    off = [i for i, v in enumerate(poly, 1) if side(pl, v) != 0]
    a, b, c, d = pl
    same = steps[6].vector == pl[:3] and steps[7].value == d
    notes = [f"Plane: {equation(pl)}; N = ({a}, {b}, {c}).",
             "The cross-product form gives the same N and D." if same else
             "The cross-product form differs: check the arithmetic."]
    notes.append(f"Not planar: vertex {', '.join(map(str, off))} is off the plane of the "
                 "first three." if off else "Planar: every vertex satisfies the equation.")
    tables = [_side_table("vertices", "Every vertex in the plane equation", pl, poly)]
    if pts:
        tables.append(_side_table("points", "Points against the plane (< 0 inside, > 0 "
                                  "outside)", pl, pts))
    params: dict[str, Any] = {"polygon": poly, **({"points": pts} if pts else {})}
    return Trace.of(
        f"Plane equation of a {len(poly)}-gon", params, columns=columns(PlaneRow), steps=steps,
        result={"plane": pl, "normal": pl[:3], "planar": not off,
                "values": [side(pl, q) for q in pts], "sides": [where(side(pl, q)) for q in pts],
                "pixels": []},
        tables=tuple(tables), notes=tuple(notes), context=ctx)
