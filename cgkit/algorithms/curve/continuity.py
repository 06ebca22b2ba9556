"""Parametric (C⁰, C¹, C²) and geometric (G⁰, G¹, G²) continuity at the joint of two curves.

Two plane curves P(t) and Q(t) meet where P ends (t = t₁, default 1) and Q
begins (t = t₀, default 0).  The worksheet tabulates P⁽ʳ⁾(t₁) and Q⁽ʳ⁾(t₀)
for r = 0, 1, 2 and tests

    Cʳ: P⁽ʲ⁾(t₁) = Q⁽ʲ⁾(t₀) for every j ≤ r;
    G⁰: C⁰;  G¹: G⁰ and Q′ = λ·P′ with λ > 0 (same tangent direction);
    G²: G¹ and Q″ = λ²·P″ + μ·P′ for some μ (same curvature vector).

Decisions stated once
    *Input.*  ``--form power`` (default): each curve is given by its vector
    coefficients a₀ a₁ a₂ …, P(t) = a₀ + a₁t + a₂t² + …  (so x(t) = 1 + 2t,
    y(t) = t² is ``1,0 2,0 0,1``).  ``--form bezier``: the words are Bézier
    control points (joining Bézier segments); they are expanded exactly.
    *G²* is the curvature condition of Barsky & DeRose (Foley's G²).  Hearn &
    Baker's wording "first and second derivatives proportional" is the case
    μ = 0 of it: sufficient, not necessary.  A zero P′ (or Q′) has no tangent
    direction, so G¹ fails there.
    *Exactness.*  Derivatives, λ and μ are exact; the curvatures in the
    secondary table are floats, because κ = (x′y″ − y′x″)/|v|³ needs a square
    root -- its exact numerator and |v|² are listed beside it.

Glossary: r derivative order (the table's row); P⁽ʳ⁾, Q⁽ʳ⁾ the r-th
derivatives at the joint; λ the ratio Q′ = λ·P′; μ the share of P′ in
Q″ − λ²·P″; κ curvature.

Examples
--------
A parabola continued by its tangent line: C¹ but not C² (and not G²).

>>> tr = continuity(((0, 0), (1, 0), (0, 1)), ((1, 1), (1, 2)))
>>> [(s.c, s.g) for s in tr.steps]
[('yes', 'yes'), ('yes', 'yes'), ('no', 'no')]
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated, Any, NamedTuple

from cgkit.algorithms.curve.bernstein import power_form
from cgkit.algorithms.curve.poly import (
    MAX_POINTS,
    Poly,
    Vec,
    control_points,
    cross,
    dot,
    pderiv,
    poly_expr,
    polyline,
    shapes,
    trim,
    vpoly_eval,
)
from cgkit.algorithms.curve.slips import CONTINUITY
from cgkit.core.errors import ParamError
from cgkit.core.exact import EXACT, Number, normalize, spell_point
from cgkit.core.kinds import EXACT_POINT, Kind, Real, choice, listing
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import Column, Constant, Table, Trace

Curve = tuple[Poly, Poly]

FORMS = ("power", "bezier")
FORM = Kind("curve-form", "power|bezier", "power (coefficients) or bezier (control points)",
            choice("curve-form", FORMS).parse)
CURVE = listing(EXACT_POINT, "curve", f"a curve: 1 to {MAX_POINTS} vector coefficients (or "
                "Bézier control points) X,Y in one word, such as '0,0 1,0 0,1'", hi=MAX_POINTS)
"""One curve of the two: its words in one quoted word (the command takes two lists)."""



def curve(words: Sequence[Vec] | None, form: str, flag: str) -> Curve:
    """(x(t), y(t)) from vector coefficients or Bézier control points.

    Examples
    --------
    >>> curve(((1, 0), (2, 0), (0, 1)), "power", "FIRST")
    ((1, 2), (0, 0, 1))
    >>> curve(((0, 0), (1, 1), (2, 0)), "bezier", "FIRST")
    ((0, 2), (0, 2, -2))
    """
    vs = control_points(words, flag, 2 if form == "bezier" else 1)
    if form == "bezier":
        return power_form(vs)
    return trim([v[0] for v in vs]), trim([v[1] for v in vs])


def derivative(c: Curve, r: int, t: Number) -> Vec:
    """The r-th derivative of the curve at t.

    Examples
    --------
    >>> derivative(((0, 1), (0, 0, 1)), 1, 1)  # (t, t²)′ at t = 1
    (1, 2)
    """
    for _ in range(r):
        c = (pderiv(c[0]), pderiv(c[1]))
    return vpoly_eval(c, t)


def _ratio(v: Vec, w: Vec) -> Number | None:
    """λ with w = λ·v, if there is one (v ≠ 0)."""
    if v == (0, 0) or cross(v, w) != 0:
        return None
    return normalize(Fraction(dot(v, w)) / dot(v, v))


@dataclass(frozen=True, slots=True)
class JointStep:
    """One derivative order r at the joint and what it decides."""

    k: int = column("r", aliases=("r", "k", "order", "derivative"),
                    meaning="the derivative order r")
    p: Vec = column("P⁽ʳ⁾(t₁)", "P^{(r)}(t_1)", kind="point",
                    aliases=("p(r)(t1)", "p(r)", "p", "first"),
                    meaning="the r-th derivative of the first curve at its end t₁")
    q: Vec = column("Q⁽ʳ⁾(t₀)", "Q^{(r)}(t_0)", kind="point",
                    aliases=("q(r)(t0)", "q(r)", "q", "second"),
                    meaning="the r-th derivative of the second curve at its start t₀")
    c: str = column("Cʳ", "C^r", kind="text", aliases=("cr", "c^r", "c", "parametric"),
                    meaning="whether the joint is Cʳ: P⁽ʲ⁾ = Q⁽ʲ⁾ for every j ≤ r")
    g: str = column("Gʳ", "G^r", kind="text", aliases=("gr", "g^r", "g", "geometric"),
                    meaning="whether the joint is Gʳ")
    scale: Number | None = column("λ", r"\lambda", aliases=("λ", "lambda", "l"),
                                  meaning="λ with Q′ = λ·P′ (same tangent direction if > 0)")
    mu: Number | None = column("μ", r"\mu", aliases=("μ", "mu", "m"),
                               meaning="μ with Q″ − λ²·P″ = μ·P′ (same curvature vector)")


class Joint(NamedTuple):
    """A continuity worksheet's context: the two curves and where they meet."""

    first: Curve
    second: Curve
    p_end: Number
    q_start: Number


def _holds(value: Any) -> bool:
    """A Cʳ or Gʳ cell that says yes (a student's own spelling, any case)."""
    return str(value).strip().lower() == "yes"


def _mu(p1: Vec, p2: Vec, q2: Vec, lam: Number) -> Number | None:
    """μ with Q″ − λ²·P″ = μ·P′ (0 when the two sides are already equal), else None."""
    rest = (normalize(q2[0] - Fraction(lam) ** 2 * p2[0]),
            normalize(q2[1] - Fraction(lam) ** 2 * p2[1]))
    return _ratio(p1, rest) if rest != (0, 0) else 0


def joint_step(ctx: Joint, prev: JointStep | None, r: int, work: Work) -> JointStep:
    """Row r: both r-th derivatives at the joint, then Cʳ, λ or μ and Gʳ from the row above.

    r = 0: the curves meet (C⁰ = G⁰).  r = 1: C¹ if also P′ = Q′; λ with
    Q′ = λ·P′ when G⁰; G¹ if λ > 0.  r = 2: C² if also P″ = Q″; with G¹, μ
    from the row above's P′ and λ; G² if there is one.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> ctx = Joint(((0, 1), (0, 0, 1)), ((1, 2), (1, 4)), 1, 0)
    >>> joint_step(ctx, JointStep(0, (1, 1), (1, 1), "yes", "yes", None, None), 1, PLAIN)
    JointStep(k=1, p=(1, 2), q=(2, 4), c='no', g='yes', scale=2, mu=None)
    """
    p = work("p", lambda: derivative(ctx.first, r, ctx.p_end))
    q = work("q", lambda: derivative(ctx.second, r, ctx.q_start))
    c_before = prev is None or _holds(prev.c)
    g_before = prev is None or _holds(prev.g)
    c = work("c", lambda: _yes(c_before and p == q))
    if r == 0:
        return JointStep(r, p, q, c, work("g", lambda: _yes(p == q)), work("scale", lambda: None),
                         work("mu", lambda: None))
    if r == 1:
        lam = work("scale", lambda: _ratio(p, q) if g_before else None)
        g = work("g", lambda: _yes(g_before and lam is not None and lam > 0))
        return JointStep(r, p, q, c, g, lam, work("mu", lambda: None))
    assert prev is not None  # row 2 follows row 1
    lam_before = prev.scale
    mu = work("mu", lambda: _mu(prev.p, p, q, lam_before)
              if g_before and lam_before is not None else None)
    g = work("g", lambda: _yes(g_before and mu is not None))
    return JointStep(r, p, q, c, g, work("scale", lambda: None), mu)


Curves = Annotated[tuple[Vec, ...], CURVE]


@algorithm("curve", "continuity", "Continuity of joined curves",
           summary="Two parametric curves joined at a point: the derivatives at the joint and "
                   "the C0, C1, C2 and G0, G1, G2 tests (coefficients or Bézier control points).",
           example="'0,0 1,0 0,1' '1,1 2,4 1/2,5'", step=joint_step, pictures=FIGURE,
           examples=("'0,0 1,2 3,2 4,0' '4,0 6,-4 8,0 9,2' --form bezier",),
           slips=CONTINUITY)
def continuity(first: Annotated[Curves, Arg("the first curve P: coefficients a0 a1 ... (or "
                                            "control points), one quoted word", ("--p",))],
               second: Annotated[Curves, Arg("the second curve Q, likewise", ("--q",))], *,
               form: Annotated[str, FORM, Arg("power (vector coefficients) or bezier "
                                              "(control points)")] = "power",
               p_end: Annotated[Real, Arg("the parameter where P ends")] = 1,
               q_start: Annotated[Real, Arg("the parameter where Q starts")] = 0) -> Trace:
    """Test C⁰–C² and G⁰–G² where P(t₁) meets Q(t₀).

    Parameters
    ----------
    first, second : sequence of (x, y)
        Vector coefficients a₀ a₁ … (``form="power"``) or Bézier control points.
    form : str
        ``"power"`` or ``"bezier"``.
    p_end, q_start : Number
        The parameters of the joint on P and on Q.

    Examples
    --------
    Two cubic Bézier segments whose joint is collinear with the neighbouring
    control points, at twice the distance: G¹ with λ = 2, not C¹.

    >>> tr = continuity(((0, 0), (1, 2), (3, 2), (4, 0)), ((4, 0), (6, -4), (8, 0), (9, 2)),
    ...                 form="bezier")
    >>> [(s.c, s.g, s.scale) for s in tr.steps][:2]
    [('yes', 'yes', None), ('no', 'yes', 2)]
    """
    if form not in FORMS:
        raise ParamError("--form", FORM.expected, form)
    cp, cq = curve(first, form, "FIRST"), curve(second, form, "SECOND")
    ctx = Joint(cp, cq, p_end, q_start)
    steps = unfold(joint_step, ctx, 3)
    dp, dq = [s.p for s in steps], [s.q for s in steps]
    lam, mu = steps[1].scale, steps[2].mu
    c_order = max((s.k for s in steps if all(x.c == "yes" for x in steps[:s.k + 1])), default=-1)
    g_order = max((s.k for s in steps if all(x.g == "yes" for x in steps[:s.k + 1])), default=-1)
    lo, hi = Fraction(p_end) - 1, Fraction(q_start) + 1
    picture = shapes([], polyline(cp, lo, p_end, 24), [dp[0]])
    for shape in picture:
        shape["role"] = "original"
    picture += shapes([], polyline(cq, q_start, hi, 24), [dq[0]])
    return Trace.of(
        f"Continuity of P at t = {EXACT.format(p_end)} and Q at t = "
        f"{EXACT.format(q_start)}: {spell_point(dp[0])} → {spell_point(dq[0])}",
        {"first": tuple(first or ()), "second": tuple(second or ()), "form": form,
         "p_end": p_end, "q_start": q_start},
        constants=(Constant("t1", "t₁", "t_1", "", p_end, note="the joint on P"),
                   Constant("t0", "t₀", "t_0", "", q_start, note="the joint on Q")),
        columns=columns(JointStep), steps=steps,
        result={"c": c_order, "g": g_order, "lambda": lam, "mu": mu,
                "p_derivatives": dp, "q_derivatives": dq, "pixels": [], "shapes": picture},
        tables=(_curve_table(cp, cq), _curvature_table(dp, dq)),
        notes=_notes(steps, c_order, g_order), context=ctx)


def _notes(steps: Sequence[JointStep], c: int, g: int) -> tuple[str, ...]:
    """The verdict, then what decided it (λ ≤ 0, a zero tangent, μ = 0)."""
    lam, mu = steps[1].scale, steps[2].mu
    notes = [_summary(c, g)]
    if lam is not None and lam <= 0:
        notes.append(f"Q′ = {EXACT.format(lam)}·P′: the tangents are parallel but do not point "
                     "the same way, so the joint is not G¹.")
    if (0, 0) in (steps[1].p, steps[1].q):
        notes.append("A tangent vector is zero at the joint: no tangent direction, so no G¹.")
    if mu == 0 and g == 2:
        notes.append("μ = 0: Q″ = λ²·P″, the derivatives are proportional as Hearn & Baker "
                     "state G².")
    return tuple(notes)


def _yes(ok: bool) -> str:
    return "yes" if ok else "no"


def _summary(c: int, g: int) -> str:
    def name(letter: str, r: int) -> str:
        return f"{letter}{'⁰¹²'[r]}" if r >= 0 else f"not {letter}⁰"

    return f"The joint is {name('C', c)} and {name('G', g)}."


def _curve_table(cp: Curve, cq: Curve) -> Table:
    rows: list[dict[str, Any]] = []
    for name, c in (("P", cp), ("Q", cq)):
        for mark in ("", "′", "″"):
            rows.append({"curve": f"{name}{mark}(t)", "x": poly_expr(c[0]),
                         "y": poly_expr(c[1])})
            c = (pderiv(c[0]), pderiv(c[1]))
    columns = (Column("curve", "curve", r"\text{curve}", "text"),
               Column("x", "x", "x", "expr"), Column("y", "y", "y", "expr"))
    return Table("curves", "The curves and their derivatives", columns, tuple(rows))


def _curvature_table(dp: Sequence[Vec], dq: Sequence[Vec]) -> Table:
    rows = []
    for name, d in (("P at t₁", dp), ("Q at t₀", dq)):
        num, speed2 = cross(d[1], d[2]), dot(d[1], d[1])
        kappa = float(num) / math.sqrt(float(speed2)) ** 3 if speed2 else None
        rows.append({"side": name, "num": num, "speed2": speed2, "kappa": kappa})
    columns = (Column("side", "side", r"\text{side}", "text"),
               Column("num", "x′y″ − y′x″", "x'y'' - y'x''"),
               Column("speed2", "|v|²", "|v|^2"),
               Column("kappa", "κ (float)", r"\kappa"))
    return Table("curvature", "Curvature κ = (x′y″ − y′x″)/|v|³ at the joint", columns,
                 tuple(rows))
