"""Bézier curves: Bernstein blending values and de Casteljau's construction, exactly.

A Bézier curve of degree n has n + 1 control points P₀ … Pₙ and is
C(t) = Σₖ B_{k,n}(t)·Pₖ (:mod:`cgkit.algorithms.curve.bernstein`).  de
Casteljau computes the same point by repeated linear interpolation:
Pᵢ⁽⁰⁾ = Pᵢ and Pᵢ⁽ʳ⁾ = (1 − t)·Pᵢ⁽ʳ⁻¹⁾ + t·Pᵢ₊₁⁽ʳ⁻¹⁾; the last level is the
single point C(t) = P₀⁽ⁿ⁾.

Decisions stated once
    *Degree* is the number of control points less one (2 to 16 points),
    the control points being the command's data (``curve bezier 0,0 1,2 3,2
    4,0``; the older ``--points`` still reads).
    *Parameters* are exact numbers from 0 to 1 (``--t 1/3``, ``--t 0.25``);
    ``curve bezier`` takes several (one table row each), ``curve decasteljau``
    one.  Everything is an exact fraction: a third stays 1/3.
    *Rows.*  A Bernstein row works out every blending value at its t, then
    the point from those values; a de Casteljau row takes its two points
    from the level below and interpolates them.  A student's slip in a
    blending value (or in a point copied from the level below) is carried
    into the point of the same row.
    *Subdivision.*  The left edge of de Casteljau's triangle, P₀⁽⁰⁾, P₀⁽¹⁾,
    …, P₀⁽ⁿ⁾, are the control points of the curve on [0, t]; the right edge,
    P₀⁽ⁿ⁾, P₁⁽ⁿ⁻¹⁾, …, Pₙ⁽⁰⁾, those of the curve on [t, 1].
    *Pictures.*  ``result["shapes"]``: the control polygon, de Casteljau's
    intermediate polygons (grey), the curve (sampled exactly) and C(t).

Glossary: n degree; k the row (in ``bezier`` one per parameter t); r de
Casteljau level; i index within a level; left, right the two level-(r − 1)
points a level-r point interpolates.

Examples
--------
The cubic with control points (0, 0), (1, 2), (3, 2), (4, 0) at t = ½:

>>> t = bezier(((0, 0), (1, 2), (3, 2), (4, 0)), t=(Fraction(1, 2),))
>>> [t.steps[0].b0, t.steps[0].b1, t.steps[0].b2, t.steps[0].b3], t.result["points"]
([Fraction(1, 8), Fraction(3, 8), Fraction(3, 8), Fraction(1, 8)], [(2, Fraction(3, 2))])
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import make_dataclass
from fractions import Fraction
from typing import TYPE_CHECKING, Annotated, Any, NamedTuple

from cgkit.algorithms.curve.bernstein import (
    SUB,
    bernstein,
    bernstein_table,
    matrix_tables,
    power_form,
    powers_text,
    weighted_table,
)
from cgkit.algorithms.curve.poly import (
    Control,
    Ts,
    Vec,
    blend_axis,
    control_points,
    parameter,
    polyline,
    shapes,
)
from cgkit.algorithms.curve.slips import BEZIER, DECASTELJAU
from cgkit.core.errors import ParamError
from cgkit.core.exact import Number, normalize, spell_number, spell_point
from cgkit.core.kinds import Real
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Constant, Expr, Trace, check_length

if TYPE_CHECKING:
    from cgkit.algorithms.curve.casteljau import CasteljauStep, Triangle




@functools.cache
def _row_type(n: int) -> Any:
    """The step record of a degree-n curve: k, t, one blending value per control point, x, y."""
    sub = str(n).translate(SUB)
    blends = [(f"b{j}", Number, column(
        f"B{str(j).translate(SUB)},{sub}", f"B_{{{j},{n}}}",
        aliases=(f"b{j},{n}(t)", f"b{j}(t)", f"b{j}"),
        meaning=f"the Bernstein value B_{j},{n}(t), the weight of P{j}")) for j in range(n + 1)]
    return make_dataclass(f"BezierStep{n}", [
        ("k", int, column("k")),
        ("t", Number, column("t", given=True, meaning="the parameter t of the row")),
        *blends,
        ("x", Number, column("x(t)", aliases=("x", "cx", "c(t)x", "px(t)"),
                             meaning="x of the curve point C(t)")),
        ("y", Number, column("y(t)", aliases=("y", "cy", "c(t)y", "py(t)"),
                             meaning="y of the curve point C(t)")),
    ], frozen=True, slots=True)


class Blending(NamedTuple):
    """A Bernstein table's context: the control points and the parameters, one row each."""

    points: tuple[Vec, ...]
    ts: tuple[Number, ...]


def bezier_step(ctx: Blending, prev: Any, k: int, work: Work) -> Any:
    """Row k: every B_{j,n}(t_k), then C(t_k) = Σ B_{j,n}(t_k)·Pⱼ from those values.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> ctx = Blending(((0, 0), (2, 4), (4, 0)), (Fraction(1, 2),))
    >>> bezier_step(ctx, None, 0, PLAIN)  # doctest: +NORMALIZE_WHITESPACE
    BezierStep2(k=0, t=Fraction(1, 2), b0=Fraction(1, 4), b1=Fraction(1, 2), b2=Fraction(1, 4),
                x=2, y=2)
    """
    n, t = len(ctx.points) - 1, ctx.ts[k]
    weights = [work(f"b{j}", functools.partial(bernstein, n, j, t)) for j in range(n + 1)]
    x = work("x", lambda: blend_axis(ctx.points, weights, 0))
    y = work("y", lambda: blend_axis(ctx.points, weights, 1))
    return _row_type(n)(k, t, *weights, x, y)


def _parameters(ts: Sequence[Number] | None) -> tuple[Number, ...]:
    if not ts:
        raise ParamError("--t", "one or more parameters t from 0 to 1", "nothing")
    return tuple(parameter(t, "--t") for t in ts)


@algorithm("curve", "bezier", "Bézier curve (Bernstein form)",
           summary="Bézier curve of any degree: the Bernstein blending values B_{k,n}(t) of "
                   "every control point and the point C(t), for each t given, exactly; the "
                   "matrix form [t^n … t 1]·M_B·G.",
           example="0,0 1,2 3,2 4,0 --t 0 1/4 1/2 3/4 1", step=bezier_step,
           pictures=FIGURE | ANIMATED, slips=BEZIER)
def bezier(points: Control, *,
           t: Ts,
           max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Points of a Bézier curve from the Bernstein blending functions.

    Parameters
    ----------
    points : sequence of (x, y)
        The control points P₀ … Pₙ (2 to 16).
    t : sequence of Number
        Parameters from 0 to 1; one table row each.
    max_steps : int
        Refuse traces longer than this.

    Examples
    --------
    A quadratic at t = 0, ½, 1: the ends are interpolated.

    >>> tr = bezier(((0, 0), (2, 4), (4, 0)), t=(0, Fraction(1, 2), 1))
    >>> tr.result["points"]
    [(0, 0), (2, 2), (4, 0)]
    >>> [(s.b0, s.b1, s.b2) for s in tr.steps][1]
    (Fraction(1, 4), Fraction(1, 2), Fraction(1, 4))
    """
    pts = control_points(points, "POINTS", 2)
    ts = _parameters(t)
    check_length(len(ts), max_steps)
    n = len(pts) - 1
    ctx = Blending(pts, ts)
    steps = unfold(bezier_step, ctx, len(ts))
    curve_points: list[Vec] = [(s.x, s.y) for s in steps]
    weighted = [weighted_table(s.k, s.t, pts, [getattr(s, f"b{j}") for j in range(n + 1)],
                               (s.x, s.y)) for s in steps]
    matrix, matrix_points = matrix_tables(ts, pts)
    m_b, m_g = matrix.rows[0]["value"], matrix.rows[2]["value"]  # M_B and M_B·G, worked out once
    notes = ["C(t) = Σₖ B_{k,n}(t)·Pₖ; the blending values of each row add up to 1, so C(t) "
             "lies in the convex hull of the control points.",
             f"C(0) = P₀ = {spell_point(pts[0])} and C(1) = Pₙ = {spell_point(pts[-1])} (endpoint "
             "interpolation).",
             f"Matrix form: C(t) = {powers_text(n)}·M_B·G; T·M_B is the row of Bernstein "
             "values and M_B·G the coefficients of the powers of t."]
    return Trace.of(
        f"Bézier curve of degree {n}: " + " ".join(spell_point(p) for p in pts),
        {"points": pts, "t": ts},
        constants=(Constant("n", "n", "n", "number of control points − 1", n,
                            Expr("{m} − 1", (("m", n + 1),)), note="the degree"),),
        columns=columns(_row_type(n)), steps=steps,
        result={"points": curve_points, "t": list(ts), "degree": n, "pixels": [],
                "basis_matrix": m_b, "coefficients": m_g,
                "matrix_points": [r["point"] for r in matrix_points.rows],
                "shapes": shapes(pts, polyline(power_form(pts), 0, 1, 24), curve_points,
                                 [f"t = {spell_number(v)}" for v in ts])},
        tables=(bernstein_table(n), *weighted, matrix, matrix_points),
        notes=tuple(notes), context=ctx)


def casteljau_step(tri: Triangle, prev: CasteljauStep | None, k: int,
                   work: Work) -> CasteljauStep:
    """Row k of de Casteljau's triangle (:func:`cgkit.algorithms.curve.casteljau.casteljau_step`).

    Examples
    --------
    >>> from cgkit.algorithms.curve.casteljau import Triangle
    >>> from cgkit.core.steps import PLAIN
    >>> tri = Triangle(((0, 0), (3, 6)), Fraction(1, 3), (((0, 0), (3, 6)),))
    >>> casteljau_step(tri, None, 2, PLAIN)
    CasteljauStep(k=2, level=1, i=0, left=(0, 0), right=(3, 6), point=(1, 2))
    """
    # Imported when a row is worked, so that curve bezier does not build de Casteljau's record.
    from cgkit.algorithms.curve.casteljau import casteljau_step as step

    return step(tri, prev, k, work)


@algorithm("curve", "decasteljau", "de Casteljau's construction",
           summary="de Casteljau's triangle at t, level by level (exact fractions), the point "
                   "C(t) and the control points of the two halves.",
           example="0,0 1,2 3,2 4,0 --t 1/3", step=casteljau_step,
           pictures=FIGURE | ANIMATED, slips=DECASTELJAU)
def decasteljau(points: Control, *, t: Annotated[Real, Arg("the parameter t from 0 to 1")],
                max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """de Casteljau's triangle at one parameter t, level by level, and the two halves.

    Parameters
    ----------
    points : sequence of (x, y)
        The control points P₀ … Pₙ (2 to 16).
    t : Number
        The parameter, from 0 to 1.
    max_steps : int
        Refuse traces longer than this.

    Examples
    --------
    >>> tr = decasteljau(((0, 0), (1, 2), (3, 2), (4, 0)), t=Fraction(1, 2))
    >>> [s.point for s in tr.steps if s.level == 2]
    [(Fraction(5, 4), Fraction(3, 2)), (Fraction(11, 4), Fraction(3, 2))]
    >>> tr.result["left"]
    [(0, 0), (Fraction(1, 2), 1), (Fraction(5, 4), Fraction(3, 2)), (2, Fraction(3, 2))]
    """
    pts = control_points(points, "POINTS", 2)
    tt = parameter(t, "--t")
    n = len(pts) - 1
    check_length((n + 1) * (n + 2) // 2, max_steps)
    # Imported here: the Bernstein command, declared beside this one, has no de Casteljau rows.
    from cgkit.algorithms.curve.casteljau import CasteljauStep, casteljau_shapes, halves, triangle

    tri, steps = triangle(pts, tt)
    c = tri.levels[-1][0]
    left, right = halves(tri)
    return Trace.of(
        f"de Casteljau at t = {spell_number(tt)}: " + " ".join(spell_point(p) for p in pts),
        {"points": pts, "t": tt},
        constants=(Constant("n", "n", "n", "number of control points − 1", n,
                            Expr("{m} − 1", (("m", n + 1),)), note="the degree: n levels"),
                   Constant("one_minus_t", "1 − t", "1 - t", "", normalize(1 - Fraction(tt)),
                            Expr("1 − {t}", (("t", tt),)),
                            note="P_i^(r) = (1 − t)·P_i^(r−1) + t·P_{i+1}^(r−1)")),
        columns=columns(CasteljauStep), steps=steps,
        result={"point": c, "left": [r["point"] for r in left.rows],
                "right": [r["point"] for r in right.rows], "degree": n, "pixels": [],
                "shapes": casteljau_shapes(tri, steps),
                "marks": [{"role": "viewport", "kind": "point", "points": [s.point],
                           "step": s.k, "labels": [f"P_{s.i}^({s.level})"],
                           "name": "point computed in its row"}
                          for s in steps if s.level > 0]},
        tables=(left, right), group="level",
        notes=(f"C({spell_number(tt)}) = P_0^({n}) = {spell_point(c)}, "
               "the same point as the Bernstein form.",),
        context=tri)
