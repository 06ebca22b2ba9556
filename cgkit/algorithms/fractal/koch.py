"""The Koch curve and snowflake: segments, lengths and areas per iteration, and the curve.

Decisions stated once
    *Construction.*  Iteration 0 is one segment of length L; each iteration
    replaces every segment by four of a third of its length (the L-system
    F → F+F−−F+F with 60° turns), so iteration k has N_k = 4ᵏ segments of
    length s_k = L/3ᵏ and the curve has length L_k = N_k·s_k = L·(4/3)ᵏ.
    *Snowflake.*  Three curves on the sides of an equilateral triangle of
    side L: 3·4ᵏ sides, perimeter 3·L_k.  Iteration k (k ≥ 1) adds one
    triangle of side L/3ᵏ on each of the 3·4ᵏ⁻¹ sides of iteration k − 1, each
    of area A₀/9ᵏ, so A_k/A₀ = A_{k−1}/A₀ + 3·4ᵏ⁻¹/9ᵏ = (8 − 3·(4/9)ᵏ)/5 → 8/5.
    *Exactness.*  Counts, lengths and area ratios are exact fractions
    (computed by the recurrences, as by hand); A₀ = (√3/4)·L², the limit
    area and D = ln 4/ln 3 are irrational and given as floats.  The curve's
    vertices are exact lattice points (:mod:`cgkit.algorithms.fractal.lattice`); the
    picture's y values are floats (√3).
    *Bounds.*  At most :data:`MAX_ITERATIONS` iterations are tabulated; the
    picture shows iteration min(n, :data:`DRAWN`) (4⁴ = 256 segments).

Glossary: k iteration; N_k segments of the curve; s_k segment length; L_k
curve length; A_k snowflake area, A₀ that of the initial triangle; D the
similarity dimension.

Examples
--------
>>> t = koch(iterations=3)
>>> [(s.segments, s.length, s.total) for s in t.steps][-1]
(64, Fraction(1, 27), Fraction(64, 27))
>>> t.steps[2].area
Fraction(40, 27)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated, Any

from cgkit.algorithms.fractal.common import check_iterations, check_positive, triangle_area
from cgkit.algorithms.fractal.lattice import STEPS, Lattice, plane
from cgkit.algorithms.fractal.slips import KOCH
from cgkit.core.exact import EXACT, Number, normalize
from cgkit.core.kinds import NonNegative, Real
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Constant, Trace, check_length

MAX_ITERATIONS = 20
"""Most iterations tabulated (4²⁰ ≈ 10¹² segments: far beyond any exam)."""

DRAWN = 4
"""Highest iteration whose curve goes into the picture."""



@dataclass(frozen=True, slots=True)
class KochStep:
    """One iteration: the curve's segments and lengths, the snowflake's sides and area."""

    k: int = column("k")
    segments: int = column("N_k = 4ᵏ", "N_k", aliases=("nk", "n", "segments", "4k"),
                           meaning="the number of segments of the curve")
    length: Number = column("s_k = L/3ᵏ", "s_k", aliases=("sk", "s", "segmentlength", "l/3k"),
                            meaning="the length of one segment")
    total: Number = column("L_k = N_k·s_k", "L_k", aliases=("lk", "length", "curvelength"),
                           meaning="the length of the curve")
    sides: int = column("snowflake sides 3·4ᵏ", r"3 \cdot 4^k",
                        aliases=("sides", "3·4k", "snowflakesides"),
                        meaning="the number of sides of the snowflake")
    perimeter: Number = column("perimeter 3·L_k", "P_k", aliases=("pk", "p", "perimeter"),
                               meaning="the snowflake's perimeter")
    added: int = column("triangles added", r"\Delta n_k",
                        aliases=("added", "triangles", "newtriangles", "deltank"),
                        meaning="the triangles added in this iteration, one per side before it")
    area: Number = column("A_k/A₀", "A_k/A_0", aliases=("ak/a0", "area", "arearatio", "ak"),
                          meaning="the snowflake's area as a multiple of the initial triangle's")


@dataclass(frozen=True, slots=True)
class KochStart:
    """The construction's context: L, the initial segment (the snowflake's side)."""

    length: Number


def koch_step(ctx: KochStart, prev: KochStep | None, k: int, work: Work) -> KochStep:
    """Iteration k from iteration k − 1: ×4 segments, ÷3 length, + one triangle a side.

    Iteration k adds a triangle of side L/3ᵏ (area A₀/9ᵏ) on each of the
    3·4ᵏ⁻¹ sides of iteration k − 1.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> koch_step(KochStart(1), KochStep(1, 4, Fraction(1, 3), Fraction(4, 3), 12,
    ...                                  4, 3, Fraction(4, 3)), 2, PLAIN).area
    Fraction(40, 27)
    """
    segments = work("segments", lambda: 1 if prev is None else 4 * prev.segments)
    length = work("length", lambda: normalize(Fraction(ctx.length) if prev is None
                                              else Fraction(prev.length) / 3))
    total = work("total", lambda: normalize(segments * Fraction(length)))
    sides = work("sides", lambda: 3 * segments)
    perimeter = work("perimeter", lambda: normalize(3 * Fraction(total)))
    added = work("added", lambda: 0 if prev is None else prev.sides)
    area = work("area", lambda: 1 if prev is None
                else normalize(Fraction(prev.area) + Fraction(added, 9**k)))
    return KochStep(k, segments, length, total, sides, perimeter, added, area)


def koch_directions(n: int) -> list[int]:
    """Directions (multiples of 60°) of the 4ⁿ segments: F → F+F−−F+F.

    Examples
    --------
    >>> koch_directions(1)
    [0, 1, 5, 0]
    """
    dirs = [0]
    for _ in range(n):
        dirs = [e for d in dirs for e in (d, (d + 1) % 6, (d - 1) % 6, d)]
    return dirs


def koch_vertices(n: int) -> list[Lattice]:
    """The 4ⁿ + 1 vertices of iteration n, in lattice steps of L/3ⁿ.

    Examples
    --------
    >>> koch_vertices(1)
    [(0, 0), (1, 0), (1, 1), (2, 0), (3, 0)]
    """
    a, b = 0, 0
    out = [(a, b)]
    for d in koch_directions(n):
        a, b = a + STEPS[d][0], b + STEPS[d][1]
        out.append((a, b))
    return out


def _constants(length: Number) -> tuple[Constant, ...]:
    a0 = triangle_area(length, "the snowflake's initial triangle")
    return (
        Constant("ratio", "L_{k+1}/L_k", r"L_{k+1}/L_k", "4 · 1/3", Fraction(4, 3),
                 note="each segment becomes 4 of a third of its length"),
        a0,
        Constant("A_limit", "A_∞", r"A_\infty", "(8/5)·A₀", 8 / 5 * a0.value,
                 note="A_k/A₀ = (8 − 3·(4/9)ᵏ)/5 → 8/5"),
        Constant("D", "D", "D", "ln 4 / ln 3", math.log(4) / math.log(3),
                 note="4 copies scaled by 1/3"),
    )


@algorithm("fractal", "koch", "Koch curve and snowflake",
           summary="Koch curve per iteration: 4ᵏ segments of L/3ᵏ, length L·(4/3)ᵏ; snowflake "
                   "area series.",
           example="--iterations 3", step=koch_step, pictures=FIGURE | ANIMATED,
           slips=KOCH)
def koch(*, iterations: Annotated[NonNegative, Arg(f"last iteration n (0 to {MAX_ITERATIONS})")],
         length: Annotated[Real, Arg("initial segment length L (default 1)")] = 1,
         max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """The Koch curve (and snowflake) table for iterations 0..n.

    Parameters
    ----------
    iterations : int
        The last iteration n tabulated.
    length : Number
        L, the initial segment (the snowflake's triangle side).
    max_steps : int
        Refuse tables longer than this.

    Examples
    --------
    >>> t = koch(iterations=2, length=9)
    >>> [(s.k, s.segments, s.length, s.total) for s in t.steps]
    [(0, 1, 9, 9), (1, 4, 3, 12), (2, 16, 1, 16)]
    >>> len(t.result["shapes"][0]["points"])  # one polyline through 4² + 1 points
    17
    """
    check_iterations(iterations, "--iterations", 0, MAX_ITERATIONS)
    check_positive(length, "--length")
    check_length(iterations + 1, max_steps)
    ctx = KochStart(length)
    steps = unfold(koch_step, ctx, iterations + 1)
    last = steps[-1]
    drawn = min(iterations, DRAWN)
    unit = Fraction(length) / 3**drawn
    points = [plane(p, unit) for p in koch_vertices(drawn)]
    shapes: list[dict[str, Any]] = [{"role": "result", "kind": "polyline", "points": points,
                                     "name": "curve", "step": drawn}]
    # For animations: row k shows iteration k's curve (the last drawn one from then on).
    stages = [{"role": "result", "kind": "polyline", "name": "curve", "step": k, "until": k,
               "points": [plane(p, Fraction(length) / 3**k) for p in koch_vertices(k)]}
              for k in range(drawn)]
    notes = [f"After {iterations} iterations: {last.segments} segments of length "
             f"{EXACT.format(last.length)}, curve length {EXACT.format(last.total)}.",
             "Snowflake: sides = 3·N_k, perimeter = 3·L_k, area A_k = (A_k/A₀)·A₀."]
    if drawn < iterations:
        notes.append(f"The picture shows iteration {drawn} ({4**drawn} segments).")
    return Trace.of(
        f"Koch curve, L = {EXACT.format(length)}, iterations 0–{iterations}",
        {"iterations": iterations, "length": length},
        constants=_constants(length), columns=columns(KochStep), steps=steps,
        result={"segments": last.segments, "segment_length": last.length,
                "length": last.total, "area_ratio": last.area, "drawn": drawn,
                "shapes": shapes, "marks": stages},
        notes=tuple(notes), context=ctx)
