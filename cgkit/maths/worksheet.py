"""The worksheet row the plane, back-face and ray traces share.

A worksheet is a table of quantities worked out one after another (a
plane's A, B, C, D; a back face's V·N; a ray's t): each row names the
quantity, gives its formula, the formula with the values substituted, and
the value.  It lives apart from :mod:`cgkit.maths.space` so that the methods
that use 3-D planes without a worksheet (the depth buffer, the scan-line
method, area subdivision, the A-buffer) do not create this record.

Examples
--------
>>> [c.key for c in WORK_COLUMNS]
['k', 'name', 'symbol', 'formula', 'substituted', 'value']
"""

from __future__ import annotations

from dataclasses import dataclass

from cgkit.core.exact import Number
from cgkit.core.records import column, columns
from cgkit.core.trace import Expr


@dataclass(frozen=True, slots=True)
class WorkRow:
    """One worksheet line: the quantity, its formula, the substitution and the value."""

    k: int = column("k")
    name: str = column("quantity", r"\text{quantity}", kind="text", aliases=("name", "what"),
                       meaning="what the line works out")
    symbol: str = column("symbol", r"\text{symbol}", kind="text", aliases=("sym",),
                         meaning="its symbol")
    formula: str | None = column("formula", r"\text{formula}", kind="text",
                                 aliases=("equation", "rule"), meaning="its formula")
    substituted: Expr | None = column("substituted", r"\text{substituted}", kind="expr",
                                      aliases=("substitution", "working", "values"),
                                      meaning="the formula with the values substituted")
    value: Number | None = column("value", r"\text{value}", aliases=("result", "="),
                                  meaning="its value")


WORK_COLUMNS = columns(WorkRow)
