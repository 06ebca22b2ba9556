"""Back-face detection: the polygon's plane, its normal N and the sign of V·N.

Decisions stated once
    *Viewing* is right-handed with the viewer on the +z side looking along
    −z (Hearn & Baker), so the default viewing direction is V = (0, 0, −1)
    (``--view`` names another).  A polygon is a *back face* when V·N > 0;
    with V = (0, 0, V_z), V_z < 0, V·N = V_z·C and the test is H&B's "back
    face iff C < 0".  V·N = 0 (C = 0) is *edge-on*: H&B do not see it
    either, so it is culled with the back faces (H&B: "C ≤ 0").
    *Normal* N = (A, B, C) from the first three vertices (see
    :mod:`cgkit.maths.space`): front faces are those whose vertices the
    viewer sees counter-clockwise.
    *Second method.*  C is twice the signed area of the polygon projected on
    the xy-plane, so for V = (0, 0, −1) the verdict is the sign of that area
    (tests compare them).

Glossary: V₁, V₂, V₃ the first three vertices; A, B, C, D the plane
coefficients; N = (A, B, C); V the viewing direction (from the eye into the
scene).

Examples
--------
The unit triangle seen from +z, counter-clockwise: a front face.

>>> t = backface(((0, 0, 0), (4, 0, 0), (0, 4, 0)))
>>> t.result["plane"], t.result["vn"], t.result["verdict"]
((0, 0, 16, 0), -16, 'front face')
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated

from cgkit.algorithms.visible.slips import BACKFACE
from cgkit.core.errors import ParamError
from cgkit.core.exact import Number
from cgkit.core.kinds import Point3, Polygon3
from cgkit.core.params import Arg
from cgkit.core.registry import FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import Column, Expr, Table, Trace
from cgkit.maths.space import (
    PLANE_FORMULAS,
    Plane,
    Vec3,
    checked_plane,
    dot,
    plane_exprs,
    polygon3,
    projection,
    side,
)
from cgkit.maths.worksheet import WORK_COLUMNS, WorkRow

VIEW = (0, 0, -1)
"""H&B: the viewer on +z looking along −z."""

LINES = (("plane coefficient", "A", PLANE_FORMULAS[0]),
         ("plane coefficient", "B", PLANE_FORMULAS[1]),
         ("plane coefficient", "C", PLANE_FORMULAS[2]),
         ("plane constant", "D", PLANE_FORMULAS[3]),
         ("viewing test", "V·N", "V_x·A + V_y·B + V_z·C"))
"""The worksheet's lines: what each works out, its symbol and its formula."""


def verdict(vn: Number) -> str:
    """``back face`` (V·N > 0), ``edge-on`` (= 0) or ``front face`` (< 0)."""
    return "back face" if vn > 0 else "edge-on" if vn == 0 else "front face"


@dataclass(frozen=True, slots=True)
class Facing:
    """The back-face test's context: the polygon, its plane and the viewing direction."""

    polygon: tuple[Vec3, ...]
    plane: Plane
    view: Vec3


def backface_step(f: Facing, prev: WorkRow | None, k: int, work: Work) -> WorkRow:
    """Line k of the worksheet: a plane coefficient from the first three vertices, or V·N.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> f = Facing(((0, 0, 0), (4, 0, 0), (0, 4, 0)), (0, 0, 16, 0), VIEW)
    >>> backface_step(f, None, 4, PLAIN).value
    -16
    """
    name, symbol, formula = LINES[k]
    what = work("name", lambda: name)
    sym = work("symbol", lambda: symbol)
    form = work("formula", lambda: formula)
    if k < 4:
        sub = work("substituted", lambda: plane_exprs(f.polygon)[k])
        value = work("value", lambda: f.plane[k])
    else:
        (vx, vy, vz), (a, b, c, _) = f.view, f.plane
        sub = work("substituted", lambda: Expr("{vx}·{a} + {vy}·{b} + {vz}·{c}", (
            ("vx", vx), ("a", a), ("vy", vy), ("b", b), ("vz", vz), ("c", c))))
        value = work("value", lambda: dot(f.view, f.plane))
    return WorkRow(k, what, sym, form, sub, value)


@algorithm("visible", "backface", "Back-face detection",
           summary="Back-face test: plane coefficients A, B, C, D from three vertices, "
                   "N = (A, B, C), V·N and the verdict (V·N > 0 back face; viewing along −z: "
                   "C < 0).",
           example="'0,0,0 0,4,0 4,0,0'", step=backface_step, pictures=FIGURE,
           slips=BACKFACE)
def backface(polygon: Annotated[Polygon3, Arg(
                 "the polygon's vertices in order, 'X,Y,Z X,Y,Z X,Y,Z ...'")], *,
             view: Annotated[Point3, Arg("the viewing direction V (H&B: along −z)")] = VIEW
             ) -> Trace:
    """Back-face test of one polygon.

    Parameters
    ----------
    polygon : sequence of (x, y, z)
        The vertices in order (a planar polygon; the first three not collinear).
    view : (x, y, z)
        The viewing direction V, from the eye into the scene.

    Examples
    --------
    The same triangle listed clockwise faces away from the viewer:

    >>> t = backface(((0, 0, 0), (0, 4, 0), (4, 0, 0)))
    >>> [(s.symbol, s.value) for s in t.steps]
    [('A', 0), ('B', 0), ('C', -16), ('D', 0), ('V·N', 16)]
    >>> t.result["verdict"], t.result["back_face"]
    ('back face', True)
    """
    if tuple(view) == (0, 0, 0):
        raise ParamError("--view", "a non-zero viewing direction", "0,0,0")
    poly = polygon3(polygon)
    plane = checked_plane(poly, "POLYGON")
    ctx = Facing(poly, plane, (view[0], view[1], view[2]))
    steps = unfold(backface_step, ctx, len(LINES))
    vn = steps[-1].value
    assert vn is not None
    on_plane = Table("vertices", "Every vertex in the plane equation A·x + B·y + C·z + D",
                     (Column("i", "i", "i"), Column("vertex", "vertex", r"\text{vertex}", "point"),
                      Column("value", "A·x + B·y + C·z + D", "Ax + By + Cz + D")),
                     tuple({"i": i, "vertex": v, "value": side(plane, v)}
                           for i, v in enumerate(poly, 1)))
    what = verdict(vn)
    notes = [f"V·N {'>' if vn > 0 else '=' if vn == 0 else '<'} 0: {what}"
             + (" (culled)." if vn >= 0 else " (kept).")]
    if tuple(view[:2]) == (0, 0):
        notes.append("V is along the z axis, so only the sign of C matters: back face iff "
                     f"V_z·C > 0 (viewing along {'−' if view[2] < 0 else '+'}z: "
                     f"C {'<' if view[2] < 0 else '>'} 0).")
    return Trace.of(
        f"Back-face test of a {len(poly)}-gon", {"polygon": poly, "view": tuple(view)},
        columns=WORK_COLUMNS, steps=steps,
        result={"plane": plane, "normal": plane[:3], "view": tuple(view), "vn": vn,
                "verdict": what, "back_face": vn >= 0, "pixels": [],
                "shapes": [{"role": "original", "kind": "polygon",
                            "points": projection(poly)}]},
        tables=(on_plane,), notes=tuple(notes), context=ctx)
