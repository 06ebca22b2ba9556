"""Parallel projections: orthographic and oblique (cavalier, cabinet).

Each is a 4×4 matrix M applied to every point as :mod:`cgkit.algorithms.project.projections`
states (it also holds the shared helpers and the decisions on vectors, exact
angles and input).

Decisions stated once
    *Orthographic.*  Onto a coordinate plane named by its two axes, which are
    the 2-D coordinates in the order named: ``xy`` front view (x_p, y_p) =
    (x, y), ``yz`` side view (y, z), ``zx`` or ``xz`` top view.  M is the
    identity with the dropped coordinate's row zeroed.
    *Oblique.*  Hearn & Baker (C version, §12-3), onto z = 0:
    x_p = x + z·L₁cos φ, y_p = y + z·L₁sin φ with L₁ = 1/tan α (α the angle
    between projectors and plane).  Cavalier L₁ = 1 (α = 45°), cabinet
    L₁ = 1/2 (tan α = 2, α ≈ 63.43°); L₁ = 0 is the orthographic front view.

Glossary: P = (x, y, z) a given point; k its row; M the projection matrix;
(x_p, y_p) the projected point; φ oblique angle; L₁ = 1/tan α oblique factor.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated

from cgkit.algorithms.project.projections import (
    _FRACTIONS,
    POINTS,
    Matrix,
    Points,
    Real,
    Surd,
    _zero,
    cos_sin,
    fail,
    number,
    parsed,
    points3,
    real_value,
    spell_points,
    visible,
)
from cgkit.algorithms.project.rows import (
    Projection,
    ProjectionStep,
    projected_trace,
    projection_step,
)
from cgkit.algorithms.project.slips import CABINET, CAVALIER, OBLIQUE, ORTHOGRAPHIC
from cgkit.algorithms.transform.conventions import VECTORS
from cgkit.core.conventions import HB, Convention
from cgkit.core.exact import Number
from cgkit.core.kinds import NUMBER, Kind
from cgkit.core.params import Arg, Param
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Column, Constant, Expr, Trace, check_length

# -- parameter kinds ----------------------------------------------------------------

def parse_plane(text: str) -> str:
    """A coordinate plane named by the two axes it keeps, in order: ``xy``, ``yz``, ``zx``."""
    s = text.strip().lower()
    if len(s) != 2 or not set(s) <= set("xyz") or s[0] == s[1]:
        raise ValueError(text)
    return s


PLANE = Kind("plane", "UV", "a coordinate plane xy, yz or zx (the two axes kept, in order)",
             parse_plane)


# -- oblique factors ---------------------------------------------------------------

def _scaled(r: Real, q: Number) -> Real:
    if isinstance(r, Surd):
        return r.times(q)
    return Surd.of(0) if _zero(q) else float(q) * r


def _note_value(r: Real) -> str:
    return f"= {r}, irrational: a float" if isinstance(r, Surd) and not r.rational else ""


@dataclass(frozen=True, slots=True)
class ObliqueStep(ProjectionStep):
    """A :class:`ProjectionStep` with the projected point written exactly (``1 + √2/2``)."""

    exact: str = column("exact (xₚ, yₚ)", "(x_p, y_p)", kind="text",
                        meaning="the projected point exactly, as a + b√n")


@dataclass(frozen=True, slots=True)
class Oblique:
    """An oblique projection's context: the projection and, where cos φ or sin φ is
    irrational, L₁cos φ and L₁sin φ exactly for the ``exact`` column (else None)."""

    projection: Projection
    exact: tuple[Surd, Surd] | None


def oblique_step(ctx: Oblique, prev: ProjectionStep | None, i: int,
                 work: Work) -> ProjectionStep:
    """Row k = i: the point projected (:func:`projection_step`), then written exactly
    from this row's x, y, z: (x + z·L₁cos φ, y + z·L₁sin φ).

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> c, s = cos_sin(45)
    >>> ctx = Oblique(Projection(((1, 0, 0.5, 0), (0, 1, 0.5, 0), (0, 0, 0, 0), (0, 0, 0, 1)),
    ...                          ((2, 0, 2),)), (c.times(Fraction(1, 2)), s.times(Fraction(1, 2))))
    >>> oblique_step(ctx, None, 0, PLAIN).exact
    '(2 + √2/2, √2/2)'
    """
    r = projection_step(ctx.projection, prev, i, work)
    if ctx.exact is None:
        return r
    c, s = ctx.exact
    exact = work("exact", lambda: f"({c.times(r.z).plus(r.x)}, {s.times(r.z).plus(r.y)})")
    return ObliqueStep(r.k, r.x, r.y, r.z, r.xh, r.yh, r.zh, r.h, r.xp, r.yp, exact)


# -- parallel projections -------------------------------------------------------------------

Plane = Annotated[str, PLANE, Arg("plane kept: xy (front), yz (side), zx or xz (top)")]
Angle = Annotated[Number, NUMBER, Arg("oblique angle φ in degrees (30 and 45 are the usual)")]
Factor = Annotated[Number, NUMBER,
                   Arg("L1 = 1/tan α: 1 cavalier, 1/2 cabinet, 0 orthographic")]
_PLANE = Param("plane", PLANE, "", option=True)
_ANGLE = Param("angle", NUMBER, "", option=True)
_FACTOR = Param("factor", NUMBER, "", option=True)
_CUBE = "0,0,0 1,0,0 1,1,0 0,1,0 0,0,1 1,0,1 1,1,1 0,1,1"


@algorithm("project", "orthographic", "Orthographic projection",
           summary="Orthographic projection onto a coordinate plane: drop the third coordinate.",
           example=f"{_CUBE} --plane xy", switches=(VECTORS,), step=projection_step,
           pictures=FIGURE | ANIMATED, slips=ORTHOGRAPHIC)
def orthographic(points: Points, *, plane: Plane = "xy", convention: Convention = HB,
                 max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Orthographic projection onto a coordinate plane: drop the third coordinate.

    Parameters
    ----------
    points : sequence of (x, y, z), or their text
        The points, in table order.
    plane : str
        The two coordinates kept, in order: ``xy`` (z = 0, front), ``yz``
        (x = 0, side), ``zx`` or ``xz`` (y = 0, top).
    convention : Convention
        Uses ``vectors`` (how the matrix is written).
    max_steps : int
        Refuse more points than this.

    Examples
    --------
    The top of the unit cube seen from the side:

    >>> t = orthographic([(0, 0, 1), (1, 1, 1)], plane="yz")
    >>> t.result["points"], [(s.xh, s.yh, s.zh, s.h) for s in t.steps]
    ([(0, 1), (1, 1)], [(0, 0, 1, 1), (0, 1, 1, 1)])
    """
    pts = points3(POINTS, points)
    check_length(len(pts), max_steps)
    uv = parsed(_PLANE, plane)
    if not isinstance(uv, str):
        fail(_PLANE, plane)
    uv = parse_plane(uv)
    i, j = "xyz".index(uv[0]), "xyz".index(uv[1])
    dropped = ({0, 1, 2} - {i, j}).pop()
    m: Matrix = tuple(tuple(1 if r == c and r != dropped else 0 for c in range(4))
                      for r in range(4))
    ctx = Projection(m, visible(m, pts, POINTS), (i, j))
    steps = unfold(projection_step, ctx, len(pts))
    u, v, w = uv[0], uv[1], "xyz"[dropped]
    return projected_trace(
        f"Orthographic projection onto the {uv} plane ({w} = 0)",
        {"points": spell_points(pts), "plane": uv}, convention, (),
        columns(ProjectionStep), steps, m, [(s.xp, s.yp) for s in steps],
        [f"x_p = {u}, y_p = {v}: the {w} coordinate is dropped ({w}_h = 0)."], ctx)


@algorithm("project", "oblique", "Oblique projection",
           summary="Oblique parallel projection onto z = 0: x_p = x + z·L₁cos φ, "
                   "y_p = y + z·L₁sin φ.",
           example="0,0,1 1,1,1 --angle 30 --factor 1/2", switches=(VECTORS,),
           step=oblique_step, pictures=FIGURE | ANIMATED, slips=OBLIQUE)
def oblique(points: Points, *, angle: Angle = 45, factor: Factor = 1,
            convention: Convention = HB, max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Oblique parallel projection onto z = 0: x_p = x + z·L₁cos φ, y_p = y + z·L₁sin φ.

    Parameters
    ----------
    points : sequence of (x, y, z), or their text
        The points, in table order.
    angle : number
        φ in degrees, the direction the receding (z) edges are drawn in.
    factor : number
        L₁ = 1/tan α: 1 cavalier, 1/2 cabinet, 0 orthographic.
    convention : Convention
        Uses ``vectors`` (how the matrix is written).
    max_steps : int
        Refuse more points than this.

    Examples
    --------
    Cabinet at φ = 30°: sin 30° = 1/2 keeps y_p exact, √3/4 makes x_p a float.

    >>> t = oblique([(1, 1, 1)], angle=30, factor=Fraction(1, 2))
    >>> s = t.steps[0]
    >>> s.yp, round(s.xp, 6), s.exact
    (Fraction(5, 4), 1.433013, '(1 + √3/4, 5/4)')
    >>> oblique([(1, 2, 4)], angle=90, factor=1).result["points"]
    [(1, 6)]
    """
    return _oblique(points, angle, factor, convention, max_steps, "oblique")


def _oblique(points: object, angle: object, factor: object, convention: Convention,
             max_steps: int, asked: str) -> Trace:
    """The oblique projection under the name it is asked for (cavalier and cabinet fix L₁)."""
    pts = points3(POINTS, points)
    check_length(len(pts), max_steps)
    phi, l1 = number(_ANGLE, angle), number(_FACTOR, factor)
    cos, sin = cos_sin(phi)
    c, s = _scaled(cos, l1), _scaled(sin, l1)
    cv, sv = real_value(c), real_value(s)
    m: Matrix = ((1, 0, cv, 0), (0, 1, sv, 0), (0, 0, 0, 0), (0, 0, 0, 1))
    surds = (c, s) if isinstance(c, Surd) and isinstance(s, Surd) else None
    irrational = surds is not None and not (surds[0].rational and surds[1].rational)
    ctx = Oblique(Projection(m, visible(m, pts, POINTS)), surds if irrational else None)
    steps = unfold(oblique_step, ctx, len(pts))
    shown: tuple[Column, ...] = columns(ObliqueStep if irrational else ProjectionStep)
    notes = ["Hearn & Baker: x_p = x + z·L₁cos φ, y_p = y + z·L₁sin φ onto z = 0 (z_h = 0)."]
    if irrational:
        notes.append("Irrational cos/sin are floats; the exact column writes each point "
                     "as a + b√n.")
    elif isinstance(cos, float):
        notes.append(f"cos and sin of {_FRACTIONS.format(phi)}° are floats (math.cos).")
    name = {Fraction(1): "cavalier", Fraction(1, 2): "cabinet", Fraction(0): "orthographic"}
    kind = name.get(Fraction(l1), "oblique")
    alpha: Number = (90 if l1 == 0 else 45 if abs(l1) == 1
                     else math.degrees(math.atan(1 / float(l1))))
    constants = [
        Constant("phi", "φ", r"\phi", "", phi, unit="°"),
        Constant("L1", "L₁", "L_1", "1 / tan α", l1,
                 note="cavalier L₁ = 1, cabinet L₁ = 1/2"),
        Constant("alpha", "α", r"\alpha", "arctan(1 / L₁)", alpha,
                 Expr("arctan(1 / {L1})", (("L1", l1),)) if l1 else None, unit="°",
                 note="angle between projectors and the plane"),
        Constant("cos", "cos φ", r"\cos\phi", f"cos {_FRACTIONS.format(phi)}°",
                 real_value(cos), note=_note_value(cos)),
        Constant("sin", "sin φ", r"\sin\phi", f"sin {_FRACTIONS.format(phi)}°",
                 real_value(sin), note=_note_value(sin)),
        Constant("L1cos", "L₁cos φ", r"L_1\cos\phi", "", cv,
                 Expr("{L1} × {cos}", (("L1", l1), ("cos", real_value(cos)))),
                 note=_note_value(c)),
        Constant("L1sin", "L₁sin φ", r"L_1\sin\phi", "", sv,
                 Expr("{L1} × {sin}", (("L1", l1), ("sin", real_value(sin)))),
                 note=_note_value(s)),
    ]
    return projected_trace(
        f"Oblique ({kind}) projection, φ = {_FRACTIONS.format(phi)}°, "
        f"L₁ = {_FRACTIONS.format(l1)}",
        {"points": spell_points(pts), "angle": phi,
         **({"factor": l1} if asked == "oblique" else {})},
        convention, constants, shown, steps, m, [(r.xp, r.yp) for r in steps], notes, ctx)


@algorithm("project", "cavalier", "Cavalier projection",
           summary="Cavalier projection: oblique with L₁ = 1 (α = 45°), receding edges at full "
                   "length.",
           example="0,0,1 1,1,1 --angle 45", switches=(VECTORS,), step=oblique_step,
           pictures=FIGURE | ANIMATED, slips=CAVALIER)
def cavalier(points: Points, *, angle: Angle = 45, convention: Convention = HB,
             max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Cavalier projection: oblique with L₁ = 1 (α = 45°), receding edges at full length.

    Examples
    --------
    >>> cavalier([(0, 0, 1)]).steps[0].exact
    '(√2/2, √2/2)'
    """
    return _oblique(points, angle, 1, convention, max_steps, "cavalier")


@algorithm("project", "cabinet", "Cabinet projection",
           summary="Cabinet projection: oblique with L₁ = 1/2 (tan α = 2), receding edges at "
                   "half length.",
           example="0,0,1 1,1,1 --angle 45", switches=(VECTORS,), step=oblique_step,
           pictures=FIGURE | ANIMATED, slips=CABINET)
def cabinet(points: Points, *, angle: Angle = 45, convention: Convention = HB,
            max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Cabinet projection: oblique with L₁ = 1/2 (tan α = 2), receding edges at half length.

    Examples
    --------
    >>> cabinet([(1, 0, 2)]).steps[0].exact
    '(1 + √2/2, √2/2)'
    """
    return _oblique(points, angle, Fraction(1, 2), convention, max_steps, "cabinet")

