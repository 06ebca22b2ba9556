"""Flat, Gouraud and Phong shading of a triangle at a point on a scan line.

The hand method of Hearn & Baker: the scan line y = y_s meets two edges at
a (left) and b (right); values are interpolated *down the edges* and then
*across the span* to the point p = (x_p, y_s)::

    Q_a = Q_i (y_s − y_j)/(y_i − y_j) + Q_j (y_i − y_s)/(y_i − y_j)   (edge ViVj)
    Q_p = Q_a (x_b − x_p)/(x_b − x_a) + Q_b (x_p − x_a)/(x_b − x_a)

Decisions stated once
    *The problem's data* are the point and the triangle (``POINT TRIANGLE``;
    the older ``--triangle`` is still read).
    *flat*: one intensity for the whole triangle, by ``--rule``: ``mean``
    (I₁ + I₂ + I₃)/3 (the default: the value at the centroid), ``first``
    (V₁'s, as listings that light a polygon's first vertex) or ``last``
    (V₃'s: OpenGL's provoking vertex).
    *gouraud*: Q is the vertex intensity.  The step table is the span at
    integer x from ⌈x_a⌉ to ⌊x_b⌋, worked incrementally as H&B do:
    I_{x+1} = I_x + ΔI with ΔI = (I_b − I_a)/(x_b − x_a)
    (:func:`cgkit.algorithms.shade.span.span_step`); every value is an exact
    fraction.  The intensities are given (``--intensities``) or, H&B's first
    step, computed from vertex normals (``--normals`` with ``--light``,
    ``--eye`` and the material, as ``shade phong`` takes them; see
    :mod:`cgkit.algorithms.shade.lit`).  H&B's vertex normal is the unit
    vector of the sum of the normals of the faces meeting there: type that
    sum, and ``normalize`` yes (the default) makes it the unit average.
    Exact while every length is rational (3-4-5, 1-2-2); otherwise the
    vertex intensities are floats, and so is the span.
    *phong*: Q is the vertex normal (interpolated as given, then normalised
    when the lighting is evaluated).  Lights and the eye are *directions*
    (at infinity, so L and V are the same at every point and there is no
    attenuation); the lighting is :mod:`cgkit.algorithms.light.model`'s, with
    the same switches (``specular``, ``normalize``, ``clamp``).  The step
    table is N_a, N_b, then N_p from the row before's N_b.
    *The point* must lie on the span (inside the triangle or on its edge).
    Pixels (``result["pixels"]``) are the span's when y_s is an integer.

Glossary: V₁, V₂, V₃ the vertices as given; I₁, I₂, I₃ their intensities
(given, or lit from the normals);
N₁, N₂, N₃ their normals; y_s the scan line; x_a, x_b the span's ends;
x_p the point; ΔI the intensity step per pixel.

Examples
--------
>>> t = gouraud((4, 5), ((0, 0), (10, 0), (5, 10)),
...             intensities=(Fraction(1, 5), Fraction(3, 5), 1))
>>> t.constant("xa"), t.constant("Ia"), t.constant("Ip")
(Fraction(5, 2), Fraction(3, 5), Fraction(33, 50))
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from typing import TYPE_CHECKING, Annotated, Any

from cgkit.algorithms.light.conventions import SWITCHES, Model, model
from cgkit.algorithms.light.lights import LIGHTS, Light
from cgkit.algorithms.shade.lit import NORMALS, Lit, refuse_lighting, vertex_lighting
from cgkit.algorithms.shade.normals import Normals3, phong_step
from cgkit.algorithms.shade.slips import FLAT, GOURAUD, PHONG
from cgkit.algorithms.shade.span import (
    SpanStep,
    crossing_constants,
    edge_constant,
    pixels,
    row_marks,
    scan,
    shapes,
    span,
    span_constant,
    span_length,
    span_step,
    tri_text,
)
from cgkit.core.conventions import HB, Convention
from cgkit.core.errors import ParamError
from cgkit.core.exact import EXACT, Number, normalize
from cgkit.core.kinds import NUMBER, POSITIVE, ExactPoint, Positive, Real, as_list
from cgkit.core.params import Arg
from cgkit.core.records import columns
from cgkit.core.registry import ANIMATED, FIGURE, RASTER, algorithm
from cgkit.core.steps import unfold
from cgkit.core.trace import (
    DEFAULT_MAX_STEPS,
    Constant,
    Expr,
    Table,
    Trace,
    check_length,
    step_fields,
)
from cgkit.maths import triangles as tr
from cgkit.maths import vectors as v

if TYPE_CHECKING:
    from cgkit.algorithms.light.model import Lighting
    from cgkit.algorithms.shade.normalrows import NormalStep

# A list (docs/grammar.md): ``0.2,0.6,1`` or ``0.2 0.6 1``, as the A-buffer's intensities.
INTENSITIES = as_list(v.numbers(3, "three vertex intensities I1,I2,I3 >= 0, e.g. 0.2,0.6,1"))
RULE = v.choice("flat-rule", ("mean", "first", "last"))

Point = Annotated[ExactPoint, Arg("the point X,Y_S (its y is the scan line)")]
Triangle = Annotated[tuple[tr.Point, ...], tr.TRIANGLE,
                     Arg("the triangle's vertices 'V1 V2 V3'", ("--triangle",))]
Intensities = Annotated[tuple[Number, ...] | None, INTENSITIES]
Vector = Annotated[v.Vec | None, v.VEC3]
Normals = Annotated[tuple[v.Vec, ...] | None, NORMALS]
Lights = Annotated[tuple[Light, ...] | None, LIGHTS]
MaybeReal = Annotated[Number | None, NUMBER]


def _check_intensities(values: Sequence[Number] | None) -> Sequence[Number]:
    if values is None or len(values) != 3 or min(values) < 0:
        raise ParamError("--intensities", INTENSITIES.expected,
                         "(missing)" if values is None else ",".join(map(str, values)))
    return values


def _span_steps(a: tr.Crossing, b: tr.Crossing, ys: Number, ia: Number, ib: Number,
                max_steps: int, first: Number | None = None) -> tuple[Any, tuple[SpanStep, ...]]:
    """The span's context and rows (``first``: every pixel's I, for flat shading)."""
    n = span_length(a, b)
    check_length(n, max_steps)
    ctx = span(a, b, ys, ia, ib)
    if first is not None:
        ctx = type(ctx)(ctx.x0, ys, first, 0)
    return ctx, unfold(span_step, ctx, n)


def _flat_value(values: Sequence[Number], rule: str) -> tuple[Number, Constant]:
    """The one intensity by ``rule``, and the constant that says how it was found."""
    i1, i2, i3 = values
    if rule == "mean":
        value = normalize(Fraction(i1 + i2 + i3) / 3)
        return value, Constant("I", "I", "I", "(I₁ + I₂ + I₃)/3", value,
                               Expr("({a} + {b} + {c})/3", (("a", i1), ("b", i2), ("c", i3))),
                               note="the mean of the vertex intensities")
    value = i1 if rule == "first" else i3
    return value, Constant("I", "I", "I", "I₁" if rule == "first" else "I₃", value,
                           note="the first vertex's" if rule == "first"
                           else "the last (provoking) vertex's")


@algorithm("shade", "flat", "Flat (constant-intensity) shading",
           summary="Flat shading: one intensity (mean, first or last vertex) for every pixel of "
                   "the span.",
           example="4,5 '0,0 10,0 5,10' --intensities 0.2,0.6,1", step=span_step,
           pictures=RASTER | ANIMATED, slips=FLAT)
def flat(point: Point, triangle: Triangle, *,
         intensities: Annotated[Intensities, Arg("vertex intensities I1,I2,I3")],
         rule: Annotated[str, RULE, Arg("which intensity: mean, first or last vertex")] = "mean",
         max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Flat (constant) shading: one intensity for every pixel of the triangle.

    Examples
    --------
    >>> tri = ((0, 0), (10, 0), (5, 10))
    >>> flat((4, 5), tri, intensities=(Fraction(1, 5), Fraction(3, 5), 1)).result["intensity"]
    Fraction(3, 5)
    >>> flat((4, 5), tri, intensities=(Fraction(1, 5), Fraction(3, 5), 1),
    ...      rule="last").result["intensity"]
    1
    """
    values = _check_intensities(intensities)
    if rule not in ("mean", "first", "last"):
        raise ParamError("--rule", RULE.expected, rule)
    a, b = scan(point, triangle)
    value, constant = _flat_value(values, rule)
    ctx, steps = _span_steps(a, b, point[1], 0, 0, max_steps, first=value)
    return Trace.of(
        f"Flat shading of {tri_text(triangle)} at ({EXACT.format(point[0])}, "
        f"{EXACT.format(point[1])})",
        {"point": tuple(point), "triangle": tuple(tuple(p) for p in triangle),
         "intensities": tuple(values), "rule": rule},
        constants=(*crossing_constants(triangle, point[1], a, b), constant),
        columns=columns(SpanStep), steps=steps,
        result={"intensity": value, "xa": a.x, "xb": b.x, "pixels": pixels(steps, point[1]),
                "shapes": shapes(triangle, a, b, point), **row_marks(steps)},
        notes=(f"Rule: {rule}; every pixel of the triangle has I = {EXACT.format(value)}.",),
        context=ctx)



def _gouraud(point: tr.Point, triangle: Sequence[tr.Point], values: Sequence[Number],
             max_steps: int, lit: Lit | None = None) -> Trace:
    """The edge and span interpolation of the vertex intensities ``values``."""
    a, b = scan(point, triangle)
    xp, ys = point
    ia = tr.edge_value(values[a.i - 1], values[a.j - 1], triangle[a.i - 1][1],
                       triangle[a.j - 1][1], ys)
    ib = tr.edge_value(values[b.i - 1], values[b.j - 1], triangle[b.i - 1][1],
                       triangle[b.j - 1][1], ys)
    ip = tr.span_value(ia, ib, a.x, b.x, xp)
    constants = [*crossing_constants(triangle, ys, a, b),
                 edge_constant("Ia", "I_a", "I", a, triangle, values, ys, ia),
                 edge_constant("Ib", "I_b", "I", b, triangle, values, ys, ib)]
    notes = []
    if a.x != b.x:
        constants.append(Constant("dI", "ΔI", r"\Delta I", "(I_b − I_a)/(x_b − x_a)",
                                  span(a, b, ys, ia, ib).delta,
                                  Expr("({ib} − {ia})/({xb} − {xa})",
                                       (("ib", ib), ("ia", ia), ("xb", b.x), ("xa", a.x))),
                                  note="per pixel along the scan line"))
        constants.append(span_constant("Ip", "I_p", "I_a", "I_b", ia, ib, a.x, b.x, xp, ip))
    else:
        constants.append(Constant("Ip", "I_p", "I_p", "I_a", ip, note="the span is one point"))
        notes.append("The scan line meets the triangle in one point: I_p = I_a.")
    ctx, steps = _span_steps(a, b, ys, ia, ib, max_steps)
    return Trace.of(
        f"Gouraud shading of {tri_text(triangle)} at ({EXACT.format(xp)}, "
        f"{EXACT.format(ys)})",
        {"point": tuple(point), "triangle": tuple(tuple(p) for p in triangle),
         **(lit.params if lit else {"intensities": tuple(values)})},
        constants=(*(lit.constants if lit else ()), *constants),
        columns=columns(SpanStep), steps=steps,
        result={"intensity": ip, "xa": a.x, "xb": b.x, "Ia": ia, "Ib": ib,
                "edges": [f"V{a.i}V{a.j}", f"V{b.i}V{b.j}"], "pixels": pixels(steps, ys),
                **({"vertex_intensities": tuple(values)} if lit else {}),
                "shapes": shapes(triangle, a, b, point), **row_marks(steps)},
        tables=lit.tables if lit else (),
        notes=(*(lit.notes if lit else ()),
               f"Scan line y = {EXACT.format(ys)} crosses edge V{a.i}V{a.j} at a and edge "
               f"V{b.i}V{b.j} at b; the span's pixels are x = ⌈x_a⌉ … ⌊x_b⌋, "
               "I_{x+1} = I_x + ΔI.", *notes), context=ctx)


def _with(help: str) -> Arg:
    return Arg(help + " (with --normals)")


@algorithm("shade", "gouraud", "Gouraud shading",
           summary="Gouraud shading: intensities interpolated down the two edges, then across "
                   "the scan line, exactly; given, or lit at the vertices from vertex normals "
                   "(--normals with the lighting of shade phong).",
           example="4,5 '0,0 10,0 5,10' --intensities 0.2,0.6,1",
           examples=("4,5 '0,0 10,0 5,10' --normals '0,0,1 3,0,4 0,4,3' --light 1,2,2 "
                     "--eye 0,0,1 --ka 0.1 --kd 0.9 --ks 0 --ns 1",),
           switches=SWITCHES, step=span_step, pictures=RASTER | ANIMATED, slips=GOURAUD)
def gouraud(point: Point, triangle: Triangle, *,
            intensities: Annotated[Intensities, Arg(
                "vertex intensities I1,I2,I3 (or --normals and the lighting)")] = None,
            normals: Annotated[Normals, _with("vertex normals N1 N2 N3")] = None,
            eye: Annotated[Vector, _with("direction V to the eye")] = None,
            light: Annotated[Lights, _with("lights X,Y,Z or X,Y,Z,I (--light A B)")] = None,
            ka: Annotated[MaybeReal, _with("ambient coefficient k_a in [0, 1]")] = None,
            kd: Annotated[MaybeReal, _with("diffuse coefficient k_d in [0, 1]")] = None,
            ks: Annotated[MaybeReal, _with("specular coefficient k_s in [0, 1]")] = None,
            ns: Annotated[int | None, POSITIVE, _with("specular exponent n_s")] = None,
            ia: Annotated[Real, _with("ambient intensity I_a")] = 1,
            convention: Convention = HB, max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Gouraud shading: intensities down the two edges, across the span, at the point.

    The vertex intensities are ``intensities``, or the illumination model at
    each vertex with its normal from ``normals`` (then ``eye``, ``light``,
    ``ka``, ``kd``, ``ks`` and ``ns`` are needed, ``ia`` and the convention's
    lighting switches are the model's choices).

    Examples
    --------
    The span of y = 5 runs from 2.5 to 7.5; ΔI = (I_b − I_a)/5:

    >>> t = gouraud((4, 5), ((0, 0), (10, 0), (5, 10)),
    ...             intensities=(Fraction(1, 5), Fraction(3, 5), 1))
    >>> [(s.x, s.intensity) for s in t.steps]  # doctest: +NORMALIZE_WHITESPACE
    [(3, Fraction(31, 50)), (4, Fraction(33, 50)), (5, Fraction(7, 10)),
     (6, Fraction(37, 50)), (7, Fraction(39, 50))]

    From vertex normals of rational length, lit by L = (1, 2, 2) (|L| = 3),
    diffuse only: I_i = k_d N̂_i·L̂ = (2/3, 11/15, 14/15):

    >>> t = gouraud((4, 5), ((0, 0), (10, 0), (5, 10)), normals=((0, 0, 1), (3, 0, 4),
    ...             (0, 4, 3)), eye=(0, 0, 1), light=[Light(1, 2, 2)], ka=0, kd=1, ks=0, ns=1)
    >>> t.result["vertex_intensities"], t.constant("Ip")
    ((Fraction(2, 3), Fraction(11, 15), Fraction(14, 15)), Fraction(81, 100))
    """
    m = model(convention)
    if normals is None:
        refuse_lighting(eye, light, ka, kd, ks, ns, ia, m)
        return _gouraud(point, triangle, _check_intensities(intensities), max_steps)
    if intensities is not None:
        raise ParamError("--intensities", "either --intensities or --normals (with the "
                         "lighting), not both", "both")
    lit = vertex_lighting(normals, eye, light, ka, kd, ks, ns, ia, m)
    return _gouraud(point, triangle, lit.values, max_steps, lit)


def _phong_trace(s: Normals3, steps: tuple[NormalStep, ...], lit: Lighting,
                 params: dict[str, Any], notes: list[str], m: Model) -> Trace:
    from cgkit.algorithms.light.model import columns as light_columns
    from cgkit.algorithms.light.worksheet import WORKSHEET_COLUMNS
    from cgkit.algorithms.shade.normalrows import NormalStep

    xp, ys = s.point
    return Trace.of(
        f"Phong shading of {tri_text(s.triangle)} at ({EXACT.format(xp)}, "
        f"{EXACT.format(ys)})",
        {"point": tuple(s.point), "triangle": tuple(tuple(p) for p in s.triangle), **params},
        constants=(*crossing_constants(s.triangle, ys, s.a, s.b),
                   Constant("intensity", "I_p", "I_p", "k_a I_a + Σ I_l", lit.total,
                            Expr(" + ".join(["{amb}", *(f"{{i{r.k}}}" for r in lit.steps)]),
                                 (("amb", lit.ambient),
                                  *((f"i{r.k}", r.contribution) for r in lit.steps))))),
        columns=columns(NormalStep), steps=steps,
        result={"intensity": lit.total, "normal": steps[2].N, "unit_normal": lit.N,
                "pixels": [], "shapes": shapes(s.triangle, s.a, s.b, s.point),
                "marks": [{"role": "step", "kind": "point", "points": [(r.x, ys)],
                           "step": r.k, "until": r.k, "name": "where this row's normal is"}
                          for r in steps]},
        tables=(Table("lights", f"Lighting at p with N = N_p (model: {m.specular})",
                      light_columns(m, False), tuple(step_fields(r) for r in lit.steps)),
                Table("worksheet", "Worksheet of the lighting at p", WORKSHEET_COLUMNS,
                      tuple(lit.worksheet))),
        notes=tuple(notes), context=s)


@algorithm("shade", "phong", "Phong shading",
           summary="Phong shading: normals interpolated down the edges and across the scan "
                   "line, then the illumination model at the point.",
           example="5,5 '0,0 10,0 5,10' --normals '0,0,1 0,0,1 0,0.6,0.8' --eye 0,0,1 "
                   "--light 0,0,1 --ka 0 --kd 1 --ks 0 --ns 1",
           switches=SWITCHES, step=phong_step, pictures=FIGURE | ANIMATED,
           slips=PHONG)
def phong_shading(point: Point, triangle: Triangle, *,
                  normals: Annotated[Normals, Arg("vertex normals N1 N2 N3")],
                  eye: Annotated[Vector, Arg("direction V to the eye")],
                  light: Annotated[Lights, Arg("lights X,Y,Z or X,Y,Z,I (--light A B)")],
                  ka: Annotated[Real, Arg("ambient coefficient k_a in [0, 1]")],
                  kd: Annotated[Real, Arg("diffuse coefficient k_d in [0, 1]")],
                  ks: Annotated[Real, Arg("specular coefficient k_s in [0, 1]")],
                  ns: Annotated[Positive, Arg("specular exponent n_s")],
                  ia: Annotated[Real, Arg("ambient intensity I_a")] = 1,
                  convention: Convention = HB) -> Trace:
    """Phong shading: normals down the edges and across the span, then the lighting at p.

    Examples
    --------
    Normals (0, 0, 1) at the base and (0, 0.6, 0.8) at the apex; halfway up the
    triangle N_p = (0, 0.3, 0.9):

    >>> t = phong_shading((5, 5), ((0, 0), (10, 0), (5, 10)),
    ...                   normals=((0, 0, 1), (0, 0, 1), (0, Fraction(3, 5), Fraction(4, 5))),
    ...                   eye=(0, 0, 1), light=[Light(0, 0, 1)], ka=0, kd=1, ks=0, ns=1)
    >>> t.steps[2].N
    (0, Fraction(3, 10), Fraction(9, 10))
    >>> round(t.result["intensity"], 6)  # N̂·L = 0.9/√0.9 = √0.9
    0.948683
    """
    if normals is None or len(normals) != 3 or not all(any(n) for n in normals):
        raise ParamError("--normals", NORMALS.expected, normals)
    a, b = scan(point, triangle)
    s = Normals3(tuple(triangle), tuple(normals), a, b, point)
    steps = unfold(phong_step, s, 3)
    if not any(steps[2].N):
        raise ParamError("--normals", "normals whose interpolation at the point is not zero",
                         normals)
    # The model is imported here, not with this module: flat and Gouraud shading of given
    # intensities (declared beside this command) light nothing.
    from cgkit.algorithms.light import model as lm

    m = model(convention)
    assert eye is not None and light is not None
    lit = lm.illuminate(steps[2].N, (0, 0, 0), eye, tuple(Light(*lt) for lt in light),
                        lm.Material(ka, kd, ks, ns, ia), m)
    notes = ["N_a, N_b: N = N_i (y_s − y_j)/(y_i − y_j) + N_j (y_i − y_s)/(y_i − y_j) per "
             "component; N_p = N_a (x_b − x_p)/(x_b − x_a) + N_b (x_p − x_a)/(x_b − x_a).",
             "Lights and the eye are directions (at infinity): L and V are the same at every "
             "point, no attenuation.", lm.model_note(m), *lit.notes]
    if any(v.dot(n, n) != 1 for n in normals):
        notes.append("A vertex normal is not a unit vector; it is interpolated as given.")
    params = {"normals": tuple(normals), "eye": eye, "light": tuple(tuple(lt) for lt in light),
              "ka": ka, "kd": kd, "ks": ks, "ns": ns, "ia": ia}
    return _phong_trace(s, steps, lit, params, notes, m)
