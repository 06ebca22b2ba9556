"""Scalar grids as they are typed and printed, and where an iso-value crosses their edges.

What marching squares, cubes and tetrahedra share.

Decisions stated once
    *Reading order.*  A grid is typed as it is printed: rows from the top
    down, separated by ``;``, entries by spaces or commas, so
    ``"1,2; 3,4"`` has 1, 2 on top (y = 1) and 3, 4 at y = 0; value
    ``rows[y][x]`` sits at the grid point (x, y), y up.  A 3-D grid is its
    layers from z = 0 up, separated by ``|``, each typed like a 2-D grid.
    The canonical word a trace records spells the grid back the same way.
    *Bounds.*  2 to :data:`MAX_SIDE` values each way (2-D), 2 to
    :data:`MAX_VOLUME_SIDE` (3-D: at most 125 cells, 750 tetrahedra).
    *Crossings.*  An edge from P₀ (value v₀) to P₁ (value v₁) meets iso at
    t = (iso − v₀)/(v₁ − v₀), the point P₀ + t·(P₁ − P₀), exactly.
    *Real coordinates* (:class:`Placement`).  Grid point (i, j[, k]) stands
    at corner + (i·s_x, j·s_y[, k·s_z]): ``--corner`` is where grid point 0
    is (a question's "a cell corner at (6, 5)") and ``--spacing`` the cell's
    edge lengths (one number for all axes, or one per axis; ``--edge`` is
    accepted too).  P₀ and P₁ are placed first, so the crossing is the hand
    method's interpolation between real corners; t does not change.  The
    default (corner 0, spacing 1) is the unit integer grid.

Glossary: (x, y[, z]) a grid point; v₀, v₁ the values at a segment's ends;
t the interpolation parameter; iso the iso-value.

Examples
--------
>>> g = parse_grid("1,2; 3,4")
>>> g.at(0, 1), g.at(0, 0), str(g)
(1, 3, '1,2; 3,4')
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated, Any, Generic, NamedTuple, TypeVar, cast

from cgkit.core.errors import ParamError
from cgkit.core.exact import Number, NumberStyle, normalize, parse_number
from cgkit.core.kinds import NUMBER, NUMBERS, Kind
from cgkit.core.params import Arg
from cgkit.core.trace import Column, Expr, Table

Point3 = tuple[Number, Number, Number]

MAX_SIDE = 20
"""Most values a 2-D grid has each way."""
MAX_VOLUME_SIDE = 6
"""Most values a 3-D grid has each way: 125 cells, 750 tetrahedra."""

_STYLE = NumberStyle("fractions")


@dataclass(frozen=True, slots=True)
class Grid:
    """Scalar values ``rows[y][x]`` at the grid points (x, y); row 0 is the bottom."""

    rows: tuple[tuple[Number, ...], ...]

    def __str__(self) -> str:
        """The word that parses back to this grid, top row first (``1,2; 3,4``)."""
        return "; ".join(",".join(_STYLE.format(v) for v in row) for row in reversed(self.rows))

    def at(self, x: int, y: int) -> Number:
        """The value at the grid point (x, y)."""
        return self.rows[y][x]


def parse_grid(text: str) -> Grid:
    """``"v,v,v; v,v,v"``: rows from the top down, at least 2 × 2, rows of equal length.

    Examples
    --------
    The top row 0, 1 is y = 1; the last row typed is y = 0:

    >>> g = parse_grid("0,1; 2 3/2")
    >>> g.rows, g.at(0, 1), str(g)
    (((2, Fraction(3, 2)), (0, 1)), 0, '0,1; 2,3/2')
    """
    rows = tuple(tuple(parse_number(v) for v in re.split(r"[\s,]+", r.strip()))
                 for r in reversed(text.strip().split(";")))
    if not (2 <= len(rows) <= MAX_SIDE and 2 <= len(rows[0]) <= MAX_SIDE
            and all(len(r) == len(rows[0]) for r in rows)):
        raise ValueError(text)
    return Grid(rows)


GRID = Kind("grid", "'V,V,V; V,V,V; ...'",
            f"a grid of values 'V,V,V; V,V,V' (top row first, 2 to {MAX_SIDE} each way)",
            lambda text: str(parse_grid(text)), matrix=True)  # the canonical word: JSON-ready


@dataclass(frozen=True, slots=True)
class Volume:
    """Scalar values at the grid points: ``layers[z]`` is the z layer (a :class:`Grid`)."""

    layers: tuple[Grid, ...]

    def __str__(self) -> str:
        """The word that parses back to this grid (``3,4; 1,2 | 7,8; 5,6``)."""
        return " | ".join(str(layer) for layer in self.layers)

    @property
    def size(self) -> tuple[int, int, int]:
        """(nx, ny, nz): the number of values along x, y and z."""
        rows = self.layers[0].rows
        return len(rows[0]), len(rows), len(self.layers)

    def at(self, p: Point3) -> Number:
        """The value at the grid point p = (x, y, z)."""
        x, y, z = p
        return self.layers[int(z)].at(int(x), int(y))


def parse_volume(text: str) -> Volume:
    """``"v,v; v,v | v,v; v,v"``: layers from z = 0 up, each with its rows from the top down.

    Examples
    --------
    >>> v = parse_volume("2,3; 0,1 | 6,7; 4,5")
    >>> v.size, v.at((1, 1, 0)), v.at((0, 1, 1)), v.at((0, 0, 0))
    ((2, 2, 2), 3, 6, 0)
    """
    layers = tuple(parse_grid(layer) for layer in text.split("|"))
    shape = (len(layers[0].rows), len(layers[0].rows[0]))
    if not (2 <= len(layers) <= MAX_VOLUME_SIDE and max(shape) <= MAX_VOLUME_SIDE
            and all((len(g.rows), len(g.rows[0])) == shape for g in layers)):
        raise ValueError(text)
    return Volume(layers)


VOLUME = Kind("volume", "'V,V; V,V | V,V; V,V'",
              "a 3-D grid 'V,V; V,V | V,V; V,V' (layers from z = 0 up, each top row first; "
              f"2 to {MAX_VOLUME_SIDE} values each way)",
              lambda text: str(parse_volume(text)), matrix=True)  # the canonical word: JSON-ready

F = TypeVar("F")


def values_param(values: F | str, iso: Number | None, field: type[F],
                 parse: Callable[[str], F], kind: Kind) -> tuple[F, Number]:
    """The grid (a ``field``, or its word read by ``parse``) and iso-value of a run.

    Raises the one-line error naming ``VALUES`` (expecting ``kind``) or ``--iso``.

    Examples
    --------
    >>> values_param("0,1; 2,3", 1, Grid, parse_grid, GRID)
    (Grid(rows=((2, 3), (0, 1))), 1)
    """
    if isinstance(values, field):
        grid = values
    else:
        try:
            grid = parse(values)  # type: ignore[arg-type]
        except (ValueError, ArithmeticError):
            raise ParamError("VALUES", kind.expected, values) from None
    if iso is None:
        raise ParamError("--iso", NUMBER.expected, "nothing")
    return grid, iso


def inside(value: Number, iso: Number) -> bool:
    """Is a grid value inside the surface (its bit 1)?  ``value ≥ iso``: the field is high."""
    return value >= iso


def grid_table(volume: Volume) -> Table:
    """The values, layer z = 0 first, each layer's top row printed first (y up)."""
    nx, ny, nz = volume.size
    columns = (Column("z", "z", "z"), Column("y", "y", "y"),
               *(Column(f"x{x}", f"x = {x}", f"x = {x}") for x in range(nx)))
    rows = tuple({"z": z, "y": y, **{f"x{x}": volume.at((x, y, z)) for x in range(nx)}}
                 for z in range(nz) for y in reversed(range(ny)))
    return Table("grid", "The grid (layer z = 0 first, each layer's top row first)", columns,
                 rows)


P = TypeVar("P", bound=tuple[Number, ...])


class Placement(NamedTuple):
    """Where the grid stands: grid point p is at ``corner + p·spacing``, axis by axis.

    Examples
    --------
    A cell with its corner at (6, 5) and edges 5 by 3:

    >>> Placement((6, 5), (5, 3)).at((1, Fraction(1, 2)))
    (11, Fraction(13, 2))
    """

    corner: tuple[Number, ...]
    spacing: tuple[Number, ...]

    def at(self, p: P) -> P:
        """The real position of grid point p."""
        return cast(P, tuple(normalize(c + s * x)
                             for c, s, x in zip(self.corner, self.spacing, p, strict=True)))

    @property
    def unit(self) -> bool:
        """Is this the unit integer grid (corner 0, spacing 1)?"""
        return all(c == 0 for c in self.corner) and all(s == 1 for s in self.spacing)

    def params(self) -> dict[str, tuple[Number, ...]]:
        """What a trace records of it: nothing for the unit grid."""
        return {} if self.unit else {"corner": self.corner, "spacing": self.spacing}

    def notes(self) -> tuple[str, ...]:
        """How grid points are placed (``(i, j) is at (6 + 5i, 5 + 3j)``), if not the unit grid."""
        if self.unit:
            return ()
        names = "ijk"[:len(self.corner)]
        terms = ", ".join(f"{_STYLE.format(c)} + {_STYLE.format(d)}{n}"
                          for c, d, n in zip(self.corner, self.spacing, names, strict=True))
        return (f"Real coordinates: grid point ({', '.join(names)}) is at ({terms}); "
                "crossings are interpolated between the real corners.",)

    def words(self) -> str:
        """``, corner (6, 5), spacing (5, 3)`` for a title (empty for the unit grid)."""
        if self.unit:
            return ""
        show = ", ".join
        return (f", corner ({show(map(_STYLE.format, self.corner))}), spacing "
                f"({show(map(_STYLE.format, self.spacing))})")


Spacing = Annotated[tuple[Number, ...] | None, NUMBERS,
                    Arg("the cells' edge lengths: S, or one per axis (default 1)", ("--edge",))]
"""``--spacing``: how far apart the grid points are (marching squares and cubes)."""


def _numbers(name: str, value: Sequence[Number] | str | None) -> Sequence[Number] | None:
    """A Python caller's text (``"6,5"``) read as the command line reads it."""
    if not isinstance(value, str):
        return value
    try:
        return tuple(parse_number(v) for v in re.split(r"[\s,]+", value.strip()))
    except (ValueError, ArithmeticError):
        raise ParamError(name, "numbers such as 6,5", value) from None


def placement(dims: int, corner: Sequence[Number] | str | None,
              spacing: Sequence[Number] | str | None) -> Placement:
    """The checked placement of a ``dims``-D grid (ParamError naming ``--corner``/``--spacing``).

    Examples
    --------
    >>> placement(3, (1, 2, 3), (2,))
    Placement(corner=(1, 2, 3), spacing=(2, 2, 2))
    >>> placement(2, None, None).unit, placement(2, "6,5", "5").spacing
    (True, (5, 5))
    """
    corner, spacing = _numbers("--corner", corner), _numbers("--spacing", spacing)
    at: tuple[Number, ...] = (0,) * dims if corner is None else tuple(corner)
    if len(at) != dims:
        raise ParamError("--corner", f"the grid's corner as {dims} numbers",
                         ",".join(map(str, at)))
    step: tuple[Number, ...] = (1,) if spacing is None else tuple(spacing)
    if len(step) not in (1, dims) or not all(v > 0 for v in step):
        raise ParamError("--spacing", f"positive edge lengths: one, or {dims} (one per axis)",
                         ",".join(map(str, step)))
    return Placement(at, step * dims if len(step) == 1 else step)


class Crossing(NamedTuple, Generic[P]):
    """Where the iso-line (or surface) crosses one segment, walked from P₀ (value v₀) to P₁ (v₁).

    The points are those of the grid: (x, y) in marching squares, (x, y, z) in marching
    cubes and tetrahedra.
    """

    p0: P
    p1: P
    v0: Number
    v1: Number
    t: Number
    point: P


def crossing(p0: P, p1: P, v0: Number, v1: Number, iso: Number) -> Crossing[P]:
    """Linear interpolation along a segment: t = (iso − v₀)/(v₁ − v₀).

    Examples
    --------
    >>> crossing((0, 0), (1, 0), 1, 9, 5).point
    (Fraction(1, 2), 0)
    >>> crossing((0, 0, 0), (0, 0, 1), 9, 0, 4).point
    (0, 0, Fraction(5, 9))
    """
    t = Fraction(iso - v0) / (v1 - v0)
    point = tuple(normalize(a + t * (b - a)) for a, b in zip(p0, p1, strict=True))
    return Crossing(p0, p1, v0, v1, normalize(t), cast(P, point))


def crossing_row(c: Crossing[Any], iso: Number) -> dict[str, Any]:
    """A row of a crossings table: the segment, v₀, v₁, the substituted t, t and the point.

    Examples
    --------
    >>> row = crossing_row(crossing((0, 0), (1, 0), 1, 9, 5), 5)
    >>> row["formula"].bindings, row["t"], row["point"]
    ((('iso', 5), ('v0', 1), ('v1', 9)), Fraction(1, 2), (Fraction(1, 2), 0))
    """
    return {"edge": (c.p0, c.p1), "v0": c.v0, "v1": c.v1,
            "formula": Expr("({iso} − {v0}) / ({v1} − {v0})",
                            (("iso", iso), ("v0", c.v0), ("v1", c.v1))),
            "t": c.t, "point": c.point}


CROSS_COLUMNS = (
    Column("edge", "edge P₀ → P₁", r"P_0 \to P_1", "point"),
    Column("v0", "v₀", "v_0"), Column("v1", "v₁", "v_1"),
    Column("formula", "t = (iso − v₀)/(v₁ − v₀)", r"t = (\mathit{iso} - v_0)/(v_1 - v_0)", "expr"),
    Column("t", "t", "t"),
    Column("point", "crossing", r"\text{crossing}", "point"),
)
"""The columns of a crossings table (:func:`crossing_row`)."""


def crossings_table(key: str, title: str, first: tuple[Column, ...],
                    rows: list[tuple[dict[str, Any], Crossing[Any]]], iso: Number) -> Table:
    """Each segment's crossing once, in the order the table first meets it.

    ``rows`` pairs each crossing with the cells of ``first`` columns that say
    where it was met; a crossing already listed is skipped.
    """
    seen: dict[tuple[Any, Any], dict[str, Any]] = {}
    for where, c in rows:
        seen.setdefault((c.p0, c.p1), {**where, **crossing_row(c, iso)})
    return Table(key, title, first + CROSS_COLUMNS, tuple(seen.values()))
