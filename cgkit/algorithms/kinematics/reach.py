"""Where a planar chain can reach: the ring r_in ≤ |T| ≤ ΣL_i, and the least distance to a
target outside it (the decisions are :mod:`cgkit.algorithms.kinematics.ccd`'s).

Examples
--------
>>> Reachability.of((2, 1), (4, 3)).statement()
'|T| = 5 > ΣL_i = 3: the target is out of reach; no pose gets nearer than |T| − ΣL_i = 2.'
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

from cgkit.core.exact import EXACT, Number, normalize
from cgkit.core.trace import Constant, Expr


def root(q: Fraction) -> Number:
    """√q exactly when q is the square of a rational, else a float."""
    num, den = math.isqrt(q.numerator), math.isqrt(q.denominator)
    if num * num == q.numerator and den * den == q.denominator:
        return normalize(Fraction(num, den))
    return math.sqrt(q)


@dataclass(frozen=True, slots=True)
class Reachability:
    """Where the target lies against the ring the chain can reach, and the best possible d.

    Examples
    --------
    >>> r = Reachability.of((2, 1), (4, 3))
    >>> r.distance, r.reach, r.inner, r.verdict, r.limit
    (5, 3, 1, 'out of reach', 2)
    >>> Reachability.of((3, 1), (1, 0)).verdict, Reachability.of((3, 1), (1, 0)).limit
    ('too near', 1)
    """

    distance: Number
    reach: Number
    inner: Number
    verdict: str
    limit: Number

    @staticmethod
    def of(lengths: tuple[Number, ...], target: tuple[Number, Number]) -> Reachability:
        """Compare |T|² with ΣL_i² and r_in² exactly; |T| itself may be irrational."""
        total = sum(Fraction(v) for v in lengths)
        inner = max(Fraction(0), 2 * max(Fraction(v) for v in lengths) - total)
        square = Fraction(target[0]) ** 2 + Fraction(target[1]) ** 2
        distance = root(square)
        if square > total ** 2:
            verdict, limit = "out of reach", minus(distance, total)
        elif square < inner ** 2:
            verdict, limit = "too near", minus(inner, distance)
        else:
            verdict, limit = "reachable", 0
        return Reachability(distance, normalize(total), normalize(inner), verdict, limit)

    @property
    def reachable(self) -> bool:
        """Can some pose put the end effector on the target?"""
        return self.verdict == "reachable"

    def statement(self) -> str:
        """The up-front note: |T| against ΣL_i (and r_in), and what follows."""
        t, s = EXACT.format(self.distance), EXACT.format(self.reach)
        if self.verdict == "out of reach":
            return (f"|T| = {t} > ΣL_i = {s}: the target is out of reach; no pose gets nearer "
                    f"than |T| − ΣL_i = {EXACT.format(self.limit)}.")
        if self.verdict == "too near":
            return (f"|T| = {t} < r_in = 2·L_max − ΣL_i = {EXACT.format(self.inner)}: the "
                    "target is too near the base to reach; no pose gets nearer than "
                    f"r_in − |T| = {EXACT.format(self.limit)}.")
        return f"{EXACT.format(self.inner)} ≤ |T| = {t} ≤ ΣL_i = {s}: the target is reachable."


def minus(a: Number, b: Number) -> Number:
    if isinstance(a, float) or isinstance(b, float):
        return float(a) - float(b)
    return normalize(Fraction(a) - Fraction(b))


def reach_constants(lengths: tuple[Number, ...], target: tuple[Number, Number],
                     where: Reachability) -> tuple[Constant, ...]:
    """|T|, ΣL_i, r_in (when the longest link can fold back past the base) and the limit."""
    out = [Constant("target_distance", "|T|", "|T|", "√(x_T² + y_T²)", where.distance,
                    Expr("√({x}² + {y}²)", (("x", target[0]), ("y", target[1])))),
           Constant("reach", "ΣL_i", r"\sum L_i", "L_1 + … + L_n", where.reach,
                    Expr(" + ".join(f"{{l{i}}}" for i in range(len(lengths))),
                         tuple((f"l{i}", v) for i, v in enumerate(lengths))),
                    note="reachable iff r_in ≤ |T| ≤ ΣL_i")]
    if where.inner:
        out.append(Constant("inner", "r_in", "r_{in}", "2·L_max − ΣL_i", where.inner,
                            Expr("2·{m} − {s}", (("m", max(lengths)), ("s", where.reach))),
                            note="nearer the base than this is out of reach"))
    if not where.reachable:
        formula = "|T| − ΣL_i" if where.verdict == "out of reach" else "r_in − |T|"
        out.append(Constant("limit", "d_min", r"d_{\min}", formula, where.limit,
                            note=f"the least distance any pose reaches: {where.verdict}"))
    return tuple(out)
