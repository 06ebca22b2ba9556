"""Forward kinematics of a planar chain: joint positions from link lengths and joint angles.

Decisions stated once
    *Chain.*  The base joint is at the origin and link 1 starts there; link
    i has length L_i and joint angle θ_i measured from the direction of link
    i − 1 (from the x axis for link 1), counter-clockwise positive, in
    degrees.  The absolute direction of link i is φ_i = θ_1 + … + θ_i and
    its far end is P_i = P_{i−1} + L_i·(cos φ_i, sin φ_i); P_n is the end
    effector.  The same chain as matrices (column vectors):
    P_n = R(θ_1)·T(L_1, 0)·R(θ_2)·T(L_2, 0)···R(θ_n)·T(L_n, 0)·(0, 0, 1).
    *Exactness.*  Lengths and angles are exact numbers.  cos φ and sin φ of
    a multiple of 15° are exact surds (cos 30° = √3/2; see
    :mod:`cgkit.maths.surds`), and positions stay exact; any other angle
    makes the positions floats.  A trace holds a surd as its text
    (``1+√3``); the ``≈`` column gives every position as floats.
    *Absolute angles* (``--joint-angles absolute``, conventions row 25): the
    given angles are the directions φ_i from the x axis, as notes writing
    P = Σ L_i(cos θ_i, sin θ_i) give them; the θ_i column then shows the
    joint angles φ_i − φ_{i−1} they imply.  Both columns are shown either
    way, so a table matches the notes whichever angle they give.

Glossary: n number of links; L_i link length; θ_i joint angle (relative);
φ_i absolute direction of link i; P_i = (x_i, y_i) the far end of link i
(P_0 the base, P_n the end effector).

Examples
--------
The syllabus chain: L = 2, 1 with θ = 30°, 45°, so φ = 30°, 75°.

>>> t = forward((2, 1), (30, 45))
>>> [s.position for s in t.steps]
[(0, 0), ('√3', 1), ('(-√2+4√3+√6)/4', '(4+√2+√6)/4')]

The same chain with its directions from the x axis given instead:

>>> from cgkit.core.conventions import HB
>>> t = forward((2, 1), (30, 75), convention=HB.with_choices(joint_angles="absolute"))
>>> [(s.theta, s.phi) for s in t.steps[1:]], t.result["end"]
([(30, 30), (45, 75)], ('(-√2+4√3+√6)/4', '(4+√2+√6)/4'))
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated, Any

from cgkit.algorithms.kinematics.conventions import JOINT_ANGLES, absolute
from cgkit.algorithms.kinematics.slips import FORWARD
from cgkit.core.conventions import HB, Convention
from cgkit.core.errors import ParamError
from cgkit.core.exact import EXACT, Number, normalize, parse_number
from cgkit.core.kinds import Kind, listing
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Constant, Expr, Trace, check_length
from cgkit.maths.surds import Scalar, add, cos_deg, mul, shown, sin_deg

MAX_LINKS = 50
"""Longest chain accepted (exam chains have two to four links)."""


def parse_numbers(text: str) -> tuple[Number, ...]:
    """``"2,1.5,-3/4"``: one to :data:`MAX_LINKS` exact numbers separated by commas.

    Examples
    --------
    >>> parse_numbers("2, 1.5,-3/4")
    (2, Fraction(3, 2), Fraction(-3, 4))
    """
    words = text.split(",")
    if not 1 <= len(words) <= MAX_LINKS:
        raise ValueError(text)
    return tuple(parse_number(w) for w in words)


def _positive(text: str) -> Number:
    value = parse_number(text)
    if value <= 0:
        raise ValueError(text)
    return value


LENGTHS = listing(Kind("length", "L", "a positive length", _positive), "lengths",
                  f"1 to {MAX_LINKS} positive link lengths such as 2,1", hi=MAX_LINKS,
                  separator=r"[\s,]+")
"""Link lengths: one word ``2,1`` (or ``'2 1'``), like every number list."""
ANGLES = listing(Kind("angle", "A", "an angle in degrees", parse_number), "angles",
                 f"1 to {MAX_LINKS} joint angles in degrees such as 30,45", hi=MAX_LINKS,
                 separator=r"[\s,]+")
"""Joint angles in degrees, one per link."""

Lengths = Annotated[tuple[Number, ...], LENGTHS]
Angles = Annotated[tuple[Number, ...], ANGLES]



@dataclass(frozen=True, slots=True)
class JointStep:
    """Link k: its length, joint angle, absolute direction and far end (row 0 is the base)."""

    k: int = column("i", aliases=("k", "link", "joint"))
    length: Number | None = column("L_i", aliases=("l", "li", "length"),
                                   meaning="the length of link i")
    theta: Number | None = column("θ_i (°)", r"\theta_i",
                                  aliases=("θ", "θi", "theta", "angle", "relative"),
                                  meaning="the joint angle of link i, from link i − 1")
    phi: Number | None = column("φ_i (°)", r"\phi_i",
                                aliases=("φ", "φi", "phi", "absolute", "direction"),
                                meaning="the absolute direction φ_i = θ_1 + … + θ_i")
    position: tuple[Number | str, Number | str] = column(
        "(x_i, y_i)", kind="point", aliases=("p", "pi", "position", "(x,y)", "joint position"),
        meaning="the far end P_i of link i")
    approx: tuple[float, float] = column(
        "≈ (x_i, y_i)", r"\approx (x_i, y_i)", kind="point",
        aliases=("≈", "approx", "≈(x,y)", "decimal"), meaning="P_i in decimals")


@dataclass(frozen=True, slots=True)
class Chain:
    """The chain's context: link lengths, joint angles and the exact joint positions.

    The positions stand in for a previous row's surd (``1+√3``), which a row
    holds only as text.
    """

    lengths: tuple[Number, ...]
    angles: tuple[Number, ...]
    joints: tuple[tuple[Scalar, Scalar], ...]
    absolute: bool = False
    """Are ``angles`` the directions φ_i from the x axis (not joint angles θ_i)?"""

    def before(self, k: int, position: tuple[Number | str, Number | str]) -> tuple[Scalar, Scalar]:
        """P_{k−1} exactly, from the previous row's ``position`` where it is a number pair."""
        if all(not isinstance(c, str) for c in position):
            return position[0], position[1]  # type: ignore[return-value]
        if tuple(shown(c) for c in self.joints[k - 1]) == tuple(position):
            return self.joints[k - 1]  # the chain's own surd, written as text
        raise ValueError(f"a position the method cannot read: {position}")


def joint_positions(lengths: tuple[Number, ...], angles: tuple[Number, ...],
                    absolute: bool = False) -> list[tuple[Scalar, Scalar]]:
    """P_0 = (0, 0), P_1, …, P_n, exactly where the angles allow.

    ``absolute``: the angles are the directions φ_i themselves.

    Examples
    --------
    >>> joint_positions((1, 1), (90, -90))
    [(0, 0), (0, 1), (1, 1)]
    >>> joint_positions((1, 1), (90, 0), absolute=True)
    [(0, 0), (0, 1), (1, 1)]
    """
    x: Scalar = 0
    y: Scalar = 0
    phi: Number = 0
    out = [(x, y)]
    for length, theta in zip(lengths, angles, strict=True):
        phi = normalize(Fraction(theta) if absolute else Fraction(phi) + Fraction(theta))
        c, s = _cos_sin(phi)
        x, y = add(x, mul(length, c)), add(y, mul(length, s))
        out.append((x, y))
    return out


def _cos_sin(phi: Number) -> tuple[Scalar, Scalar]:
    """cos φ and sin φ: exact surds for multiples of 15°, else floats from ``math``.

    (``math.sin`` directly: sin 10° as cos 80° would be an ulp off.)
    """
    if Fraction(phi) % 15 == 0:
        return cos_deg(phi), sin_deg(phi)
    r = math.radians(phi)
    return math.cos(r), math.sin(r)


def positions_float(lengths: tuple[Number, ...], angles: tuple[float, ...]
                    ) -> list[tuple[float, float]]:
    """The joint positions in floating point (angles in degrees, any value)."""
    x = y = phi = 0.0
    out = [(x, y)]
    for length, theta in zip(lengths, angles, strict=True):
        phi += theta
        x += float(length) * math.cos(math.radians(phi))
        y += float(length) * math.sin(math.radians(phi))
        out.append((x, y))
    return out


def _far_end(ctx: Chain, k: int, prev: JointStep, phi: Number) -> tuple[Scalar, Scalar]:
    """P_k = P_{k−1} + L_k·(cos φ_k, sin φ_k)."""
    x, y = ctx.before(k, prev.position)
    c, s = _cos_sin(phi)
    length = ctx.lengths[k - 1]
    return add(x, mul(length, c)), add(y, mul(length, s))


def joint_step(ctx: Chain, prev: JointStep | None, k: int, work: Work) -> JointStep:
    """Row k: link k's length and angle, φ_k = φ_{k−1} + θ_k, then its far end P_k.

    Row 0 is the base P_0 = (0, 0).  With absolute angles φ_k is given and
    θ_k = φ_k − φ_{k−1} is worked out from it.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> chain = Chain((3, 4), (0, 90), ((0, 0), (3, 0), (3, 4)))
    >>> joint_step(chain, JointStep(1, 3, 0, 0, (3, 0), (3.0, 0.0)), 2, PLAIN)
    JointStep(k=2, length=4, theta=90, phi=90, position=(3, 4), approx=(3.0, 4.0))
    """
    if prev is None:
        return JointStep(0, work("length", lambda: None), work("theta", lambda: None),
                         work("phi", lambda: None), work("position", lambda: (0, 0)),
                         work("approx", lambda: (0.0, 0.0)))
    length = work("length", lambda: ctx.lengths[k - 1])
    before = Fraction(prev.phi or 0)  # φ_0 = 0: link 1 is measured from the x axis
    if ctx.absolute:
        phi = work("phi", lambda: ctx.angles[k - 1])
        theta = work("theta", lambda: normalize(Fraction(phi) - before))
    else:
        theta = work("theta", lambda: ctx.angles[k - 1])
        phi = work("phi", lambda: normalize(before + Fraction(theta)))
    position = work("position", lambda: tuple(shown(c) for c in _far_end(ctx, k, prev, phi)))
    approx = work("approx", lambda: tuple(float(c) for c in _far_end(ctx, k, prev, phi)))
    return JointStep(k, length, theta, phi, position, approx)  # type: ignore[arg-type]


def check_chain(lengths: tuple[Number, ...], angles: tuple[Number, ...]) -> None:
    """Refuse a chain whose lengths and angles do not pair up, or non-positive lengths."""
    if not 1 <= len(lengths) <= MAX_LINKS or any(v <= 0 for v in lengths):
        raise ParamError("LENGTHS", LENGTHS.expected, ",".join(map(EXACT.format, lengths)))
    if len(angles) != len(lengths):
        raise ParamError("ANGLES", f"{len(lengths)} angles, one per link",
                         ",".join(map(EXACT.format, angles)))


def _constants(lengths: tuple[Number, ...]) -> tuple[Constant, ...]:
    reach = normalize(sum(Fraction(v) for v in lengths))
    return (Constant("n", "n", "n", "", len(lengths), note="links"),
            Constant("reach", "ΣL_i", r"\sum L_i", "L_1 + … + L_n", reach,
                     Expr(" + ".join(f"{{l{i}}}" for i in range(len(lengths))),
                          tuple((f"l{i}", v) for i, v in enumerate(lengths))),
                     note="the end effector is at most this far from the base"))


@algorithm("kinematics", "forward", "Forward kinematics (planar chain)",
           summary="Forward kinematics of a planar chain: absolute angles φ_i = Σθ and joint "
                   "positions P_i = P_{i−1} + L_i(cos φ_i, sin φ_i), exact surds for multiples "
                   "of 15°.",
           example="2,1 30,45", switches=(JOINT_ANGLES,), step=joint_step,
           pictures=FIGURE | ANIMATED, slips=FORWARD,
           reason="cgkit.algorithms.kinematics.reasons:reason")
def forward(lengths: Annotated[Lengths, Arg("link lengths L1,L2,...", ("--lengths",))],
            angles: Annotated[Angles, Arg("joint angles in degrees, each relative to the "
                                          "previous link (--joint-angles absolute: each "
                                          "from the x axis)", ("--angles",))], *,
            convention: Convention = HB, max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Forward kinematics: every joint position of a planar chain, link by link.

    Parameters
    ----------
    lengths : tuple of Number
        L_1, …, L_n, all positive.
    angles : tuple of Number
        θ_1, …, θ_n in degrees, each relative to the previous link; under
        ``joint_angles=absolute`` the directions φ_1, …, φ_n from the x axis.
    convention : Convention
        Uses ``joint_angles`` (see the module docstring).
    max_steps : int
        Longest table built (n + 1 rows).

    Examples
    --------
    A square corner: L = 3, 4 with θ = 0°, 90° ends at (3, 4).

    >>> forward((3, 4), (0, 90)).result["end"]
    (3, 4)
    """
    check_chain(lengths, angles)
    check_length(len(lengths) + 1, max_steps)
    given_phi = absolute(convention)
    exact = joint_positions(lengths, angles, given_phi)
    ctx = Chain(lengths, angles, tuple(exact), given_phi)
    steps = unfold(joint_step, ctx, len(lengths) + 1)
    end = steps[-1]
    notes = (["Angles from the x axis: φ_i as given, θ_i = φ_i − φ_{i−1}; "
              "P_n = Σ L_i·(cos φ_i, sin φ_i)."] if given_phi else
             ["φ_i = θ_1 + … + θ_i; P_i = P_{i−1} + L_i·(cos φ_i, sin φ_i)."])
    notes.append("P_n = R(θ_1)·T(L_1, 0)···R(θ_n)·T(L_n, 0)·(0, 0, 1), column vectors.")
    if any(isinstance(c, float) for p in exact for c in p):
        notes.append("An angle that is not a multiple of 15° has no exact cosine here: the "
                     "positions are floats.")
    return Trace.of(
        "Forward kinematics: L = " + ", ".join(map(EXACT.format, lengths))
        + ("; φ = " if given_phi else "; θ = ") + ", ".join(map(EXACT.format, angles)) + "°",
        {"lengths": lengths, "angles": angles},
        constants=_constants(lengths), columns=columns(JointStep), steps=steps,
        result={"end": end.position, "end_approx": end.approx,
                "joints": [s.position for s in steps], "shapes": chain_shapes(
                    [s.approx for s in steps], rows=range(1, len(steps)))},
        notes=tuple(notes), context=ctx)


def chain_shapes(joints: list[tuple[float, float]],
                 target: tuple[float, float] | None = None,
                 rows: Sequence[int | None] | None = None) -> list[dict[str, Any]]:
    """The links as segments and the joints as points, for the picture.

    ``rows``: the row from which each link is shown (an animation adds them one by one);
    the joints are shown with the last link.
    """
    out: list[dict[str, Any]] = [
        {"role": "result", "kind": "segment", "points": [a, b], "name": "link",
         **({} if rows is None or rows[i] is None else {"step": rows[i]})}
        for i, (a, b) in enumerate(itertools.pairwise(joints))]
    out.append({"role": "original", "kind": "point", "points": joints, "name": "joint",
                **({} if not rows else {"step": max(r or 0 for r in rows)})})
    if target is not None:
        out.append({"role": "window", "kind": "point", "points": [target], "name": "target",
                    "labels": ["T"]})
    return out
