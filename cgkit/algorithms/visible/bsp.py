"""BSP trees (2-D): building the tree from segments in the order given, and the
back-to-front traversal for a viewpoint (Hearn & Baker §13-7, Foley §15.5.2).

Decisions stated once
    *Data.*  The segments a, b, c, … (at most 26) in the order the exam lists
    them, each P₁P₂ as given: its direction fixes which side is its front.
    The exam figures of both books are 2-D (a top view of walls), so the
    planes are lines; 3-D polygons are not taken.
    *Line of a node.*  f(x, y) = A·x + B·y + C through P₁ and P₂:
    A = y₁ − y₂, B = x₂ − x₁, C = x₁y₂ − x₂y₁, so f(P) = (P₂ − P₁) × (P − P₁)
    is positive on the left of P₁ → P₂.  A point is in *front* when f > 0;
    the ``bsp_front`` switch puts the front on the right instead (A, B, C
    negated, :mod:`cgkit.algorithms.visible.conventions`).
    *Building* (Foley's ``BSP_makeTree``, one segment at a time): the first
    segment is the root; each next one walks down from the root.  At a node
    the values f(P₁), f(P₂) of the node's line decide: both ≥ 0 front, both
    ≤ 0 back (an endpoint on the line does not split), opposite signs split.
    A segment on the line itself (both 0) is sent to the front: it hides
    nothing of the node from any eye, so either side is a valid choice.
    Where the chosen side of the node is empty the segment becomes that
    child; otherwise it walks on.
    *Splits.*  The crossing I = P₁ + t(P₂ − P₁), t = f(P₁)/(f(P₁) − f(P₂)),
    exact; piece c1 = P₁I (P₁'s side) and c2 = IP₂ keep c's direction, and
    walk on in that order (c1 to its leaf first).  A piece split again is
    named c11, c12.
    *Traversal* (Foley's ``BSP_displayTree``): at a node with children, the
    eye E in front (f(E) > 0) draws the back subtree, the node, then the
    front subtree; otherwise (behind, or on the line: Foley's else branch)
    the front subtree first.  A leaf is simply drawn; it gets no row.

Glossary: P₁, P₂ a segment's endpoints as given; f a node's line equation;
E the eye; I a split point.

Examples
--------
The exam example: c straddles a and is split at (17/3, 2); from (3, 3) the
order is c1, a, d, b, c2.

>>> t = bsp((((0, 2), (6, 2)), ((1, 4), (5, 4)), ((5, 0), (6, 3)), ((2, 6), (0, 4))),
...         eye=(3, 3))
>>> [(s.piece, s.node, s.f1, s.f2, s.side) for s in t.steps[:3]]
[('b', 'a', 12, 12, 'front'), ('c', 'a', -12, 6, 'split'), ('c2', 'b', -8, -4, 'back')]
>>> t.steps[1].split, t.result["order"]
((Fraction(17, 3), 2), ['c1', 'a', 'd', 'b', 'c2'])
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated, Any

from cgkit.algorithms.visible.bsptree import (
    NAMES,
    Line,
    Point,
    Seg,
    Test,
    Tree,
    classify,
    crossing,
    equation,
    eye_side,
    outline,
    value,
)
from cgkit.algorithms.visible.constraints import BSP_CONSTRAINTS
from cgkit.algorithms.visible.conventions import BSP_FRONT
from cgkit.algorithms.visible.slips import BSP
from cgkit.core.conventions import HB, Convention
from cgkit.core.errors import ParamError
from cgkit.core.exact import Number
from cgkit.core.kinds import EXACT_POINT, Kind, listing
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Column, Table, Trace, check_length


def parse_segment(text: str) -> Seg:
    """``"X,Y X,Y"``: a segment's P₁ and P₂, exact coordinates.

    Examples
    --------
    >>> parse_segment("0,2 6,2")
    ((0, 2), (6, 2))
    """
    words = text.split()
    if len(words) != 2:
        raise ValueError(text)
    p, q = (EXACT_POINT.parse(w) for w in words)
    return p, q


SEGMENT = Kind("segment", "'X,Y X,Y'", "a segment 'X1,Y1 X2,Y2'", parse_segment, many=True)
SEGMENTS = listing(
    SEGMENT, "segments", "segments a, b, c, … (1 to 26), one word each 'X1,Y1 X2,Y2' (or "
    "separated by |), such as '0,2 6,2' '1,4 5,4'", hi=len(NAMES), separator=r"\s*[|\n]\s*"
)._replace(show=lambda segs: "; ".join(f"{n} = ({p[0]}, {p[1]})–({q[0]}, {q[1]})"
                                for n, (p, q) in zip(NAMES, segs, strict=False)))

Segments = Annotated[tuple[Seg, ...], SEGMENTS, Arg(
    "the segments a, b, c, … in the order the tree is built, each 'X1,Y1 X2,Y2' (P₁ → P₂ "
    "fixes the front)")]
Eye = Annotated[Point | None, EXACT_POINT, Arg(
    "the eye E for the back-to-front traversal (none: the tree only)")]

@dataclass(frozen=True, slots=True)
class BspStep:
    """One test: a piece (or the eye) against a node's line, its side and what follows."""

    k: int = column("k")
    stage: str = column("stage", r"\text{stage}", kind="text", aliases=("phase",),
                        meaning="build (placing segments) or view (the traversal)")
    piece: str = column("segment", r"\text{segment}", kind="text",
                        aliases=("piece", "polygon", "inserted"),
                        meaning="the segment or piece placed (E: the eye)")
    node: str = column("node", r"\text{node}", kind="text",
                       aliases=("plane", "line", "against", "root"),
                       meaning="the node whose line it is tested against")
    f1: Number = column("f(P₁)", "f(P_1)", aliases=("f1", "f(p1)", "f(E)", "value"),
                        meaning="the node's line equation at P₁ (view rows: at the eye)")
    f2: Number | None = column("f(P₂)", "f(P_2)", aliases=("f2", "f(p2)"),
                               meaning="the node's line equation at P₂")
    side: str | None = column("side", r"\text{side}", kind="text",
                       aliases=("front/back", "position", "in front?"),
                       meaning="front, back, split or on line")
    split: Point | None = column("split at", r"\text{split at}", kind="point",
                                 aliases=("intersection", "I", "split point"),
                                 meaning="where the node's line crosses the segment")
    outcome: str = column("goes to", r"\text{goes to}", kind="text",
                          aliases=("outcome", "placed", "action", "order"),
                          meaning="where it is placed, or the order the subtrees are drawn")


@dataclass(frozen=True, slots=True)
class Bsp:
    """The context: every node's line and every row's test."""

    lines: dict[str, Line]
    tests: tuple[Test, ...]


def bsp_step(ctx: Bsp, prev: BspStep | None, k: int, work: Work) -> BspStep:
    """Row k: f of the node's line at the piece's ends (or the eye), the side from those
    values, the split point from them, and where the piece goes.

    Examples
    --------
    From f(P₁) = −12 and f(P₂) = 6, c is split two thirds of the way along:

    >>> from cgkit.core.steps import PLAIN
    >>> t = bsp((((0, 2), (6, 2)), ((5, 0), (6, 3))))
    >>> s = bsp_step(t.context, None, 0, PLAIN)
    >>> s.f1, s.f2, s.side, s.split
    (-12, 6, 'split', (Fraction(17, 3), 2))
    """
    t = ctx.tests[k]
    line = ctx.lines[t.node]
    stage = work("stage", lambda: t.stage)
    piece = work("piece", lambda: t.piece)
    node = work("node", lambda: t.node)
    f1 = work("f1", lambda: value(line, t.ends[0]))
    if stage == "view":
        f2 = work("f2", lambda: None)
        side = work("side", lambda: eye_side(f1) if isinstance(f1, int | Fraction) else None)
        split = work("split", lambda: None)
    else:
        f2 = work("f2", lambda: value(line, t.ends[1]))
        numbers = isinstance(f1, int | Fraction) and isinstance(f2, int | Fraction)
        side = work("side", lambda: classify(f1, f2) if numbers else None)
        split = work("split", lambda: crossing((t.ends[0], t.ends[1]), f1, f2)
                     if side == "split" and numbers and f1 != f2 else None)
    outcome = work("outcome", lambda: t.outcome)
    return BspStep(k, stage, piece, node, f1, f2, side, split, outcome)


def _tables(tree: Tree) -> tuple[Table, ...]:
    text = r"\text{%s}"
    kids = Table("tree", "The tree: each node's segment, its line f(x, y) = A·x + B·y + C "
                 "(f > 0 in front), its front and back child",
                 (Column("node", "node", text % "node", "text"),
                  Column("segment", "P₁ → P₂", r"P_1 \to P_2", "point"),
                  Column("line", "f(x, y)", "f(x, y)", "text"),
                  Column("front", "front", text % "front", "text"),
                  Column("back", "back", text % "back", "text")),
                 tuple({"node": n, "segment": tree.segs[n], "line": equation(tree.lines[n]),
                        "front": k["front"] or "—", "back": k["back"] or "—"}
                       for n, k in tree.kids.items()))
    return kids, Table("outline", "The tree, indented",
                       (Column("tree", "tree", text % "tree", "text"),),
                       tuple({"tree": line} for line in outline(tree)))


def _shapes(tree: Tree, segs: Sequence[Seg], cuts: list[Point], eye: Point | None
            ) -> list[dict[str, Any]]:
    split = [n for n in tree.segs if n not in NAMES]
    shapes: list[dict[str, Any]] = [
        {"role": "original", "kind": "segment", "points": list(s), "labels": [n, ""],
         "name": "segment (label at P₁)"}
        for n, s in zip(NAMES, segs, strict=False) if n in tree.segs]
    shapes += [{"role": "result", "kind": "segment", "points": list(tree.segs[n]),
                "labels": [n, ""], "name": "piece of a split segment"} for n in split]
    if cuts:
        shapes.append({"role": "step", "kind": "points", "points": cuts, "name": "split point"})
    if eye is not None:
        shapes.append({"role": "focus", "kind": "point", "points": [eye], "labels": ["E"],
                       "name": "eye"})
    return shapes


@algorithm("visible", "bsp", "BSP tree",
           summary="BSP tree of 2-D segments in the order given: each segment's side of every "
                   "node's line f = Ax + By + C (split where it straddles, exact), the tree, and "
                   "with --eye the back-to-front traversal and display order.",
           example="'0,2 6,2' '1,4 5,4' '5,0 6,3' '2,6 0,4' --eye 3,3",
           examples=("'2,0 2,6' '4,1 6,5' '0,4 6,2' --eye 6,0",),
           switches=(BSP_FRONT,), step=bsp_step, pictures=FIGURE,
           constraints=BSP_CONSTRAINTS, slips=BSP)
def bsp(segments: Segments, *, eye: Eye = None, convention: Convention = HB,
        max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Build the BSP tree of ``segments`` (the first is the root) and, given an eye, the
    back-to-front order.

    Parameters
    ----------
    segments : sequence of ((x1, y1), (x2, y2))
        The segments a, b, c, … in the order they are inserted.
    eye : (x, y), optional
        The viewpoint for the traversal.
    convention : Convention
        Uses ``bsp_front``.
    max_steps : int
        Refuse a table longer than this (splits can multiply the pieces).

    Examples
    --------
    Foley's rule at a node: the eye behind a draws the front subtree first.

    >>> t = bsp((((2, 0), (2, 6)), ((4, 1), (6, 5)), ((0, 4), (6, 2))), eye=(6, 0))
    >>> t.result["splits"], t.result["depth"], t.result["order"]
    (2, 3, ['c1', 'a', 'c21', 'b', 'c22'])
    """
    segs = _checked(segments)
    tree = Tree(convention)
    tree.add("a", segs[0])
    for name, seg in zip(NAMES[1:], segs[1:], strict=False):
        tree.insert(name, seg)
        check_length(len(tree.tests), max_steps)  # pieces grow as the square of the count
    order = tree.order("a", eye) if eye is not None else None
    check_length(len(tree.tests), max_steps)
    ctx = Bsp(dict(tree.lines), tuple(tree.tests))
    steps = unfold(bsp_step, ctx, len(ctx.tests))
    cuts = [s.split for s in steps if s.split is not None]
    side = "left" if convention[BSP_FRONT] == "left" else "right"
    notes = [f"Front: the {side} of each segment P₁ → P₂ (f > 0); the root is a, the first "
             "segment.", f"{tree.splits} split(s); depth {tree.depth()}."]
    if order is not None and eye is not None:
        notes.append(f"Back to front from E = ({eye[0]}, {eye[1]}): " + ", ".join(order) + ".")
    return Trace.of(
        f"BSP tree of {len(segs)} segment(s)", {"segments": segs, "eye": eye},
        columns=columns(BspStep), steps=steps, group="stage",
        result={"root": "a", "tree": {n: dict(k) for n, k in tree.kids.items()},
                "pieces": {n: list(s) for n, s in tree.segs.items()},
                "splits": tree.splits, "depth": tree.depth(), "order": order,
                "pixels": [], "shapes": _shapes(tree, segs, cuts, eye)},
        tables=_tables(tree), notes=tuple(notes), context=ctx)


def _checked(segments: Sequence[Seg]) -> list[Seg]:
    if not segments:
        raise ParamError("SEGMENTS", "at least one segment", "")
    if len(segments) > len(NAMES):
        raise ParamError("SEGMENTS", f"at most {len(NAMES)} segments (a to z)", len(segments))
    out = []
    for p, q in segments:
        if tuple(p) == tuple(q):
            raise ParamError("SEGMENTS", "segments with two distinct endpoints",
                             re.sub(r"\s+", " ", f"{p[0]},{p[1]} {q[0]},{q[1]}"))
        out.append(((p[0], p[1]), (q[0], q[1])))
    return out
