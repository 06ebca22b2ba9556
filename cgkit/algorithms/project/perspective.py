"""Perspective projection and vanishing points.

The perspective matrix M is applied to every point as
:mod:`cgkit.algorithms.project.projections` states (it also holds the shared helpers and
the decisions on vectors and input).

Decisions stated once
    *Perspective.*  Hearn & Baker's form: centre of projection (projection
    reference point) (x_prp, y_prp, z_prp), plane z = z_vp,
    d_p = z_prp − z_vp, h = (z_prp − z)/d_p; on the z axis
    x_p = x·d_p/(z_prp − z).  ``--distance D`` puts the centre D behind the plane at
    (0, 0, z_vp − D): onto z = 0 that is x_p = x·d/(z + d).  Foley's form
    (centre at the origin, plane z = d, x_p = x/(z/d)) is
    ``--cop 0,0,0 --plane z=d``.  An off-axis centre adds
    x_h = x + x_prp·(z_vp − z)/d_p.  A point level with the centre (h = 0) has
    no image and is refused; one behind it (h < 0) is projected and noted.
    *Vanishing points.*  The image of the point at infinity (D, 0) of the
    direction D: x_v = x_prp − d_x·d_p/d_z.  Directions parallel to the plane
    (d_z = 0) have none.  The principal vanishing points are those of the
    x, y and z axes: with a plane z = z_vp only the z axis has one
    (one-point perspective).
    *A row, as by hand:* M·P (or M·(D, 0)) row by row, then the image from
    that row's own x_h, y_h and h, so a slip in h carries into it.

Glossary: P = (x, y, z) a given point; k its row; M the projection matrix;
(x_h, y_h, z_h, h) = M·P homogeneous; (x_p, y_p) the projected point;
z_prp, z_vp the centre's z and the plane's; d_p = z_prp − z_vp;
D = (d_x, d_y, d_z) a direction; (x_v, y_v) its vanishing point.

Examples
--------
Perspective with d = 5 (centre (0, 0, −5), plane z = 0): h = z/5 + 1.

>>> t = perspective([(2, 4, 5), (1, 2, 3)], distance=5)
>>> [(s.h, s.xp, s.yp) for s in t.steps]
[(2, 1, 2), (Fraction(8, 5), Fraction(5, 8), Fraction(5, 4))]
>>> vanishing([(1, 0, 1)], distance=5).result["points"]
[(5, 0)]
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated

from cgkit.algorithms.project.projections import (
    _FRACTIONS,
    MAX_POINTS,
    POINT3,
    POINTS,
    Matrix,
    Point3,
    Points,
    _zero,
    apply,
    fail,
    number,
    over,
    point3,
    points3,
    spell_points,
    visible,
)
from cgkit.algorithms.project.rows import (
    Projection,
    ProjectionStep,
    projected_trace,
    projection_step,
)
from cgkit.algorithms.project.slips import PERSPECTIVE, VANISHING
from cgkit.algorithms.transform.conventions import VECTORS
from cgkit.core.conventions import HB, Convention
from cgkit.core.errors import ParamError
from cgkit.core.exact import Number, normalize, parse_number
from cgkit.core.kinds import NUMBER, Kind, listing
from cgkit.core.params import Arg, Param
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Constant, Expr, Trace, check_length

# -- parameter kinds ----------------------------------------------------------------

def parse_plane_z(text: str) -> Number:
    """A projection plane ``z=V`` (or just ``V``).

    Examples
    --------
    >>> parse_plane_z("z = -2"), parse_plane_z("1/2")
    (-2, Fraction(1, 2))
    """
    s = text.strip().replace(" ", "")
    if s[:2].lower() == "z=":
        s = s[2:]
    return parse_number(s)


PLANE_Z = Kind("plane-z", "z=V", "a projection plane z=V such as z=0 or z=-2", parse_plane_z)


@dataclass(frozen=True, slots=True)
class VanishingStep:
    """One direction D, M·(D, 0) and its vanishing point (None when D is parallel to the plane)."""

    k: int = column("k")
    dx: Number = column("d_x", meaning="x of the direction D")
    dy: Number = column("d_y", meaning="y of the direction D")
    dz: Number = column("d_z", meaning="z of the direction D")
    xh: Number = column("xₕ", "x_h", meaning="x_h, the first row of M·(D, 0)")
    yh: Number = column("yₕ", "y_h", meaning="y_h, the second row of M·(D, 0)")
    zh: Number = column("zₕ", "z_h", meaning="z_h, the third row of M·(D, 0)")
    h: Number = column("h", meaning="h: 0 for a direction parallel to the plane")
    xv: Number | None = column("x_v", meaning="x of the vanishing point, x_h/h")
    yv: Number | None = column("y_v", meaning="y of the vanishing point, y_h/h")
    remark: str = column("remark", kind="text",
                         meaning="which axis, and whether it has a vanishing point")


@dataclass(frozen=True, slots=True)
class Directions:
    """The vanishing points' context: the matrix, the directions, and whether they are
    the principal axes (the remarks name them)."""

    m: Matrix
    dirs: tuple[Point3, ...]
    axes: bool

    def remark(self, i: int, h: Number) -> str:
        """Row i's remark: the axis, and parallel to the plane (h = 0) or not."""
        axis = f"{'xyz'[i]} axis: " if self.axes else ""
        if _zero(h):
            return f"{axis}parallel to the plane, no vanishing point"
        return f"{axis}principal vanishing point" if self.axes else ""


def vanishing_step(ctx: Directions, prev: VanishingStep | None, i: int,
                   work: Work) -> VanishingStep:
    """Row k = i: direction k, M·(D, 0) row by row, then x_v = x_h/h, y_v = y_h/h (none
    when this row's h is 0).

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> ctx = Directions(perspective_matrix((0, 0, -5), 0), ((1, 2, 2),), False)
    >>> s = vanishing_step(ctx, None, 0, PLAIN)
    >>> s.h, s.xv, s.yv
    (Fraction(2, 5), Fraction(5, 2), 5)
    """
    dx = work("dx", lambda: ctx.dirs[i][0])
    dy = work("dy", lambda: ctx.dirs[i][1])
    dz = work("dz", lambda: ctx.dirs[i][2])

    def row(j: int) -> Number:
        """Row j of M·(D, 0), for this row's own direction."""
        return apply(ctx.m, (dx, dy, dz, 0))[j]

    xh, yh = work("xh", lambda: row(0)), work("yh", lambda: row(1))
    zh, h = work("zh", lambda: row(2)), work("h", lambda: row(3))
    xv = work("xv", lambda: None if _zero(h) else over(xh, h))
    yv = work("yv", lambda: None if _zero(h) else over(yh, h))
    return VanishingStep(i, dx, dy, dz, xh, yh, zh, h, xv, yv,
                         work("remark", lambda: ctx.remark(i, h)))


# -- perspective ------------------------------------------------------------------------------

Centre = Annotated[Point3 | None, POINT3,
                   Arg("centre of projection X,Y,Z (or give --distance)")]
# ``--d`` was its spelling until the grammar gave each option name one meaning (B-spline's
# ``--d`` is an order): handouts and specs that write it keep working.
Distance = Annotated[Number | None, NUMBER,
                     Arg("distance d of the centre behind the plane: (0, 0, z_vp − d)",
                         ("--d",))]
PlaneZ = Annotated[Number, PLANE_Z, Arg("projection plane z=V")]
DIRECTIONS = listing(POINT3, "directions", f"1 to {MAX_POINTS} directions DX,DY,DZ such as "
                     "1,0,1 1,2,2", hi=MAX_POINTS)
Directions3 = Annotated[tuple[Point3, ...], DIRECTIONS, Arg(
    "directions DX,DY,DZ of parallel lines (default: the x, y and z axes)", ("--direction",))]
_COP = Param("cop", POINT3, "", option=True)
_D = Param("distance", NUMBER, "", option=True)
_PLANE_Z = Param("plane", PLANE_Z, "", option=True)
_DIRECTION = Param("direction", DIRECTIONS, "")


def centre_and_plane(cop: object, d: object, plane: object) -> tuple[Point3, Number]:
    """The centre of projection and z_vp from ``--cop`` or ``--distance``, and ``--plane``."""
    zvp = number(_PLANE_Z, plane)
    if (cop is None) == (d is None):
        raise ParamError("--cop", "either a centre of projection --cop X,Y,Z or a distance "
                         "--distance D", "both" if cop is not None else "neither")
    if d is not None:
        dist = number(_D, d)
        if dist == 0:
            fail(_D, d, "a distance other than 0")
        return (0, 0, normalize(zvp - dist)), zvp
    centre = point3(_COP, cop)
    if centre[2] == zvp:
        fail(_COP, cop, f"a centre of projection off the plane z = {_FRACTIONS.format(zvp)}")
    return centre, zvp


def perspective_matrix(centre: Point3, zvp: Number) -> Matrix:
    """Hearn & Baker's perspective matrix for the centre (x_prp, y_prp, z_prp) and plane z_vp.

    Examples
    --------
    Foley's form: centre at the origin, plane z = d = 4.

    >>> perspective_matrix((0, 0, 0), 4)[2:]
    ((0, 0, 1, 0), (0, 0, Fraction(1, 4), 0))
    """
    a, b, c = centre
    dp = c - zvp

    def q(v: Number) -> Number:
        return over(v, dp)

    return ((1, 0, q(-a), q(a * zvp)), (0, 1, q(-b), q(b * zvp)),
            (0, 0, q(-zvp), q(zvp * c)), (0, 0, q(-1), q(c)))


def _perspective_constants(centre: Point3, zvp: Number) -> list[Constant]:
    a, b, c = centre
    out = [Constant("xprp", "x_prp", "x_{prp}", "", a),
           Constant("yprp", "y_prp", "y_{prp}", "", b)] if (a, b) != (0, 0) else []
    return [*out, Constant("zprp", "z_prp", "z_{prp}", "", c, note="centre of projection"),
            Constant("zvp", "z_vp", "z_{vp}", "", zvp, note="projection plane"),
            Constant("dp", "d_p", "d_p", "z_prp − z_vp", normalize(c - zvp),
                     Expr("{zprp} − {zvp}", (("zprp", c), ("zvp", zvp))))]


def _where(centre: Point3, zvp: Number) -> str:
    return f"{spell_points([centre])}, plane z = {_FRACTIONS.format(zvp)}"


def _formula_notes(centre: Point3, zvp: Number, d: object) -> list[str]:
    notes = ["Hearn & Baker: h = (z_prp − z)/d_p, x_p = x_h/h, y_p = y_h/h; every point "
             "lands on z_p = z_vp."]
    if centre[:2] == (0, 0):
        notes.append("On the z axis: x_p = x·d_p/(z_prp − z), y_p = y·d_p/(z_prp − z).")
    else:
        notes.append("Off-axis centre: x_h = x + x_prp·(z_vp − z)/d_p, "
                     "y_h = y + y_prp·(z_vp − z)/d_p.")
    if d is not None and zvp == 0:
        notes.append("--distance d: centre (0, 0, −d), so x_p = x·d/(z + d), h = z/d + 1.")
    return notes


@algorithm("project", "perspective", "Perspective projection",
           summary="Perspective projection from a centre of projection onto the plane "
                   "z = z_vp.",
           example="2,4,5 1,2,3 3,-3,0 --distance 5", switches=(VECTORS,), step=projection_step,
           examples=("2,4,8 -3,6,12 --cop 0,0,0 --plane z=4",), pictures=FIGURE | ANIMATED,
           slips=PERSPECTIVE)
def perspective(points: Points, *, cop: Centre = None, distance: Distance = None,
                plane: PlaneZ = 0,
                convention: Convention = HB, max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Perspective projection from a centre of projection onto the plane z = z_vp.

    Parameters
    ----------
    points : sequence of (x, y, z), or their text
        The points, in table order.
    cop : (x, y, z), optional
        The centre of projection (projection reference point).
    distance : number, optional
        Instead of ``cop``: the centre at (0, 0, z_vp − d), d the distance.
    plane : number
        z_vp, the projection plane z = z_vp (default 0).
    convention : Convention
        Uses ``vectors`` (how the matrix is written).
    max_steps : int
        Refuse more points than this.

    Examples
    --------
    An off-axis centre (2, 1, −4): the ray to (4, 3, 4) crosses z = 0 halfway.

    >>> perspective([(4, 3, 4)], cop=(2, 1, -4)).result["points"]
    [(3, 2)]
    >>> perspective([(5, 5, 5)], d=5).result["matrix"][3]
    (0, 0, Fraction(1, 5), 1)
    """
    pts = points3(POINTS, points)
    check_length(len(pts), max_steps)
    centre, zvp = centre_and_plane(cop, distance, plane)
    m = perspective_matrix(centre, zvp)
    ctx = Projection(m, visible(m, pts, POINTS))
    steps: tuple[ProjectionStep, ...] = unfold(projection_step, ctx, len(pts))
    notes = _formula_notes(centre, zvp, distance)
    behind = [s.k for s in steps if s.h < 0]
    if behind:
        rows = "Row " if len(behind) == 1 else "Rows "
        notes.append(rows + ", ".join(map(str, behind)) + ": h < 0, behind the centre of "
                     "projection; the image is inverted.")
    return projected_trace(
        f"Perspective projection from {_where(centre, zvp)}",
        {"points": spell_points(pts), "cop": None if cop is None else centre,
         "distance": None if distance is None else number(_D, distance), "plane": zvp},
        convention, _perspective_constants(centre, zvp), columns(ProjectionStep), steps, m,
        [(s.xp, s.yp) for s in steps], notes, ctx)


_AXES = ((1, 0, 0), (0, 1, 0), (0, 0, 1))


@algorithm("project", "vanishing", "Vanishing points",
           summary="Vanishing points of directions under a perspective projection (default: "
                   "x, y, z axes).",
           example="1,0,1 1,2,2 --distance 5", switches=(VECTORS,), step=vanishing_step,
           examples=("--distance 5",), pictures=FIGURE | ANIMATED, slips=VANISHING)
def vanishing(direction: Directions3 = (), *, cop: Centre = None, distance: Distance = None,
              plane: PlaneZ = 0, convention: Convention = HB,
              max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Vanishing points of directions under a perspective projection (default: x, y, z axes).

    Parameters
    ----------
    direction : sequence of (dx, dy, dz), or their text; empty for the axes
        Directions of families of parallel lines.
    cop, distance, plane
        The perspective projection, as in :func:`perspective`.
    convention : Convention
        Uses ``vectors`` (how the matrix is written).
    max_steps : int
        Refuse more directions than this.

    Examples
    --------
    The principal vanishing points for d = 5: only the z axis has one.

    >>> t = vanishing(distance=5)
    >>> t.result["points"]
    [None, None, (0, 0)]
    >>> vanishing([(1, 2, 2)], d=5).result["points"]
    [(Fraction(5, 2), 5)]
    """
    axes = not direction
    dirs = _AXES if axes else points3(_DIRECTION, direction)
    check_length(len(dirs), max_steps)
    centre, zvp = centre_and_plane(cop, distance, plane)
    m = perspective_matrix(centre, zvp)
    if any(dx == dy == dz == 0 for dx, dy, dz in dirs):
        fail(_DIRECTION, "0,0,0", "a direction other than 0,0,0")
    ctx = Directions(m, tuple(dirs), axes)
    steps = unfold(vanishing_step, ctx, len(dirs))
    notes = ["The vanishing point of D is the image of the point at infinity (D, 0): "
             "x_v = x_prp − d_x·d_p/d_z, y_v = y_prp − d_y·d_p/d_z; d_z = 0 gives h = 0."]
    if axes:
        notes.append("A plane z = z_vp gives one-point perspective: only lines along z "
                     "converge, at (x_prp, y_prp).")
    points: list[tuple[Number, Number] | None] = [
        None if s.xv is None or s.yv is None else (s.xv, s.yv) for s in steps]
    return projected_trace(
        f"Vanishing points, centre {_where(centre, zvp)}",
        {"direction": None if axes else spell_points(dirs),
         "cop": None if cop is None else centre,
         "distance": None if distance is None else number(_D, distance), "plane": zvp},
        convention, _perspective_constants(centre, zvp), columns(VanishingStep), steps, m,
        points, notes, ctx)

