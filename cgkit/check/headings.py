"""Mapping what students write as headings onto a trace's columns.

Decisions
    *Headings* are compared after normalising: case, spaces, ``$``, ``\\``,
    braces and underscores are dropped, Unicode subscripts become plain
    (``x_{k+1}``, ``x(k+1)``, ``xₖ₊₁`` and ``xk+1`` are all ``xk+1``), primes
    are one mark (``x′``, ``x'``) and Greek letters their names (``θ_i`` is
    ``thetai``).  A heading matches, closest first (:func:`candidates`): a
    column's key, label or LaTeX heading exactly (0), the same keeping case
    (1), ignoring case (2), an alias -- the column's own or :data:`ALIASES`
    -- (3), or any of these once a unit or decoration is dropped from either
    side (4: ``θ_i`` and ``θ_i (°)``, ``x [px]``).
    *Assignment.*  Closeness classes are settled in order, so a case-exact
    match is never moved to let a looser one fit (``I`` and ``i``); within a
    class, as many headings as possible find a column.  That strict
    assignment is one reading; :func:`heading_maps` adds the one that gives
    the most headings a column whatever their closeness (DDA ``x y round(x)
    round(y)``: ``x`` is the pixel's key and the real x's alias) and each
    other choice for an ambiguous heading; the checker keeps the reading that
    explains most cells (ties: the order listed).
    *Pairs.*  A heading such as ``(x, y)`` or ``(x_{k+1}, y_{k+1})`` holds
    the x and y columns as ``(21, 11)``.  ``plotted``/``translated`` pairs
    hold the centre-translated pixel and are translated back.
"""

from __future__ import annotations

import functools
import itertools
import re
from collections.abc import Mapping
from typing import NamedTuple

from cgkit.check.submission import RawTable, SubmissionError
from cgkit.core.trace import Column, Trace

_SUB = dict(zip("₀₁₂₃₄₅₆₇₈₉ₖ₊₋ᵢ′‘’", "0123456789k+-i" + "'" * 3, strict=True))
_GREEK = {"θ": "theta", "φ": "phi", "ϕ": "phi", "α": "alpha", "β": "beta", "γ": "gamma",
          "ψ": "psi", "ω": "omega", "λ": "lambda", "μ": "mu", "σ": "sigma"}
_UNIT = re.compile(r"(?<=.)\s*(?:[(\[](?!(?:k|i)(?:\+1)?[)\]])[^()\[\]]*[)\]]|/?°|[→↙↓↘←↑↗↖])$")

ALIASES: dict[str, tuple[str, ...]] = {
    "k": ("k", "i", "n", "step", "#", "iteration"),
    "p": ("p", "pk", "pi", "d", "dk", "di", "decision", "decisionparameter", "p1k", "p2k",
          "p1", "p2", "p1,k", "p2,k", "e", "err", "error"),
    "x": ("x", "xk+1", "xi+1", "xk", "xnew", "xnext", "roundx", "round(x)", "xplot", "xpixel"),
    "y": ("y", "yk+1", "yi+1", "yk", "ynew", "ynext", "roundy", "round(y)", "yplot", "ypixel"),
    "region": ("region", "reg", "r"),
    "move": ("move", "direction", "dir", "choice", "pixelchosen"),
    "re": ("re", "rez", "rezk", "re(z)", "re(zk)", "x", "xk", "real"),
    "im": ("im", "imz", "imzk", "im(z)", "im(zk)", "y", "yk", "imag", "imaginary"),
    "r2": ("r2", "|z|^2", "|z|²", "|zk|^2", "|zk|²", "|z|2", "|zk|2", "x^2+y^2", "x²+y²",
           "xk^2+yk^2", "xk²+yk²"),
    "escaped": ("escaped", "escaped?", "escape", "escapes", "escapes?", "|z|^2>4", "|z|²>4",
                "|zk|^2>4", "|zk|²>4", "|z|>2", "|zk|>2", "|z|>2?", "x^2+y^2>4", "x²+y²>4"),
}
"""Canonical column → the normalised headings that mean it."""

_PAIR = ("(x,y)", "(xk+1,yk+1)", "(xi+1,yi+1)", "pixel", "point", "(xk,yk)", "xy")
_PLOTTED = ("plotted", "translated", "plottedpixel", "(x+xc,y+yc)", "(xc+x,yc+y)",
            "(xc+xk+1,yc+yk+1)", "(xk+1+xc,yk+1+yc)", "pixel(translated)")



def _plain_chars(heading: str) -> str:
    return "".join(_SUB.get(c, _GREEK.get(c, c)) for c in heading.strip()).replace("\u2212", "-")


def normalize(heading: str) -> str:
    """A heading reduced to what tells headings apart.

    Examples
    --------
    >>> [normalize(h) for h in ("x_{k+1}", "x(k+1)", "xₖ₊₁", "P_k", "(x_{k+1}, y_{k+1})")]
    ['xk+1', 'xk+1', 'xk+1', 'pk', '(xk+1,yk+1)']
    >>> normalize("θ_i (°)"), normalize("x₁′")
    ('thetai(°)', "x1'")
    """
    return _normalize_keeping_case(heading).lower()


def _normalize_keeping_case(heading: str) -> str:
    """:func:`normalize` without dropping case (``P_k`` stays ``Pk``)."""
    h = re.sub(r"[\s$\\{}_]", "", _plain_chars(heading))
    return re.sub(r"^([A-Za-z]\d?)\(([kKiI]\+1|[kKiI])\)$", r"\1\2", h)


def undecorate(normal: str) -> str:
    """A normalised heading without a trailing unit or decoration (``(°)``, ``[px]``, ``°``).

    Examples
    --------
    >>> [undecorate(normalize(h)) for h in ("θ_i (°)", "x [px]", "φ°", "x(k+1)", "round(x)")]
    ['thetai', 'x', 'phi', 'xk+1', 'round(x)']
    >>> undecorate(normalize("rₖ = qₖ/pₖ")), undecorate(normalize("x²+y²>4"))
    ('rk', 'x²+y²>4')
    >>> undecorate(normalize("7e/16 →"))
    '7e/16'
    """
    # "rₖ = qₖ/pₖ", "e = old − new": a heading that defines its column is its name.
    stripped = _UNIT.sub("", normal.split("=", 1)[0] if "=" in normal[1:] else normal)
    # round(x) keeps its bracket: what is left must not end in a function name.
    return normal if not stripped or stripped.endswith(("round", "floor", "ceil")) else stripped


class HeadingMap(NamedTuple):
    """Where each trace column is in the submission, and how that was decided."""

    single: Mapping[str, int]
    pairs: tuple[tuple[int, str, str, bool], ...]  # (index, xkey, ykey, translated)
    ignored: tuple[str, ...]
    note: str = ""  # the reading, when it is not the plainest: "x read as xₖ₊₁"


def candidates(heading: str, columns: tuple[Column, ...]) -> list[tuple[int, str]]:
    """The trace columns ``heading`` may name, as ``(closeness, key)``, closest first.

    Closeness 0: the heading is a column's key, label or LaTeX heading as
    written; 1: it is after normalising but keeping case; 2: after dropping
    case too; 3: it is an alias (the column's own, or :data:`ALIASES`); 4: it
    is one of these once a unit or decoration is dropped (:func:`undecorate`).

    Examples
    --------
    >>> cols = (Column("i", "i", "i"), Column("intensity", "I", "I"))
    >>> candidates("I", cols), candidates("i", cols), candidates("step", (Column("k", "k", "k"),))
    ([(0, 'intensity'), (2, 'i')], [(0, 'i'), (2, 'intensity')], [(3, 'k')])
    >>> candidates("θ_i", (Column("theta", "θ_i (°)", "θ_i (°)"),))
    [(4, 'theta')]
    """
    exact = heading.strip()
    kept, folded = _normalize_keeping_case(heading), normalize(heading)
    if not folded:
        return []  # an empty heading names nothing
    tables, order = _index(columns)
    best: dict[str, int] = {}
    forms = (exact, kept, folded, folded, undecorate(folded))
    for rank, (table, form) in enumerate(zip(tables, forms, strict=True)):
        for key in table.get(form, ()):
            best.setdefault(key, rank)
    return sorted(((r, k) for k, r in best.items()), key=lambda rk: (rk[0], order[rk[1]]))


@functools.lru_cache(maxsize=64)
def _index(columns: tuple[Column, ...]) -> tuple[tuple[dict[str, list[str]], ...],
                                                 dict[str, int]]:
    """Column keys by exact name, case-kept and folded normal form, alias, bare form; key order."""
    tables: tuple[dict[str, list[str]], ...] = ({}, {}, {}, {}, {})
    for c in columns:
        names = (c.key, c.label, c.latex)
        aliases = {normalize(a) for a in c.aliases} | set(ALIASES.get(c.key, ()))
        forms = ({n.strip() for n in names}, {_normalize_keeping_case(n) for n in names},
                 {normalize(n) for n in names}, aliases,
                 {undecorate(normalize(n)) for n in names} | {undecorate(a) for a in aliases})
        for table, found in zip(tables, forms, strict=True):
            for name in sorted(found):
                table.setdefault(name, []).append(c.key)
    return tables, {c.key: i for i, c in enumerate(columns)}


def _assign(options: list[list[tuple[int, str]]], loose: bool = False) -> dict[int, str]:
    """Heading index → column key: closest matches first, as many headings as possible.

    Closeness classes are settled in order (an exact heading is never moved
    to let a looser one fit); within a class, augmenting paths (Kuhn's
    algorithm) give the most headings a column.  ``loose`` settles all
    classes at once (closer columns tried first): the most headings matched.

    Examples
    --------
    ``matrix`` is the label of ``name`` and the key of ``matrix``; ``entries``
    is only ``matrix``'s label, so ``matrix`` goes to ``name``:

    >>> _assign([[(0, "name"), (0, "matrix")], [(0, "matrix")]])
    {0: 'name', 1: 'matrix'}
    >>> _assign([[(0, "p")], [(3, "p")]])  # p and pk: the second finds no column
    {0: 'p'}
    >>> _assign([[(0, "x"), (3, "xr")], [(3, "x")]], loose=True)  # DDA: x, round(x)
    {0: 'xr', 1: 'x'}
    """
    owner: dict[str, int] = {}  # key → heading index
    for ranks in ([range(5)] if loose else [range(r, r + 1) for r in range(5)]):
        edges = {i: [k for r, k in opts if r in ranks and k not in owner]
                 for i, opts in enumerate(options) if i not in owner.values()}
        trial: dict[str, int] = {}
        for i in edges:
            _augment(i, edges, trial, set())
        owner.update(trial)
    return {i: k for k, i in sorted(owner.items(), key=lambda kv: kv[1])}


def _augment(i: int, edges: Mapping[int, list[str]], trial: dict[str, int],
             seen: set[str]) -> bool:
    for k in edges[i]:
        if k not in seen:
            seen.add(k)
            if k not in trial or _augment(trial[k], edges, trial, seen):
                trial[k] = i
                return True
    return False


MAX_MAPS = 12
"""Most heading assignments tried for one table (each is graded: bounded work)."""


def heading_maps(table: RawTable, trace: Trace) -> list[HeadingMap]:
    """Every plausible assignment of the headings, the strict one first.

    Raises the strict assignment's :class:`SubmissionError` if none is possible.

    Examples
    --------
    >>> from cgkit.check.submission import read
    >>> from cgkit.algorithms.line import dda
    >>> t = read("k,x,y,round(x),round(y)\\n0,1,0.5,1,1\\n")
    >>> [dict(m.single) for m in heading_maps(t, dda((0, 0), (4, 2)))][0]
    {'k': 0, 'xr': 1, 'yr': 2, 'x': 3, 'y': 4}
    """
    options = [candidates(h, trace.columns) for h in table.headers]
    tries = [_assign(options), _assign(options, loose=True)]
    ambiguous = [i for i, o in enumerate(options) if len(o) > 1][:3]
    for choice in itertools.product(*(range(len(options[i])) for i in ambiguous)):
        if any(choice):
            forced = list(options)
            for i, c in zip(ambiguous, choice, strict=True):
                forced[i] = [(0, options[i][c][1])]  # this heading means its c-th candidate
            tries.append(_assign(forced))
    out: list[HeadingMap] = []
    error: SubmissionError | None = None
    seen: list[dict[int, str]] = []
    for n, assigned in enumerate(tries):
        if assigned in seen or len(out) >= MAX_MAPS:
            continue
        seen.append(assigned)
        try:
            out.append(_heading_map(table, trace, options, assigned, n > 0))
        except SubmissionError as e:
            error = error or e
    if not out:
        assert error is not None
        raise error
    return out


def map_headings(table: RawTable, trace: Trace) -> HeadingMap:
    """The first of :func:`heading_maps`: the closest assignment that works.

    Examples
    --------
    A column keyed ``i`` and one labelled ``I``: each heading finds its own.

    >>> from cgkit.check.submission import read
    >>> from cgkit.algorithms.line import bresenham
    >>> t = bresenham((20, 10), (30, 18))
    >>> t = Trace(t.topic, t.algorithm, t.title, t.params, t.convention, t.constants,
    ...           (Column("i", "i", "i"), Column("p", "I", "I")), (), {})
    >>> dict(map_headings(read("I,i\\n6,0\\n"), t).single)
    {'p': 0, 'i': 1}
    """
    return heading_maps(table, trace)[0]


def _constant(table: RawTable, i: int) -> bool:
    """Does column ``i`` hold one value in every row (and more than one row)?"""
    cells = {row[i].strip() for row in table.rows if i < len(row)}
    return len(table.rows) > 1 and len(cells) == 1


def _heading_map(table: RawTable, trace: Trace, options: list[list[tuple[int, str]]],
                 assigned: dict[int, str], alternative: bool) -> HeadingMap:
    columns = trace.columns
    keys = {c.key for c in columns}
    single: dict[str, int] = {}
    pairs: list[tuple[int, str, str, bool]] = []
    ignored: list[str] = []
    for i, heading in enumerate(table.headers):
        h = normalize(heading)
        if i in assigned and assigned[i] == "k" and _constant(table, i):
            # One value all the way down is never the step numbers: the heading ("I",
            # "n") means its other column (an intensity of 1 wherever the line is).
            raise SubmissionError(f"column {i + 1} {heading!r}: the same value in every row "
                                  "is not a step number")
        if i in assigned:
            single[assigned[i]] = i
        elif options[i]:
            key = options[i][0][1]
            holder = next((j for j, k in assigned.items() if k == key), i)
            raise SubmissionError(f"column {i + 1} {heading!r}: column "
                                  f"{holder + 1} already holds {key!r}")
        elif h in _PAIR and {"x", "y"} <= keys:
            pairs.append((i, "x", "y", False))
        elif h in _PLOTTED and {"x", "y"} <= keys and "center" in trace.params:
            pairs.append((i, "x", "y", True))
        else:
            ignored.append(heading)
    if {"x", "y"} & set(single):
        # Separate x and y columns are the first-octant pixel; pairs then are extra.
        ignored += [table.headers[p[0]] for p in pairs]
        pairs = []
    plain = [p for p in pairs if not p[3]]
    if plain:
        ignored += [table.headers[p[0]] for p in pairs if p[3]]
        pairs = plain
    if len(pairs) > 1:
        raise SubmissionError(f"columns {pairs[0][0] + 1} and {pairs[1][0] + 1}: two pixel "
                              "columns; keep one")
    claimed = set(single) | ({"x", "y"} if pairs else set())
    if not claimed - {"k"}:
        raise SubmissionError("headings: none matches a column of this table (expected e.g. "
                              + ", ".join(c.label for c in columns) + ")")
    return HeadingMap(single, tuple(pairs), tuple(ignored),
                      _note(table, trace, single, options) if alternative else "")


def _note(table: RawTable, trace: Trace, single: Mapping[str, int],
          options: list[list[tuple[int, str]]]) -> str:
    """``x read as xₖ₊₁ (the real x after the step)``: each heading not read as its closest."""
    by_key = {c.key: c for c in trace.columns}
    return ", ".join(
        f"{table.headers[i]} read as {by_key[k].label}"
        + (f" ({by_key[k].meaning})" if by_key[k].meaning else "")
        for k, i in single.items() if options[i] and options[i][0][1] != k)
