"""A projection's table: the step record, its step function and the trace.

The parallel and perspective projections (:mod:`cgkit.algorithms.project.parallel`,
:mod:`cgkit.algorithms.project.perspective`) share these; they are apart from
:mod:`cgkit.algorithms.project.projections` (the points, checked arguments and
the arithmetic of M·P) because the camera uses that module and has rows of its
own, and a step record is a dataclass every cold start that imports it creates.
The decisions are stated in :mod:`cgkit.algorithms.project.projections`.

Examples
--------
>>> from cgkit.core.steps import PLAIN
>>> m = ((1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 0, 0), (0, 0, 0, 1))
>>> projection_step(Projection(m, ((1, 2, 3),)), None, 0, PLAIN).xp
1
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

from cgkit.algorithms.project.projections import (
    Matrix,
    Point3,
    apply,
    matrix_table,
    over,
    spell_points,
    transpose,
)
from cgkit.algorithms.transform.conventions import VECTORS
from cgkit.core.conventions import Convention
from cgkit.core.exact import Number
from cgkit.core.records import column
from cgkit.core.steps import Work
from cgkit.core.trace import Column, Constant, Table, Trace

__all__ = ["Projection", "ProjectionStep", "projected_trace", "projection_step"]


@dataclass(frozen=True, slots=True)
class ProjectionStep:
    """One point: P = (x, y, z), M·P = (x_h, y_h, z_h, h) and (x_p, y_p) = (x_h/h, y_h/h)."""

    k: int = column("k")
    # The given point: a student's table may leave these out.
    x: Number = column("x", given=True, meaning="x of the given point")
    y: Number = column("y", given=True, meaning="y of the given point")
    z: Number = column("z", given=True, meaning="z of the given point")
    xh: Number = column("xₕ", "x_h", meaning="x_h, the first row of M·P")
    yh: Number = column("yₕ", "y_h", meaning="y_h, the second row of M·P")
    zh: Number = column("zₕ", "z_h", meaning="z_h, the third row of M·P")
    h: Number = column("h", meaning="h, the homogeneous coordinate of M·P")
    xp: Number = column("xₚ", "x_p", aliases=("x'", "x′", "xp", "x_p"),
                        meaning="x of the projected point")
    yp: Number = column("yₚ", "y_p", aliases=("y'", "y′", "yp", "y_p"),
                        meaning="y of the projected point")


# A named tuple, not a dataclass: a plain record, built once and never changed, and a
# dataclass costs every cold start that imports it its class creation.
class Projection(NamedTuple):
    """A projection's context: its matrix, the points, and which coordinates of M·P are
    x_p, y_p (``keep``, an orthographic view's) or None for x_h/h, y_h/h."""

    m: Matrix
    points: tuple[Point3, ...]
    keep: tuple[int, int] | None = None


def projection_step(ctx: Projection, prev: ProjectionStep | None, i: int,
                    work: Work) -> ProjectionStep:
    """Row k = i: point k, M·P row by row, then x_p, y_p from this row's x_h, y_h and h.

    Examples
    --------
    A student who wrote h = 2 for (1, 2, 3) under d = 5 (h is 8/5) divides by their 2:

    >>> from cgkit.core.steps import resync
    >>> from fractions import Fraction
    >>> m = ((1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 0, 0), (0, 0, Fraction(1, 5), 1))
    >>> resync(projection_step, Projection(m, ((1, 2, 3),)), None, 0, {"h": 2})["xp"]
    Fraction(1, 2)
    """
    x = work("x", lambda: ctx.points[i][0])
    y = work("y", lambda: ctx.points[i][1])
    z = work("z", lambda: ctx.points[i][2])

    def row(j: int) -> Number:
        """Row j of M·P, for this row's own point."""
        return apply(ctx.m, (x, y, z, 1))[j]

    xh, yh = work("xh", lambda: row(0)), work("yh", lambda: row(1))
    zh, h = work("zh", lambda: row(2)), work("h", lambda: row(3))
    if ctx.keep is None:
        xp = work("xp", lambda: over(xh, h))
        yp = work("yp", lambda: over(yh, h))
    else:
        u, v = ctx.keep
        xp = work("xp", lambda: (xh, yh, zh)[u])
        yp = work("yp", lambda: (xh, yh, zh)[v])
    return ProjectionStep(i, x, y, z, xh, yh, zh, h, xp, yp)


_IN = (("x", "x"), ("y", "y"), ("z", "z"), ("1", "1"))
_OUT = (("xₕ", "x_h"), ("yₕ", "y_h"), ("zₕ", "z_h"), ("h", "h"))


def _oriented(m: Matrix, conv: Convention) -> tuple[Matrix, Table, str]:
    """The matrix as the ``vectors`` convention writes it, its table and a note."""
    if conv[VECTORS] == "row":
        shown = transpose(m)
        return shown, matrix_table(shown, "matrix", "Matrix Mᵀ", ("Mᵀ", "M^T"), _IN, _OUT), (
            "Row vectors: P_h = [x y z 1]·Mᵀ.")
    return m, matrix_table(m, "matrix", "Matrix M", ("M", "M"), _OUT, _IN), (
        "Column vectors: P_h = M·(x, y, z, 1).")


def projected_trace(title: str, params: dict[str, Any], conv: Convention,
                    constants: Sequence[Constant], columns: tuple[Column, ...],
                    steps: Sequence[Any], m: Matrix,
                    projected: Sequence[tuple[Number, Number] | None], notes: Sequence[str],
                    context: Any) -> Trace:
    """The trace of a projection: its table, the matrix as ``conv`` writes it, the images."""
    shown, table, note = _oriented(m, conv)
    seen = [q for q in projected if q is not None]
    return Trace.of(
        title, {k: v for k, v in params.items() if v is not None},
        constants=tuple(constants), columns=columns, steps=tuple(steps),
        result={"points": list(projected), "matrix": shown, "pixels": [],
                "shapes": [{"kind": "points", "role": "result", "points": seen,
                            "name": "image of the labelled 3-D point",
                            "step": max(0, len(steps) - 1)}],
                "marks": _marks(steps, projected)},
        tables=(table,), notes=(*notes, note), context=context)


def _marks(steps: Sequence[Any], projected: Sequence[tuple[Number, Number] | None]
           ) -> list[dict[str, Any]]:
    """For pictures: each row's image, from its row on, labelled with the 3-D point (or
    direction) it comes from."""
    out = []
    for k, (s, q) in enumerate(zip(steps, projected, strict=True)):
        if q is not None:
            given = (s.x, s.y, s.z) if hasattr(s, "x") else (s.dx, s.dy, s.dz)
            out.append({"kind": "point", "role": "result", "points": [q], "step": k,
                        "name": "image of the labelled 3-D point",
                        "labels": [spell_points([given])]})
    return out


