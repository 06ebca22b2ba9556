"""Unweighted area sampling: the exact overlap of each pixel with a thick line or polygon.

Decisions stated once
    *Intensity* I = A, the area of the shape inside the pixel's unit square
    (unweighted area sampling, maximum intensity 1; Hearn & Baker, Foley).
    *Overlap* is the shape clipped to the pixel square by Sutherland–Hodgman
    (left, right, bottom, top), and A its shoelace area -- exact fractions.
    The shape and pixels are those of :mod:`cgkit.algorithms.antialias.coverage` (a line of
    width w is its vertical-span parallelogram).
    *Rows* are the pixels with A > 0, column by column (x, then y ascending):
    row k's pixel is the next such pixel after row k−1's, then its area
    (:func:`area_step`).

Glossary: (x, y) the pixel; A overlap area = intensity; overlap the clipped
polygon's vertices.

Examples
--------
>>> t = area_sampling(((0, 0), (4, 2)))
>>> [(s.x, s.y, str(s.area)) for s in t.steps[:3]]
[(0, 0, '7/16'), (0, 1, '1/16'), (1, 0, '1/2')]
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from functools import cache
from typing import NamedTuple

from cgkit.algorithms.antialias.constraints import ANTIALIAS
from cgkit.algorithms.antialias.coverage import (
    Candidates,
    ShapePoints,
    Width,
    overlap,
    overlap_area,
    rows_until_done,
    shape_of,
    shape_shapes,
)
from cgkit.algorithms.antialias.slips import AREA
from cgkit.core.exact import Number, normalize
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, RASTER, algorithm
from cgkit.core.steps import Work
from cgkit.core.trace import DEFAULT_MAX_STEPS, Column, Table, Trace
from cgkit.maths.polygons import Point, number_text


@dataclass(frozen=True, slots=True)
class AreaStep:
    """One pixel and the area of the shape inside it."""

    k: int = column("k")
    x: int = column("x", aliases=("xk", "pixelx", "xpixel"), meaning="x of the pixel")
    y: int = column("y", aliases=("yk", "pixely", "ypixel"), meaning="y of the pixel")
    area: Number = column("I = A", aliases=("i=a", "a", "area", "i", "intensity", "overlap"),
                          meaning="the area of the shape inside the pixel square: its "
                                  "intensity")


class Overlaps(NamedTuple):  # not a dataclass: cheaper to create at import (cold start)
    """What every row works from: the shape and the pixels it may meet."""

    shape: tuple[Point, ...]
    candidates: Candidates


def area_step(ctx: Overlaps, prev: AreaStep | None, k: int, work: Work) -> AreaStep:
    """Row k: the next pixel the shape covers part of, then that part's area.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> from cgkit.algorithms.antialias.coverage import thick_line
    >>> shape = thick_line((0, 0), (4, 2), 1)
    >>> area_step(Overlaps(shape, Candidates.of(shape, 100)), None, 0, PLAIN)
    AreaStep(k=0, x=0, y=0, area=Fraction(7, 16))
    """
    areas: dict[tuple[int, int], Number] = {}  # the row's pixel's, found while seeking it

    def area_at(x: int, y: int) -> Number:
        if (x, y) not in areas:
            areas[x, y] = overlap_area(overlap(ctx.shape, x, y))
        return areas[x, y]

    pixel = cache(lambda: ctx.candidates.after(None if prev is None else (prev.x, prev.y),
                                               lambda x, y: area_at(x, y) != 0))
    x = work("x", lambda: pixel()[0])
    y = work("y", lambda: pixel()[1])
    area = work("area", lambda: area_at(x, y))
    return AreaStep(k, x, y, area)


@algorithm("antialias", "area", "Unweighted area sampling",
           summary="Area sampling: the exact area of a thick line or polygon inside each pixel "
                   "square (the shape clipped to the pixel), I = A.",
           example="0,0 4,2 --width 1", step=area_step, pictures=RASTER | ANIMATED,
           constraints=ANTIALIAS, slips=AREA)
def area_sampling(points: ShapePoints, *, width: Width = None,
                  max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Unweighted area sampling: I = area of the shape in each pixel, exactly.

    Parameters
    ----------
    points : sequence of points
        A line's two endpoints, or a simple polygon's vertices.
    width : Number, optional
        A line's width w (vertical span for |m| ≤ 1; default 1).
    max_steps : int
        Refuse shapes meeting more pixels than this.

    Examples
    --------
    A triangle covering half of pixel (0, 0) along its diagonal:

    >>> t = area_sampling(((-0.5, -0.5), (0.5, -0.5), (0.5, 0.5)))
    >>> [(s.x, s.y, s.area) for s in t.steps]
    [(0, 0, Fraction(1, 2))]
    >>> from cgkit.maths.polygons import text
    >>> [text(p) for p in t.tables[0].rows[0]["overlap"]]
    ['(-0.5, -0.5)', '(0.5, -0.5)', '(0.5, 0.5)']
    """
    shape = shape_of(points, width)
    ctx = Overlaps(shape.vertices, Candidates.of(shape.vertices, max_steps))
    steps = rows_until_done(area_step, ctx, len(ctx.candidates.pixels))
    pieces = [{"k": s.k, "pixel": (s.x, s.y), "overlap": tuple(overlap(ctx.shape, s.x, s.y))}
              for s in steps]
    total = normalize(sum((Fraction(s.area) for s in steps), Fraction(0)))
    return Trace.of(
        f"Area sampling: {shape.description.split(':')[0]}", shape.params,
        constants=shape.constants, columns=columns(AreaStep), steps=steps,
        result={"pixels": [(s.x, s.y) for s in steps],
                "intensity": [(s.x, s.y, s.area) for s in steps],
                "intensities": [(s.x, s.y, s.area) for s in steps],
                "total_area": total, "shapes": shape_shapes(shape),
                "pixel_steps": list(range(len(steps))),
                "intensity_steps": list(range(len(steps)))},
        tables=(Table("overlaps", "The shape clipped to each pixel square",
                      (Column("k", "k", "k"), Column("pixel", "pixel", r"\text{pixel}", "point"),
                       Column("overlap", "overlap polygon", r"\text{overlap}", "point")),
                      tuple(pieces)),),
        notes=(f"Shape: {shape.description}.",
               f"The intensities add up to the shape's area, {number_text(total)}."),
        context=ctx)
