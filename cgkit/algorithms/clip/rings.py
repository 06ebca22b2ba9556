"""Weiler–Atherton's two boundary lists: the nodes inserted, the pieces kept, the walk.

The decisions (orientation, nodes, which pieces belong to the result, the
walk's turns) are stated in :mod:`cgkit.algorithms.clip.weiler`, which
declares the algorithm and writes its tables.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from fractions import Fraction
from typing import NamedTuple

from cgkit.core.errors import ParamError
from cgkit.maths.polygons import (
    Point,
    along,
    locate,
    meeting_points,
    on_segment,
    point,
    signed_area,
    simplicity_problem,
    text,
)


# Neither record is a dataclass, which costs a command's cold start about 4 M instructions
# to create at import (a NamedTuple or a plain class a small part of that).  An entry is a
# value (a NamedTuple); a ring is a working record the walk marks as it goes and tells
# apart by identity (a plain class).
class Entry(NamedTuple):
    """A point of a clockwise boundary list: a vertex or an inserted node."""

    name: str
    point: Point
    node: bool


class Ring:
    """One boundary as a clockwise list, which pieces (entry i → i + 1) are kept, which
    were walked, and where each node lies on the boundary as given (``at P2``, ``P1P2``)."""

    __slots__ = ("edges", "entries", "kept", "title", "walked")

    def __init__(self, title: str, entries: list[Entry], kept: list[bool],
                 walked: list[bool], edges: dict[Point, str]) -> None:
        self.title = title
        self.entries = entries
        self.kept = kept
        self.walked = walked
        self.edges = edges

    def __repr__(self) -> str:
        return (f"Ring(title={self.title!r}, entries={self.entries!r}, kept={self.kept!r}, "
                f"walked={self.walked!r}, edges={self.edges!r})")

    def index(self, p: Point) -> int | None:
        """Position of point ``p`` in the list (a node is in both lists)."""
        for i, e in enumerate(self.entries):
            if e.point == p:
                return i
        return None

    def end(self, i: int) -> int:
        """The entry a piece starting at ``i`` ends at."""
        return (i + 1) % len(self.entries)


def clockwise(vertices: Sequence[Point], prefix: str) -> list[tuple[str, Point]]:
    """The vertices named ``prefix``1, 2, … as given, in clockwise order from the first."""
    named = [(f"{prefix}{i}", point(*v)) for i, v in enumerate(vertices, 1)]
    if signed_area([p for _, p in named]) > 0:
        named = [named[0], *reversed(named[1:])]
    return named


def checked(vertices: Sequence[Point], flag: str) -> list[Point]:
    problem = simplicity_problem([point(*v) for v in vertices])
    if problem is not None:
        raise ParamError(flag, "a simple polygon (Weiler–Atherton)", f"{problem}")
    return [point(*v) for v in vertices]


def nodes(subject: Sequence[Point], clip: Sequence[Point]) -> list[Point]:
    """Every point where the two boundaries meet."""
    found: dict[Point, None] = {}
    for i, a in enumerate(subject):
        b = subject[(i + 1) % len(subject)]
        for j, c in enumerate(clip):
            d = clip[(j + 1) % len(clip)]
            found.update(dict.fromkeys(meeting_points(a, b, c, d)))
    return list(found)


def ring(title: str, named: list[tuple[str, Point]], nodes: Sequence[Point],
          names: dict[Point, str], counter: list[int]) -> Ring:
    """A boundary list with the nodes inserted along each edge, in order.

    A node's place on the boundary is the vertex it is (by its name in ``named``), else
    the first edge it lies inside.
    """
    entries: list[Entry] = []
    node_set = set(nodes)
    edges = {a: f"at {name}" for name, a in named if a in node_set}
    for i, (name, a) in enumerate(named):
        other, b = named[(i + 1) % len(named)]
        entries.append(Entry(names.setdefault(a, name), a, a in node_set))
        inner = sorted((p for p in nodes if p not in (a, b) and on_segment(p, a, b)),
                       key=lambda p: along(p, a, b))
        for p in inner:
            if p not in names:
                counter[0] += 1
                names[p] = f"I{counter[0]}"
            entries.append(Entry(names[p], p, True))
            edges.setdefault(p, f"{name}{other}")
    n = len(entries)
    return Ring(title, entries, [False] * n, [False] * n, edges)


def _midpoint(a: Point, b: Point) -> Point:
    return point(Fraction(a[0] + b[0]) / 2, Fraction(a[1] + b[1]) / 2)


def _same_direction(a: Point, b: Point, poly: Sequence[Point]) -> bool:
    """Does piece ab run along an edge of ``poly`` in that edge's direction?"""
    m = _midpoint(a, b)
    for j, c in enumerate(poly):
        d = poly[(j + 1) % len(poly)]
        if on_segment(m, c, d):
            return (b[0] - a[0]) * (d[0] - c[0]) + (b[1] - a[1]) * (d[1] - c[1]) > 0
    return False


def classify(subject: Ring, clip: Ring) -> None:
    """Keep polygon pieces inside (or along, same way) the window, window pieces inside."""
    # Located in integers: both lists scaled by 2·(their common denominator), so every
    # piece's midpoint is a point of integers too.  A positive scale changes no answer,
    # and locate then scales nothing per test.
    points = [e.point for e in subject.entries] + [e.point for e in clip.entries]
    scale = 2 * math.lcm(*(Fraction(c).denominator for p in points for c in p))
    spoly = [(int(e.point[0] * scale), int(e.point[1] * scale)) for e in subject.entries]
    cpoly = [(int(e.point[0] * scale), int(e.point[1] * scale)) for e in clip.entries]
    for i, a in enumerate(spoly):
        b = spoly[subject.end(i)]
        where = locate(_half_way(a, b), cpoly)
        subject.kept[i] = where == "inside" or (where == "boundary"
                                                and _same_direction(a, b, cpoly))
    for i, a in enumerate(cpoly):
        b = cpoly[clip.end(i)]
        clip.kept[i] = locate(_half_way(a, b), spoly) == "inside"


def _half_way(a: tuple[int, int], b: tuple[int, int]) -> Point:
    """The midpoint of two points whose coordinates are even integers."""
    return (a[0] + b[0]) // 2, (a[1] + b[1]) // 2


def kind_of(subject: Ring, i: int) -> str:
    """A node's role from the polygon pieces before and after it."""
    before, after = subject.kept[i - 1], subject.kept[i]
    if after and not before:
        return "entering"
    if before and not after:
        return "leaving"
    return "touching"


def _starts(subject: Ring, clip: Ring) -> list[tuple[Ring, int]]:
    """Where walks may start, best first: entering nodes, then any unwalked kept piece."""
    out = [(subject, i) for i, e in enumerate(subject.entries)
           if e.node and kind_of(subject, i) == "entering"]
    out += [(subject, i) for i in range(len(subject.entries)) if subject.kept[i]]
    out += [(clip, i) for i in range(len(clip.entries)) if clip.kept[i]]
    return out


Stop = tuple[str, Point, str]
"""A row of the walk as worked out: the name reached, its point, the boundary followed."""


def walk(subject: Ring, clip: Ring, follow_clip: str) -> tuple[list[Stop], list[list[Point]]]:
    """Every output polygon, as walk rows and vertex lists."""
    stops: list[Stop] = []
    polygons: list[list[Point]] = []
    for ring, i in _starts(subject, clip):
        if ring.walked[i]:
            continue
        start = ring.entries[i].point
        rows: list[Stop] = []
        arrived: Ring | None = None
        while True:
            e = ring.entries[i]
            if arrived is not None and e.point == start:
                rows.append((e.name, e.point, "close"))
                break
            if not e.node and ring.walked[i]:
                raise RuntimeError(f"Weiler–Atherton walk loops at {text(e.point)}")
            if e.node:  # either boundary may continue from a node
                options = [(r, r.index(e.point)) for r in (subject, clip)]
                live = [(r, j) for r, j in options
                        if j is not None and r.kept[j] and not r.walked[j]]
                if len(live) == 2 and arrived is not None:  # a pinch: change boundary
                    live = [o for o in live if o[0] is not arrived]
                if not live:
                    raise RuntimeError(f"Weiler–Atherton walk stuck at {text(e.point)}")
                ring, i = live[0]
            rows.append((e.name, e.point, "polygon" if ring is subject else follow_clip))
            ring.walked[i] = True
            arrived, i = ring, ring.end(i)
        vertices = [p for _, p, follow in rows if follow != "close"]
        if signed_area(vertices) != 0:
            polygons.append(vertices)
            stops += rows
    return stops, polygons


def kinds(subject: Ring, clip: Ring) -> dict[Point, str]:
    """Every point's role: a node's from the polygon pieces around it, else vertex (of the
    polygon) or corner (of the window or clip polygon)."""
    out = {e.point: "corner" for e in clip.entries}
    out |= {e.point: "vertex" for e in subject.entries}
    return out | {e.point: kind_of(subject, i) for i, e in enumerate(subject.entries) if e.node}
