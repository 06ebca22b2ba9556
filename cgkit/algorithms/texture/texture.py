"""Texture mapping: a 3-D point to (u, v) and to its texel.

Decisions stated once
    *The object.*  Mappings are for an object centred at C (default the
    origin) with half-size h (default 1): d = P − C.  (u, v) lie in [0, 1]²
    with v pointing up, like y.
    *planar* (onto the xy plane, along z): u = (d_x/h + 1)/2,
    v = (d_y/h + 1)/2; the point must have |d_x|, |d_y| ≤ h.
    *cylindrical* (axis z): θ = atan2(d_y, d_x) taken in [0, 2π),
    u = θ/(2π), v = (d_z/h + 1)/2; |d_z| ≤ h and the point off the axis.
    *spherical*: θ as above, φ = arccos(d_z/|d|) in [0, π] from the +z
    pole, u = θ/(2π), v = 1 − φ/π (v = 1 at the +z pole; at a pole θ = 0).
    *cube*: OpenGL's cube-map table.  The major axis is the component of
    largest |d| (a tie goes to x, then y, then z); its face is +x … −z and
    (s_c, t_c, m_a) are (−d_z, −d_y, d_x) for +x, (d_z, −d_y, d_x) for −x,
    (d_x, d_z, d_y) for +y, (d_x, −d_z, d_y) for −y, (d_x, −d_y, d_z) for +z,
    (−d_x, −d_y, d_z) for −z; u = (s_c/|m_a| + 1)/2, v = (t_c/|m_a| + 1)/2.
    *Texels* of a W×H texture: s = u·W, t = v·H, texel (i, j) = (min(⌊s⌋,
    W − 1), min(⌊t⌋, H − 1)) with j counted from the bottom row (the image
    row from the top is H − 1 − j); u = 1 is the last texel, not one past it.
    *Exactness.*  Planar and cube values are exact fractions; cylindrical
    and spherical use atan2 and arccos, so they are floats.
    *Parameters.*  The point is the problem's data; the mapping, the centre
    (``--center``, also ``--centre``), the half-size (``--half-size``,
    formerly ``--size``, which elsewhere is a screen's size) and the texture
    frame it.

The table's one row (:func:`map_step`): (u, v) from the mapping, then
s = u·W and t = v·H from them, then the texel from s and t, so a slip in u
carries forward to s and i.  Barycentric UVs are in
:mod:`cgkit.algorithms.texture.barycentric`.

Glossary: P the point, C the centre, d = P − C, h half-size; θ azimuth,
φ polar angle; m_a major-axis component, s_c, t_c face coordinates;
s, t texel-space coordinates, (i, j) the texel.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated

from cgkit.algorithms.texture.slips import TEXTURE_MAP
from cgkit.core.conventions import HB, Convention
from cgkit.core.errors import ParamError
from cgkit.core.exact import EXACT, Number, normalize
from cgkit.core.kinds import NUMBER, RESOLUTION
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Constant, Expr, Trace
from cgkit.maths import vectors as v

MAPPINGS = ("planar", "cylindrical", "spherical", "cube")
MAPPING = v.choice("mapping", MAPPINGS)
MAX_TEXTURE = 1 << 16

CUBE_FACES: dict[str, tuple[tuple[int, int], tuple[int, int], int]] = {
    # face: ((sign, axis) of s_c, (sign, axis) of t_c, axis of m_a) -- OpenGL's table
    "+x": ((-1, 2), (-1, 1), 0), "-x": ((1, 2), (-1, 1), 0),
    "+y": ((1, 0), (1, 2), 1), "-y": ((1, 0), (-1, 2), 1),
    "+z": ((1, 0), (-1, 1), 2), "-z": ((-1, 0), (-1, 1), 2),
}


@dataclass(frozen=True, slots=True)
class MapStep:
    """The mapped point: (u, v), texel-space (s, t) and the texel (i, j)."""

    k: int = column("k")
    face: str = column("face", r"\text{face}", kind="text", aliases=("cubeface", "side"),
                       meaning="the cube face the major axis points to (cube mapping)")
    u: Number = column("u", meaning="the texture coordinate u in [0, 1]")
    v: Number = column("v", meaning="the texture coordinate v in [0, 1], up like y")
    s: Number = column("s", aliases=("u·w", "uw", "s=uw"), meaning="s = u·W, in texels")
    t: Number = column("t", aliases=("v·h", "vh", "t=vh"), meaning="t = v·H, in texels")
    i: int = column("i", aliases=("texelx", "column", "col"),
                    meaning="the texel column min(⌊s⌋, W − 1)")
    j: int = column("j", aliases=("texely", "row"),
                    meaning="the texel row from the bottom, min(⌊t⌋, H − 1)")


@dataclass(frozen=True, slots=True)
class Mapped:
    """What the row works from: the mapped (u, v), its cube face and the texture's size."""

    face: str
    u: Number
    v: Number
    size: tuple[int, int]


def map_step(m: Mapped, prev: MapStep | None, k: int, work: Work) -> MapStep:
    """The row: (u, v) as mapped, s = u·W and t = v·H, the texel from s and t.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> map_step(Mapped("+x", Fraction(5, 8), Fraction(1, 4), (64, 64)), None, 0, PLAIN)
    MapStep(k=0, face='+x', u=Fraction(5, 8), v=Fraction(1, 4), s=40, t=16, i=40, j=16)
    """
    w, h = m.size
    face = work("face", lambda: m.face)
    u = work("u", lambda: m.u)
    vv = work("v", lambda: m.v)
    s = work("s", lambda: _n(u * w))
    t = work("t", lambda: _n(vv * h))
    i = work("i", lambda: min(math.floor(s), w - 1))
    j = work("j", lambda: min(math.floor(t), h - 1))
    return MapStep(k, face, u, vv, s, t, i, j)


def _n(x: Number) -> Number:
    return x if isinstance(x, float) else normalize(Fraction(x))


def _abs(x: Number) -> Number:
    """|x| (the union type has no typed ``abs``)."""
    return -x if x < 0 else x


def check_texture(texture: tuple[int, int] | None) -> tuple[int, int]:
    """The texture's W × H, refused when missing or over 65536 texels a side."""
    if texture is None:
        raise ParamError("--texture", RESOLUTION.expected, "(missing)")
    if max(texture) > MAX_TEXTURE:
        raise ParamError("--texture", f"a texture at most {MAX_TEXTURE} texels a side",
                         f"{texture[0]}x{texture[1]}")
    return texture


def texel_constants(u: Number, vv: Number, size: tuple[int, int]) -> list[Constant]:
    """s = u·W, t = v·H and the texel (i, j), clamped so that u = 1 is the last texel."""
    w, h = size
    s, t = _n(u * w), _n(vv * h)
    i, j = min(math.floor(s), w - 1), min(math.floor(t), h - 1)
    return [Constant("s", "s", "s", "u·W", s, Expr("{u}·{w}", (("u", u), ("w", w)))),
            Constant("t", "t", "t", "v·H", t, Expr("{v}·{h}", (("v", vv), ("h", h)))),
            Constant("i", "i", "i", "min(⌊s⌋, W − 1)", i,
                     Expr("min(⌊{s}⌋, {w} − 1)", (("s", s), ("w", w))), note="texel column"),
            Constant("j", "j", "j", "min(⌊t⌋, H − 1)", j,
                     Expr("min(⌊{t}⌋, {h} − 1)", (("t", t), ("h", h))),
                     note="texel row from the bottom")]


def _angle_constants(d: v.Vec, spherical: bool) -> tuple[list[Constant], Number, Number | None]:
    if d[0] == 0 and d[1] == 0 and not spherical:
        raise ParamError("POINT", "a point off the cylinder's axis", d)
    theta = math.atan2(d[1], d[0]) % (2 * math.pi)
    out = [Constant("theta", "θ", r"\theta", "atan2(d_y, d_x) in [0, 2π)", theta,
                    Expr("atan2({y}, {x})", (("y", d[1]), ("x", d[0]))), unit="rad")]
    if not spherical:
        return out, theta, None
    r = v.length(d)
    phi = math.acos(max(-1.0, min(1.0, float(v.div(d[2], r)))))
    out += [Constant("r", "|d|", "|d|", "√(d·d)", r, Expr(
                "√({x}² + {y}² + {z}²)", (("x", d[0]), ("y", d[1]), ("z", d[2])))),
            Constant("phi", "φ", r"\phi", "arccos(d_z/|d|)", phi,
                     Expr("arccos({z}/{r})", (("z", d[2]), ("r", r))), unit="rad")]
    return out, theta, phi


@algorithm("texture", "map", "Texture mapping of a 3-D point",
           summary="Planar, cylindrical, spherical or cube mapping of a point to (u, v), then "
                   "its texel in a W×H texture.",
           example="1,0.5,-0.25 --mapping cube --texture 64x64", step=map_step,
           slips=TEXTURE_MAP)
def map_point(point: Annotated[v.Vec, v.VEC3, Arg("the point P = X,Y,Z on the object")], *,
              mapping: Annotated[str, MAPPING, Arg("planar, cylindrical, spherical or cube")]
              = "planar",
              center: Annotated[v.Vec, v.VEC3, Arg("the object's centre C", ("--centre",))]
              = (0, 0, 0),
              half_size: Annotated[Number, NUMBER,
                                   Arg("the object's half-size h (planar, cylindrical)",
                                       ("--size",))] = 1,
              texture: Annotated[tuple[int, int], RESOLUTION,
                                 Arg("the texture's size WxH in texels")] = (256, 256),
              convention: Convention = HB, max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Map a 3-D point to (u, v) and to the texel of a W×H texture.

    Parameters
    ----------
    point : (Number, Number, Number)
        The point P on the object.
    mapping : {"planar", "cylindrical", "spherical", "cube"}
        The mapping (see the module docstring).
    center, half_size : (Number, Number, Number), Number
        The object's centre C and half-size h.
    texture : (int, int)
        The texture's W × H in texels.
    convention : Convention
        Not consulted: no textbook disagreement is met.
    max_steps : int
        Unused (one row).

    Examples
    --------
    The point (1, 1/2, −1/4) of the unit cube lies on the +x face:

    >>> t = map_point((1, Fraction(1, 2), Fraction(-1, 4)), mapping="cube", texture=(64, 64))
    >>> s = t.steps[0]
    >>> s.face, s.u, s.v, (s.i, s.j)
    ('+x', Fraction(5, 8), Fraction(1, 4), (40, 16))
    """
    if mapping not in MAPPINGS:
        raise ParamError("--mapping", MAPPING.expected, mapping)
    if (size := half_size) <= 0:
        raise ParamError("--half-size", "a half-size h > 0", size)
    w, h = check_texture(texture)
    d = v.sub(point, center)
    constants, face, u, vv = _uv(mapping, d, point, size)
    texel = texel_constants(u, vv, (w, h))
    mapped = Mapped(face, u, vv, (w, h))
    (step,) = unfold(map_step, mapped, 1)
    shown = tuple(c for c in columns(MapStep) if c.key != "face" or mapping == "cube")
    notes = [f"d = P − C = {_vec(d)}; texel (i, j) counts j from the bottom row "
             f"(image row {h - 1 - step.j} from the top)."]
    if mapping == "spherical" and d[0] == 0 and d[1] == 0:
        notes.append("The point is at a pole: θ is taken as 0.")
    return Trace.of(
        f"{mapping.capitalize()} mapping of {_vec(point)} onto a {w}×{h} texture",
        {"point": point, "mapping": mapping, "center": center, "half_size": size,
         "texture": (w, h)},
        constants=(*constants, *texel), columns=shown, steps=(step,),
        result={"uv": (u, vv), "texel": (step.i, step.j), "face": face or None,
                "exact": v.is_exact([u, vv]), "pixels": []},
        notes=tuple(notes), context=mapped)


def _vec(a: Sequence[Number]) -> str:
    return "(" + ", ".join(EXACT.format(x) for x in a) + ")"


UV = tuple[list[Constant], str, Number, Number]
"""A mapping's constants, its cube face ("" for the others), u and v."""


def _uv(mapping: str, d: v.Vec, point: v.Vec, size: Number) -> UV:
    """(u, v) of d = P − C under ``mapping``, refusing a point the mapping does not take."""
    if mapping == "planar":
        if max(_abs(d[0]), _abs(d[1])) > size:
            raise ParamError("POINT", "a point with |x − c_x| ≤ h and |y − c_y| ≤ h", point)
        return _planar(d, size)
    if mapping == "cylindrical" and _abs(d[2]) > size:
        raise ParamError("POINT", "a point with |z − c_z| ≤ h", point)
    if not any(d):
        raise ParamError("POINT", "a point other than the centre", point)
    return _cube(d) if mapping == "cube" else _angular(d, size, mapping == "spherical")


def _planar(d: v.Vec, size: Number) -> UV:
    """Onto the xy plane along z: u = (d_x/h + 1)/2, v = (d_y/h + 1)/2."""
    u = _n(Fraction(Fraction(d[0]) / size + 1) / 2)
    vv = _n(Fraction(Fraction(d[1]) / size + 1) / 2)
    return [Constant("u", "u", "u", "(d_x/h + 1)/2", u,
                     Expr("({x}/{h} + 1)/2", (("x", d[0]), ("h", size)))),
            Constant("v", "v", "v", "(d_y/h + 1)/2", vv,
                     Expr("({y}/{h} + 1)/2", (("y", d[1]), ("h", size))))], "", u, vv


def _cube(d: v.Vec) -> UV:
    """OpenGL's cube map: the face of the major axis, then its (s_c, t_c) over |m_a|."""
    axis = max(range(3), key=lambda a: _abs(d[a]))  # max keeps the first of equals
    face = ("+" if d[axis] > 0 else "-") + "xyz"[axis]
    (ss, sa), (ts, ta), _ = CUBE_FACES[face]
    sc, tc, ma = _n(ss * d[sa]), _n(ts * d[ta]), d[axis]
    u = _n((Fraction(sc) / _abs(ma) + 1) / 2)
    vv = _n((Fraction(tc) / _abs(ma) + 1) / 2)
    sign = {1: "", -1: "−"}
    return [Constant("ma", "m_a", "m_a", f"d_{'xyz'[axis]}", ma, note=f"face {face}"),
            Constant("sc", "s_c", "s_c", f"{sign[ss]}d_{'xyz'[sa]}", sc),
            Constant("tc", "t_c", "t_c", f"{sign[ts]}d_{'xyz'[ta]}", tc),
            Constant("u", "u", "u", "(s_c/|m_a| + 1)/2", u,
                     Expr("({s}/{m} + 1)/2", (("s", sc), ("m", _abs(ma))))),
            Constant("v", "v", "v", "(t_c/|m_a| + 1)/2", vv,
                     Expr("({t}/{m} + 1)/2", (("t", tc), ("m", _abs(ma)))))], face, u, vv


def _angular(d: v.Vec, size: Number, spherical: bool) -> UV:
    """Cylindrical or spherical: u = θ/(2π); v from d_z (cylinder) or from φ (sphere)."""
    angles, theta, phi = _angle_constants(d, spherical)
    u = theta / (2 * math.pi)
    constants = [*angles, Constant("u", "u", "u", "θ/(2π)", u, Expr("{t}/(2π)", (("t", theta),)))]
    if phi is None:
        vv: Number = _n(Fraction(Fraction(d[2]) / size + 1) / 2)
        constants.append(Constant("v", "v", "v", "(d_z/h + 1)/2", vv,
                                  Expr("({z}/{h} + 1)/2", (("z", d[2]), ("h", size)))))
    else:
        vv = 1 - phi / math.pi
        constants.append(Constant("v", "v", "v", "1 − φ/π", vv,
                                  Expr("1 − {p}/π", (("p", phi),))))
    return constants, "", u, vv
