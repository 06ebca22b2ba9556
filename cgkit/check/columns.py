"""Reading a submitted table's cells as exact values keyed by the trace's columns.

Decisions
    *Headings* are matched by :mod:`cgkit.check.headings` (re-exported here).
    *Cells* are numbers as people write them (:mod:`cgkit.check.numbers`:
    ``-35/4``, ``2.5``, ``−3``, ``2 1/2``, ``3√3/2``; decimals remember their
    written places); points, point lists and matrices are nested tuples
    (:mod:`cgkit.check.structured`); formulas (kind ``expr``) and text are
    kept as written.  An empty cell is missing, anything else unreadable is
    an error naming the row and column.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import Any, NamedTuple

from cgkit.check.headings import HeadingMap
from cgkit.check.headings import candidates as candidates  # re-exported for callers
from cgkit.check.headings import map_headings as map_headings
from cgkit.check.headings import normalize as normalize
from cgkit.check.numbers import Written, surd
from cgkit.check.structured import read_structured
from cgkit.check.submission import RawTable, SubmissionError
from cgkit.core.exact import Number
from cgkit.core.trace import Column, Trace


class SubmittedRow(NamedTuple):
    """One submitted row: values by trace column key (None = left blank)."""

    line: int
    values: Mapping[str, Any]


def read_rows(table: RawTable, trace: Trace,
              mapping: HeadingMap | None = None) -> tuple[list[SubmittedRow], HeadingMap]:
    """Every row's cells as exact values keyed by trace column (``mapping``: the headings')."""
    m = mapping or map_headings(table, trace)
    by_key = {c.key: c for c in trace.columns}
    centre = trace.params.get("center", (0, 0))
    rows = []
    for n, raw in enumerate(table.rows, 1):
        values: dict[str, Any] = {}
        for key, i in m.single.items():
            values[key] = _cell(raw[i], by_key[key], n, table.headers[i])
        for i, xk, yk, translated in m.pairs:
            pair = _pair(raw[i], n, table.headers[i])
            if pair is None:
                values[xk] = values[yk] = None
            else:
                dx, dy = centre if translated else (0, 0)
                values[xk], values[yk] = pair[0] - dx, pair[1] - dy
        rows.append(SubmittedRow(n, values))
    return rows, m


def _cell(text: str, column: Column, row: int, heading: str) -> Any:
    t = text.strip()
    if t in ("", "-", "—", "–") and column.kind != "text":
        return None
    if column.kind == "text":
        return t.upper() if t else None  # a dash may be the text ("-" for no unit)
    if column.kind == "expr":
        return t  # written working, compared term by term (cgkit.check.cells.expr_note)
    if column.kind in ("point", "matrix"):
        return read_structured(t)
    if column.key == "region":
        m = re.fullmatch(r"(?i)(?:region|r)?\s*(\d)", t)
        if m:
            return int(m[1])
    try:
        return Written.read(t)
    except ValueError:
        root = surd(t)  # 3√3/2: irrational, compared as the float it is
        if root is not None:
            return root
        raise SubmissionError(f"row {row}, column {heading!r}: expected a number such as 12, "
                              f"-2.5, -35/4 or 3√3/2, got {text!r}") from None


def _pair(text: str, row: int, heading: str) -> tuple[Number, Number] | None:
    t = text.strip()
    if t in ("", "-", "—"):
        return None
    # Split once on the separator rather than with a backtracking pattern.
    inner = t[1:-1] if t.startswith("(") and t.endswith(")") else t
    parts = re.split(r"[,;]", inner) if re.search(r"[,;]", inner) else inner.split()
    try:
        if len(parts) != 2:
            raise ValueError(t)
        return Written.read(parts[0]), Written.read(parts[1])
    except ValueError:
        raise SubmissionError(f"row {row}, column {heading!r}: expected a pixel (x, y), "
                              f"got {text!r}") from None
