"""Worksheets of formulas: one row per quantity of the hand answer, worked out in order.

A worksheet (a frame-buffer size, a camera's intrinsics, a window-to-viewport
map) is a table whose rows are quantities, not steps: each row gives a
quantity's name, its symbol, its formula, the formula with the numbers
substituted, and the exact value (with its unit).  Later rows use earlier
rows' values by their symbols, so the rows depend on each other and the
worksheet has a step function like any recurrence: row i is worked out from
the given data and the rows before it, and a checked table's previous row
stands in for the method's (a slip in S_bits carries forward to S_bytes).

Decisions stated once
    *A plan, then the rows.*  An algorithm writes its worksheet as a
    :class:`Plan` of :class:`Line` s (each line's value a function of the
    given data and earlier lines, named by their keys); the table is
    ``unfold(sheet_step, plan.sheet(), n)``.
    *Substitution.*  A line's substituted formula is its formula with each
    symbol it is computed from replaced by that value (``W × H`` with W = 640,
    H = 480), unless the line gives its own template (``√{d2}``).
    *Carrying forward.*  The checker hands :func:`sheet_step` a student's
    previous row only, so row i uses the student's value of row i − 1 and the
    method's exact values of the rows before it.
    *Exactness.*  Values are normalised (an integral fraction is an ``int``).

Examples
--------
>>> plan = Plan(W=640, H=480, bpp=12)
>>> plan.add("pixels", "N", "W × H", "px", lambda W, H: W * H)
>>> plan.add("frame-buffer size", "S_bits", "N × bpp", "bit", lambda N, bpp: N * bpp)
>>> [(q.symbol, q.value, q.unit) for q in plan.work().rows]
[('N', 307200, 'px'), ('S_bits', 3686400, 'bit')]

A student who wrote N = 307000 gets S_bits from their own N:

>>> from cgkit.core.steps import resync
>>> resync(sheet_step, plan.sheet(), {"value": 307000}, 1, {})["value"]
3684000
"""

from __future__ import annotations

import inspect
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, NamedTuple

from cgkit.core.exact import Number, normalize
from cgkit.core.records import column, columns
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import Column, Constant, Expr, Table, Trace

_SYMBOL = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


@dataclass(frozen=True, slots=True)
class Formula:
    """One line of a worksheet: the quantity, its formula, the substitution and the value."""

    k: int
    name: str = column("quantity", r"\text{quantity}", kind="text",
                       aliases=("name", "quantity", "what"), meaning="the quantity worked out")
    symbol: str = column("symbol", r"\text{symbol}", kind="text", aliases=("symbol", "sym"),
                         meaning="the quantity's symbol")
    formula: str = column("formula", r"\text{formula}", kind="text", aliases=("formula",),
                          meaning="the formula it is computed by")
    substituted: Expr = column("substituted", r"\text{substituted}", kind="expr",
                               aliases=("substituted", "substitution", "working"),
                               meaning="the formula with the values substituted")
    value: Number = column("value", r"\text{value}", aliases=("value", "result", "answer"),
                           meaning="the exact value")


@dataclass(frozen=True, slots=True)
class Quantity(Formula):
    """A :class:`Formula` line with its unit."""

    unit: str = column("unit", r"\text{unit}", kind="text", aliases=("unit", "units"),
                       meaning="the value's unit")


def sheet_columns(units: bool = True) -> tuple[Column, ...]:
    """The worksheet's columns: quantity, symbol, formula, substituted, value (and unit)."""
    return columns(Quantity if units else Formula)


# Line, Sheet and Worked are named tuples, not dataclasses: plain records built once per
# run, and each dataclass costs a cold start its class creation (the rows, Formula and its
# subclasses, are step records and stay dataclasses).
class Line(NamedTuple):
    """A worksheet line as planned: what it is and how its value follows from known ones.

    ``key`` names the value for later lines (its symbol, unless that is not
    an identifier: ``d²`` is ``d2``); ``compute`` takes the values named by
    its parameters (``lambda N, bpp: N * bpp``), in that order, which are
    also the values the substitution shows.
    """

    k: int
    key: str
    name: str
    symbol: str
    formula: str
    unit: str
    compute: Callable[..., Number]
    uses: tuple[str, ...]
    template: str = ""
    scan: str = ""

    def value(self, known: Mapping[str, Any]) -> Number:
        """The line's exact value from the known values."""
        return normalize(self.compute(*(known[u] for u in self.uses)))

    def substitution(self, known: Mapping[str, Any]) -> Expr:
        """The formula with the values it uses substituted (``W × H`` → ``{W} × {H}``)."""
        text = self.template or _SYMBOL.sub(
            lambda m: f"{{{m[0]}}}" if m[0] in self.uses else m[0], self.formula)
        return Expr(text, tuple((u, known[u]) for u in self.uses))


class Sheet(NamedTuple):
    """The context of :func:`sheet_step`: the given data and the planned lines."""

    given: tuple[tuple[str, Number], ...]
    lines: tuple[Line, ...]
    units: bool = True

    def known(self, i: int, prev: Any) -> dict[str, Any]:
        """The values line ``i`` may use: the given data, the method's values of the lines
        before the previous one, and the previous row's own value."""
        values: dict[str, Any] = dict(self.given)
        for line in self.lines[:max(i - 1, 0)]:
            values[line.key] = line.value(values)
        if prev is not None and i > 0:
            values[self.lines[i - 1].key] = prev.value
        return values


def sheet_step(s: Sheet, prev: Formula | None, i: int, work: Work) -> Formula:
    """Row i of a worksheet: its labels, then the substitution and value from known values."""
    line = s.lines[i]
    known = s.known(i, prev)
    name = work("name", lambda: line.name)
    symbol = work("symbol", lambda: line.symbol)
    formula = work("formula", lambda: line.formula)
    substituted = work("substituted", lambda: line.substitution(known))
    value = work("value", lambda: line.value(known))
    if not s.units:
        return Formula(line.k, name, symbol, formula, substituted, value)
    unit = work("unit", lambda: line.unit)
    if line.scan:
        # Imported here: only a worksheet in sections (the refresh worksheet of ``display
        # screen``) has these rows, and a step record costs every cold start its class.
        from cgkit.algorithms.display.scan import ScanQuantity

        return ScanQuantity(line.k, name, symbol, formula, substituted, value, unit, line.scan)
    return Quantity(line.k, name, symbol, formula, substituted, value, unit)


class Plan:
    """A worksheet being planned: the given data, then its lines in the order worked out."""

    def __init__(self, **given: Number) -> None:
        self.given = given
        self.lines: list[Line] = []
        self.scan = ""
        self._k = 0

    def section(self, scan: str) -> None:
        """Start a section (its rows are numbered from 0 and carry ``scan``)."""
        self.scan, self._k = scan, 0

    def add(self, name: str, symbol: str, formula: str, unit: str,
            compute: Callable[..., Number], template: str = "", key: str = "") -> None:
        """Plan a line whose value is ``compute`` of the known values its parameters name."""
        uses = tuple(inspect.signature(compute).parameters)
        self.lines.append(Line(self._k, key or symbol, name, symbol, formula, unit, compute,
                               uses, template, self.scan))
        self._k += 1

    def sheet(self, units: bool = True) -> Sheet:
        """The planned worksheet, the context its rows are unfolded from."""
        return Sheet(tuple(self.given.items()), tuple(self.lines), units)

    def work(self, units: bool = True) -> Worked:
        """The worksheet worked out: its rows unfolded by :func:`sheet_step`."""
        sheet = self.sheet(units)
        return Worked(sheet, unfold(sheet_step, sheet, len(self.lines)))


class Worked(NamedTuple):
    """A worked-out worksheet: its context and its rows."""

    sheet: Sheet
    rows: tuple[Formula, ...]

    @property
    def values(self) -> dict[str, Number]:
        """The rows' values by key (a later section's line replaces an earlier one's)."""
        return {line.key: row.value for line, row in zip(self.sheet.lines, self.rows, strict=True)}

    def section(self, scan: str) -> dict[str, Number]:
        """The values of one section's rows by key."""
        return {line.key: row.value for line, row in zip(self.sheet.lines, self.rows, strict=True)
                if line.scan == scan}

    def trace(self, title: str, params: Mapping[str, Any], result: Mapping[str, Any],
              notes: tuple[str, ...] = (), *, group: str | None = None,
              constants: tuple[Constant, ...] = (), tables: tuple[Table, ...] = ()) -> Trace:
        """The worksheet as a trace: its rows are the steps, its sheet the step's context."""
        return Trace.of(title, params, constants=constants,
                        columns=sheet_columns(self.sheet.units), steps=self.rows,
                        result=result, tables=tables, group=group, notes=notes,
                        context=self.sheet)
