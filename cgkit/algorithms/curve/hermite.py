"""Hermite curves: a cubic from two end points and the tangents there, exactly.

Hearn & Baker write the segment between P₀ = P(0) and P₁ = P(1) with
tangents T₀ = P′(0), T₁ = P′(1) as

    P(t) = P₀·H₀(t) + P₁·H₁(t) + T₀·H₂(t) + T₁·H₃(t),

    H₀ = 2t³ − 3t² + 1,  H₁ = −2t³ + 3t²,  H₂ = t³ − 2t² + t,  H₃ = t³ − t²,

or in matrix form P(t) = [t³ t² t 1]·M_H·[P₀ P₁ T₀ T₁]ᵀ with

    M_H = [ 2 −2  1  1; −3  3 −2 −1; 0  0  1  0; 1  0  0  0].

Decisions stated once
    *Order of the geometry vector* is Hearn & Baker's (P₀, P₁, T₀, T₁), so
    H₂ and H₃ weight the tangents; some notes order it (P₀, T₀, P₁, T₁) and
    permute the columns of M_H to match -- the curve is the same.
    *Parameters* are exact numbers from 0 to 1, one table row each.
    *Coefficients.*  M_H·G gives the power-form coefficients a, b, c, d of
    P(t) = a·t³ + b·t² + c·t + d; a table lists them with their formulas.

Glossary: P₀, P₁ end points; T₀, T₁ tangent vectors at them; H₀ … H₃ the
Hermite blending functions; G the geometry matrix (one point or vector a row);
a, b, c, d the coefficient vectors; k the row, one per parameter t.

Examples
--------
>>> tr = hermite((0, 0), (4, 0), (2, 4), (2, -4), t=(Fraction(1, 2),))
>>> s = tr.steps[0]
>>> (s.h0, s.h1, s.h2, s.h3), (s.x, s.y)
((Fraction(1, 2), Fraction(1, 2), Fraction(1, 8), Fraction(-1, 8)), (2, 1))
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated, Any, NamedTuple

from cgkit.algorithms.curve.poly import (
    HERMITE_BASIS,
    Poly,
    Ts,
    Vec,
    blend,
    blend_axis,
    padd,
    peval,
    poly_expr,
    polyline,
    pscale,
    shapes,
)
from cgkit.algorithms.curve.slips import HERMITE
from cgkit.core.errors import ParamError
from cgkit.core.exact import EXACT, Number, normalize, spell_point
from cgkit.core.kinds import ExactPoint
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Column, Table, Trace, check_length

BASIS = HERMITE_BASIS
"""H₀ … H₃ as coefficients of 1, t, t², t³."""

M_H: tuple[tuple[int, int, int, int], ...] = (
    (2, -2, 1, 1), (-3, 3, -2, -1), (0, 0, 1, 0), (1, 0, 0, 0))
"""Hearn & Baker's Hermite matrix: row i holds the t^(3−i) coefficients of H₀ … H₃."""

_WEIGHS = ("P₀", "P₁", "T₀", "T₁")
"""What H₀ … H₃ weigh, in Hearn & Baker's order of the geometry vector."""



def _blending(i: int) -> dict[str, Any]:
    """What :func:`column` takes for the blending value H_i(t)."""
    sub = "₀₁₂₃"[i]
    return dict(label=f"H{sub}(t)", latex=f"H_{i}(t)", aliases=(f"h{i}(t)", f"h{i}", f"b{i}(t)"),
                meaning=f"the Hermite blending value H{i}(t), the weight of {_WEIGHS[i]}")


@dataclass(frozen=True, slots=True)
class HermiteStep:
    """One parameter: the four blending values and the point."""

    k: int = column("k")
    t: Number = column("t", given=True, meaning="the parameter t of the row")
    h0: Number = column(**_blending(0))
    h1: Number = column(**_blending(1))
    h2: Number = column(**_blending(2))
    h3: Number = column(**_blending(3))
    x: Number = column("x(t)", aliases=("x", "px(t)", "p(t)x"), meaning="x of the point P(t)")
    y: Number = column("y(t)", aliases=("y", "py(t)", "p(t)y"), meaning="y of the point P(t)")


class Segment(NamedTuple):
    """A Hermite table's context: the geometry (P₀, P₁, T₀, T₁) and the parameters."""

    geometry: tuple[Vec, Vec, Vec, Vec]
    ts: tuple[Number, ...]


def hermite_step(ctx: Segment, prev: HermiteStep | None, k: int, work: Work) -> HermiteStep:
    """Row k: H₀(t_k) … H₃(t_k), then P(t_k) = P₀·H₀ + P₁·H₁ + T₀·H₂ + T₁·H₃ from them.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> hermite_step(Segment(((0, 0), (4, 0), (2, 4), (2, -4)), (Fraction(1, 2),)), None, 0,
    ...              PLAIN)  # doctest: +NORMALIZE_WHITESPACE
    HermiteStep(k=0, t=Fraction(1, 2), h0=Fraction(1, 2), h1=Fraction(1, 2), h2=Fraction(1, 8),
                h3=Fraction(-1, 8), x=2, y=1)
    """
    t = ctx.ts[k]
    h0, h1, h2, h3 = (work(f"h{i}", functools.partial(peval, b, t)) for i, b in enumerate(BASIS))
    x = work("x", lambda: blend_axis(ctx.geometry, (h0, h1, h2, h3), 0))
    y = work("y", lambda: blend_axis(ctx.geometry, (h0, h1, h2, h3), 1))
    return HermiteStep(k, t, h0, h1, h2, h3, x, y)


def _parameters(t: Sequence[Number] | None) -> tuple[Number, ...]:
    if not t:
        raise ParamError("--t", "one or more parameters t from 0 to 1", "nothing")
    for v in t:
        if not 0 <= v <= 1:
            raise ParamError("--t", "a parameter from 0 to 1", v)
    return tuple(normalize(Fraction(v)) for v in t)


def _power(geometry: Sequence[Vec]) -> tuple[list[Vec], tuple[Poly, Poly]]:
    """M_H·G = [a; b; c; d] (row i: the coefficient of t^(3−i)) and x(t), y(t) from them."""
    coeffs = [blend(geometry, row) for row in M_H]
    xs: Poly = ()
    ys: Poly = ()
    for power, c in zip((3, 2, 1, 0), coeffs, strict=True):
        mono: Poly = (*([0] * power), 1)
        xs, ys = padd(xs, pscale(mono, c[0])), padd(ys, pscale(mono, c[1]))
    return coeffs, (xs, ys)


@algorithm("curve", "hermite", "Hermite curve",
           summary="Hermite cubic from end points P0, P1 and tangents T0, T1: the blending "
                   "values H0..H3 and the point P(t) for each t, the matrix form and the "
                   "coefficients, exactly.",
           example="0,0 4,0 2,4 2,-4 --t 0 1/2 1", step=hermite_step,
           pictures=FIGURE | ANIMATED, slips=HERMITE)
def hermite(p0: Annotated[ExactPoint, Arg("the start point P(0)")],
            p1: Annotated[ExactPoint, Arg("the end point P(1)")],
            t0: Annotated[ExactPoint, Arg("the tangent vector P′(0)")],
            t1: Annotated[ExactPoint, Arg("the tangent vector P′(1)")], *,
            t: Ts,
            max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Points of the Hermite cubic with end points P₀, P₁ and tangents T₀, T₁.

    Parameters
    ----------
    p0, p1 : (x, y)
        The end points P(0) and P(1).
    t0, t1 : (x, y)
        The tangent vectors P′(0) and P′(1).
    t : sequence of Number
        Parameters from 0 to 1; one row each.
    max_steps : int
        Refuse traces longer than this.

    Examples
    --------
    At t = 0 and t = 1 the curve passes through the end points:

    >>> tr = hermite((1, 1), (5, 2), (3, 0), (0, 3), t=(0, 1))
    >>> tr.result["points"]
    [(1, 1), (5, 2)]
    >>> tr.result["coefficients"]["a"]
    (-5, 1)
    """
    ts = _parameters(t)
    check_length(len(ts), max_steps)
    geometry = (p0, p1, t0, t1)
    ctx = Segment(geometry, ts)
    steps = unfold(hermite_step, ctx, len(ts))
    coeffs, (xs, ys) = _power(geometry)
    points = [(s.x, s.y) for s in steps]
    picture: list[dict[str, object]] = [
        {"role": "original", "kind": "segment", "points": [p, _end(p, v)],
         "name": "tangent at an end", "labels": [name, ""]}
        for p, v, name in ((p0, t0, "P₀"), (p1, t1, "P₁"))]
    picture += shapes([], polyline((xs, ys), 0, 1, 24), points,
                      [f"t = {EXACT.format(s.t)}" for s in steps])
    return Trace.of(
        f"Hermite curve {spell_point(p0)} → {spell_point(p1)}, "
        f"tangents {spell_point(t0)}, {spell_point(t1)}",
        {"p0": p0, "p1": p1, "t0": t0, "t1": t1, "t": tuple(t)},
        columns=columns(HermiteStep), steps=steps,
        result={"points": points, "t": [s.t for s in steps],
                "coefficients": dict(zip("abcd", coeffs, strict=True)), "pixels": [],
                "shapes": picture},
        tables=(_basis_table(geometry), _coefficient_table(coeffs),
                Table("matrix", "Matrix form P(t) = [t^3 t^2 t 1]·M_H·G",
                      (Column("name", "matrix", r"\text{matrix}", "text"),
                       Column("value", "value", r"\text{value}", "matrix")),
                      ({"name": "M_H", "value": M_H},
                       {"name": "G = [P₀; P₁; T₀; T₁]", "value": geometry},
                       {"name": "M_H·G = [a; b; c; d]", "value": tuple(coeffs)})),
                Table("power", "P(t) in powers of t",
                      (Column("coordinate", "coordinate", r"\text{coordinate}", "text"),
                       Column("poly", "polynomial", r"\text{polynomial}", "expr")),
                      ({"coordinate": "x(t)", "poly": poly_expr(xs)},
                       {"coordinate": "y(t)", "poly": poly_expr(ys)}))),
        notes=("P(t) = P₀·H₀(t) + P₁·H₁(t) + T₀·H₂(t) + T₁·H₃(t); H₀ + H₁ = 1 at every t.",
               "The tangent arrows in the picture are drawn from P₀ to P₀ + T₀ and from P₁ "
               "to P₁ + T₁."),
        context=ctx)


def _end(p: Vec, v: Vec) -> Vec:
    return normalize(Fraction(p[0]) + v[0]), normalize(Fraction(p[1]) + v[1])


def _basis_table(geometry: Sequence[Vec]) -> Table:
    rows = tuple({"h": f"H{'₀₁₂₃'[i]}(t)", "poly": poly_expr(b), "weights": _WEIGHS[i],
                  "vector": geometry[i]} for i, b in enumerate(BASIS))
    columns = (Column("h", "blending function", r"\text{blending function}", "text"),
               Column("poly", "polynomial", r"\text{polynomial}", "expr"),
               Column("weights", "weights", r"\text{weights}", "text"),
               Column("vector", "value", r"\text{value}", "point"))
    return Table("basis", "Hermite blending functions", columns, rows)


def _coefficient_table(coeffs: Sequence[Vec]) -> Table:
    formulas = ("2P₀ − 2P₁ + T₀ + T₁", "−3P₀ + 3P₁ − 2T₀ − T₁", "T₀", "P₀")
    rows = tuple({"name": f"{name} (t^{3 - i})", "formula": f, "value": c}
                 for i, (name, f, c) in enumerate(zip("abcd", formulas, coeffs, strict=True)))
    columns = (Column("name", "coefficient", r"\text{coefficient}", "text"),
               Column("formula", "formula", r"\text{formula}", "text"),
               Column("value", "value", r"\text{value}", "point"))
    return Table("coefficients", "Coefficients P(t) = a·t^3 + b·t^2 + c·t + d", columns, rows)
