"""The 3-D grid marching cubes and marching tetrahedra share: its argument, cells and box.

Apart from :mod:`cgkit.algorithms.surface.cubes` so that marching tetrahedra
uses the grid's cells without creating marching cubes' records on every run.

Examples
--------
>>> corner((1, 0, 0), 6), list(cells(parse_volume("3,0; 9,1 | 0,0; 0,0")))
((2, 1, 1), [(0, 0, 0)])
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Annotated, Any

from cgkit.algorithms.surface.grids import (
    VOLUME,
    Placement,
    Point3,
    Volume,
    inside,
    parse_volume,
    values_param,
)
from cgkit.algorithms.surface.view import cabinet
from cgkit.core.exact import Number
from cgkit.core.kinds import POINT3
from cgkit.core.params import Arg

CORNERS: tuple[tuple[int, int, int], ...] = (
    (0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1))
EDGES: tuple[tuple[int, int], ...] = (
    (0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4),
    (0, 4), (1, 5), (2, 6), (3, 7))

Values = Annotated[Volume | str, VOLUME,
                   Arg("the grid: layers from z = 0 up, each with its rows from the top down, "
                       "'V,V; V,V | V,V; V,V'")]
"""The 3-D grid as marching cubes and tetrahedra take it."""


Corner = Annotated[Point3 | None, POINT3,
                   Arg("where grid point (0, 0, 0) is, X,Y,Z (default 0,0,0)")]
UNIT = Placement((0, 0, 0), (1, 1, 1))
"""The unit integer grid."""


def volume_param(values: Volume | str, iso: Number | None) -> tuple[Volume, Number]:
    """The grid and iso-value of a run, or the one-line error naming the bad one."""
    return values_param(values, iso, Volume, parse_volume, VOLUME)


def cells(volume: Volume) -> Iterator[Point3]:
    """Every cell's corner 0, x fastest, then y, then z."""
    nx, ny, nz = volume.size
    for z in range(nz - 1):
        for y in range(ny - 1):
            for x in range(nx - 1):
                yield x, y, z


def corner(cell: Point3, c: int) -> Point3:
    """The grid point of corner c of the cell."""
    dx, dy, dz = CORNERS[c]
    return cell[0] + dx, cell[1] + dy, cell[2] + dz


def box_shapes(volume: Volume, iso: Number,
               place: Placement = UNIT) -> list[dict[str, Any]]:
    """The grid's box (grey) and its inside corners (blue) in the cabinet view."""
    nx, ny, nz = volume.size
    far = (nx - 1, ny - 1, nz - 1)
    ends = [place.at(tuple(d * s for d, s in zip(CORNERS[c], far, strict=True)))
            for c in range(8)]
    up = [cabinet(place.at((x, y, z))) for z in range(nz) for y in range(ny) for x in range(nx)
          if inside(volume.at((x, y, z)), iso)]
    return [*({"role": "window", "kind": "segment", "points": [cabinet(ends[a]), cabinet(ends[b])]}
              for a, b in EDGES),
            {"role": "original", "kind": "point", "points": up}]
