"""Readings of a submitted table: which table, headings, frame and rows it is written in.

Students write one table many ways (issue 11): headings of their own, no
heading row, pixels translated to the centre or the whole symmetric set in
any order, k from 0 or 1, with or without the starting row, one of the
trace's further tables instead of the step table.  :func:`readings` lists
every reading; :func:`best` keeps the one that explains most cells, ties
going to the earliest (the order is documented there and in
docs/checking.md), and the report says in one line which was assumed.
"""

from __future__ import annotations

import dataclasses
import itertools
import keyword
import re
from collections.abc import Callable, Mapping, Sequence
from typing import Any, NamedTuple

from cgkit.check.cells import match
from cgkit.check.columns import SubmittedRow, read_rows
from cgkit.check.headings import HeadingMap, heading_maps
from cgkit.check.numbers import Written
from cgkit.check.submission import RawTable, SubmissionError
from cgkit.core.trace import Table, Trace


class Canonical(NamedTuple):
    """The student's table rearranged into the trace's row layout."""

    rows: tuple[dict[str, Any], ...]
    lines: tuple[dict[str, int], ...]
    description: str


def layouts(rows: Sequence[SubmittedRow], trace: Trace) -> list[Canonical]:
    """Every plausible reading of the student's rows as the trace's steps."""
    start = trace.pixels[0] if trace.pixels else None
    octant = trace.result.get("octant") or trace.result.get("quadrant")
    first_pixel = tuple(octant[0]) if octant else start
    layouts = [_plain(rows, "rows read as the steps k = 0, 1, …")]
    if rows and first_pixel is not None and _pixel(rows[0]) == tuple(first_pixel):
        layouts.append(_plain(rows[1:], f"the first row is the starting pixel {first_pixel} "
                                        "and was not graded"))
        layouts.append(_shifted(rows, f"each row shows p_k beside the pixel before the step "
                                      f"(starting at {first_pixel})"))
    return layouts


def _pixel(row: SubmittedRow) -> tuple[Any, Any]:
    return row.values.get("x"), row.values.get("y")


def _plain(rows: Sequence[SubmittedRow], description: str) -> Canonical:
    return Canonical(tuple(dict(r.values) for r in rows),
                     tuple({k: r.line for k in r.values} for r in rows), description)


def _shifted(rows: Sequence[SubmittedRow], description: str) -> Canonical:
    out, lines = [], []
    for here, after in itertools.pairwise(rows):
        values = {k: v for k, v in here.values.items() if k not in ("x", "y")}
        values.update({k: after.values.get(k) for k in ("x", "y")})
        out.append(values)
        lines.append({**{k: here.line for k in values}, "x": after.line, "y": after.line})
    return Canonical(tuple(out), tuple(lines), description)


def _same(a: Any, b: Any) -> bool:
    """Whether the student's ``a`` says what ``b`` says (:func:`cgkit.check.cells.match`)."""
    return match(a, b) is not None


BLANK = ("-", "—", "–")
"""A text cell written as a dash where the reference has nothing: blank, as plain text has it."""


def _agrees(got: Any, expected: Any) -> bool:
    """A cell graded correct: the same value, or blank where the reference has nothing."""
    if expected is None or expected == "":
        return got is None or got in BLANK
    return _same(got, expected)


def matches(canon: Canonical, steps: Sequence[Mapping[str, Any]], keys: Sequence[str]) -> int:
    return sum(_agrees(row.get(k), ref.get(k))
               for row, ref in zip(canon.rows, steps, strict=False) for k in keys)


def exact(canon: Canonical, steps: Sequence[Mapping[str, Any]], keys: Sequence[str]) -> bool:
    return len(canon.rows) == len(steps) and matches(canon, steps, keys) == len(steps) * len(keys)


class Reading(NamedTuple):
    """One way of reading the submission: which table, which headings, which frame and rows.

    ``further`` is set when the submission is one of the trace's further
    tables (Cohen–Sutherland's region codes, a circle's symmetry table):
    those are graded cell by cell, without method marks or conventions.
    """

    trace: Trace
    rows: tuple[SubmittedRow, ...]
    mapping: HeadingMap
    canon: Canonical
    notes: tuple[str, ...] = ()
    further: bool = False

    @property
    def description(self) -> str:
        """The reading assumed, in one line."""
        return "; ".join((*self.notes, self.canon.description))


def further_trace(trace: Trace, table: Table) -> Trace:
    """One of ``trace``'s further tables as a trace of its own (its rows as the steps).

    Examples
    --------
    >>> from cgkit.core.registry import get
    >>> t = get("clip", "cohen-sutherland").run(p1=(120, 5), p2=(180, 30),
    ...                                          window=(100, 10, 160, 40))
    >>> codes = further_trace(t, t.tables[0])
    >>> [c.key for c in codes.columns][:3], codes.rows()[0]["code"]
    (['point', 'x', 'y'], '0100')
    """
    keys = [c.key for c in table.columns]
    # A further table's key may be no identifier (the z-buffer's frame columns are x
    # values: "x-1"): its record field, and so its key here, is spelled as one.
    names = [k if k.isidentifier() and not keyword.iskeyword(k) else f"c{i}"
             for i, k in enumerate(keys)]
    record = dataclasses.make_dataclass("Row", names, frozen=True)
    steps = tuple(record(**{n: row.get(k) for n, k in zip(names, keys, strict=True)})
                  for row in table.rows)
    columns = tuple(c._replace(key=n) for c, n in zip(table.columns, names, strict=True))
    return dataclasses.replace(trace, title=f"{trace.title}: {table.title}",
                               columns=columns, steps=steps, tables=(), group=None,
                               context=None)


def _looks_like_data(table: RawTable) -> bool:
    """A heading row made of numbers and pixels only: the table has no heading row."""
    def number(cell: str) -> bool:
        try:
            Written.read(cell.strip("()[] "))
        except ValueError:
            return bool(re.fullmatch(r"\(\s*[-−\d./]+\s*[,;]\s*[-−\d./]+\s*\)", cell.strip()))
        return True
    return bool(table.headers) and all(number(h) for h in table.headers)


def headless(table: RawTable, trace: Trace) -> list[tuple[RawTable, str]]:
    """Readings of a table without a heading row: its columns as the trace's, in order.

    Tried when the first row is numbers; columns are the trace's own (with or
    without ``k``), or the pixel (``x y``, ``k x y``, ``p x y``, one pair).

    Examples
    --------
    >>> from cgkit.check.submission import read
    >>> from cgkit.algorithms.line import bresenham
    >>> [(t.headers, why) for t, why in headless(read("0,6,21,11\\n1,2,22,12\\n"),
    ...                                        bresenham((20, 10), (30, 18)))]
    [(('k', 'p', 'x', 'y'), 'no heading row: columns read as k, pₖ, xₖ₊₁, yₖ₊₁')]
    """
    if not _looks_like_data(table):
        return []
    keys = [c.key for c in trace.columns if not c.given]
    n = len(table.headers)
    guesses = [keys, [k for k in keys if k != "k"], ["x", "y"], ["k", "x", "y"],
               ["p", "x", "y"], ["k", "p", "x", "y"]]
    labels = {c.key: c.label for c in trace.columns}
    out: list[tuple[list[str], str]] = []
    for guess in guesses:
        if len(guess) == n and set(guess) <= set(keys) and guess not in [g for g, _ in out]:
            out.append((guess, "no heading row: columns read as " + ", ".join(
                labels[k] for k in guess)))
    body = (table.headers, *table.rows)
    return [(RawTable(tuple(g), body, table.format, table.notes), why) for g, why in out]


def frames(rows: Sequence[SubmittedRow], trace: Trace) -> list[tuple[tuple[SubmittedRow, ...],
                                                                      str]]:
    """The rows as written, translated back to the centre, or sorted out of a symmetric set.

    Examples
    --------
    >>> from cgkit.core.registry import get
    >>> t = get("circle", "midpoint").run(r=2, center=(5, 5))
    >>> rows = [SubmittedRow(1, {"x": 6, "y": 7})]
    >>> [(tuple(dict(r.values) for r in f), why) for f, why in frames(rows, t)][1]
    (({'x': 1, 'y': 2},), 'pixels translated back by the centre (5, 5)')
    """
    out: list[tuple[tuple[SubmittedRow, ...], str]] = [(tuple(rows), "")]
    centre = tuple(trace.params.get("center", (0, 0)))
    pixels = [r for r in rows if r.values.get("x") is not None and r.values.get("y") is not None]
    if not pixels:
        return out
    if centre != (0, 0):
        out.append((tuple(_moved(r, centre) for r in rows),
                    f"pixels translated back by the centre {centre}"))
    octant = trace.result.get("octant") or trace.result.get("quadrant")
    written = {k for r in rows for k, v in r.values.items() if v is not None}
    if octant and written <= {"k", "x", "y"} and len(rows) > len(trace.steps) + 1:
        part = "octant" if "octant" in trace.result else "quadrant"
        # The octant's last step may cross the diagonal by one (x ≤ y + 1): both are tried.
        for moved, why in list(out):
            for past in ((0, 1) if part == "octant" else (None,)):
                kept = _first_part(moved, past)
                if kept:
                    out.append((kept, ((why + "; ") if why else "") + "the whole symmetric "
                                f"set: its {part} points graded, in order of x"))
    return out


def _moved(row: SubmittedRow, centre: tuple[Any, ...]) -> SubmittedRow:
    values = dict(row.values)
    for key, c in zip(("x", "y"), centre, strict=True):
        if values.get(key) is not None:
            values[key] = values[key] - c
    return SubmittedRow(row.line, values)


def _first_part(rows: Sequence[SubmittedRow], past: int | None) -> tuple[SubmittedRow, ...]:
    """The points of the first octant (0 ≤ x ≤ y + ``past``) or quadrant (``past`` None),
    sorted along the curve."""
    seen: dict[tuple[Any, Any], SubmittedRow] = {}
    for r in rows:
        x, y = r.values.get("x"), r.values.get("y")
        if x is None or y is None:
            return ()
        try:
            inside = x >= 0 and y >= 0 and (past is None or x <= y + past)
        except TypeError:  # a value that is no number
            return ()
        if inside:
            seen.setdefault((x, y), r)
    return tuple(seen[p] for p in sorted(seen, key=lambda p: (p[0], -p[1])))


def readings(table: RawTable, trace: Trace) -> list[Reading]:
    """Every reading of the submission, in the order that breaks ties (plainest first).

    Order: the main table before further tables; within one, the heading row
    as written before none, the strict heading assignment before looser ones,
    the rows as written before translated or sorted, then the row layouts
    of :func:`layouts`.  Raises the first reading's error if none works.

    Examples
    --------
    >>> from cgkit.check.submission import read
    >>> from cgkit.algorithms.line import bresenham
    >>> t = bresenham((20, 10), (30, 18))
    >>> [r.description for r in readings(read("x,y\\n20,10\\n21,11\\n"), t)]
    ... # doctest: +NORMALIZE_WHITESPACE
    ['rows read as the steps k = 0, 1, …',
     'the first row is the starting pixel (20, 10) and was not graded',
     'each row shows p_k beside the pixel before the step (starting at (20, 10))']
    """
    out: list[Reading] = []
    error: SubmissionError | None = None
    sources = [(trace, False), *((further_trace(trace, t), True) for t in trace.tables)]
    for source, further in sources:
        tables = [(table, ""), *headless(table, source)]
        for raw, why in tables:
            try:
                maps = heading_maps(raw, source)
            except SubmissionError as e:
                error = error or e
                continue
            for mapping in maps:
                try:
                    rows, _ = read_rows(raw, source, mapping)
                except SubmissionError as e:
                    error = error or e
                    continue
                notes = tuple(n for n in (f"read as {source.title.split(': ')[-1]}" if further
                                          else "", why, mapping.note) if n)
                for framed, how in frames(rows, source):
                    for canon in layouts(framed, source):
                        out.append(Reading(source, framed, mapping, canon,
                                           (*notes, *((how,) if how else ())), further))
    if not out:
        assert error is not None
        raise error
    return out


def best(options: Sequence[Reading], keys: Callable[[Reading], Sequence[str]]) -> Reading:
    """The reading that explains most cells; the earliest of those (see :func:`readings`).

    Examples
    --------
    >>> from cgkit.check.submission import read
    >>> from cgkit.algorithms.line import bresenham
    >>> t = bresenham((20, 10), (30, 18))
    >>> best(readings(read("x,y\\n20,10\\n21,11\\n"), t), lambda r: ["x", "y"]).description
    'the first row is the starting pixel (20, 10) and was not graded'
    """
    scored = [(matches(r.canon, r.trace.rows(), keys(r)), -i) for i, r in enumerate(options)]
    return options[-max(scored)[1]]
