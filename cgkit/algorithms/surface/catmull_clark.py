"""One Catmull–Clark subdivision step: face points, edge points and moved vertices.

The rules (Catmull & Clark 1978, as Wikipedia's and Rosetta Code's summaries
give them; the boundary rules are DeRose, Kass & Truong's crease rules,
"Subdivision Surfaces in Character Animation", SIGGRAPH 1998, Fig. 4):

==============  =======================================================
face point      the mean of the face's vertices
edge point      interior edge: (P₁ + P₂ + F₁ + F₂)/4 = (R + F)/2, with R
                the edge's midpoint and F the mean of its two face points;
                boundary (open) edge: the midpoint R = (P₁ + P₂)/2
vertex point    interior vertex: (F + 2R + (n − 3)P)/n, with n the valence,
                F the mean of the n adjacent face points and R the mean of
                the n midpoints of the edges at P;
                boundary vertex: (R + P)/2 = (P₋ + 6P + P₊)/8, with R the
                mean of the midpoints of its two boundary edges (P₋, P₊ the
                neighbours along the boundary)
==============  =======================================================

Decisions stated once
    *Boundary corners.*  A boundary vertex always moves by the crease rule,
    also a corner on two edges only (the single quad's corners): the
    boundary becomes a cubic B-spline curve (OpenSubdiv's "edge only"
    boundary interpolation).  Pinning corners is another scheme, not used.
    *Exactness.*  Every point is exact (fractions such as 5/9).
    *Order.*  The table lists the face points (faces in input order), the
    edge points (edges sorted, ``v0–v1`` before ``v0–v3``) and the vertex
    points (v0, v1, ...): the order the hand method computes them, since
    edge and vertex points use face points.  The new mesh's vertex list
    (``result["vertices"]``) is the moved vertices, then the edge points,
    then the face points; each old face of m vertices becomes m quads
    (P′ᵢ, E(Pᵢ, Pᵢ₊₁), F, E(Pᵢ₋₁, Pᵢ)), keeping its orientation.
    *Counts.*  V′ = V + E + F, E′ = 2E + Σ m_f, F′ = Σ m_f, so the Euler
    characteristic V − E + F is unchanged (closed or open).
    *Picture.*  ``result["shapes"]`` draws the old faces (blue) and the new
    ones (red) in a cabinet view (x + z·cos 45°/2, y + z·sin 45°/2), floats
    for drawing only.

Glossary: P an old vertex; F a face point (or the mean of several); R an
edge midpoint (or the mean of several); n the valence of a vertex (edges
at it), the vertex count of a face, or the face count of an edge; V, E, F
the counts of vertices, edges and faces (primed: after the step).

Examples
--------
The unit cube [−1, 1]³: a corner moves to ±5/9.

>>> t = catmull_clark("cube")
>>> t.result["vertex_points"][6], t.result["edge_points"][0]
((Fraction(5, 9), Fraction(5, 9), Fraction(5, 9)), (0, Fraction(-3, 4), Fraction(-3, 4)))
>>> t.result["new_counts"]
{'V': 26, 'E': 48, 'F': 24}
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Annotated, Any, NamedTuple

from cgkit.algorithms.surface.mesh import (
    MESH,
    Edge,
    Mesh,
    Point,
    Topology,
    combine,
    edge,
    edge_name,
    mean,
    mesh_of,
    topology,
)
from cgkit.algorithms.surface.slips import CATMULL_CLARK
from cgkit.algorithms.surface.view import cabinet
from cgkit.core.exact import Number
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, FIGURE, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Constant, Expr, Trace, check_length


@dataclass(frozen=True, slots=True)
class NewPoint:
    """One new point: which element it belongs to, what its rule averages and where it is."""

    k: int = column("k")
    stage: str = field(kw_only=True)  # not a column: face, edge or vertex point
    element: str = column("element", r"\text{element}", kind="text",
                          aliases=("element", "for", "of", "name"),
                          meaning="the face, edge or vertex the new point belongs to")
    uses: str = column("uses", r"\text{uses}", kind="text", given=True,
                       meaning="the old points and face points its rule averages")
    n: int = column("n", aliases=("n", "valence", "count"),
                    meaning="the face's vertex count, the edge's face count or the valence")
    rule: str = column("rule", r"\text{rule}", kind="text", given=True,
                       meaning="the rule used: mean, interior or boundary")
    face_mean: Point | None = column("F", kind="point", aliases=("f", "facemean", "avgf"),
                                     meaning="the mean F of the adjacent face points")
    mid_mean: Point | None = column("R", kind="point", aliases=("r", "midmean", "avgr"),
                                    meaning="the mean R of the edge midpoints")
    old: Point | None = column("P", kind="point", given=True, meaning="the old vertex P")
    point: Point = column("new point", r"\text{new point}", kind="point",
                          aliases=("newpoint", "point", "p'", "new"),
                          meaning="the new face, edge or vertex point")


FACE, EDGE, VERTEX = "face points", "edge points", "vertex points"

Element = tuple[str, Any]
"""A table row's element: ``(FACE, j)``, ``(EDGE, (a, b))`` or ``(VERTEX, v)``."""


class Subdivision(NamedTuple):
    """Catmull–Clark's context: the mesh, its adjacency and the elements in table order."""

    mesh: Mesh
    topo: Topology
    elements: tuple[Element, ...]

    def face_point(self, j: int) -> Point:
        """The mean of face j's vertices (what face j's row works out)."""
        return mean([self.mesh.vertices[i] for i in self.mesh.faces[j]])

    def midpoint(self, e: Edge) -> Point:
        """The midpoint of edge e."""
        return mean([self.mesh.vertices[e[0]], self.mesh.vertices[e[1]]])


def _other(e: Edge, v: int) -> int:
    return e[1] if e[0] == v else e[0]


def _face_row(sub: Subdivision, k: int, j: int, work: Work) -> NewPoint:
    face = sub.mesh.faces[j]
    element = work("element", lambda: f"f{j}")
    n = work("n", lambda: len(face))
    f, r = work("face_mean", lambda: None), work("mid_mean", lambda: None)
    point = work("point", lambda: combine([(Fraction(1, n), sub.mesh.vertices[i]) for i in face]))
    return NewPoint(k, element, " ".join(f"v{i}" for i in face), n, "mean", f, r, None, point,
                    stage=FACE)


def _edge_row(sub: Subdivision, k: int, e: Edge, work: Work) -> NewPoint:
    a, b = e
    faces = sub.topo.edge_faces[e]
    element = work("element", lambda: edge_name(e))
    n = work("n", lambda: len(faces))
    if len(faces) == 1:  # an open edge keeps its midpoint: the boundary curve's rule
        f = work("face_mean", lambda: None)
        r = work("mid_mean", lambda: sub.midpoint(e))
        return NewPoint(k, element, f"v{a} v{b}", n, "boundary", f, r, None,
                        work("point", lambda: r), stage=EDGE)
    f = work("face_mean", lambda: mean([sub.face_point(j) for j in faces]))
    r = work("mid_mean", lambda: sub.midpoint(e))
    point = work("point", lambda: combine([(Fraction(1, 2), r), (Fraction(1, 2), f)]))
    return NewPoint(k, element, f"v{a} v{b} " + " ".join(f"f{j}" for j in faces), n,
                    "interior", f, r, None, point, stage=EDGE)


def _vertex_row(sub: Subdivision, k: int, v: int, work: Work) -> NewPoint:
    p = sub.mesh.vertices[v]
    edges = sub.topo.vertex_edges[v]
    rim = sub.topo.boundary_edges(v)
    element = work("element", lambda: f"v{v}")
    n = work("n", lambda: len(edges))
    if rim:  # the crease rule: only the boundary neighbours pull, 1/8 each
        f = work("face_mean", lambda: None)
        r = work("mid_mean", lambda: mean([sub.midpoint(e) for e in rim]))
        point = work("point", lambda: combine([(Fraction(1, 2), r), (Fraction(1, 2), p)]))
        return NewPoint(k, element, " ".join(f"v{_other(e, v)}" for e in rim), n,
                        "boundary", f, r, p, point, stage=VERTEX)
    faces = sub.topo.vertex_faces[v]
    f = work("face_mean", lambda: mean([sub.face_point(j) for j in faces]))
    r = work("mid_mean", lambda: mean([sub.midpoint(e) for e in edges]))
    point = work("point", lambda: combine([(Fraction(1, n), f), (Fraction(2, n), r),
                                           (Fraction(n - 3, n), p)]))
    uses = (" ".join(f"f{j}" for j in faces) + "; "
            + " ".join(f"v{_other(e, v)}" for e in edges))
    return NewPoint(k, element, uses, n, "interior", f, r, p, point, stage=VERTEX)


def catmull_clark_step(sub: Subdivision, prev: NewPoint | None, k: int,
                       work: Work) -> NewPoint:
    """Row k: a face point (the mean), an edge point or a vertex point, by its rule.

    An edge or vertex row works out n, F (from the face points) and R, then
    the new point from those cells.

    Examples
    --------
    >>> mesh = mesh_of("quad")
    >>> sub = Subdivision(mesh, topology(mesh), ((VERTEX, 0),))
    >>> from cgkit.core.steps import PLAIN
    >>> catmull_clark_step(sub, None, 0, PLAIN).point
    (Fraction(1, 4), Fraction(1, 4), 0)
    """
    stage, which = sub.elements[k]
    if stage == FACE:
        return _face_row(sub, k, which, work)
    if stage == EDGE:
        return _edge_row(sub, k, which, work)
    return _vertex_row(sub, k, which, work)


def _count(key: str, symbol: str, formula: str, value: Number,
           substituted: Expr | None = None, note: str = "") -> Constant:
    return Constant(key, symbol, symbol.replace("′", "'"), formula, value, substituted,
                    note=note)


def _constants(nv: int, ne: int, nf: int, sides: int,
               counts: dict[str, int]) -> tuple[Constant, ...]:
    """The counts before and after the step, and the Euler characteristic of both."""
    chi = nv - ne + nf
    return (
        _count("V", "V", "", nv, note="vertices"),
        _count("E", "E", "", ne, note="edges"),
        _count("F", "F", "", nf, note="faces"),
        _count("chi", "χ", "V − E + F", chi,
               Expr("{v} − {e} + {f}", (("v", nv), ("e", ne), ("f", nf)))),
        _count("sides", "Σm", "Σ m_f", sides, note="the faces' vertex counts added"),
        _count("V'", "V′", "V + E + F", counts["V"],
               Expr("{v} + {e} + {f}", (("v", nv), ("e", ne), ("f", nf))),
               "old vertices, edge points, face points"),
        _count("E'", "E′", "2E + Σ m_f", counts["E"],
               Expr("2·{e} + {s}", (("e", ne), ("s", sides))),
               "each edge halved, m spokes in each face"),
        _count("F'", "F′", "Σ m_f", counts["F"], note="one quad per face corner"),
        _count("chi'", "χ′", "V′ − E′ + F′", counts["V"] - counts["E"] + counts["F"],
               Expr("{v} − {e} + {f}", (("v", counts["V"]), ("e", counts["E"]),
                                         ("f", counts["F"])))),
    )


@algorithm("surface", "catmull-clark", "Catmull–Clark subdivision (one step)",
           summary="Catmull–Clark: face points, edge points (midpoints on open edges) and moved "
                   "vertices (crease rule on the boundary), exactly, with the new counts "
                   "V′ = V + E + F.",
           example="cube", step=catmull_clark_step, pictures=FIGURE | ANIMATED,
           slips=CATMULL_CLARK)
def catmull_clark(mesh: Annotated[Mesh | str, MESH,
                                  Arg("a built-in mesh (cube, open-box, quad, grid, tetrahedron, "
                                      "pyramid) or 'v X,Y,Z ...; f A,B,C,D ...' with indices "
                                      "from 0")], *,
                  max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """One Catmull–Clark step on ``mesh``: every face, edge and vertex point.

    Parameters
    ----------
    mesh : Mesh or str
        The control mesh, or its word (a built-in name or ``v ...; f ...``).
        The rules are Catmull–Clark's, with the crease rule at the boundary.
    max_steps : int
        Refuse tables longer than this (one row per face, edge and vertex).

    Examples
    --------
    A single square [0, 2]²: its corners move to a quarter of the way in.

    >>> t = catmull_clark("quad")
    >>> [(s.element, s.point) for s in t.steps if s.stage == "vertex points"][:2]
    [('v0', (Fraction(1, 4), Fraction(1, 4), 0)), ('v1', (Fraction(7, 4), Fraction(1, 4), 0))]
    >>> t.constant("V'"), t.constant("chi'")
    (9, 1)
    """
    mesh = mesh_of(mesh)
    topo = topology(mesh)
    edges = mesh.edges
    nv, ne, nf = len(mesh.vertices), len(edges), len(mesh.faces)
    check_length(nv + ne + nf, max_steps)
    sub = Subdivision(mesh, topo, (*((FACE, j) for j in range(nf)), *((EDGE, e) for e in edges),
                                   *((VERTEX, v) for v in range(nv))))
    steps = unfold(catmull_clark_step, sub, len(sub.elements))
    face_points = [s.point for s in steps[:nf]]
    edge_points = [s.point for s in steps[nf:nf + ne]]
    vertex_points = [s.point for s in steps[nf + ne:]]
    sides = sum(len(f) for f in mesh.faces)
    counts = {"V": nv + ne + nf, "E": 2 * ne + sides, "F": sides}
    constants = _constants(nv, ne, nf, sides, counts)
    new_vertices = vertex_points + edge_points + face_points
    index = {e: nv + i for i, e in enumerate(edges)}
    new_faces = [(f[i], index[edge(f[i], f[(i + 1) % len(f)])], nv + ne + j,
                  index[edge(f[i - 1], f[i])])
                 for j, f in enumerate(mesh.faces) for i in range(len(f))]
    open_edges = sum(topo.boundary(e) for e in edges)
    notes = [
        "Face point: the mean of the face's n vertices (computed first: edge and vertex "
        "points use them).",
        "Edge point: interior (P₁ + P₂ + F₁ + F₂)/4 = (R + F)/2, R the midpoint, F the mean "
        "of the two face points; boundary: the midpoint R.",
        "Vertex point: interior (F + 2R + (n − 3)P)/n, F and R the means of the n face points "
        "and edge midpoints at P; boundary (R + P)/2 = (P₋ + 6P + P₊)/8, R the mean of the two "
        "boundary-edge midpoints (crease rule, DeRose, Kass & Truong 1998).",
        f"{'Closed' if not open_edges else f'Open ({open_edges} boundary edges)'}: "
        f"V′ − E′ + F′ = {counts['V'] - counts['E'] + counts['F']} = V − E + F.",
    ]
    return Trace.of(
        f"Catmull–Clark step on {mesh.name or 'a mesh'} (V = {nv}, E = {ne}, F = {nf})",
        {"mesh": str(mesh)}, constants=constants, columns=columns(NewPoint), steps=steps,
        result={"counts": {"V": nv, "E": ne, "F": nf}, "new_counts": counts,
                "euler": nv - ne + nf, "boundary_edges": open_edges,
                "face_points": face_points, "edge_points": edge_points,
                "vertex_points": vertex_points,
                "vertices": new_vertices, "faces": new_faces, "pixels": [],
                "shapes": _shapes(mesh, new_vertices, new_faces, len(steps) - 1),
                "marks": [{"role": _STAGE_ROLES[s.stage], "kind": "point",
                           "points": [cabinet(s.point)], "step": row, "labels": [s.element],
                           "name": s.stage[:-1]} for row, s in enumerate(steps)]},
        group="stage", notes=tuple(notes), context=sub)


_STAGE_ROLES = {FACE: "viewport", EDGE: "focus", VERTEX: "result"}
"""The colour of each stage's new points in the pictures."""


def _shapes(mesh: Mesh, vertices: list[Point], faces: list[tuple[int, int, int, int]],
            last: int) -> list[dict[str, Any]]:
    """The old faces, and the new ones from the ``last`` row on (in the cabinet view)."""
    return ([{"role": "original", "kind": "polygon", "name": "old face",
              "points": [cabinet(mesh.vertices[i]) for i in f]} for f in mesh.faces]
            + [{"role": "result", "kind": "polygon", "points": [cabinet(vertices[i]) for i in f],
                "name": "new face", "step": last} for f in faces])
