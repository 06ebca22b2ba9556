"""Step records that carry their own columns.

A step record is a frozen dataclass; each field that is a table column says
so with :func:`column` (its heading in the terminal and in LaTeX, the
headings textbooks also use, what it means).  :func:`columns` reads them
back in field order, so the record *is* the table's schema: the views print
it, the checker maps students' headings onto it and the sandbox compares
code answers with it.  A field without :func:`column` is data the record
carries but the table does not show; a :func:`state` field is what the step
function carries from row to row (a frame buffer, a stack) and is no part of
any output (:func:`shown_fields`).

Examples
--------
>>> from dataclasses import dataclass
>>> @dataclass(frozen=True, slots=True)
... class Step:
...     k: int = column("k")
...     p: int = column("pₖ", "p_k", aliases=("d_k",), meaning="the decision parameter")
>>> [(c.key, c.label, c.latex, c.aliases) for c in columns(Step)]
[('k', 'k', 'k', ('i', 'n', 'step', '#', 'iteration')), ('p', 'pₖ', 'p_k', ('d_k',))]
>>> columns(Step, p=("dₖ", "d_k"))[1].label
'dₖ'
"""

from __future__ import annotations

import dataclasses
from typing import Any

from cgkit.core.trace import Column

_COLUMN = "cgkit.column"
_STATE = "cgkit.state"

STEP_ALIASES = ("i", "n", "step", "#", "iteration")
"""What tables call the step index ``k``."""


def column(label: str, latex: str = "", *, kind: str = "number", aliases: tuple[str, ...] = (),
           meaning: str = "", given: bool = False) -> Any:
    """A dataclass field that is a table column (see :class:`~cgkit.core.trace.Column`).

    ``latex`` defaults to ``label``; a column labelled ``k`` is the step index
    and gets its usual aliases.
    """
    if label == "k" and not aliases:
        aliases = STEP_ALIASES
    spec = Column("", label, latex or label, kind, given, aliases, meaning)
    return dataclasses.field(metadata={_COLUMN: spec})


def state() -> Any:
    """A dataclass field the step function carries to the next row, never shown or saved.

    It defaults to None, takes no part in comparisons, and :func:`shown_fields`
    (the JSON document's steps) leaves it out; a student's row gets the
    reference row's value for it (:class:`cgkit.core.steps.Given`).
    """
    return dataclasses.field(default=None, compare=False, repr=False, metadata={_STATE: True})


def shown_fields(row: dict[str, Any], record: type) -> dict[str, Any]:
    """``row`` (a step record as a dict) without the :func:`state` fields of ``record``.

    Examples
    --------
    >>> from dataclasses import dataclass
    >>> @dataclass(frozen=True)
    ... class Row:
    ...     k: int = column("k")
    ...     stack: tuple[int, ...] | None = state()
    >>> shown_fields({"k": 0, "stack": (1, 2)}, Row)
    {'k': 0}
    """
    hidden = {f.name for f in dataclasses.fields(record) if f.metadata.get(_STATE)}
    return {k: v for k, v in row.items() if k not in hidden}


def columns(record: type, **labels: tuple[str, str]) -> tuple[Column, ...]:
    """The columns of a step-record class, in field order.

    ``labels`` relabel columns by key, ``(label, latex)``, where one record
    serves two tables (the midpoint line's ``dₖ`` is Bresenham's ``pₖ``).
    """
    out = []
    for f in dataclasses.fields(record):
        spec = f.metadata.get(_COLUMN)
        if spec is None:
            continue
        label, latex = labels.get(f.name, (spec.label, spec.latex))
        out.append(spec._replace(key=f.name, label=label, latex=latex))
    return tuple(out)
