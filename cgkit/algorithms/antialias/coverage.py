"""Exact shapes and pixels for antialiasing: the thick line, the pixel square, overlaps.

Decisions stated once
    *Pixels.*  Pixel (x, y) is the unit square [x − ½, x + ½] × [y − ½, y + ½]
    centred on the grid point (x, y), y up (as the pictures draw it).
    *A line of width w* is the parallelogram Hearn & Baker's vertical-span
    method fills: for |m| ≤ 1 the points with x between the endpoints' x and
    |y − ŷ(x)| ≤ w/2 (its perpendicular width is w/√(1 + m²)); for |m| > 1
    the same with x and y swapped.  Its corners are exact, so overlaps and
    coverage stay exact (a rectangle of perpendicular width w has corners
    with √(Δx² + Δy²) in them).
    *The shape is given as its points* (``POINTS``; ``--line`` and
    ``--polygon`` are older spellings): two points are a line, of width
    ``--width`` (default 1); three or more a polygon, which must be simple
    with positive area (either orientation).
    *Covered* (supersampling): a sub-pixel is covered when its centre lies
    inside the shape or on its boundary (closed shape, exact test).
    *Overlap* (area sampling): the shape clipped to the pixel square by
    Sutherland–Hodgman (the square is convex, so the clipped list's shoelace
    area is the overlap area even for a concave shape).

Glossary: shape the closed polygon being antialiased; (x, y) a pixel; n
sub-pixels per side; strip the column x − ½ ≤ X ≤ x + ½.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from fractions import Fraction
from typing import Annotated, Any, NamedTuple, TypeVar

from cgkit.core.errors import ParamError
from cgkit.core.exact import Number, normalize
from cgkit.core.kinds import NUMBER, Points
from cgkit.core.params import Arg
from cgkit.core.steps import PLAIN, Work
from cgkit.core.trace import Constant, Expr, check_length
from cgkit.maths.polygons import (
    Point,
    number_text,
    point,
    signed_area,
    simplicity_problem,
    text,
)

HALF = Fraction(1, 2)
R = TypeVar("R")
C = TypeVar("C")


class Done(ValueError):
    """No pixel is left for another row: the table is complete."""


def rows_until_done(step: Callable[[C, R | None, int, Work], R], ctx: C,
                    limit: int) -> tuple[R, ...]:
    """The rows of ``step`` until it finds no further pixel (at most ``limit``)."""
    rows: list[R] = []
    while len(rows) < limit:
        try:
            rows.append(step(ctx, rows[-1] if rows else None, len(rows), PLAIN))
        except Done:
            break
    return tuple(rows)


# The shape and the candidates are NamedTuples, not dataclasses: a frozen dataclass costs
# a command's cold start about 4 M instructions to create at import, a NamedTuple a seventh.
class Shape(NamedTuple):
    """The closed region to antialias: its vertices and how it was given."""

    vertices: tuple[Point, ...]
    description: str
    params: dict[str, Any]
    constants: tuple[Constant, ...]


ShapePoints = Annotated[Points, Arg("the shape: a line's two endpoints X,Y X,Y (with --width), "
                                    "or a simple polygon's vertices 'X,Y X,Y X,Y ...'",
                                    ("--line", "--polygon"))]
Width = Annotated[Number | None, NUMBER,
                  Arg("a line's width w (vertical span for |m| ≤ 1; default 1)")]


def thick_line(a: Point, b: Point, w: Number) -> tuple[Point, ...]:
    """The parallelogram of a line of width ``w`` (vertical span for |m| ≤ 1).

    Examples
    --------
    >>> [text(p) for p in thick_line((0, 0), (4, 2), 1)]
    ['(0, -0.5)', '(4, 1.5)', '(4, 2.5)', '(0, 0.5)']
    >>> [text(p) for p in thick_line((0, 0), (1, 3), 2)]
    ['(1, 0)', '(2, 3)', '(0, 3)', '(-1, 0)']
    """
    h = Fraction(w) / 2
    if abs(Fraction(b[1] - a[1])) <= abs(Fraction(b[0] - a[0])):
        if b[0] < a[0]:
            a, b = b, a
        return (point(a[0], a[1] - h), point(b[0], b[1] - h),
                point(b[0], b[1] + h), point(a[0], a[1] + h))
    if b[1] < a[1]:
        a, b = b, a
    return (point(a[0] + h, a[1]), point(b[0] + h, b[1]),
            point(b[0] - h, b[1]), point(a[0] - h, a[1]))


def _exact(p: Point) -> Point:
    return point(Fraction(p[0]), Fraction(p[1]))


def shape_of(points: Sequence[Point], width: Number | None) -> Shape:
    """The shape from its points: two are a line of ``width`` (default 1), more a polygon."""
    words = " ".join(text(p) for p in points) or "nothing"
    if len(points) < 2:
        raise ParamError("POINTS", "two endpoints X,Y X,Y (a line, with --width) or three or "
                         "more vertices (a polygon)", words)
    if len(points) > 2:
        return _polygon(points, width)
    a, b = (_exact(p) for p in points)
    if a == b:
        raise ParamError("POINTS", "two different endpoints", f"{text(a)} {text(b)}")
    width = 1 if width is None else width
    if not width > 0:
        raise ParamError("--width", "a width w > 0", width)
    w = normalize(Fraction(width))
    dx, dy = normalize(b[0] - a[0]), normalize(b[1] - a[1])
    steep = abs(Fraction(dy)) > abs(Fraction(dx))
    constants = [
        Constant("dx", "Δx", r"\Delta x", "x₁ − x₀", dx,
                 Expr("{x1} − {x0}", (("x1", b[0]), ("x0", a[0])))),
        Constant("dy", "Δy", r"\Delta y", "y₁ − y₀", dy,
                 Expr("{y1} − {y0}", (("y1", b[1]), ("y0", a[1])))),
    ]
    if steep:
        constants.append(Constant("m_inv", "1/m", "1/m", "Δx / Δy", normalize(Fraction(dx) / dy),
                                  Expr("{dx} / {dy}", (("dx", dx), ("dy", dy)))))
    else:
        constants.append(Constant("m", "m", "m", "Δy / Δx", normalize(Fraction(dy) / dx),
                                  Expr("{dy} / {dx}", (("dy", dy), ("dx", dx)))))
    constants.append(Constant("half_width", "w/2", "w/2", "", normalize(Fraction(w) / 2),
                              Expr("{w} / 2", (("w", w),)),
                              note="horizontal half-span" if steep else "vertical half-span"))
    verts = thick_line(a, b, w)
    span = "horizontal" if steep else "vertical"
    return Shape(verts, f"line {text(a)} → {text(b)} of width {number_text(w)} "
                        f"({span} span): parallelogram {' '.join(text(p) for p in verts)}",
                 {"points": (a, b), "width": w}, tuple(constants))


def _polygon(points: Sequence[Point], width: Number | None) -> Shape:
    """A polygon shape: simple, of positive area, with no width."""
    if width is not None:
        raise ParamError("--width", "no width for a polygon (a line is two points)", width)
    verts = tuple(_exact(p) for p in points)  # floats from Python callers, made exact
    problem = simplicity_problem(list(verts))
    if problem:
        raise ParamError("POINTS", "a simple polygon of positive area",
                         f"{' '.join(text(p) for p in verts)}: {problem}")
    return Shape(verts, f"polygon {' '.join(text(p) for p in verts)}", {"points": verts}, ())


def _clip(poly: Sequence[Point], axis: int, value: Number, low: bool) -> list[Point]:
    """Sutherland–Hodgman against one axis-parallel half-plane (boundary inclusive)."""
    # Each vertex's side once (exact comparisons with Fractions are dear), not per edge.
    inside = [p[axis] >= value if low else p[axis] <= value for p in poly]
    out: list[Point] = []
    for i, v2 in enumerate(poly):
        v1 = poly[i - 1]
        if inside[i - 1] != inside[i]:
            t = Fraction(value - v1[axis]) / (v2[axis] - v1[axis])
            other = v1[1 - axis] + t * (v2[1 - axis] - v1[1 - axis])
            cut = point(value, other) if axis == 0 else point(other, value)
            if not out or out[-1] != cut:
                out.append(cut)
        if inside[i] and (not out or out[-1] != v2):
            out.append(v2)
    if len(out) > 1 and out[0] == out[-1]:
        out.pop()
    return out


def overlap(poly: Sequence[Point], x: int, y: int) -> list[Point]:
    """The shape clipped to pixel (x, y)'s square: left, right, bottom, top.

    Examples
    --------
    >>> [text(p) for p in overlap(thick_line((0, 0), (4, 2), 1), 1, 0)]
    ['(0.5, 0.5)', '(0.5, -0.25)', '(1.5, 0.25)', '(1.5, 0.5)']
    """
    # Clipped in integers as far as it can be: the shape and the square scaled by
    # 2·(the shape's common denominator), so only the cuts are fractions; the points are
    # scaled back (the same exact points, fewer Fraction operations).
    scale = 2 * math.lcm(*(Fraction(c).denominator for v in poly for c in v))
    out: list[Point] = [(int(v[0] * scale), int(v[1] * scale)) for v in poly]
    half = scale // 2
    for axis, value, low in ((0, x * scale - half, True), (0, x * scale + half, False),
                             (1, y * scale - half, True), (1, y * scale + half, False)):
        if out:
            out = _clip(out, axis, value, low)
    return [point(Fraction(p[0]) / scale, Fraction(p[1]) / scale) for p in out]


def overlap_area(piece: Sequence[Point]) -> Number:
    """The unsigned shoelace area of a clipped piece (0 for fewer than three points)."""
    return normalize(abs(Fraction(signed_area(piece)))) if len(piece) >= 3 else 0


def candidate_pixels(poly: Sequence[Point], max_steps: int) -> list[tuple[int, int]]:
    """Pixels whose square meets the shape, column by column (x, then y ascending).

    Each column's y-range comes from the shape clipped to the column's strip,
    so a long diagonal line does not enumerate its whole bounding box.
    """
    xs = [p[0] for p in poly]
    lo, hi = math.ceil(min(xs) - HALF), math.floor(max(xs) + HALF)
    check_length(hi - lo + 1, max_steps)
    out: list[tuple[int, int]] = []
    for x in range(lo, hi + 1):
        strip = _clip(_clip(list(poly), 0, x - HALF, True), 0, x + HALF, False)
        if not strip:
            continue
        ys = [p[1] for p in strip]
        y0, y1 = math.ceil(min(ys) - HALF), math.floor(max(ys) + HALF)
        check_length(len(out) + y1 - y0 + 1, max_steps)
        out += [(x, y) for y in range(y0, y1 + 1)]
    return out


class Candidates(NamedTuple):
    """The pixels whose square meets the shape, column by column, and where each is."""

    pixels: tuple[tuple[int, int], ...]
    position: dict[tuple[int, int], int]

    @staticmethod
    def of(poly: Sequence[Point], max_steps: int) -> Candidates:
        """The candidates of a shape (refused past ``max_steps``: see :func:`candidate_pixels`)."""
        pixels = tuple(candidate_pixels(poly, max_steps))
        return Candidates(pixels, {p: i for i, p in enumerate(pixels)})

    def after(self, pixel: tuple[int, int] | None,
              hit: Callable[[int, int], bool]) -> tuple[int, int]:
        """The first candidate after ``pixel`` (from the first, for None) that ``hit`` accepts.

        Raises :class:`Done` when there is none.
        """
        start = 0 if pixel is None else self.position[pixel] + 1
        for x, y in self.pixels[start:]:
            if hit(x, y):
                return x, y
        raise Done("no further pixel meets the shape")


def shape_shapes(shape: Shape) -> list[dict[str, Any]]:
    """Picture geometry: the shape's outline."""
    return [{"role": "original", "kind": "polygon", "points": list(shape.vertices)}]
