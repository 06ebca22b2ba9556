"""In-betweening: the positions between two key frames, linear or with simulated acceleration.

Decisions stated once
    *Frames.*  n in-betweens lie between the key frames P0 (j = 0) and P1
    (j = n + 1); the table lists all n + 2 frames, key frames included.
    *Timing* as Hearn & Baker simulate it (the in-between at j has the
    fraction t_j of the way from P0 to P1):

    ``linear``       t_j = j / (n + 1) (equal spacing, constant speed);
    ``ease-in``      t_j = 1 − cos θ_j with θ_j = j·90° / (n + 1) (acceleration:
                     the spacing grows, the motion speeds up);
    ``ease-out``     t_j = sin θ_j, θ_j as above (deceleration);
    ``ease-in-out``  t_j = (1 − cos θ_j) / 2 with θ_j = j·180° / (n + 1)
                     (accelerate, then decelerate).

    H&B write the angle in radians, jπ / 2(n + 1); the table gives θ_j in
    degrees, exactly.  The position is P_j = P0 + t_j·(P1 − P0).
    *Exactness.*  Linear timing is exact (fractions).  A cosine or sine is
    exact where it is rational (θ a multiple of 90°, or cos 60° = ½) and a
    float otherwise (cos 30° = √3/2 is irrational): use ``--precision`` to
    show such values as decimals.

Glossary: n number of in-betweens; j frame index (0 and n + 1 are the key
frames); θ_j the timing angle in degrees; t_j the fraction of the path
travelled at frame j; (x_j, y_j) the in-between position.

Examples
--------
Three in-betweens from (0, 0) to (8, 4), constant speed:

>>> t = inbetween((0, 0), (8, 4), frames=3)
>>> [(s.t, s.x, s.y) for s in t.steps][1:4]
[(Fraction(1, 4), 2, 1), (Fraction(1, 2), 4, 2), (Fraction(3, 4), 6, 3)]
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated, Any

from cgkit.algorithms.animate.slips import INBETWEEN
from cgkit.core.errors import ParamError
from cgkit.core.exact import Number, normalize, spell_point
from cgkit.core.kinds import POSITIVE, ExactPoint, Kind, Positive
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Constant, Expr, Trace, check_length
from cgkit.maths.surds import Scalar, Surd, cos_deg, sin_deg

Point = tuple[Number, Number]

TIMINGS: dict[str, str] = {
    "linear": "t_j = j / (n + 1)",
    "ease-in": "t_j = 1 − cos θ_j, θ_j = j·90° / (n + 1)",
    "ease-out": "t_j = sin θ_j, θ_j = j·90° / (n + 1)",
    "ease-in-out": "t_j = (1 − cos θ_j) / 2, θ_j = j·180° / (n + 1)",
}
"""Timing name → the formula of t_j."""


def _timing(text: str) -> str:
    word = text.strip().lower()
    if word not in TIMINGS:
        raise ValueError(text)
    return word


TIMING = Kind("timing", "|".join(TIMINGS), "one of " + ", ".join(TIMINGS), _timing)



@dataclass(frozen=True, slots=True)
class InbetweenStep:
    """One frame: its index j, timing angle θ_j (eased timings only), t_j and position."""

    k: int = column("j", aliases=("k", "frame#", "i", "n"))
    frame: str = column("frame", r"\text{frame}", kind="text", aliases=("type", "kind"),
                        meaning="a key frame or an in-between")
    theta: Number | None = column("θ_j (°)", r"\theta_j", aliases=("θ", "θj", "theta", "angle"),
                                  meaning="the timing angle θ_j = j·Δθ")
    t: Number = column("t_j", aliases=("t", "tj", "fraction"),
                       meaning="the fraction of the path travelled at frame j")
    x: Number = column("x_j", aliases=("x", "xj"), meaning="x of the in-between position")
    y: Number = column("y_j", aliases=("y", "yj"), meaning="y of the in-between position")


@dataclass(frozen=True, slots=True)
class Keyframes:
    """The in-betweens' context: the key frames, how many in-betweens, the timing."""

    p0: Point
    p1: Point
    n: int
    timing: str

    @property
    def span(self) -> int:
        """θ runs over 90° (ease-in, ease-out) or 180° (ease-in-out)."""
        return 180 if self.timing == "ease-in-out" else 90


def _real(v: Scalar) -> Number:
    """A cosine or sine as a trace holds it: a rational exactly, a surd as a float."""
    if isinstance(v, Surd):
        return float(v)
    return v if isinstance(v, float) else normalize(Fraction(v))


def eased(timing: str, theta: Number) -> Number:
    """t_j of an eased timing at the angle θ_j (degrees).

    Examples
    --------
    >>> eased("ease-in", 60), eased("ease-out", 90), eased("ease-in-out", 90)
    (Fraction(1, 2), 1, Fraction(1, 2))
    """
    if timing == "ease-out":
        return _real(sin_deg(theta))
    t = 1 - _real(cos_deg(theta))
    if timing == "ease-in":
        return t
    return t / 2 if isinstance(t, float) else normalize(Fraction(t, 2))


def fraction_of_path(timing: str, j: int, n: int) -> tuple[Number | None, Number]:
    """``(θ_j, t_j)`` of frame ``j`` of ``n`` in-betweens (θ_j None for linear timing).

    Examples
    --------
    >>> fraction_of_path("ease-in", 2, 2)
    (60, Fraction(1, 2))
    >>> fraction_of_path("ease-out", 3, 2)
    (90, 1)
    >>> fraction_of_path("linear", 1, 4)
    (None, Fraction(1, 5))
    """
    if timing == "linear":
        return None, normalize(Fraction(j, n + 1))
    span = 180 if timing == "ease-in-out" else 90
    theta = normalize(Fraction(j * span, n + 1))
    return theta, eased(timing, theta)


def _lerp(a: Number, b: Number, t: Number) -> Number:
    if isinstance(t, float):
        return float(a) + t * float(b - a)
    return normalize(Fraction(a) + Fraction(t) * (Fraction(b) - Fraction(a)))


def inbetween_step(ctx: Keyframes, prev: InbetweenStep | None, j: int,
                   work: Work) -> InbetweenStep:
    """Frame j: θ_j = θ_(j−1) + Δθ (or t_j = t_(j−1) + Δt when linear), t_j, then P_j.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> ctx = Keyframes((0, 0), (10, 0), 2, "ease-in")
    >>> inbetween_step(ctx, InbetweenStep(1, "in-between", 30, 0.1339745962155614,
    ...                                   1.339745962155614, 0.0), 2, PLAIN)
    InbetweenStep(k=2, frame='in-between', theta=60, t=Fraction(1, 2), x=5, y=0)
    """
    frame = work("frame", lambda: "key" if j in (0, ctx.n + 1) else "in-between")
    if ctx.timing == "linear":
        theta = None
        t = work("t", lambda: 0 if prev is None
                 else normalize(Fraction(prev.t) + Fraction(1, ctx.n + 1)))
    else:
        theta = work("theta", lambda: 0 if prev is None
                     else normalize(Fraction(prev.theta or 0) + Fraction(ctx.span, ctx.n + 1)))
        t = work("t", lambda: eased(ctx.timing, theta))
    x = work("x", lambda: _lerp(ctx.p0[0], ctx.p1[0], t))
    y = work("y", lambda: _lerp(ctx.p0[1], ctx.p1[1], t))
    return InbetweenStep(j, frame, theta, t, x, y)


def _constants(ctx: Keyframes) -> tuple[Constant, ...]:
    (x0, y0), (x1, y1), n = ctx.p0, ctx.p1, ctx.n
    constants = [
        Constant("n", "n", "n", "", n, note="in-betweens"),
        Constant("dx", "Δx", r"\Delta x", "x_1 − x_0", normalize(Fraction(x1) - x0),
                 Expr("{a} − {b}", (("a", x1), ("b", x0)))),
        Constant("dy", "Δy", r"\Delta y", "y_1 − y_0", normalize(Fraction(y1) - y0),
                 Expr("{a} − {b}", (("a", y1), ("b", y0)))),
    ]
    if ctx.timing == "linear":
        constants.append(Constant("dt", "Δt", r"\Delta t", "1 / (n + 1)",
                                  Fraction(1, n + 1), Expr("1 / ({n} + 1)", (("n", n),)),
                                  note="t_j = j·Δt"))
    else:
        constants.append(Constant("dtheta", "Δθ", r"\Delta\theta", f"{ctx.span}° / (n + 1)",
                                  normalize(Fraction(ctx.span, n + 1)),
                                  Expr(f"{ctx.span} / ({{n}} + 1)", (("n", n),)), unit="°",
                                  note="θ_j = j·Δθ"))
    return tuple(constants)


@algorithm("animate", "inbetween", "In-betweening",
           summary="In-betweens of a moving point: t_j linear, or H&B's 1 − cos / sin "
                   "acceleration and deceleration, and the positions P0 + t_j·(P1 − P0).",
           example="0,0 10,0 --frames 2 --timing ease-in", step=inbetween_step,
           pictures=FIGURE | ANIMATED, slips=INBETWEEN)
def inbetween(p0: Annotated[ExactPoint, Arg("the point X,Y in the first key frame")],
              p1: Annotated[ExactPoint, Arg("the point X,Y in the second key frame")], *,
              frames: Annotated[Positive, Arg("n, the number of in-betweens")],
              timing: Annotated[str, TIMING, Arg("how t_j grows: " + ", ".join(TIMINGS))
                                ] = "linear",
              max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """The in-between positions of a point moving from key frame P0 to key frame P1.

    Parameters
    ----------
    p0, p1 : (Number, Number)
        The point in the first and the second key frame.
    frames : int
        n, the number of in-betweens (>= 1).
    timing : str
        ``linear``, ``ease-in`` (1 − cos), ``ease-out`` (sin) or ``ease-in-out``.
    max_steps : int
        Longest table built (n + 2 rows).

    Examples
    --------
    Two accelerating in-betweens: θ = 30°, 60°, so t = 1 − √3/2 (a float) and ½.

    >>> t = inbetween((0, 0), (10, 0), frames=2, timing="ease-in")
    >>> [s.theta for s in t.steps], round(t.steps[1].t, 4), t.steps[2].x
    ([0, 30, 60, 90], 0.134, 5)
    """
    if timing not in TIMINGS:
        raise ParamError("--timing", TIMING.expected, timing)
    if frames < 1:
        raise ParamError("--frames", POSITIVE.expected, frames)
    check_length(frames + 2, max_steps)
    ctx = Keyframes(p0, p1, frames, timing)
    steps = unfold(inbetween_step, ctx, frames + 2)
    shown = tuple(c for c in columns(InbetweenStep) if c.key != "theta" or timing != "linear")
    positions = [(s.x, s.y) for s in steps]
    notes = [f"{TIMINGS[timing]}; P_j = P0 + t_j·(P1 − P0)."]
    if any(isinstance(s.t, float) for s in steps):
        notes.append("Where cos θ_j or sin θ_j is irrational (cos 30° = √3/2), t_j and the "
                     "position are floats.")
    return Trace.of(
        f"In-betweens {spell_point(p0)} → {spell_point(p1)}: n = {frames}, {timing}",
        {"p0": p0, "p1": p1, "frames": frames, "timing": timing},
        constants=_constants(ctx), columns=shown, steps=steps,
        result={"frames": positions, "t": [s.t for s in steps], "shapes": _shapes(positions),
                "marks": [{"role": "result", "kind": "point", "points": [(s.x, s.y)],
                           "step": row, "name": "position of this row's frame",
                           "labels": [s.frame]} for row, s in enumerate(steps)]},
        notes=tuple(notes), context=ctx)



def _shapes(positions: list[Point]) -> list[dict[str, Any]]:
    return [{"role": "original", "kind": "segment", "points": [positions[0], positions[-1]],
             "name": "key frames P0 → P1"},
            {"role": "result", "kind": "point", "points": positions[1:-1], "name": "in-between",
             "step": len(positions) - 1}]
