"""The illumination worksheet: every quantity in the order it is worked by hand.

The lines are written from the context and the rows
:func:`cgkit.algorithms.light.model.light_step` worked out (the lengths and
the sum L + V, which the rows do not show, are worked out here for the
page), with the notes a row's values call for.

Examples
--------
>>> from cgkit.algorithms.light.model import Light, Material, illuminate
>>> lit = illuminate((0, 0, 1), (0, 0, 0), (0, 0, 1), [Light(0, 0, -1)], Material(0, 1, 1, 1))
>>> lit.notes[0][:45]
'Light 1: N·L ≤ 0, the light is behind the sur'
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from cgkit.core.exact import Number
from cgkit.core.trace import Column, Expr
from cgkit.maths import vectors as v

if TYPE_CHECKING:
    from cgkit.algorithms.light.model import LightStep, Scene

WORKSHEET_COLUMNS = (
    Column("light", "light", r"\text{light}"),
    Column("symbol", "quantity", r"\text{quantity}", "text"),
    Column("formula", "formula", r"\text{formula}", "text"),
    Column("substituted", "substituted", r"\text{substituted}", "expr"),
    Column("exact", "exact", r"\text{exact}", "text"),
    Column("vector", "vector", r"\text{vector}", "point"),
    Column("value", "value", r"\text{value}"),
)


def _comps(prefix: str, a: Sequence[Number]) -> tuple[str, tuple[tuple[str, Number], ...]]:
    """``({p0}, {p1}, {p2})`` and its bindings."""
    names = [f"{prefix}{i}" for i in range(3)]
    return "(" + ", ".join("{" + n + "}" for n in names) + ")", tuple(zip(names, a, strict=True))


def dot_expr(a: Sequence[Number], b: Sequence[Number]) -> Expr:
    """``a0·b0 + a1·b1 + a2·b2`` with the components substituted."""
    bindings = tuple((f"a{i}", a[i]) for i in range(3)) + tuple((f"b{i}", b[i]) for i in range(3))
    return Expr(" + ".join(f"{{a{i}}}·{{b{i}}}" for i in range(3)), bindings)


class _Sheet:
    """Collects worksheet lines in the order they are worked by hand."""

    def __init__(self, out: list[dict[str, Any]]) -> None:
        self.out = out

    def line(self, light: int | None, symbol: str, formula: str, sub: Expr | None,
             value: Number | v.Vec, exact: str = "") -> None:
        vector = value if isinstance(value, tuple) else None
        scalar = None if isinstance(value, tuple) else value
        self.out.append({"light": light, "symbol": symbol, "formula": formula,
                         "substituted": sub, "exact": exact, "vector": vector,
                         "value": scalar})

    def unit(self, light: int | None, name: str, a: v.Vec, hat: v.Vec,
             hat_name: str = "") -> None:
        """|a| (the surd beside the decimal) and â = a/|a|, the unit vector ``hat``."""
        t, b = _comps("a", a)
        sq = v.dot(a, a)
        n = v.exact_sqrt(sq)
        bracket = f"({name})" if " " in name else name
        self.line(light, f"|{name}|", f"√({bracket}·{bracket})",
                  Expr("√(" + " + ".join(f"{{a{i}}}²" for i in range(3)) + ")", b), n,
                  v.surd_text(sq))
        self.line(light, hat_name or f"{name}̂", f"{bracket} / |{name}|",
                  Expr(t + " / {n}", (*b, ("n", n))), hat)


def _attenuation(sheet: _Sheet, s: Scene, r: LightStep, raw: v.Vec) -> None:
    a0, a1, a2 = s.attenuation
    d2, d = v.dot(raw, raw), r.d
    assert d is not None  # called only for an attenuated light
    _, b = _comps("a", raw)
    sheet.line(r.k, "d", "|P_light − P|", Expr("√(" + " + ".join(f"{{a{i}}}²" for i in range(3))
                                               + ")", b), d, v.surd_text(d2))
    sheet.line(r.k, "f_att", "min(1, 1/(a0 + a1·d + a2·d²))",
               Expr("min(1, 1/({a0} + {a1}·{d} + {a2}·{d2}))",
                    (("a0", a0), ("a1", a1), ("d", d), ("a2", a2), ("d2", d2))), r.f_att)


def _specular(sheet: _Sheet, s: Scene, r: LightStep) -> None:
    """R and R·V, or L + V, |L + V|, H and N·H."""
    tl, bl = _comps("l", r.L)
    if s.model.specular == "phong":
        tn, bn = _comps("n", s.N)
        sheet.line(r.k, "R", "2(N·L)N − L", Expr(f"2·{{nl}}·{tn} − {tl}",
                                                 (("nl", r.NL), *bn, *bl)), r.spec_vec)
        sheet.line(r.k, "R·V", "R·V", dot_expr(r.spec_vec, s.V), r.spec_dot)
        return
    half = v.add(r.L, s.V)
    tv, bv = _comps("v", s.V)
    sheet.line(r.k, "L + V", "L + V", Expr(f"{tl} + {tv}", (*bl, *bv)), half)
    if any(half):
        sheet.unit(r.k, "L + V", half, r.spec_vec, "H")
    sheet.line(r.k, "N·H", "N·H", dot_expr(s.N, r.spec_vec), r.spec_dot)


def _light(sheet: _Sheet, s: Scene, r: LightStep, tp: str, bp: Any) -> None:
    """One light's lines: L, its unit vector, attenuation, N·L, the specular vectors and
    the three terms."""
    raw = s.raw(r.k - 1)
    light = s.lights[r.k - 1]
    t, b = _comps("q", light.position)
    sheet.line(r.k, "L", "P_light − P", Expr(f"{t} − {tp}", (*b, *bp)), raw)
    if s.model.normalize == "yes":
        sheet.unit(r.k, "L", raw, r.L)
    if r.d is not None:
        _attenuation(sheet, s, r, raw)
    sheet.line(r.k, "N·L", "N·L", dot_expr(s.N, r.L), r.NL)
    _specular(sheet, s, r)
    m = s.material
    dot_name = "R·V" if s.model.specular == "phong" else "N·H"
    lo, hi = ("max(0, ", ")") if s.model.clamp == "yes" else ("", "")
    sheet.line(r.k, "I_diff", f"k_d·{lo}N·L{hi}",
               Expr("{kd}·{x}", (("kd", m.kd), ("x", r.NL))), r.diffuse)
    sheet.line(r.k, "I_spec", f"k_s·{lo}{dot_name}{hi}^n_s",
               Expr("{ks}·{x}^{ns}", (("ks", m.ks), ("x", r.spec_dot), ("ns", m.ns))),
               r.specular)
    sheet.line(r.k, f"I_{r.k}", "f_att·I_l·(I_diff + I_spec)",
               Expr("{f}·{i}·({a} + {b})", (("f", r.f_att), ("i", light.intensity),
                                           ("a", r.diffuse), ("b", r.specular))),
               r.contribution)


def _notes(s: Scene, r: LightStep) -> list[str]:
    dot_name = "R·V" if s.model.specular == "phong" else "N·H"
    if s.model.clamp == "yes" and r.NL <= 0:
        none = ([] if s.model.specular == "phong" or any(r.spec_vec) else
                [f"Light {r.k}: L + V = 0 has no halfway vector H (shown as L + V); none is "
                 "needed, the light being behind the surface."])
        return [f"Light {r.k}: N·L ≤ 0, the light is behind the surface: no diffuse and no "
                "specular term (clamp = yes).", *none]
    if s.model.clamp == "yes" and r.spec_dot < 0:
        return [f"Light {r.k}: {dot_name} < 0: no specular term (clamp = yes)."]
    return []


def exact(lines: Sequence[dict[str, Any]]) -> bool:
    """No float anywhere on the worksheet ``lines`` (every length was rational)."""
    return all(v.is_exact(line["value"] if line["vector"] is None else line["vector"])
               for line in lines if line["value"] is not None or line["vector"] is not None)


def write(s: Scene, eye: v.Vec, steps: Sequence[LightStep],
          total: Number) -> tuple[list[dict[str, Any]], list[str]]:
    """The worksheet lines and the notes of the rows ``steps`` (whose intensity is ``total``)."""
    lines: list[dict[str, Any]] = []
    notes: list[str] = []
    sheet = _Sheet(lines)
    if s.model.normalize == "yes":
        sheet.unit(None, "N", v.vec(*s.normal), s.N)
    view = v.sub(eye, s.point)
    t, b = _comps("e", eye)
    tp, bp = _comps("p", s.point)
    sheet.line(None, "V", "E − P", Expr(f"{t} − {tp}", (*b, *bp)), view)
    if s.model.normalize == "yes":
        sheet.unit(None, "V", view, s.V)
    for r in steps:
        _light(sheet, s, r, tp, bp)
        notes += _notes(s, r)
    if total > 1:
        notes.append("I > 1: the display clips the intensity to 1.")
    if not exact(lines):
        notes.append("A length is irrational (the surd is shown beside its decimal): the "
                     "values after it are floats.")
    return lines, notes
