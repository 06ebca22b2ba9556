"""The scan-line method's tables: the edge table, the active edge list and the spans.

Decisions stated once
    *Edges* are named by vertex letters: S1's vertices are A, B, C, …, the
    next surface's continue the alphabet; an edge is named by its two letters
    in alphabetical order (H&B's AB, BC, AD).  Horizontal edges are not in
    the edge table (their ends lie on the neighbouring edges).  An edge is
    active for y_min ≤ y ≤ y_max; its x falls by 1/m = Δx/Δy per line down.
    Edges with equal x are ordered by surface, then by where they go off the
    line (the one further left first).
    *Flags.*  A surface's flag is on at pixel x of scan line y when
    x_l ≤ x ≤ x_r, x_l and x_r its edge intersections there (projections are
    convex, so a flag turns on and off once per line).
    *Spans* are the maximal runs of pixels with the same flags on, named by
    the active edges that bound them (the edge where a flag turned on or
    off).  Runs with no flag on are background and not listed.

Glossary: x_l, x_r a surface's intersections with the scan line; 1/m the
change in an edge's x per scan line.
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from typing import NamedTuple

from cgkit.algorithms.visible.scene import ceil, floor
from cgkit.core.exact import Number, normalize
from cgkit.maths.space import Polygon3, projection

LETTERS = "ABCDEFGHIJKLMNOPQRSTUVWXYZ"
"""The vertex names, S1's first (written out: ``string.ascii_uppercase`` would import
``string``, whose ``Template`` compiles a regular expression on every run)."""


class Edge(NamedTuple):
    """An edge-table entry: a non-horizontal edge, its surface and its ends."""

    name: str
    surface: int
    position: int  # its place in the surface's polygon (not ``index``: a tuple's method)
    upper: tuple[Number, Number]
    lower: tuple[Number, Number]
    inv_m: Number

    def x_at(self, y: int) -> Number:
        """x where the edge meets scan line y: x at y_max less 1/m per line down."""
        return normalize(self.upper[0] - (self.upper[1] - y) * Fraction(self.inv_m))

    def active(self, y: int) -> bool:
        """Does the edge cross scan line y (ends included)?"""
        return self.lower[1] <= y <= self.upper[1]


class Entry(NamedTuple):
    """One active edge on one scan line: its x and what it does to its surface's flag."""

    edge: Edge
    x: Number
    flag: str


def edge_table(surfaces: Sequence[Polygon3]) -> list[Edge]:
    """The non-horizontal edges of every surface, named by their vertex letters.

    Examples
    --------
    >>> [(e.name, e.upper, e.lower, e.inv_m) for e in edge_table([((0, 0, 1), (4, 0, 1),
    ...                                                            (0, 4, 1))])]
    [('BC', (0, 4), (4, 0), -1), ('AC', (0, 4), (0, 0), 0)]
    """
    edges = []
    start = 0
    for i, s in enumerate(surfaces):
        flat = projection(s)
        names = LETTERS[start:start + len(flat)]
        start += len(flat)
        for j, (a, b) in enumerate(zip(flat, flat[1:] + flat[:1], strict=True)):
            if a[1] == b[1]:
                continue
            upper, lower = (a, b) if a[1] > b[1] else (b, a)
            name = "".join(sorted(names[j] + names[(j + 1) % len(flat)]))
            edges.append(Edge(name, i, j, upper, lower,
                              normalize(Fraction(upper[0] - lower[0]) / (upper[1] - lower[1]))))
    return edges


def active_edges(edges: Sequence[Edge], y: int) -> list[Entry]:
    """The active edge list of scan line y, sorted by x, with each flag's on/off."""
    live = [(e, e.x_at(y)) for e in edges if e.active(y)]
    # At a shared x the edge further left just off the line comes first: below the line
    # (x falls by 1/m) for an edge going on down, above it (x rises by 1/m) for one ending.
    live.sort(key=lambda t: (t[1], t[0].surface,
                             -t[0].inv_m if t[0].lower[1] < y else t[0].inv_m, t[0].position))
    out = []
    for e, x in live:
        xs = [v for f, v in live if f.surface == e.surface]
        mine = [f for f, _ in live if f.surface == e.surface]
        name = f"S{e.surface + 1}"
        if x == min(xs) == max(xs):
            flag = f"{name} on" if mine[0] is e else f"{name} off"
        else:
            flag = f"{name} on" if x == min(xs) else f"{name} off"
        out.append(Entry(e, x, flag))
    return out


def intervals(entries: Sequence[Entry]) -> dict[int, tuple[int, int, int, int]]:
    """Each surface's pixels [⌈x_l⌉, ⌊x_r⌋] and the AEL positions of its left and right edges."""
    out: dict[int, tuple[int, int, int, int]] = {}
    for s in {e.edge.surface for e in entries}:
        at = [i for i, e in enumerate(entries) if e.edge.surface == s]
        # Sorted by x, so the surface's first entry is its left edge and its last the right.
        xl, xr = entries[at[0]].x, entries[at[-1]].x
        if ceil(xl) <= floor(xr):
            out[s] = (ceil(xl), floor(xr), at[0], at[-1])
    return out


def runs(box: tuple[int, int, int, int], spans: dict[int, tuple[int, int, int, int]]
         ) -> list[tuple[int, int, frozenset[int]]]:
    """Maximal runs of pixels (first, last, flags on) with at least one flag on."""
    out: list[tuple[int, int, frozenset[int]]] = []
    for x in range(box[0], box[2] + 1):
        on = frozenset(s for s, (p, q, _, _) in spans.items() if p <= x <= q)
        if on and out and out[-1][2] == on and out[-1][1] == x - 1:
            out[-1] = (out[-1][0], x, on)
        elif on:
            out.append((x, x, on))
    return out


def bounds(first: int, last: int, on: frozenset[int], entries: Sequence[Entry],
           spans: dict[int, tuple[int, int, int, int]]) -> str:
    """The edges bounding a run: where a flag turned on or off at each end."""
    left = [lft if s in on else rgt for s, (p, q, lft, rgt) in spans.items()
            if (s in on and p == first) or (s not in on and q == first - 1)]
    right = [rgt if s in on else lft for s, (p, q, lft, rgt) in spans.items()
             if (s in on and q == last) or (s not in on and p == last + 1)]
    return f"{entries[max(left)].edge.name} – {entries[min(right)].edge.name}"


ONE, COHERENT, DEPTH = "one flag on", "coherence: as line {y}", "depth calculation"
"""The rules a span's surface is found by (``{y}``: the line above)."""


class Span(NamedTuple):
    """One span of one scan line: its pixels, the flags on, and how its surface is found.

    ``same_as`` is the row of the span of the line above that coherence keeps
    the surface of (the same active edges in the same order, the same bounds
    and flags); only spans with more than one flag on need it.
    """

    y: int
    edges: str
    first: int
    last: int
    on: tuple[int, ...]
    rule: str
    same_as: int | None


def spans(edges: Sequence[Edge], box: tuple[int, int, int, int]
          ) -> tuple[list[Span], list[tuple[int, list[Entry]]]]:
    """Every span from the top scan line down, and each line's active edge list."""
    out: list[Span] = []
    lines: list[tuple[int, list[Entry]]] = []
    above: tuple[list[str], dict[tuple[str, frozenset[int]], int]] | None = None
    for y in range(box[3], box[1] - 1, -1):
        entries = active_edges(edges, y)
        lines.append((y, entries))
        flags = intervals(entries)
        order = [e.edge.name for e in entries]
        several: dict[tuple[str, frozenset[int]], int] = {}
        for first, last, on in runs(box, flags):
            name = bounds(first, last, on, entries, flags)
            same = None
            if len(on) == 1:
                rule = ONE
            elif above is not None and above[0] == order and (name, on) in above[1]:
                rule, same = COHERENT.format(y=y + 1), above[1][name, on]
            else:
                rule = DEPTH
            if len(on) > 1:
                several[name, on] = len(out)
            out.append(Span(y, name, first, last, tuple(sorted(on)), rule, same))
        above = (order, several)
    return out, lines
