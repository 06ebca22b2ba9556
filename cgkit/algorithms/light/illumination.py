"""The basic illumination model: ambient + diffuse (Lambert) + specular (Phong) per light.

``cgkit light phong``: the model of :mod:`cgkit.algorithms.light.model` at
one surface point, one table row per light (its step function
:func:`~cgkit.algorithms.light.model.light_step`), the worksheet of
:mod:`cgkit.algorithms.light.worksheet` beside it, and the model's choices
as the ``specular``, ``normalize`` and ``clamp`` switches
(:mod:`cgkit.algorithms.light.conventions`).

Examples
--------
One light straight above a surface facing up, the eye along (0, 0.6, 0.8):

>>> from fractions import Fraction
>>> t = phong_lighting(normal=(0, 0, 1), eye=(0, Fraction(3, 5), Fraction(4, 5)),
...                    light=(Light(0, 0, 1, 1),), ka=Fraction(1, 10),
...                    kd=Fraction(1, 2), ks=Fraction(1, 2), ns=2)
>>> t.result["intensity"]
Fraction(23, 25)
"""

from __future__ import annotations

from typing import Annotated

from cgkit.algorithms.light.conventions import SWITCHES, Model, model
from cgkit.algorithms.light.lights import LIGHTS, Light, vec_text
from cgkit.algorithms.light.model import (
    ATTENUATION,
    Lighting,
    Material,
    columns,
    illuminate,
    light_step,
    model_note,
)
from cgkit.algorithms.light.worksheet import WORKSHEET_COLUMNS
from cgkit.core.conventions import HB, Convention
from cgkit.core.exact import Number
from cgkit.core.kinds import Positive, Real
from cgkit.core.params import Arg
from cgkit.core.registry import algorithm
from cgkit.core.trace import Constant, Expr, Table, Trace
from cgkit.maths import vectors as v

__all__ = ["WORKSHEET_COLUMNS", "Light", "Material", "Model", "columns", "illuminate",
           "model_note", "phong_lighting", "vec_text"]

def _constants(lit: Lighting, ka: Number, ia: Number) -> tuple[Constant, ...]:
    """I_amb = k_a·I_a and the total I = I_amb + Σ I_l, substituted."""
    return (Constant("ambient", "I_amb", "I_{amb}", "k_a·I_a", lit.ambient,
                     Expr("{ka}·{ia}", (("ka", ka), ("ia", ia)))),
            Constant("intensity", "I", "I", "I_amb + Σ I_l", lit.total,
                     Expr(" + ".join(["{amb}", *(f"{{i{s.k}}}" for s in lit.steps)]),
                          (("amb", lit.ambient),
                           *((f"i{s.k}", s.contribution) for s in lit.steps)))))


Vector = Annotated[v.Vec, v.VEC3]
Lights = Annotated[tuple[Light, ...], LIGHTS,
                   Arg("lights X,Y,Z or X,Y,Z,I, one or more (--light A B)")]
Attenuation = Annotated[tuple[Number, Number, Number], ATTENUATION,
                        Arg("a0,a1,a2 in f_att = min(1, 1/(a0 + a1 d + a2 d²))")]


@algorithm("light", "phong", "Phong illumination model",
           summary="Ambient + diffuse + specular at a surface point: L, N·L, R (or H), R·V, "
                   "each term, attenuation and the total, per light.",
           example="--normal 0,0,1 --eye 0,0.6,0.8 --light 0,0,1 --ka 0.1 --kd 0.5 --ks 0.5 "
                   "--ns 2",
           examples=("--normal 0,0,1 --eye 0,0,5 --light 3,0,4 0,0,2,0.5 --ka 0.2 --kd 0.6 "
                     "--ks 0.3 --ns 3 --attenuation 1,0.1,0 --specular blinn",),
           switches=SWITCHES, step=light_step)
def phong_lighting(*, normal: Annotated[Vector, Arg("surface normal N")],
                   eye: Annotated[Vector, Arg("eye position E (V = E − P)")],
                   light: Lights,
                   point: Annotated[Vector, Arg("surface point P (default 0,0,0)")] = (0, 0, 0),
                   ka: Annotated[Real, Arg("ambient coefficient k_a in [0, 1]")],
                   kd: Annotated[Real, Arg("diffuse coefficient k_d in [0, 1]")],
                   ks: Annotated[Real, Arg("specular coefficient k_s in [0, 1]")],
                   ns: Annotated[Positive, Arg("specular exponent n_s")],
                   ia: Annotated[Real, Arg("ambient intensity I_a")] = 1,
                   attenuation: Attenuation = (1, 0, 0),
                   convention: Convention = HB) -> Trace:
    """The illumination worksheet at one surface point, for one or more lights.

    Parameters
    ----------
    normal, eye, point : (x, y, z)
        The surface normal N, the eye position E and the surface point P.
    light : sequence of Light
        Point lights (position and intensity I_l).
    ka, kd, ks, ns, ia : Number
        Coefficients in [0, 1], the specular exponent n_s >= 1 and I_a.
    attenuation : (a0, a1, a2)
        f_att = min(1, 1/(a0 + a1 d + a2 d²)); (1, 0, 0) is none.
    convention : Convention
        Uses ``specular``, ``normalize`` and ``clamp``.

    Examples
    --------
    Blinn's halfway vector for L = (0, 0, 1) and V = (0, 0.6, 0.8):
    |L + V| = |(0, 0.6, 1.8)| = √3.6 is irrational, so the values are floats
    (N·H = 1.8/√3.6 = 3/√10).

    >>> from fractions import Fraction
    >>> t = phong_lighting(normal=(0, 0, 1), eye=(0, Fraction(3, 5), Fraction(4, 5)),
    ...                    light=[Light(0, 0, 1)], ka=0, kd=1, ks=1, ns=1,
    ...                    convention=HB.with_choices(specular="blinn"))
    >>> round(t.steps[0].spec_dot, 6)
    0.948683
    """
    m = model(convention)
    light = tuple(Light(*lt) for lt in light)  # a trace's params hold plain tuples
    lit = illuminate(normal, point, eye, light, Material(ka, kd, ks, ns, ia), m, attenuation)
    constants = _constants(lit, ka, ia)
    attenuated = any(s.d is not None for s in lit.steps)
    n = len(lit.steps)
    return Trace.of(
        f"Illumination at P = {vec_text(point)}, N = {vec_text(normal)}, "
        f"{n} light{'s' if n > 1 else ''}",
        {"normal": normal, "point": point, "eye": eye,
         "light": tuple(tuple(lt) for lt in light),
         "ka": ka, "kd": kd, "ks": ks, "ns": ns, "ia": ia, "attenuation": attenuation},
        constants=constants, columns=columns(m, attenuated), steps=tuple(lit.steps),
        result={"intensity": lit.total, "ambient": lit.ambient, "N": lit.N, "V": lit.V,
                "contributions": [s.contribution for s in lit.steps],
                "exact": lit.exact, "pixels": []},
        tables=(Table("worksheet", "Worksheet (in the order it is worked by hand)",
                      WORKSHEET_COLUMNS, tuple(lit.worksheet)),),
        notes=(model_note(m), *lit.notes), context=lit.scene)

