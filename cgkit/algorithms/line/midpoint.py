"""The midpoint line algorithm: d is F at the midpoint, d += ΔE or ΔNE (Foley's form).

d_k equals Bresenham's p_k; the table also names the move chosen.

Examples
--------
>>> t = midpoint((1, 1), (3, 9))
>>> [(s.p, s.move) for s in t.steps[:3]]
[(-4, 'N'), (0, 'NE'), (-12, 'N')]
"""

from __future__ import annotations

from dataclasses import dataclass

from cgkit.algorithms.line.bresenham import SWITCHES
from cgkit.algorithms.line.constraints import LINE
from cgkit.algorithms.line.octant import (
    DECISION,
    PIXEL_X,
    PIXEL_Y,
    End,
    Octant,
    Start,
    decision_constants,
    delta_constants,
    notes,
)
from cgkit.core.conventions import HB, Convention
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, RASTER, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Constant, Trace, check_length


@dataclass(frozen=True, slots=True)
class MidpointStep:
    """One row of the midpoint-line table: d_k, the move it chose, the new pixel."""

    k: int = column("k")
    p: int = column("dₖ", "d_k", aliases=DECISION, meaning="the decision variable")
    move: str = column("move", kind="text", aliases=("direction", "dir", "choice", "pixelchosen"),
                       meaning="the move chosen (E or NE in the first octant)")
    x: int = column("xₖ₊₁", "x_{k+1}", aliases=PIXEL_X, meaning="x of the pixel plotted")
    y: int = column("yₖ₊₁", "y_{k+1}", aliases=PIXEL_Y, meaning="y of the pixel plotted")


def compass(dx: int, dy: int) -> str:
    """The move from one pixel to the next: ``N``, ``NE``, ``E``, … ."""
    return ("N" if dy > 0 else "S" if dy < 0 else "") + ("E" if dx > 0 else "W" if dx < 0 else "")


def midpoint_step(o: Octant, prev: MidpointStep | None, k: int, work: Work) -> MidpointStep:
    """Row k: d_k from the row before, the move it decides, and the pixel that move reaches."""
    p = work("p", lambda: o.p0 if prev is None else o.next_p(prev.p))
    move = work("move", lambda: compass(*o.delta(p)))
    here = o.start if prev is None else (prev.x, prev.y)
    x = work("x", lambda: o.move(here, p)[0])
    y = work("y", lambda: o.move(here, p)[1])
    return MidpointStep(k, p, move, x, y)


def _foley_names(o: Octant) -> list[Constant]:
    """The constants, the increments named by the move they belong to (ΔE, ΔNE)."""
    axial = compass(*((0, o.smajor) if o.steep else (o.smajor, 0)))
    diag = compass(*((o.sminor, o.smajor) if o.steep else (o.smajor, o.sminor)))
    names = {"inc_axial": axial, "inc_diagonal": diag}
    return [c._replace(symbol="Δ" + names[c.key], latex=rf"\Delta_{{{names[c.key]}}}",
                       formula=c.symbol, note=f"added after a move {names[c.key]}")
            if c.key in names else c
            for c in delta_constants(o.start, o.end) + decision_constants(o, "d")]


@algorithm("line", "midpoint", "Midpoint line",
           summary="Midpoint line algorithm: decision d at the midpoint, d += ΔE or ΔNE.",
           example="1,1 3,9", switches=SWITCHES, step=midpoint_step,
           pictures=RASTER | ANIMATED, constraints=LINE,
           reason="cgkit.algorithms.line.reasons:decision_reason")
def midpoint(start: Start, end: End, *, convention: Convention = HB,
             max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """The midpoint line algorithm (the same decisions as Bresenham's, Foley's names)."""
    o = Octant.of(start, end, convention)
    check_length(o.steps, max_steps)
    steps = unfold(midpoint_step, o, o.steps)
    return Trace.of(
        f"Midpoint line {start} → {end}", {"start": start, "end": end},
        constants=tuple(_foley_names(o)), columns=columns(MidpointStep), steps=steps,
        result={"pixels": [o.start, *((s.x, s.y) for s in steps)],
                "ideal": {"kind": "segment", "points": [start, end]},
                "pixel_steps": [None, *range(len(steps))]},
        notes=notes(o, start), context=o)
