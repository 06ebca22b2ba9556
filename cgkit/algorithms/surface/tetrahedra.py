"""Marching tetrahedra: each grid cell split into 6 tetrahedra; per tetrahedron the case,
the crossed edges, the crossing points and the one or two triangles.

Decisions stated once
    *Grid, cells, corner numbers* as in :mod:`cgkit.algorithms.surface.cubes` (layers from
    z = 0 up, each with its rows from the top down; Bourke's corners 0 (0,0,0),
    1 (1,0,0), 2 (1,1,0), 3 (0,1,0), 4–7 above them).
    *Six tetrahedra* (the Freudenthal–Kuhn split), all around the cell's main
    diagonal 0–6.  Each one is a path from corner 0 to corner 6 taking one step
    along each axis, in one of the 3! orders; its vertices are listed along
    the path (:data:`TETRAHEDRA`):

    ==  ==========  =====================
    T   corners     steps
    ==  ==========  =====================
    0   0 1 2 6     x, y, z
    1   0 1 5 6     x, z, y
    2   0 3 2 6     y, x, z
    3   0 3 7 6     y, z, x
    4   0 4 5 6     z, x, y
    5   0 4 7 6     z, y, x
    ==  ==========  =====================

    Every face diagonal runs from a face's lowest corner to its highest, so
    neighbouring cells cut their shared face the same way and the surface has
    no cracks.  (The 5-tetrahedron split must alternate between neighbouring
    cells; it is not used.)
    *Case index* = Σ 2^i over the tetrahedron's vertices i = 0 … 3 (in path
    order) whose value is **≥ iso**; bits printed v₃ v₂ v₁ v₀.
    *Crossings.*  A tetrahedron's six edges (three cell edges, two face
    diagonals, the main diagonal) are each walked from the earlier to the later
    vertex of the path -- every coordinate grows -- so t = (iso − v₀)/(v₁ − v₀)
    is the same in every tetrahedron sharing the edge; a shared edge is listed
    once, where it is first met.  Along a diagonal the interpolation is linear
    in t just as along a cell edge.
    *Triangles.*  One vertex apart from the other three (3 crossings): one
    triangle.  Two and two (4 crossings): with vertex 0 paired with q and the
    other pair r < s, the quadrilateral (0r, 0s, qs, qr) split along 0r–qs into
    (0r, 0s, qs) and (0r, qs, qr).  Triangles are not oriented.  A corner equal
    to iso can make a triangle degenerate (two equal points).
    *Rows.*  A row works out the bits from the values, the case from the bits,
    the crossed edges from the bits, their crossing points and the number of
    triangles from how many edges are crossed: a slip is carried into the
    cells after it.

Glossary: T the tetrahedron number 0–5; i a vertex position 0–3 along the
path; ab the crossing on the edge from vertex a to vertex b; other names as
in :mod:`cgkit.algorithms.surface.cubes`.

Examples
--------
One cell, only corner 0 inside: every tetrahedron contains corner 0, so each is
case 1 with the three crossings on the edges from corner 0.

>>> t = marching_tetrahedra("3,0; 9,1 | 0,0; 0,0", iso=4)
>>> s = t.steps[0]
>>> s.corners, s.values, s.bits, s.case, s.edges
('0 1 2 6', (9, 1, 0, 0), '0001', 1, '0-1 0-2 0-6')
>>> s.p1, s.p2, s.p3
((Fraction(5, 8), 0, 0), (Fraction(5, 9), Fraction(5, 9), 0),
 (Fraction(5, 9), Fraction(5, 9), Fraction(5, 9)))
>>> len(t.result["triangles"])
6
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Annotated, Any, NamedTuple

from cgkit.algorithms.surface.grids import (
    Crossing,
    Placement,
    Point3,
    Spacing,
    Volume,
    crossing,
    crossings_table,
    grid_table,
    inside,
    placement,
)
from cgkit.algorithms.surface.slips import MARCHING_TETRAHEDRA
from cgkit.algorithms.surface.view import cabinet
from cgkit.algorithms.surface.volumes import (
    UNIT,
    Corner,
    Values,
    box_shapes,
    cells,
    corner,
    volume_param,
)
from cgkit.core.exact import Number, NumberStyle
from cgkit.core.kinds import Real
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Column, Trace, check_length

Triangle = tuple[Point3, Point3, Point3]

TETRAHEDRA: tuple[tuple[int, int, int, int], ...] = (
    (0, 1, 2, 6), (0, 1, 5, 6), (0, 3, 2, 6), (0, 3, 7, 6), (0, 4, 5, 6), (0, 4, 7, 6))
PAIRS: tuple[tuple[int, int], ...] = ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3))
"""A tetrahedron's edges as vertex positions, each walked from the earlier to the later."""

SEGMENT_KINDS = {1: "cell edge", 2: "face diagonal", 3: "main diagonal"}

_STYLE = NumberStyle("fractions")


def triangles(inside: Sequence[bool], point: dict[tuple[int, int], Point3]) -> list[Triangle]:
    """The triangles of one tetrahedron from its vertices' bits and its crossings.

    ``point[a, b]`` is the crossing on the edge between positions a < b.

    Examples
    --------
    >>> triangles([True, True, False, False],
    ...           {(0, 2): "02", (0, 3): "03", (1, 2): "12", (1, 3): "13"})
    [('02', '03', '13'), ('02', '13', '12')]
    """
    crossed = [pair for pair in PAIRS if inside[pair[0]] != inside[pair[1]]]
    if len(crossed) == 3:
        a, b, c = (point[pair] for pair in crossed)
        return [(a, b, c)]
    if len(crossed) == 4:
        q = next(i for i in (1, 2, 3) if inside[i] == inside[0])
        r, s = (i for i in (1, 2, 3) if i != q)

        def at(a: int, b: int) -> Point3:
            return point[min(a, b), max(a, b)]

        return [(at(0, r), at(0, s), at(q, s)), (at(0, r), at(q, s), at(q, r))]
    return []


def _crossing(n: int) -> dict[str, Any]:
    """What :func:`column` takes for the n-th crossing point."""
    nth = ("first", "second", "third", "fourth")[n - 1]
    return dict(label=f"crossing {n}", latex=rf"\text{{crossing {n}}}", kind="point",
                aliases=(f"crossing{n}", f"p{n}", f"point{n}"),
                meaning=f"the crossing point on the {nth} crossed edge")


@dataclass(frozen=True, slots=True)
class TetStep:
    """One tetrahedron: its corners and values in path order, bits, case, crossings, triangles."""

    k: int = column("k")
    cell: Point3 = column("cell (x, y, z)", r"\text{cell}\ (x, y, z)", kind="point",
                          aliases=("cell", "(x,y,z)", "cell(x,y,z)"),
                          meaning="the cell, named by its corner 0 (lowest x, y, z)")
    tet: int = column("T", aliases=("t", "tet", "tetrahedron"),
                      meaning="the tetrahedron T0 … T5 of the cell")
    corners: str = column("corners", r"\text{corners}", kind="text", given=True,
                          meaning="the tetrahedron's cube corners, along its path 0 → 6")
    values: tuple[Number, Number, Number, Number] = column(
        "v₀ … v₃", r"v_0 \ldots v_3", kind="point", given=True,
        meaning="the values at its vertices, in path order")
    bits: str = column("bits v₃ … v₀", r"\text{bits}\ v_3 \ldots v_0", kind="text",
                       aliases=("bits", "binary"),
                       meaning="the vertices' bits v₃ … v₀: 1 where the value ≥ iso")
    case: int = column("case", r"\text{case}", aliases=("case", "index"),
                       meaning="the case index Σ 2^i over the vertices i with v_i ≥ iso")
    edges: str | None = column("edges crossed", r"\text{edges crossed}", kind="text",
                               aliases=("edges", "edgescrossed", "crossed"),
                               meaning="the edges (as cube corners a-b) whose two bits differ")
    p1: Point3 | None = column(**_crossing(1))
    p2: Point3 | None = column(**_crossing(2))
    p3: Point3 | None = column(**_crossing(3))
    p4: Point3 | None = column(**_crossing(4))
    triangles: int = column("triangles", r"\text{triangles}", aliases=("triangles", "tris"),
                            meaning="how many triangles: 1 for 3 crossings, 2 for 4")
    faces: tuple[Triangle, ...] = field(kw_only=True)  # not a column: the triangles


class Tetrahedra(NamedTuple):
    """Marching tetrahedra's context: the grid, the iso-value, the (cell, T) of each row and
    where the grid stands."""

    volume: Volume
    iso: Number
    rows: tuple[tuple[Point3, int], ...]
    place: Placement = UNIT

    def ends(self, k: int) -> list[Point3]:
        """Row k's vertices, in path order."""
        cell, number = self.rows[k]
        return [corner(cell, c) for c in TETRAHEDRA[number]]

    def cross(self, k: int, a: int, b: int) -> Crossing[Point3]:
        """The crossing on row k's edge between path positions a < b, interpolated between
        the edge's real corners."""
        ends = self.ends(k)
        return crossing(self.place.at(ends[a]), self.place.at(ends[b]),
                        self.volume.at(ends[a]), self.volume.at(ends[b]), self.iso)


def _positions(edges: str | None, tet: tuple[int, ...]) -> list[tuple[int, int]]:
    """The path positions (a, b), a < b, of the edges written ``0-1 0-6`` (cube corners)."""
    out = []
    for word in (edges or "").split():
        a, b = sorted(tet.index(int(c)) for c in word.split("-"))
        out.append((a, b))
    return out


def tet_step(ctx: Tetrahedra, prev: TetStep | None, k: int, work: Work) -> TetStep:
    """Row k: the bits from the values, the case, the crossed edges and their points, the
    triangle count from how many edges are crossed.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> from cgkit.algorithms.surface.grids import parse_volume
    >>> ctx = Tetrahedra(parse_volume("3,0; 9,1 | 0,0; 0,0"), 4, (((0, 0, 0), 0),))
    >>> s = tet_step(ctx, None, 0, PLAIN)
    >>> s.bits, s.edges, s.triangles
    ('0001', '0-1 0-2 0-6', 1)
    """
    here, number = ctx.rows[k]
    tet = TETRAHEDRA[number]
    v0, v1, v2, v3 = (ctx.volume.at(p) for p in ctx.ends(k))
    cell = work("cell", lambda: here)
    t = work("tet", lambda: number)
    bits = work("bits", lambda: "".join("1" if inside((v0, v1, v2, v3)[i], ctx.iso) else "0"
                                        for i in (3, 2, 1, 0)))
    case = work("case", lambda: int(bits, 2))
    up = [b == "1" for b in reversed(bits)]  # up[i]: vertex i's bit, as the row wrote it
    edges = work("edges", lambda: " ".join(f"{tet[a]}-{tet[b]}" for a, b in PAIRS
                                           if up[a] != up[b]) or None)
    crossed = _positions(edges, tet)
    found = [ctx.cross(k, a, b).point for a, b in crossed] + [None] * (4 - len(crossed))
    p1, p2 = work("p1", lambda: found[0]), work("p2", lambda: found[1])
    p3, p4 = work("p3", lambda: found[2]), work("p4", lambda: found[3])
    count = work("triangles", lambda: {3: 1, 4: 2}.get(len(crossed), 0))
    points = {e: p for e, p in zip(crossed, (p1, p2, p3, p4), strict=False) if p is not None}
    faces = tuple(triangles(up, points))
    return TetStep(k, cell, t, " ".join(map(str, tet)),
                   (v0, v1, v2, v3), bits, case, edges, p1, p2, p3, p4, count, faces=faces)


_KIND_COLUMN = (Column("kind", "segment", r"\text{segment}", "text"),)


@algorithm("surface", "marching-tetrahedra", "Marching tetrahedra",
           summary="Marching tetrahedra: each cell split into 6 tetrahedra around its diagonal "
                   "0–6; per tetrahedron the values, case = Σ 2^i over vertices ≥ iso, the "
                   "crossings t = (iso − v₀)/(v₁ − v₀) and its one or two triangles.",
           example="'2,3; 0,1 | 6,7; 4,5' --iso 5/2", step=tet_step,
           pictures=FIGURE | ANIMATED,
           slips=MARCHING_TETRAHEDRA)
def marching_tetrahedra(values: Values, *, iso: Annotated[Real, Arg("the iso-value")],
                        corner: Corner = None, spacing: Spacing = None,
                        max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Marching tetrahedra on ``values`` at ``iso``: one row per tetrahedron.

    Parameters
    ----------
    values : Volume or str
        The grid (or its word ``"v,v; v,v | v,v; v,v"``: layers from z = 0 up, each
        with its rows from the top down).
    iso : Number
        The iso-value.
    corner, spacing : optional
        Real coordinates: grid point (i, j, k) is at corner + (i·s_x, j·s_y, k·s_z).
    max_steps : int
        Refuse more tetrahedra than this.

    Examples
    --------
    The field x + 2y + 4z at iso 5/2: in T0 = (0, 1, 2, 6) the values are 0, 1, 3, 7, so
    vertices 2 and 3 are inside (case 12) and the quadrilateral gives two triangles.

    >>> from fractions import Fraction
    >>> s = marching_tetrahedra("2,3; 0,1 | 6,7; 4,5", iso=Fraction(5, 2)).steps[0]
    >>> s.bits, s.case, s.edges, s.triangles
    ('1100', 12, '0-2 0-6 1-2 1-6', 2)
    >>> s.p2
    (Fraction(5, 14), Fraction(5, 14), Fraction(5, 14))

    Placed with corner (6, 5, 0) and edges 5, 3, 2, that crossing on the main diagonal is at
    (6 + 5/14·5, 5 + 5/14·3, 0 + 5/14·2):

    >>> marching_tetrahedra("2,3; 0,1 | 6,7; 4,5", iso=Fraction(5, 2), corner=(6, 5, 0),
    ...                     spacing=(5, 3, 2)).steps[0].p2
    (Fraction(109, 14), Fraction(85, 14), Fraction(5, 7))
    """
    volume, iso = volume_param(values, iso)
    place = placement(3, corner, spacing)
    nx, ny, nz = volume.size
    check_length(6 * (nx - 1) * (ny - 1) * (nz - 1), max_steps)
    ctx = Tetrahedra(volume, iso, tuple((cell, t) for cell in cells(volume) for t in range(6)),
                     place)
    steps = unfold(tet_step, ctx, len(ctx.rows))
    crossings = crossings_table(
        "crossings", "Edge crossings (each segment once)", _KIND_COLUMN,
        [({"kind": SEGMENT_KINDS[sum(x != y for x, y in zip(c.p0, c.p1, strict=True))]}, c)
         for s in steps for c in (ctx.cross(s.k, a, b)
                                  for a, b in _positions(s.edges, TETRAHEDRA[s.tet]))], iso)
    all_faces = [f for s in steps for f in s.faces]
    notes = ["Case = Σ 2^i over the vertices i (path order) with v_i ≥ iso.",
             "t = (iso − v₀)/(v₁ − v₀) along each edge walked so every coordinate grows.",
             *place.notes()]
    if any(len(set(f)) < 3 for f in all_faces):
        notes.append("A degenerate triangle: a corner equals the iso-value.")
    points = [row["point"] for row in crossings.rows]
    return Trace.of(
        f"Marching tetrahedra on a {nx} × {ny} × {nz} grid at iso = {_STYLE.format(iso)}"
        f"{place.words()}",
        {"values": str(volume), "iso": iso, **place.params()},
        columns=columns(TetStep), steps=steps,
        result={"crossings": points, "cases": [s.case for s in steps],
                "triangles": all_faces, "pixels": [],
                "shapes": [*box_shapes(volume, iso, place),
                           *_triangle_shapes([(f, s.k) for s in steps for f in s.faces])]},
        tables=(grid_table(volume), crossings), notes=tuple(notes), context=ctx)


def _triangle_shapes(faces: Sequence[tuple[Triangle, int]]) -> list[dict[str, Any]]:
    """Each triangle in the cabinet view, shown from the row of its tetrahedron."""
    return [{"role": "result", "kind": "polygon", "points": [cabinet(p) for p in f],
             "name": "triangle", "step": row} for f, row in faces]
