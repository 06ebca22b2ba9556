"""de Casteljau's construction: the triangle of points, row by row, and the two halves.

The ``curve decasteljau`` command (declared in :mod:`cgkit.algorithms.curve.bezier`)
works here: level 0 is the control points, P_i^(r) = (1 − t)·P_i^(r−1) + t·P_{i+1}^(r−1),
and the last level the point C(t).  It is a module of its own so that ``curve bezier``,
which has no de Casteljau rows, need not build their record.

Examples
--------
>>> from fractions import Fraction
>>> tri, rows = triangle(((0, 0), (3, 6)), Fraction(1, 3))
>>> [r.point for r in rows], tri.levels[-1]
([(0, 0), (3, 6), (1, 2)], ((1, 2),))
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

from cgkit.algorithms.curve.bernstein import power_form
from cgkit.algorithms.curve.poly import Vec, lerp, polyline, shapes
from cgkit.core.exact import Number, spell_number
from cgkit.core.records import column
from cgkit.core.steps import PLAIN, Work
from cgkit.core.trace import Column, Table


@dataclass(frozen=True, slots=True)
class CasteljauStep:
    """One point of de Casteljau's triangle: level r, index i, from left and right."""

    k: int = column("k")
    level: int = column("r", aliases=("level", "r"), meaning="the level r of the triangle")
    i: int = column("i", aliases=("index", "j"), meaning="the index i within the level")
    left: Vec | None = column("P_i^(r−1)", "P_i^{(r-1)}", kind="point",
                              aliases=("pi(r-1)", "left"),
                              meaning="the point P_i^(r−1) of the level below")
    right: Vec | None = column("P_{i+1}^(r−1)", "P_{i+1}^{(r-1)}", kind="point",
                               aliases=("pi+1(r-1)", "right"),
                               meaning="the point P_{i+1}^(r−1) of the level below")
    point: Vec = column("P_i^(r)", "P_i^{(r)}", kind="point",
                        aliases=("pi(r)", "point"),
                        meaning="the level-r point (1 − t)·P_i^(r−1) + t·P_{i+1}^(r−1)")


class Triangle(NamedTuple):
    """de Casteljau's context: the control points, t, and the levels the rows have built.

    ``levels[r]`` are the points of level r as the table works them out
    (level 0: the control points); a level-r row reads level r − 1 there.
    """

    points: tuple[Vec, ...]
    t: Number
    levels: tuple[tuple[Vec, ...], ...] = ()

    def place(self, k: int) -> tuple[int, int]:
        """Row k's level r and index i (level r has n + 1 − r points)."""
        r, size = 0, len(self.points)
        while k >= size:
            k, r, size = k - size, r + 1, size - 1
        return r, k


def casteljau_step(tri: Triangle, prev: CasteljauStep | None, k: int,
                   work: Work) -> CasteljauStep:
    """Row k: P_i^(r) = (1 − t)·P_i^(r−1) + t·P_{i+1}^(r−1), the two points from level r − 1.

    Level 0 rows are the control points themselves.

    Examples
    --------
    >>> from fractions import Fraction
    >>> tri = Triangle(((0, 0), (3, 6)), Fraction(1, 3), (((0, 0), (3, 6)),))
    >>> casteljau_step(tri, None, 2, PLAIN)
    CasteljauStep(k=2, level=1, i=0, left=(0, 0), right=(3, 6), point=(1, 2))
    """
    r, i = tri.place(k)
    level = work("level", lambda: r)
    index = work("i", lambda: i)
    if r == 0:
        left = work("left", lambda: None)
        right = work("right", lambda: None)
        point = work("point", lambda: tri.points[i])
        return CasteljauStep(k, level, index, left, right, point)
    left = work("left", lambda: tri.levels[r - 1][i])
    right = work("right", lambda: tri.levels[r - 1][i + 1])
    point = work("point", lambda: lerp(left, right, tri.t))
    return CasteljauStep(k, level, index, left, right, point)


def triangle(pts: tuple[Vec, ...], t: Number) -> tuple[Triangle, tuple[CasteljauStep, ...]]:
    """The table level by level: each level's rows, then its points for the level above."""
    tri = Triangle(pts, t)
    rows: list[CasteljauStep] = []
    while len(tri.levels) < len(pts):
        first = len(rows)
        for _ in range(len(pts) - len(tri.levels)):
            rows.append(casteljau_step(tri, rows[-1] if rows else None, len(rows), PLAIN))
        tri = tri._replace(levels=(*tri.levels, tuple(s.point for s in rows[first:])))
    return tri, tuple(rows)


def casteljau_shapes(tri: Triangle, steps: Sequence[CasteljauStep]) -> list[dict[str, Any]]:
    """The control polygon, the curve, C(t) and each construction segment from its row."""
    c = tri.levels[-1][0]
    picture = shapes(tri.points, polyline(power_form(tri.points), 0, 1, 24), [c])
    picture[-1] |= {"step": len(steps) - 1, "labels": [f"C({spell_number(tri.t)})"]}
    # A construction segment appears with the row of its second point.
    row_of = {(s.level, s.i): s.k for s in steps}
    picture += [{"role": "window", "kind": "segment", "points": [a, b],
                 "step": row_of[r, i + 1], "name": "construction"}
                for r, lv in enumerate(tri.levels[1:-1], 1)
                for i, (a, b) in enumerate(itertools.pairwise(lv))]
    return picture


def halves(tri: Triangle) -> tuple[Table, Table]:
    tt = spell_number(tri.t)
    left = [lv[0] for lv in tri.levels]
    right = [lv[-1] for lv in reversed(tri.levels)]
    sub_columns = (Column("j", "j", "j"), Column("point", "control point", r"\text{control point}",
                                                  "point"))
    return (Table("left", f"Control points of the curve on [0, {tt}] (left edge P_0^(0) … "
                  "P_0^(n))", sub_columns,
                  tuple({"j": j, "point": p} for j, p in enumerate(left))),
            Table("right", f"Control points of the curve on [{tt}, 1] (right edge P_0^(n) … "
                  "P_n^(0))", sub_columns,
                  tuple({"j": j, "point": p} for j, p in enumerate(right))))
