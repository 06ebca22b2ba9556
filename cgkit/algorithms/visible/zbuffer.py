"""Depth-buffer (z-buffer) method on a small grid, with incremental depths, exactly.

Each surface is scan-converted from the top scan line down, left to right
along a scan line; at every pixel its depth z is compared with the depth
buffer and, when nearer, written into the depth and refresh (frame) buffers.

Decisions stated once
    *Depth of a pixel* from the plane Ax + By + Cz + D = 0 (H&B):
    z = (−Ax − By − D)/C at a surface's first pixel; along a scan line
    z' = z − A/C (a gap of Δx pixels in a concave span: z − (A/C)·Δx); the
    first pixel of the next scan line down (y − 1) from the previous line's
    first pixel: z' = z + (B − A·Δx)/C, Δx the change in x of the first
    pixel (H&B write Δx = −1/m: z' = z + (A/m + B)/C).  A scan line whose
    line above had no pixels starts again from the plane equation.
    *Pixels.*  Pixel (x, y) is the grid point; it belongs to a surface when
    it lies inside the surface's projection on the xy-plane or on its
    boundary (exact test), so a convex span is [⌈x_left⌉, ⌊x_right⌋].  The
    grid is the bounding box of the projections, at most
    :data:`MAX_SIDE` pixels a side.
    *Nearer* is the ``nearer`` switch: ``larger`` (H&B 2nd ed.: viewer on
    +z looking along −z, depths normalised from 0 at the back plane to 1 at
    the front; the buffer starts at 0 and z > depth(x, y) wins) or
    ``smaller`` (OpenGL / H&B 3rd ed.: the buffer starts at 1, the far
    plane, and z < depth(x, y) wins).  ``--depth0`` overrides the initial
    value; ``empty`` means no surface yet, so any depth wins.
    *Ties* are the ``depth_tie`` switch: H&B's strict test keeps what is
    stored, so only at ties does the frame buffer depend on the drawing
    order (the depth buffer never does); Foley's ``pz >= ReadZ`` writes the
    later surface.
    C = 0 (a surface seen edge-on) has no depth per pixel and is an error.

Glossary: S1, S2, … the surfaces in drawing order; A, B, C, D a surface's
plane; z the depth at (x, y); depth(x, y) the depth buffer before the pixel;
refresh(x, y) the frame buffer after it; Δx the step in x the rule used.

Examples
--------
>>> t = zbuffer([((0, 0, 2), (2, 0, 2), (0, 2, 2))])
>>> [(s.x, s.y, s.rule, s.z) for s in t.steps][:3]
[(0, 2, 'plane', 2), (0, 1, 'down edge', 2), (1, 1, 'z − A/C', 2)]
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated, NamedTuple

from cgkit.algorithms.visible.conventions import (
    DEPTH_TIE,
    NEARER,
    comparison,
    initial_depth,
    writes,
)
from cgkit.algorithms.visible.scene import (
    MAX_SIDE,
    Surfaces,
    covered,
    depth_at,
    grid_table,
    pixel_box,
    pixel_rows,
    plane_constants,
    scene,
    shapes,
    sub,
)
from cgkit.core.conventions import HB, Convention
from cgkit.core.exact import Number, normalize, parse_number
from cgkit.core.kinds import Kind
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, RASTER, algorithm
from cgkit.core.steps import PLAIN, Work
from cgkit.core.trace import DEFAULT_MAX_STEPS, Constant, Trace, check_length
from cgkit.maths.space import Plane, Polygon3, projection


def _depth0(text: str) -> Number | str:
    word = text.strip().lower()
    return "empty" if word == "empty" else parse_number(word)


DEPTH0 = Kind("depth0", "V|empty", "a number such as 0 or 1, or 'empty'", _depth0)

ALONG = ("z − A/C", "z − (A/C)·Δx")
"""The rules along a scan line: the next pixel, or one a gap of Δx pixels further."""


@dataclass(frozen=True, slots=True)
class DepthStep:
    """One pixel of one surface: how z was found, the test and what the buffers hold after."""

    k: int = column("k")
    surface: str = column("surface", r"\text{surface}", kind="text",
                          aliases=("s", "polygon", "face"),
                          meaning="the surface being scan-converted")
    y: int = column("y", aliases=("scanline", "line"), meaning="the scan line")
    x: int = column("x", aliases=("pixel", "column"), meaning="the pixel's x")
    rule: str = column("rule", r"\text{rule}", kind="text", aliases=("method", "how"),
                       meaning="how z was found: the plane, along the line or down the edge")
    dx: Number | None = column("Δx", r"\Delta x", aliases=("dx", "deltax", "Δx"),
                               meaning="the step in x the rule used")
    z: Number = column("z", aliases=("depth", "z(x,y)", "zxy"),
                       meaning="the surface's depth at the pixel")
    stored: Number | None = column("depth(x, y)", r"\text{depth}(x, y)",
                                   aliases=("depth(x,y)", "buffer", "zbuffer", "stored",
                                            "depthbuffer", "zbuf"),
                                   meaning="the depth buffer at the pixel before the test")
    nearer: str = column("nearer?", r"\text{nearer?}", kind="text",
                         aliases=("nearer", "test", "write", "written", "wins"),
                         meaning="whether z passes the depth test and is written")
    buffer: str = column("refresh(x, y)", r"\text{refresh}(x, y)", kind="text",
                         aliases=("refresh(x,y)", "refresh", "frame", "framebuffer",
                                  "colour", "color", "intensity"),
                         meaning="the refresh (frame) buffer at the pixel after the test")


class Pixel(NamedTuple):
    """Where the scan of one surface is at one row: the pixel and how its z is found.

    ``above`` is the row of the first pixel of the scan line above, which the
    ``down edge`` rule starts from.
    """

    surface: int
    y: int
    x: int
    rule: str
    dx: int | None
    above: int | None


class Before(NamedTuple):
    """What the buffers hold at a row's pixel before it, and the z its rule starts from."""

    stored: Number | None
    refresh: str
    above_z: Number | None


class DepthScan(NamedTuple):
    """The depth buffer's context: the planes, the pixels in drawing order, the buffers
    before each row (filled in as the rows are drawn) and the convention."""

    planes: tuple[Plane, ...]
    pixels: tuple[Pixel, ...]
    before: Sequence[Before]
    conv: Convention


def scan(i: int, poly: Polygon3, box: tuple[int, int, int, int],
         first: int) -> Iterator[Pixel]:
    """Surface i's pixels from the top scan line down, and the rule that finds each z.

    ``first`` is the table row of the surface's first pixel.
    """
    xmin, ymin, xmax, ymax = box
    row = first
    above: tuple[int, int, int] | None = None  # first pixel (x, y, row) of the last line
    flat = projection(poly)
    for y in range(ymax, ymin - 1, -1):
        last: int | None = None
        for x in (x for x in range(xmin, xmax + 1) if covered(flat, x, y)):
            if last is not None:
                dx: int | None = x - last
                rule = ALONG[0] if dx == 1 else ALONG[1]
                start = None
            elif above is not None and above[1] == y + 1:
                dx, rule, start = x - above[0], "down edge", above[2]
            else:
                dx, rule, start = None, "plane", None
            yield Pixel(i, y, x, rule, dx, start)
            if last is None:
                above = (x, y, row)
            last, row = x, row + 1


def depth(plane: Plane, px: Pixel, dx: Number | None, z_prev: Number | None,
          z_above: Number | None) -> Number:
    """z by the pixel's rule: the plane, z − (A/C)·Δx along the line, or down the edge."""
    a, b, c, _ = plane
    if px.rule == "plane":
        return depth_at(plane, px.x, px.y)
    start = z_prev if px.rule in ALONG else z_above
    if start is None or dx is None:
        raise ValueError(f"{px.rule} needs the depth it starts from and Δx")
    if px.rule in ALONG:
        # Along the scan line z falls by A/C per pixel; a gap of Δx pixels by Δx times it.
        return normalize(Fraction(start) - Fraction(a * dx) / c)
    # One line down from the line above's first pixel: z(x + Δx, y − 1).
    return normalize(Fraction(start) + Fraction(b - a * dx) / c)


def zbuffer_step(s: DepthScan, prev: DepthStep | None, k: int, work: Work) -> DepthStep:
    """Row k: the pixel, its z by the rule (from the row before along a scan line), the
    depth test against the buffer, and the refresh buffer after it.

    Examples
    --------
    Pixel (1, 1) is z − A/C = z + 1/2 from (0, 1); from a slip z = 1/2 there it is 1:

    >>> t = zbuffer([((0, 0, 0), (4, 0, 2), (0, 4, 1))])
    >>> t.steps[6].z, zbuffer_step(t.context, t.steps[6], 7, PLAIN).z
    (Fraction(1, 4), Fraction(3, 4))
    >>> from dataclasses import replace
    >>> zbuffer_step(t.context, replace(t.steps[6], z=Fraction(1, 2)), 7, PLAIN).z
    1
    """
    px, before = s.pixels[k], s.before[k]
    name = work("surface", lambda: f"S{px.surface + 1}")
    y = work("y", lambda: px.y)
    x = work("x", lambda: px.x)
    rule = work("rule", lambda: px.rule)
    dx = work("dx", lambda: px.dx)
    z = work("z", lambda: depth(s.planes[px.surface], px, dx,
                                None if prev is None else prev.z, before.above_z))
    stored = work("stored", lambda: before.stored)
    nearer = work("nearer", lambda: "yes" if writes(s.conv, z, stored) else "no")
    buffer = work("buffer", lambda: name if nearer == "yes" else before.refresh)
    return DepthStep(k, name, y, x, rule, dx, z, stored, nearer, buffer)


def draw(s: DepthScan, start: Number | None) -> tuple[DepthScan, tuple[DepthStep, ...]]:
    """Every row in drawing order, each worked by :func:`zbuffer_step` from the buffers the
    rows before it left; the context with those buffers."""
    depths: dict[tuple[int, int], Number | None] = {}
    frame: dict[tuple[int, int], str] = {}
    before: list[Before] = []
    s = s._replace(before=before)  # the step reads each row's entry, appended just before
    rows: list[DepthStep] = []
    for k, px in enumerate(s.pixels):
        where = (px.x, px.y)
        before.append(Before(depths.get(where, start), frame.get(where, "background"),
                             None if px.above is None else rows[px.above].z))
        row = zbuffer_step(s, rows[-1] if rows else None, k, PLAIN)
        if row.nearer == "yes":
            depths[where], frame[where] = row.z, row.surface
        rows.append(row)
    return s._replace(before=tuple(before)), tuple(rows)


def _constants(i: int, poly: Polygon3, plane: Plane) -> list[Constant]:
    a, b, c, _ = plane
    return [*plane_constants([poly], [plane], i),
            Constant(f"ac{i}", f"A{sub(i)}/C{sub(i)}", f"A_{i}/C_{i}", "",
                     normalize(Fraction(a) / Fraction(c)),
                     note="z falls by this per pixel to the right"),
            Constant(f"bc{i}", f"B{sub(i)}/C{sub(i)}", f"B_{i}/C_{i}", "",
                     normalize(Fraction(b) / Fraction(c)),
                     note="z rises by this per scan line down (Δx = 0)")]


Depth0 = Annotated[Number | str | None, DEPTH0,
                   Arg("initial depth-buffer value (default 0 for --nearer larger, 1 for "
                       "smaller; 'empty': any depth wins)")]


@algorithm("visible", "zbuffer", "Depth-buffer (z-buffer) method",
           summary="Depth buffer: each surface's plane, z = (−Ax − By − D)/C at its first "
                   "pixel, z − A/C along a scan line and down the edge, each depth test, and "
                   "the final depth and frame buffers.",
           example="'0,0,2 4,0,2 0,4,2' '1,1,1 4,1,4 1,4,4'",
           examples=("'0,0,0 4,0,2 0,4,1' '1,0,3 4,0,0 4,4,0' '0,2,4 2,2,4 2,4,4' "
                     "--nearer smaller --depth0 10",),
           switches=(NEARER, DEPTH_TIE), step=zbuffer_step, pictures=RASTER | ANIMATED)
def zbuffer(surfaces: Surfaces, *, depth0: Depth0 = None, convention: Convention = HB,
            max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Depth-buffer method for any number of surfaces, drawn in the order given.

    Parameters
    ----------
    surfaces : sequence of polygons of (x, y, z)
        Planar polygons, S1 first.
    depth0 : number, "empty" or None
        Initial depth-buffer value; None takes the textbook's (0 or 1).
    convention : Convention
        Uses ``nearer`` and ``depth_tie``.
    max_steps : int
        Refuse traces longer than this.

    Examples
    --------
    A nearer square S2 over part of S1 wins where they overlap:

    >>> t = zbuffer([((0, 0, 1), (2, 0, 1), (2, 2, 1), (0, 2, 1)),
    ...              ((1, 0, 3), (2, 0, 3), (2, 1, 3), (1, 1, 3))])
    >>> print("\\n".join(" ".join(r) for r in t.result["frame_buffer"]))
    S1 S1 S1
    S1 S2 S2
    S1 S2 S2
    """
    polys, planes = scene(surfaces)
    box = pixel_box([v for s in polys for v in s], MAX_SIDE)
    xmin, ymin, xmax, ymax = box
    check_length(len(polys) * (xmax - xmin + 1) * (ymax - ymin + 1), max_steps)
    start: Number | None = (initial_depth(convention) if depth0 is None else
                            None if isinstance(depth0, str) else depth0)
    pixels: list[Pixel] = []
    notes: list[str] = []
    for i, s in enumerate(polys):
        found = list(scan(i, s, box, len(pixels)))
        if not found:
            notes.append(f"S{i + 1} covers no pixel centre of the grid: nothing to draw.")
        pixels += found
    ctx, steps = draw(DepthScan(tuple(planes), tuple(pixels), (), convention), start)
    return _trace(polys, planes, box, steps, start, notes, ctx)


def _trace(polys: list[Polygon3], planes: list[Plane], box: tuple[int, int, int, int],
           steps: tuple[DepthStep, ...], start: Number | None, notes: list[str],
           ctx: DepthScan) -> Trace:
    xmin, ymin, xmax, ymax = box
    xs, rows = range(xmin, xmax + 1), range(ymax, ymin - 1, -1)
    frame = {(s.x, s.y): s.surface for s in steps if s.nearer == "yes"}
    depths = {(s.x, s.y): s.z for s in steps if s.nearer == "yes"}
    frame_rows = [[frame.get((x, y), "·") for x in xs] for y in rows]
    depth_rows = [[depths.get((x, y), start) for x in xs] for y in rows]
    notes.insert(0, f"Nearer = {ctx.conv[NEARER]} z: a pixel is written when "
                 f"{comparison(ctx.conv)}; the buffer starts at "
                 + ("empty (any depth wins)" if start is None else str(start))
                 + "; '·' is the background.")
    pixels = [(x, y) for y in rows for x in xs if (x, y) in frame]
    n = len(polys)
    return Trace.of(
        f"Depth buffer: {n} surface{'s' if n > 1 else ''} on x {xmin}..{xmax}, "
        f"y {ymin}..{ymax}",
        {"surfaces": tuple(polys), "depth0": "empty" if start is None else start},
        constants=tuple(c for i, (s, p) in enumerate(zip(polys, planes, strict=True), 1)
                        for c in _constants(i, s, p)),
        columns=columns(DepthStep), steps=steps,
        result={"pixels": pixels, "frame_buffer": frame_rows, "depth_buffer": depth_rows,
                "planes": planes, "bounds": box, "shapes": shapes(polys),
                "pixel_steps": pixel_rows(pixels, (((s.x, s.y), s.k) for s in steps
                                                   if s.nearer == "yes"))},
        tables=(grid_table("depth", "Depth buffer after all surfaces (top scan line first)",
                           xs, rows, depth_rows),
                grid_table("frame", "Refresh (frame) buffer after all surfaces", xs, rows,
                           frame_rows, "text")),
        group="surface", notes=tuple(notes), context=ctx)
