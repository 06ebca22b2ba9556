"""The transformation language: what an exam asks, parsed into elementary matrices.

A spec is a sequence of operations separated by ``;`` and applied left to
right.  2-D::

    translate 2,3            rotate 30            rotate 45 about -1,-1
    scale 3,2                scale 2 about 4,2
    reflect x-axis | y-axis | origin | y=x | y=-x | y=2x+1 | y=3 | x=3
    shear x 0.5              shear x 0.5 ref y=-1          shear y 2 ref x=1

3-D::

    translate 1,2,3          scale 2 | scale 1,2,3 [about 1,1,1]
    rotate 90 z | rotate z 90 | rotate 30 axis 0,0,0 1,1,1
    reflect xy | yz | zx     shear z 0.5,1 [ref z=2]   (shear x a,b: y += a·x, z += b·x)

Decisions stated once
    *Angles* are degrees, counter-clockwise positive (seen from the positive
    axis looking at the origin in 3-D).
    *Fixed points.*  ``rotate θ about P`` and ``scale s about P`` are the
    three steps T(−P), then R(θ) or S(s), then T(P), as Hearn & Baker derive
    them.  A shear relative to a reference line is their single matrix
    [[1, sh, −sh·y_ref], ...].
    *Arbitrary lines* y = mx + c are reflected as T(0, −c), R(−θ), Rf(x-axis),
    R(θ), T(0, c) with tan θ = m (so M = T·R·Rf·R⁻¹·T⁻¹); a missing
    translation (c = 0) or rotation (m = 0) is left out, and the axes, the
    origin, y = x and y = −x use their own single matrices.
    *Arbitrary axes* (Hearn & Baker's seven steps, in the order applied):
    T(−P1), Rx(α), Ry(β), Rz(θ), Ry(−β) = Ry(β)⁻¹, Rx(−α) = Rx(α)⁻¹, T(P1),
    with u = (a, b, c) the unit vector P1 → P2, d = √(b² + c²), cos α = c/d, sin α = b/d,
    cos β = d, sin β = −a; when d = 0 (the axis is parallel to x) Rx is the
    identity.  With column vectors M = T(P1)·Rx⁻¹·Ry⁻¹·Rz·Ry·Rx·T(−P1).
    *Words* are case-insensitive and separated by spaces or ``:``, so a spec
    can be one shell word without quotes (``scale:2:about:4,2``); spaces
    around ``,`` and ``=`` are ignored (``y = 2x + 1`` is ``y=2x+1``).  A bad
    word raises ``ParamError("SPEC", ...)`` naming it.

Glossary: *elementary* one basic matrix (T, R, S, Rf, SH); *derived* a
quantity the hand method computes on the way (cos θ, d).

Examples
--------
>>> [e.name for e in parse("scale 2 about 4,2", 2).steps]
['T(-4, -2)', 'S(2, 2)', 'T(4, 2)']
>>> parse("rotate 45 about 1", 2)
Traceback (most recent call last):
cgkit.core.errors.ParamError: SPEC: expected a pivot X,Y after 'about', got '1'
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Sequence
from fractions import Fraction
from typing import NamedTuple

from cgkit.algorithms.transform.words import (
    Derived,
    Elementary,
    Words,
    angle,
    args,
    names,
    num,
    number,
    vec,
    vector,
)
from cgkit.core.errors import ParamError
from cgkit.core.exact import Number
from cgkit.maths import matrices as mx
from cgkit.maths.surds import cos_deg, div, neg, sin_deg, sqrt

MAX_OPERATIONS = 100

__all__ = ["Derived", "Elementary", "Plan", "num", "parse", "vec"]


# A named tuple, not a dataclass: a plain record, built once and never changed, and a
# dataclass costs every cold start that imports it its class creation.
class Plan(NamedTuple):
    """A parsed spec: its operations as written, the elementary matrices in order applied."""

    dim: int
    items: tuple[str, ...]
    steps: tuple[Elementary, ...]
    derived: tuple[Derived, ...]



def _about(words: Words, n: int, what: str) -> tuple[Number, ...] | None:
    if words.peek() != "about":
        return None
    words.take("about")
    return vector(words.take(f"a {what} {names(n)} after 'about'"), n,
                   f"a {what} {names(n)} after 'about'")


def _fixed(point: Sequence[Number] | None, what: str, core: Elementary) -> list[Elementary]:
    """``core`` about ``point``: T(−P), core, T(P) (just ``core`` without a point)."""
    if point is None:
        return [core]
    back = tuple(neg(v) for v in point)
    return [Elementary(f"move the {what} {vec(point)} to the origin", f"T({args(back)})",
                       mx.translate(back)),
            core,
            Elementary(f"move the {what} back to {vec(point)}", f"T({args(point)})",
                       mx.translate(point))]


# -- operations ---------------------------------------------------------------

Op = Callable[[Words, int, list[Derived]], list[Elementary]]


def _translate(words: Words, n: int, derived: list[Derived]) -> list[Elementary]:
    t = vector(words.take(f"an offset {names(n)} after 'translate'"), n,
                f"an offset {names(n)} after 'translate'")
    return [Elementary(f"translate by {vec(t)}", f"T({args(t)})", mx.translate(t))]


def _scale(words: Words, n: int, derived: list[Derived]) -> list[Elementary]:
    expected = ("a factor S or factors SX,SY" if n == 2 else
                "a factor S or factors SX,SY,SZ") + " after 'scale'"
    word = words.take(expected)
    s = vector(word, n, expected) if "," in word else (number(word, expected),) * n
    point = _about(words, n, "fixed point")
    core = Elementary(f"scale by {vec(s)}", f"S({args(s)})", mx.scale(s))
    return _fixed(point, "fixed point", core)


def _rotate(words: Words, n: int, derived: list[Derived]) -> list[Elementary]:
    if n == 3:
        return _rotate3(words, derived)
    theta = angle(words.take("an angle in degrees after 'rotate', such as 30 or -45"))
    point = _about(words, 2, "pivot")
    core = Elementary(f"rotate {num(theta)}° about the origin", f"R({num(theta)}°)",
                      mx.rotate2(cos_deg(theta), sin_deg(theta)))
    return _fixed(point, "pivot", core)


def _rotate3(words: Words, derived: list[Derived]) -> list[Elementary]:
    expected = "an axis x, y or z, or 'axis X,Y,Z X,Y,Z'"
    first = words.take("an angle and an axis after 'rotate', such as 'rotate 90 z'")
    if first in ("x", "y", "z"):
        axis, theta = first, angle(words.take("an angle in degrees after the axis"))
    else:
        theta = angle(first)
        if words.peek() == "about":
            words.take("about")
        axis = words.take(expected)
        if axis == "axis":
            p1 = vector(words.take("a first axis point X,Y,Z"), 3, "a first axis point X,Y,Z")
            p2 = vector(words.take("a second axis point X,Y,Z"), 3,
                         "a second axis point X,Y,Z")
            return _arbitrary_axis(theta, p1, p2, words, derived)
        if axis not in ("x", "y", "z"):
            raise ParamError("SPEC", expected, axis)
    return [Elementary(f"rotate {num(theta)}° about the {axis}-axis",
                       f"R{axis}({num(theta)}°)",
                       mx.rotate3(axis, cos_deg(theta), sin_deg(theta)))]


def _arbitrary_axis(theta: Number, p1: tuple[Number, ...], p2: tuple[Number, ...],
                    words: Words, derived: list[Derived]) -> list[Elementary]:
    v = tuple(b - a for a, b in zip(p1, p2, strict=True))
    if not any(v):
        raise ParamError("SPEC", "two different points on the axis", words.words[-1])
    length2 = sum(x * x for x in v)
    length = sqrt(length2)
    a, b, c = (div(x, length) for x in v)
    d = sqrt(Fraction(v[1] ** 2 + v[2] ** 2) / length2)
    item = words.item
    derived += [Derived(item, "V", "P2 − P1", v), Derived(item, "|V|", "√(Vx² + Vy² + Vz²)",
                                                          length),
                Derived(item, "u = (a, b, c)", "V / |V|", (a, b, c)),
                Derived(item, "d", "√(b² + c²)", d)]
    if d == 0:
        rx = rx_inv = mx.identity(4)
        derived.append(Derived(item, "α", "d = 0: the axis is parallel to x, Rx = I", 0))
    else:
        ca, sa = div(c, d), div(b, d)
        rx, rx_inv = mx.rotate3("x", ca, sa), mx.rotate3("x", ca, neg(sa))
        derived += [Derived(item, "cos α", "c / d", ca), Derived(item, "sin α", "b / d", sa)]
    ry, ry_inv = mx.rotate3("y", d, neg(a)), mx.rotate3("y", d, a)
    derived += [Derived(item, "cos β", "d", d), Derived(item, "sin β", "−a", neg(a))]
    back = tuple(-x for x in p1)
    return [
        Elementary(f"move P1 = {vec(p1)} to the origin", f"T({args(back)})",
                   mx.translate(back)),
        Elementary("rotate about x: the axis into the xz-plane", "Rx(α)", rx),
        Elementary("rotate about y: the axis onto the z-axis", "Ry(β)", ry),
        Elementary(f"rotate {num(theta)}° about the z-axis", f"Rz({num(theta)}°)",
                   mx.rotate3("z", cos_deg(theta), sin_deg(theta))),
        Elementary("undo the rotation about y", "Ry(-β)", ry_inv),
        Elementary("undo the rotation about x", "Rx(-α)", rx_inv),
        Elementary(f"move P1 back to {vec(p1)}", f"T({args(p1)})", mx.translate(p1)),
    ]


_LINES = "a line such as x-axis, y-axis, origin, y=x, y=-x, y=2x+1, y=3 or x=3"
_NUM = r"[0-9./]+"
_SLOPED = re.compile(rf"y=([+-]?(?:{_NUM})?)\*?x([+-]{_NUM})?")
_LEVEL = re.compile(rf"([xy])=([+-]?{_NUM})")
_SIMPLE = {  # what, symbol, the 2×2 linear part
    "x-axis": ("the x-axis", "Rf(x-axis)", ((1, 0), (0, -1))),
    "y-axis": ("the y-axis", "Rf(y-axis)", ((-1, 0), (0, 1))),
    "origin": ("the origin", "Rf(origin)", ((-1, 0), (0, -1))),
    "y=x": ("the line y = x", "Rf(y = x)", ((0, 1), (1, 0))),
    "y=-x": ("the line y = -x", "Rf(y = -x)", ((0, -1), (-1, 0))),
}
_PLANES = {"xy": ((1, 0, 0), (0, 1, 0), (0, 0, -1)), "yz": ((-1, 0, 0), (0, 1, 0), (0, 0, 1)),
           "zx": ((1, 0, 0), (0, -1, 0), (0, 0, 1))}


def _reflect(words: Words, n: int, derived: list[Derived]) -> list[Elementary]:
    if words.peek() == "about":
        words.take("about")
    if n == 3:
        word = words.take("a plane xy, yz or zx after 'reflect'")
        plane = {"xz": "zx"}.get(word.removesuffix("-plane"), word.removesuffix("-plane"))
        if plane not in _PLANES:
            raise ParamError("SPEC", "a plane xy, yz or zx after 'reflect'", word)
        return [Elementary(f"reflect about the {plane}-plane", f"Rf({plane})",
                           mx.linear(_PLANES[plane]))]
    line = words.rest(_LINES + " after 'reflect'")
    line = {"xaxis": "x-axis", "yaxis": "y-axis", "y=0": "x-axis", "x=0": "y-axis",
            "y=1x": "y=x", "y=-1x": "y=-x"}.get(line, line)
    if line in _SIMPLE:
        what, symbol, rows = _SIMPLE[line]
        return [Elementary(f"reflect about {what}", symbol, mx.linear(rows))]
    level, sloped = _LEVEL.fullmatch(line), _SLOPED.fullmatch(line)
    if level:
        return _reflect_level(level[1], number(level[2], _LINES))
    if not sloped:
        raise ParamError("SPEC", _LINES, line)
    m_text = sloped[1]
    m = {"": 1, "+": 1, "-": -1}.get(m_text) or number(m_text, _LINES)
    c = number(sloped[2], _LINES) if sloped[2] else 0
    if m == 0:
        return _reflect_level("y", c)
    return _reflect_sloped(m, c, f"reflect {line}", derived)


def _reflect_level(axis: str, k: Number) -> list[Elementary]:
    """About y = k (or x = k): move the line onto the axis, reflect, move back."""
    name, symbol, rows = _SIMPLE["x-axis" if axis == "y" else "y-axis"]
    core = Elementary(f"reflect about {name}", symbol, mx.linear(rows))
    if k == 0:
        return [core]
    t = (0, k) if axis == "y" else (k, 0)
    back = (0, -k) if axis == "y" else (-k, 0)
    line = f"the line {axis} = {num(k)}"
    return [Elementary(f"move {line} onto {name}", f"T({args(back)})", mx.translate(back)),
            core,
            Elementary(f"move {line} back", f"T({args(t)})", mx.translate(t))]


def _reflect_sloped(m: Number, c: Number, item: str,
                    derived: list[Derived]) -> list[Elementary]:
    root = sqrt(1 + Fraction(m) ** 2)
    cos, sin = div(1, root), div(m, root)
    derived += [Derived(item, "tan θ", "m", m), Derived(item, "cos θ", "1 / √(1 + m²)", cos),
                Derived(item, "sin θ", "m / √(1 + m²)", sin),
                Derived(item, "θ", "atan m, degrees", round(math.degrees(math.atan(m)), 4))]
    steps = [
        Elementary("rotate the line onto the x-axis", "R(-θ)", mx.rotate2(cos, neg(sin))),
        Elementary("reflect about the x-axis", "Rf(x-axis)", mx.linear(_SIMPLE["x-axis"][2])),
        Elementary("rotate the line back", "R(θ)", mx.rotate2(cos, sin)),
    ]
    if c == 0:
        return steps
    return [Elementary(f"translate by (0, {num(-c)}): the line passes through the origin",
                       f"T(0, {num(-c)})", mx.translate((0, -c))),
            *steps,
            Elementary(f"translate back by (0, {num(c)})", f"T(0, {num(c)})",
                       mx.translate((0, c)))]


_AXES = "xyz"


def _shear(words: Words, n: int, derived: list[Derived]) -> list[Elementary]:
    axes = _AXES[:n]
    direction = words.take(f"a shear direction {' or '.join(axes)} after 'shear'")
    if direction not in axes:
        raise ParamError("SPEC", f"a shear direction {' or '.join(axes)} after 'shear'",
                         direction)
    if n == 2:
        # x-shear: x += shx·(y − y_ref); y-shear: y += shy·(x − x_ref).
        moved, by = (0, 1) if direction == "x" else (1, 0)
        factor = number(words.take("a shear factor such as 0.5"), "a shear factor such as 0.5")
        factors = [(moved, factor)]
    else:
        # 3-D shear "z a,b": the other two coordinates grow with z (Hearn & Baker).
        by = axes.index(direction)
        others = [i for i in range(3) if i != by]
        pair = vector(words.take("two shear factors A,B"), 2, "two shear factors A,B")
        factors = list(zip(others, pair, strict=True))
    ref: Number = 0
    ref_axis = axes[by]
    if words.peek() == "ref":
        words.take("ref")
        expected = f"a reference line {ref_axis}=V after 'ref'"
        line = words.rest(expected)
        m = re.fullmatch(rf"{ref_axis}=(.+)", line)
        if not m:
            raise ParamError("SPEC", expected, line)
        ref = number(m[1], expected)
    by_text = (ref_axis if not ref else f"({ref_axis} − {num(ref)})" if ref > 0
               else f"({ref_axis} + {num(-ref)})")
    what = "shear: " + ", ".join(f"{axes[i]} += {num(f)}·{by_text}" for i, f in factors)
    extra = f", {ref_axis}_ref = {num(ref)}" if ref else ""
    name = f"SH{direction}({args([f for _, f in factors])}{extra})"
    return [Elementary(what, name, mx.shear(n, by, factors, ref))]


_OPERATIONS: dict[str, Op] = {"translate": _translate, "rotate": _rotate, "scale": _scale,
                              "reflect": _reflect, "shear": _shear}


def parse(spec: str, dim: int) -> Plan:
    """Parse ``spec`` for ``dim`` = 2 or 3 dimensions.

    Examples
    --------
    >>> plan = parse("translate 2,3; rotate 90", 2)
    >>> [(e.name, e.matrix[0]) for e in plan.steps]
    [('T(2, 3)', (1, 0, 2)), ('R(90°)', (0, -1, 0))]
    >>> parse("rotate 30 axis 0,0,0 1,1,1", 3).steps[2].name
    'Ry(β)'
    """
    spec = spec.strip().lower().replace("\u2212", "-").replace(":", " ")
    spec = re.sub(r"\s*([,=])\s*", r"\1", spec)
    items = [i.strip() for i in spec.split(";")]
    if len(items) > MAX_OPERATIONS:
        raise ParamError("SPEC", f"at most {MAX_OPERATIONS} operations", f"{len(items)} of them")
    steps: list[Elementary] = []
    derived: list[Derived] = []
    for item in items:
        words = Words(item)
        verb = words.take("an operation between ';'") if item else ";"
        op = _OPERATIONS.get(verb)
        if op is None:
            raise ParamError("SPEC", "an operation translate, rotate, scale, reflect or shear",
                             verb)
        steps += op(words, dim, derived)
        words.done()
    return Plan(dim, tuple(items), tuple(steps), tuple(derived))
