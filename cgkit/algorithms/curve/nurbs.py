"""NURBS: a B-spline of weighted control points, R_{i,d}(u) = w_i·N_{i,d}(u) / Σ w_j·N_{j,d}(u).

With n + 1 control points P₀ … Pₙ, weights w₀ … wₙ, order d and knots
u₀ … u_{n+d} (as ``curve bspline`` takes them), the curve is

    P(u) = Σ R_{i,d}(u)·P_i,   R_{i,d}(u) = w_i·N_{i,d}(u) / D(u),   D(u) = Σ w_j·N_{j,d}(u),

the N_{i,d} from the Cox–de Boor recursion
(:mod:`cgkit.algorithms.curve.coxdeboor`, the same table ``curve bspline``
prints).  It is the B-spline of the homogeneous points (w_i·x_i, w_i·y_i,
w_i) projected onto w = 1.

Decisions stated once
    *Order, degree and knots* are read exactly as ``curve bspline`` reads
    them (``--order``/``--degree``, ``--knots``, ``bspline_d``,
    ``bspline_knots``); the weights are exact positive numbers.
    *Rows.*  One row per control point: N_{i,d}(u) from the Cox–de Boor
    table, w_i, the product w_i·N_{i,d}(u), then R_{i,d}(u) = w_i·N_{i,d}/D;
    D is the sum of the products (a constant of the trace).
    *Exact circles.*  Hearn & Baker's and Piegl–Tiller's circle is the
    9-point quadratic NURBS with knots 0,0,0,1,1,2,2,3,3,4,4,4 and weights
    1, √2/2, 1, √2/2, …; each quarter is a rational Bézier arc, whose weights
    may be scaled by (1, c, c²) without changing it, so the weights 1, 1, 2,
    2, 4, 4, 8, 8, 16 draw the same circle with every point rational.
    *Pieces.*  On each non-empty span of the domain the numerators X(u),
    Y(u) and the denominator D(u) are polynomials; the curve is X/D, Y/D.

Glossary: n + 1 control points; d order; u_j knots; w_i weights; N_{i,d}
B-spline basis; R_{i,d} rational basis; D(u) the denominator.

Examples
--------
>>> circle = ((1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1), (1, 0))
>>> tr = nurbs(circle, weights=(1, 1, 2, 2, 4, 4, 8, 8, 16), order=3,
...            knots=(0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4), u=Fraction(5, 2))
>>> tr.result["point"]
(Fraction(-3, 5), Fraction(-4, 5))
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import NamedTuple

from cgkit.algorithms.curve.constraints import RATIONAL
from cgkit.algorithms.curve.conventions import BSPLINE_D, BSPLINE_KNOTS
from cgkit.algorithms.curve.coxdeboor import Basis, basis_polynomials, basis_rows, headings
from cgkit.algorithms.curve.knots import (
    At,
    Degree,
    KnotVector,
    Order,
    interval,
    knot_table,
    knot_vector,
    order_given,
)
from cgkit.algorithms.curve.poly import (
    Control,
    Poly,
    Vec,
    Weights,
    control_points,
    horner,
    padd,
    poly_expr,
    pscale,
    weights_for,
)
from cgkit.algorithms.curve.poly import shapes as curve_shapes
from cgkit.core.conventions import HB, Convention
from cgkit.core.errors import ParamError
from cgkit.core.exact import Number, normalize, spell_number, spell_point
from cgkit.core.records import column, columns
from cgkit.core.registry import FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import (
    DEFAULT_MAX_STEPS,
    Column,
    Constant,
    Expr,
    Table,
    Trace,
    check_length,
    step_fields,
)


@dataclass(frozen=True, slots=True)
class NurbsStep:
    """One control point's share of P(u): N_{i,d}(u), w_i, their product and R_{i,d}(u)."""

    k: int = column("k")
    i: int = column("i", given=True, aliases=("i", "index"), meaning="the control point index i")
    n: Number = column("N_i,d(u)", "N_{i,d}(u)", aliases=("n", "nid", "nid(u)", "basis"),
                       meaning="the B-spline basis value N_i,d(u) (Cox–de Boor)")
    w: Number = column("w_i", given=True, aliases=("w", "wi", "weight"),
                       meaning="the weight w_i")
    wn: Number = column("w_i·N_i,d", "w_i N_{i,d}(u)", aliases=("wn", "winid", "w*n"),
                        meaning="the weighted basis value w_i·N_i,d(u)")
    r: Number = column("R_i,d(u)", "R_{i,d}(u)", aliases=("r", "rid", "rid(u)", "rational"),
                       meaning="the rational basis value w_i·N_i,d(u)/D(u)")


class Rational(NamedTuple):
    """A NURBS table's context: the top Cox–de Boor level at u, the weights and D(u)."""

    basis: tuple[Number, ...]
    weights: tuple[Number, ...]
    denominator: Number


def nurbs_step(ctx: Rational, prev: NurbsStep | None, k: int, work: Work) -> NurbsStep:
    """Row k (control point i = k): N_{i,d}(u), w_i, w_i·N_{i,d}(u), then R = w_i·N_{i,d}/D.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> ctx = Rational((Fraction(1, 4), Fraction(1, 2), Fraction(1, 4)), (1, 1, 2),
    ...                Fraction(5, 4))
    >>> nurbs_step(ctx, None, 2, PLAIN)
    NurbsStep(k=2, i=2, n=Fraction(1, 4), w=2, wn=Fraction(1, 2), r=Fraction(2, 5))
    """
    i = work("i", lambda: k)
    n = work("n", lambda: ctx.basis[k])
    w = work("w", lambda: ctx.weights[k])
    wn = work("wn", lambda: normalize(Fraction(w) * n))
    r = work("r", lambda: normalize(Fraction(wn) / ctx.denominator))
    return NurbsStep(k, i, n, w, wn, r)


def _total(values: Sequence[Number]) -> Number:
    return normalize(sum((Fraction(v) for v in values), start=Fraction(0)))


@algorithm("curve", "nurbs", "NURBS (rational B-spline)",
           summary="NURBS: the knot vector, the Cox–de Boor values N_{i,d}(u), the weighted "
                   "values w_i·N_{i,d}(u), their sum D(u), the rational basis R_{i,d}(u) and "
                   "P(u), and X(u), Y(u), D(u) as polynomials on each span, exactly.",
           example="0,0 1,3 4,3 5,0 --weights 1 2 2 1 --degree 2 --u 1",
           examples=("1,0 1,1 0,1 -1,1 -1,0 -1,-1 0,-1 1,-1 1,0 --weights 1 1 2 2 4 4 8 8 16 "
                     "--order 3 --knots 0,0,0,1,1,2,2,3,3,4,4,4 --u 1/2",),
           switches=(BSPLINE_D, BSPLINE_KNOTS), step=nurbs_step, pictures=FIGURE,
           constraints=RATIONAL)
def nurbs(points: Control, *,
          weights: Weights,
          order: Order = None,
          degree: Degree = None,
          knots: KnotVector = "open-uniform",
          u: At,
          convention: Convention = HB, max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """The rational basis R_{i,d}(u) and the point P(u) of a NURBS curve.

    Parameters
    ----------
    points : sequence of (x, y)
        The control points P₀ … Pₙ (2 to 16).
    weights : sequence of Number
        The positive weights w₀ … wₙ.
    order, degree : int
        Exactly one: the order or the degree.
    knots : str or tuple
        ``"uniform"``, ``"open-uniform"`` or the knot values.
    u : Number
        The parameter, in the domain u_{d−1} … u_{n+1}.
    convention : Convention
        Uses ``bspline_d`` (level numbers) and ``bspline_knots``.
    max_steps : int
        Refuse traces longer than this.

    Examples
    --------
    Equal weights give the B-spline itself (``curve bspline``'s exam example):

    >>> tr = nurbs(((0, 0), (1, 3), (4, 3), (5, 0)), weights=(2, 2, 2, 2), order=3,
    ...            u=Fraction(3, 2))
    >>> tr.result["point"]
    (Fraction(31, 8), Fraction(9, 4))
    """
    pts = control_points(points, "POINTS", 2)
    ws = weights_for(weights, len(pts))
    n = len(pts) - 1
    given = {k: v for k, v in (("order", order), ("degree", degree)) if v is not None}
    d = order_given(n, convention, given)
    u_knots = knot_vector(knots, n, d, convention)
    check_length(d * (n + d) + n + 1, max_steps)
    lo, hi = u_knots[d - 1], u_knots[n + 1]
    if u is None or not lo <= u <= hi:
        raise ParamError("--u", "a parameter u in the domain "
                         f"{spell_number(lo)} to {spell_number(hi)}",
                         "nothing" if u is None else u)
    u = normalize(Fraction(u))
    basis, cdb = basis_rows(Basis(u_knots, n, d, u, convention))
    top = tuple(basis.levels[-1][:n + 1])
    den = _total([w * Fraction(v) for w, v in zip(ws, top, strict=True)])
    steps = unfold(nurbs_step, Rational(top, ws, den), n + 1)
    point = (_total([s.r * Fraction(p[0]) for s, p in zip(steps, pts, strict=True)]),
             _total([s.r * Fraction(p[1]) for s, p in zip(steps, pts, strict=True)]))
    pieces = _pieces(u_knots, pts, ws, n, d)
    (name, value), = given.items()
    return Trace.of(
        f"NURBS of order {d} (degree {d - 1}) at u = {spell_number(u)}",
        {"points": pts, "weights": ws, name: value, "knots": knots, "u": u},
        constants=(Constant("n", "n", "n", "number of control points − 1", n,
                            Expr("{c} − 1", (("c", n + 1),))),
                   Constant("d", "d", "d", "", d, note="order: degree d − 1"),
                   Constant("D", "D(u)", "D(u)", "Σ w_j·N_j,d(u)", den,
                            note="the denominator")),
        columns=columns(NurbsStep), steps=steps,
        result={"knots": list(u_knots), "order": d, "degree": d - 1, "u": u,
                "domain": (lo, hi), "basis": list(top), "denominator": den,
                "rational": [s.r for s in steps], "point": point,
                "pieces": [{"span": sp, "x": p[0], "y": p[1], "d": p[2]} for sp, p in pieces],
                "pixels": [], "shapes": curve_shapes(pts, _samples(pieces), [point])},
        tables=(knot_table(u_knots, knots, n, d),
                Table("coxdeboor", f"Cox–de Boor table at u = {spell_number(u)}",
                      headings(convention),
                      tuple(step_fields(r) for r in cdb)),
                _piece_table(pieces)),
        notes=(f"P({spell_number(u)}) = Σ R_i,d(u)·P_i = {spell_point(point)}; "
               f"the R_i,d({spell_number(u)}) add up to "
               f"{spell_number(_total([s.r for s in steps]))}.",
               "R_i,d(u) = w_i·N_i,d(u)/D(u): the B-spline of (w_i·x_i, w_i·y_i, w_i) "
               "divided by its last coordinate; equal weights give the B-spline itself."),
        context=Rational(top, ws, den))


Piece = tuple[tuple[Number, Number], tuple[Poly, Poly, Poly]]
"""A span [u_j, u_j+1) of the domain and X(u), Y(u), D(u) there."""


def _pieces(knots: Sequence[Number], pts: Sequence[Vec], ws: Sequence[Number], n: int,
            d: int) -> list[Piece]:
    out: list[Piece] = []
    for j in range(d - 1, n + 1):
        if knots[j] == knots[j + 1]:
            continue
        xs: Poly = ()
        ys: Poly = ()
        ds: Poly = ()
        for i, poly in basis_polynomials(knots, d, j).items():
            wp = pscale(poly, ws[i])  # w_i·N_i,d(u) on this span
            xs, ys, ds = (padd(xs, pscale(wp, pts[i][0])), padd(ys, pscale(wp, pts[i][1])),
                          padd(ds, wp))
        out.append(((knots[j], knots[j + 1]), (xs, ys, ds)))
    return out


def _samples(pieces: Sequence[Piece]) -> list[Vec]:
    """Seventeen points of each span, X/D and Y/D (for the picture: a circle looks round)."""
    out: list[Vec] = []
    for (a, b), (xs, ys, ds) in pieces:
        fa, fb = Fraction(a), Fraction(b)
        for j in range(17):
            # u = a + (b − a)·j/16 = p/q; X(u)/D(u) from the integer ratios, reduced once.
            p = fa.numerator * fb.denominator * (16 - j) + fb.numerator * fa.denominator * j
            q = fa.denominator * fb.denominator * 16
            (dn, dd), (xn, xd), (yn, yd) = (horner(ds, p, q), horner(xs, p, q),
                                            horner(ys, p, q))
            out.append((normalize(Fraction(xn * dd, xd * dn)),
                        normalize(Fraction(yn * dd, yd * dn))))
    return out


def _piece_table(pieces: Sequence[Piece]) -> Table:
    return Table("pieces", "X(u), Y(u) and D(u) on each span of the domain (P = (X/D, Y/D))",
                 (Column("span", "[u_j, u_j+1)", "[u_j, u_{j+1})", "text"),
                  Column("x", "X(u)", "X(u)", "expr"), Column("y", "Y(u)", "Y(u)", "expr"),
                  Column("d", "D(u)", "D(u)", "expr")),
                 tuple({"span": interval(*s), "x": poly_expr(p[0], "u"),
                        "y": poly_expr(p[1], "u"), "d": poly_expr(p[2], "u")}
                       for s, p in pieces))
