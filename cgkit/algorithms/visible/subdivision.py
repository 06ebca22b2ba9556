"""Area subdivision (Warnock): classify every surface against an area, fill or split.

Starting from the whole window, each area is tested against every surface
(Hearn & Baker's four relations) and is finished when one of H&B's
conditions holds; otherwise it is split into four quadrants, down to pixel
size.

Decisions stated once
    *Relations* of a surface's projection to a rectangular area, exactly:
    ``disjoint`` (H&B: outside; the overlap has zero area, so touching is
    disjoint), ``surrounding`` (the area lies inside the polygon), else
    ``contained`` (H&B: inside; every vertex in the closed area), else
    ``intersecting`` (H&B: overlapping).  Projections must be convex.
    *Conditions, in order* (H&B): 1. every surface disjoint → background;
    2. exactly one surface not disjoint → fill the area with it (scan-convert
    it inside the area); 3. a surrounding surface obscures all others: its
    farthest depth over the area (its plane at the area's four corners) is
    nearer than the nearest vertex of every other non-disjoint surface
    (H&B's conservative test) → fill with it; 4. a pixel-size area → the
    surface nearest at the pixel centre; otherwise subdivide.
    *Viewing* by the ``nearer`` switch (larger z nearer: the viewer on +z
    looking along −z, H&B's default).
    *Window* a square with integer corners and side a power of two (2 to
    16), so every area at the bottom is one pixel.  Quadrants are visited
    depth first in reading order from the top: upper-left, upper-right,
    lower-left, lower-right.
    *Pixels* are unit squares named by their lower-left corner (x, y);
    "fill with S" colours the pixels whose centre (x + ½, y + ½) is inside
    S or on its boundary.

Glossary: S1, S2, … the surfaces (at most eight); area (x_min, y_min, x_max, y_max); level the
subdivision depth (0 = the window).

Examples
--------
>>> t = subdivide([((0, 0, 1), (4, 0, 1), (0, 4, 1))], window=(0, 0, 4, 4))
>>> [(s.area, s.s1, s.decision) for s in t.steps]
[((0, 0, 4, 4), 'contained', 'only S1: fill with S1')]
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated, Any, NamedTuple

from cgkit.algorithms.visible.conventions import NEARER, closest, farthest, nearer, nearest
from cgkit.algorithms.visible.scene import Surfaces, depth_at, grid_table, scene, shapes
from cgkit.algorithms.visible.slips import SUBDIVIDE
from cgkit.core.conventions import HB, Convention
from cgkit.core.errors import ParamError
from cgkit.core.exact import Number, normalize
from cgkit.core.kinds import Window
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, RASTER, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Trace, check_length
from cgkit.maths.overlap import overlaps
from cgkit.maths.polygons import Point, locate
from cgkit.maths.space import Plane, Polygon3, projection

Area = tuple[Number, Number, Number, Number]
SIDES = (2, 4, 8, 16)
MAX_SURFACES = 8
RELATIONS = ("disjoint", "surrounding", "contained", "intersecting")


def relation_column(i: int) -> Any:
    """The column of how S``i`` relates to an area."""
    return column(f"S{i}", f"S_{i}", kind="text", aliases=(f"s{i}", f"relation{i}"),
                  meaning=f"how S{i} relates to the area: " + ", ".join(RELATIONS))


@dataclass(frozen=True, slots=True)
class AreaStep:
    """One area: its relation to each surface and what is done with it."""

    k: int = column("k")
    level: int = column("level", r"\text{level}", aliases=("depth", "l"),
                        meaning="how many times the window was split to reach the area")
    area: Area = column("area (x_min, y_min, x_max, y_max)", r"\text{area}", kind="point",
                        aliases=("area", "region", "window", "square"),
                        meaning="the area tested")
    s1: str = relation_column(1)
    s2: str | None = relation_column(2)
    decision: str = column("decision", r"\text{decision}", kind="text",
                           aliases=("action", "result", "condition"),
                           meaning="the condition that finishes the area, or subdivide")


def corners(area: Area) -> list[Point]:
    """The area as a counter-clockwise polygon."""
    x0, y0, x1, y1 = area
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def classify(poly: Sequence[Point], area: Area) -> str:
    """``disjoint``, ``surrounding``, ``contained`` or ``intersecting``.

    Examples
    --------
    >>> tri = [(0, 0), (8, 0), (0, 8)]
    >>> [classify(tri, a) for a in ((0, 0, 2, 2), (4, 4, 8, 8), (0, 0, 8, 8), (2, 2, 6, 6))]
    ['surrounding', 'disjoint', 'contained', 'intersecting']
    """
    return _classify(tuple(poly), area)


@functools.cache
def _classify(poly: tuple[Point, ...], area: Area) -> str:
    # Each area is classified again by the step function and by the frame it paints: the
    # exact tests run once per polygon and area.  Disjoint is a zero-area overlap, asked by
    # the separating axis (signs of cross products) rather than by clipping.
    x0, y0, x1, y1 = area
    if not overlaps(poly, corners(area)):
        return "disjoint"
    if all(locate(c, list(poly)) != "outside" for c in corners(area)):
        return "surrounding"
    if all(x0 <= x <= x1 and y0 <= y <= y1 for x, y in poly):
        return "contained"
    return "intersecting"


def quadrants(area: Area) -> list[Area]:
    """Upper-left, upper-right, lower-left, lower-right."""
    x0, y0, x1, y1 = area
    xm, ym = normalize(Fraction(x0 + x1) / 2), normalize(Fraction(y0 + y1) / 2)
    return [(x0, ym, xm, y1), (xm, ym, x1, y1), (x0, y0, xm, ym), (xm, y0, x1, ym)]


class Areas(NamedTuple):
    """Area subdivision's context: the surfaces, their projections and planes, the areas
    in the order they are visited (with their level) and the convention."""

    surfaces: tuple[Polygon3, ...]
    flats: tuple[list[Point], ...]
    planes: tuple[Plane, ...]
    visits: tuple[tuple[Area, int], ...]
    conv: Convention

    @property
    def record(self) -> type[AreaStep]:
        """The step record: two relation columns, or eight for a wider scene."""
        if len(self.surfaces) <= 2:
            return AreaStep
        # Imported only here: an exam's scene has two surfaces, and creating the wider
        # record costs a plain run about as much as the rest of this module.
        from cgkit.algorithms.visible.subdivision_wide import WideAreaStep
        return WideAreaStep


class Outcome(NamedTuple):
    """What is done with an area: its decision, the surface it is filled with (all of
    it, or with ``pixel`` only the pixel), and whether it is split."""

    decision: str
    fill: int | None = None
    pixel: bool = False
    split: bool = False


def _obscuring(w: Areas, i: int, area: Area, live: list[int]) -> bool:
    """Does surrounding surface i hide every other live surface over the area (condition 3)?

    H&B's conservative test: its farthest depth over the area (at the corners) is nearer
    than the nearest vertex of every other surface."""
    far = farthest(w.conv, [depth_at(w.planes[i], x, y) for x, y in corners(area)])
    return all(nearer(w.conv, far, closest(w.conv, [v[2] for v in w.surfaces[j]]))
               for j in live if j != i)


def decide(w: Areas, area: Area, classes: Sequence[str]) -> Outcome:
    """H&B's conditions in order, from the surfaces' relations to the area."""
    live = [i for i, c in enumerate(classes) if c != "disjoint"]
    if not live:
        return Outcome("all disjoint: background")
    if len(live) == 1:
        return Outcome(f"only S{live[0] + 1}: fill with S{live[0] + 1}", live[0])
    hiding = [i for i in live if classes[i] == "surrounding" and _obscuring(w, i, area, live)]
    if hiding:
        return Outcome(f"S{hiding[0] + 1} surrounds and obscures the rest: fill with "
                       f"S{hiding[0] + 1}", hiding[0])
    if area[2] - area[0] > 1:
        return Outcome("subdivide", split=True)
    # Condition 4 at pixel size: the surface nearest at the pixel centre.
    cx, cy = area[0] + Fraction(1, 2), area[1] + Fraction(1, 2)
    at = [i for i in live if locate((cx, cy), w.flats[i]) != "outside"]
    if not at:
        return Outcome("pixel: no surface at the centre: background")
    best = nearest(w.conv, at, {i: depth_at(w.planes[i], cx, cy) for i in at})
    return Outcome(f"pixel: S{best + 1} nearest at the centre", best, pixel=True)


def subdivide_step(w: Areas, prev: AreaStep | None, k: int, work: Work) -> AreaStep:
    """Row k: the area visited, each surface's relation to it and the decision they lead to.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> t = subdivide([((0, 0, 1), (4, 0, 1), (0, 4, 1))], window=(0, 0, 4, 4))
    >>> subdivide_step(t.context, None, 0, PLAIN).decision
    'only S1: fill with S1'
    """
    area, level = w.visits[k]
    lvl = work("level", lambda: level)
    at = work("area", lambda: area)
    n = len(w.surfaces)

    def relation(i: int) -> Callable[[], str | None]:
        return lambda: classify(w.flats[i], at) if i < n else None

    # One surface: the S2 column stays, empty.
    classes = [work(f"s{i + 1}", relation(i)) for i in range(max(n, 2))]
    decision = work("decision", lambda: decide(w, at, [str(c) for c in classes[:n]]).decision)
    wide = 2 if w.record is AreaStep else MAX_SURFACES
    relations: dict[str, Any] = {f"s{i}": classes[i - 1] if i <= len(classes) else None
                                 for i in range(1, wide + 1)}
    return w.record(k=k, level=lvl, area=at, decision=decision, **relations)


def _visits(w: Areas, window: Area, max_steps: int) -> tuple[tuple[Area, int], ...]:
    """The areas in the order they are visited: depth first, quadrants in reading order."""
    out: list[tuple[Area, int]] = []
    stack: list[tuple[Area, int]] = [(window, 0)]
    while stack:
        area, level = stack.pop()
        out.append((area, level))
        check_length(len(out), max_steps)
        if decide(w, area, [classify(f, area) for f in w.flats]).split:
            stack += [(q, level + 1) for q in reversed(quadrants(area))]
    return tuple(out)


def _window(window: Area) -> tuple[int, int, int, int]:
    if not (all(isinstance(v, int) for v in window) and window[2] - window[0] in SIDES
            and window[2] - window[0] == window[3] - window[1]):
        raise ParamError("--window", "a square window with integer corners and side 2, 4, 8 "
                         "or 16", ",".join(str(v) for v in window))
    x0, y0, x1, y1 = (int(v) for v in window)
    return x0, y0, x1, y1


@algorithm("visible", "subdivide", "Area subdivision (Warnock)",
           summary="Area subdivision: each area's relation to every surface (surrounding, "
                   "intersecting, contained, disjoint), the condition that finishes it or the "
                   "split into quadrants, and the frame buffer.",
           example="'0,0,1 8,0,1 8,8,1 0,8,1' '2,2,5 6,2,5 2,6,5' --window 0,0,8,8",
           switches=(NEARER,), step=subdivide_step, pictures=RASTER | ANIMATED,
           slips=SUBDIVIDE)
def subdivide(surfaces: Surfaces, *,
              window: Annotated[Window, Arg(
                  "the square window XMIN,YMIN,XMAX,YMAX (side 2, 4, 8 or 16)")],
              convention: Convention = HB, max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Warnock's area subdivision of ``window`` for up to eight surfaces.

    Parameters
    ----------
    surfaces : sequence of polygons of (x, y, z)
        Planar surfaces with convex projections, not edge-on, S1 first.
    window : (xmin, ymin, xmax, ymax)
        A square, integer corners, side 2, 4, 8 or 16.
    convention : Convention
        Uses ``nearer``.
    max_steps : int
        Refuse traces longer than this.

    Examples
    --------
    A near square in front of a far one: S2 surrounds and obscures where it covers.

    >>> t = subdivide([((0, 0, 1), (4, 0, 1), (4, 4, 1), (0, 4, 1)),
    ...                ((0, 2, 5), (4, 2, 5), (4, 4, 5), (0, 4, 5))], window=(0, 0, 4, 4))
    >>> [s.decision for s in t.steps]  # doctest: +NORMALIZE_WHITESPACE
    ['subdivide', 'S2 surrounds and obscures the rest: fill with S2',
     'S2 surrounds and obscures the rest: fill with S2', 'only S1: fill with S1',
     'only S1: fill with S1']
    """
    box = _window(window)
    if len(surfaces) > MAX_SURFACES:
        raise ParamError("SURFACES", f"at most {MAX_SURFACES} surfaces", len(surfaces))
    polys, planes = scene(surfaces, convex=True)
    w = Areas(tuple(polys), tuple(projection(s) for s in polys), tuple(planes), (), convention)
    w = w._replace(visits=_visits(w, box, max_steps))
    return _trace(w, box, unfold(subdivide_step, w, len(w.visits)))


def _fill(w: Areas, steps: Sequence[AreaStep]) -> tuple[dict[tuple[int, int], str],
                                                          dict[tuple[int, int], int]]:
    """The frame buffer the decisions paint, and the row that sets each pixel."""
    frame: dict[tuple[int, int], str] = {}
    set_by: dict[tuple[int, int], int] = {}
    for st in steps:
        x0, y0, x1, y1 = (int(v) for v in st.area)
        got = decide(w, st.area, [classify(f, st.area) for f in w.flats])
        if got.fill is None:
            continue
        if got.pixel:
            pixels = [(x0, y0)]
        else:
            # Centre (x + ½, y + ½) in the projection ⇔ (2x + 1, 2y + 1) in it doubled:
            # the same exact test on integers, with no fraction made per pixel.
            doubled = [(2 * a, 2 * b) for a, b in w.flats[got.fill]]
            pixels = [(x, y) for x in range(x0, x1) for y in range(y0, y1)
                      if locate((2 * x + 1, 2 * y + 1), doubled) != "outside"]
        for p in pixels:
            if p not in frame:
                set_by[p] = st.k
            frame[p] = f"S{got.fill + 1}"
    return frame, set_by


def _trace(w: Areas, window: tuple[int, int, int, int], steps: tuple[AreaStep, ...]) -> Trace:
    x0, y0, x1, y1 = window
    frame, set_by = _fill(w, steps)
    xs, rows = range(x0, x1), range(y1 - 1, y0 - 1, -1)
    frame_rows = [[frame.get((x, y), "·") for x in xs] for y in rows]
    shown = {c.key: c for c in columns(w.record)}
    cols = tuple(shown[k] for k in ("k", "level", "area",
                                    *(f"s{i}" for i in range(1, max(len(w.surfaces), 2) + 1)),
                                    "decision"))
    return Trace.of(
        f"Area subdivision of [{x0}, {x1}] × [{y0}, {y1}]",
        {"window": window, "surfaces": w.surfaces}, columns=cols, steps=steps,
        result={"frame_buffer": frame_rows,
                "pixels": [(x, y) for y in rows for x in xs if (x, y) in frame],
                "shapes": [{"role": "window", "kind": "polygon", "points": corners(window)},
                           *shapes(w.surfaces)],
                "pixel_steps": [set_by.get((x, y)) for y in rows for x in xs
                                if (x, y) in frame],
                "pixel_squares": "lower-left",
                "marks": [{"role": "step", "kind": "polygon", "step": s.k, "until": s.k,
                           "name": "area of this row", "points": corners(s.area)}
                          for s in steps]},
        tables=(grid_table("frame", "Frame buffer (pixel (x, y) is the square with lower-left "
                           "corner (x, y); top row first)", xs, rows, frame_rows, "text"),),
        notes=("'·' is the background.",), context=w)
