"""The basic illumination model at one surface point: one step per light.

Hearn & Baker's model for a surface point P with normal N seen from the eye E::

    I = k_a I_a + Σ_l f_att,l · I_l · (k_d (N·L) + k_s (R·V)^n_s)
    R = 2(N·L)N − L,   f_att = min(1, 1/(a0 + a1 d + a2 d²))

Decisions stated once (the ``specular``, ``normalize`` and ``clamp``
switches of :mod:`cgkit.algorithms.light.conventions`, Hearn & Baker's
choice first)
    *specular* ``phong``: (R·V)^n_s with the reflection vector R (H&B's
    Phong model); ``blinn``: (N·H)^n_s with the halfway vector H = (L + V) /
    |L + V| (H&B's simplified Phong model; H is always normalised).
    *normalize* ``yes``: N, L and V are made unit vectors (H&B: all unit);
    ``no``: they are used as given.
    *clamp* ``yes``: a light behind the surface (N·L ≤ 0) adds no diffuse and
    no specular term, and a negative R·V (N·H) adds no specular term (H&B's
    max(0, ·)); ``no``: the dot products are used as they are.
    *Directions.*  L = P_light − P points from the surface to the light and
    V = E − P to the eye; with P = (0, 0, 0) (the default) a light's
    position is its direction.
    *Attenuation* uses d = |P_light − P|; (a0, a1, a2) = (1, 0, 0) means none
    (f_att = 1, d is not needed).  With a1 = 0, f_att is computed from d² and
    stays exact.
    *Exactness.*  Exact fractions throughout when every length is rational
    (|(1, 2, 2)| = 3); otherwise the values from the irrational length on are
    floats.
    *The step* is one light's row: L, d, f_att, N·L, R (or H), R·V (or N·H),
    the power, each term and the contribution, each cell from the cells
    before it in the row (a slip in N·L carries into R, the diffuse term and
    the contribution).  The worksheet lines are written from the rows.

Glossary: N surface normal; L direction to a light; V direction to the eye;
R reflection of L about N; H halfway vector; k_a, k_d, k_s ambient, diffuse
and specular reflection coefficients; n_s specular exponent; I_a ambient
intensity; I_l the intensity of light l; d distance to the light; f_att its
attenuation; l (column ``k``) the light's number.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any, NamedTuple

from cgkit.algorithms.light.conventions import Model
from cgkit.algorithms.light.lights import LIGHT, LIGHTS, MAX_LIGHTS, Light, parse_light
from cgkit.core.errors import ParamError
from cgkit.core.exact import Number, normalize
from cgkit.core.records import column
from cgkit.core.records import columns as record_columns
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import Column
from cgkit.maths import vectors as v

__all__ = ["ATTENUATION", "HB_MODEL", "LIGHT", "LIGHTS", "MAX_LIGHTS", "Light", "LightStep",
           "Lighting", "Material", "Scene", "check_material", "columns", "illuminate",
           "light_step", "model_note", "parse_light", "scene", "unit"]

HB_MODEL = Model()
"""Hearn & Baker's choices: phong, normalised, clamped."""

ATTENUATION = v.numbers(3, "coefficients a0,a1,a2 >= 0, not all 0, e.g. 1,0,0")


# A named tuple, not a dataclass: a plain record, built once and never changed, and a
# dataclass costs every cold start that imports it its class creation.
class Material(NamedTuple):
    """Reflection coefficients, specular exponent and ambient intensity."""

    ka: Number
    kd: Number
    ks: Number
    ns: int
    ia: Number = 1


@dataclass(frozen=True, slots=True)
class LightStep:
    """One light's row: L, the dot products, each term and the light's contribution.

    ``spec_vec`` is R (phong) or H (blinn), ``spec_dot`` R·V or N·H (the
    columns are relabelled for blinn); ``d`` is None when there is no
    attenuation (and its column is left out).
    """

    k: int = column("light", r"\text{light}", aliases=("k", "l", "#"),
                    meaning="the light's number")
    L: v.Vec = column("L", kind="point", aliases=("l̂", "lhat", "tolight"),
                      meaning="the direction to the light")
    d: Number | None = column("d", aliases=("distance", "|l|"),
                              meaning="the distance to the light")
    f_att: Number = column("f_att", r"f_{att}", aliases=("fatt", "attenuation", "f"),
                           meaning="the light's attenuation")
    NL: Number = column("N·L", r"N \cdot L", aliases=("nl", "n.l", "cos θ"),
                        meaning="the cosine of the angle of incidence")
    spec_vec: v.Vec = column("R", kind="point", aliases=("reflection",),
                             meaning="the reflection vector (or the halfway vector)")
    spec_dot: Number = column("R·V", r"R \cdot V", aliases=("rv", "r.v"),
                              meaning="R·V (or N·H)")
    power: Number = column("(R·V)^n_s", r"(R \cdot V)^{n_s}", aliases=("power",),
                           meaning="the specular dot product to the power n_s")
    diffuse: Number = column("k_d(N·L)", r"k_d (N \cdot L)", aliases=("diffuse", "idiff"),
                             meaning="the diffuse term")
    specular: Number = column("k_s(R·V)^n_s", r"k_s (R \cdot V)^{n_s}",
                              aliases=("specular", "ispec"), meaning="the specular term")
    contribution: Number = column("f_att·I_l·(…)", r"f_{att} I_l (\ldots)",
                                  aliases=("contribution", "il", "i_l"),
                                  meaning="what the light adds to the intensity")


_BLINN = {"spec_vec": ("H", "H"), "spec_dot": ("N·H", r"N \cdot H"),
          "power": ("(N·H)^n_s", r"(N \cdot H)^{n_s}"),
          "specular": ("k_s(N·H)^n_s", r"k_s (N \cdot H)^{n_s}")}
"""The blinn table's headings: H and N·H where phong has R and R·V."""


def columns(m: Model, attenuated: bool) -> tuple[Column, ...]:
    """The per-light table's columns (R, R·V for phong; H, N·H for blinn; d only with
    attenuation)."""
    labels = {} if m.specular == "phong" else _BLINN
    return tuple(c for c in record_columns(LightStep, **labels) if attenuated or c.key != "d")


def model_note(m: Model) -> str:
    """The recorded model choices, as a trace note."""
    return (f"Model: specular = {m.specular} "
            f"({'(R·V)^n_s, R = 2(N·L)N − L' if m.specular == 'phong' else '(N·H)^n_s'}), "
            f"normalize = {m.normalize}, clamp = {m.clamp}.")


# A named tuple, not a dataclass: a plain record, built once and never changed, and a
# dataclass costs every cold start that imports it its class creation.
class Scene(NamedTuple):
    """The step's context: the surface point and its N and V (unit if normalised), the
    lights, the material, the model and the attenuation coefficients."""

    normal: v.Vec
    point: v.Vec
    N: v.Vec
    V: v.Vec
    lights: tuple[Light, ...]
    material: Material
    model: Model
    attenuation: tuple[Number, Number, Number]

    def raw(self, k: int) -> v.Vec:
        """P_light − P of light k (from 0)."""
        return v.sub(self.lights[k].position, self.point)


def unit(a: v.Vec) -> v.Vec:
    """a / |a| (exact when |a| is rational)."""
    n = v.exact_sqrt(v.dot(a, a))
    return v.vec(*(v.div(x, n) for x in a))


def _n(x: Number) -> Number:
    return x if isinstance(x, float) else normalize(Fraction(x))


def _f_att(s: Scene, d: Number | None, d2: Number) -> Number:
    """f_att = min(1, 1/(a0 + a1 d + a2 d²)), from d² alone when a1 = 0 (exact)."""
    a0, a1, a2 = s.attenuation
    if a1 == 0 and a2 == 0:
        return _n(min(Fraction(1), v.div(1, a0)))
    assert d is not None
    return _n(min(1, v.div(1, a0 + (a1 * d if a1 else 0) + a2 * d2)))


def _terms(s: Scene, nl: Number, spec_dot: Number, work: Work) -> tuple[Number, ...]:
    """The power, the diffuse and the specular terms (clamped as the switch says)."""
    clamp, m = s.model.clamp == "yes", s.material
    lit = nl > 0 or not clamp
    power = work("power", lambda: _n(((max(spec_dot, 0) if clamp else spec_dot) if lit
                                      else 0) ** m.ns))
    diffuse = work("diffuse", lambda: _n(m.kd * (max(nl, 0) if clamp else nl)))
    specular = work("specular", lambda: _n(m.ks * power))
    return power, diffuse, specular


def light_step(s: Scene, prev: LightStep | None, k: int, work: Work) -> LightStep:
    """Light k + 1's row, each cell from the ones before it.

    Examples
    --------
    H&B's R = 2(N·L)N − L for L = (0.6, 0, 0.8) about N = (0, 0, 1):

    >>> from cgkit.core.steps import PLAIN
    >>> s = scene((0, 0, 1), (0, 0, 0), (0, 0, 1), [Light(3, 0, 4)], Material(0, 1, 1, 1))
    >>> r = light_step(s, None, 0, PLAIN)
    >>> r.L, r.spec_vec, r.NL
    ((Fraction(3, 5), 0, Fraction(4, 5)), (Fraction(-3, 5), 0, Fraction(4, 5)), Fraction(4, 5))
    """
    raw = s.raw(k)
    d2 = v.dot(raw, raw)
    attenuated = s.attenuation[1:] != (0, 0)
    L = work("L", lambda: unit(raw) if s.model.normalize == "yes" else raw)
    d = work("d", lambda: v.exact_sqrt(d2) if attenuated else None)
    f = work("f_att", lambda: _f_att(s, d, d2))
    # Exactly perpendicular: unit vectors in floats would leave N·L = ±1e-17 and light the
    # surface edge-on; the exact given vectors decide (same sign).
    nl = work("NL", lambda: 0 if v.dot(v.vec(*s.normal), raw) == 0 else v.dot(s.N, L))
    if s.model.specular == "phong":
        spec_vec = work("spec_vec", lambda: v.sub(v.scale(2 * nl, s.N), L))
        spec_dot = work("spec_dot", lambda: v.dot(spec_vec, s.V))
    else:
        # L + V = 0 (the eye exactly opposite the light) has no H; scene() lets that through
        # only for a light behind the surface, which adds nothing whatever H would be.
        half = v.add(L, s.V)
        spec_vec = work("spec_vec", lambda: unit(half) if any(half) else half)
        spec_dot = work("spec_dot", lambda: v.dot(s.N, spec_vec))
    power, diffuse, specular = _terms(s, nl, spec_dot, work)
    contribution = work("contribution", lambda: _n(f * s.lights[k].intensity
                                                   * (diffuse + specular)))
    return LightStep(k + 1, L, d, f, nl, spec_vec, spec_dot, power, diffuse, specular,
                     contribution)


def check_material(m: Material) -> None:
    """Coefficients in [0, 1], I_a >= 0, n_s >= 1 (one-line errors naming the option)."""
    for flag, value in (("--ka", m.ka), ("--kd", m.kd), ("--ks", m.ks)):
        if not 0 <= value <= 1:
            raise ParamError(flag, "a coefficient between 0 and 1", value)
    if m.ia < 0:
        raise ParamError("--ia", "an intensity >= 0", m.ia)
    if not 1 <= m.ns <= 1000:
        raise ParamError("--ns", "an integer exponent from 1 to 1000", m.ns)


def _check(normal: v.Vec, eye: v.Vec, lights: Sequence[Light], view: v.Vec,
           attenuation: tuple[Number, Number, Number]) -> None:
    a0, a1, a2 = attenuation
    if min(attenuation) < 0 or a0 == a1 == a2 == 0:
        raise ParamError("--attenuation", ATTENUATION.expected, f"{a0},{a1},{a2}")
    if not 1 <= len(lights) <= MAX_LIGHTS:
        raise ParamError("--light", f"1 to {MAX_LIGHTS} lights", len(lights))
    if not any(normal):
        raise ParamError("--normal", "a non-zero normal vector", "0,0,0")
    if not any(view):
        raise ParamError("--eye", "an eye position other than the surface point", eye)


def scene(normal: v.Vec, point: v.Vec, eye: v.Vec, lights: Sequence[Light],
          material: Material, model: Model = HB_MODEL,
          attenuation: tuple[Number, Number, Number] = (1, 0, 0)) -> Scene:
    """The checked context of :func:`light_step`."""
    check_material(material)
    view = v.sub(eye, point)
    _check(normal, eye, lights, view, attenuation)
    unitize = model.normalize == "yes"
    s = Scene(normal, point, unit(v.vec(*normal)) if unitize else v.vec(*normal),
              unit(view) if unitize else view, tuple(lights), material, model, attenuation)
    for k, light in enumerate(lights):
        if not any(s.raw(k)):
            raise ParamError("--light", "a light away from the surface point", light.position)
        lv = unit(s.raw(k)) if unitize else s.raw(k)
        behind = model.clamp == "yes" and v.dot(v.vec(*normal), s.raw(k)) <= 0
        if model.specular == "blinn" and not any(v.add(lv, s.V)) and not behind:
            raise ParamError("--eye", "a view direction other than −L (L + V = 0 has no "
                             "halfway vector)", eye)
    return s


# A named tuple, not a dataclass: a plain record, built once and never changed, and a
# dataclass costs every cold start that imports it its class creation.
class Lighting(NamedTuple):
    """The evaluated model: per-light rows, the worksheet lines and the total.

    Built once, by :func:`illuminate`, with its worksheet and notes written.
    """

    N: v.Vec
    V: v.Vec
    steps: list[LightStep]
    worksheet: list[dict[str, Any]]
    ambient: Number
    total: Number
    notes: list[str]
    scene: Scene

    @property
    def exact(self) -> bool:
        """No float anywhere on the worksheet (every length was rational)."""
        from cgkit.algorithms.light.worksheet import exact

        return exact(self.worksheet)


def illuminate(normal: v.Vec, point: v.Vec, eye: v.Vec, lights: Sequence[Light],
               material: Material, model: Model = HB_MODEL,
               attenuation: tuple[Number, Number, Number] = (1, 0, 0)) -> Lighting:
    """Evaluate the model at ``point``: each light's row, the worksheet and the total.

    Examples
    --------
    >>> lit = illuminate((0, 0, 1), (0, 0, 0), (0, 0, 1), [Light(3, 0, 4)],
    ...                  Material(0, 1, 1, 1))
    >>> lit.total, [line["symbol"] for line in lit.worksheet][:4]
    (Fraction(8, 5), ['|N|', 'N̂', 'V', '|V|'])
    """
    from cgkit.algorithms.light.worksheet import write

    s = scene(normal, point, eye, lights, material, model, attenuation)
    steps = unfold(light_step, s, len(s.lights))
    m = material
    ambient = _n(m.ka * m.ia)
    total = _n(ambient + sum((r.contribution for r in steps), start=Fraction(0)))
    worksheet, notes = write(s, eye, steps, total)
    return Lighting(s.N, s.V, list(steps), worksheet, ambient, total, notes, s)
