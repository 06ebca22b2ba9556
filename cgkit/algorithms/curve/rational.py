"""Rational Bézier curves: weighted control points, numerator over denominator, exactly.

With control points P₀ … Pₙ and weights w₀ … wₙ

    C(t) = Σ w_j·B_{j,n}(t)·P_j / Σ w_j·B_{j,n}(t),

the Bézier curve of the points (w_j·x_j, w_j·y_j, w_j) projected from the
origin onto w = 1 (homogeneous coordinates).  Equal weights give the
ordinary Bézier curve; a quadratic is a conic section.

Decisions stated once
    *Weights* are exact positive numbers, one per control point (a weight of
    0 or below can make the denominator vanish).
    *Exact circles.*  Multiplying the weights of a quadratic by (1, c, c²)
    changes only the parametrisation, never the curve, so the textbook
    quarter circle P = (1, 0), (1, 1), (0, 1) with weights 1, √2/2, 1 is the
    same arc as with the rational weights 1, 1, 2 (c = √2): every rational t
    gives a rational point with x² + y² = 1 exactly.  The conic's type
    follows from the invariant w₁²/(w₀w₂): < 1 ellipse, = 1 parabola,
    > 1 hyperbola (Farin).
    *Rows.*  A row works out every w_j·B_{j,n}(t), then the denominator and
    the two numerators from them, then the point; a slip is carried into the
    cells after it.

Glossary: n degree; w_j weights; B_{j,n} Bernstein polynomials; D(t) the
denominator Σ w_j·B_{j,n}(t); X(t), Y(t) the numerators; k the row.

Examples
--------
>>> tr = rational_bezier(((1, 0), (1, 1), (0, 1)), weights=(1, 1, 2), t=(Fraction(1, 2),))
>>> tr.result["points"], tr.result["conic"]
([(Fraction(3, 5), Fraction(4, 5))], 'ellipse')
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import make_dataclass
from fractions import Fraction
from typing import Any, NamedTuple

from cgkit.algorithms.curve.bernstein import SUB, bernstein, bernstein_table
from cgkit.algorithms.curve.constraints import RATIONAL
from cgkit.algorithms.curve.poly import (
    Control,
    Ts,
    Vec,
    Weights,
    control_points,
    parameter,
    shapes,
    sum_of_products,
    weights_for,
)
from cgkit.core.errors import ParamError
from cgkit.core.exact import EXACT, Number, normalize, spell_point
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Constant, Expr, Trace, check_length


@functools.cache
def _row_type(n: int) -> Any:
    """The step record of a degree-n curve: k, t, every w_j·B_j,n(t), D, X, Y, x, y."""
    sub = str(n).translate(SUB)
    terms = [(f"wb{j}", Number, column(
        f"w{str(j).translate(SUB)}B{str(j).translate(SUB)},{sub}", f"w_{j}B_{{{j},{n}}}",
        aliases=(f"w{j}b{j},{n}(t)", f"w{j}b{j}", f"wb{j}"),
        meaning=f"the weighted Bernstein value w{j}·B{j},{n}(t)")) for j in range(n + 1)]
    return make_dataclass(f"RationalStep{n}", [
        ("k", int, column("k")),
        ("t", Number, column("t", given=True, meaning="the parameter t of the row")),
        *terms,
        ("d", Number, column("D(t)", aliases=("d", "denominator", "w(t)", "sum"),
                             meaning="the denominator D(t) = Σ w_j·B_j,n(t)")),
        ("nx", Number, column("X(t)", aliases=("numerator x", "xw", "nx"),
                              meaning="the x numerator Σ w_j·B_j,n(t)·x_j")),
        ("ny", Number, column("Y(t)", aliases=("numerator y", "yw", "ny"),
                              meaning="the y numerator Σ w_j·B_j,n(t)·y_j")),
        ("x", Number, column("x(t)", aliases=("x", "cx", "c(t)x"),
                             meaning="x of the curve point X(t)/D(t)")),
        ("y", Number, column("y(t)", aliases=("y", "cy", "c(t)y"),
                             meaning="y of the curve point Y(t)/D(t)")),
    ], frozen=True, slots=True)


class Weighted(NamedTuple):
    """A rational Bézier table's context: control points, weights and parameters."""

    points: tuple[Vec, ...]
    weights: tuple[Number, ...]
    ts: tuple[Number, ...]


def _sum(values: Sequence[Number], factors: Sequence[Number]) -> Number:
    return sum_of_products(values, factors)


def _weighted(w: Number, n: int, j: int, t: Number) -> Number:
    """w_j·B_{j,n}(t)."""
    return normalize(Fraction(w) * bernstein(n, j, t))


def rational_step(ctx: Weighted, prev: Any, k: int, work: Work) -> Any:
    """Row k: every w_j·B_{j,n}(t_k), D = Σ of them, X and Y, then (X/D, Y/D).

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> ctx = Weighted(((1, 0), (1, 1), (0, 1)), (1, 1, 2), (Fraction(1, 3),))
    >>> s = rational_step(ctx, None, 0, PLAIN)
    >>> (s.wb0, s.wb1, s.wb2), s.d, (s.x, s.y)
    ((Fraction(4, 9), Fraction(4, 9), Fraction(2, 9)), Fraction(10, 9), (Fraction(4, 5), \
Fraction(3, 5)))
    """
    n, t = len(ctx.points) - 1, ctx.ts[k]
    wb = [work(f"wb{j}", functools.partial(_weighted, ctx.weights[j], n, j, t))
          for j in range(n + 1)]
    d = work("d", lambda: _sum(wb, [1] * (n + 1)))
    nx = work("nx", lambda: _sum(wb, [p[0] for p in ctx.points]))
    ny = work("ny", lambda: _sum(wb, [p[1] for p in ctx.points]))
    x = work("x", lambda: normalize(Fraction(nx) / d))
    y = work("y", lambda: normalize(Fraction(ny) / d))
    return _row_type(n)(k, t, *wb, d, nx, ny, x, y)


def conic(weights: Sequence[Number]) -> tuple[Number, str] | None:
    """A quadratic's invariant w₁²/(w₀·w₂) and the conic it makes (None for other degrees).

    Examples
    --------
    >>> conic((1, 1, 2)), conic((1, 1, 1)), conic((1, 2, 1))
    ((Fraction(1, 2), 'ellipse'), (1, 'parabola'), (4, 'hyperbola'))
    """
    if len(weights) != 3:
        return None
    w0, w1, w2 = (Fraction(w) for w in weights)
    v = normalize(w1 * w1 / (w0 * w2))
    return v, "ellipse" if v < 1 else "parabola" if v == 1 else "hyperbola"


def curve_points(pts: Sequence[Vec], ws: Sequence[Number], pieces: int) -> list[Vec]:
    """The curve at ``pieces + 1`` equally spaced t (for pictures), from X(t)/D(t)."""
    n = len(pts) - 1
    out: list[Vec] = []
    for i in range(pieces + 1):
        b = [bernstein(n, j, Fraction(i, pieces)) for j in range(n + 1)]
        d = _sum(b, ws)
        out.append((normalize(_sum(b, [w * p[0] for w, p in zip(ws, pts, strict=True)]) / d),
                    normalize(_sum(b, [w * p[1] for w, p in zip(ws, pts, strict=True)]) / d)))
    return out


@algorithm("curve", "rational-bezier", "Rational Bézier curve",
           summary="Rational Bézier curve with weights: every w_j·B_{j,n}(t), the denominator "
                   "D(t), the numerators X(t), Y(t) and the point (X/D, Y/D) for each t, "
                   "exactly; a quadratic's conic type from w1²/(w0·w2).",
           example="1,0 1,1 0,1 --weights 1 1 2 --t 0 1/3 1/2 1", step=rational_step,
           pictures=FIGURE | ANIMATED, constraints=RATIONAL)
def rational_bezier(points: Control, *,
                    weights: Weights,
                    t: Ts,
                    max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Points of a rational Bézier curve: numerator over denominator at each t.

    Parameters
    ----------
    points : sequence of (x, y)
        The control points P₀ … Pₙ (2 to 16).
    weights : sequence of Number
        The positive weights w₀ … wₙ.
    t : sequence of Number
        Parameters from 0 to 1; one table row each.
    max_steps : int
        Refuse traces longer than this.

    Examples
    --------
    Equal weights give the ordinary Bézier curve:

    >>> rational_bezier(((0, 0), (2, 4), (4, 0)), weights=(3, 3, 3),
    ...                 t=(Fraction(1, 2),)).result["points"]
    [(2, 2)]
    """
    pts = control_points(points, "POINTS", 2)
    ws = weights_for(weights, len(pts))
    if not t:
        raise ParamError("--t", "one or more parameters t from 0 to 1", "nothing")
    ts = tuple(parameter(v, "--t") for v in t)
    check_length(len(ts), max_steps)
    n = len(pts) - 1
    steps = unfold(rational_step, Weighted(pts, ws, ts), len(ts))
    marks: list[Vec] = [(s.x, s.y) for s in steps]
    kind = conic(ws)
    constants = [Constant("n", "n", "n", "number of control points − 1", n,
                          Expr("{m} − 1", (("m", n + 1),)), note="the degree")]
    if kind is not None:
        constants.append(Constant("kappa", "w₁²/(w₀w₂)", r"w_1^2/(w_0 w_2)", "w₁²/(w₀·w₂)",
                                  kind[0], Expr("{w1}²/({w0}·{w2})", tuple(zip(
                                      ("w0", "w1", "w2"), ws, strict=True))),
                                  note=f"{kind[1]}: < 1 ellipse, = 1 parabola, > 1 hyperbola"))
    return Trace.of(
        f"Rational Bézier curve of degree {n}: " + " ".join(
            f"{spell_point(p)}·{EXACT.format(w)}" for p, w in zip(pts, ws, strict=True)),
        {"points": pts, "weights": ws, "t": ts},
        constants=tuple(constants), columns=columns(_row_type(n)), steps=steps,
        result={"points": marks, "t": list(ts), "degree": n, "weights": list(ws),
                "conic": kind[1] if kind else None, "pixels": [],
                "shapes": shapes(pts, curve_points(pts, ws, 24), marks,
                                 [f"t = {EXACT.format(v)}" for v in ts])},
        tables=(bernstein_table(n),),
        notes=("C(t) = Σ w_j·B_j,n(t)·P_j / Σ w_j·B_j,n(t): X(t) and Y(t) over D(t).",
               "Weights (1, c, c²)·w of a quadratic give the same curve: 1, √2/2, 1 and "
               "1, 1, 2 are both the quarter circle from (1, 0) to (0, 1)."),
        context=Weighted(pts, ws, ts))

