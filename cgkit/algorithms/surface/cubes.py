"""Marching cubes: per grid cell the 8 corner values, the case index, the crossed edges and
the crossing points, exactly.

Decisions stated once
    *Grid.*  Values are typed layer by layer, ``"z = 0 layer | z = 1 layer | ..."``,
    each layer as marching squares types its grid (``"v,v; v,v"``, rows from the
    top down, as the grid table prints them); the **first layer is z = 0**, so
    ``layers[z][y][x]`` sits at the grid point (x, y, z)
    (:mod:`cgkit.algorithms.surface.grids`).  2 to 6 values each way.  Cells are
    named by their corner 0 (lowest x, y, z) and visited x fastest, then y, then z.
    *Corner numbering* (Paul Bourke's, "Polygonising a scalar field", 1994, whose
    tables most course notes copy): corner c sits at the cell's corner 0
    plus :data:`CORNERS` [c]: 0 (0,0,0), 1 (1,0,0), 2 (1,1,0), 3 (0,1,0) -- the
    face z = 0 counter-clockwise seen from above -- and 4 to 7 the same above
    them at z = 1.  Edges (Bourke's): e0 0–1, e1 1–2, e2 2–3, e3 3–0, e4 4–5,
    e5 5–6, e6 6–7, e7 7–4, e8 0–4, e9 1–5, e10 2–6, e11 3–7.
    *Case index* = Σ 2^c over the corners c whose value is **≥ iso** (inside, as
    in marching squares); the bits are printed v7 … v0 so they read as the binary
    number.  Bourke's ``cubeindex`` sets the bit when the value is < iso: his
    index is 255 − ours, and his ``edgeTable`` entry for it is our set of crossed
    edges.
    *Crossings.*  An edge is crossed when its corners' bits differ.  Every grid
    edge is walked in +x, +y or +z, from v₀ to v₁, so t = (iso − v₀)/(v₁ − v₀)
    and the point P₀ + t(P₁ − P₀) are the same in every cell sharing it (exact
    fractions); a shared edge is listed once, in the cell that meets it first.
    A corner equal to iso gives t = 0 or 1: the surface passes through it.
    *Triangles are not listed*: joining the crossings is a lookup in a 256-case
    table, not a hand method, and the published tables differ in the ambiguous
    cases (Lorensen & Cline's, Bourke's, Lewiner's in scikit-image); every one of
    them has exactly these crossing points as its vertices.
    *Rows.*  A row works out the bits from the corner values, the case from the
    bits and the crossed edges from the bits: a slip is carried into the cells
    after it.
    *Picture*: the grid's box, the inside corners (blue) and the crossings (red)
    in the cabinet view of ``catmull-clark``.

Glossary: (x, y, z) a cell's corner 0; c a corner number 0–7; v_c its value; e
an edge number 0–11; iso the iso-value; t the interpolation parameter along an
edge walked from P₀ (value v₀) to P₁ (value v₁).

Examples
--------
One cell, only corner 0 inside: case 1, the three edges at corner 0.

>>> t = marching_cubes("3,0; 9,1 | 0,0; 0,0", iso=4)
>>> s = t.steps[0]
>>> s.corners, s.bits, s.case, s.edges
((9, 1, 0, 3, 0, 0, 0, 0), '00000001', 1, '0 3 8')
>>> s.points
((Fraction(5, 8), 0, 0), (0, Fraction(5, 6), 0), (0, 0, Fraction(5, 9)))
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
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
from cgkit.algorithms.surface.slips import CUBES
from cgkit.algorithms.surface.view import cabinet
from cgkit.algorithms.surface.volumes import (
    CORNERS,
    EDGES,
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

_STYLE = NumberStyle("fractions")


@dataclass(frozen=True, slots=True)
class CubeStep:
    """One cell: corner values v0 … v7, bits v7 … v0, case, crossed edges and their crossings."""

    k: int = column("k")
    cell: Point3 = column("cell (x, y, z)", r"\text{cell}\ (x, y, z)", kind="point",
                          aliases=("cell", "(x,y,z)", "cell(x,y,z)", "corner0"),
                          meaning="the cell, named by its corner 0 (lowest x, y, z)")
    corners: tuple[Number, ...] = column("v0 … v7", r"v_0 \ldots v_7", kind="point", given=True,
                                         meaning="the values at corners 0 to 7 (Bourke's "
                                                 "numbering)")
    bits: str = column("bits v7 … v0", r"\text{bits}\ v_7 \ldots v_0", kind="text",
                       aliases=("bits", "bitsv7…v0", "binary", "cubeindexbits"),
                       meaning="the corners' bits v7 … v0: 1 where the value ≥ iso")
    case: int = column("case", r"\text{case}", aliases=("case", "index", "cubeindex"),
                       meaning="the case index Σ 2^c over the corners c with v_c ≥ iso")
    edges: str | None = column("edges crossed", r"\text{edges crossed}", kind="text",
                               aliases=("edges", "edgescrossed", "crossed", "edgetable"),
                               meaning="the edges e0 … e11 whose two bits differ")
    points: tuple[Point3, ...] = field(kw_only=True)  # not a column: the crossings in full


class Cubes(NamedTuple):
    """Marching cubes' context: the grid, the iso-value and the cells in table order."""

    volume: Volume
    iso: Number
    cells: tuple[Point3, ...]
    place: Placement = UNIT

    def cross(self, cell: Point3, e: int) -> Crossing[Point3]:
        """The crossing on edge e of a cell, walked in +x, +y or +z (from the corner nearer 0),
        between the edge's real corners."""
        a, b = sorted(EDGES[e], key=lambda c: sum(CORNERS[c]))
        p0, p1 = corner(cell, a), corner(cell, b)
        return crossing(self.place.at(p0), self.place.at(p1), self.volume.at(p0),
                        self.volume.at(p1), self.iso)


def cube_step(ctx: Cubes, prev: CubeStep | None, k: int, work: Work) -> CubeStep:
    """Row k: the bits v7 … v0 from the corner values, the case from the bits, the crossed
    edges from the bits (and their crossing points).

    Examples
    --------
    >>> from cgkit.algorithms.surface.grids import parse_volume
    >>> from cgkit.core.steps import PLAIN
    >>> cube_step(Cubes(parse_volume("3,0; 9,1 | 0,0; 0,0"), 4, ((0, 0, 0),)), None, 0,
    ...           PLAIN).edges
    '0 3 8'
    """
    here = ctx.cells[k]
    values = tuple(ctx.volume.at(corner(here, c)) for c in range(8))
    cell = work("cell", lambda: here)
    bits = work("bits", lambda: "".join("1" if inside(values[c], ctx.iso) else "0"
                                        for c in reversed(range(8))))
    case = work("case", lambda: int(bits, 2))
    up = [b == "1" for b in reversed(bits)]  # up[c]: corner c's bit, as the row wrote it
    edges = work("edges", lambda: " ".join(str(e) for e, (a, b) in enumerate(EDGES)
                                           if up[a] != up[b]) or None)
    points = tuple(ctx.cross(here, int(e)).point for e in (edges or "").split())
    return CubeStep(k, cell, values, bits, case, edges, points=points)


def _notes(crossings: Sequence[Mapping[str, Any]], place: Placement) -> tuple[str, ...]:
    """The case rule, the interpolation, the placement and a crossing at a corner."""
    notes = ["Case = Σ 2^c over the corners c with v_c ≥ iso; Bourke's cubeindex is 255 − case.",
             "t = (iso − v₀)/(v₁ − v₀) along each edge walked in +x, +y or +z.",
             *place.notes()]
    if any(row["t"] in (0, 1) for row in crossings):
        notes.append("A crossing with t = 0 or 1: a corner equals the iso-value.")
    return tuple(notes)


_FIRST_COLUMNS = (Column("cell", "first cell", r"\text{first cell}", "point"),
                  Column("e", "e", "e"))


@algorithm("surface", "marching-cubes", "Marching cubes",
           summary="Marching cubes: each cell's corner values v0 … v7 (Bourke's numbering), case "
                   "= Σ 2^c over corners ≥ iso, the crossed edges e0 … e11 and the crossings "
                   "t = (iso − v₀)/(v₁ − v₀).",
           example="'3,0; 9,1 | 0,0; 0,0' --iso 4", step=cube_step,
           pictures=FIGURE | ANIMATED,
           slips=CUBES)
def marching_cubes(values: Values, *, iso: Annotated[Real, Arg("the iso-value")],
                   corner: Corner = None, spacing: Spacing = None,
                   max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Marching cubes on ``values`` at ``iso``: one row per cell, a table of the crossings.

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
        Refuse more cells than this.

    Examples
    --------
    The field x + 2y + 4z on one cell at iso 5/2: corners 2, 4, 5, 6, 7 are inside, so
    case 4 + 16 + 32 + 64 + 128 = 244 (Bourke's 11, whose edgeTable entry is 0xb06).

    >>> from fractions import Fraction
    >>> s = marching_cubes("2,3; 0,1 | 6,7; 4,5", iso=Fraction(5, 2)).steps[0]
    >>> s.bits, s.case, s.edges
    ('11110100', 244, '1 2 8 9 11')
    >>> s.points[0]
    (1, Fraction(3, 4), 0)

    Placed with corner (6, 5, 0) and edges 5, 3, 2, (1, 3/4, 0) is at (6 + 5, 5 + 3/4·3, 0):

    >>> marching_cubes("2,3; 0,1 | 6,7; 4,5", iso=Fraction(5, 2), corner=(6, 5, 0),
    ...                spacing=(5, 3, 2)).steps[0].points[0]
    (11, Fraction(29, 4), 0)
    """
    volume, iso = volume_param(values, iso)
    place = placement(3, corner, spacing)
    nx, ny, nz = volume.size
    check_length((nx - 1) * (ny - 1) * (nz - 1), max_steps)
    ctx = Cubes(volume, iso, tuple(cells(volume)), place)
    steps = unfold(cube_step, ctx, len(ctx.cells))
    crossings = crossings_table(
        "crossings", "Edge crossings (each grid edge once)", _FIRST_COLUMNS,
        [({"cell": s.cell, "e": int(e)}, ctx.cross(s.cell, int(e)))
         for s in steps for e in (s.edges or "").split()], iso)
    notes = _notes(crossings.rows, place)
    points = [row["point"] for row in crossings.rows]
    return Trace.of(
        f"Marching cubes on a {nx} × {ny} × {nz} grid at iso = {_STYLE.format(iso)}"
        f"{place.words()}",
        {"values": str(volume), "iso": iso, **place.params()},
        columns=columns(CubeStep), steps=steps,
        result={"crossings": points, "cases": [s.case for s in steps], "pixels": [],
                "shapes": [*box_shapes(volume, iso, place),
                           {"role": "result", "kind": "point", "name": "crossing",
                            "points": [cabinet(p) for p in points],
                            "step": max(0, len(steps) - 1)}],
                "marks": [{"role": "result", "kind": "point", "name": "crossing", "step": s.k,
                           "points": [cabinet(p) for p in s.points]} for s in steps]},
        tables=(grid_table(volume), crossings), notes=notes, context=ctx)
