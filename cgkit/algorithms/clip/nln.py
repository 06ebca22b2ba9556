"""Nicholl–Lee–Nicholl line clipping: P₀'s region, the corner slopes, P₁'s region, the cuts.

Hearn & Baker §6-7 (2nd ed.) and Nicholl, Lee & Nicholl (SIGGRAPH 1987).

Decisions stated once
    *One row per decision,* as an exam answer lays it out: P₀'s region
    (inside, edge or corner), the symmetry that brings it to a canonical
    case (inside, L, LT; none when it already is one), for P₀ in LT which
    of Figs. 6-24(a)/(b) applies (m_TL vs m_BR), P₁'s region, each slope
    comparison, and each intersection computed -- the entry and the exit
    boundary, exact fractions.  The geometry (regions, rotations, which
    comparison decides what) is :mod:`cgkit.algorithms.clip.nlnregions`.
    *Canonical frame.*  After a rotation every value in the rows is that
    of the rotated points P₀′, P₁′ and window; a table maps the points
    there and back, and the result is in the given frame.
    *Method marks.*  A row's relation is worked from its own two values and
    its decision from the relation (:func:`nln_step`), so a slip in a slope
    carries into the decision the student drew from it.
    *Result.*  The segment runs from the P₀ side (P₀ or the entry point) to
    the P₁ side, like every cgkit clipper; the boundary is inside.

Glossary: P₀, P₁ the endpoints (H&B's P₁, P₂); Δx, Δy, m = Δy/Δx; x_L,
y_B, x_R, y_T the window; m_TL, m_TR, m_BL, m_BR the slopes from P₀ to the
corners; regions as H&B name them (L, LT, LR, LB; T, L, TR, TB, LR, LB).

Examples
--------
P₀ left of the window, P₁ above and right of it: m lies between m_TR and
m_TL, region LT, so the line is cut at the left and the top boundaries.

>>> t = nicholl_lee_nicholl((-5, 4), (15, 14), window=(0, 0, 10, 10))
>>> [(s.test, s.rel, s.decision) for s in t.steps]  # doctest: +NORMALIZE_WHITESPACE
[('region of P₀', None, 'L: edge'), ('region of P₁', None, 'RT'),
 ('m vs m_TL', '<', 'on or below TL'), ('m vs m_TR', '>', 'region LT'),
 ('left: y = y₀ + m·(x_L − x₀)', None, 'entry'), ('top: x = x₀ + (y_T − y₀)·Δx/Δy', None, 'exit')]
>>> t.result["segment"]
[(0, Fraction(13, 2)), (7, 10)]
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated, Any

from cgkit.algorithms.clip.constraints import LINE_CLIP, NLN
from cgkit.algorithms.clip.nlnregions import (
    CUT_FORMULA,
    PLANNERS,
    QUARTER,
    Frame,
    Planned,
    Symmetry,
    kind,
    region,
    relation,
    said,
)
from cgkit.algorithms.clip.window import (
    ClipWindow,
    Point,
    Row,
    Window,
    check_window,
    corners,
    delta_constants,
    point_text,
    rect_named_edges,
    result,
    row_marks,
    segment_note,
    window_text,
)
from cgkit.core.conventions import HB, Convention
from cgkit.core.exact import Number
from cgkit.core.kinds import ExactPoint
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import Column, Constant, Expr, Table, Trace

TEXT = "text"


@dataclass(frozen=True, slots=True)
class NichollLeeNichollStep:
    """One decision: what is tested, the two values compared, their relation, the decision,
    and the intersection a boundary row computes."""

    k: int = column("k")
    test: str = column("test", r"\mathrm{test}", kind=TEXT,
                       aliases=("comparison", "check", "step", "boundary"),
                       meaning="what this row tests or computes")
    a: Number | None = column("value", r"\mathrm{value}", aliases=("m", "slope", "lhs"),
                              meaning="the value tested: m (or m_TL for the figure)")
    b: Number | None = column("against", r"\mathrm{against}",
                              aliases=("corner slope", "mc", "rhs", "bound"),
                              meaning="the value it is compared with: a corner slope")
    rel: str | None = column("relation", r"\mathrm{relation}", kind=TEXT,
                             aliases=("rel", "compare", "<>", "sign"),
                             meaning="<, = or > between value and against")
    decision: str = column("decision", r"\mathrm{decision}", kind=TEXT,
                           aliases=("result", "region", "outcome", "then"),
                           meaning="the region, the edge or the rejection the test decides")
    x: Number | None = column("x", meaning="x of the intersection (canonical frame)")
    y: Number | None = column("y", meaning="y of the intersection (canonical frame)")


@dataclass(frozen=True, slots=True)
class Decisions:
    """NLN's context: the planned rows (worked from the method's values)."""

    tests: tuple[Planned, ...]


def nln_step(ctx: Decisions, prev: NichollLeeNichollStep | None, i: int,
             work: Work) -> NichollLeeNichollStep:
    """Row i: the test, its two values, the relation between them, the decision the
    relation gives, and the intersection of a boundary row.

    Examples
    --------
    A student who wrote m_TR = 3/5 (not 2/5) decides LR from their own value:

    >>> from fractions import Fraction
    >>> from cgkit.core.steps import resync
    >>> t = nicholl_lee_nicholl((-5, 4), (15, 14), window=(0, 0, 10, 10))
    >>> worked = resync(nln_step, t.context, None, 3, {"b": Fraction(3, 5)})
    >>> worked["rel"], worked["decision"]
    ('<', 'region LR')
    """
    t = ctx.tests[i]
    test = work("test", lambda: t.test)
    a = work("a", lambda: t.a)
    b = work("b", lambda: t.b)
    rel = work("rel", lambda: relation(a, b) or None)
    decision = work("decision", lambda: t.decide(rel))
    x = work("x", lambda: None if t.point is None else t.point[0])
    y = work("y", lambda: None if t.point is None else t.point[1])
    return NichollLeeNichollStep(i + 1, test, a, b, rel, decision, x, y)


def _cuts(f: Frame, sym: Symmetry, ends: tuple[str, str]) -> list[Planned]:
    """The entry and exit intersections (an endpoint inside needs none)."""
    rows = []
    for role, edge in zip(("entry", "exit"), ends, strict=True):
        if edge:
            given = sym.given_edge(edge)
            note = f" (given {given})" if given != edge else ""
            rows.append(Planned(f"{edge}: {CUT_FORMULA[edge]}", outcomes=said(role + note),
                             edge=edge, point=f.cut(edge)))
    return rows


def _constants(f: Frame, turned: bool) -> tuple[Constant, ...]:
    """Δx, Δy, m and the corner slopes, canonical frame, where defined (a note says so
    when a symmetry was applied)."""
    note = "of P₀′, P₁′ and the window after the symmetry" if turned else ""
    return tuple(c._replace(note=note) for c in _slopes(f))


def _slopes(f: Frame) -> list[Constant]:
    """Δx, Δy, m and the corner slopes m_C from P₀ (where the ray is not vertical)."""
    out = delta_constants(f.p0, f.p1)
    if f.m is not None:
        out.append(Constant("m", "m", "m", "Δy / Δx", f.m,
                            Expr("{dy} / {dx}", (("dy", f.dy), ("dx", f.dx)))))
    for c in ("TL", "TR", "BL", "BR"):
        s, (cx, cy) = f.slope(c), f.corner(c)
        if s is not None:
            xs, ys = f"x_{c[1]}", f"y_{c[0]}"
            out.append(Constant(f"m_{c}", f"m_{c}", f"m_{{{c}}}",
                                f"({ys} − y₀) / ({xs} − x₀)", s,
                                Expr("({yc} − {y0}) / ({xc} − {x0})", (
                                    ("yc", cy), ("y0", f.p0[1]), ("xc", cx),
                                    ("x0", f.p0[0])))))
    return out


FRAME_COLUMNS = (Column("point", "point", r"\text{point}", TEXT),
                 Column("given", "given", r"\text{given}", TEXT),
                 Column("canonical", "canonical", r"\text{canonical}", TEXT))


def _frame_table(sym: Symmetry, f: Frame, p0: Point, p1: Point, w: Window,
                 cuts: list[Planned]) -> Table:
    """The points in the given and the canonical frame (after a symmetry)."""
    rows: list[dict[str, Any]] = [
        {"point": n, "given": point_text(p), "canonical": point_text(sym.point(p))}
        for n, p in (("P₀", p0), ("P₁", p1))]
    rows.append({"point": "window", "given": window_text(w), "canonical": window_text(f.w)})
    rows += [{"point": f"{t.decide(None).split()[0]} ({t.edge})",
              "given": point_text(sym.back(t.point)), "canonical": point_text(t.point)}
             for t in cuts if t.point is not None]
    return Table("frame", f"Symmetry: {sym.name}, {sym.formula}; canonical window "
                 f"{window_text(f.w)}", FRAME_COLUMNS, tuple(rows))


def _marks(tests: list[Planned], sym: Symmetry, f: Frame, p0: Point,
           seg: tuple[Point, Point] | None, window: Window) -> list[dict[str, Any]]:
    """The endpoint whose region a row finds, each slope row's ray from P₀ to its corner,
    each cut row's edge and point, and the segment kept at the last row (given frame)."""
    ends = {"region of P₀": p0, "region of P₁": sym.back(f.p1)}
    found = [{"role": "focus", "kind": "point", "step": i, "until": i,
              "points": [ends[t.test]], "name": "endpoint whose region this row finds"}
             for i, t in enumerate(tests) if t.test in ends]
    rays = [{"role": "step", "kind": "segment", "step": i, "until": i,
             "points": [p0, sym.back(f.corner(t.corner))], "name": "ray from P₀ to the corner"}
            for i, t in enumerate(tests) if t.corner]
    rows: list[Row] = [(sym.given_edge(t.edge) if t.edge else None,
                        seg if i == len(tests) - 1 else None,
                        sym.back(t.point) if t.point else None) for i, t in enumerate(tests)]
    return [*found, *rays, *row_marks(rect_named_edges(window), rows)]


NAMES = {"P₁": "P₀", "P₂": "P₁", "P₁′": "P₀′", "P₂′": "P₁′"}


def _pictured(res: dict[str, Any], tests: list[Planned], sym: Symmetry, f: Frame,
              p0: Point) -> dict[str, Any]:
    """The shared line-clip result, its endpoints named P₀, P₁ as the rows name them, with
    the rays from P₀ through the corners whose slopes the rows compared."""
    for shape in res["shapes"]:
        if "labels" in shape:
            shape["labels"] = [NAMES.get(label, label) for label in shape["labels"]]
    compared = dict.fromkeys(t.corner for t in tests if t.corner)
    res["shapes"] += [{"role": "focus", "kind": "segment", "name": "ray from P₀ to a corner",
                       "points": [p0, sym.back(f.corner(c))]} for c in compared if c]
    return res


NLN_P0 = Annotated[ExactPoint, Arg("first endpoint X,Y (Hearn & Baker's P1), whose region "
                                   "sets the case")]
NLN_P1 = Annotated[ExactPoint, Arg("second endpoint X,Y (Hearn & Baker's P2)")]


@algorithm("clip", "nicholl-lee-nicholl", "Nicholl–Lee–Nicholl line clipping",
           summary="Nicholl–Lee–Nicholl: P0's region (inside, edge, corner) and the symmetry "
                   "to a canonical case, m against the slopes to the corners, P1's region, "
                   "the intersections.",
           example="-5,4 15,14 --window 0,0,10,10",
           examples=("5,5 -10,12 --window 0,0,10,10", "-1,20 4,-3 --window 0,0,10,10",
                     "3,-4 -2,6 --window 0,0,10,10", "-3,-1 6,12 --window 0,0,10,10"),
           step=nln_step, pictures=FIGURE | ANIMATED, constraints=(*LINE_CLIP, *NLN))
def nicholl_lee_nicholl(p0: NLN_P0, p1: NLN_P1, *, window: ClipWindow,
                        convention: Convention = HB) -> Trace:
    """Nicholl–Lee–Nicholl line clipping, one row per decision.

    Parameters
    ----------
    p0, p1 : (Number, Number)
        The endpoints; P₀'s region picks the case.
    window : (xmin, ymin, xmax, ymax)
        The clipping window, boundary inside.
    convention : Convention
        Recorded only: the method has no switch.

    Examples
    --------
    P₀ above and left of the window, closer to its left side (Fig. 6-24(a)):
    enters at the top, leaves at the bottom (region TB).

    >>> t = nicholl_lee_nicholl((-1, 20), (4, -3), window=(0, 0, 10, 10))
    >>> t.steps[0].decision, t.result["p1_region"], t.result["segment"]
    ('LT: corner', 'TB', [(Fraction(27, 23), 10), (Fraction(77, 23), 0)])
    """
    check_window(window)
    r0 = region(p0, window)
    sym = Symmetry(QUARTER[r0])
    f = Frame(sym.point(p0), sym.point(p1), sym.window(window))
    tests, name, ends = PLANNERS[kind(r0)](f)
    cuts = _cuts(f, sym, ends) if ends else []
    case = kind(r0)
    first = [Planned("region of P₀", outcomes=said(r0 if r0 == case else f"{r0}: {case}"))]
    if sym.q:
        canonical = {1: "L", 2: "LT"}[len(r0)]
        first.append(Planned("symmetry", outcomes=said(f"{r0} → {canonical}: {sym.name}, "
                                                         f"{sym.formula}")))
    every = [*first, *tests, *cuts]
    seg = None
    if ends is not None:
        a = f.cut(ends[0]) if ends[0] else f.p0
        b = f.cut(ends[1]) if ends[1] else f.p1
        seg = (sym.back(a), sym.back(b))
    ctx = Decisions(tuple(every))
    steps = unfold(nln_step, ctx, len(every))
    where = "rejected" if seg is None else f"region {name}"
    return Trace.of(
        f"Nicholl–Lee–Nicholl clip {point_text(p0)} → {point_text(p1)}, "
        f"window {window_text(window)}",
        {"p0": p0, "p1": p1, "window": window}, constants=_constants(f, sym.q != 0),
        columns=columns(NichollLeeNichollStep), steps=steps,
        result=_pictured(result(p0, p1, corners(window), rect_named_edges(window), seg,
                                _marks(every, sym, f, p0, seg, window), len(steps),
                                p0_region=r0, p0_case=case, p1_region=name,
                                symmetry=sym.name), every, sym, f, p0),
        tables=(_frame_table(sym, f, p0, p1, window, cuts),) if sym.q else (),
        notes=(f"P₀: {r0 if r0 == case else f'{r0} ({case} region)'}; P₁: {where}.",
               segment_note(seg),
               "Slopes m = Δy/Δx and m_C = (y_C − y₀)/(x_C − x₀) from P₀ to each corner "
               "C; the boundary of the window is inside."),
        context=ctx)
