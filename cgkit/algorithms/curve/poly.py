"""Exact polynomials and plane vectors: the arithmetic every curve worksheet shares.

Decisions stated once
    *Polynomials* are tuples of exact coefficients from the constant term up
    (``(1, -2, 1)`` is 1 − 2t + t²), trailing zeros dropped, so equal
    polynomials are equal tuples; the zero polynomial is ``()``.
    *Vectors* are ``(x, y)`` pairs of exact numbers; a vector polynomial is a
    pair of polynomials (x(t), y(t)).
    *Formulas* for views are :class:`~cgkit.core.trace.Expr` templates: the
    algorithm says which terms there are and their signs, the view spells the
    coefficients (``0.5`` or ``1/2``) -- powers are written ``t^2``.

Glossary: c coefficient tuple; t the parameter; v, w vectors; s a scalar.

Examples
--------
>>> p = padd((1, -2), pmul((0, 1), (0, 1)))   # 1 − 2t + t²
>>> p, peval(p, Fraction(1, 2)), pderiv(p)
((1, -2, 1), Fraction(1, 4), (-2, 2))
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from fractions import Fraction
from typing import Annotated

from cgkit.core.errors import ParamError
from cgkit.core.exact import Number, normalize
from cgkit.core.kinds import EXACT_POINT, Numbers, listing
from cgkit.core.params import Arg
from cgkit.core.trace import Expr

Poly = tuple[Number, ...]
Vec = tuple[Number, Number]

MAX_POINTS = 16
"""Most control points (or coefficients) a curve command accepts (exam curves have < 8)."""

CONTROL_POINTS = listing(EXACT_POINT, "control-points",
                         f"2 to {MAX_POINTS} control points X,Y such as 0,0 1,2 3,2 4,0",
                         lo=2, hi=MAX_POINTS)
"""The control points P0 … Pn of a Bézier curve or a B-spline (the command's data)."""
ControlPoints = Annotated[tuple[Vec, ...], CONTROL_POINTS]

# Here, not in bezier.py, so that a B-spline or cardinal command need not import (and build the
# records of) the Bézier commands for the one parameter type they share.
Control = Annotated[ControlPoints,
                    Arg("the control points P0 P1 ... Pn, each X,Y", ("--points",))]
"""The control points as every curve command takes them (``--points`` is the older spelling)."""

Params = Annotated[Numbers, Arg("parameters u from 0 to 1, each worked out on every segment",
                                ("--at",))]
"""The parameters of the cardinal and Kochanek–Bartels commands (``--at`` the older spelling)."""

Ts = Annotated[Numbers, Arg("parameters t from 0 to 1 (one row each)")]
"""The parameters of the Bézier, rational Bézier and Hermite commands: a row each."""

Weights = Annotated[Numbers, Arg("the weights w0 w1 ... wn, one per point")]
"""The weights of the rational Bézier and NURBS commands."""

HERMITE_BASIS: tuple[Poly, ...] = ((1, 0, -3, 2), (0, 0, 3, -2), (0, 1, -2, 1), (0, 0, -1, 1))
"""The Hermite blending functions H₀ … H₃ as coefficients of 1, t, t², t³ (here, not in
hermite.py, as Kochanek–Bartels blends with them too)."""


def _q(v: Number) -> int | Fraction:
    """``v`` as an exact number: an ``int`` or a fraction stays as it is (no new Fraction)."""
    return v if type(v) is int or type(v) is Fraction else Fraction(v)


def trim(c: Sequence[Number]) -> Poly:
    """Coefficients normalised (integral fractions as ``int``), trailing zeros dropped."""
    out = [normalize(_q(x)) for x in c]
    while out and out[-1] == 0:
        out.pop()
    return tuple(out)


def padd(a: Poly, b: Poly) -> Poly:
    """a + b."""
    n = max(len(a), len(b))
    return trim([(a[i] if i < len(a) else 0) + (b[i] if i < len(b) else 0) for i in range(n)])


def pscale(a: Poly, s: Number) -> Poly:
    """s·a."""
    f = _q(s)  # integers multiply as integers: a Fraction only where one is needed
    return trim([_q(x) * f for x in a])


def pmul(a: Poly, b: Poly) -> Poly:
    """a·b."""
    if not a or not b:
        return ()
    out: list[int | Fraction] = [0] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] += _q(x) * _q(y)
    return trim(out)


def pderiv(a: Poly) -> Poly:
    """da/dt."""
    return trim([i * a[i] for i in range(1, len(a))])


def peval(a: Poly, t: Number) -> Number:
    """a(t) by Horner's rule, exactly.

    With t = p/q and the coefficients over one denominator L, Horner's rule runs in
    integers, acc ← acc·p + m_j·q^(n−j), and a(t) = acc/(L·qⁿ) is reduced once at the end
    (the same exact value as Horner's rule in fractions, without a reduction per step).

    Examples
    --------
    >>> peval((1, -2, 1), Fraction(1, 3)), peval((Fraction(1, 2), 3), 2), peval((), 5)
    (Fraction(4, 9), Fraction(13, 2), 0)
    """
    if not a:
        return 0
    f = _q(t)
    p, q = f.numerator, f.denominator
    ints = [x for x in a if type(x) is int]
    if len(ints) == len(a):  # integer coefficients (most curves): L = 1
        acc, qpow = 0, 1
        for c in reversed(ints):
            acc = acc * p + c * qpow
            qpow *= q
        return acc if q == 1 else normalize(Fraction(acc, qpow // q))
    return normalize(Fraction(*horner(a, p, q)))


def horner(a: Poly, p: int, q: int) -> tuple[int, int]:
    """a(p/q) as an integer ratio (numerator, denominator), not reduced (p/q need not be).

    Examples
    --------
    >>> horner((1, Fraction(1, 2)), 2, 4)  # 1 + (1/2)·(1/2) = 5/4
    (10, 8)
    """
    if not a:
        return 0, 1
    cs = [_q(x) for x in a]
    den = math.lcm(*(c.denominator for c in cs))
    acc, qpow = 0, 1
    for c in reversed(cs):
        acc = acc * p + c.numerator * (den // c.denominator) * qpow
        qpow *= q
    return acc, den * qpow // q


def between(a: Number, b: Number, j: int, m: int) -> Fraction:
    """a + (b − a)·j/m exactly, as one fraction (the j-th of m equal steps from a to b).

    Examples
    --------
    >>> between(0, 1, 3, 24), between(Fraction(1, 2), 2, 1, 3)
    (Fraction(1, 8), Fraction(1, 1))
    """
    fa, fb = _q(a), _q(b)
    an, ad, bn, bd = fa.numerator, fa.denominator, fb.numerator, fb.denominator
    return Fraction(an * bd * (m - j) + bn * ad * j, ad * bd * m)


def times(a: Number, b: Number) -> Number:
    """a·b exactly, as one fraction (two integers multiply as integers).

    Examples
    --------
    >>> times(3, 4), times(2, Fraction(3, 8)), times(Fraction(2, 3), Fraction(3, 2))
    (12, Fraction(3, 4), 1)
    """
    if (type(a) is int or type(a) is Fraction) and (type(b) is int or type(b) is Fraction):
        return normalize(Fraction(a.numerator * b.numerator, a.denominator * b.denominator))
    return normalize(Fraction(a) * b)  # a float (a student's cell): as Fraction's product does


def quotient(x: Number, y: Number) -> Number:
    """x/y exactly, as one fraction (a rational curve's X/D).

    Examples
    --------
    >>> quotient(3, Fraction(-3, 2)), quotient(Fraction(1, 3), Fraction(2, 3))
    (-2, Fraction(1, 2))
    """
    if (type(x) is int or type(x) is Fraction) and (type(y) is int or type(y) is Fraction):
        return normalize(Fraction(x.numerator * y.denominator, x.denominator * y.numerator))
    return normalize(Fraction(x) / y)  # a float (a student's cell): as Fraction division does


def sum_of_products(xs: Sequence[Number], ys: Sequence[Number]) -> Number:
    """Σ xᵢ·yᵢ exactly, over one common denominator: reduced once, not once per term.

    Examples
    --------
    >>> sum_of_products((Fraction(1, 8), Fraction(3, 8), Fraction(3, 8), Fraction(1, 8)),
    ...                 (0, 1, 3, 4))
    2
    """
    num, den = 0, 1
    for x, y in zip(xs, ys, strict=True):
        if not ((type(x) is int or type(x) is Fraction) and (type(y) is int
                                                             or type(y) is Fraction)):
            # A float (a convention's floating-point value): Fraction arithmetic as before.
            return normalize(sum((Fraction(a) * b for a, b in zip(xs, ys, strict=True)),
                                 start=Fraction(0)))
        td = x.denominator * y.denominator
        num = num * td + x.numerator * y.numerator * den
        den *= td
    return normalize(Fraction(num, den))


def blend(points: Sequence[Vec], weights: Sequence[Number]) -> Vec:
    """Σ wₖ·Pₖ: the point a row of blending values gives.

    Examples
    --------
    >>> blend(((0, 0), (1, 2), (3, 2), (4, 0)), (Fraction(1, 8), Fraction(3, 8), Fraction(3, 8),
    ...                                          Fraction(1, 8)))
    (2, Fraction(3, 2))
    """
    return blend_axis(points, weights, 0), blend_axis(points, weights, 1)


def blend_axis(points: Sequence[Vec], weights: Sequence[Number], axis: int) -> Number:
    """One coordinate (0: x, 1: y) of Σ wₖ·Pₖ, for a row's x and y cells worked out apart."""
    return sum_of_products(weights, [p[axis] for p in points])


def linear(a: Number, b: Number) -> Poly:
    """a + b·t."""
    return trim([a, b])


def poly_expr(c: Poly, var: str = "t") -> Expr:
    """The polynomial as a formula, highest power first: ``0.5t^2 − t + 0.5``.

    Examples
    --------
    >>> from cgkit.views.cells import expr
    >>> from cgkit.core.exact import NumberStyle
    >>> expr(poly_expr((Fraction(1, 2), -1, Fraction(1, 2)), "u"), NumberStyle("fractions"))
    '(1/2)u^2 − u + (1/2)'
    >>> expr(poly_expr((), "u"), NumberStyle()), expr(poly_expr((0, -3)), NumberStyle())
    ('0', '−3t')
    """
    parts: list[str] = []
    bindings: list[tuple[str, Number]] = []
    for power in range(len(c) - 1, -1, -1):
        x = c[power]
        if x == 0:
            continue
        sign = "−" if x < 0 else "+"
        lead = ("−" if x < 0 else "") if not parts else f" {sign} "
        exact = _q(x)  # no new Fraction for an integer coefficient
        size = normalize(-exact if exact < 0 else exact)
        key = f"c{power}"
        name = "" if power == 0 else var if power == 1 else f"{var}^{power}"
        if size == 1 and power > 0:
            parts.append(f"{lead}{name}")
        else:
            parts.append(f"{lead}{{{key}}}{name}")
            bindings.append((key, size))
    return Expr("".join(parts) or "0", tuple(bindings))


def binomial(n: int, k: int) -> int:
    """C(n, k)."""
    return math.comb(n, k)


def vadd(v: Vec, w: Vec) -> Vec:
    """v + w."""
    return normalize(Fraction(v[0]) + w[0]), normalize(Fraction(v[1]) + w[1])


def vscale(v: Vec, s: Number) -> Vec:
    """s·v."""
    return times(v[0], s), times(v[1], s)


def vsum(vs: Sequence[Vec]) -> Vec:
    """Σ v."""
    out: Vec = (0, 0)
    for v in vs:
        out = vadd(out, v)
    return out


def lerp(a: Vec, b: Vec, t: Number) -> Vec:
    """(1 − t)·a + t·b, the de Casteljau step.

    Examples
    --------
    >>> lerp((0, 0), (3, 6), Fraction(1, 3))
    (1, 2)
    """
    return vadd(vscale(a, 1 - Fraction(t)), vscale(b, t))


def cross(v: Vec, w: Vec) -> Number:
    """v_x·w_y − v_y·w_x: zero when v and w are parallel."""
    return normalize(Fraction(v[0]) * w[1] - Fraction(v[1]) * w[0])


def dot(v: Vec, w: Vec) -> Number:
    """v·w."""
    return normalize(Fraction(v[0]) * w[0] + Fraction(v[1]) * w[1])


def vpoly_eval(p: tuple[Poly, Poly], t: Number) -> Vec:
    """(x(t), y(t))."""
    return peval(p[0], t), peval(p[1], t)


def parameter(t: Number, flag: str, lo: Number = 0, hi: Number = 1) -> Number:
    """``t`` if lo ≤ t ≤ hi, else a one-line error naming ``flag``."""
    if not lo <= t <= hi:
        raise ParamError(flag, f"a parameter from {lo} to {hi}", t)
    return normalize(Fraction(t))


def u_parameters(u: Sequence[Number] | None) -> tuple[Number, ...]:
    """``--u``: one or more parameters from 0 to 1, exactly, else a one-line error."""
    if not u:
        raise ParamError("--u", "one or more parameters u from 0 to 1", "nothing")
    return tuple(parameter(v, "--u") for v in u)


def control_points(points: Sequence[Vec] | None, flag: str, least: int) -> tuple[Vec, ...]:
    """The control points, at least ``least`` and at most :data:`MAX_POINTS` of them."""
    if points is None or not least <= len(points) <= MAX_POINTS:
        got = "nothing" if points is None else f"{len(points)} points"
        raise ParamError(flag, f"{least} to {MAX_POINTS} points X,Y", got)
    return tuple((normalize(Fraction(x)), normalize(Fraction(y))) for x, y in points)


def weights_for(given: Sequence[Number] | None, count: int) -> tuple[Number, ...]:
    """The weights, one positive exact number per control point, else a one-line error.

    Examples
    --------
    >>> weights_for((1, 0.5, 1), 3)
    (1, Fraction(1, 2), 1)
    """
    if not given or len(given) != count:
        got = "nothing" if not given else f"{len(given)} weights"
        raise ParamError("--weights", f"{count} weights, one per control point", got)
    for w in given:
        if not w > 0:
            raise ParamError("--weights", "positive weights", w)
    return tuple(normalize(Fraction(w)) for w in given)


def polyline(p: tuple[Poly, Poly], lo: Number, hi: Number, pieces: int) -> list[Vec]:
    """Points of the curve at ``pieces + 1`` equally spaced parameters (for pictures)."""
    return [vpoly_eval(p, between(lo, hi, i, pieces)) for i in range(pieces + 1)]


def shapes(control: Sequence[Vec], curve: Sequence[Vec], marks: Sequence[Vec],
           labels: Sequence[str] = ()) -> list[dict[str, object]]:
    """Picture geometry: the control polygon, the curve and the marked points (red).

    The control polygon is segments (a dot at every control point), the
    sampled curve one ``polyline`` (no dots at the samples).  With
    ``labels`` (one per mark, ``t = 1/4``), mark i is the point of row i
    and is shown from that row on.
    """
    out: list[dict[str, object]] = [{"role": "original", "kind": "segment", "points": [a, b],
                                     "name": "control polygon"}
                                    for a, b in itertools.pairwise(control)]
    if len(curve) >= 2:
        out.append({"role": "result", "kind": "polyline", "points": list(curve),
                    "name": "curve"})
    for i, m in enumerate(marks):
        out.append({"role": "result", "kind": "point", "points": [m], "name": "point of a row",
                    **({"step": i, "labels": [labels[i]]} if labels else {})})
    return out
