"""Reading a submitted table: CSV/TSV, Markdown pipe tables, plain aligned text, JSON.

Decisions
    *Bounded.*  At most :data:`MAX_BYTES` of input and :data:`MAX_ROWS`
    rows; anything larger is refused before parsing.
    *A path is read as a student's file* (:mod:`cgkit.check.files`): a link,
    a folder or a named pipe is refused, never followed or waited on.
    *Text only.*  UTF-8 (a BOM is dropped); NUL bytes, other encodings,
    NaN and infinities are errors, never guesses.
    *Format* comes from the file suffix when there is one, else from the
    content: ``{``/``[`` JSON, ``|`` Markdown, a tab TSV, a comma in the
    heading line CSV, otherwise columns separated by runs of spaces.
    *Pairs.*  A cell ``(21, 11)`` stays one cell here, in plain text too (a
    bracket keeps its spaces: ``((0, 0), (5/2, 0))``, ``[1 0; 0 1]``);
    splitting a pair column into x and y is :mod:`cgkit.check.columns`' job.

Every failure is a :class:`SubmissionError` whose message names the row and
column (1-based, as the student sees them) where it can.
"""

from __future__ import annotations

import csv
import io
import itertools
import re
from pathlib import Path
from typing import NamedTuple

from cgkit.check.files import StudentFileError, StudentFileTooLarge, read_student_file
from cgkit.core.errors import CgkitError

MAX_BYTES = 1_000_000
"""Largest submission read (a 10 000-row table is about 300 kB)."""

MAX_ROWS = 5_000
"""Most rows accepted: exam tables have tens, generated ones thousands."""

MAX_COLUMNS = 60
"""Most columns accepted (a table has a handful; a symmetry table nine)."""

MAX_JSON_DEPTH = 20
"""Deepest JSON nesting accepted (a trace document is 4 deep)."""


class SubmissionError(CgkitError):
    """A submission that cannot be read as a table."""


class RawTable(NamedTuple):
    """A table as typed: headings and rows of cell text, plus what was assumed."""

    headers: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]
    format: str
    notes: tuple[str, ...] = ()


def read(source: str | bytes | Path, fmt: str | None = None) -> RawTable:
    """Read a submission from a path, bytes or text.

    Parameters
    ----------
    source : path, bytes or str
        A path is read (bounded); bytes are decoded as UTF-8; str is used as is.
    fmt : str, optional
        ``csv``, ``tsv``, ``markdown``, ``plain`` or ``json``; detected when omitted.

    Examples
    --------
    >>> t = read("| k | p_k | (x_{k+1}, y_{k+1}) |\\n|---|---|---|\\n| 0 | 6 | (21, 11) |\\n")
    >>> t.format, t.headers, t.rows
    ('markdown', ('k', 'p_k', '(x_{k+1}, y_{k+1})'), (('0', '6', '(21, 11)'),))
    >>> read("k p x y\\n0 6 21 11\\n1 2 22 12").rows[1]
    ('1', '2', '22', '12')
    """
    name = ""
    if isinstance(source, Path):
        name = source.name
        if fmt is None:
            fmt = _FORMAT_BY_SUFFIX.get(source.suffix.lower())
        try:
            source = read_student_file(source, MAX_BYTES)
        except StudentFileTooLarge:
            raise SubmissionError(f"{name}: larger than {MAX_BYTES} bytes") from None
        except StudentFileError as e:
            raise SubmissionError(str(e)) from None
    if isinstance(source, bytes):
        if source.startswith((b"\x89PNG", b"\x93NUMPY")):
            raise SubmissionError(f"{name or 'submission'}: a picture or array, not a table: "
                                  "give your table as CSV, Markdown, plain text or JSON, or "
                                  "check a frame buffer with --as framebuffer")
        if len(source) > MAX_BYTES:
            raise SubmissionError(f"{name or 'submission'}: larger than {MAX_BYTES} bytes")
        try:
            text = source.decode("utf-8-sig")
        except UnicodeDecodeError as e:
            raise SubmissionError(f"{name or 'submission'}: not UTF-8 text "
                                  f"(byte {e.start})") from None
    else:
        text = source.removeprefix("\ufeff")
        if len(text) > MAX_BYTES:
            raise SubmissionError(f"submission: larger than {MAX_BYTES} characters")
    if "\x00" in text:
        raise SubmissionError(f"{name or 'submission'}: contains NUL characters; not a text table")
    text = text.replace("\r\n", "\n").replace("\r", "\n")
    try:
        fmt = fmt or _detect(text)
        if fmt not in _READERS:
            raise SubmissionError(f"format: expected one of {', '.join(_READERS)}, got {fmt!r}")
        table = _joined(_READERS[fmt](text))
    except SubmissionError as e:
        if name and str(e).startswith("submission: "):  # name the file the student gave
            raise SubmissionError(f"{name}: {str(e).removeprefix('submission: ')}") from None
        raise
    if not table.rows:
        raise SubmissionError("submission: no table rows found")
    if len(table.rows) > MAX_ROWS:
        raise SubmissionError(f"submission: {len(table.rows)} rows; at most {MAX_ROWS} accepted")
    if len(table.headers) > MAX_COLUMNS:  # before any heading is matched: 50 000 cost seconds
        raise SubmissionError(f"submission: {len(table.headers)} columns; at most "
                              f"{MAX_COLUMNS} accepted")
    for i, row in enumerate(table.rows, 1):
        if len(row) != len(table.headers):
            raise SubmissionError(f"row {i}: {len(row)} cells but {len(table.headers)} headings")
    return table


def _joined(table: RawTable) -> RawTable:
    """A table split in parts, each under the same heading row, read as one.

    Examples
    --------
    >>> t = _joined(RawTable(("k", "p"), (("0", "6"), ("k", "p"), ("1", "2")), "csv"))
    >>> t.rows, t.notes
    ((('0', '6'), ('1', '2')), ('a table split in 2 parts was read as one',))
    """
    repeats = sum(r == table.headers for r in table.rows)
    if not repeats:
        return table
    rows = tuple(r for r in table.rows if r != table.headers)
    return RawTable(table.headers, rows, table.format,
                    (*table.notes, f"a table split in {repeats + 1} parts was read as one"))


_FORMAT_BY_SUFFIX = {".csv": "csv", ".tsv": "tsv", ".tab": "tsv", ".md": "markdown",
                     ".markdown": "markdown", ".json": "json", ".txt": None}


def _detect(text: str) -> str:
    stripped = text.lstrip()
    if stripped[:1] in ("{", "["):
        return "json"
    lines = [ln for ln in text.split("\n") if ln.strip()]
    if not lines:
        raise SubmissionError("submission: empty")
    if any("|" in a and _is_rule(_pipe_cells(b)) for a, b in itertools.pairwise(lines)):
        return "markdown"
    if sum("|" in ln for ln in lines) >= max(2, len(lines) // 2):
        return "markdown"  # pipes typed without the |---| row
    if "\t" in lines[0]:
        return "tsv"
    # A comma inside "(x, y)" is part of a heading, not a CSV separator.
    if re.search(r"[,;]", re.sub(r"\([^()]*\)", "", lines[0])):
        return "csv"
    return "plain"


def _delimited(text: str, delimiter: str, fmt: str) -> RawTable:
    if text.count("\n") > MAX_ROWS + 10:
        raise SubmissionError(f"submission: more than {MAX_ROWS} rows")
    try:
        records = [r for r in csv.reader(io.StringIO(text), delimiter=delimiter)
                   if any(c.strip() for c in r)]
    except csv.Error as e:
        raise SubmissionError(f"submission: not valid {fmt.upper()} ({e})") from None
    if not records:
        raise SubmissionError("submission: empty")
    head, *rows = (_rejoin(r, delimiter) for r in records)
    return RawTable(tuple(c.strip() for c in head), tuple(tuple(c.strip() for c in r)
                                                          for r in rows), fmt)


def _rejoin(cells: list[str], delimiter: str) -> list[str]:
    """Cells split at a delimiter inside brackets, joined again: ``(x_i``, `` y_i)``.

    Examples
    --------
    >>> _rejoin(["1", "(2.44", " 1.71)", "[1", "2]"], ",")
    ['1', '(2.44, 1.71)', '[1,2]']
    """
    out: list[str] = []
    depth = 0
    for c in cells:
        if depth > 0:
            out[-1] += delimiter + c
        else:
            out.append(c)
        depth = max(depth + c.count("(") + c.count("[") - c.count(")") - c.count("]"), 0)
    return out


def _csv(text: str) -> RawTable:
    """Comma-separated, or semicolon-separated where a decimal comma is the custom.

    Examples
    --------
    >>> _csv("k;x;y\\n0;1;2\\n").rows, _csv("k,(x; y)\\n0,(1; 2)\\n").headers
    ((('0', '1', '2'),), ('k', '(x; y)'))
    """
    first = re.sub(r"\([^()]*\)", "", text.lstrip().split("\n", 1)[0])
    return _delimited(text, ";" if ";" in first and "," not in first else ",", "csv")


def _tsv(text: str) -> RawTable:
    return _delimited(text, "\t", "tsv")


_RULE_CELL = re.compile(r":?-+:?")


def _is_rule(cells: list[str]) -> bool:
    """A GFM delimiter row: every cell ``---``, ``:--``, ``--:`` or ``:-:``."""
    return bool(cells) and all(_RULE_CELL.fullmatch(c) for c in cells)


def _markdown(text: str) -> RawTable:
    """GFM pipe tables: a heading line, a delimiter row, rows until a line without ``|``.

    Further tables with the same headings (an ellipse's region 2) are joined;
    tables with other headings (a symmetry table) are left out, with a note.
    """
    lines = text.split("\n")
    if sum("|" in ln for ln in lines) > MAX_ROWS + 10:
        raise SubmissionError(f"submission: more than {MAX_ROWS} rows")
    head: list[str] | None = None
    rows: list[tuple[str, ...]] = []
    skipped = 0
    i = 0
    while i < len(lines) - 1:
        if "|" in lines[i] and "|" in lines[i + 1] and _is_rule(_pipe_cells(lines[i + 1])):
            heading = _pipe_cells(lines[i])
            body = []
            i += 2
            while i < len(lines) and "|" in lines[i]:
                body.append(tuple(_pipe_cells(lines[i])))
                i += 1
            if head is None:
                head = heading
            if heading == head:
                rows += body
            else:
                skipped += 1
            continue
        i += 1
    if head is None:
        # No delimiter row: take every line with a pipe, the first as the headings.
        piped = [_pipe_cells(ln) for ln in lines if "|" in ln]
        if len(piped) < 2:
            raise SubmissionError("submission: no Markdown table found (a heading line, "
                                  "then a delimiter row such as |---|---|)")
        head, rows = piped[0], [tuple(r) for r in piped[1:]]
    notes = (f"{skipped} table(s) with other headings left out",) if skipped else ()
    return RawTable(tuple(head), tuple(rows), "markdown", notes)


def _pipe_cells(line: str) -> list[str]:
    line = line.strip()
    line = line[1:] if line.startswith("|") else line
    line = line[:-1] if line.endswith("|") and not line.endswith("\\|") else line
    return [c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", line)]


_PAIR_OR_WORD = re.compile(r"\([^()]*\)|\S+")


def _plain(text: str) -> RawTable:
    lines = [ln for ln in text.split("\n") if ln.strip()]
    if not lines:
        raise SubmissionError("submission: empty")
    if len(lines) > MAX_ROWS + 1:
        raise SubmissionError(f"submission: more than {MAX_ROWS} rows")
    # Cells are separated by whitespace, except inside brackets: "(21, 11)", "[1 0; 0 1]".
    head, *rows = (_plain_cells(ln) for ln in lines)
    head = _join_pair_headings(head)
    return RawTable(tuple(head), tuple(tuple(r) for r in rows), "plain")


def _plain_cells(line: str) -> list[str]:
    """A plain line's cells: runs of non-space, where brackets keep their spaces.

    ``(21, 11)``, ``((0, 0), (5/2, 0))`` and ``[1 0; 0 1]`` are one cell each;
    a line with an unclosed bracket falls back to splitting at every space
    outside a simple ``( … )``.

    Examples
    --------
    >>> _plain_cells("0  ((0, 0), (5/2, 0))  [1 0; 0 1]  (21, 11)")
    ['0', '((0, 0), (5/2, 0))', '[1 0; 0 1]', '(21, 11)']
    >>> _plain_cells("k (x 3")
    ['k', '(x', '3']
    """
    cells: list[str] = []
    start: int | None = None
    depth = 0
    for i, ch in enumerate(line):
        if ch in "([":
            depth += 1
        elif ch in ")]":
            depth = max(depth - 1, 0)
        if ch.isspace() and depth == 0:
            if start is not None:
                cells.append(line[start:i])
                start = None
        elif start is None:
            start = i
    if depth:
        return [m.group(0) for m in _PAIR_OR_WORD.finditer(line)]
    if start is not None:
        cells.append(line[start:])
    return cells


def _join_pair_headings(head: list[str]) -> list[str]:
    # "(x_{k+1}," "y_{k+1})" typed with a space inside a heading: rejoin.
    out: list[list[str]] = []
    depth = 0  # unclosed "(" in the heading being built
    for word in head:
        if out and depth > 0:
            out[-1].append(word)
        else:
            out.append([word])
        depth = max(depth + word.count("(") - word.count(")"), 0)
    return [" ".join(parts) for parts in out]


def _json(text: str) -> RawTable:
    from cgkit.check.jsontable import read_json

    return read_json(text)


_READERS = {"csv": _csv, "tsv": _tsv, "markdown": _markdown, "plain": _plain, "json": _json}
