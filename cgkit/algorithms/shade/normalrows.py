"""Phong shading's row: one interpolated normal (the step record of
:func:`cgkit.algorithms.shade.normals.phong_step`).

It has a module of its own so that declaring the shading commands creates it
only when ``shade phong`` runs (a step record is a dataclass, and creating one
costs a cold start about 4 M instructions).

Examples
--------
>>> NormalStep(2, "p", "span", 5, (0, 0, 1)).N
(0, 0, 1)
"""

from __future__ import annotations

from dataclasses import dataclass

from cgkit.core.exact import Number
from cgkit.core.records import column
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
