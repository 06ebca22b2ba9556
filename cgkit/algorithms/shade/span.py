"""What Gouraud, flat and Phong shading share: the span of the scan line through the point.

The scan line y = y_s meets two edges of the triangle at a (left) and b
(right); the constants give x_a and x_b in H&B's edge form, and the step
table is the span's pixels at integer x from ⌈x_a⌉ to ⌊x_b⌋, each row's
intensity the row before's plus ΔI (:func:`span_step`, H&B's incremental
form; flat shading's ΔI is 0).

Examples
--------
>>> from fractions import Fraction
>>> a, b = scan((4, 5), ((0, 0), (10, 0), (5, 10)))
>>> a.x, b.x
(Fraction(5, 2), Fraction(15, 2))
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any, NamedTuple

from cgkit.core.errors import ParamError
from cgkit.core.exact import EXACT, Number, normalize
from cgkit.core.records import column
from cgkit.core.steps import Work
from cgkit.core.trace import Constant, Expr
from cgkit.maths import triangles as tr
from cgkit.maths import vectors as v

_SUB = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")


@dataclass(frozen=True, slots=True)
class SpanStep:
    """One pixel of the span: x, the scan line y and the intensity there."""

    k: int = column("k")
    x: int = column("x", aliases=("pixel", "column"), meaning="the pixel's x")
    y: Number = column("y", aliases=("scanline", "ys", "y_s"), meaning="the scan line")
    intensity: Number = column("I", aliases=("intensity", "i", "ix", "i_x"),
                               meaning="the intensity at the pixel")


# A named tuple, not a dataclass: a plain record, built once and never changed, and a
# dataclass costs every cold start that imports it its class creation.
class Span(NamedTuple):
    """The span's context: its first pixel x₀, the scan line, I at x₀ and the step ΔI."""

    x0: int
    y: Number
    first: Number
    delta: Number


def span_step(s: Span, prev: SpanStep | None, k: int, work: Work) -> SpanStep:
    """Pixel k of the span: x₀ + k, and I = I at x₀, then the row before's I + ΔI.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> span_step(Span(3, 5, Fraction(31, 50), Fraction(1, 25)), SpanStep(0, 3, 5, 1), 1,
    ...           PLAIN).intensity
    Fraction(26, 25)
    """
    x = work("x", lambda: s.x0 + k)
    y = work("y", lambda: s.y)
    last = prev  # a SpanStep, or a student's row (Given)
    intensity = work("intensity", lambda: s.first if last is None
                     else _value(last.intensity + s.delta))
    return SpanStep(k, x, y, intensity)


def span(a: tr.Crossing, b: tr.Crossing, ys: Number, ia: Number, ib: Number) -> Span:
    """The span from crossing a to crossing b, I_a and I_b at its ends."""
    x0 = -((-Fraction(a.x)).__floor__())
    delta = 0 if a.x == b.x else v.div(ib - ia, b.x - a.x)
    return Span(x0, ys, _value(tr.span_value(ia, ib, a.x, b.x, x0)), delta)


def span_length(a: tr.Crossing, b: tr.Crossing) -> int:
    """How many pixels ⌈x_a⌉ … ⌊x_b⌋ the span has."""
    return max(0, Fraction(b.x).__floor__() + ((-Fraction(a.x)).__floor__()) + 1)


def sub(i: int) -> str:
    """A vertex number as a subscript: 2 → ₂."""
    return str(i).translate(_SUB)


def scan(point: tr.Point, triangle: Sequence[tr.Point]) -> tuple[tr.Crossing, tr.Crossing]:
    """The span's crossings, refusing a point off the span."""
    tr.check_triangle(triangle, "TRIANGLE")
    xp, ys = point
    found = tr.crossings(triangle, ys)
    if found is None or not found[0].x <= xp <= found[1].x:
        raise ParamError("POINT", "a point inside the triangle (on the span of its scan line)",
                         f"{EXACT.format(xp)},{EXACT.format(ys)}")
    return found


def edge_constant(key: str, symbol: str, q: str, c: tr.Crossing, tri: Sequence[tr.Point],
                   values: Sequence[Number], ys: Number, value: Number) -> Constant:
    """Q on edge ViVj in H&B's form, with the edge's own vertex numbers."""
    i, j = sub(c.i), sub(c.j)
    yi, yj = tri[c.i - 1][1], tri[c.j - 1][1]
    formula = f"{q}{i}(y_s − y{j})/(y{i} − y{j}) + {q}{j}(y{i} − y_s)/(y{i} − y{j})"
    worked = Expr("{qi}·({ys} − {yj})/({yi} − {yj}) + {qj}·({yi} − {ys})/({yi} − {yj})",
               (("qi", values[c.i - 1]), ("ys", ys), ("yj", yj), ("yi", yi),
                ("qj", values[c.j - 1])))
    return Constant(key, symbol, symbol, formula, value, worked, note=f"edge V{c.i}V{c.j}")


def span_constant(key: str, symbol: str, qa: str, qb: str, a: Number, b: Number,
                   xa: Number, xb: Number, xp: Number, value: Number) -> Constant:
    formula = f"{qa}(x_b − x_p)/(x_b − x_a) + {qb}(x_p − x_a)/(x_b − x_a)"
    worked = Expr("{a}·({xb} − {xp})/({xb} − {xa}) + {b}·({xp} − {xa})/({xb} − {xa})",
               (("a", a), ("xb", xb), ("xp", xp), ("xa", xa), ("b", b)))
    return Constant(key, symbol, symbol, formula, value, worked, note="across the span")


def crossing_constants(tri: Sequence[tr.Point], ys: Number, a: tr.Crossing,
                        b: tr.Crossing) -> list[Constant]:
    xs = [p[0] for p in tri]
    return [edge_constant("xa", "x_a", "x", a, tri, xs, ys, a.x),
            edge_constant("xb", "x_b", "x", b, tri, xs, ys, b.x)]


def shapes(tri: Sequence[tr.Point], a: tr.Crossing, b: tr.Crossing,
            point: tr.Point) -> list[dict[str, Any]]:
    ys = point[1]
    return [{"role": "original", "kind": "polygon", "points": [tuple(p) for p in tri],
             "name": "triangle", "labels": [f"V{i}" for i in range(1, len(tri) + 1)]},
            {"role": "window", "kind": "segment", "points": [(a.x, ys), (b.x, ys)],
             "name": "scan line from a to b", "labels": ["a", "b"]},
            {"role": "result", "kind": "point", "points": [tuple(point)], "name": "P",
             "labels": ["P"]}]


def row_marks(steps: Sequence[SpanStep]) -> dict[str, Any]:
    """For pictures: the row of each span pixel (``pixel_steps``), or, when the scan line
    is not a pixel row (y not an integer), each row's sample point."""
    if steps and Fraction(steps[0].y).denominator == 1:
        return {"pixel_steps": list(range(len(steps)))}
    return {"marks": [{"role": "result", "kind": "point", "points": [(s.x, s.y)], "step": s.k,
                       "name": "sample of this row"} for s in steps]}


def _value(x: Number) -> Number:
    """An exact value normalised (2/1 is 2); a float (from an irrational length) as it is."""
    return x if isinstance(x, float) else normalize(Fraction(x))


def pixels(steps: Sequence[SpanStep], ys: Number) -> list[tuple[int, int]]:
    return [(s.x, int(ys)) for s in steps] if Fraction(ys).denominator == 1 else []


def tri_text(tri: Sequence[tr.Point]) -> str:
    return " ".join(f"({EXACT.format(p[0])}, {EXACT.format(p[1])})" for p in tri)
