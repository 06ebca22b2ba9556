"""Kochanek–Bartels splines: cardinal splines with tension, continuity and bias, exactly.

Hearn & Baker §10-8: the segment from P_k to P_{k+1} is the Hermite cubic
with P(0) = P_k, P(1) = P_{k+1} and the tangents

    P′(0) = ½(1 − t)·[(1 + b)(1 − c)·(P_k − P_{k−1}) + (1 − b)(1 + c)·(P_{k+1} − P_k)],
    P′(1) = ½(1 − t)·[(1 + b)(1 + c)·(P_{k+1} − P_k) + (1 − b)(1 − c)·(P_{k+2} − P_{k+1})],

t the tension, c the continuity and b the bias.  With t = c = b = 0 both
are (P_{k+1} − P_{k−1})/2 and (P_{k+2} − P_k)/2: the Catmull–Rom spline.

Decisions stated once
    *Which sign of c.*  Kochanek and Bartels' paper starts a segment with
    the outgoing tangent at P_k, (1 + b)(1 + c) on P_k − P_{k−1}, and ends it
    with the incoming one at P_{k+1}, (1 + b)(1 − c) on P_{k+1} − P_k; that is
    Hearn & Baker's pair with c negated.  ``kb_tangents`` names the two
    (conventions row 27); only c ≠ 0 tells them apart.
    *Segments and rows* as ``curve cardinal``: k = 1 … n − 2, each at every u
    given; a row holds the Hermite blending values H₀ … H₃ at u and the point
    P(u) = P_k·H₀ + P_{k+1}·H₁ + P′(0)·H₂ + P′(1)·H₃ from them.

Glossary: t tension; c continuity; b bias; k the segment (from P_k to
P_{k+1}); u the local parameter; H₀ … H₃ the Hermite blending values.

Examples
--------
>>> tr = kochanek_bartels(((0, 0), (1, 2), (3, 2), (4, 0)), u=(Fraction(1, 2),))
>>> tr.result["points"]  # Catmull–Rom's point
[(2, Fraction(9, 4))]
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated, Any, NamedTuple

from cgkit.algorithms.curve.constraints import CARDINAL
from cgkit.algorithms.curve.conventions import KB_TANGENTS, continuity_sign
from cgkit.algorithms.curve.poly import (
    HERMITE_BASIS,
    Control,
    Params,
    Poly,
    Vec,
    blend_axis,
    control_points,
    padd,
    peval,
    poly_expr,
    pscale,
    shapes,
    u_parameters,
    vpoly_eval,
)
from cgkit.algorithms.curve.segments import SegmentRow
from cgkit.core.conventions import HB, Convention
from cgkit.core.exact import EXACT, Number, normalize
from cgkit.core.kinds import Real
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Column, Constant, Expr, Table, Trace, check_length


def _h(i: int) -> dict[str, Any]:
    """What :func:`column` takes for Hermite's blending value H_i(u)."""
    return dict(label=f"H{'₀₁₂₃'[i]}(u)", latex=f"H_{i}(u)", aliases=(f"h{i}(u)", f"h{i}"),
                meaning=f"the Hermite blending value H{i}(u)")


@dataclass(frozen=True, slots=True)
class KochanekStep(SegmentRow):
    """One segment at one u: the Hermite blending values and the point."""

    h0: Number = column(**_h(0))
    h1: Number = column(**_h(1))
    h2: Number = column(**_h(2))
    h3: Number = column(**_h(3))
    x: Number = column("x(u)", aliases=("x", "px(u)"), meaning="x of the point P(u)")
    y: Number = column("y(u)", aliases=("y", "py(u)"), meaning="y of the point P(u)")


Geometry = tuple[Vec, Vec, Vec, Vec]


class Segments(NamedTuple):
    """The table's context: each segment's Hermite geometry (P_k, P_k+1, P′(0), P′(1)), rows."""

    geometry: dict[int, Geometry]
    rows: tuple[tuple[int, Number], ...]


def kochanek_step(ctx: Segments, prev: KochanekStep | None, k: int,
                  work: Work) -> KochanekStep:
    """Row k: H₀(u) … H₃(u), then P(u) = P_k·H₀ + P_{k+1}·H₁ + P′(0)·H₂ + P′(1)·H₃.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> ctx = Segments({1: ((1, 2), (3, 2), (3, 0), (3, -4))}, ((1, Fraction(1, 2)),))
    >>> kochanek_step(ctx, None, 0, PLAIN).y
    Fraction(5, 2)
    """
    seg, u = ctx.rows[k]
    h0, h1, h2, h3 = (work(f"h{i}", functools.partial(peval, b, u))
                      for i, b in enumerate(HERMITE_BASIS))
    x = work("x", lambda: blend_axis(ctx.geometry[seg], (h0, h1, h2, h3), 0))
    y = work("y", lambda: blend_axis(ctx.geometry[seg], (h0, h1, h2, h3), 1))
    return KochanekStep(k, seg, u, h0, h1, h2, h3, x, y)


def tangents(points: Sequence[Vec], seg: int, tcb: tuple[Number, Number, Number],
             sign: int = 1) -> tuple[Vec, Vec]:
    """P′(0) and P′(1) of segment k (``sign`` −1: the paper's pairing, c negated).

    Examples
    --------
    >>> tangents(((0, 0), (1, 2), (3, 2), (4, 0)), 1, (0, 0, 0))  # (P2 − P0)/2, (P3 − P1)/2
    ((Fraction(3, 2), 1), (Fraction(3, 2), -1))
    """
    t, c, b = (Fraction(v) for v in tcb)
    c *= sign
    half = (1 - t) / 2
    p = points

    def comb(i: int, wa: Fraction, wb: Fraction) -> Vec:
        # wa weighs the chord into P_i, wb the chord out of it
        x, y = (normalize(half * (wa * (p[i][j] - p[i - 1][j]) + wb * (p[i + 1][j] - p[i][j])))
                for j in (0, 1))
        return x, y
    return (comb(seg, (1 + b) * (1 - c), (1 - b) * (1 + c)),
            comb(seg + 1, (1 + b) * (1 + c), (1 - b) * (1 - c)))


def _poly(g: Geometry) -> tuple[Poly, Poly]:
    xs: Poly = ()
    ys: Poly = ()
    for basis, v in zip(HERMITE_BASIS, g, strict=True):
        xs, ys = padd(xs, pscale(basis, v[0])), padd(ys, pscale(basis, v[1]))
    return xs, ys


Shape = Annotated[Real, Arg("the tension t")]


@algorithm("curve", "kochanek-bartels", "Kochanek–Bartels spline",
           summary="Kochanek–Bartels spline with tension t, continuity c and bias b (Hearn & "
                   "Baker): each segment's end tangents from the formulas, the Hermite blending "
                   "values and P(u) for every u on every segment, exactly.",
           example="0,0 1,2 3,2 4,0 --tension 0 --continuity 1/2 --bias 0 --u 0 1/2 1",
           switches=(KB_TANGENTS,), step=kochanek_step, pictures=FIGURE | ANIMATED,
           constraints=CARDINAL)
def kochanek_bartels(points: Control, *, tension: Shape = 0,
                     continuity: Annotated[Real, Arg("the continuity c")] = 0,
                     bias: Annotated[Real, Arg("the bias b")] = 0, u: Params,
                     convention: Convention = HB,
                     max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Points of the Kochanek–Bartels spline through P₁ … P_{n−1}.

    Parameters
    ----------
    points : sequence of (x, y)
        The control points P₀ … Pₙ (4 to 16).
    tension, continuity, bias : Number
        t, c and b (all 0: Catmull–Rom).
    u : sequence of Number
        Parameters from 0 to 1; one row per segment and u.
    convention : Convention
        Uses ``kb_tangents``.
    max_steps : int
        Refuse traces longer than this.

    Examples
    --------
    >>> tr = kochanek_bartels(((0, 0), (1, 2), (3, 2), (4, 0)), continuity=Fraction(1, 2),
    ...                       u=(Fraction(1, 2),))
    >>> tr.result["segments"][0]["tangents"], tr.result["points"]
    (((Fraction(7, 4), Fraction(1, 2)), (Fraction(7, 4), Fraction(-1, 2))), [(2, Fraction(17, 8))])
    """
    pts = control_points(points, "POINTS", 4)
    us = u_parameters(u)
    tcb = (normalize(Fraction(tension)), normalize(Fraction(continuity)),
           normalize(Fraction(bias)))
    segs = range(1, len(pts) - 2)
    check_length(len(segs) * len(us), max_steps)
    sign = continuity_sign(convention)
    geometry = {k: (pts[k], pts[k + 1], *tangents(pts, k, tcb, sign)) for k in segs}
    ctx = Segments(geometry, tuple((k, v) for k in segs for v in us))
    steps = unfold(kochanek_step, ctx, len(ctx.rows))
    marks = [(s.x, s.y) for s in steps]
    polys = {k: _poly(g) for k, g in geometry.items()}
    curve = [vpoly_eval(polys[k], Fraction(j, 12)) for k in segs for j in range(13)]
    t, c, b = tcb
    return Trace.of(
        f"Kochanek–Bartels spline, t = {EXACT.format(t)}, c = {EXACT.format(c)}, "
        f"b = {EXACT.format(b)}",
        {"points": pts, "tension": t, "continuity": c, "bias": b, "u": us},
        constants=_constants(tcb),
        columns=columns(KochanekStep), steps=steps,
        result={"points": marks, "pixels": [],
                "segments": [{"k": k, "from": g[0], "to": g[1], "tangents": (g[2], g[3]),
                              "x": polys[k][0], "y": polys[k][1]} for k, g in geometry.items()],
                "shapes": shapes(pts, curve, marks, [f"k = {s.segment}, u = "
                                                     f"{EXACT.format(s.u)}" for s in steps])},
        tables=(_tangent_table(geometry, sign), _power_table(polys)),
        group="segment",
        notes=("P(u) = P_k·H₀(u) + P_k+1·H₁(u) + P′(0)·H₂(u) + P′(1)·H₃(u), Hermite's blending "
               "functions (curve hermite).",
               "t = c = b = 0 gives Catmull–Rom's tangents (P_k+1 − P_k−1)/2 and "
               "(P_k+2 − P_k)/2."),
        context=ctx)


def _constants(tcb: tuple[Number, ...]) -> tuple[Constant, ...]:
    # A, B, C, E with the c given; the paper's pairing uses them at the other ends.
    t, c, b = (Fraction(v) for v in tcb)
    half = normalize((1 - t) / 2)

    def weight(key: str, formula: str, value: Fraction) -> Constant:
        return Constant(key, key, key, formula, normalize(half * value),
                        Expr(formula.replace("t", "{t}").replace("b", "{b}").replace("c", "{c}"),
                             (("t", tcb[0]), ("b", tcb[2]), ("c", tcb[1]))))
    return (Constant("half", "(1 − t)/2", r"(1 - t)/2", "(1 − t)/2", half,
                     Expr("(1 − {t})/2", (("t", tcb[0]),))),
            weight("A", "(1 − t)(1 + b)(1 − c)/2", (1 + b) * (1 - c)),
            weight("B", "(1 − t)(1 − b)(1 + c)/2", (1 - b) * (1 + c)),
            weight("C", "(1 − t)(1 + b)(1 + c)/2", (1 + b) * (1 + c)),
            weight("E", "(1 − t)(1 − b)(1 − c)/2", (1 - b) * (1 - c)))


def _tangent_table(geometry: dict[int, Geometry], sign: int) -> Table:
    f0, f1 = (("A(P_k − P_k−1) + B(P_k+1 − P_k)", "C(P_k+1 − P_k) + E(P_k+2 − P_k+1)")
              if sign == 1 else
              ("C(P_k − P_k−1) + E(P_k+1 − P_k)", "A(P_k+1 − P_k) + B(P_k+2 − P_k+1)"))
    return Table("tangents", "End points and tangents of each segment",
                 (Column("k", "k", "k"), Column("p0", "P(0) = P_k", "P(0) = P_k", "point"),
                  Column("p1", "P(1) = P_k+1", "P(1) = P_{k+1}", "point"),
                  Column("t0", f"P′(0) = {f0}", f"P'(0) = {f0}", "point"),
                  Column("t1", f"P′(1) = {f1}", f"P'(1) = {f1}", "point")),
                 tuple({"k": k, "p0": g[0], "p1": g[1], "t0": g[2], "t1": g[3]}
                       for k, g in geometry.items()))


def _power_table(polys: dict[int, tuple[Poly, Poly]]) -> Table:
    return Table("power", "Each segment in powers of u",
                 (Column("k", "k", "k"), Column("x", "x(u)", "x(u)", "expr"),
                  Column("y", "y(u)", "y(u)", "expr")),
                 tuple({"k": k, "x": poly_expr(p[0], "u"), "y": poly_expr(p[1], "u")}
                       for k, p in polys.items()))
