"""B-splines: the knot vector, the Cox–de Boor table, P(u) and the curve's pieces, exactly.

With n + 1 control points P₀ … Pₙ and order d (degree d − 1) the curve is
P(u) = Σᵢ N_{i,d}(u)·Pᵢ over the knots u₀ ≤ u₁ ≤ … ≤ u_{n+d}
(:mod:`cgkit.algorithms.curve.knots`), the N_{i,k} given by the Cox–de Boor
recursion (:mod:`cgkit.algorithms.curve.coxdeboor`).

Decisions stated once
    *Order or degree.*  ``--order K`` gives the order (degree + 1), as Hearn
    & Baker's d; ``--degree P`` the degree (Piegl–Tiller, SciPy); exactly
    one of them.  2 ≤ order ≤ n + 1.  The older ``--d D`` still reads as it
    always has: the order, or the degree under ``bspline_d=degree``
    (conventions row 19; the order/degree slip is typical mistake 12).
    ``bspline_d`` also numbers the table's levels: k = 1 … d or p = 0 … d − 1.
    *Domain.*  P(u) is a point of the curve for u_{d−1} ≤ u ≤ u_{n+1}, where
    the N_{i,d} add up to 1; u elsewhere in [u₀, u_{n+d}] gets the basis table
    only.
    *Pieces.*  On each non-empty span of the domain the N_{i,d} and P(u) are
    polynomials in u with exact coefficients (the same recursion, done on
    polynomials); ``result["pieces"]`` lists P(u)'s coefficients from the
    constant term up.

Glossary: n + 1 control points; d order; m = n + d the last knot index;
u_j knots; p the degree.

Examples
--------
Hearn & Baker's open-uniform quadratic (d = 3) with four control points:

>>> tr = bspline(((0, 0), (1, 2), (3, 2), (4, 0)), order=3, u=1)
>>> tr.result["knots"], tr.result["point"]
([0, 0, 0, 1, 2, 2, 2], (2, 2))
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from typing import Annotated

from cgkit.algorithms.curve.conventions import BSPLINE_D, BSPLINE_KNOTS, level
from cgkit.algorithms.curve.coxdeboor import (
    Basis,
    basis_rows,
    coxdeboor_step,
    headings,
    level_polynomials,
    recursion_note,
)
from cgkit.algorithms.curve.knots import (
    At,
    Degree,
    KnotVector,
    Order,
    Spec,
    interval,
    knot_table,
    knot_vector,
    last_span,
    order_given,
)
from cgkit.algorithms.curve.poly import (
    Control,
    Poly,
    Vec,
    between,
    control_points,
    padd,
    poly_expr,
    pscale,
    shapes,
    vpoly_eval,
    vscale,
    vsum,
)
from cgkit.core.conventions import HB, Convention
from cgkit.core.errors import ParamError
from cgkit.core.exact import Number, normalize, spell_number
from cgkit.core.params import Arg
from cgkit.core.registry import FIGURE, algorithm
from cgkit.core.trace import DEFAULT_MAX_STEPS, Column, Constant, Expr, Table, Trace, check_length


@algorithm("curve", "bspline", "B-spline (Cox–de Boor)",
           summary="B-spline: the knot vector (uniform, open-uniform or given), the Cox–de Boor "
                   "table of every N_{i,k}(u) level by level with 0/0 := 0, P(u), and P(u) as a "
                   "polynomial on each knot span, exactly.",
           example="0,0 1,3 4,3 5,0 --order 3 --knots open-uniform --u 3/2",
           examples=("0,0 1,3 4,3 5,0 7,2 --degree 2 --knots uniform --u 5/2",),
           switches=(BSPLINE_D, BSPLINE_KNOTS), step=coxdeboor_step,
           pictures=FIGURE)
def bspline(points: Control, *,
            order: Order = None,
            degree: Degree = None,
            d: Annotated[Spec, Arg("the older spelling: the order, or the degree under "
                                   "--bspline-d degree", hidden=True)] = None,
            knots: KnotVector = "open-uniform",
            u: At,
            convention: Convention = HB, max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """The Cox–de Boor table of every N_{i,k}(u), the point P(u) and the curve's pieces.

    Parameters
    ----------
    points : sequence of (x, y)
        The control points P₀ … Pₙ (2 to 16).
    order, degree, d : int
        Exactly one: the order, the degree, or ``d`` read by ``bspline_d``.
    knots : str or tuple
        ``"uniform"``, ``"open-uniform"`` or the knot values.
    u : Number
        The parameter, from u₀ to u_{n+d}.
    convention : Convention
        Uses ``bspline_d`` and ``bspline_knots``.
    max_steps : int
        Refuse traces longer than this.

    Examples
    --------
    A uniform quadratic: at u = 5/2 the three nonzero basis values are 1/8, 3/4, 1/8.

    >>> tr = bspline(((0, 0), (2, 4), (4, 0), (6, 4)), degree=2, knots="uniform",
    ...              u=Fraction(5, 2))
    >>> [s.value for s in tr.steps if s.level == 3]
    [Fraction(1, 8), Fraction(3, 4), Fraction(1, 8), 0]
    >>> tr.result["point"], tr.result["domain"]
    ((2, 3), (2, 4))
    """
    pts = control_points(points, "POINTS", 2)
    n = len(pts) - 1
    given = {k: v for k, v in (("order", order), ("degree", degree), ("d", d)) if v is not None}
    k = order_given(n, convention, given)
    u_knots = knot_vector(knots, n, k, convention)
    check_length(k * (n + k), max_steps)
    if u is None or not u_knots[0] <= u <= u_knots[-1]:
        raise ParamError("--u", f"a parameter u from {spell_number(u_knots[0])} to "
                         f"{spell_number(u_knots[-1])}", "nothing" if u is None else u)
    u = normalize(Fraction(u))
    basis, steps = basis_rows(Basis(u_knots, n, k, u, convention))
    top = list(basis.levels[-1])
    point = _point(pts, top, u_knots, n, k, u)
    by_span = _span_levels(u_knots, k)  # each span's recursion, worked once for both tables
    pieces, levels = _pieces(u_knots, pts, n, k, by_span), _levels(u_knots, k, by_span)
    curve: list[Vec] = []
    for (a, b), _, poly in pieces:
        curve += [vpoly_eval(poly, between(a, b, j, 8)) for j in range(9)]
    (name, value), = given.items()
    return Trace.of(
        f"B-spline of order {k} (degree {k - 1}) at u = {spell_number(u)}",
        {"points": pts, name: value, "knots": knots, "u": u},
        constants=_constants(n, k, u_knots, convention),
        columns=headings(convention), steps=steps,
        result={"knots": list(u_knots), "order": k, "degree": k - 1, "u": u,
                "domain": (u_knots[k - 1], u_knots[n + 1]), "basis": top, "point": point,
                "pieces": [{"span": sp, "x": xy[0], "y": xy[1]} for sp, _, xy in pieces],
                "levels": _level_entries(levels, convention),
                "pixels": [],
                "shapes": shapes(pts, curve, [point] if point else [])},
        tables=(knot_table(u_knots, knots, n, k), *_piece_tables(pieces, levels, convention)),
        group="level",
        notes=_notes(basis, pts, point, name, value),
        context=basis)


def _point(pts: Sequence[Vec], top: Sequence[Number], knots: Sequence[Number], n: int, k: int,
           u: Number) -> Vec | None:
    """P(u) = Σ N_{i,d}(u)·P_i, for u in the domain [u_{d−1}, u_{n+1}] (else None)."""
    if not knots[k - 1] <= u <= knots[n + 1]:
        return None
    return vsum([vscale(p, w) for p, w in zip(pts, top, strict=True)])


def _notes(basis: Basis, pts: Sequence[Vec], point: Vec | None, name: str,
           value: int) -> tuple[str, ...]:
    """The recursion, P(u) or why there is none, the closed last span, the level numbers."""
    u, t, n, k = basis.u, basis.knots, basis.n, basis.order
    lo, hi = t[k - 1], t[n + 1]
    top = basis.levels[-1]
    notes = [recursion_note(basis.conv)]
    if point is not None:
        notes.append(f"P({spell_number(u)}) = Σ N_i,d(u)·P_i = ({spell_number(point[0])}, "
                     f"{spell_number(point[1])}); the N_i,d({spell_number(u)}) add up to "
                     f"{spell_number(normalize(sum(Fraction(v) for v in top)))}.")
    else:
        notes.append(f"u = {spell_number(u)} is outside the domain "
                     f"[{spell_number(lo)}, {spell_number(hi)}]: the basis values do not add up "
                     "to 1 there, so P(u) is no curve point.")
    if u == hi:
        notes.append(f"u = u_{n + 1} = {spell_number(u)} is the end of the domain: "
                     f"the last non-empty span [u_{last_span(t, n)}, u_{last_span(t, n) + 1}] "
                     "counts as closed, else every N_i,1 would be 0 (mistake 12).")
    if basis.conv[BSPLINE_D] == "degree":
        notes.append(f"d = {value} is the degree (order {k}); levels are numbered by degree p."
                     if name == "d" else
                     f"Levels are numbered by the degree p = {level(basis.conv, k)} "
                     f"(order {k}).")
    return tuple(notes)


def _constants(n: int, order: int, knots: Sequence[Number],
               conv: Convention) -> tuple[Constant, ...]:
    out = [Constant("n", "n", "n", "number of control points − 1", n,
                    Expr("{c} − 1", (("c", n + 1),)))]
    if conv[BSPLINE_D] == "order":
        out.append(Constant("d", "d", "d", "", order, note="order: degree d − 1"))
    else:
        out += [Constant("p", "p", "p", "", order - 1, note="degree"),
                Constant("d", "d", "d", "p + 1", order, Expr("{p} + 1", (("p", order - 1),)),
                         note="order")]
    m = n + order
    out += [Constant("knots", "knots", r"\text{knots}", "n + d + 1", m + 1,
                     Expr("{n} + {d} + 1", (("n", n), ("d", order)))),
            Constant("u_min", "u_min", "u_{d-1}", "u_{d−1}", knots[order - 1],
                     note="start of the domain"),
            Constant("u_max", "u_max", "u_{n+1}", "u_{n+1}", knots[n + 1],
                     note="end of the domain")]
    return tuple(out)


Piece = tuple[tuple[Number, Number], dict[int, Poly], tuple[Poly, Poly]]
"""A span [u_j, u_j+1) of the domain, the N_{i,d} not zero on it and P(u) there."""


def _pieces(knots: Sequence[Number], pts: Sequence[Vec], n: int, d: int,
            by_span: dict[int, list[dict[int, Poly]]]) -> list[Piece]:
    out: list[Piece] = []
    for j in range(d - 1, n + 1):
        if knots[j] == knots[j + 1]:
            continue
        basis = by_span[j][-1]  # N_{i,d} on this span (basis_polynomials)
        xs: Poly = ()
        ys: Poly = ()
        for i, poly in basis.items():
            xs, ys = padd(xs, pscale(poly, pts[i][0])), padd(ys, pscale(poly, pts[i][1]))
        out.append(((knots[j], knots[j + 1]), basis, (xs, ys)))
    return out


_SPAN = Column("span", "[u_j, u_j+1)", "[u_j, u_{j+1})", "text")


Level = tuple[int, int, int, tuple[Number, Number], Poly]
"""A basis function's piece: its order k, index i, span j, (u_j, u_j+1) and N_{i,k}(u) there."""


def _span_levels(knots: Sequence[Number], d: int) -> dict[int, list[dict[int, Poly]]]:
    """Every level's N_{i,k}(u) on each non-empty span j of the knots (level_polynomials)."""
    return {j: level_polynomials(knots, d, j) for j in range(len(knots) - 1)
            if knots[j] != knots[j + 1]}


def _levels(knots: Sequence[Number], d: int,
            by_span: dict[int, list[dict[int, Poly]]]) -> list[Level]:
    """Every N_{i,k}(u), k = 1 … d, on every non-empty span of the knots, where not 0."""
    spans = list(by_span)
    return [(order, i, j, (knots[j], knots[j + 1]), by_span[j][order - 1][i])
            for order in range(1, d + 1)
            for i in range(len(knots) - order) for j in spans if i in by_span[j][order - 1]]


def _level_entries(levels: Sequence[Level], conv: Convention) -> list[dict[str, object]]:
    """The result's ``levels``: level, i, span (u_j, u_j+1) and the coefficients."""
    return [{"level": level(conv, order), "i": i, "span": span, "poly": p}
            for order, i, _, span, p in levels]


def _level_table(levels: Sequence[Level], conv: Convention) -> Table:
    """The notes' derivation: each level's N_{i,k}(u) as a polynomial on each span."""
    name = ("N_i,k(u)", "N_{i,k}(u)") if conv[BSPLINE_D] == "order" else ("N_i,p(u)",
                                                                            "N_{i,p}(u)")
    return Table("levels", f"{name[0]} level by level on each span",
                 (Column("level", "level", r"\text{level}"), Column("i", "i", "i"),
                  Column("j", "j", "j"), _SPAN, Column("poly", *name, "expr")),
                 tuple({"level": level(conv, order), "i": i, "j": j,
                        "span": interval(*span), "poly": poly_expr(p, "u")}
                       for order, i, j, span, p in levels))


def _piece_tables(pieces: Sequence[Piece], levels: Sequence[Level],
                  conv: Convention) -> list[Table]:
    """Every level's pieces on every span, then the top level's and P(u)'s on the domain."""
    return [_level_table(levels, conv),
            Table("basis_pieces", "N_i,d(u) on each span of the domain",
                  (_SPAN, Column("i", "i", "i"),
                   Column("poly", "N_i,d(u)", "N_{i,d}(u)", "expr")),
                  tuple({"span": interval(*s), "i": i, "poly": poly_expr(p, "u")}
                        for s, basis, _ in pieces for i, p in basis.items())),
            Table("pieces", "P(u) on each span of the domain",
                  (_SPAN, Column("x", "x(u)", "x(u)", "expr"),
                   Column("y", "y(u)", "y(u)", "expr")),
                  tuple({"span": interval(*s), "x": poly_expr(p[0], "u"),
                         "y": poly_expr(p[1], "u")} for s, _, p in pieces))]
