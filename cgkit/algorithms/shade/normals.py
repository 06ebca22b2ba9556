"""Phong shading's step table: the normal at a, at b and across the span at p.

The rows are :class:`~cgkit.algorithms.shade.normalrows.NormalStep` records.

Examples
--------
>>> from fractions import Fraction
>>> tr.edge_value((0, 0, 1), (0, 0, 3), 0, 10, 5)
(0, 0, 2)
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, NamedTuple

from cgkit.core.steps import Work
from cgkit.maths import triangles as tr
from cgkit.maths import vectors as v

if TYPE_CHECKING:
    from cgkit.algorithms.shade.normalrows import NormalStep


# A named tuple, not a dataclass: a plain record, built once and never changed, and a
# dataclass costs every cold start that imports it its class creation.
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
    >>> from cgkit.algorithms.shade.normalrows import NormalStep
    >>> t = phong_shading((5, 5), ((0, 0), (10, 0), (5, 10)),
    ...                   normals=((0, 0, 1), (0, 0, 1), (0, 0, 1)), eye=(0, 0, 1),
    ...                   light=[Light(0, 0, 1)], ka=0, kd=1, ks=0, ns=1)
    >>> phong_step(t.context, NormalStep(1, "b", "V2V3", Fraction(15, 2), (0, 0, 3)), 2,
    ...            PLAIN).N
    (0, 0, 2)
    """
    # The record is imported here: the module declaring this step (beside flat and Gouraud
    # shading, which have none of its rows) need not create its class at every cold start.
    from cgkit.algorithms.shade.normalrows import NormalStep

    c = s.a if k == 0 else s.b
    at = work("at", lambda: "abp"[k])
    edge = work("edge", lambda: "span" if k == 2 else f"V{c.i}V{c.j}")
    x = work("x", lambda: s.point[0] if k == 2 else c.x)
    last: Any = prev  # a NormalStep, or a student's row (Given)
    n = work("N", lambda: s.down(c) if k < 2 else tr.span_value(
        s.down(s.a), tuple(last.N), s.a.x, s.b.x, s.point[0]))
    return NormalStep(k, at, edge, x, n)
