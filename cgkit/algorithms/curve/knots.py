"""B-spline knot vectors: uniform, open-uniform (Hearn & Baker's formula) or given.

With n + 1 control points and order d a B-spline has the n + d + 1 knots
u₀ ≤ u₁ ≤ … ≤ u_{n+d}.

Decisions stated once
    *Generated knots.*  ``uniform``: u_j = j; ``open-uniform`` (Hearn &
    Baker's formula): u_j = 0 for j < d, j − d + 1 for d ≤ j ≤ n, n − d + 2
    for j > n.  ``bspline_knots=normalised`` divides them by the last one so
    they run from 0 to 1 (conventions row 19).
    *Given knots* are used as they are: n + d + 1 non-decreasing values, no
    value more than d times, and a non-empty domain u_{d−1} < u_{n+1}.
    *The last span.*  At the end of the domain, u = u_{n+1}, the half-open
    rule would make every N_{i,1} zero (mistake 12); the last non-empty span
    [u_i, u_{i+1}] with i ≤ n counts as closed on the right.

Glossary: n + 1 control points; d order; m = n + d the last knot index;
u_j the knots; j a knot index.

Examples
--------
>>> knot_vector("open-uniform", 3, 3), last_span((0, 0, 0, 1, 2, 2, 2), 3)
((0, 0, 0, 1, 2, 2, 2), 3)
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Sequence
from fractions import Fraction
from typing import Annotated

from cgkit.algorithms.curve.conventions import BSPLINE_D, knot
from cgkit.algorithms.curve.conventions import order as order_of
from cgkit.core.conventions import HB, Convention
from cgkit.core.errors import ParamError
from cgkit.core.exact import Number, NumberStyle, normalize, parse_number, spell_number
from cgkit.core.kinds import POSITIVE, Kind, Real
from cgkit.core.params import Arg
from cgkit.core.trace import Column, Table

_FRACTIONS = NumberStyle("fractions")
Knots = str | tuple[Number, ...]
"""``"uniform"``, ``"open-uniform"`` or the knot values."""


def parse_knots(text: str) -> Knots:
    """``uniform``, ``open-uniform`` (or ``open``), or knot values ``0,0,0,1,2,2,2``.

    Examples
    --------
    >>> parse_knots("open"), parse_knots("{0, 0, 1/2, 1, 1}")
    ('open-uniform', (0, 0, Fraction(1, 2), 1, 1))
    """
    word = text.strip().lower()
    if word in ("uniform", "open-uniform", "open"):
        return "open-uniform" if word == "open" else word
    parts = [p for p in re.split(r"[\s,;]+", text.strip().strip("{}[]()")) if p]
    if not 2 <= len(parts) <= 64:
        raise ValueError(text)
    values = tuple(parse_number(p) for p in parts)
    if any(b < a for a, b in itertools.pairwise(values)):
        raise ValueError(text)
    return values


KNOTS = Kind("knots", "uniform|open-uniform|'U0,U1,...'",
             "uniform, open-uniform or non-decreasing knot values 'U0,U1,...'", parse_knots)


# The order, its flags and the spans are here, not in bspline.py, so that curve nurbs reads
# them without importing (and declaring) the B-spline command.
Spec = Annotated[int | None, POSITIVE]
"""``--order``, ``--degree`` or ``--d``: a positive integer, or not given."""

Order = Annotated[Spec, Arg("the order K (degree + 1), as Hearn & Baker's d")]
"""``--order`` of the B-spline and NURBS commands."""

Degree = Annotated[Spec, Arg("the degree P (order − 1), as SciPy's k")]
"""``--degree`` of the B-spline and NURBS commands (give it or ``--order``)."""

KnotVector = Annotated[Knots, KNOTS, Arg("uniform, open-uniform or the knot values 'U0,U1,...'")]
"""``--knots`` of the B-spline and NURBS commands."""

At = Annotated[Real, Arg("the parameter u")]
"""``--u``: the one parameter the B-spline and NURBS tables are worked at."""


def order_given(n: int, conv: Convention, given: dict[str, int]) -> int:
    """The order from exactly one of ``--order``, ``--degree`` or the older ``--d``."""
    if not given:
        raise ParamError("--order", f"the order K (or --degree P) with 2 <= K <= {n + 1} for "
                         f"{n + 1} control points", "nothing")
    if len(given) > 1:
        flags = [f"--{name}" for name in given]
        raise ParamError(flags[1], f"{' or '.join(flags)}, not both", given[flags[1][2:]])
    (name, value), = given.items()
    if name == "d":
        word = "order" if conv[BSPLINE_D] == "order" else "degree"
        lo, hi = (2, n + 1) if word == "order" else (1, n)
        if not lo <= value <= hi:
            raise ParamError("--d", f"the {word} d with {lo} <= d <= {hi} for {n + 1} control "
                             "points", value)
        return order_of(conv, value)
    lo, hi, symbol = (2, n + 1, "K") if name == "order" else (1, n, "P")
    if not lo <= value <= hi:
        raise ParamError(f"--{name}", f"the {name} {symbol} with {lo} <= {symbol} <= {hi} for "
                         f"{n + 1} control points", value)
    return value if name == "order" else value + 1



def knot_vector(kind: Knots, n: int, d: int, conv: Convention = HB) -> tuple[Number, ...]:
    """The n + d + 1 knots u₀ … u_{n+d} for n + 1 control points and order d.

    Examples
    --------
    >>> knot_vector("open-uniform", 4, 3), knot_vector("uniform", 3, 3)
    ((0, 0, 0, 1, 2, 3, 3, 3), (0, 1, 2, 3, 4, 5, 6))
    >>> knot_vector("open-uniform", 3, 3, HB.with_choices(bspline_knots="normalised"))
    (0, 0, 0, Fraction(1, 2), 1, 1, 1)
    """
    m = n + d
    if kind == "uniform":
        return tuple(knot(conv, j, m) for j in range(m + 1))
    if kind == "open-uniform":
        def u(j: int) -> int:
            return 0 if j < d else j - d + 1 if j <= n else n - d + 2
        return tuple(knot(conv, u(j), n - d + 2) for j in range(m + 1))
    assert isinstance(kind, tuple)
    if len(kind) != m + 1:
        raise ParamError("--knots", f"n + d + 1 = {n} + {d} + 1 = {m + 1} knot values for "
                         f"{n + 1} control points and order {d}", f"{len(kind)} values")
    worst = max(len(list(g)) for _, g in itertools.groupby(kind))
    if worst > d:
        raise ParamError("--knots", f"no knot value repeated more than d = {d} times",
                         ",".join(spell_number(v) for v in kind))
    if not kind[d - 1] < kind[n + 1]:
        raise ParamError("--knots", f"u_{d - 1} < u_{n + 1} (a non-empty domain)",
                         ",".join(spell_number(v) for v in kind))
    return tuple(normalize(Fraction(v)) for v in kind)


def last_span(knots: Sequence[Number], n: int) -> int:
    """The last non-empty span [u_i, u_{i+1}] with i ≤ n (closed at u = u_{n+1})."""
    return max(i for i in range(n + 1) if knots[i] < knots[i + 1])


def knot_table(knots: Sequence[Number], kind: Knots, n: int, d: int) -> Table:
    """The knots u_0 … u_{n+d} with the rule that gave each."""
    def rule(j: int) -> str:
        if kind == "open-uniform":
            return ("j < d: 0" if j < d else "d ≤ j ≤ n: j − d + 1" if j <= n
                    else "j > n: n − d + 2")
        return "u_j = j" if kind == "uniform" else "given"

    columns = (Column("j", "j", "j"), Column("u", "u_j", "u_j"),
               Column("rule", "rule", r"\text{rule}", "text"))
    title = ("Knot vector" if isinstance(kind, tuple) else
             f"{kind.capitalize()} knot vector") + f" (n = {n}, d = {d}: {n + d + 1} knots)"
    return Table("knots", title, columns,
                 tuple({"j": j, "u": v, "rule": rule(j)} for j, v in enumerate(knots)))


def interval(a: Number, b: Number) -> str:
    """A span as the notes write it, half open: ``[1, 2)``.

    Examples
    --------
    >>> interval(0, Fraction(1, 3))
    '[0, 1/3)'
    """
    return f"[{_FRACTIONS.format(a)}, {_FRACTIONS.format(b)})"  # knots as typed: 1/3, not 0.33
