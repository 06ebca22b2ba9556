"""Barycentric interpolation of texture coordinates at a point of a screen triangle.

Decisions stated once
    *Weights* are those of :func:`cgkit.maths.triangles.barycentric`:
    λ_i = D(the triangle with P in place of V_i)/D, D twice the signed area,
    exact fractions.  A point outside the triangle has a negative weight: its
    UV is extrapolated and a note says so.
    *UV*: (u, v) = λ₁(u₁, v₁) + λ₂(u₂, v₂) + λ₃(u₃, v₃); with ``--texture``
    also its texel, as :func:`cgkit.algorithms.texture.texture.texel_constants`
    finds it.
    *Parameters.*  The point, the triangle and its vertices' UVs are the
    problem's data, positional in that order (each list one quoted word: a
    command with two positional lists takes each as one word);
    ``--triangle`` and ``--uv`` still work.

A row per vertex (:func:`weight_step`): the vertex and its UV as given, its
weight λ_i, and its share λ_i(u_i, v_i) from that weight, so a wrong λ
carries forward to its share.

Glossary: P the point; V_i the vertices, (u_i, v_i) their texture
coordinates; λ_i barycentric weights; D twice the triangle's signed area.

Examples
--------
>>> t = barycentric_uv((4, 3), ((1, 1), (7, 2), (3, 6)), ((0, 0), (1, 0), (Fraction(1, 2), 1)))
>>> [str(s.weight) for s in t.steps], t.result["uv"]
(['2/7', '11/28', '9/28'], (Fraction(31, 56), Fraction(9, 28)))
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated, Any

from cgkit.algorithms.texture.slips import BARYCENTRIC
from cgkit.algorithms.texture.texture import check_texture, texel_constants
from cgkit.core.conventions import HB, Convention
from cgkit.core.errors import ParamError
from cgkit.core.exact import EXACT, Number, normalize
from cgkit.core.kinds import EXACT_POINT, RESOLUTION, Kind, as_list, parse_exact_point
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Constant, Expr, Trace
from cgkit.maths import triangles as tr
from cgkit.maths import vectors as v

UVS = as_list(Kind("polygon",  # a list of points: assignment specs spell it U,V U,V U,V
                   "'U,V U,V U,V'", "three texture coordinates 'U,V U,V U,V'",
                   v.words(parse_exact_point, 3, 3)))


@dataclass(frozen=True, slots=True)
class WeightStep:
    """One vertex: its UV, its barycentric weight and its share of the interpolated UV."""

    k: int = column("i", aliases=("k", "vertexno"))
    vertex: tr.Point = column("V_i", kind="point", given=True, aliases=("vertex", "vi"),
                              meaning="the vertex V_i")
    uv: tr.Point = column("(u_i, v_i)", kind="point", given=True,
                          aliases=("uv", "(u,v)", "texcoord", "texturecoordinates"),
                          meaning="the vertex's texture coordinates")
    weight: Number = column("λ_i", r"\lambda_i", aliases=("weight", "lambda", "λ", "w"),
                            meaning="the barycentric weight D(… P …)/D")
    share: tr.Point = column("λ_i(u_i, v_i)", r"\lambda_i (u_i, v_i)", kind="point",
                             aliases=("share", "λ(u,v)", "lambda(u,v)", "weighted"),
                             meaning="the vertex's share λ_i(u_i, v_i) of (u, v)")


@dataclass(frozen=True, slots=True)
class Weights:
    """What every vertex's row works from: the triangle, the UVs and the weights."""

    triangle: tuple[tr.Point, tr.Point, tr.Point]
    uv: tuple[tr.Point, tr.Point, tr.Point]
    weights: tuple[Number, Number, Number]


def weight_step(b: Weights, prev: WeightStep | None, i: int, work: Work) -> WeightStep:
    """Row i: vertex i + 1, its UV, its weight and its share of the UV.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> b = Weights(((0, 0), (4, 0), (0, 4)), ((0, 0), (1, 0), (0, 1)),
    ...             (Fraction(1, 2), Fraction(1, 4), Fraction(1, 4)))
    >>> weight_step(b, None, 1, PLAIN).share
    (Fraction(1, 4), 0)
    """
    vertex = work("vertex", lambda: b.triangle[i])
    uv = work("uv", lambda: b.uv[i])
    weight = work("weight", lambda: b.weights[i])
    share = work("share", lambda: (_n(weight * uv[0]), _n(weight * uv[1])))
    return WeightStep(i + 1, vertex, uv, weight, share)


def _n(x: Number) -> Number:
    return x if isinstance(x, float) else normalize(Fraction(x))


@algorithm("texture", "barycentric", "Barycentric interpolation of texture coordinates",
           summary="Barycentric weights of a point in a triangle, exactly, and the "
                   "interpolated (u, v) (and texel).",
           example="1,1 '0,0 4,0 0,4' '0,0 1,0 0,1'", step=weight_step,
           pictures=FIGURE | ANIMATED, slips=BARYCENTRIC)
def barycentric_uv(point: Annotated[tr.Point, EXACT_POINT, Arg("the point X,Y in the triangle")],
                   triangle: Annotated[Sequence[tr.Point], tr.TRIANGLE,
                                       Arg("the triangle's vertices 'V1 V2 V3'",
                                           ("--triangle",))],
                   uv: Annotated[Sequence[tr.Point], UVS,
                                 Arg("the vertices' texture coordinates 'U,V U,V U,V'",
                                     ("--uv",))], *,
                   texture: Annotated[tuple[int, int] | None, RESOLUTION,
                                      Arg("a texture size WxH for the texel (optional)")]
                   = None, convention: Convention = HB,
                   max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Barycentric interpolation of vertex UVs at a point of a screen triangle.

    Parameters
    ----------
    point : (Number, Number)
        The point P.
    triangle, uv : three (Number, Number) each
        The vertices V₁ V₂ V₃ and their texture coordinates.
    texture : (int, int), optional
        A texture's W × H: the texel of (u, v) too.
    convention : Convention
        Not consulted: no textbook disagreement is met.
    max_steps : int
        Unused (three rows).

    Examples
    --------
    >>> t = barycentric_uv((1, 1), ((0, 0), (4, 0), (0, 4)), ((0, 0), (1, 0), (0, 1)))
    >>> [s.weight for s in t.steps], t.result["uv"]
    ([Fraction(1, 2), Fraction(1, 4), Fraction(1, 4)], (Fraction(1, 4), Fraction(1, 4)))
    """
    tr.check_triangle(triangle, "TRIANGLE")
    if uv is None or len(uv) != 3:
        raise ParamError("UV", UVS.expected, "(missing)" if uv is None else len(uv))
    v1, v2, v3 = triangle
    d = tr.doubled_area(v1, v2, v3)
    weights = tr.barycentric(triangle, point)
    ctx = Weights((_pt(v1), _pt(v2), _pt(v3)), (_pt(uv[0]), _pt(uv[1]), _pt(uv[2])), weights)
    steps = unfold(weight_step, ctx, 3)
    u = _n(sum((s.share[0] for s in steps), start=Fraction(0)))
    vv = _n(sum((s.share[1] for s in steps), start=Fraction(0)))
    constants = [*_weight_constants(triangle, point, d, weights), *_uv_constants(steps, u, vv)]
    if texture is not None:
        constants += texel_constants(u, vv, check_texture(texture))
    result = _result(triangle, point, steps, weights, (u, vv))
    if texture is not None:
        result["texel"] = (int(constants[-2].value), int(constants[-1].value))
    x, y = point
    return Trace.of(
        f"Barycentric UV at ({EXACT.format(x)}, {EXACT.format(y)})",
        {"point": tuple(point), "triangle": tuple(tuple(p) for p in triangle),
         "uv": tuple(tuple(p) for p in uv), "texture": texture},
        constants=tuple(constants), columns=columns(WeightStep), steps=steps, result=result,
        notes=_notes(triangle, weights), context=ctx)


def _notes(triangle: Sequence[tr.Point], weights: Sequence[Number]) -> tuple[str, ...]:
    """The weights' two checks (they sum to 1 and rebuild P), and a warning for outside."""
    notes = [f"λ₁ + λ₂ + λ₃ = {EXACT.format(normalize(Fraction(sum(weights))))}; "
             f"λ₁V₁ + λ₂V₂ + λ₃V₃ = ({EXACT.format(_combine(triangle, weights, 0))}, "
             f"{EXACT.format(_combine(triangle, weights, 1))}) = P."]
    if min(weights) < 0:
        notes.append("A weight is negative: the point is outside the triangle and its UV is "
                     "extrapolated.")
    return tuple(notes)


def _pt(p: Sequence[Number]) -> tr.Point:
    return p[0], p[1]


def _weight_constants(triangle: Sequence[tr.Point], point: tr.Point, d: Number,
                      weights: Sequence[Number]) -> list[Constant]:
    """D and each λ_i = D(the triangle with P for V_i)/D."""
    v1, v2, v3 = triangle
    out = [Constant("D", "D", "D", "(x₂ − x₁)(y₃ − y₁) − (x₃ − x₁)(y₂ − y₁)", d,
                    _area_expr(v1, v2, v3), note="twice the signed area")]
    names = ("P V₂ V₃", "V₁ P V₃", "V₁ V₂ P")
    corners = ((point, v2, v3), (v1, point, v3), (v1, v2, point))
    for k, (name, tri, lam) in enumerate(zip(names, corners, weights, strict=True), 1):
        out.append(Constant(f"l{k}", f"λ{'₁₂₃'[k - 1]}", f"\\lambda_{k}", f"D({name})/D", lam,
                            Expr("{a}/{d}", (("a", tr.doubled_area(*tri)), ("d", d)))))
    return out


def _uv_constants(steps: Sequence[WeightStep], u: Number, vv: Number) -> list[Constant]:
    """u and v, each the sum of the three shares."""
    return [Constant("u", "u", "u", "λ₁u₁ + λ₂u₂ + λ₃u₃", u,
                     Expr("{a} + {b} + {c}", tuple(zip("abc", (s.share[0] for s in steps),
                                                       strict=True)))),
            Constant("v", "v", "v", "λ₁v₁ + λ₂v₂ + λ₃v₃", vv,
                     Expr("{a} + {b} + {c}", tuple(zip("abc", (s.share[1] for s in steps),
                                                       strict=True))))]


def _result(triangle: Sequence[tr.Point], point: tr.Point, steps: Sequence[WeightStep],
            weights: Sequence[Number], uv: tuple[Number, Number]) -> dict[str, Any]:
    """(u, v), the weights, and the pictures: the triangle, P and each row's vertex."""
    return {"uv": uv, "weights": weights, "pixels": [],
            "shapes": [{"role": "original", "kind": "polygon",
                        "points": [tuple(p) for p in triangle], "name": "triangle",
                        "labels": ["V₁", "V₂", "V₃"]},
                       {"role": "result", "kind": "point", "points": [tuple(point)],
                        "name": "P", "labels": ["P"]}],
            "marks": [{"role": "step", "kind": "point", "step": s.k - 1, "until": s.k - 1,
                       "points": [tuple(s.vertex)], "name": "vertex of this row",
                       "labels": [f"λ = {EXACT.format(s.weight)}"]} for s in steps]}


def _combine(tri: Sequence[tr.Point], weights: Sequence[Number], axis: int) -> Number:
    return normalize(sum((Fraction(w) * p[axis] for w, p in zip(weights, tri, strict=True)),
                         start=Fraction(0)))


def _area_expr(a: tr.Point, b: tr.Point, c: tr.Point) -> Expr:
    return Expr("({x2} − {x1})·({y3} − {y1}) − ({x3} − {x1})·({y2} − {y1})",
                (("x1", a[0]), ("y1", a[1]), ("x2", b[0]), ("y2", b[1]), ("x3", c[0]),
                 ("y3", c[1])))
