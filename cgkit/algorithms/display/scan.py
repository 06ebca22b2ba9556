"""The row of a worksheet in sections: a quantity with the section it belongs to.

:func:`cgkit.algorithms.display.worksheet.sheet_step` makes these rows for the
lines a :class:`~cgkit.algorithms.display.worksheet.Plan` adds after
``section(...)`` (``display screen``'s ``interlaced`` and ``progressive``
refresh); it is apart from the worksheet module so that worksheets without
sections (a camera's intrinsics, a frame buffer's size) do not create it.

Examples
--------
>>> from cgkit.algorithms.display.worksheet import Plan
>>> plan = Plan(f=60)
>>> plan.section("interlaced")
>>> plan.add("field rate", "f_field", "2f", "Hz", lambda f: 2 * f)
>>> row = plan.work().rows[0]
>>> type(row).__name__, row.scan, row.value
('ScanQuantity', 'interlaced', 120)
"""

from __future__ import annotations

from dataclasses import dataclass

from cgkit.algorithms.display.worksheet import Quantity


@dataclass(frozen=True, slots=True)
class ScanQuantity(Quantity):
    """A :class:`Quantity` of one section of the worksheet (``interlaced``, ``progressive``)."""

    scan: str = ""
