"""The result of checking a table: cell verdicts, first error, diagnoses, score.

A :class:`CheckReport` is data: the terminal view, ``--format json`` and the
grader writers (via :meth:`CheckReport.to_result`) all read it.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import TYPE_CHECKING, Any, NamedTuple

from cgkit.check.cells import Written
from cgkit.core.exact import NumberStyle, to_json
from cgkit.core.trace import Expr, Trace

if TYPE_CHECKING:
    from cgkit.core.result import TestResult

VERDICTS = ("correct", "ecf", "wrong", "missing", "extra")
"""``ecf``: wrong against the reference but what the method gives from the
student's own previous row (error carried forward)."""


EXPLAINING = frozenset({"tie-rule", "other-endpoint", "rounding-rule", "float-drift",
                        "equivalent-initialisation", "increments-new-coordinates", "convention",
                        "initial-value", "increment-off", "decision-from-new-p",
                        "early-rounding", "lb-all-r", "lb-p-sign", "lb-bounds"})
"""Named diagnoses that explain the wrong cells: they are said instead of a cell's reason."""

MEANINGS = {"p": "the decision parameter", "x": "x of the pixel plotted",
            "y": "y of the pixel plotted", "region": "the region, 1 or 2",
            "two_x": "the increment term 2x", "two_y": "the increment term 2y",
            "xr": "the real x", "yr": "the real y"}
"""What a column holds, for columns declared without a ``meaning``."""


@dataclass(frozen=True, slots=True)
class Cell:
    """One graded cell: ``index`` in the reference's steps, ``row`` in the submission (1-based).

    ``note`` explains a verdict that needs it: a decimal "accepted as rounded
    to 4 decimal places" (correct), or "a rounded decimal: this value is
    exact, 1/3" (wrong).
    """

    index: int
    k: Any
    column: str
    label: str
    expected: Any
    got: Any
    verdict: str
    row: int | None = None
    note: str = ""
    reason: str = ""  # a wrong cell: the rule, from the student's own previous row

    def to_json(self) -> dict[str, Any]:
        """JSON-ready form (``note`` is null unless the verdict needs explaining)."""
        return {"index": self.index, "k": to_json(self.k), "column": self.column,
                "label": self.label, "expected": _json(self.expected),
                "got": _json(self.got), "verdict": self.verdict, "row": self.row,
                "note": self.note or None, "reason": self.reason or None}


class Diagnosis(NamedTuple):
    """A named mistake (or convention) recognised in the submission."""

    code: str
    title: str
    message: str

    def to_json(self) -> dict[str, str]:
        """JSON-ready form."""
        return {"code": self.code, "title": self.title, "message": self.message}


class CheckReport(NamedTuple):
    """Everything the checker found.

    ``score`` is a fraction of ``max_score``; ``graded_against`` is the trace
    the cells were finally compared with (the reference, or an equivalent
    convention's trace when the policy accepts it).
    """

    reference: Trace
    graded_against: Trace
    cells: tuple[Cell, ...]
    score: Fraction | int
    max_score: Fraction | int
    diagnoses: tuple[Diagnosis, ...] = ()
    convention_detected: dict[str, Any] | None = None
    assumptions: tuple[str, ...] = ()
    ignored_columns: tuple[str, ...] = ()
    not_written: tuple[str, ...] = ()  # column keys the student left out

    @property
    def first_error(self) -> Cell | None:
        """The first cell, in table order, that is not correct, in a column the student wrote.

        A column left out is listed in :attr:`not_written` (and costs marks only
        when the question requires it), never reported as the first wrong step.
        """
        skip = set(self.not_written)
        return next((c for c in self.cells if c.verdict != "correct" and c.column not in skip),
                    None)

    def not_written_text(self) -> list[str]:
        """Each column left out, as its heading and what it is: ``pₖ (the decision parameter)``.

        A column declared without a ``meaning`` borrows the usual one for its key.

        Examples
        --------
        >>> from cgkit.algorithms.line import bresenham
        >>> t = bresenham((20, 10), (30, 18))
        >>> CheckReport(t, t, (), 1, 1, not_written=("p",)).not_written_text()
        ['pₖ (the decision parameter)']
        """
        by_key = {c.key: c for c in self.reference.columns}
        out = []
        for key in self.not_written:
            c = by_key.get(key)
            label = c.label if c is not None else key
            meaning = (c.meaning if c is not None else "") or MEANINGS.get(key, "")
            out.append(f"{label} ({meaning})" if meaning else label)
        return out

    def counts(self) -> dict[str, int]:
        """How many cells got each verdict."""
        return {v: sum(c.verdict == v for c in self.cells) for v in VERDICTS}

    def to_json(self) -> dict[str, Any]:
        """The ``--format json`` document of a check."""
        first = self.first_error
        return {
            "schema": "cgkit.check/1",
            "algorithm": f"{self.reference.topic} {self.reference.algorithm}",
            # Scores as JSON numbers for graders, and exactly as "n/d" for cgkit.
            "score": round(float(self.score), 6),
            "max_score": round(float(self.max_score), 6),
            "score_exact": to_json(self.score),
            "first_error": None if first is None else {
                "k": to_json(first.k), "column": first.label, "key": first.column,
                "expected": _json(first.expected), "got": _json(first.got),
                "verdict": first.verdict, "row": first.row, "note": first.note or None,
                "reason": first.reason or None},
            "counts": self.counts(),
            "cells": [c.to_json() for c in self.cells],
            "diagnoses": [d.to_json() for d in self.diagnoses],
            "convention_detected": self.convention_detected,
            "assumptions": list(self.assumptions),
            "ignored_columns": list(self.ignored_columns),
            "not_written": [{"key": k, "text": t} for k, t in zip(
                self.not_written, self.not_written_text(), strict=True)],
        }

    def feedback(self) -> str:
        """Plain-text feedback: first wrong step, diagnoses, score."""
        lines = []
        first = self.first_error
        if first is None:
            lines.append("Every cell is correct.")
        else:
            where = f"k = {first.k}" if first.k is not None else f"row {first.index + 1}"
            why = f" ({first.note})" if first.note else ""
            lines.append(f"First wrong step: {where}, column {first.label}: expected "
                         f"{_show(first.expected)}, got {_show(first.got)}{why}.")
            if first.reason and not any(d.code in EXPLAINING for d in self.diagnoses):
                lines.append(f"Why: {first.reason}")
        rounded = [c for c in self.cells if c.verdict in ("correct", "ecf") and c.note]
        if rounded:
            c = rounded[0]
            where = f"k = {c.k}" if c.k is not None else f"row {c.index + 1}"
            lines.append(f"Rounded decimals accepted: {len(rounded)} cell"
                         f"{'' if len(rounded) == 1 else 's'} (first: {where}, column "
                         f"{c.label}, {_show(c.got)} for {_show(c.expected)}, {c.note}).")
        if self.not_written:
            lines.append("Not written: " + ", ".join(self.not_written_text()) + ".")
        lines += [f"{d.title}: {d.message}" for d in self.diagnoses]
        lines += [f"Assumed: {a}" for a in self.assumptions]
        exact = "" if Fraction(self.score).denominator == 1 else f" (exactly {_show(self.score)})"
        lines.append(f"Score: {float(self.score):.3g} of {_show(self.max_score)}{exact}")
        return "\n".join(lines)

    def to_result(self, name: str, visibility: str = "visible") -> TestResult:
        """This check as one graded item for the grader writers."""
        # Imported here: a student's --check never makes a graded item, and the
        # two result dataclasses cost about 9 M instructions to define.
        from cgkit.core.result import TestResult, status_for

        return TestResult(name, self.score, self.max_score,
                          status_for(self.score, self.max_score), self.feedback(),
                          visibility=visibility, tags=tuple(d.code for d in self.diagnoses),
                          data=self.to_json())


def _json(v: Any) -> Any:
    """A cell value for JSON: exact numbers per cgkit's encoding, anything else as text.

    A formula is its text with exact values, as in the trace's JSON.
    """
    if isinstance(v, Expr):
        from cgkit.views.cells import expr

        return expr(v, NumberStyle("fractions"))
    if isinstance(v, tuple | list):
        return [_json(x) for x in v]
    if v is None or isinstance(v, bool | str | int | float | Fraction):
        return to_json(v)
    return str(v)  # e.g. a surd such as √2/2


def _show(v: Any) -> str:
    if v is None:
        return "nothing"
    if isinstance(v, Written):
        return str(v)  # a decimal as the student wrote it
    if isinstance(v, Expr):
        from cgkit.views.cells import expr

        return expr(v, NumberStyle())
    if isinstance(v, tuple | list):
        return "(" + ", ".join(_show(x) for x in v) + ")"
    if isinstance(v, Fraction):
        return str(v.numerator) if v.denominator == 1 else f"{v.numerator}/{v.denominator}"
    return str(v)
