"""Weiler–Atherton polygon clipping: intersections, the walk, separate output polygons.

Both boundaries are listed clockwise with the intersection points inserted
(Hearn & Baker process vertices clockwise).  The walk starts at an
*entering* intersection and follows the polygon; at a *leaving* one it
turns onto the window and follows it clockwise to the next intersection,
where it turns back onto the polygon; it closes on reaching its start.
Unvisited entering intersections start further polygons, so a concave
polygon can give several.

Decisions stated once
    *Orientation.*  A polygon (or clip polygon) given counter-clockwise is
    traversed in reverse; vertices keep their given names P1 … Pn (C1 … Cm
    for the clip polygon; a window's corners are C1 = (xmin, ymin), C2 =
    (xmin, ymax), C3 = (xmax, ymax), C4 = (xmax, ymin), clockwise).
    *Input.*  Both polygons must be simple (no edge crosses or touches a
    non-adjacent one, no repeated vertex, positive area); otherwise the
    command refuses with one line naming the edges.
    *Degenerate cases are handled, not refused.*  Every point where the two
    boundaries meet is a *node*: proper crossings (named I1, I2, … along
    the polygon), polygon vertices on the window boundary and window
    corners on the polygon boundary (they keep their names).  Between nodes
    a piece of boundary is wholly inside, outside or along the other
    boundary; it belongs to the result if it is a polygon piece inside the
    window, a polygon piece running along a window edge in the same
    (clockwise) direction, or a window piece inside the polygon.  A node is
    *entering* when the polygon piece after it belongs to the result and
    the one before does not, *leaving* for the reverse, *touching* when
    both or neither do (a vertex resting on the boundary).  At a node where
    both boundaries continue in the result (the result pinches to a point)
    the walk changes boundary, so the two parts become separate polygons.
    A polygon that only touches the window gives no output polygon.
    *No intersections.*  A polygon inside the window is its own result; a
    window inside the polygon is the result; otherwise nothing.
    *Result.*  ``result["polygons"]`` lists the output polygons (clockwise,
    in walk order), ``result["area"]`` their exact total area,
    ``result["shapes"]`` the window (or clip polygon), original and results
    for pictures; ``result["pixels"]`` is empty.
    *Rows.*  The walk is worked out once; each row's cells follow from its
    name as by hand (:func:`weiler_atherton_step`): the point the name
    stands for, that point's kind, and the output polygon counted on from
    the row before (a new one after each ``close``).

Glossary: k walk row (from 0, over all output polygons); polygon the output
polygon the row belongs to (the table's sections); at the node or
vertex reached; kind its role (entering, leaving, touching, vertex, corner);
follow the boundary walked next (polygon, window, or close at the start).

Examples
--------
A concave polygon whose two legs leave through the top edge: two polygons.

>>> from cgkit.maths.polygons import text
>>> t = weiler_atherton(((1, 2), (5, 14), (9, 2), (7, 2), (5, 11), (3, 2)),
...                     window=(0, 0, 10, 10))
>>> for poly in t.result["polygons"]:
...     print(" ".join(text(p) for p in poly))
(19/3, 10) (9, 2) (7, 2) (47/9, 10)
(43/9, 10) (3, 2) (1, 2) (11/3, 10)
>>> [(r["name"], r["type"]) for r in t.tables[0].rows]
[('I1', 'leaving'), ('I2', 'entering'), ('I3', 'leaving'), ('I4', 'entering')]
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Annotated, NamedTuple

from cgkit.algorithms.clip import rings
from cgkit.algorithms.clip.clipmarks import (
    SubjectPolygon,
    Window,
    named_shapes,
    wa_marks,
    window_text,
)
from cgkit.algorithms.clip.rings import Ring
from cgkit.core.errors import ParamError
from cgkit.core.kinds import POLYGON, WINDOW
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Column, Table, Trace, check_length
from cgkit.maths.polygons import Point, area, point, signed_area


@dataclass(frozen=True, slots=True)
class WalkStep:
    """One row of the walk: the point reached and the boundary followed from it."""

    k: int = column("k")
    polygon: int = column("polygon", r"\text{polygon}", aliases=("output", "outputpolygon"),
                          meaning="the output polygon this row belongs to")
    at: str = column("at", r"\text{at}", kind="text", aliases=("name", "vertex", "node"),
                     meaning="the vertex or intersection reached, by name")
    point: Point = column("point", r"\text{point}", kind="point", aliases=("(x,y)", "xy"),
                          meaning="the point that name stands for")
    kind: str = column("kind", r"\text{kind}", kind="text", aliases=("type", "role"),
                       meaning="entering, leaving, touching, vertex or corner")
    follow: str = column("follow", r"\text{follow}", kind="text",
                         aliases=("next", "walk", "then"),
                         meaning="the boundary walked next (or close at the start)")


class Walk(NamedTuple):  # not a dataclass: cheaper to create at import (cold start)
    """Weiler–Atherton's context: the walk worked out (each row's name and the boundary
    followed from it), every name's point and every point's kind."""

    rows: tuple[tuple[str, str], ...]
    points: Mapping[str, Point]
    kinds: Mapping[Point, str]


def weiler_atherton_step(ctx: Walk, prev: WalkStep | None, k: int, work: Work) -> WalkStep:
    """Row k of the walk: its name, the point the name stands for and that point's kind;
    the output polygon counts on from the row before.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> walk = Walk((("I1", "polygon"),), {"I1": (0, 5)}, {(0, 5): "entering"})
    >>> weiler_atherton_step(walk, None, 0, PLAIN)
    WalkStep(k=0, polygon=1, at='I1', point=(0, 5), kind='entering', follow='polygon')
    """
    polygon = work("polygon", lambda: 1 if prev is None
                   else prev.polygon + (1 if prev.follow == "close" else 0))
    at = work("at", lambda: ctx.rows[k][0])
    where = work("point", lambda: ctx.points[at])
    kind = work("kind", lambda: ctx.kinds[point(*where)])
    follow = work("follow", lambda: ctx.rows[k][1])
    return WalkStep(k, polygon, at, where, kind, follow)


# The intersection table's and the lists' columns, written out: records with column(...)
# fields would be dataclasses, each about 4 M instructions to create at import (the cold
# start pays for them), for tables that are built once, from dicts.
LISTED = (Column("name", "name", r"\text{name}", "text", aliases=("vertex", "at", "#")),
          Column("point", "point", r"\text{point}", "point", aliases=("(x,y)", "xy")))
"""The columns of a boundary list or an output polygon: a name and its point."""

NODES = (Column("name", "name", r"\text{name}", "text"),
         Column("point", "point", r"\text{point}", "point"),
         Column("type", "entering/leaving", r"\text{type}", "text", aliases=("type", "kind")),
         Column("polygon_edge", "polygon edge", r"\text{polygon edge}", "text"))
"""The intersection table's columns but the last (the clip edge, named for the clip
boundary): a node, its role and the polygon edge it lies on."""


def _node_table(subject: Ring, clip: Ring, edge_of: dict[Point, tuple[str, str]]) -> Table:
    rows = []
    for i, e in enumerate(subject.entries):
        if e.node:
            on_p, on_c = edge_of[e.point]
            rows.append({"name": e.name, "point": e.point, "type": rings.kind_of(subject, i),
                         "polygon_edge": on_p, "clip_edge": on_c})
    title = f"Intersections (along the polygon from {subject.entries[0].name})"
    edge = Column("clip_edge", f"{clip.title} edge", rf"\text{{{clip.title} edge}}", "text")
    return Table("intersections", title, (*NODES, edge), tuple(rows))


def _listed(key: str, title: str, entries: Sequence[tuple[str, Point]]) -> Table:
    return Table(key, title, LISTED, tuple({"name": name, "point": p} for name, p in entries))


def _clip_boundary(window: Window | None, clip_polygon: Sequence[Point] | None
                   ) -> tuple[list[tuple[str, Point]], str, str]:
    """The clip boundary named clockwise (C1, C2, …), its title, and how the title says it."""
    if (window is None) == (clip_polygon is None):
        raise ParamError("--window", "a window or --clip-polygon (exactly one)",
                         "both" if window is not None else "neither")
    if window is not None:
        xmin, ymin, xmax, ymax = window
        named = [("C1", point(xmin, ymin)), ("C2", point(xmin, ymax)),
                 ("C3", point(xmax, ymax)), ("C4", point(xmax, ymin))]
        return named, "window", f"window {window_text(window)}"
    assert clip_polygon is not None
    named = rings.clockwise(rings.checked(clip_polygon, "--clip-polygon"), "C")
    return named, "clip polygon", f"a {len(clip_polygon)}-gon"


OptionalWindow = Annotated[Window | None, WINDOW,
                           Arg("the clip window XMIN,YMIN,XMAX,YMAX")]
ClipPolygon = Annotated[tuple[Point, ...] | None, POLYGON,
                        Arg("a simple clip polygon instead of the window")]


@algorithm("clip", "weiler-atherton", "Weiler–Atherton polygon clipping",
           summary="Weiler–Atherton: intersections labelled entering/leaving, the walk along "
                   "polygon and window, and every output polygon (concave polygons may give "
                   "several).",
           example="'1,2 5,14 9,2 7,2 5,11 3,2' --window 0,0,10,10",
           step=weiler_atherton_step, pictures=FIGURE | ANIMATED)
def weiler_atherton(polygon: SubjectPolygon, *, window: OptionalWindow = None,
                    clip_polygon: ClipPolygon = None,
                    max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Weiler–Atherton clipping of a (possibly concave) polygon.

    Parameters
    ----------
    polygon : sequence of (x, y)
        The simple polygon to clip, either orientation.
    window : (xmin, ymin, xmax, ymax), optional
        A rectangular window ...
    clip_polygon : sequence of (x, y), optional
        ... or any simple clip polygon (exactly one of the two).
    max_steps : int
        Refuse traces longer than this.

    Examples
    --------
    A polygon around the window gives the window:

    >>> t = weiler_atherton(((-2, -2), (12, -2), (12, 12), (-2, 12)), window=(0, 0, 10, 10))
    >>> t.result["polygons"]
    [[(0, 0), (0, 10), (10, 10), (10, 0)]]
    """
    clip_named, clip_title, clip_given = _clip_boundary(window, clip_polygon)
    subject_pts = rings.checked(polygon, "POLYGON")
    subject_named = rings.clockwise(subject_pts, "P")
    meets = rings.nodes([p for _, p in subject_named], [p for _, p in clip_named])
    # A window corner that is also a polygon vertex keeps the polygon's name.
    names = {p: n for n, p in clip_named} | {p: n for n, p in subject_named}
    counter = [0]
    subject = rings.ring("polygon", subject_named, meets, names, counter)
    clip = rings.ring(clip_title, clip_named, meets, names, counter)
    rings.classify(subject, clip)
    stops, polygons = rings.walk(subject, clip, clip_title)
    check_length(len(stops), max_steps)
    ctx = Walk(tuple((name, follow) for name, _, follow in stops),
               {name: p for p, name in names.items()}, rings.kinds(subject, clip))
    steps = unfold(weiler_atherton_step, ctx, len(stops))
    edge_of = {p: (subject.edges.get(p, ""), clip.edges.get(p, "")) for p in meets}
    tables = _tables(subject, clip, edge_of, polygons)
    notes = []
    if signed_area(subject_pts) > 0:
        notes.append("The polygon is given counter-clockwise; it is walked clockwise "
                     "(P1, Pn, …, P2), as Hearn & Baker do.")
    if not polygons:
        notes.append("No part of the polygon with positive area is inside: no output polygon.")
    given = {"window": tuple(window)} if window is not None else {
        "clip_polygon": tuple(tuple(v) for v in clip_polygon or ())}
    return Trace.of(
        f"Weiler–Atherton clip of a {len(polygon)}-gon to {clip_given}",
        {"polygon": tuple(tuple(v) for v in polygon), **given},
        columns=columns(WalkStep), steps=steps,
        result={"polygons": polygons, "area": area(polygons), "pixels": [],
                "shapes": named_shapes([p for _, p in clip_named], polygon, polygons,
                                       len(steps), names),
                "marks": wa_marks(steps, tables[0].rows)},
        tables=tables, group="polygon", notes=tuple(notes), context=ctx)


def _tables(subject: Ring, clip: Ring, edge_of: dict[Point, tuple[str, str]],
            polygons: Sequence[Sequence[Point]]) -> tuple[Table, ...]:
    """The intersections, both boundary lists and every output polygon."""
    return (
        _node_table(subject, clip, edge_of),
        _listed("polygon_list", "Polygon list (clockwise, intersections inserted)",
                [(e.name, e.point) for e in subject.entries]),
        _listed("clip_list", f"{clip.title.capitalize()} list (clockwise, intersections "
                             "inserted)", [(e.name, e.point) for e in clip.entries]),
        *(_listed(f"polygon_{n}", f"Output polygon {n}",
                  [(str(i), v) for i, v in enumerate(poly, 1)])
          for n, poly in enumerate(polygons, 1)),
    )
