"""The trace: one algorithm run as typed step records, constants and result.

An algorithm is a generator of frozen step records that reads like the
textbook; its ``run`` function collects them into a :class:`Trace` together
with the parameters, the convention it used, the derived constants (with
their formulas) and the result.  Every view -- terminal table, Markdown,
LaTeX, CSV, JSON, picture, notebook display, grading -- is built from these
fields and never recomputes anything.

Cell kinds
    ``number`` an exact :data:`~cgkit.core.exact.Number`; ``text`` a short string
    (a move such as ``NE``); ``point`` an ``(x, y)`` pair; ``expr`` an
    :class:`Expr` (a formula with its values substituted).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple, Protocol

from cgkit.core.errors import ParamError
from cgkit.core.exact import Number

if TYPE_CHECKING:
    from rich.console import RenderableType

SCHEMA = "cgkit.trace/1"

DEFAULT_MAX_STEPS = 10_000
"""Longest trace built unless ``--max-steps`` is raised (exam tables have < 100 rows)."""


class Column(NamedTuple):
    """A table column: the step-record field it shows and its headings.

    ``label`` is the heading in the terminal and Markdown (Unicode),
    ``latex`` the one in exam keys.  A ``given`` column repeats given data
    (the points a projection starts from): a student may leave it out.
    ``aliases`` are further headings textbooks and students write for it
    (``d_k`` for ``pₖ``), ``meaning`` what it is in words ("the decision
    parameter"), for the checker's reports.
    """

    key: str
    label: str
    latex: str
    kind: str = "number"
    given: bool = False
    aliases: tuple[str, ...] = ()
    meaning: str = ""


@dataclass(frozen=True, slots=True)
class Expr:
    """A formula with its values substituted: ``"2·{dy} − {dx}"`` and ``dy=8, dx=10``.

    Views spell the bound values in their own number style.
    """

    template: str
    bindings: tuple[tuple[str, Number], ...] = ()


class Constant(NamedTuple):
    """A derived constant: symbol, formula, substituted formula, value and a note on its use.

    ``formula`` is empty when the symbol is its own formula (``2Δy``).
    """

    key: str
    symbol: str
    latex: str
    formula: str
    value: Number
    substituted: Expr | None = None
    unit: str = ""
    note: str = ""


class Table(NamedTuple):
    """A secondary table computed by the algorithm (e.g. 8-way symmetric points)."""

    key: str
    title: str
    columns: tuple[Column, ...]
    rows: tuple[Mapping[str, Any], ...]


def step_fields(step: object) -> dict[str, Any]:
    """A step record as a ``{field: value}`` dict (records are frozen dataclasses)."""
    return {f.name: getattr(step, f.name) for f in fields(step)}  # type: ignore[arg-type]


def check_length(n: int, max_steps: int) -> None:
    """Refuse, before running, a trace longer than ``max_steps``.

    Examples
    --------
    >>> check_length(20_000, 10_000)
    Traceback (most recent call last):
    cgkit.core.errors.ParamError: --max-steps: expected at least 20000 for this input, got '10000'
    """
    if n > max_steps:
        raise ParamError("--max-steps", f"at least {n} for this input", max_steps)


@dataclass(frozen=True)
class Trace:
    """One run of one algorithm.

    Attributes
    ----------
    topic, algorithm : str
        Registry names (``line``, ``bresenham``).
    title : str
        Heading for views (``Bresenham line (20, 10) → (30, 18)``).
    params : dict
        The given data, by parameter name.
    convention : dict
        The profile name and every switch the algorithm consulted.
    constants : tuple of Constant
        Derived constants in the order the hand method computes them.
    columns : tuple of Column
        The step table's columns; ``steps`` records have these fields.
    steps : tuple
        Frozen step records.
    result : dict
        ``pixels`` (plotted, translated, in plotting order, no duplicates),
        ``ideal`` (the exact curve, for pictures) and algorithm extras.
    tables : tuple of Table
        Further tables the hand method writes out (symmetry, ...).
    group : str or None
        Step field that splits the table into sections (``region``).
    """

    topic: str
    algorithm: str
    title: str
    params: Mapping[str, Any]
    convention: Mapping[str, str]
    constants: tuple[Constant, ...]
    columns: tuple[Column, ...]
    steps: tuple[Any, ...]
    result: Mapping[str, Any]
    tables: tuple[Table, ...] = ()
    group: str | None = None
    notes: tuple[str, ...] = field(default=())
    context: Any = field(default=None, compare=False, repr=False)
    """What the algorithm's step function works from (its declaration's ``step``):
    the checker re-synchronises a student's row with it.  Never shown or saved."""

    @staticmethod
    def of(title: str, params: Mapping[str, Any], *, constants: tuple[Constant, ...] = (),
           columns: tuple[Column, ...] = (), steps: tuple[Any, ...] = (),
           result: Mapping[str, Any] | None = None, tables: tuple[Table, ...] = (),
           group: str | None = None, notes: tuple[str, ...] = (), context: Any = None) -> Trace:
        """A trace as a declared algorithm returns it: its declaration adds the topic,
        the algorithm's name and the convention record (:func:`cgkit.core.registry.algorithm`)."""
        return Trace("", "", title, params, {}, constants, columns, steps, result or {}, tables,
                     group, notes, context)

    def rows(self) -> list[dict[str, Any]]:
        """Step records as dicts keyed by column key."""
        return [step_fields(s) for s in self.steps]

    def sections(self) -> list[tuple[str, list[Any]]]:
        """Steps split by the ``group`` field: ``[(title, steps), ...]``."""
        if self.group is None:
            return [("", list(self.steps))]
        out: list[tuple[str, list[Any]]] = []
        for s in self.steps:
            g = getattr(s, self.group)
            title = f"{self.group.capitalize()} {g}"
            if not out or out[-1][0] != title:
                out.append((title, []))
            out[-1][1].append(s)
        return out

    @property
    def pixels(self) -> list[tuple[int, int]]:
        """The plotted pixels (``result['pixels']``)."""
        return list(self.result.get("pixels", ()))

    def constant(self, key: str) -> Number:
        """Value of the derived constant ``key``."""
        for c in self.constants:
            if c.key == key:
                return c.value
        raise KeyError(key)

    # -- notebook and rich display, by the views layer (see Presenter) --
    def __rich__(self) -> RenderableType:
        return _presenter().rich(self)

    def _repr_markdown_(self) -> str:
        return _presenter().markdown(self)

    def _repr_html_(self) -> str:
        return _presenter().html(self)

    def to_json(self) -> dict[str, Any]:
        """The ``cgkit.trace/1`` JSON document as Python objects."""
        return _presenter().json(self)

    def check(self, submission: str | bytes | Path, *, pin: Iterable[str] = ()) -> Any:
        """Check a hand-worked table (a path, or its text) against this trace.

        Returns the same :class:`cgkit.check.report.CheckReport` as ``--check``;
        ``pin`` names switches whose other choices get no full marks.  The
        checker is installed by the ``cgkit`` package (:func:`install_checker`).
        """
        if not _CHECKERS:
            raise RuntimeError("no checker installed: import cgkit")
        return _CHECKERS[0](self, submission, frozenset(pin))


class Presenter(Protocol):
    """How traces show themselves: the views layer installs one (:func:`present`).

    The core defines the trace but not its formats; a trace renders itself
    in the terminal and in notebooks through the presenter that
    :mod:`cgkit.views` installs when it is imported (every algorithm package
    imports it), so no import runs from the core up to the views.
    """

    def rich(self, trace: Trace) -> RenderableType: ...
    def markdown(self, trace: Trace) -> str: ...
    def html(self, trace: Trace) -> str: ...
    def json(self, trace: Trace) -> dict[str, Any]: ...


_PRESENTERS: list[Presenter] = []


def present(presenter: Presenter) -> None:
    """Install the views layer's presenter (called once, by :mod:`cgkit.views`)."""
    _PRESENTERS[:] = [presenter]


Checker = Callable[["Trace", "str | bytes | Path", frozenset[str]], Any]
_CHECKERS: list[Checker] = []


def install_checker(checker: Checker) -> None:
    """Install what :meth:`Trace.check` calls (the ``cgkit`` package does, lazily)."""
    _CHECKERS[:] = [checker]


def _presenter() -> Presenter:
    if not _PRESENTERS:
        raise RuntimeError("cgkit.views is not loaded: import cgkit.views to show a trace")
    return _PRESENTERS[0]


def pixels_of(points: Iterable[tuple[int, int]]) -> list[tuple[int, int]]:
    """Points in order with duplicates removed (the symmetric copies of a circle overlap).

    Examples
    --------
    >>> pixels_of([(0, 1), (1, 0), (0, 1)])
    [(0, 1), (1, 0)]
    """
    return list(dict.fromkeys(points))
