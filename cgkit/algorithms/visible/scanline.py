"""Scan-line method for visible surfaces: edge and polygon tables, active edges, flags.

Scan lines are processed from the top down (as the depth buffer's are).  On
each, the *active edge list* holds the edges of every surface that cross it,
sorted by x.  Walking along the line, a surface's *flag* is on from its left
edge to its right edge.  Where one flag is on, that surface is entered with
no depth calculation; where more than one is on, the depth of each is
calculated from its plane coefficients in the *polygon table* and the nearest
is entered for the whole span (Hearn & Baker).

Decisions stated once
    *Viewing* as the depth buffer: the ``nearer`` switch decides which depth
    is nearer (larger z: H&B 2nd ed., the default).  There is no depth
    buffer, so no initial depth.
    *Pixels* are the grid points (x, y) of the projections' bounding box (at
    most :data:`~cgkit.algorithms.visible.scene.MAX_SIDE` a side), so a
    surface covers the same pixels as in the depth buffer (its closed
    projection).  Projections must be convex.
    *Edges, flags and spans*: see :mod:`cgkit.algorithms.visible.edges`; at
    most 26 vertices in all (named A to Z), so at most eight surfaces.
    *Depth calculation* z = (−Ax − By − D)/C for each surface whose flag is
    on, at the span's first pixel; the nearest (equal depths: the surface
    listed first, as in a depth buffer drawing S1 first) fills the span.
    *Coherence between lines*: when a line's active edges are those of the
    line above in the same order, a span bounded by the same edges with the
    same flags takes the surface found there, with no depth calculation
    (H&B's scan lines 2 and 3).  Both shortcuts assume surfaces that do not
    cut through each other; a span where another surface is nearer at an end
    is reported in ``result["crossings"]`` and the notes.

Glossary: S1, S2, … the surfaces; A, B, C, D a plane (the polygon table);
x_l, x_r a surface's intersections with the scan line; first, last a span's
pixels; z1, z2, … the depths of S1, S2, … at the span's first pixel.

Examples
--------
>>> t = scanline([((0, 0, 2), (4, 0, 2), (4, 3, 2), (0, 3, 2)),
...               ((2, 1, 0), (6, 1, 2), (6, 4, 2), (2, 4, 0))])
>>> [(s.y, s.edges, s.flags, s.rule, s.visible) for s in t.steps if s.y == 3]
... # doctest: +NORMALIZE_WHITESPACE
[(3, 'AD – EH', 'S1', 'one flag on', 'S1'),
 (3, 'EH – BC', 'S1, S2', 'depth calculation', 'S1'),
 (3, 'BC – FG', 'S2', 'one flag on', 'S2')]
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

from cgkit.algorithms.visible.conventions import NEARER, nearest
from cgkit.algorithms.visible.edges import (
    DEPTH,
    LETTERS,
    Edge,
    Entry,
    Span,
    edge_table,
    spans,
)
from cgkit.algorithms.visible.scene import (
    MAX_SIDE,
    Surfaces,
    depth_at,
    grid_table,
    pixel_box,
    pixel_rows,
    plane_constants,
    scene,
    shapes,
)
from cgkit.algorithms.visible.slips import SCANLINE
from cgkit.core.conventions import HB, Convention
from cgkit.core.errors import ParamError
from cgkit.core.exact import Number
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, RASTER, algorithm
from cgkit.core.steps import PLAIN, Work
from cgkit.core.trace import DEFAULT_MAX_STEPS, Column, Table, Trace, check_length
from cgkit.maths.space import Plane, Polygon3

MAX_SURFACES = 8
"""Most surfaces: 26 vertex letters hold at most eight triangles."""


def depth_column(i: int) -> Any:
    """The column of the depth of S``i`` at a span's first pixel."""
    return column(f"z(S{i})", f"z(S_{i})", aliases=(f"z{i}", f"zs{i}", f"z(s{i})"),
                  meaning=f"the depth of S{i} at the span's first pixel")


@dataclass(frozen=True, slots=True)
class SpanStep:
    """One span of one scan line: its pixels, the flags on and the surface entered."""

    k: int = column("k")
    y: int = column("y", aliases=("scanline", "line"), meaning="the scan line")
    edges: str = column("between edges", r"\text{between edges}", kind="text",
                        aliases=("edges", "between", "span", "activeedges"),
                        meaning="the active edges bounding the span")
    first: int = column("first x", r"x_{\text{first}}",
                        aliases=("first", "xfirst", "from", "xstart", "start", "xl"),
                        meaning="the span's first pixel")
    last: int = column("last x", r"x_{\text{last}}",
                       aliases=("last", "xlast", "to", "xend", "end", "xr"),
                       meaning="the span's last pixel")
    flags: str = column("flags on", r"\text{flags on}", kind="text",
                        aliases=("flags", "flag", "on", "flagson"),
                        meaning="the surfaces whose flags are on along the span")
    z1: Number | None = depth_column(1)  # noqa: RUF009 - column() made for one surface number
    z2: Number | None = depth_column(2)  # noqa: RUF009
    z3: Number | None = depth_column(3)  # noqa: RUF009
    rule: str = column("rule", r"\text{rule}", kind="text", aliases=("method", "how"),
                       meaning="how the surface is found: one flag, coherence or depths")
    visible: str = column("visible", r"\text{visible}", kind="text",
                          aliases=("surface", "entered", "nearest", "shown"),
                          meaning="the surface entered for the whole span")


class SpanScan(NamedTuple):
    """The scan-line method's context: the planes, every span, the surface coherence keeps
    for each span (filled in as the spans are worked) and the convention."""

    planes: tuple[Plane, ...]
    spans: tuple[Span, ...]
    kept: Sequence[int | None]
    conv: Convention

    @property
    def record(self) -> type[SpanStep]:
        """The step record: three depth columns, or eight for a wider scene."""
        if len(self.planes) <= 3:
            return SpanStep
        # Imported only here: an exam's scene has at most three surfaces, and creating the
        # wider record costs a plain run about as much as the rest of this module.
        from cgkit.algorithms.visible.scanline_wide import WideSpanStep
        return WideSpanStep


def surface_index(name: str) -> int:
    """``S2`` → 1."""
    return int(name.removeprefix("S")) - 1


def _depth(s: SpanScan, span: Span, i: int, x: Number, y: Number) -> Number | None:
    """z of surface i at the span's first pixel, when the span needs a depth calculation."""
    return depth_at(s.planes[i], x, y) if span.rule == DEPTH and i in span.on else None


def _visible(s: SpanScan, span: Span, k: int, depths: Sequence[Number | None]) -> int:
    if len(span.on) == 1:
        return span.on[0]
    kept = s.kept[k]
    if kept is not None:
        return kept
    found = {i: depths[i] for i in span.on}
    if any(z is None for z in found.values()):
        raise ValueError("a depth calculation needs the depth of every surface whose flag is on")
    return nearest(s.conv, list(span.on), found)  # type: ignore[arg-type]


def scanline_step(s: SpanScan, prev: SpanStep | None, k: int, work: Work) -> SpanStep:
    """Row k: the span, the flags on, the depths of a depth calculation at its first pixel
    and the surface they (one flag, or coherence with the line above) make visible.

    Examples
    --------
    >>> t = scanline([((0, 0, 2), (4, 0, 2), (4, 3, 2), (0, 3, 2)),
    ...               ((2, 1, 0), (6, 1, 2), (6, 4, 2), (2, 4, 0))])
    >>> scanline_step(t.context, t.steps[1], 2, PLAIN).visible
    'S1'
    """
    span = s.spans[k]
    y = work("y", lambda: span.y)
    edges = work("edges", lambda: span.edges)
    first = work("first", lambda: span.first)
    last = work("last", lambda: span.last)
    flags = work("flags", lambda: ", ".join(f"S{i + 1}" for i in span.on))
    rule = work("rule", lambda: span.rule)
    depths = [work(f"z{i + 1}", lambda i=i: _depth(s, span, i, first, y))  # type: ignore[misc]
              for i in range(len(s.planes))]
    visible = work("visible", lambda: f"S{_visible(s, span, k, depths) + 1}")
    z = {f"z{i}": depths[i - 1] if i <= len(depths) else None
         for i in range(1, 4 if s.record is SpanStep else MAX_SURFACES + 1)}
    return s.record(k=k, y=y, edges=edges, first=first, last=last, flags=flags, rule=rule,
                    visible=visible, **z)


def _draw(s: SpanScan) -> tuple[SpanScan, tuple[SpanStep, ...]]:
    """Every span worked by :func:`scanline_step`, coherence keeping the surface the span
    of the line above was given."""
    kept: list[int | None] = []
    s = s._replace(kept=kept)  # the step reads each span's entry, appended just before
    rows: list[SpanStep] = []
    for k, span in enumerate(s.spans):
        kept.append(None if span.same_as is None else surface_index(rows[span.same_as].visible))
        rows.append(scanline_step(s, rows[-1] if rows else None, k, PLAIN))
    return s._replace(kept=tuple(kept)), tuple(rows)


def crossings(s: SpanScan, rows: Sequence[SpanStep]) -> list[tuple[int, int, int]]:
    """Spans where another surface is nearer at one end: the surfaces cut each other."""
    out = []
    for span, row in zip(s.spans, rows, strict=True):
        if len(span.on) < 2:
            continue
        shown = surface_index(row.visible)
        for x in (span.first, span.last):
            d = {i: depth_at(s.planes[i], x, span.y) for i in span.on}
            best = nearest(s.conv, list(span.on), d)
            if best != shown and d[best] != d[shown]:
                out.append((span.y, span.first, span.last))
                break
    return out


@algorithm("visible", "scanline", "Scan-line method",
           summary="Scan-line method: polygon and edge tables, the active edges of each scan "
                   "line sorted by x, each span's flags, a depth calculation only where more "
                   "than one flag is on, and the frame buffer.",
           example="'0,0,2 4,0,2 4,3,2 0,3,2' '2,1,0 6,1,2 6,4,2 2,4,0'",
           examples=("'0,0,1 6,0,1 6,4,1 0,4,1' '1,1,3 4,1,3 1,3,3' '3,1,0 5,1,4 5,3,4 3,3,0'",),
           switches=(NEARER,), step=scanline_step, pictures=RASTER | ANIMATED,
           slips=SCANLINE)
def scanline(surfaces: Surfaces, *, convention: Convention = HB,
             max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """The scan-line method for one to eight surfaces.

    Parameters
    ----------
    surfaces : sequence of polygons of (x, y, z)
        Planar surfaces with convex projections, not edge-on, S1 first.
    convention : Convention
        Uses ``nearer``.
    max_steps : int
        Refuse traces longer than this.

    Examples
    --------
    A near triangle S2 in front of S1: a depth calculation where both flags are on.

    >>> t = scanline([((0, 0, 1), (4, 0, 1), (0, 4, 1)), ((1, 1, 3), (3, 1, 3), (1, 3, 3))])
    >>> print("\\n".join(" ".join(r) for r in t.result["frame_buffer"]))
    S1 · · · ·
    S1 S2 · · ·
    S1 S2 S2 · ·
    S1 S2 S2 S2 ·
    S1 S1 S1 S1 S1
    """
    vertices = sum(len(s) for s in surfaces)
    if vertices > len(LETTERS):
        raise ParamError("SURFACES", f"at most {len(LETTERS)} vertices in all (named A to Z)",
                         vertices)
    polys, planes = scene(surfaces, convex=True)
    box = pixel_box([v for s in polys for v in s], MAX_SIDE)
    check_length((box[3] - box[1] + 1) * (2 * len(polys) + 1), max_steps)
    edges = edge_table(polys)
    found, lines = spans(edges, box)
    ctx, steps = _draw(SpanScan(tuple(planes), tuple(found), (), convention))
    return _trace(polys, box, edges, lines, steps, ctx)


_ET_COLUMNS = (
    Column("edge", "edge", r"\text{edge}", "text"),
    Column("surface", "surface", r"\text{surface}", "text"),
    Column("upper", "upper end", r"\text{upper}", "point"),
    Column("lower", "lower end", r"\text{lower}", "point"),
    Column("ymax", "y_max", r"y_{\max}"),
    Column("x", "x at y_max", r"x(y_{\max})"),
    Column("inv_m", "1/m", "1/m"),
    Column("ymin", "y_min", r"y_{\min}"),
)
_AEL_COLUMNS = (
    Column("y", "y", "y"),
    Column("edge", "edge", r"\text{edge}", "text"),
    Column("surface", "surface", r"\text{surface}", "text"),
    Column("x", "x", "x"),
    Column("flag", "flag", r"\text{flag}", "text"),
)
_PT_COLUMNS = (
    Column("surface", "surface", r"\text{surface}", "text"),
    Column("vertices", "vertices", r"\text{vertices}", "text"),
    *(Column(n, n, n) for n in "ABCD"),
)


def _tables(polys: list[Polygon3], planes: Sequence[Plane], edges: list[Edge],
            lines: list[tuple[int, list[Entry]]], frame: Table) -> tuple[Table, ...]:
    letters = iter(LETTERS)
    pt_rows = tuple({"surface": f"S{i}", "vertices": " ".join(next(letters) for _ in s),
                     **dict(zip("ABCD", p, strict=True))}
                    for i, (s, p) in enumerate(zip(polys, planes, strict=True), 1))
    et_rows = tuple({"edge": e.name, "surface": f"S{e.surface + 1}", "upper": e.upper,
                     "lower": e.lower, "ymax": e.upper[1], "x": e.upper[0], "inv_m": e.inv_m,
                     "ymin": e.lower[1]}
                    for e in sorted(edges, key=lambda e: (-e.upper[1], e.upper[0])))
    ael_rows = tuple({"y": y, "edge": e.edge.name, "surface": f"S{e.edge.surface + 1}",
                      "x": e.x, "flag": e.flag} for y, entries in lines for e in entries)
    return (Table("polygon_table", "Polygon table (plane coefficients)", _PT_COLUMNS, pt_rows),
            Table("edge_table", "Edge table (horizontal edges left out)", _ET_COLUMNS, et_rows),
            Table("active_edges", "Active edge list per scan line, sorted by x", _AEL_COLUMNS,
                  ael_rows),
            frame)


def _trace(polys: list[Polygon3], box: tuple[int, int, int, int], edges: list[Edge],
           lines: list[tuple[int, list[Entry]]], steps: tuple[SpanStep, ...],
           ctx: SpanScan) -> Trace:
    xmin, ymin, xmax, ymax = box
    xs, rows = range(xmin, xmax + 1), range(ymax, ymin - 1, -1)
    frame = {(x, s.y): s.visible for s in steps for x in range(s.first, s.last + 1)}
    frame_rows = [[frame.get((x, y), "·") for x in xs] for y in rows]
    n = len(polys)
    shown = {c.key: c for c in columns(ctx.record)}
    cols = tuple(shown[key] for key in ("k", "y", "edges", "first", "last", "flags",
                                        *(f"z{i}" for i in range(1, n + 1)), "rule", "visible"))
    cut = crossings(ctx, steps)
    notes = [f"Nearer = {ctx.conv[NEARER]} z; equal depths go to the surface listed first; "
             "'·' is the background.",
             "Horizontal edges are not in the edge table; a span's depths are at its first "
             "pixel."]
    if cut:
        notes.append("Surfaces cut through each other (another surface is nearer at an end "
                     "of the span) on " + ", ".join(f"y = {y}, x {a}..{b}" for y, a, b in cut)
                     + ": the scan-line method assumes they do not; split the surfaces.")
    pixels = [(x, y) for y in rows for x in xs if (x, y) in frame]
    return Trace.of(
        f"Scan-line method: {n} surface{'s' if n > 1 else ''} on x {xmin}..{xmax}, "
        f"y {ymin}..{ymax}",
        {"surfaces": tuple(polys)}, constants=tuple(plane_constants(polys, ctx.planes)),
        columns=cols, steps=steps,
        result={"pixels": pixels, "frame_buffer": frame_rows, "planes": list(ctx.planes),
                "bounds": box, "crossings": cut, "shapes": shapes(polys),
                "pixel_steps": pixel_rows(pixels, (((x, s.y), s.k) for s in steps
                                                   for x in range(s.first, s.last + 1)))},
        tables=_tables(polys, ctx.planes, edges, lines,
                       grid_table("frame", "Frame buffer (top scan line first)", xs, rows,
                                  frame_rows, "text")),
        notes=tuple(notes), context=ctx)

