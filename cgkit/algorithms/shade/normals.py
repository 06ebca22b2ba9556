"""Phong shading's step table: the normal at a, at b and across the span at p.

Examples
--------
>>> from fractions import Fraction
>>> tr.edge_value((0, 0, 1), (0, 0, 3), 0, 10, 5)
(0, 0, 2)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, NamedTuple

from cgkit.core.exact import Number
from cgkit.core.records import column
from cgkit.core.steps import Work
from cgkit.maths import triangles as tr
from cgkit.maths import vectors as v


@dataclass(frozen=True, slots=True)
class NormalStep:
    """One interpolated normal: at crossing a, crossing b or the point p."""

    k: int = column("k")
    at: str = column("at", r"\text{at}", kind="text", aliases=("where", "point"),
                     meaning="where the normal is: a, b or p")
    edge: str = column("edge", r"\text{edge}", kind="text", aliases=("along",),
                       meaning="the edge (or the span) it is interpolated along")
    x: Number = column("x", meaning="its x on the scan line")
    N: v.Vec = column("N", kind="point", aliases=("normal", "n"),
                      meaning="the interpolated normal")


class Normals3(NamedTuple):
    """Phong shading's context: the triangle, its vertex normals, the crossings, the point."""

    triangle: tuple[tr.Point, ...]
    normals: tuple[v.Vec, ...]
    a: tr.Crossing
    b: tr.Crossing
    point: tr.Point

    def down(self, c: tr.Crossing) -> v.Vec:
        """The normal at crossing c, interpolated down its edge."""
        t, n = self.triangle, self.normals
        down: v.Vec = tr.edge_value(n[c.i - 1], n[c.j - 1], t[c.i - 1][1], t[c.j - 1][1],
                                    self.point[1])
        return down


def phong_step(s: Normals3, prev: NormalStep | None, k: int, work: Work) -> NormalStep:
    """Row k: N_a and N_b down their edges, then N_p across the span from the row before's
    N_b.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> from fractions import Fraction
    >>> from cgkit.algorithms.light.model import Light
    >>> from cgkit.algorithms.shade.interpolation import phong_shading
    >>> t = phong_shading((5, 5), ((0, 0), (10, 0), (5, 10)),
    ...                   normals=((0, 0, 1), (0, 0, 1), (0, 0, 1)), eye=(0, 0, 1),
    ...                   light=[Light(0, 0, 1)], ka=0, kd=1, ks=0, ns=1)
    >>> phong_step(t.context, NormalStep(1, "b", "V2V3", Fraction(15, 2), (0, 0, 3)), 2,
    ...            PLAIN).N
    (0, 0, 2)
    """
    c = s.a if k == 0 else s.b
    at = work("at", lambda: "abp"[k])
    edge = work("edge", lambda: "span" if k == 2 else f"V{c.i}V{c.j}")
    x = work("x", lambda: s.point[0] if k == 2 else c.x)
    last: Any = prev  # a NormalStep, or a student's row (Given)
    n = work("N", lambda: s.down(c) if k < 2 else tr.span_value(
        s.down(s.a), tuple(last.N), s.a.x, s.b.x, s.point[0]))
    return NormalStep(k, at, edge, x, n)
