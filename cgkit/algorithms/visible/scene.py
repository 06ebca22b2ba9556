"""What the image-space methods share: the surfaces of a scene, their planes and pixel grid.

Decisions stated once
    *Surfaces* are the scene's data, positional and in drawing order: S1,
    S2, … (``SURFACES``; the older ``--s1 --s2 --s3`` still read together, in that
    order).  Each is a planar polygon not seen edge-on.
    *Depth of a point* from the plane Ax + By + Cz + D = 0 (H&B):
    z = (−Ax − By − D)/C.
    *The grid* is every pixel within a margin of the projections' bounding
    box, at most a given number of pixels a side; it is printed from the top
    scan line down, as the methods visit it.

Glossary: S1, S2, … the surfaces; A, B, C, D a plane; z a depth.

Examples
--------
>>> SURFACES.parse("0,0,2 4,0,2 0,4,2 | 1,1,1 4,1,4 1,4,4")[1]
((1, 1, 1), (4, 1, 4), (1, 4, 4))
>>> SURFACES.shown((((0, 0, 2), (4, 0, 2), (0, 4, 2)), ((1, 1, 1), (4, 1, 4), (1, 4, 4))))
'S1 = (0, 0, 2), (4, 0, 2), (0, 4, 2); S2 = (1, 1, 1), (4, 1, 4), (1, 4, 4)'
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from fractions import Fraction
from typing import Annotated, Any

from cgkit.core.errors import ParamError
from cgkit.core.exact import Number, normalize
from cgkit.core.kinds import POLYGONS3
from cgkit.core.params import Arg
from cgkit.core.trace import Column, Constant, Table
from cgkit.maths.polygons import locate
from cgkit.maths.space import (
    PLANE_FORMULAS,
    Plane,
    Polygon3,
    plane_exprs,
    polygon3,
    projection,
    surface_planes,
)

MAX_SIDE = 24
"""Largest grid side in pixels of the depth buffer and the scan-line method (an exam grid is
about 8 × 8)."""
SUBSCRIPTS = "₀₁₂₃₄₅₆₇₈₉"
ROLES = ("original", "result", "viewport", "focus", "obstacle", "boundary")
"""The picture roles (colours) of S1, S2, …, repeating after six surfaces."""


def _shown(surfaces: Sequence[Sequence[Sequence[Number]]]) -> str:
    return "; ".join(f"S{i} = " + ", ".join("(" + ", ".join(str(c) for c in v) + ")"
                                            for v in s)
                     for i, s in enumerate(surfaces, 1))


SURFACES = POLYGONS3._replace(show=_shown)
"""The surfaces of a scene: 3-D polygons, one word each (or one word with ``|`` between)."""

Surfaces = Annotated[tuple[Polygon3, ...], SURFACES,
                     Arg("the surfaces S1 S2 … in drawing order, each 'X,Y,Z X,Y,Z X,Y,Z ...'",
                         ("--s1", "--s2", "--s3"), parts=True)]


def sub(i: int) -> str:
    """A surface number as a subscript: 2 → ₂ (12 → ₁₂)."""
    return "".join(SUBSCRIPTS[int(d)] for d in str(i))


def scene(given: Sequence[Sequence[Sequence[Number]]], convex: bool = False
          ) -> tuple[list[Polygon3], list[Plane]]:
    """The surfaces as exact polygons and their planes (refusing edge-on or, with
    ``convex``, non-convex projections)."""
    if not given:
        raise ParamError("SURFACES", "at least one surface 'X,Y,Z X,Y,Z X,Y,Z'", "nothing")
    surfaces = [polygon3(s) for s in given]
    return surfaces, surface_planes(surfaces, convex)


def depth_at(plane: Plane, x: Number, y: Number) -> Number:
    """z = (−Ax − By − D)/C, the plane equation solved for z (the direct method).

    Examples
    --------
    >>> depth_at((1, 2, 4, -8), 1, 1)
    Fraction(5, 4)
    """
    a, b, c, d = plane
    top = -a * x - b * y - d
    if type(top) is int and type(c) is int:
        # An integer pixel's depth, asked at every pixel: one exact division, not two
        # fractions made and reduced.
        whole, rest = divmod(top, c)
        return whole if rest == 0 else Fraction(top, c)
    return normalize(Fraction(top) / c)


def covered(flat: Sequence[tuple[Number, Number]], x: Number, y: Number) -> bool:
    """Is the point (x, y) inside the projection ``flat`` of a surface or on its boundary?

    The projection is the caller's, made once per surface, not once per pixel.
    """
    return locate((x, y), flat) != "outside"


def ceil(v: Number) -> int:
    """⌈v⌉ exactly."""
    return -((-Fraction(v)).__floor__())


def floor(v: Number) -> int:
    """⌊v⌋ exactly."""
    return Fraction(v).__floor__()


def pixel_box(points: Sequence[Sequence[Number]], most: int,
              margin: Number = 0) -> tuple[int, int, int, int]:
    """The pixels (x_min, y_min, x_max, y_max) within ``margin`` of the points' bounding box.

    Parameters
    ----------
    points : sequence of (x, y, ...)
        The vertices of every surface (only x and y are read).
    most : int
        Refuse (as ``SURFACES``) a box wider or higher than this many pixels.
    margin : Number
        How far outside the bounding box a pixel's samples reach.

    Examples
    --------
    >>> pixel_box([(0, 0, 1), (Fraction(7, 2), 2, 1)], 24)
    (0, 0, 3, 2)
    >>> pixel_box([(0, 0), (Fraction(7, 2), 2)], 24, Fraction(1, 4))
    (0, 0, 3, 2)
    """
    xs = [p[0] for p in points]
    ys = [p[1] for p in points]
    box = (ceil(min(xs) - margin), ceil(min(ys) - margin),
           floor(max(xs) + margin), floor(max(ys) + margin))
    w, h = box[2] - box[0] + 1, box[3] - box[1] + 1
    if w > most or h > most:
        raise ParamError("SURFACES", f"surfaces whose projections fit in {most}×{most} "
                         "pixels", f"{w}×{h}")
    return box


def plane_constants(surfaces: Sequence[Polygon3], planes: Sequence[Plane],
                    first: int = 1) -> list[Constant]:
    """A, B, C, D of every surface with H&B's formulas substituted (the polygon table);
    the surfaces are numbered from ``first``."""
    out = []
    for i, (s, plane) in enumerate(zip(surfaces, planes, strict=True), first):
        out += [Constant(f"{n}{i}", f"{n}{sub(i)}", f"{n}_{{{i}}}" if i > 9 else f"{n}_{i}",
                         f, v, e)
                for n, f, v, e in zip("ABCD", PLANE_FORMULAS, plane, plane_exprs(s), strict=True)]
    return out


def shapes(surfaces: Sequence[Polygon3]) -> list[dict[str, Any]]:
    """The projected surfaces for pictures, each in its own colour and named."""
    return [{"role": ROLES[(i - 1) % len(ROLES)], "kind": "polygon", "points": projection(s),
             "name": f"surface S{i}"} for i, s in enumerate(surfaces, 1)]


def grid_table(key: str, title: str, xs: range, ys: range, data: Sequence[Sequence[Any]],
               kind: str = "number") -> Table:
    """A buffer as a table: a row per scan line (``ys``, top first), a column per x."""
    cols = (Column("y", "y", "y"), *(Column(f"x{x}", f"x = {x}", f"x = {x}", kind) for x in xs))
    return Table(key, title, cols,
                 tuple({"y": y, **{f"x{x}": v for x, v in zip(xs, r, strict=True)}}
                       for y, r in zip(ys, data, strict=True)))


def pixel_rows(pixels: Iterable[tuple[int, int]],
               marks: Iterable[tuple[tuple[int, int], int]]) -> list[int | None]:
    """``pixel_steps`` for ``pixels`` in their own order: each one's first row in ``marks``.

    The rule of :func:`cgkit.views.scene.pixel_rows`, written here because importing that
    view module would create its picture record on every run of these methods.

    Examples
    --------
    >>> pixel_rows([(1, 0), (0, 0)], [((0, 0), 0), ((1, 0), 2), ((0, 0), 3)])
    [2, 0]
    """
    first: dict[tuple[int, int], int] = {}
    for pixel, row in marks:
        first.setdefault(pixel, row)
    return [first.get(p) for p in pixels]
