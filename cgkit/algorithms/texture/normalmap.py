"""Normal maps: a unit normal to an 8-bit RGB texel and back.

Decisions stated once
    *Encode* each component of the unit normal n̂ as c = ⌊(n + 1)/2 · 255 + ½⌋
    (round half up), so [−1, 1] fills 0 … 255.  The flat normal (0, 0, 1)
    encodes to (128, 128, 255), the familiar #8080FF of tangent-space normal
    maps: 127.5 rounds up.  A normal that is not a unit vector is normalised
    first (a float when its length is irrational).
    *Decode* c back to n = 2c/255 − 1, exactly; 8 bits have no exact 0
    (128 decodes to 1/255), so the decoded vector is slightly off unit
    length, and its normalised form n̂ = n/|n| is given too (usually a float).

A row per component: encoding (:func:`encode_step`) n, then (n + 1)/2,
·255 and the code c each from the cell before, so a slip carries forward
along the row; decoding (:func:`decode_step`) the code c, then n from it.

Glossary: n component of the unit normal; c its 8-bit code; axis x, y, z
(red, green, blue).

Examples
--------
>>> [s.c for s in encode_normal((0, 0, 1)).steps]
[128, 128, 255]
>>> decode_normal((128, 128, 255)).result["normal"]
(Fraction(1, 255), Fraction(1, 255), 1)
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated

from cgkit.algorithms.texture.normalslips import DECODE, ENCODE
from cgkit.core.conventions import HB, Convention
from cgkit.core.errors import ParamError
from cgkit.core.exact import EXACT, Number, normalize
from cgkit.core.kinds import Kind
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Constant, Expr, Trace
from cgkit.maths import vectors as v

AXES = (("x", "red"), ("y", "green"), ("z", "blue"))


def parse_rgb(text: str) -> tuple[int, int, int]:
    """``"R,G,B"`` with integers 0 … 255.

    Examples
    --------
    >>> parse_rgb("(128, 128, 255)")
    (128, 128, 255)
    """
    parts = text.strip().strip("()").split(",")
    if len(parts) != 3 or not all(p.strip().isdigit() and len(p.strip()) <= 3 for p in parts):
        raise ValueError(text)
    r, g, b = (int(p) for p in parts)
    if max(r, g, b) > 255:
        raise ValueError(text)
    return r, g, b


RGB = Kind("rgb", "R,G,B", "an 8-bit colour R,G,B with integers 0 to 255, e.g. 128,128,255",
           parse_rgb)


_AXIS = ("component", "channel", "colour", "color")
"""What tables call the axis column."""


@dataclass(frozen=True, slots=True)
class EncodeStep:
    """One component: n, (n + 1)/2, times 255 and the rounded code c."""

    k: int = column("k")
    axis: str = column("axis", r"\text{axis}", kind="text", aliases=_AXIS,
                       meaning="the component and its colour channel")
    n: Number = column("n", aliases=("n̂", "nhat", "unit"),
                       meaning="the unit normal's component")
    half: Number = column("(n + 1)/2", aliases=("half", "(n+1)/2"),
                          meaning="the component moved into [0, 1]")
    scaled: Number = column("·255", r"\cdot 255", aliases=("scaled", "(n+1)/2·255", "×255"),
                            meaning="(n + 1)/2 times 255")
    c: int = column("c", aliases=("code", "byte", "value"),
                    meaning="the 8-bit code ⌊·255 + ½⌋ (round half up)")


@dataclass(frozen=True, slots=True)
class DecodeStep:
    """One component: the code c and n = 2c/255 − 1."""

    k: int = column("k")
    axis: str = column("axis", r"\text{axis}", kind="text", aliases=_AXIS,
                       meaning="the component and its colour channel")
    c: int = column("c", aliases=("code", "byte", "value"), meaning="the 8-bit code")
    n: Number = column("n = 2c/255 − 1", "n = 2c/255 - 1", aliases=("n", "2c/255-1"),
                       meaning="the decoded component 2c/255 − 1")


def axis_name(k: int) -> str:
    """Component k's name and colour: ``x (red)``, ``y (green)``, ``z (blue)``."""
    axis, colour = AXES[k]
    return f"{axis} ({colour})"


def encode_step(unit: v.Vec, prev: EncodeStep | None, k: int, work: Work) -> EncodeStep:
    """Row k: component k of the unit normal, (n + 1)/2, ·255, and the rounded code.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> encode_step((0, Fraction(3, 5), Fraction(4, 5)), None, 1, PLAIN)
    EncodeStep(k=1, axis='y (green)', n=Fraction(3, 5), half=Fraction(4, 5), scaled=204, c=204)
    """
    axis = work("axis", lambda: axis_name(k))
    n = work("n", lambda: unit[k])
    half = work("half", lambda: _n((n + 1) / 2 if isinstance(n, float) else Fraction(n + 1) / 2))
    scaled = work("scaled", lambda: _n(half * 255))
    c = work("c", lambda: round_half_up(scaled))
    return EncodeStep(k, axis, n, half, scaled, c)


def decode_step(rgb: tuple[int, int, int], prev: DecodeStep | None, k: int,
                work: Work) -> DecodeStep:
    """Row k: the code of component k and n = 2c/255 − 1.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> decode_step((0, 255, 128), None, 2, PLAIN)
    DecodeStep(k=2, axis='z (blue)', c=128, n=Fraction(1, 255))
    """
    axis = work("axis", lambda: axis_name(k))
    c = work("c", lambda: rgb[k])
    n = work("n", lambda: decode_component(c))
    return DecodeStep(k, axis, c, n)


def round_half_up(x: Number) -> int:
    """⌊x + ½⌋, exactly for an exact x.

    Examples
    --------
    >>> round_half_up(Fraction(255, 2)), round_half_up(25.4)
    (128, 25)
    """
    if isinstance(x, float):
        return math.floor(x + 0.5)
    return math.floor(Fraction(x) + Fraction(1, 2))


def encode_component(n: Number) -> int:
    """c = ⌊(n + 1)/2 · 255 + ½⌋ for one component n in [−1, 1].

    Examples
    --------
    >>> encode_component(0), encode_component(-1), encode_component(Fraction(1, 255))
    (128, 0, 128)
    """
    if isinstance(n, float):
        return math.floor((n + 1) / 2 * 255 + 0.5)
    return math.floor(Fraction(n + 1) / 2 * 255 + Fraction(1, 2))


def decode_component(c: int) -> Number:
    """n = 2c/255 − 1, exactly.

    Examples
    --------
    >>> decode_component(128), decode_component(255)
    (Fraction(1, 255), 1)
    """
    return normalize(Fraction(2 * c, 255) - 1)


def _n(x: Number) -> Number:
    return x if isinstance(x, float) else normalize(Fraction(x))


def _exact_note(length2: Number) -> str:
    """The surd when the length is irrational (its decimal is the constant's value)."""
    return "" if v.is_exact(v.exact_sqrt(length2)) else "exact: " + v.surd_text(length2)


def _vec(a: Sequence[Number]) -> str:
    return "(" + ", ".join(EXACT.format(x) for x in a) + ")"


@algorithm("texture", "encode-normal", "Normal-map encoding",
           summary="A normal to an 8-bit RGB texel: c = round((n + 1)/2 · 255), half up, per "
                   "component.",
           example="0,3,4", step=encode_step, slips=ENCODE)
def encode_normal(normal: Annotated[v.Vec, v.VEC3,
                                    Arg("the normal N = X,Y,Z (normalised first)")], *,
                  convention: Convention = HB, max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Encode a normal as an 8-bit RGB texel, component by component.

    Parameters
    ----------
    normal : (Number, Number, Number)
        The normal N, normalised first when it is not a unit vector.
    convention : Convention
        Not consulted: no textbook disagreement is met.
    max_steps : int
        Unused (three rows).

    Examples
    --------
    >>> [(s.n, s.c) for s in encode_normal((0, 3, 4)).steps]
    [(0, 128), (Fraction(3, 5), 204), (Fraction(4, 5), 230)]
    """
    if normal is None or not any(normal):
        raise ParamError("NORMAL", "a non-zero normal vector", normal)
    length2 = v.dot(normal, normal)
    unit = v.unit(normal)
    steps = unfold(encode_step, unit, 3)
    constants = [Constant("length", "|N|", "|N|", "√(N·N)", v.length(normal),
                          Expr("√{q}", (("q", length2),)),
                          note=_exact_note(length2))]
    notes = ["c = ⌊(n + 1)/2 · 255 + ½⌋ (round half up): 127.5 → 128."]
    if length2 != 1:
        notes.append(f"N is not a unit vector: n̂ = N/|N| = {_vec(unit)} is encoded.")
    rgb = tuple(s.c for s in steps)
    return Trace.of(
        f"Normal-map encoding of {_vec(normal)}", {"normal": normal},
        constants=tuple(constants), columns=columns(EncodeStep), steps=steps,
        result={"rgb": rgb, "unit": unit, "pixels": []}, notes=tuple(notes), context=unit)


@algorithm("texture", "decode-normal", "Normal-map decoding",
           summary="An 8-bit RGB texel back to the normal n = 2c/255 − 1, exactly, and its "
                   "unit vector.",
           example="128,128,255", step=decode_step, slips=DECODE)
def decode_normal(rgb: Annotated[tuple[int, int, int], RGB, Arg("the texel's colour R,G,B")],
                  *, convention: Convention = HB, max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Decode an 8-bit RGB texel to the normal n = 2c/255 − 1 and its unit vector.

    Parameters
    ----------
    rgb : (int, int, int)
        The texel's colour, each 0 … 255.
    convention : Convention
        Not consulted: no textbook disagreement is met.
    max_steps : int
        Unused (three rows).

    Examples
    --------
    >>> t = decode_normal((0, 255, 128))
    >>> [s.n for s in t.steps]
    [-1, 1, Fraction(1, 255)]
    """
    if rgb is None or len(rgb) != 3 or not all(0 <= c <= 255 for c in rgb):
        raise ParamError("RGB", RGB.expected, rgb)
    steps = unfold(decode_step, rgb, 3)
    n = v.vec(*(s.n for s in steps))
    length2 = v.dot(n, n)
    if length2 == 0:
        raise ParamError("RGB", "a colour that decodes to a non-zero vector", rgb)
    unit = v.unit(n)
    constants = (Constant("length", "|n|", "|n|", "√(n·n)", v.length(n),
                          Expr("√{q}", (("q", length2),)),
                          note=_exact_note(length2)),)
    return Trace.of(
        f"Normal-map decoding of RGB {_vec(rgb)}", {"rgb": rgb},
        constants=constants, columns=columns(DecodeStep), steps=steps,
        result={"normal": n, "unit": unit, "pixels": []},
        notes=(f"n = {_vec(n)}; n̂ = n/|n| = {_vec(unit)}.",
               "8 bits have no exact 0: 128 decodes to 1/255."), context=rgb)

