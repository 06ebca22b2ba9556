"""The ray-casting worksheets' rows: a scalar, a vector or an irrational value's surd text.

Examples
--------
>>> from cgkit.maths import surds
>>> scalar(surds.sqrt(12))
(3.464102, '2√3')
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Annotated, Any

from cgkit.core.errors import ParamError
from cgkit.core.exact import Number
from cgkit.core.kinds import Point3
from cgkit.core.params import Arg
from cgkit.core.records import column
from cgkit.core.steps import Work
from cgkit.core.trace import Expr
from cgkit.maths import surds
from cgkit.maths.space import Plane, Vec3, vec
from cgkit.maths.worksheet import WorkRow

DECIMALS = 6
"""Places of the decimal shown beside an irrational value."""

Origin = Annotated[Point3, Arg("the ray's origin P₀ = X,Y,Z")]
Direction = Annotated[Point3, Arg("the ray's direction d = X,Y,Z (not zero)")]


@dataclass(frozen=True, slots=True)
class RayRow(WorkRow):
    """One worksheet line: a scalar in ``value`` (decimal if irrational, surd text in
    ``exact``) or a vector in ``vector``."""

    vector: tuple[Any, ...] | None = column("vector", r"\text{vector}", kind="point",
                                            aliases=("point", "components"),
                                            meaning="a vector's components")
    exact: str | None = column("exact", r"\text{exact}", kind="text",
                               aliases=("surd", "exact value"),
                               meaning="an irrational value exactly, as surd text")


Cells = tuple[Callable[[], Any], Callable[[], Any], Callable[[], Any], Callable[[], Any]]
"""How a line works out its substitution, value, vector and exact text."""


def scalar(v: surds.Scalar) -> tuple[Number, str | None]:
    """(value, exact text): a rational as it is; a surd as its decimal and its text."""
    if isinstance(v, surds.Surd):
        return round(float(v), DECIMALS), surds.text(v)
    return v, None


def ray_params(origin: Vec3, direction: Vec3) -> tuple[Vec3, Vec3]:
    """P₀ and d as exact vectors, refusing d = 0 (no ray)."""
    if tuple(direction) == (0, 0, 0):
        raise ParamError("D", "a non-zero direction X,Y,Z", "0,0,0")
    return vec(*origin), vec(*direction)


def point_on_ray(p0: Vec3, d: Vec3, t: surds.Scalar) -> tuple[surds.Scalar, ...]:
    """P₀ + t·d (exact, surds included)."""
    return tuple(surds.add(p0[i], surds.mul(t, d[i])) for i in range(3))


def ray_expr(p0: Vec3, d: Vec3, t: Number | str) -> Expr:
    """P₀ + t·d with the components substituted."""
    names = ("x0", "y0", "z0", "dx", "dy", "dz")
    b = tuple(zip(names, (*p0, *d), strict=True))
    if isinstance(t, str):  # an irrational t is written as the symbol t
        return Expr("({x0} + t·{dx}, {y0} + t·{dy}, {z0} + t·{dz})", b)
    return Expr("({x0} + {t}·{dx}, {y0} + {t}·{dy}, {z0} + {t}·{dz})", (*b, ("t", t)))


def dot_expr(n: Plane, v: Vec3) -> Expr:
    """A·x + B·y + C·z with the components substituted."""
    return Expr("{a}·{x} + {b}·{y} + {c}·{z}", (("a", n[0]), ("x", v[0]), ("b", n[1]),
                                                 ("y", v[1]), ("c", n[2]), ("z", v[2])))


def row(k: int, work: Work, line: tuple[str, str, str | None], cells: Cells) -> RayRow:
    """Line k: its name, symbol and formula, then each cell through ``work``."""
    name, symbol, formula = line
    subst, value, vector, exact = cells
    return RayRow(k, work("name", lambda: name), work("symbol", lambda: symbol),
                  work("formula", lambda: formula), work("substituted", subst),
                  work("value", value), work("vector", vector), work("exact", exact))


def none() -> None:
    """The cell of a line that has none (worked all the same, so a row is whole)."""
    return None
