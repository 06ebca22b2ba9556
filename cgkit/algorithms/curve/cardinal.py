"""Cardinal and Catmull–Rom splines: interpolating cubics through every control point, exactly.

Hearn & Baker §10-8: the segment between P_k and P_{k+1} is the Hermite
cubic with

    P(0) = P_k,  P(1) = P_{k+1},
    P′(0) = s·(P_{k+1} − P_{k−1}),  P′(1) = s·(P_{k+2} − P_k),  s = (1 − t)/2,

t being the *tension*.  In matrix form P(u) = [u³ u² u 1]·M_C·[P_{k−1} P_k
P_{k+1} P_{k+2}]ᵀ with

    M_C = [ −s  2−s  s−2   s;  2s  s−3  3−2s  −s;  −s  0  s  0;  0  1  0  0 ],

so the blending functions are CAR₀(u) = −s·u³ + 2s·u² − s·u, CAR₁(u) =
(2 − s)·u³ + (s − 3)·u² + 1, CAR₂(u) = (s − 2)·u³ + (3 − 2s)·u² + s·u and
CAR₃(u) = s·u³ − s·u².  Catmull–Rom is the cardinal spline with t = 0
(s = ½: the tangents (P_{k+1} − P_{k−1})/2).

Decisions stated once
    *Segments.*  n + 1 control points P₀ … Pₙ (at least four) give the
    n − 2 segments k = 1 … n − 2 from P_k to P_{k+1}; P₀ and Pₙ only steer
    the end tangents, as Hearn & Baker draw it.
    *Rows.*  Every segment is worked out at every u given (u from 0 to 1),
    segment by segment: the four blending values at u, then the point from
    them, so a slip in a blending value is carried into the point of the row.
    *Tension* is any exact number; t = 1 gives zero tangents, t < 0 looser
    curves.  ``curve catmull-rom`` is ``curve cardinal --tension 0``.

Glossary: t tension; s = (1 − t)/2; k the segment (from P_k to P_{k+1});
u the local parameter; CAR₀ … CAR₃ the blending values weighing P_{k−1},
P_k, P_{k+1}, P_{k+2}; row the table's row index.

Examples
--------
>>> tr = catmull_rom(((0, 0), (1, 2), (3, 2), (4, 0)), u=(Fraction(1, 2),))
>>> s = tr.steps[0]
>>> (s.c0, s.c1, s.c2, s.c3), (s.x, s.y)
((Fraction(-1, 16), Fraction(9, 16), Fraction(9, 16), Fraction(-1, 16)), (2, Fraction(9, 4)))
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated, Any, NamedTuple

from cgkit.algorithms.curve.constraints import CARDINAL
from cgkit.algorithms.curve.poly import (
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
from cgkit.core.exact import EXACT, Number, normalize, spell_point
from cgkit.core.kinds import Real
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Column, Constant, Expr, Table, Trace, check_length

_WEIGHS = ("P_k−1", "P_k", "P_k+1", "P_k+2")



def matrix(s: Number) -> tuple[tuple[Number, ...], ...]:
    """Hearn & Baker's M_C for s = (1 − t)/2: row i holds the u^(3−i) coefficients of CAR₀ … CAR₃.

    Examples
    --------
    >>> matrix(Fraction(1, 2))[0]
    (Fraction(-1, 2), Fraction(3, 2), Fraction(-3, 2), Fraction(1, 2))
    """
    s = Fraction(s)
    rows = ((-s, 2 - s, s - 2, s), (2 * s, s - 3, 3 - 2 * s, -s), (-s, 0, s, 0), (0, 1, 0, 0))
    return tuple(tuple(normalize(Fraction(v)) for v in row) for row in rows)


def basis(s: Number) -> tuple[Poly, ...]:
    """CAR₀ … CAR₃ as coefficients of 1, u, u², u³ (the columns of M_C read upwards).

    Examples
    --------
    >>> basis(Fraction(1, 2))[1]  # 1 − 5u²/2 + 3u³/2
    (1, 0, Fraction(-5, 2), Fraction(3, 2))
    """
    m = matrix(s)
    return tuple(padd((), tuple(m[3 - p][j] for p in range(4))) for j in range(4))


def _blending(i: int) -> dict[str, Any]:
    sub = "₀₁₂₃"[i]
    return dict(label=f"CAR{sub}(u)", latex=f"CAR_{i}(u)",
                aliases=(f"car{i}(u)", f"car{i}", f"c{i}(u)", f"b{i}(u)", f"b{i}"),
                meaning=f"the cardinal blending value CAR{i}(u), the weight of {_WEIGHS[i]}")


@dataclass(frozen=True, slots=True)
class CardinalStep(SegmentRow):
    """One segment at one u: the four blending values and the point."""

    c0: Number = column(**_blending(0))
    c1: Number = column(**_blending(1))
    c2: Number = column(**_blending(2))
    c3: Number = column(**_blending(3))
    x: Number = column("x(u)", aliases=("x", "px(u)", "p(u)x"), meaning="x of the point P(u)")
    y: Number = column("y(u)", aliases=("y", "py(u)", "p(u)y"), meaning="y of the point P(u)")


class Spline(NamedTuple):
    """A cardinal table's context: the control points, s, and (segment, u) for every row."""

    points: tuple[Vec, ...]
    s: Number
    rows: tuple[tuple[int, Number], ...]


def cardinal_step(ctx: Spline, prev: CardinalStep | None, k: int, work: Work) -> CardinalStep:
    """Row k: CAR₀(u) … CAR₃(u), then P(u) = Σ CAR_j(u)·P_{k−1+j} from them.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> ctx = Spline(((0, 0), (1, 2), (3, 2), (4, 0)), Fraction(1, 4), ((1, Fraction(1, 2)),))
    >>> cardinal_step(ctx, None, 0, PLAIN)  # doctest: +NORMALIZE_WHITESPACE
    CardinalStep(k=0, segment=1, u=Fraction(1, 2), c0=Fraction(-1, 32), c1=Fraction(17, 32),
                 c2=Fraction(17, 32), c3=Fraction(-1, 32), x=2, y=Fraction(17, 8))
    """
    seg, u = ctx.rows[k]
    four = ctx.points[seg - 1:seg + 3]
    c0, c1, c2, c3 = (work(f"c{i}", functools.partial(peval, b, u))
                      for i, b in enumerate(basis(ctx.s)))
    x = work("x", lambda: blend_axis(four, (c0, c1, c2, c3), 0))
    y = work("y", lambda: blend_axis(four, (c0, c1, c2, c3), 1))
    return CardinalStep(k, seg, u, c0, c1, c2, c3, x, y)


def tangents(points: Sequence[Vec], seg: int, s: Number) -> tuple[Vec, Vec]:
    """P′(0) = s·(P_{k+1} − P_{k−1}) and P′(1) = s·(P_{k+2} − P_k) of segment k.

    Examples
    --------
    >>> tangents(((0, 0), (1, 2), (3, 2), (4, 0)), 1, Fraction(1, 2))
    ((Fraction(3, 2), 1), (Fraction(3, 2), -1))
    """
    def chord(a: Vec, b: Vec) -> Vec:
        return (normalize(Fraction(s) * (b[0] - a[0])), normalize(Fraction(s) * (b[1] - a[1])))
    return chord(points[seg - 1], points[seg + 1]), chord(points[seg], points[seg + 2])


def segment_poly(points: Sequence[Vec], seg: int, s: Number) -> tuple[Poly, Poly]:
    """Segment k as (x(u), y(u)): Σ CAR_j(u)·P_{k−1+j} expanded."""
    xs: Poly = ()
    ys: Poly = ()
    for b, p in zip(basis(s), points[seg - 1:seg + 3], strict=True):
        xs, ys = padd(xs, pscale(b, p[0])), padd(ys, pscale(b, p[1]))
    return xs, ys


@algorithm("curve", "cardinal", "Cardinal spline",
           summary="Cardinal spline with tension t (Hearn & Baker): s = (1 − t)/2, the basis "
                   "matrix M_C, each segment's end tangents and the blending values CAR0..CAR3 "
                   "and point P(u) for every u on every segment, exactly.",
           example="0,0 1,2 3,2 4,0 --tension 1/2 --u 0 1/2 1",
           examples=("0,0 1,2 3,2 4,0 6,1 --tension 0 --u 1/2",), step=cardinal_step,
           pictures=FIGURE | ANIMATED, constraints=CARDINAL)
def cardinal(points: Control, *,
             tension: Annotated[Real, Arg("the tension t (0: Catmull–Rom)")] = 0,
             u: Params, max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Points of the cardinal spline with tension t through P₁ … P_{n−1}.

    Parameters
    ----------
    points : sequence of (x, y)
        The control points P₀ … Pₙ (4 to 16).
    tension : Number
        The tension t; s = (1 − t)/2.
    u : sequence of Number
        Parameters from 0 to 1; one row per segment and u.
    max_steps : int
        Refuse traces longer than this.

    Examples
    --------
    Each segment runs from P_k (u = 0) to P_{k+1} (u = 1):

    >>> tr = cardinal(((0, 0), (1, 2), (3, 2), (4, 0), (6, 1)), tension=1, u=(0, 1))
    >>> tr.result["points"], tr.result["segments"][0]["tangents"]
    ([(1, 2), (3, 2), (3, 2), (4, 0)], ((0, 0), (0, 0)))
    """
    return spline_trace(points, tension, u, max_steps, "Cardinal spline")


@algorithm("curve", "catmull-rom", "Catmull–Rom spline",
           summary="Catmull–Rom spline: the cardinal spline with tension 0 (s = 1/2, tangents "
                   "(P_k+1 − P_k−1)/2), its basis matrix and P(u) for every u on every "
                   "segment, exactly.",
           example="0,0 1,2 3,2 4,0 --u 0 1/2 1", step=cardinal_step,
           pictures=FIGURE | ANIMATED, constraints=CARDINAL)
def catmull_rom(points: Control, *, u: Params, max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Points of the Catmull–Rom spline through P₁ … P_{n−1} (``curve cardinal --tension 0``).

    Parameters
    ----------
    points : sequence of (x, y)
        The control points P₀ … Pₙ (4 to 16).
    u : sequence of Number
        Parameters from 0 to 1; one row per segment and u.
    max_steps : int
        Refuse traces longer than this.

    Examples
    --------
    >>> catmull_rom(((0, 0), (1, 2), (3, 2), (4, 0)), u=(0, 1)).result["points"]
    [(1, 2), (3, 2)]
    """
    return spline_trace(points, 0, u, max_steps, "Catmull–Rom spline")


def spline_trace(points: Sequence[Vec], tension: Number, u: Sequence[Number] | None,
                 max_steps: int, name: str) -> Trace:
    """The cardinal table, tangents, matrix and pieces for tension t (both commands)."""
    pts = control_points(points, "POINTS", 4)
    us = u_parameters(u)
    t = normalize(Fraction(tension))
    s = normalize((1 - Fraction(t)) / 2)
    segs = range(1, len(pts) - 2)
    check_length(len(segs) * len(us), max_steps)
    ctx = Spline(pts, s, tuple((k, v) for k in segs for v in us))
    steps = unfold(cardinal_step, ctx, len(ctx.rows))
    polys = {k: segment_poly(pts, k, s) for k in segs}
    marks = [(st.x, st.y) for st in steps]
    curve = [vpoly_eval(polys[k], Fraction(j, 12)) for k in segs for j in range(13)]
    segments = [{"k": k, "from": pts[k], "to": pts[k + 1], "tangents": tangents(pts, k, s),
                 "x": polys[k][0], "y": polys[k][1]} for k in segs]
    return Trace.of(
        f"{name}, tension {EXACT.format(t)}: " + " ".join(spell_point(p) for p in pts),
        {"points": pts, "tension": t, "u": us},
        constants=(Constant("t", "t", "t", "", t, note="the tension"),
                   Constant("s", "s", "s", "(1 − t)/2", s, Expr("(1 − {t})/2", (("t", t),))),
                   Constant("segments", "segments", r"\text{segments}", "n − 2", len(segs),
                            Expr("{n} − 2", (("n", len(pts) - 1),)),
                            note="from P_1 to P_n−1")),
        columns=columns(CardinalStep), steps=steps,
        result={"points": marks, "s": s, "basis_matrix": matrix(s), "segments": segments,
                "pixels": [],
                "shapes": shapes(pts, curve, marks, [f"k = {st.segment}, u = "
                                                     f"{EXACT.format(st.u)}" for st in steps])},
        tables=(_matrix_table(s), _basis_table(s), _tangent_table(segments),
                _power_table(segments)),
        group="segment",
        notes=("P(u) = P_k−1·CAR₀(u) + P_k·CAR₁(u) + P_k+1·CAR₂(u) + P_k+2·CAR₃(u); the four "
               "blending values add up to 1.",
               "Each segment is the Hermite curve from P_k to P_k+1 with the tangents "
               "s·(P_k+1 − P_k−1) and s·(P_k+2 − P_k); s = 1/2 (t = 0) is Catmull–Rom."),
        context=ctx)


def _matrix_table(s: Number) -> Table:
    symbolic = ("[−s, 2 − s, s − 2, s]", "[2s, s − 3, 3 − 2s, −s]", "[−s, 0, s, 0]",
                "[0, 1, 0, 0]")
    rows = tuple({"row": f"u^{3 - i}", "formula": f, "value": r}
                 for i, (f, r) in enumerate(zip(symbolic, matrix(s), strict=True)))
    return Table("matrix", f"Cardinal matrix M_C (s = {EXACT.format(s)})",
                 (Column("row", "row of M_C", r"\text{row of } M_C", "text"),
                  Column("formula", "formula", r"\text{formula}", "text"),
                  Column("value", "value", r"\text{value}", "point")), rows)


def _basis_table(s: Number) -> Table:
    rows = tuple({"car": f"CAR{'₀₁₂₃'[i]}(u)", "poly": poly_expr(b, "u"), "weights": _WEIGHS[i]}
                 for i, b in enumerate(basis(s)))
    return Table("basis", "Cardinal blending functions",
                 (Column("car", "blending function", r"\text{blending function}", "text"),
                  Column("poly", "polynomial", r"\text{polynomial}", "expr"),
                  Column("weights", "weights", r"\text{weights}", "text")), rows)


def _tangent_table(segments: Sequence[dict[str, Any]]) -> Table:
    rows = tuple({"k": g["k"], "p0": g["from"], "p1": g["to"], "t0": g["tangents"][0],
                  "t1": g["tangents"][1]} for g in segments)
    return Table("tangents", "End points and tangents of each segment",
                 (Column("k", "k", "k"),
                  Column("p0", "P(0) = P_k", "P(0) = P_k", "point"),
                  Column("p1", "P(1) = P_k+1", "P(1) = P_{k+1}", "point"),
                  Column("t0", "P′(0) = s(P_k+1 − P_k−1)", "P'(0) = s(P_{k+1} - P_{k-1})",
                         "point"),
                  Column("t1", "P′(1) = s(P_k+2 − P_k)", "P'(1) = s(P_{k+2} - P_k)",
                         "point")), rows)


def _power_table(segments: Sequence[dict[str, Any]]) -> Table:
    return Table("power", "Each segment in powers of u",
                 (Column("k", "k", "k"), Column("x", "x(u)", "x(u)", "expr"),
                  Column("y", "y(u)", "y(u)", "expr")),
                 tuple({"k": g["k"], "x": poly_expr(g["x"], "u"), "y": poly_expr(g["y"], "u")}
                       for g in segments))
