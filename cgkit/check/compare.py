"""Grading a submitted table against the reference trace.

The steps, as an examiner marks a hand-worked table:

1. *Read* the submission (:mod:`cgkit.check.submission`) and map its
   headings (:mod:`cgkit.check.columns`).
2. *Align* its rows with the trace's steps.  A table may number rows from
   k = 0 or k = 1 and may begin with the starting pixel, either as a row of
   its own (dropped) or as the row holding p_0 (then each row's pixel is the
   one *before* the step).  Every layout is tried and the one matching most
   cells is kept; the report says which was assumed.
3. *Grade every cell*: ``correct``; ``ecf`` (error carried forward: wrong
   against the reference, but what the method gives from the student's own
   previous row -- the algorithm's step function, :mod:`cgkit.check.method`);
   ``wrong``; ``missing``
   (blank, or a reference row the student did not reach); ``extra`` (rows
   beyond the reference).
4. *Detect conventions*: rerun the algorithm under every other choice of
   each switch it consults, every profile, and (for lines) from the other
   endpoint.  A table matching one of them exactly is that convention's,
   and with the default policy it earns full marks unless the switch is
   pinned.
5. *Diagnose* typical mistakes (:mod:`cgkit.check.diagnoses`).
6. *Score* = ``accuracy_weight`` · correct/total + (1 − ``accuracy_weight``)
   · (correct + ecf)/total, times ``max_score``; the default weight 1/2 gives
   half the marks for accuracy and half for method.

Columns graded: every heading that maps to a trace column except ``k``.
Missing is not wrong: a column the student did not write is listed as *not
written* and is never the first wrong step; it costs its cells only when the
question requires it (``Policy.required``, a spec's ``required`` key).
``Policy.graded`` narrows what is graded at all (``pixels-only``).
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from pathlib import Path
from typing import Any, NamedTuple

from cgkit.check.cells import match, near_miss
from cgkit.check.columns import candidates
from cgkit.check.headings import HeadingMap
from cgkit.check.method import method_values
from cgkit.check.numbers import DEFAULT_PLACES, rules
from cgkit.check.readings import BLANK, Canonical, Reading, best, exact, layouts, matches, readings
from cgkit.check.reasons import carried, reason
from cgkit.check.report import Cell, CheckReport
from cgkit.check.submission import RawTable, SubmissionError, read
from cgkit.core.conventions import HB, PROFILES, Convention, switch
from cgkit.core.registry import Algorithm, get
from cgkit.core.trace import DEFAULT_MAX_STEPS, Trace

CORE = ("p", "x", "y", "xr", "yr", "region", "value")
"""The columns that carry a step table's working (``required = "all"`` asks for them)."""

PIXELS = frozenset({"x", "y"})
"""What ``pixels-only`` grades: the pixel plotted."""


class Policy(NamedTuple):
    """How a check is scored.

    ``accuracy_weight`` is the share of marks for cells equal to the
    reference; the rest rewards method-consistent cells.  ``accept_equivalent``
    gives full marks to a table that is exactly another convention's unless
    one of the differing switches is in ``pinned``.  ``required`` names the
    columns whose absence costs their cells (by default none: what was
    written is graded and what was not is listed); ``graded``, when set, is
    the only columns graded (``pixels-only`` is :data:`PIXELS`).  ``places``
    is the fewest decimal places a rounded decimal needs, ``tolerance`` an
    absolute difference always accepted (:mod:`cgkit.check.numbers`).  Columns
    are named by key or by any heading the checker reads for them; a name
    that is no column of the table is ignored (``CORE`` names columns most
    tables lack).
    """

    accuracy_weight: Fraction = Fraction(1, 2)
    accept_equivalent: bool = True
    pinned: frozenset[str] = frozenset()
    max_score: Fraction | int = 1
    required: frozenset[str] = frozenset()
    graded: frozenset[str] | None = None
    places: int = DEFAULT_PLACES
    tolerance: Fraction | None = None


def grade_cells(trace: Trace, alg: Algorithm[...] | None, canon: Canonical,
                keys: Sequence[str], declared: Algorithm[...] | None = None) -> list[Cell]:
    """Verdict for every cell of the aligned table.

    ``alg`` gives method marks (None for a further table, which has no step
    function); ``declared`` words the reasons (its ``reason=``), ``alg`` if not given.
    """
    steps = trace.rows()
    labels = {c.key: c.label for c in trace.columns}
    cells: list[Cell] = []
    previous: dict[str, Any] | None = None
    strayed = False  # a cell before this one already differs from the reference
    for i in range(max(len(steps), len(canon.rows))):
        ref = steps[i] if i < len(steps) else None
        got = canon.rows[i] if i < len(canon.rows) else None
        lines = canon.lines[i] if i < len(canon.rows) else {}
        method = ({} if got is None else
                  method_values(alg, trace, previous, i, got, steps))
        for key in keys:
            expected = ref.get(key) if ref is not None else None
            if expected == "":
                expected = None  # an empty text cell (no note at this step): nothing to write
            value = got.get(key) if got is not None else None
            if expected is None and value in BLANK:
                value = None  # a dash in a text column where nothing is due: left blank
            note = ""
            if ref is None:
                verdict = "extra"
            elif value is None and expected is None:
                verdict = "correct"  # the table has no value here, and neither has the student
            elif value is None:
                verdict = "missing"
            elif (found := match(value, expected)) is not None:
                verdict, note = "correct", found
            elif key in method and (found := match(value, method[key])) is not None:
                verdict, note = "ecf", found
            else:
                verdict, note = "wrong", near_miss(value, expected)
            k = ref.get("k") if ref is not None else None
            why = ""
            # The first cell off the reference is explained even when it earns the method
            # mark (it follows from a value of the student's the table does not grade).
            if got is not None and (verdict == "wrong" or (verdict == "ecf" and not strayed)):
                why = reason(alg, trace, i, key, value, expected, previous, got, steps,
                             declared or alg)
                why = carried(why, expected) if verdict == "ecf" else why
            strayed = strayed or verdict in ("wrong", "ecf")
            cells.append(Cell(i, k, key, labels.get(key, key), expected, value, verdict,
                              lines.get(key), note, why))
        previous = _carried(got, cells[len(cells) - len(keys):])
    return cells


def _carried(got: dict[str, Any] | None, row: Sequence[Cell]) -> dict[str, Any] | None:
    """The student's row as the next row works from it: a cell accepted as correct (a
    rounding of an exact or irrational value included) carries the reference's exact value,
    so the method -- and the reason -- never works from the rounded one."""
    if got is None:
        return None
    out = dict(got)
    for c in row:
        if c.verdict == "correct" and c.expected is not None and c.got is not None:
            out[c.column] = c.expected
    return out


def score(cells: Sequence[Cell], policy: Policy) -> Fraction:
    """Marks earned, as a fraction of ``policy.max_score``."""
    total = len(cells)  # extra rows count against the student: they are cells too
    if total == 0:
        return Fraction(0)
    correct = sum(c.verdict == "correct" for c in cells)
    method = correct + sum(c.verdict == "ecf" for c in cells)
    w = policy.accuracy_weight
    return (w * Fraction(correct, total) + (1 - w) * Fraction(method, total)) * policy.max_score


class Alternative(NamedTuple):
    """The same algorithm under another convention (or from the other endpoint)."""

    name: str
    description: str
    switches: tuple[str, ...]
    trace: Trace
    sound: bool = True  # False: recognised and named, but never full marks


def alternatives(alg: Algorithm[...], trace: Trace,
                 max_steps: int = DEFAULT_MAX_STEPS) -> list[Alternative]:
    """Traces a student following another book (or another start) would have written."""
    if not alg.conventions and not alg.related:
        return []
    conv = Convention.from_record(trace.convention)
    params = dict(trace.params)
    seen = {_fingerprint(trace)}
    out: list[Alternative] = []

    def add(name: str, description: str, switches: tuple[str, ...], c: Convention,
            args: dict[str, Any], by: Algorithm[...] = alg, sound: bool = True) -> None:
        reserved = {"convention": c, "max_steps": max_steps}  # only those it takes
        try:
            alt = by.run(**args, **{k: v for k, v in reserved.items() if k in by.takes})
        except (ValueError, ArithmeticError):
            return
        if _fingerprint(alt) not in seen:
            seen.add(_fingerprint(alt))
            out.append(Alternative(name, description, switches, alt, sound))

    tried = tuple(k for k in alg.conventions if not switch(k).given)
    for key in tried:
        for choice, meaning in switch(key).choices:
            if choice != conv[key]:
                add(f"{key}={choice}", f"{switch(key).summary}: {meaning}", (key,),
                    conv.with_choices(**{key: choice}), params)
    for name, prof in PROFILES.items():
        differs = tuple(k for k in tried if prof[k] != conv[k])
        if differs:
            add(name, f"the {name} profile", differs, prof, params)
    if {"start", "end"} <= set(params):
        swapped = {**params, "start": params["end"], "end": params["start"]}
        if "start" in alg.conventions:
            add("other-endpoint", "the line drawn from the other endpoint", ("start",),
                conv.with_choices(start="given"), swapped)
        else:  # the DDA runs from the first endpoint given: the other one is a mistake
            add("other-endpoint", "the line drawn from the other endpoint", (), conv,
                swapped, sound=False)
    for command, description in alg.related:
        other = get(*command.split())
        add(other.name + "-" + other.topic, description, (), HB, params, other)
    return out


def _fingerprint(t: Trace) -> tuple[Any, ...]:
    return tuple(tuple(sorted((k, str(v)) for k, v in row.items())) for row in t.rows())


def graded_keys(trace: Trace, present: set[str],
                policy: Policy) -> tuple[list[str], tuple[str, ...], list[str]]:
    """The columns graded, the ones not written, and the headings of written ones not asked for.

    Examples
    --------
    >>> from cgkit.algorithms.line import bresenham
    >>> t = bresenham((20, 10), (30, 18))
    >>> graded_keys(t, {"x", "y"}, Policy())
    (['x', 'y'], ('p',), [])
    >>> graded_keys(t, {"x", "y"}, Policy(required=frozenset({"p_k"})))
    (['p', 'x', 'y'], ('p',), [])
    >>> graded_keys(t, {"p", "x", "y"}, Policy(graded=PIXELS))
    (['x', 'y'], (), ['pₖ (not asked for)'])
    """
    def asked(k: str) -> bool:
        return k != "k" and (policy.graded is None or k in policy.graded)

    given = {c.key for c in trace.columns if c.given}
    required = {k for name in policy.required for _, k in candidates(name, trace.columns)[:1]}
    keys = [c.key for c in trace.columns
            if asked(c.key) and (c.key in present or c.key in required)]
    not_written = tuple(c.key for c in trace.columns if asked(c.key) and c.key not in present
                        and c.key not in given)
    not_asked = [f"{c.label} (not asked for)" for c in trace.columns
                 if c.key in present and c.key != "k" and not asked(c.key)]
    if not keys:
        raise SubmissionError("headings: none of the columns this question grades ("
                              + ", ".join(c.label for c in trace.columns if asked(c.key))
                              + ") was written")
    return keys, not_written, not_asked


def check_table(alg: Algorithm[...], trace: Trace, table: RawTable,
                policy: Policy | None = None) -> CheckReport:
    """Grade a read submission against ``trace`` (which ``alg`` produced)."""
    policy = policy or Policy()
    with rules(policy.places, policy.tolerance):
        return _check_table(alg, trace, table, policy)


def _present(mapping: HeadingMap) -> set[str]:
    return set(mapping.single) | ({"x", "y"} if mapping.pairs else set())


def _check_table(alg: Algorithm[...], trace: Trace, table: RawTable,
                 policy: Policy) -> CheckReport:
    from cgkit.check.diagnoses import diagnose

    def scored_keys(r: Reading) -> list[str]:
        return [c.key for c in r.trace.columns if c.key in _present(r.mapping)
                and c.key != "k" and (policy.graded is None or c.key in policy.graded)]

    chosen = best(readings(table, trace), scored_keys)
    trace, rows, mapping, canon = chosen.trace, list(chosen.rows), chosen.mapping, chosen.canon
    method_alg = None if chosen.further else alg  # a further table has no step function
    present = _present(mapping)
    keys, not_written, not_asked = graded_keys(trace, present, policy)
    scored = [k for k in keys if k in present]
    steps = trace.rows()
    assumptions = [chosen.description, *table.notes]
    first_k = steps[0].get("k") if steps else 0
    if "k" in mapping.single and rows and rows[0].values.get("k") == 1 and first_k == 0:
        assumptions.append("rows are numbered from k = 1; graded as k = 0, 1, …")
    cells = grade_cells(trace, method_alg, canon, keys, alg)

    detected: dict[str, Any] | None = None
    graded_against = trace
    if any(c.verdict != "correct" for c in cells) and not chosen.further:
        for alt in alternatives(alg, trace):
            alt_steps = alt.trace.rows()
            candidates = layouts(rows, alt.trace)
            alt_best = max(candidates, key=lambda c: matches(c, alt_steps, scored))
            if scored and exact(alt_best, alt_steps, scored) and set(keys) <= present:
                detected = _detected(alt, policy)
                if detected["accepted"]:
                    graded_against, canon = alt.trace, alt_best
                    cells = grade_cells(alt.trace, alg, canon, keys)
                break
    report = CheckReport(trace, graded_against, tuple(cells), score(cells, policy),
                         policy.max_score, (), detected, tuple(assumptions),
                         (*mapping.ignored, *not_asked), not_written)
    if chosen.further:
        return report  # the named mistakes are the step table's
    return report._replace(diagnoses=tuple(diagnose(alg, report, canon, rows)))


def _detected(alt: Alternative, policy: Policy) -> dict[str, Any]:
    """The ``convention_detected`` record of a table that is exactly ``alt``'s."""
    pinned = sorted(set(alt.switches) & policy.pinned)
    used = Convention.from_record(alt.trace.convention)
    unsound = [f"{k}={used[k]}" for k in alt.switches if switch(k).unsound_choice(used[k])]
    reason = ("the assignment pins " + ", ".join(pinned) if pinned
              else "this formula circulates but gives wrong " + (
                  "pixels" if alt.trace.pixels else "values") if unsound
              else "this method does not allow it" if not alt.sound
              else "the policy grades the reference only"
              if not policy.accept_equivalent else "")
    return {"name": alt.name, "description": alt.description, "switches": list(alt.switches),
            "convention": dict(alt.trace.convention), "accepted": not reason,
            "reason": reason, "pinned": pinned, "unsound": unsound}


def check(alg: Algorithm[...], trace: Trace, source: str | bytes | Path,
          policy: Policy | None = None, fmt: str | None = None) -> CheckReport:
    """Read a submission (path, bytes or text) and grade it against ``trace``.

    Raises :class:`~cgkit.check.submission.SubmissionError` when it cannot
    be read; callers that must always produce a score turn that into zero.
    """
    table = read(source, fmt)
    if not table.rows:
        raise SubmissionError("submission: no rows")
    return check_table(alg, trace, table, policy)
