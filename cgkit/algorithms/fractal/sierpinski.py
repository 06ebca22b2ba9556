"""The Sierpinski triangle: triangles, side, holes and remaining area per iteration.

Decisions stated once
    *Construction.*  Iteration 0 is a filled equilateral triangle of side L;
    each iteration joins the midpoints of every remaining triangle's sides
    and removes the middle one, so iteration k keeps T_k = 3ᵏ triangles of
    side L/2ᵏ.  The holes removed so far number 1 + 3 + … + 3ᵏ⁻¹ =
    (3ᵏ − 1)/2; the remaining area is (3/4)ᵏ·A₀ and the total perimeter of
    the remaining triangles 3ᵏ·3·L/2ᵏ = 3L·(3/2)ᵏ.
    *Exactness.*  Every table value is exact, computed by the recurrences
    (×3 triangles, ÷2 side, ×3/4 area) as by hand; A₀ = (√3/4)·L² and
    D = ln 3/ln 2 are irrational and given as floats.  Vertices are exact
    lattice points (:mod:`cgkit.algorithms.fractal.lattice`); only the picture's y
    values are floats.
    *Bounds.*  At most :data:`MAX_ITERATIONS` iterations; the picture shows
    the triangles of iteration min(n, :data:`DRAWN`) (3⁵ = 243 triangles).

Glossary: k iteration; T_k remaining triangles; a_k their side; H_k holes
removed so far; A_k remaining area, A₀ the initial triangle's; P_k the
total perimeter of the remaining triangles.

Examples
--------
>>> [(s.triangles, s.side, s.area) for s in sierpinski(iterations=2).steps]
[(1, 1, 1), (3, Fraction(1, 2), Fraction(3, 4)), (9, Fraction(1, 4), Fraction(9, 16))]
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated, Any

from cgkit.algorithms.fractal.common import check_iterations, check_positive, triangle_area
from cgkit.algorithms.fractal.lattice import Lattice, plane
from cgkit.algorithms.fractal.slips import SIERPINSKI
from cgkit.core.exact import EXACT, Number, normalize
from cgkit.core.kinds import NonNegative, Real
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Constant, Trace, check_length

MAX_ITERATIONS = 30
"""Most iterations tabulated."""

DRAWN = 5
"""Highest iteration whose triangles go into the picture."""


Triangle = tuple[Lattice, Lattice, Lattice]


@dataclass(frozen=True, slots=True)
class SierpinskiStep:
    """One iteration: triangles kept, their side, holes so far, area kept, perimeter."""

    k: int = column("k")
    triangles: int = column("T_k = 3ᵏ", "T_k", aliases=("tk", "t", "triangles", "3k"),
                            meaning="the number of triangles kept")
    side: Number = column("a_k = L/2ᵏ", "a_k", aliases=("ak", "a", "side", "l/2k"),
                          meaning="the side of each triangle kept")
    holes: int = column("holes (3ᵏ − 1)/2", "H_k", aliases=("hk", "h", "holes", "removed"),
                        meaning="the triangles removed so far")
    area: Number = column("A_k/A₀ = (3/4)ᵏ", "A_k/A_0", aliases=("ak/a0", "area", "arearatio"),
                          meaning="the area kept as a multiple of the initial triangle's")
    removed: Number = column("removed 1 − (3/4)ᵏ", r"1 - A_k/A_0",
                             aliases=("1-ak/a0", "arearemoved", "removedarea"),
                             meaning="the area removed as a multiple of the initial triangle's")
    perimeter: Number = column("P_k = 3ᵏ·3a_k", "P_k", aliases=("pk", "p", "perimeter"),
                               meaning="the total perimeter of the triangles kept")


@dataclass(frozen=True, slots=True)
class SierpinskiStart:
    """The construction's context: L, the side of the initial triangle."""

    side: Number


def sierpinski_step(ctx: SierpinskiStart, prev: SierpinskiStep | None, k: int,
                    work: Work) -> SierpinskiStep:
    """Iteration k from iteration k − 1: the middle of every triangle removed.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> row = SierpinskiStep(1, 3, Fraction(1, 2), 1, Fraction(3, 4), Fraction(1, 4),
    ...                      Fraction(9, 2))
    >>> sierpinski_step(SierpinskiStart(1), row, 2, PLAIN)
    SierpinskiStep(k=2, triangles=9, side=Fraction(1, 4), holes=4, area=Fraction(9, 16), \
removed=Fraction(7, 16), perimeter=Fraction(27, 4))
    """
    triangles = work("triangles", lambda: 1 if prev is None else 3 * prev.triangles)
    side = work("side", lambda: normalize(Fraction(ctx.side) if prev is None
                                          else Fraction(prev.side) / 2))
    holes = work("holes", lambda: 0 if prev is None else prev.holes + prev.triangles)
    area = work("area", lambda: 1 if prev is None
                else normalize(Fraction(prev.area) * Fraction(3, 4)))
    removed = work("removed", lambda: normalize(1 - Fraction(area)))
    perimeter = work("perimeter", lambda: normalize(3 * Fraction(side) * triangles))
    return SierpinskiStep(k, triangles, side, holes, area, removed, perimeter)


def subdivide(triangles: list[Triangle]) -> list[Triangle]:
    """Keep the three corner triangles of each: the midpoints of the sides cut it in four.

    Lattice coordinates must be even (the caller scales by 2ⁿ), so the midpoints
    are lattice points too.

    Examples
    --------
    >>> subdivide([((0, 0), (2, 0), (0, 2))])
    [((0, 0), (1, 0), (0, 1)), ((1, 0), (2, 0), (1, 1)), ((0, 1), (1, 1), (0, 2))]
    """
    out: list[Triangle] = []
    for p, q, r in triangles:
        pq, qr, rp = ((p[0] + q[0]) // 2, (p[1] + q[1]) // 2), \
            ((q[0] + r[0]) // 2, (q[1] + r[1]) // 2), ((r[0] + p[0]) // 2, (r[1] + p[1]) // 2)
        out += [(p, pq, rp), (pq, q, qr), (rp, qr, r)]
    return out


def sierpinski_triangles(n: int) -> list[Triangle]:
    """The 3ⁿ triangles of iteration n in lattice steps of L/2ⁿ, from (0,0), (2ⁿ,0), (0,2ⁿ)."""
    s = 2**n
    triangles: list[Triangle] = [((0, 0), (s, 0), (0, s))]
    for _ in range(n):
        triangles = subdivide(triangles)
    return triangles


def _constants(side: Number) -> tuple[Constant, ...]:
    return (
        triangle_area(side, "the initial triangle"),
        Constant("ratio", "A_{k+1}/A_k", r"A_{k+1}/A_k", "3 · (1/2)²", Fraction(3, 4),
                 note="3 triangles of half the side remain of each"),
        Constant("D", "D", "D", "ln 3 / ln 2", math.log(3) / math.log(2),
                 note="3 copies scaled by 1/2"),
    )


@algorithm("fractal", "sierpinski", "Sierpinski triangle",
           summary="Sierpinski triangle per iteration: 3ᵏ triangles of side L/2ᵏ, area (3/4)ᵏ, "
                   "holes.",
           example="--iterations 3", step=sierpinski_step, pictures=FIGURE | ANIMATED,
           slips=SIERPINSKI)
def sierpinski(*, iterations: Annotated[NonNegative,
                                        Arg(f"last iteration n (0 to {MAX_ITERATIONS})")],
               side: Annotated[Real, Arg("side L of the initial triangle (default 1)")] = 1,
               max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """The Sierpinski triangle table for iterations 0..n.

    Parameters
    ----------
    iterations : int
        The last iteration n tabulated.
    side : Number
        L, the side of the initial triangle.
    max_steps : int
        Refuse tables longer than this.

    Examples
    --------
    >>> t = sierpinski(iterations=3, side=8)
    >>> [(s.triangles, s.side, s.holes, s.perimeter) for s in t.steps]
    [(1, 8, 0, 24), (3, 4, 1, 36), (9, 2, 4, 54), (27, 1, 13, 81)]
    >>> len(t.result["shapes"])
    27
    """
    check_iterations(iterations, "--iterations", 0, MAX_ITERATIONS)
    check_positive(side, "--side")
    check_length(iterations + 1, max_steps)
    ctx = SierpinskiStart(side)
    steps = unfold(sierpinski_step, ctx, iterations + 1)
    last = steps[-1]
    drawn = min(iterations, DRAWN)
    unit = Fraction(side) / 2**drawn
    shapes: list[dict[str, Any]] = [
        {"role": "result", "kind": "polygon", "points": [plane(p, unit) for p in tri],
         "fill": True, "name": "triangles kept", "step": drawn}
        for tri in sierpinski_triangles(drawn)]
    # For animations: row k shows iteration k's triangles (the last drawn one from then on).
    stages = [{"role": "result", "kind": "polygon", "fill": True, "name": "triangles kept",
               "step": k, "until": k,
               "points": [plane(p, Fraction(side) / 2**k) for p in tri]}
              for k in range(drawn) for tri in sierpinski_triangles(k)]
    notes = [f"After {iterations} iterations: {last.triangles} triangles of side "
             f"{EXACT.format(last.side)}, {EXACT.format(last.area)} of the area remains."]
    if drawn < iterations:
        notes.append(f"The picture shows iteration {drawn} ({3**drawn} triangles).")
    return Trace.of(
        f"Sierpinski triangle, L = {EXACT.format(side)}, iterations 0–{iterations}",
        {"iterations": iterations, "side": side},
        constants=_constants(side), columns=columns(SierpinskiStep), steps=steps,
        result={"triangles": last.triangles, "side": last.side, "area_ratio": last.area,
                "drawn": drawn, "shapes": shapes, "marks": stages},
        notes=tuple(notes), context=ctx)
