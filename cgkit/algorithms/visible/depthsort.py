"""Depth sort (painter's algorithm): the overlap tests for one pair of surfaces.

Surfaces are painted from the farthest to the nearest.  Before painting S,
the surface with the greatest depth, it is tested against a surface P whose
depth range overlaps it; S may be painted first as soon as one test holds.

Decisions stated once
    *Viewing* along −z with the viewer on +z (H&B): depth grows as z falls,
    so S is the surface with the smallest z_min (the first given on a tie).
    *The tests, in order* (Hearn & Baker, the first two split into axes):

    0. the depth (z) extents do not overlap: z_max(S) ≤ z_min(P);
    1. the x extents of the bounding rectangles do not overlap;
    2. the y extents do not overlap;
    3. S is entirely behind P's plane: every vertex of S gives
       A·x + B·y + C·z + D ≤ 0 for P's plane turned to face the viewer
       (C > 0; a plane with C < 0 has all four signs flipped);
    4. P is entirely in front of S's plane: every vertex of P gives ≥ 0;
    5. the projections on the xy-plane do not overlap (exact area of their
       intersection is 0; projections must be convex).

    Touching extents or projections (sharing a boundary) count as not
    overlapping: painting S first is then correct.
    *If every test fails* S and P are interchanged and the tests repeated
    (round 2); if they fail again the pair overlaps cyclically and one
    surface must be split.
    A surface seen edge-on (C = 0) has no front and is an error.

Glossary: S the farther surface, P the other; z_min, z_max, x_min, … their
extents; A, B, C, D a plane turned to face the viewer.

Examples
--------
Two parallel squares, one behind the other: the depth test decides.

>>> t = depthsort(((0, 0, 1), (4, 0, 1), (4, 4, 1), (0, 4, 1)),
...               ((2, 2, 5), (6, 2, 5), (6, 6, 5), (2, 6, 5)))
>>> [(s.test, s.holds) for s in t.steps], t.result["order"]
([('depth', 'yes')], ['S', 'P'])
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Annotated, Any

from cgkit.algorithms.visible.slips import DEPTHSORT
from cgkit.core.errors import ParamError
from cgkit.core.exact import Number
from cgkit.core.kinds import Polygon3 as Polygon3Kind
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import Column, Expr, Table, Trace
from cgkit.maths.overlap import overlap_area
from cgkit.maths.polygons import is_convex
from cgkit.maths.space import Plane, Polygon3, checked_plane, polygon3, projection, side


@dataclass(frozen=True, slots=True)
class SortStep:
    """One test: its question, the values it compares and whether it holds."""

    k: int = column("k")
    round: int = column("round", r"\text{round}", aliases=("pass", "r"),
                        meaning="1, or 2 after S and P are interchanged")
    test: str = column("test", r"\text{test}", kind="text", aliases=("name", "check"),
                       meaning="which overlap test")
    question: str = column("question", r"\text{question}", kind="text",
                           aliases=("condition", "asks"), meaning="what the test asks")
    evidence: Expr = column("values", r"\text{values}", kind="expr",
                            aliases=("evidence", "working", "compare"),
                            meaning="the values it compares")
    holds: str = column("holds?", r"\text{holds?}", kind="text",
                        aliases=("holds", "result", "true", "yes/no"),
                        meaning="whether the test holds (S may be painted first)")


QUESTIONS = {
    "depth": "z_max(S) ≤ z_min(P)?",
    "x extent": "x extents of the bounding rectangles disjoint?",
    "y extent": "y extents of the bounding rectangles disjoint?",
    "S behind P": "every vertex of S on or behind P's plane (≤ 0)?",
    "P in front of S": "every vertex of P on or in front of S's plane (≥ 0)?",
    "projections": "projections on the xy-plane disjoint (overlap area 0)?",
}
"""The tests in H&B's order and the question each asks."""


def facing(plane: Plane) -> Plane:
    """The plane with its normal turned towards the viewer on +z (C > 0)."""
    return plane if plane[2] > 0 else (-plane[0], -plane[1], -plane[2], -plane[3])


def _extent(poly: Polygon3, axis: int) -> tuple[Number, Number]:
    values = [v[axis] for v in poly]
    return min(values), max(values)


@dataclass(frozen=True, slots=True)
class Pair:
    """Depth sort's context: S and P (the farther first) with their planes turned to face
    the viewer, and the tests in the order they are made ((round, test) pairs)."""

    surfaces: tuple[Polygon3, Polygon3]
    planes: tuple[Plane, Plane]
    tests: tuple[tuple[int, str], ...]

    def roles(self, rnd: int) -> tuple[Polygon3, Polygon3, Plane, Plane]:
        """S, P and their planes in round ``rnd`` (round 2 interchanges them)."""
        (s, p), (ps, pp) = self.surfaces, self.planes
        return (s, p, ps, pp) if rnd == 1 else (p, s, pp, ps)


def _list_expr(values: Sequence[Number]) -> Expr:
    names = [f"v{i}" for i in range(len(values))]
    return Expr("A·x + B·y + C·z + D = " + ", ".join("{" + n + "}" for n in names),
                tuple(zip(names, values, strict=True)))


def outcome(pair: Pair, rnd: int, test: str) -> tuple[Expr, bool]:
    """The values test ``test`` of round ``rnd`` compares, and whether it holds."""
    s, p, ps, pp = pair.roles(rnd)
    if test in ("depth", "x extent", "y extent"):
        axis = {"depth": 2, "x extent": 0, "y extent": 1}[test]
        (s0, s1), (p0, p1) = _extent(s, axis), _extent(p, axis)
        name = "xyz"[axis]
        evidence = Expr(f"{name}_S ∈ [{{a}}, {{b}}], {name}_P ∈ [{{c}}, {{d}}]",
                        (("a", s0), ("b", s1), ("c", p0), ("d", p1)))
        return evidence, s1 <= p0 if axis == 2 else (s1 <= p0 or p1 <= s0)
    if test == "S behind P":
        behind = [side(pp, v) for v in s]
        return _list_expr(behind), all(v <= 0 for v in behind)
    if test == "P in front of S":
        front = [side(ps, v) for v in p]
        return _list_expr(front), all(v >= 0 for v in front)
    area = overlap_area(projection(s), projection(p))
    return Expr("overlap area {a}", (("a", area),)), area == 0


def depthsort_step(pair: Pair, prev: SortStep | None, k: int, work: Work) -> SortStep:
    """Test k: which test of which round, the values it compares and whether it holds.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> t = depthsort(((0, 0, 2), (4, 0, 2), (4, 4, 2), (0, 4, 2)),
    ...               ((1, 1, 0), (3, 1, 4), (2, 3, 4)))
    >>> depthsort_step(t.context, None, 0, PLAIN).evidence.bindings
    (('a', 0), ('b', 4), ('c', 2), ('d', 2))
    """
    rnd, name = pair.tests[k]
    r = work("round", lambda: rnd)
    test = work("test", lambda: name)
    question = work("question", lambda: QUESTIONS[name])
    evidence = work("evidence", lambda: outcome(pair, rnd, name)[0])
    holds = work("holds", lambda: "yes" if outcome(pair, rnd, name)[1] else "no")
    return SortStep(k, r, test, question, evidence, holds)


def order_of_tests(pair: Pair) -> tuple[tuple[int, str], ...]:
    """The tests made: each round's in order up to the first that holds; round 2 only if
    every test of round 1 failed."""
    made: list[tuple[int, str]] = []
    for rnd in (1, 2):
        for test in QUESTIONS:
            made.append((rnd, test))
            if outcome(pair, rnd, test)[1]:
                return tuple(made)
    return tuple(made)


def _substitutions(pair: Pair, steps: Sequence[SortStep]) -> list[dict[str, Any]]:
    """Every vertex substituted into the other surface's plane by a plane test."""
    rows = []
    for st in steps:
        s, p, ps, pp = pair.roles(st.round)
        if st.test in ("S behind P", "P in front of S"):
            name, poly, plane, owner = (("S", s, pp, "P") if st.test == "S behind P"
                                        else ("P", p, ps, "S"))
            rows += [{"round": st.round, "test": f"{name} in {owner}'s plane", "vertex": v,
                      "value": side(plane, v)} for v in poly]
    return rows


def _checked(polys: Sequence[Polygon3]) -> list[Plane]:
    planes = []
    for name, poly in zip(("FIRST", "SECOND"), polys, strict=True):
        plane = checked_plane(poly, name)
        if plane[2] == 0:
            raise ParamError(name, "a surface not seen edge-on (C ≠ 0)",
                             " ".join(",".join(map(str, v)) for v in poly))
        if not is_convex(projection(poly)):
            raise ParamError(name, "a surface whose projection is a convex polygon",
                             " ".join(",".join(map(str, v)) for v in poly))
        planes.append(facing(plane))
    return planes


@algorithm("visible", "depthsort", "Depth sort (painter's algorithm)",
           summary="Depth sort: for the farther surface S and an overlapping P, the depth, x "
                   "and y extent, plane-side and projection tests in order, and which one "
                   "decided the painting order.",
           example="'0,0,0 8,0,4 8,8,4 0,8,0' '2,2,5 6,2,3 6,6,3 2,6,5'",
           step=depthsort_step, pictures=FIGURE, slips=DEPTHSORT)
def depthsort(first: Annotated[Polygon3Kind, Arg("one surface, 'X,Y,Z X,Y,Z X,Y,Z ...'")],
              second: Annotated[Polygon3Kind, Arg("the other surface")]) -> Trace:
    """The painter's-algorithm overlap tests for two planar convex surfaces.

    Parameters
    ----------
    first, second : sequence of (x, y, z)
        The two surfaces, in either order (the farther becomes S).

    Examples
    --------
    A tilted triangle piercing a square: every test fails both ways.

    >>> t = depthsort(((0, 0, 2), (4, 0, 2), (4, 4, 2), (0, 4, 2)),
    ...               ((1, 1, 0), (3, 1, 4), (2, 3, 4)))
    >>> t.result["decision"]
    'cyclic overlap: split a surface'
    """
    surfaces = [polygon3(first), polygon3(second)]
    planes = _checked(surfaces)
    # S, the surface with the greatest depth, has the smallest z_min (viewer on +z).
    swap = _extent(surfaces[1], 2)[0] < _extent(surfaces[0], 2)[0]
    names = ["second", "first"] if swap else ["first", "second"]
    s, p = (surfaces[1], surfaces[0]) if swap else (surfaces[0], surfaces[1])
    ps, pp = (planes[1], planes[0]) if swap else (planes[0], planes[1])
    pair = Pair((s, p), (ps, pp), ())
    pair = Pair((s, p), (ps, pp), order_of_tests(pair))
    steps = unfold(depthsort_step, pair, len(pair.tests))
    return _trace(pair, surfaces, names, steps)


def _trace(pair: Pair, surfaces: list[Polygon3], names: list[str],
           steps: tuple[SortStep, ...]) -> Trace:
    (s, p), (ps, pp) = pair.surfaces, pair.planes
    notes = [f"S = the {names[0]} surface (greatest depth: smallest z_min), P = the "
             f"{names[1]}."]
    last = steps[-1]
    if last.round == 2:
        notes.append("Every test failed: S and P are interchanged and the tests repeated.")
    if last.holds == "yes":
        order = ["S", "P"] if last.round == 1 else ["P", "S"]
        decision = (f"paint S first ({last.test} test)" if last.round == 1
                    else f"paint P first ({last.test} test, round 2)")
    else:
        order, decision = [], "cyclic overlap: split a surface"
    notes.append(decision[0].upper() + decision[1:] + ".")
    tables: tuple[Table, ...] = (Table("planes", "Planes turned to face the viewer (C > 0)",
                    (Column("surface", "surface", r"\text{surface}", "text"),
                     Column("plane", "(A, B, C, D)", "(A, B, C, D)", "point")),
                    ({"surface": "S", "plane": ps}, {"surface": "P", "plane": pp})),)
    subs = _substitutions(pair, steps)
    if subs:
        tables += (Table("substitutions", "Vertices substituted into the other plane",
                         (Column("round", "round", r"\text{round}"),
                          Column("test", "test", r"\text{test}", "text"),
                          Column("vertex", "vertex", r"\text{vertex}", "point"),
                          Column("value", "A·x + B·y + C·z + D", "Ax + By + Cz + D")),
                         tuple(subs)),)
    return Trace.of(
        "Depth sort: overlap tests for S and P", {"first": surfaces[0], "second": surfaces[1]},
        columns=columns(SortStep), steps=steps,
        result={"s": names[0], "order": order, "decision": decision,
                "decided_by": last.test if last.holds == "yes" else None,
                "pixels": [],
                "shapes": [{"role": "original", "kind": "polygon", "points": projection(s)},
                           {"role": "result", "kind": "polygon",
                            "points": projection(p)}]},
        tables=tables, notes=tuple(notes), context=pair)
