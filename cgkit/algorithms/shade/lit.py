"""Gouraud's first step: the illumination model at each vertex, from its normal.

H&B's vertex intensities from vertex normals: ``light phong``'s model
(:mod:`cgkit.algorithms.light.model`) at each vertex with N = N_i, the
lights and the eye as directions (at infinity, so L and V are the same at
every vertex and there is no attenuation).  The trace shows each vertex's
lighting and worksheet in secondary tables.

Examples
--------
>>> from cgkit.algorithms.light.conventions import Model
>>> lit = vertex_lighting(((0, 0, 1), (3, 0, 4), (0, 4, 3)), (0, 0, 1), [Light(1, 2, 2)],
...                       0, 1, 0, 1, 1, Model())
>>> lit.values
(Fraction(2, 3), Fraction(11, 15), Fraction(14, 15))
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, NamedTuple

from cgkit.algorithms.light.conventions import Model
from cgkit.algorithms.light.lights import Light, vec_text
from cgkit.core.errors import ParamError
from cgkit.core.exact import EXACT, Number
from cgkit.core.kinds import Kind, as_list, parse_point3
from cgkit.core.trace import Column, Constant, Expr, Table, step_fields
from cgkit.maths import vectors as v

_SUB = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")
# A list (docs/grammar.md): one quoted word or three words, so a point after it is
# written first (``shade phong 4,5 … --normals N1 N2 N3``) or the normals quoted.
NORMALS = as_list(Kind("polygon", "'X,Y,Z X,Y,Z X,Y,Z'",
                       "three vertex normals 'X,Y,Z X,Y,Z X,Y,Z'", v.words(parse_point3, 3, 3)))


def sub(i: int) -> str:
    """A vertex number as a subscript: 2 → ₂."""
    return str(i).translate(_SUB)


def refuse_lighting(eye: v.Vec | None, light: Sequence[Light] | None, ka: Number | None,
                     kd: Number | None, ks: Number | None, ns: int | None, ia: Number,
                     model: Model) -> None:
    """Given intensities take no lighting: an option that would be ignored is an error."""
    options: tuple[tuple[str, Any, Any], ...] = (
        ("--eye", eye, None), ("--light", light or None, None), ("--ka", ka, None),
        ("--kd", kd, None), ("--ks", ks, None), ("--ns", ns, None), ("--ia", ia, 1),
        ("--specular", model.specular, "phong"), ("--normalize", model.normalize, "yes"),
        ("--clamp", model.clamp, "yes"))
    for flag, value, default in options:
        if value != default:
            raise ParamError(flag, "no lighting option with --intensities (--normals lights "
                             "the vertices)", _option_text(value))


def _option_text(value: Any) -> str:
    """An option's value as typed: ``0.5``, ``phong``, ``(0, 0, 1)``, ``(1, 2, 2, 1)``."""
    if isinstance(value, str):
        return value
    if isinstance(value, tuple | list):
        if value and isinstance(value[0], tuple | list):
            return " ".join(vec_text(x) for x in value)
        return vec_text(value)
    return EXACT.format(value)


# A named tuple, not a dataclass: a plain record, built once and never changed, and a
# dataclass costs every cold start that imports it its class creation.
class Lit(NamedTuple):
    """The vertex intensities from the illumination model, with what the trace shows of it."""

    params: dict[str, Any]
    values: tuple[Number, Number, Number]
    constants: tuple[Constant, ...]
    tables: tuple[Table, ...]
    notes: tuple[str, ...]


_VERTEX = Column("vertex", "vertex", r"\text{vertex}", "text")
_VERTEX_COLUMNS = (_VERTEX, Column("N", "N (given)", r"N \text{ (given)}", "point"),
                   Column("unit", "N used", r"N \text{ used}", "point"),
                   Column("ambient", "k_a·I_a", r"k_a I_a"),
                   Column("intensity", "I", "I"))


def vertex_lighting(normals: Sequence[v.Vec], eye: v.Vec | None,
                     light: Sequence[Light] | None, ka: Number | None, kd: Number | None,
                     ks: Number | None, ns: int | None, ia: Number, model: Model) -> Lit:
    """H&B's first Gouraud step: the illumination model at each vertex, N = N_i."""
    # The model is imported here, not with this module: shading given intensities (which
    # imports this module for refuse_lighting) lights nothing.
    from cgkit.algorithms.light import model as lm
    from cgkit.algorithms.light.worksheet import WORKSHEET_COLUMNS

    if len(normals) != 3 or not all(any(n) for n in normals):
        raise ParamError("--normals", NORMALS.expected + ", none of them zero",
                         " ".join(vec_text(n) for n in normals))
    if eye is None:
        raise ParamError("--eye", "the direction V to the eye X,Y,Z (with --normals)",
                         "(missing)")
    if not light:
        raise ParamError("--light", "one or more lights X,Y,Z[,I] (with --normals)",
                         "(missing)")
    for flag, value in (("--ka", ka), ("--kd", kd), ("--ks", ks), ("--ns", ns)):
        if value is None:
            raise ParamError(flag, "a value (with --normals)", "(missing)")
    assert ka is not None and kd is not None and ks is not None and ns is not None
    material = lm.Material(ka, kd, ks, ns, ia)
    lights = tuple(Light(*lt) for lt in light)  # a trace's params hold plain tuples
    lits = [lm.illuminate(n, (0, 0, 0), eye, lights, material, model) for n in normals]
    values = (lits[0].total, lits[1].total, lits[2].total)
    constants = tuple(
        Constant(f"I{i}", f"I{sub(i)}", f"I_{i}", "k_a I_a + Σ I_l", lit.total,
                 Expr(" + ".join(["{amb}", *(f"{{i{s.k}}}" for s in lit.steps)]),
                      (("amb", lit.ambient), *((f"i{s.k}", s.contribution) for s in lit.steps))),
                 note=f"V{i} lit with N{sub(i)} = {vec_text(n)}")
        for i, (n, lit) in enumerate(zip(normals, lits, strict=True), 1))
    vertices = tuple({"vertex": f"V{i}", "N": tuple(n), "unit": lit.N, "ambient": lit.ambient,
                      "intensity": lit.total}
                     for i, (n, lit) in enumerate(zip(normals, lits, strict=True), 1))
    per_light = tuple({"vertex": f"V{i}", **step_fields(s)}
                      for i, lit in enumerate(lits, 1) for s in lit.steps)
    sheet = tuple({"vertex": f"V{i}", **line} for i, lit in enumerate(lits, 1)
                  for line in lit.worksheet)
    notes = ["Vertex intensities (H&B's first step): the illumination model at each vertex "
             "with N = N_i. Lights and the eye are directions (at infinity): the same L and V "
             "at every vertex, no attenuation.", lm.model_note(model),
             *(f"V{i}: {note}" for i, lit in enumerate(lits, 1) for note in lit.notes)]
    if not all(lit.exact for lit in lits):
        notes.append("A vertex intensity is a float (an irrational length): the values "
                     "interpolated from it are floats.")
    params = {"normals": tuple(tuple(n) for n in normals), "eye": eye,
              "light": tuple(tuple(lt) for lt in light), "ka": ka, "kd": kd, "ks": ks,
              "ns": ns, "ia": ia}
    return Lit(params, values, constants,
                (Table("vertices", "Vertex intensities from the illumination model",
                       _VERTEX_COLUMNS, vertices),
                 Table("lights", f"Lighting at the vertices (model: {model.specular})",
                       (_VERTEX, *lm.columns(model, False)), per_light),
                 Table("worksheet", "Worksheet of the lighting at each vertex",
                       (_VERTEX, *WORKSHEET_COLUMNS), sheet)),
                tuple(notes))
