"""Sutherland–Hodgman polygon clipping against a rectangular window, step by step.

The polygon's vertex list is passed through one clipper per window boundary;
each clipper looks at every pair of adjacent vertices (V₁, V₂) and, by where
they lie, adds points to its output list (Hearn & Baker's four cases):

=========  ==============================
in → in    output V₂
in → out   output the intersection I
out → out  output nothing
out → in   output I, then V₂
=========  ==============================

Decisions stated once
    *Pairs.*  Each boundary starts with the pair (vₙ, v₁), then (v₁, v₂), …,
    (vₙ₋₁, vₙ), so the output list begins where the input list does
    (starting with (v₁, v₂) rotates the list: typical mistake 9).
    *Edge order* is the ``sh_edges`` convention: left, right, bottom, top
    (Hearn & Baker) or left, bottom, right, top (Rosetta Code).
    *On the boundary.*  ``sh_inside``: a vertex on the boundary line is
    inside (inclusive, Hearn & Baker) or outside (strict).
    *Repeated points.*  When a vertex lies on the boundary, the intersection
    the case rule asks for *is* that vertex; a point equal to the last one in
    the output list (or, at the last pair, to the first) is written once.
    The trace's notes name every such row.
    *Result.*  The final list is the clipped polygon (``result["polygons"]``
    holds it, or nothing), ``result["area"]`` its exact shoelace area and
    ``result["shapes"]`` the window, original and result for pictures
    (``result["pixels"]`` is empty: nothing is rasterised).  Fewer than three
    points or zero area (the polygon only touches the window) gives no polygon.  A
    concave polygon whose clipped parts are separate comes out as *one*
    list joined along the window boundary (edges of zero width) -- that is
    Sutherland–Hodgman's known limitation; Weiler–Atherton separates them.

Glossary: k row index (all boundaries, from 0); V₁, V₂ the pair of adjacent
input vertices; I the intersection of V₁V₂ with the boundary line; output
1, 2 the points the case adds, in order.

Examples
--------
The exam example: the top vertex and the right vertex are cut off.

>>> t = sutherland_hodgman(((1, 1), (12, 3), (5, 14)), window=(0, 0, 10, 10))
>>> [text(p) for p in t.result["polygons"][0]]
['(49/13, 10)', '(1, 1)', '(10, 29/11)', '(10, 43/7)', '(83/11, 10)']
>>> [(s.edge, s.case) for s in t.steps if s.edge == "right"]
[('right', 'in → in'), ('right', 'in → out'), ('right', 'out → in')]
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated

from cgkit.algorithms.clip.clipmarks import (
    Pass,
    SubjectPolygon,
    Window,
    named_shapes,
    sh_marks,
    window_text,
)
from cgkit.algorithms.clip.conventions import SH_EDGES, SH_INSIDE
from cgkit.core.conventions import HB, Convention
from cgkit.core.exact import Number
from cgkit.core.kinds import Window as WindowKind
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, FIGURE, algorithm
from cgkit.core.steps import PLAIN, Work
from cgkit.core.trace import DEFAULT_MAX_STEPS, Expr, Table, Trace, check_length, step_fields
from cgkit.maths.polygons import Point, area, number_text, point, signed_area, text

CASES = {(True, True): "in → in", (True, False): "in → out",
         (False, False): "out → out", (False, True): "out → in"}
"""The four cases, by (V₁ inside, V₂ inside)."""

SIDES = {case: sides for sides, case in CASES.items()}
"""Where V₁ and V₂ lie, by the case as written."""


@dataclass(frozen=True, slots=True)
class Boundary:
    """One window boundary: the line ``axis = value`` and which side is inside.

    ``low`` boundaries (left, bottom) keep coordinates >= value, the others <= value.
    """

    name: str
    axis: int
    value: Number
    low: bool

    @property
    def inequality(self) -> str:
        """The inside half-plane as exams write it: ``x ≥ 0``."""
        return f"{'xy'[self.axis]} {'≥' if self.low else '≤'} {number_text(self.value)}"

    def inside(self, p: Point, conv: Convention) -> bool:
        """Is ``p`` on the inside of this boundary (the ``sh_inside`` convention decides ties)?"""
        d = p[self.axis] - self.value if self.low else self.value - p[self.axis]
        return d >= 0 if conv[SH_INSIDE] == "inclusive" else d > 0

    def intersection(self, a: Point, b: Point) -> tuple[Point, Expr]:
        """Where ab meets the boundary line, with the formula as substituted by hand.

        For x = c: y = y₁ + (c − x₁)·(y₂ − y₁)/(x₂ − x₁); for y = c the roles swap.
        """
        u, v = self.axis, 1 - self.axis  # u is fixed at the boundary, v is computed
        t = Fraction(self.value - a[u]) / (b[u] - a[u])
        w = a[v] + t * (b[v] - a[v])
        name = "xy"[v]
        formula = Expr(f"{name} = {{a}} + ({{c}} − {{au}})·({{bv}} − {{a}}) / ({{bu}} − {{au}})",
                       (("a", a[v]), ("c", self.value), ("au", a[u]), ("bv", b[v]),
                        ("bu", b[u])))
        return (point(self.value, w) if u == 0 else point(w, self.value)), formula


def boundaries(window: Window, conv: Convention) -> list[Boundary]:
    """The four boundaries in the ``sh_edges`` order.

    Examples
    --------
    >>> [b.inequality for b in boundaries((0, 0, 10, 10), HB)]
    ['x ≥ 0', 'x ≤ 10', 'y ≥ 0', 'y ≤ 10']
    """
    xmin, ymin, xmax, ymax = window
    by_name = {"left": Boundary("left", 0, xmin, True), "right": Boundary("right", 0, xmax, False),
               "bottom": Boundary("bottom", 1, ymin, True), "top": Boundary("top", 1, ymax, False)}
    order = {"lrbt": ("left", "right", "bottom", "top"),
             "lbrt": ("left", "bottom", "right", "top")}[conv[SH_EDGES]]
    return [by_name[n] for n in order]


def window_corners(window: Window) -> list[Point]:
    """The window as a polygon, counter-clockwise from (xmin, ymin)."""
    xmin, ymin, xmax, ymax = window
    return [(xmin, ymin), (xmax, ymin), (xmax, ymax), (xmin, ymax)]


@dataclass(frozen=True, slots=True)
class ClipStep:
    """One row: the pair (V₁, V₂) at a boundary, its case and the points it outputs."""

    k: int = column("k")
    edge: str = column("edge", r"\text{edge}", kind="text",
                       aliases=("boundary", "clipedge", "windowedge"),
                       meaning="the window boundary this pass clips against")
    v1: Point = column("V₁", "V_1", kind="point", aliases=("v1", "from", "s", "start"),
                       meaning="the first vertex of the pair (the second of the row before)")
    v2: Point = column("V₂", "V_2", kind="point", aliases=("v2", "to", "p", "end"),
                       meaning="the second vertex of the pair")
    case: str = column("case", r"\text{case}", kind="text",
                       aliases=("inout", "in/out", "position"),
                       meaning="where V₁ and V₂ lie: in → in, in → out, out → out, out → in")
    out1: Point | None = column("output 1", r"\text{output}_1", kind="point",
                                aliases=("output1", "out1", "output"),
                                meaning="the first point the case outputs (I or V₂)")
    out2: Point | None = column("output 2", r"\text{output}_2", kind="point",
                                aliases=("output2", "out2"),
                                meaning="the second point (V₂ after I, for out → in)")


@dataclass(frozen=True, slots=True)
class ListEntry:
    """A row of an output list: the vertex's place and the vertex."""

    i: int = column("i", aliases=("#", "n", "index"))
    vertex: Point = column("vertex", r"\text{vertex}", kind="point", aliases=("point", "v"))


@dataclass(frozen=True, slots=True)
class Crossing:
    """A row of the intersection table: where an edge V₁V₂ crosses a boundary line."""

    k: int = column("k")
    edge: str = column("edge", r"\text{edge}", kind="text")
    formula: Expr = column("formula", r"\text{formula}", kind="expr")
    point: Point = column("I", kind="point", aliases=("i", "intersection", "point"))


@dataclass(frozen=True, slots=True)
class Pair:
    """What a row starts from: the boundary, the pair's place in the list entering the pass,
    the pair, and the pass's output list so far (its first and last point)."""

    boundary: Boundary
    index: int
    v1: Point
    v2: Point
    first: Point | None
    last: Point | None
    final: bool


@dataclass(frozen=True, slots=True)
class Pairs:
    """Sutherland–Hodgman's context: the convention and every row's pair."""

    conv: Convention
    pairs: tuple[Pair, ...]


def _written(pair: Pair, wanted: Sequence[tuple[str, Point]]
             ) -> list[tuple[str, Point, str | None]]:
    """Each point the case asks for, and why it is not written again (``last``/``first``:
    it already is that point of the output list), else None."""
    first, last = pair.first, pair.last
    out: list[tuple[str, Point, str | None]] = []
    for label, p in wanted:
        if last is not None and (last == p or (pair.final and first == p)):
            out.append((label, p, "last" if last == p else "first"))
            continue
        out.append((label, p, None))
        first, last = first or p, p
    return out


def _wanted(b: Boundary, v1: Point, v2: Point, case: str) -> list[tuple[str, Point]]:
    """What the case outputs: I when the pair crosses the boundary, then V₂ if it is inside."""
    in1, in2 = SIDES[case]
    return ([("I", b.intersection(v1, v2)[0])] if in1 != in2 else []) + (
        [("V₂", v2)] if in2 else [])


def sutherland_hodgman_step(ctx: Pairs, prev: ClipStep | None, k: int, work: Work) -> ClipStep:
    """Row k: the pair (V₁ = the previous row's V₂ within a pass), its case, and the points
    the case outputs (a point already last in the output list is written once).

    Examples
    --------
    >>> b = boundaries((0, 0, 10, 10), HB)[1]  # right: x ≤ 10
    >>> ctx = Pairs(HB, (Pair(b, 1, (1, 1), (12, 3), (1, 1), (1, 1), False),))
    >>> sutherland_hodgman_step(ctx, ClipStep(3, "right", (5, 14), (1, 1), "in → in", (1, 1),
    ...                                       None), 0, PLAIN).out1
    (10, Fraction(29, 11))
    """
    pair = ctx.pairs[k]
    b = pair.boundary
    edge = work("edge", lambda: b.name)
    v1 = work("v1", lambda: prev.v2 if prev is not None and pair.index else pair.v1)
    v2 = work("v2", lambda: pair.v2)
    case = work("case", lambda: CASES[b.inside(v1, ctx.conv), b.inside(v2, ctx.conv)])

    def output(i: int) -> Point | None:
        kept = [p for _, p, skipped in _written(pair, _wanted(b, v1, v2, case)) if not skipped]
        return kept[i] if i < len(kept) else None

    return ClipStep(k, edge, v1, v2, case, work("out1", lambda: output(0)),
                    work("out2", lambda: output(1)))


def _pass(vertices: Sequence[Point], b: Boundary, ctx: Pairs, steps: list[ClipStep],
          notes: list[str]) -> tuple[Pairs, list[Point]]:
    """One boundary clipper: the pairs (vₙ, v₁), (v₁, v₂), … and the output list."""
    out: list[Point] = []
    for i in range(len(vertices)):
        pair = Pair(b, i, vertices[i - 1], vertices[i], out[0] if out else None,
                    out[-1] if out else None, i == len(vertices) - 1)
        ctx = Pairs(ctx.conv, (*ctx.pairs, pair))
        row = sutherland_hodgman_step(ctx, steps[-1] if steps else None, len(steps), PLAIN)
        for label, p, skipped in _written(pair, _wanted(b, row.v1, row.v2, row.case)):
            if skipped:
                notes.append(f"k = {row.k}: {label} = {text(p)} is already the {skipped} "
                             f"point of the {b.name} list (a point on the boundary); "
                             "written once.")
        steps.append(row)
        out += [p for p in (row.out1, row.out2) if p is not None]
    return ctx, out


def _crossings(steps: Sequence[ClipStep], ctx: Pairs) -> Table | None:
    """The intersection table: every pair that crosses its boundary line."""
    rows = []
    for s, pair in zip(steps, ctx.pairs, strict=True):
        in1, in2 = SIDES[s.case]
        if in1 != in2:
            cut, formula = pair.boundary.intersection(s.v1, s.v2)
            rows.append(step_fields(Crossing(s.k, s.edge, formula, cut)))
    return Table("intersections", "Intersections with the boundary lines",
                 columns(Crossing), tuple(rows)) if rows else None


def _result(vertices: list[Point], notes: list[str]) -> list[list[Point]]:
    """The output polygon, if the final list has an area; else a note says why not."""
    if len(vertices) >= 3 and signed_area(vertices) != 0:
        return [vertices]
    notes.append("The polygon lies outside the window: no output polygon." if not vertices
                 else f"The final list {' '.join(text(v) for v in vertices)} has no area "
                 "(the polygon only touches the window): no output polygon.")
    return []


ClipWindow = Annotated[WindowKind, Arg("the clip window XMIN,YMIN,XMAX,YMAX")]


@algorithm("clip", "sutherland-hodgman", "Sutherland–Hodgman polygon clipping",
           summary="Sutherland–Hodgman: per window boundary, each vertex pair's in/out case, the "
                   "points output and the vertex list after the boundary.",
           example="'1,1 12,3 5,14' --window 0,0,10,10", switches=(SH_EDGES, SH_INSIDE),
           step=sutherland_hodgman_step, pictures=FIGURE | ANIMATED)
def sutherland_hodgman(polygon: SubjectPolygon, *, window: ClipWindow,
                       convention: Convention = HB,
                       max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Sutherland–Hodgman: the polygon clipped by each window boundary in turn.

    Parameters
    ----------
    polygon : sequence of (x, y)
        The vertices in order (either orientation; exact coordinates).
    window : (xmin, ymin, xmax, ymax)
        The clip rectangle.
    convention : Convention
        Uses ``sh_edges`` and ``sh_inside``.
    max_steps : int
        Refuse traces longer than this.

    Examples
    --------
    A polygon inside the window passes every boundary unchanged (all ``in → in``):

    >>> t = sutherland_hodgman(((2, 2), (8, 3), (5, 7)), window=(0, 0, 10, 10))
    >>> {s.case for s in t.steps}, t.result["polygons"]
    ({'in → in'}, [[(2, 2), (8, 3), (5, 7)]])

    With the strict rule a vertex on the left edge is outside, and comes back as
    the intersection:

    >>> strict = HB.with_choices(sh_inside="strict")
    >>> t = sutherland_hodgman(((0, 5), (5, 1), (9, 5)), window=(0, 0, 10, 10),
    ...                        convention=strict)
    >>> [s.case for s in t.steps[:3]]
    ['in → out', 'out → in', 'in → in']
    """
    vertices = [point(*v) for v in polygon]
    steps: list[ClipStep] = []
    notes: list[str] = []
    tables: list[Table] = []
    passes: list[Pass] = []
    ctx = Pairs(convention, ())
    for b in boundaries(window, convention):
        first, entering = len(steps), vertices
        ctx, vertices = _pass(vertices, b, ctx, steps, notes)
        passes.append((b, entering, first, len(steps) - 1))
        check_length(len(steps), max_steps)
        tables.append(Table(
            f"after_{b.name}", f"Output list after the {b.name} boundary ({b.inequality})",
            columns(ListEntry), tuple(step_fields(ListEntry(i, v))
                                      for i, v in enumerate(vertices, 1))))
    crossings = _crossings(steps, ctx)
    polygons = _result(vertices, notes)
    return Trace.of(
        f"Sutherland–Hodgman clip of a {len(polygon)}-gon to {window_text(window)}",
        {"window": tuple(window), "polygon": tuple(tuple(v) for v in polygon)},
        columns=columns(ClipStep), steps=tuple(steps),
        result={"polygons": polygons, "area": area(polygons), "pixels": [],
                "shapes": named_shapes(window_corners(window), polygon, polygons, len(steps)),
                "marks": sh_marks(window, passes, steps)},
        tables=(*tables, *([crossings] if crossings else [])), group="edge",
        notes=tuple(notes), context=ctx)
