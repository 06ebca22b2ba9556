"""Constraints: what makes an assignment's variant well-conditioned, named so specs can ask.

A :class:`Constraint` is declared beside the algorithms it applies to (a
topic's ``constraints.py``, or here for those that read only the step
table) and listed on their declarations (``@algorithm(..., constraints=…)``);
a spec's ``[question.constraints]`` names them, and the variant generator
redraws a student's parameters until every one holds.

Examples
--------
>>> STEPS.valid([3, 12]), STEPS.valid([12, 3]), TIE.expected
(True, False, "'occurs', 'never' or 'any'")
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from fractions import Fraction
from typing import Any, NamedTuple

from cgkit.core.trace import Trace


class Constraint(NamedTuple):
    """A named condition on a variant: the values a spec may give it, and when it holds.

    ``holds(params, trace, value)`` decides it for one variant's parameters
    and reference trace; ``valid(value)`` checks what a spec wrote, and
    ``expected`` says in words what it may write.
    """

    name: str
    summary: str
    valid: Callable[[Any], bool]
    expected: str
    holds: Callable[[Mapping[str, Any], Trace, Any], bool]
    before: Callable[[Mapping[str, Any], Any], bool] | None = None
    """The same test on the parameters alone, where it needs no trace: tried before the
    trace is run, so a draw it refuses costs nothing (the draw accepted is the same)."""


def on_params(name: str, summary: str, valid: Callable[[Any], bool], expected: str,
              test: Callable[[Mapping[str, Any], Any], bool]) -> Constraint:
    """A constraint on the parameters only (see :attr:`Constraint.before`)."""
    return Constraint(name, summary, valid, expected, lambda p, t, v: test(p, v), test)


def is_range(v: Any) -> bool:
    """A spec's ``[lo, hi]`` with 0 <= lo <= hi."""
    return (isinstance(v, list) and len(v) == 2 and all(isinstance(i, int) for i in v)
            and 0 <= v[0] <= v[1])


def is_bool(v: Any) -> bool:
    """A spec's ``true`` or ``false``."""
    return isinstance(v, bool)


def one_of(*words: str) -> Callable[[Any], bool]:
    """A spec value that must be one of ``words``."""
    return lambda v: v in words


def _decisions(trace: Trace) -> list[Any]:
    return [p for s in trace.steps if (p := getattr(s, "p", None)) is not None]


def _integers(trace: Trace) -> bool:
    values = [v for row in trace.rows() for v in row.values()] + [c.value for c in
                                                                  trace.constants]
    return all(not isinstance(v, Fraction | float) or (isinstance(v, Fraction)
                                                       and v.denominator == 1) for v in values)


STEPS = Constraint("steps", "table length in [lo, hi] rows", is_range,
                   "a range [lo, hi] with 0 <= lo <= hi",
                   lambda p, t, v: v[0] <= len(t.steps) <= v[1])
TIE = Constraint("tie", "a decision parameter of 0 occurs / never occurs",
                 one_of("occurs", "never", "any"), "'occurs', 'never' or 'any'",
                 lambda p, t, v: v == "any" or (0 in _decisions(t)) == (v == "occurs"))
BOTH_BRANCHES = Constraint("both_branches", "both decisions (p < 0 and p >= 0) occur", is_bool,
                           "true or false",
                           lambda p, t, v: not v or (any(x < 0 for x in _decisions(t))
                                                     and any(x >= 0 for x in _decisions(t))))
INTEGER_ANSWERS = Constraint("integer_answers", "every value in the table is an integer",
                             is_bool, "true or false", lambda p, t, v: not v or _integers(t))

CANVAS = Constraint("canvas", "every pixel lies on a W × H canvas (0 <= x < W, 0 <= y < H)",
                    lambda v: isinstance(v, list) and len(v) == 2 and all(
                        isinstance(i, int) and not isinstance(i, bool) and i > 0 for i in v),
                    "a canvas size [W, H] of positive integers",
                    lambda p, t, v: all(0 <= x < v[0] and 0 <= y < v[1] for x, y in t.pixels))

DECISION_TABLE = (STEPS, TIE, BOTH_BRANCHES, INTEGER_ANSWERS, CANVAS)
"""The constraints of every table with a decision parameter p (lines, circles, ellipses)."""
