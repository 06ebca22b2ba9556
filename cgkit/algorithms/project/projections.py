"""Projections: what the parallel and perspective projections share.

Every projection is a 4×4 matrix M.  A point P = (x, y, z) is written
homogeneously as (x, y, z, 1), multiplied out to P_h = M·P = (x_h, y_h, z_h, h)
and divided by h: (x_p, y_p) = (x_h / h, y_h / h).  One table row per point.
The projections are in :mod:`cgkit.algorithms.project.parallel` (orthographic,
oblique, cavalier, cabinet) and :mod:`cgkit.algorithms.project.perspective`
(perspective, vanishing points); this module holds their points and checked
arguments, the exact arithmetic of M·P and the matrix table
(:mod:`cgkit.algorithms.camera` uses them too); the step record, its step
function and the trace are in :mod:`cgkit.algorithms.project.rows` (the
camera has its own rows); exact cosines and sines are in
:mod:`cgkit.algorithms.project.angles`.

Decisions stated once
    *Vectors.*  Column vectors, P_h = M·P (Hearn & Baker).  Under the
    ``vectors=row`` convention (``--vectors row``, profile ``gfg``) the matrix
    table and ``result["matrix"]`` show Mᵀ for P_h = P·Mᵀ; the rows of the
    step table are the same numbers.
    *Exact angles.*  cos φ and sin φ are exact (int or Fraction) when they are
    rational: multiples of 90°, and the halves at 30° and 60°.  The irrational
    ones at multiples of 30° and 45° are q·√2 or q·√3; a trace holds them as
    floats (q·math.sqrt(n)) and writes every projected point exactly, as
    a + b√n, in an ``exact`` column.  Other angles are floats from math.cos.
    M·P skips exact zeros, so a point with z = 0 stays exact.
    *A row, as by hand:* the point, M·P row by row, then x_p = x_h/h and
    y_p = y_h/h from that row's own x_h, y_h and h
    (:func:`~cgkit.algorithms.project.rows.projection_step`), so a slip in h carries
    into x_p and y_p.
    The rows are independent: each point is projected on its own.
    *Input.*  Run functions take parsed values or command-line text;
    coordinates are exact (a Python float is read as its decimal ``repr``);
    anything else raises :class:`~cgkit.core.errors.ParamError` naming the
    parameter.  On the command line the points are positional (``--points``
    is still read).
    ``params["points"]`` is the points' text, ``(1, 2, 3) (4, 5, 6)``, which
    the run functions read back.

Glossary: P = (x, y, z) a given point; k its row; M the projection matrix;
(x_h, y_h, z_h, h) = M·P homogeneous; (x_p, y_p) the projected point.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from fractions import Fraction
from typing import Annotated, Any, NoReturn

from cgkit.algorithms.project.angles import Real, Surd, cos_sin, exact_cos_sin, real_value
from cgkit.core.errors import ParamError
from cgkit.core.exact import Number, NumberStyle, normalize
from cgkit.core.kinds import Kind, listing, parse_point3
from cgkit.core.params import Arg, Param
from cgkit.core.trace import Column, Table

Point3 = tuple[Number, Number, Number]
Matrix = tuple[tuple[Number, ...], ...]

MAX_POINTS = 500
"""Most points one command takes (exam questions give a cube: 8)."""

_FRACTIONS = NumberStyle("fractions")
_TEXT = NumberStyle("fractions", unicode_minus=True)


# -- parameter kinds ----------------------------------------------------------------

def parse_points(text: str) -> tuple[Point3, ...]:
    """Points as typed or as a trace spells them: ``1,2,3 4,5,6`` or ``(1, 2, 3) (4, 5, 6)``.

    Examples
    --------
    >>> parse_points("(1, 2, 3) (0, 0, 1/2)")
    ((1, 2, 3), (0, 0, Fraction(1, 2)))
    """
    words = re.sub(r"\s*,\s*", ",", text.strip()).split()
    if not 1 <= len(words) <= MAX_POINTS:
        raise ValueError(text)
    return tuple(parse_point3(w) for w in words)


def spell_points(points: Sequence[Sequence[Number]]) -> str:
    """The text :func:`parse_points` reads back.

    Examples
    --------
    >>> spell_points([(1, 2, 3), (0, 0, Fraction(1, 2))])
    '(1, 2, 3) (0, 0, 1/2)'
    """
    return " ".join("(" + ", ".join(_FRACTIONS.format(c) for c in p) + ")" for p in points)


POINT3 = Kind("point3", "X,Y,Z", "a 3-D point X,Y,Z such as 1,2,3 or 1/2,0,-1", parse_point3)


# -- checked arguments ----------------------------------------------------------------

def fail(p: Param, got: object, expected: str = "") -> NoReturn:
    """Raise the :class:`ParamError` naming ``p``."""
    raise ParamError(p.display, expected or p.kind.expected, got)


def parsed(p: Param, value: object) -> Any:
    """Command-line text parsed by ``p``'s kind; other values unchanged."""
    if isinstance(value, str):
        try:
            return p.kind.parse(value)
        except (ValueError, ArithmeticError):
            fail(p, value)
    return value


def exact(v: object) -> Number | None:
    """``v`` as an exact number (a float read as its ``repr``), or None."""
    if isinstance(v, float) and math.isfinite(v):
        v = Fraction(repr(v))
    if isinstance(v, int | Fraction) and not isinstance(v, bool):
        return normalize(v)
    return None


def number(p: Param, value: object) -> Number:
    """A checked exact number."""
    v = exact(parsed(p, value))
    if v is None:
        fail(p, value)
    return v


def point3(p: Param, value: object) -> Point3:
    """A checked exact 3-D point."""
    v = parsed(p, value)
    if isinstance(v, tuple | list) and len(v) == 3:
        x, y, z = (exact(c) for c in v)
        if x is not None and y is not None and z is not None:
            return x, y, z
    fail(p, value)


def points3(p: Param, value: object) -> tuple[Point3, ...]:
    """Checked points: a sequence of points (or their words) or the text of several."""
    if isinstance(value, str):
        try:
            return parse_points(value)
        except (ValueError, ArithmeticError):
            fail(p, value)
    if isinstance(value, tuple | list) and 1 <= len(value) <= MAX_POINTS:
        return tuple(point3(p, v) for v in value)
    fail(p, value, f"1 to {MAX_POINTS} points X,Y,Z")


# -- exact arithmetic: exact zeros stay exact, floats only where an entry is one -------

def _zero(v: Number) -> bool:
    return not isinstance(v, float) and v == 0


def _one(v: Number) -> bool:
    return not isinstance(v, float) and v == 1


def times(a: Number, b: Number) -> Number:
    """a·b, exact 0 when either factor is an exact 0 (0·0.7071 is 0, not 0.0)."""
    if _zero(a) or _zero(b):
        return 0
    if _one(a):
        return b
    if _one(b):
        return a
    return normalize(a * b)


def plus(a: Number, b: Number) -> Number:
    """a + b, leaving the other term untouched when one is an exact 0."""
    if _zero(a):
        return b
    if _zero(b):
        return a
    return normalize(a + b)


def over(a: Number, b: Number) -> Number:
    """a / b: exact for exact operands, a float otherwise."""
    if _one(b):
        return a
    if isinstance(a, float) or isinstance(b, float):
        return a / b
    return normalize(Fraction(a) / Fraction(b))


def apply(m: Matrix, v: Sequence[Number]) -> tuple[Number, ...]:
    """M·v, term by term as by hand.

    Examples
    --------
    >>> apply(((1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 0, 0), (0, 0, Fraction(1, 5), 1)), (2, 4, 5, 1))
    (2, 4, 0, 2)
    """
    out = []
    for row in m:
        acc: Number = 0
        for e, c in zip(row, v, strict=True):
            acc = plus(acc, times(e, c))
        out.append(acc)
    return tuple(out)


def matmul(a: Matrix, b: Matrix) -> Matrix:
    """The product A·B."""
    cols = transpose(b)
    return tuple(apply(cols, row) for row in a)


def transpose(m: Matrix) -> Matrix:
    """Mᵀ."""
    return tuple(zip(*m, strict=True))


def visible(m: Matrix, pts: Sequence[Point3], p: Param) -> tuple[Point3, ...]:
    """The points, refusing one with no image (h = 0) before any row is worked out."""
    for x, y, z in pts:
        if _zero(apply(m, (x, y, z, 1))[3]):
            fail(p, spell_points([(x, y, z)]),
                 "points off the plane through the centre of projection parallel to the "
                 "projection plane (h = 0: no image)")
    return tuple(pts)


def _col(key: str, label: str, latex: str = "", kind: str = "number") -> Column:
    return Column(key, label, latex or label, kind)


def matrix_table(m: Matrix, key: str, title: str, symbol: tuple[str, str],
                 rows: Sequence[tuple[str, str]], cols: Sequence[tuple[str, str]]) -> Table:
    """A matrix as a table: one row per matrix row, labelled by what it computes."""
    columns = (_col("row", *symbol, kind="text"),
               *(_col(f"c{j}", label, latex) for j, (label, latex) in enumerate(cols)))
    return Table(key, title, columns, tuple(
        {"row": rows[i][0], **{f"c{j}": v for j, v in enumerate(r)}} for i, r in enumerate(m)))


POINTS3 = listing(POINT3, "points3", f"1 to {MAX_POINTS} 3-D points X,Y,Z such as 1,2,3 "
                  "0,0,1/2", hi=MAX_POINTS)
Points = Annotated[tuple[Point3, ...], POINTS3,
                   Arg("the 3-D points X,Y,Z (one or more)", ("--points",))]
POINTS = Param("points", POINTS3, "")
"""How error messages name the points (``POINTS``)."""

__all__ = ["POINT3", "POINTS", "Matrix", "Point3", "Points", "Real", "Surd", "apply", "cos_sin",
           "exact", "exact_cos_sin", "fail", "matmul", "matrix_table", "number", "over",
           "parsed", "point3", "points3", "real_value", "spell_points", "transpose", "visible"]
