"""Inverse kinematics by cyclic coordinate descent (CCD): rotate one joint at a time.

Decisions stated once
    *Chain* as in :mod:`cgkit.algorithms.kinematics.kinematics`: base at the origin,
    joint angles relative, degrees, counter-clockwise positive.  The starting
    angles are relative joint angles θ_i, or with ``--joint-angles absolute``
    (conventions row 25, as ``kinematics forward`` takes them) each link's
    direction φ_i from the x axis, turned into θ_i = φ_i − φ_{i−1} before the
    first visit.  Every row shows both: θ (what a visit turns) and
    φ_i = θ_1 + … + θ_i.
    *One visit* of joint i rotates links i … n about P_{i−1}, the joint's
    position, so that the end effector E lies on the ray from P_{i−1}
    through the target T: with a = E − P_{i−1} and b = T − P_{i−1},
    Δθ_i = atan2(a × b, a · b) (the signed angle from a to b, in
    (−180°, 180°]); θ_i becomes θ_i + Δθ_i.  A visit never moves E further
    from T (E stays on its circle about P_{i−1} and ends at the point of
    that circle nearest T).
    *Order.*  A sweep visits the joints from the last (nearest the end
    effector) to the first, the usual CCD order.
    *Stopping.*  After every visit the distance d = |T − E| is compared with
    tolerance (``--tol``): d <= tol stops at once.  Otherwise the run stops
    after ``--iterations`` sweeps (a target out of reach never gets within
    tolerance; a note says so).
    *Reachability* is stated up front, as part (b) of an exam question asks:
    the chain reaches exactly the points whose distance |T| from the base
    lies in [r_in, ΣL_i], r_in = max(0, 2·L_max − ΣL_i) (the longest link
    folded back over all the others).  For a target outside that ring no
    pose gets nearer than the limit |T| − ΣL_i (beyond the reach) or
    r_in − |T| (inside the inner circle); the last note gives the best
    distance the run reached and that limit.  |T| and the limit are exact
    where |T|² is a perfect square.
    *Arithmetic.*  atan2, cos and sin are irrational: every value is a
    float (use ``--precision`` for a hand-sized table).  Angles are not
    wrapped into (−180°, 180°].

Glossary: s sweep (iteration) number; i joint visited; Δθ_i its angle
change; θ_1 … θ_n the joint angles after the visit; φ_1 … φ_n the links'
directions from the x axis; E = (x, y) the end
effector; T the target; d = |T − E|; ΣL_i the reach; r_in the inner radius.

Examples
--------
Two unit links along the x axis reaching for (1, 1): one visit of joint 2
turns it by 90° and the end effector is on the target.

>>> t = ccd((1, 1), (0, 0), (1, 1), tol=0.001)
>>> [(s.joint, s.dtheta, s.d) for s in t.steps]
[(None, None, 1.4142135623730951), (2, 90.0, 0.0)]

Starting angles from the x axis: link 1 up (φ₁ = 90°), link 2 along x (φ₂ = 0°),
so θ = (90°, −90°):

>>> from cgkit.core.conventions import HB
>>> t = ccd((1, 1), (90, 0), (0, 2), tol=0.001,
...         convention=HB.with_choices(joint_angles="absolute"))
>>> t.steps[0].angles, t.steps[0].phis, (t.steps[0].x, t.steps[0].y)
((90.0, -90.0), (90.0, 0.0), (1.0, 1.0))
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated, Any

from cgkit.algorithms.kinematics.conventions import JOINT_ANGLES, absolute
from cgkit.algorithms.kinematics.kinematics import (
    Angles,
    Lengths,
    chain_shapes,
    check_chain,
    positions_float,
)
from cgkit.algorithms.kinematics.reach import Reachability, reach_constants
from cgkit.algorithms.kinematics.slips import CCD
from cgkit.core.conventions import HB, Convention
from cgkit.core.errors import ParamError
from cgkit.core.exact import EXACT, Number, normalize
from cgkit.core.kinds import ExactPoint, Positive, Real
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, FIGURE, algorithm
from cgkit.core.steps import Work, unfold_while
from cgkit.core.trace import DEFAULT_MAX_STEPS, Constant, Expr, Trace, check_length

MAX_ITERATIONS = 1000
"""Most sweeps accepted for ``--iterations``."""



@dataclass(frozen=True, slots=True)
class CCDStep:
    """One joint visit (row 0: the starting pose): angle change, pose, end effector, distance."""

    k: int = column("k")
    sweep: int = column("sweep", r"\text{sweep}", aliases=("s", "pass", "iteration", "round"),
                        meaning="the sweep over the joints this visit belongs to")
    joint: int | None = column("joint i", r"\text{joint } i", aliases=("joint", "i", "j"),
                               meaning="the joint turned (the last one first)")
    dtheta: float | None = column("Δθ_i (°)", r"\Delta\theta_i",
                                  aliases=("Δθ", "dθ", "dtheta", "deltatheta", "rotation"),
                                  meaning="the turn atan2(a × b, a · b) of joint i")
    angles: tuple[float, ...] = column("θ (°)", r"\theta", kind="point",
                                       aliases=("θ", "theta", "angles", "pose"),
                                       meaning="every joint angle after the visit")
    phis: tuple[float, ...] = column("φ (°)", r"\phi", kind="point",
                                     aliases=("φ", "phi", "directions", "absolute"),
                                     meaning="every link's direction from the x axis, "
                                             "φ_i = θ_1 + … + θ_i, after the visit")
    x: float = column("x_E", aliases=("x", "xe", "ex"), meaning="x of the end effector")
    y: float = column("y_E", aliases=("y", "ye", "ey"), meaning="y of the end effector")
    d: float = column("d", aliases=("distance", "|t-e|", "error"),
                      meaning="the distance |T − E| from the end effector to the target")


@dataclass(frozen=True, slots=True)
class Reach:
    """CCD's context: the chain, the target, the tolerance and the most sweeps."""

    lengths: tuple[Number, ...]
    angles: tuple[Number, ...]
    goal: tuple[float, float]
    tol: Number
    iterations: int

    def more(self, prev: CCDStep | None) -> bool:
        """Is there a row after ``prev``?  Not within tolerance, nor after the last sweep."""
        if prev is None:
            return True
        return prev.d > self.tol and (prev.joint != 1 or prev.sweep < self.iterations)

    def end(self, angles: tuple[float, ...]) -> tuple[float, float]:
        """The end effector E at these joint angles."""
        return positions_float(self.lengths, angles)[-1]

    def distance(self, x: float, y: float) -> float:
        """d = |T − E|."""
        return math.hypot(self.goal[0] - x, self.goal[1] - y)


def rotation_to_target(pivot: tuple[float, float], end: tuple[float, float],
                       target: tuple[float, float]) -> float:
    """Δθ in degrees turning ``end`` about ``pivot`` onto the ray towards ``target``.

    Examples
    --------
    >>> rotation_to_target((0.0, 0.0), (1.0, 0.0), (-1.0, 1.0))
    135.0
    """
    ax, ay = end[0] - pivot[0], end[1] - pivot[1]
    bx, by = target[0] - pivot[0], target[1] - pivot[1]
    if (ax == 0 and ay == 0) or (bx == 0 and by == 0):
        return 0.0  # E (or T) on the pivot: every rotation is as good as none
    return math.degrees(math.atan2(ax * by - ay * bx, ax * bx + ay * by))


def _turned(angles: tuple[float, ...], joint: int, dtheta: float) -> tuple[float, ...]:
    """The pose with joint ``joint`` turned by ``dtheta``."""
    pose = list(angles)
    pose[joint - 1] += dtheta
    return tuple(pose)


def _turn(ctx: Reach, angles: tuple[float, ...], joint: int) -> float:
    """Δθ for joint ``joint`` at the pose ``angles``."""
    joints = positions_float(ctx.lengths, angles)
    return rotation_to_target(joints[joint - 1], joints[-1], ctx.goal)


def directions(angles: tuple[float, ...]) -> tuple[float, ...]:
    """φ_i = θ_1 + … + θ_i: each link's direction from the x axis.

    Examples
    --------
    >>> directions((90.0, -90.0, 45.0))
    (90.0, 0.0, 45.0)
    """
    return tuple(itertools.accumulate(angles))


def joint_angles(phis: tuple[Number, ...]) -> tuple[Number, ...]:
    """θ_i = φ_i − φ_{i−1} (φ_0 = 0): the joint angles of directions from the x axis.

    Examples
    --------
    >>> joint_angles((90, 0, 45))
    (90, -90, 45)
    """
    return tuple(normalize(Fraction(b) - Fraction(a)) if not isinstance(a, float)
                 and not isinstance(b, float) else float(b) - float(a)
                 for a, b in zip((0, *phis), phis, strict=False))


def _pose(ctx: Reach, work: Work, k: int, sweep: int, joint: int | None,
          dtheta: float | None, angles: tuple[float, ...]) -> CCDStep:
    """The row for a pose: its directions, the end effector there and its distance to the
    target."""
    phis = work("phis", lambda: directions(tuple(angles)))
    x = work("x", lambda: ctx.end(angles)[0])
    y = work("y", lambda: ctx.end(angles)[1])
    d = work("d", lambda: ctx.distance(x, y))
    return CCDStep(k, sweep, joint, dtheta, angles, phis, x, y, d)


def ccd_step(ctx: Reach, prev: CCDStep | None, k: int, work: Work) -> CCDStep:
    """Visit k: the next joint down (the last one after joint 1), turned onto the target ray.

    Row 0 is the starting pose.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> start = CCDStep(0, 0, None, None, (0.0, 0.0), (0.0, 0.0), 2.0, 0.0, 1.4142135623730951)
    >>> ccd_step(Reach((1, 1), (0, 0), (1.0, 1.0), 0.001, 10), start, 1, PLAIN).dtheta
    90.0
    """
    if prev is None:
        return _pose(ctx, work, 0, work("sweep", lambda: 0), work("joint", lambda: None),
                     work("dtheta", lambda: None),
                     work("angles", lambda: tuple(float(a) for a in ctx.angles)))
    n = len(ctx.lengths)
    last = prev.joint
    wrap = last is None or last == 1  # a new sweep starts again at the last joint
    sweep = work("sweep", lambda: prev.sweep + 1 if wrap else prev.sweep)
    joint = work("joint", lambda: n if last is None or last == 1 else last - 1)
    # Δθ turns E about joint i's position P_{i−1}, both at the previous row's pose.
    dtheta = work("dtheta", lambda: _turn(ctx, tuple(prev.angles), joint))
    angles = work("angles", lambda: _turned(tuple(prev.angles), joint, dtheta))
    return _pose(ctx, work, k, sweep, joint, dtheta, angles)
def _best(steps: tuple[CCDStep, ...]) -> CCDStep:
    """The row nearest the target (the first such row)."""
    return min(steps, key=lambda s: s.d)


def _notes(ctx: Reach, steps: tuple[CCDStep, ...], where: Reachability,
           given_phi: tuple[Number, ...] | None = None) -> tuple[str, ...]:
    last, visits = steps[-1], len(steps) - 1
    notes = [where.statement()]
    if given_phi is not None:
        show = ", ".join
        notes.append(f"Starting angles from the x axis: φ = {show(map(EXACT.format, given_phi))}"
                     f"°, so θ_i = φ_i − φ_{{i−1}} = {show(map(EXACT.format, ctx.angles))}°.")
    notes.append("Δθ_i = atan2(a × b, a · b) with a = E − P_{i−1}, b = T − P_{i−1}; "
                 "joints visited from the last to the first.")
    if last.d <= ctx.tol:
        notes.append(f"Within tolerance after {visits} joint visits ({last.sweep} sweeps).")
    else:
        notes.append(f"Not within tolerance after {last.sweep} sweeps.")
    if not where.reachable:
        best = _best(steps)
        why = "out of reach" if where.verdict == "out of reach" else "too near the base"
        notes.append(f"The target is {why}, so unreachable: the best distance reached is d = "
                     f"{best.d:.6g} (row {best.k}); the limit is "
                     f"{EXACT.format(where.limit)}.")
    return tuple(notes)


def _result(ctx: Reach, steps: tuple[CCDStep, ...], where: Reachability) -> dict[str, Any]:
    last, n, best = steps[-1], len(ctx.lengths), _best(steps)
    return {"angles": last.angles, "end": (last.x, last.y), "distance": last.d,
            "converged": last.d <= ctx.tol, "sweeps": last.sweep,
            "reachable": where.reachable, "reachability": where.verdict,
            "limit": where.limit, "best_distance": best.d, "best_row": best.k,
            "shapes": chain_shapes(positions_float(ctx.lengths, last.angles), ctx.goal,
                                   [len(steps) - 1] * n),
            "marks": [{"role": "viewport", "kind": "polyline", "step": s.k, "until": s.k,
                       "name": "chain after this row",
                       "points": positions_float(ctx.lengths, s.angles)} for s in steps]}


@algorithm("kinematics", "ccd", "Inverse kinematics by CCD",
           summary="Cyclic coordinate descent: each joint (last to first) turned by Δθ = "
                   "atan2(a × b, a · b) towards the target, until the end effector is within "
                   "the tolerance.",
           example="2,1 0,0 1,2 --tol 0.01", switches=(JOINT_ANGLES,), step=ccd_step,
           pictures=FIGURE | ANIMATED, slips=CCD)
def ccd(lengths: Annotated[Lengths, Arg("link lengths L1,L2,...", ("--lengths",))],
        angles: Annotated[Angles, Arg("starting joint angles in degrees, each relative to the "
                                      "previous link (--joint-angles absolute: each from the "
                                      "x axis)", ("--angles",))],
        target: Annotated[ExactPoint, Arg("the target X,Y", ("--target",))], *,
        tol: Annotated[Real, Arg("the tolerance: stop once the distance is at most this")],
        iterations: Annotated[Positive, Arg("most sweeps over the joints")] = 10,
        convention: Convention = HB, max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Cyclic coordinate descent from a starting pose towards a target.

    Parameters
    ----------
    lengths, angles : tuple of Number
        The chain and its starting joint angles (degrees, relative; under
        ``joint_angles=absolute`` the links' directions φ_i from the x axis).
    target : (Number, Number)
        T, where the end effector should go.
    tol : Number
        Stop once |T − E| <= tol (positive).
    iterations : int
        Most sweeps over the joints.
    convention : Convention
        Uses ``joint_angles`` (what the starting angles measure).
    max_steps : int
        Longest table built (iterations × n + 1 rows at most).

    Examples
    --------
    One link cannot stretch: the end effector turns towards (0, 3) and stays
    at distance 1 from it.

    >>> t = ccd((2,), (0,), (0, 3), tol=1/10, iterations=2)
    >>> t.steps[1].dtheta, t.result["converged"], round(t.result["distance"], 12)
    (90.0, False, 1.0)
    """
    check_chain(lengths, angles)
    if tol <= 0:
        raise ParamError("--tol", "a positive number", EXACT.format(tol))
    if not 1 <= iterations <= MAX_ITERATIONS:
        raise ParamError("--iterations", f"1 to {MAX_ITERATIONS} sweeps", iterations)
    n = len(lengths)
    check_length(iterations * n + 1, max_steps)
    start = joint_angles(angles) if absolute(convention) else angles
    ctx = Reach(lengths, start, (float(target[0]), float(target[1])), tol, iterations)
    where = Reachability.of(lengths, target)
    steps = unfold_while(ccd_step, ctx, ctx.more, iterations * n + 1)
    return Trace.of(
        "CCD: L = " + ", ".join(map(EXACT.format, lengths)) + f" towards "
        f"({EXACT.format(target[0])}, {EXACT.format(target[1])})",
        {"lengths": lengths, "angles": angles, "target": target, "tol": tol,
         "iterations": iterations},
        constants=(Constant("n", "n", "n", "", n, note="joints, visited n, n − 1, …, 1"),
                   Constant("d0", "d_0", "d_0", "|T − E_0|", steps[0].d,
                            Expr("|({tx}, {ty}) − E_0|", (("tx", target[0]),
                                                          ("ty", target[1])))),
                   *reach_constants(lengths, target, where)),
        columns=columns(CCDStep), steps=steps, result=_result(ctx, steps, where),
        notes=_notes(ctx, steps, where, angles if absolute(convention) else None), context=ctx)
