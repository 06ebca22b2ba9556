"""Polygon meshes as a student types them: a built-in name or ``v ...; f ...``.

Decisions stated once
    *Spelling.*  A mesh is a built-in name (:data:`NAMED`: ``cube``,
    ``open-box``, ``quad``, ``grid``, ``tetrahedron``, ``pyramid``) or
    ``"v X,Y,Z X,Y,Z ...; f A,B,C,D A,B,C ..."``: the vertices with exact
    coordinates (2 or 3 of them, the same for every vertex), then each face as
    its vertex indices in order.  Indices start at **0** (``v0`` is the first
    vertex), unlike OBJ files.  ``v:`` and ``f:`` may carry a colon.
    *Bounds.*  At most :data:`MAX_VERTICES` vertices and :data:`MAX_FACES`
    faces of 3 to :data:`MAX_FACE_SIZE` vertices, so a table stays exam-sized.
    *Topology* (checked by :func:`topology`, with a one-line error naming the
    culprit): every vertex is on a face, a face repeats no vertex, an edge
    lies on one face (a *boundary* edge) or two (an *interior* edge), and a
    boundary vertex has exactly two boundary edges (no bow-ties), which is
    what the Catmull–Clark boundary rules need.
    *Edges* are named by their endpoints, lower index first (``v0–v1``), and
    listed in that sorted order.

Glossary: v_i vertex i; f_j face j; an edge (a, b) with a < b; valence n of
a vertex: the number of edges at it.

Examples
--------
>>> m = parse_mesh("v 0,0,0 2,0,0 2,2,0 0,2,0; f 0,1,2,3")
>>> m.vertices[2], m.faces, str(m)
((2, 2, 0), ((0, 1, 2, 3),), 'v 0,0,0 2,0,0 2,2,0 0,2,0; f 0,1,2,3')
>>> str(parse_mesh("cube")), len(parse_mesh("cube").faces)
('cube', 6)
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import NamedTuple, cast

from cgkit.core.errors import ParamError
from cgkit.core.exact import Number, NumberStyle, normalize, parse_number
from cgkit.core.kinds import Kind

Point = tuple[Number, ...]
Edge = tuple[int, int]

MAX_VERTICES = 64
MAX_FACES = 64
MAX_FACE_SIZE = 8

_STYLE = NumberStyle("fractions")


@dataclass(frozen=True, slots=True)
class Mesh:
    """Vertices (exact points) and faces (vertex indices in order); ``name`` if built in."""

    vertices: tuple[Point, ...]
    faces: tuple[tuple[int, ...], ...]
    name: str = ""

    def __str__(self) -> str:
        """The word that parses back to this mesh (what assignment specs write)."""
        if self.name:
            return self.name
        vs = " ".join(",".join(_STYLE.format(c) for c in v) for v in self.vertices)
        fs = " ".join(",".join(str(i) for i in f) for f in self.faces)
        return f"v {vs}; f {fs}"

    @property
    def edges(self) -> list[Edge]:
        """Every edge once, as ``(a, b)`` with a < b, sorted."""
        return sorted({edge(f[i - 1], f[i]) for f in self.faces for i in range(len(f))})


def edge(a: int, b: int) -> Edge:
    """The edge between vertices ``a`` and ``b``, lower index first."""
    return (a, b) if a < b else (b, a)


def edge_name(e: Edge) -> str:
    """``v0–v1``."""
    return f"v{e[0]}–v{e[1]}"


def _cube(top: bool) -> tuple[tuple[Point, ...], tuple[tuple[int, ...], ...]]:
    # The bottom square v0..v3 (z = −1) counter-clockwise seen from above, then the top
    # square v4..v7 (z = 1) above it; each face is listed counter-clockwise from outside.
    square = ((-1, -1), (1, -1), (1, 1), (-1, 1))
    vertices = tuple((x, y, z) for z in (-1, 1) for x, y in square)
    faces = ((0, 3, 2, 1), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7))
    return vertices, faces + (((4, 5, 6, 7),) if top else ())


def _named() -> dict[str, Mesh]:
    cube_v, cube_f = _cube(True)
    box_v, box_f = _cube(False)
    grid_v = tuple((i, j, 0) for j in range(3) for i in range(3))
    grid_f = tuple((3 * j + i, 3 * j + i + 1, 3 * j + i + 4, 3 * j + i + 3)
                   for j in range(2) for i in range(2))
    meshes = {
        "cube": (cube_v, cube_f),
        "open-box": (box_v, box_f),
        "quad": (((0, 0, 0), (2, 0, 0), (2, 2, 0), (0, 2, 0)), ((0, 1, 2, 3),)),
        "grid": (grid_v, grid_f),
        "tetrahedron": (((1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)),
                        ((0, 1, 2), (0, 3, 1), (0, 2, 3), (1, 3, 2))),
        "pyramid": (((-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0), (0, 0, 1)),
                    ((0, 3, 2, 1), (0, 1, 4), (1, 2, 4), (2, 3, 4), (3, 0, 4))),
    }
    return {name: Mesh(v, f, name) for name, (v, f) in meshes.items()}


NAMED: dict[str, Mesh] = _named()
"""Built-in meshes: the cube [−1, 1]³, the same box without its top face (z = 1), the
square [0, 2]² (z = 0), a 2×2 grid of unit squares on [0, 2]², the regular tetrahedron
with vertices (1, 1, 1), (1, −1, −1), (−1, 1, −1), (−1, −1, 1), and a square pyramid of
base [−1, 1]² and apex (0, 0, 1).  Faces are counter-clockwise seen from outside."""

_PART = re.compile(r"^\s*([vf])\s*:?\s*(.*)$", re.S | re.I)


def parse_mesh(text: str) -> Mesh:
    """A built-in name or ``v X,Y,Z ...; f A,B,C ...`` (syntax and index ranges only).

    Examples
    --------
    >>> parse_mesh("v: 0,0 1,0 0,1; f: 0,1,2").faces
    ((0, 1, 2),)
    >>> parse_mesh("v 0,0 1,0 0,1; f 0,1,3")
    Traceback (most recent call last):
    ValueError: face 0,1,3: index 3 is not a vertex (0 to 2)
    """
    s = text.strip()
    if s.lower() in NAMED:
        return NAMED[s.lower()]
    parts: dict[str, str] = {}
    for chunk in s.split(";"):
        m = _PART.match(chunk)
        if not m or m[1].lower() in parts:
            raise ValueError(text)
        parts[m[1].lower()] = m[2]
    if set(parts) != {"v", "f"}:
        raise ValueError(text)
    vwords, fwords = parts["v"].split(), parts["f"].split()
    if not (3 <= len(vwords) <= MAX_VERTICES and 1 <= len(fwords) <= MAX_FACES):
        raise ValueError(text)
    vertices = tuple(tuple(parse_number(c) for c in w.split(",")) for w in vwords)
    if len({len(v) for v in vertices}) != 1 or len(vertices[0]) not in (2, 3):
        raise ValueError(text)
    faces = []
    for w in fwords:
        face = tuple(int(i) for i in w.split(",") if re.fullmatch(r"\d{1,3}", i))
        if len(face) != len(w.split(",")) or not 3 <= len(face) <= MAX_FACE_SIZE:
            raise ValueError(text)
        for i in face:
            if i >= len(vertices):
                raise ValueError(f"face {w}: index {i} is not a vertex (0 to "
                                 f"{len(vertices) - 1})")
        faces.append(face)
    return Mesh(vertices, tuple(faces))


def mesh_word(text: str) -> str:
    """The mesh's canonical word: what the CLI and assignment specs pass on (JSON-ready).

    Examples
    --------
    >>> mesh_word(" CUBE "), mesh_word("v: 0,0 1,0 0.5,1; f: 0,1,2")
    ('cube', 'v 0,0 1,0 1/2,1; f 0,1,2')
    """
    return str(parse_mesh(text))


MESH = Kind("mesh", "MESH",
            f"a mesh name ({', '.join(NAMED)}) or 'v X,Y,Z X,Y,Z ...; f A,B,C,D ...' "
            f"(indices from 0, at most {MAX_VERTICES} vertices and {MAX_FACES} faces)",
            mesh_word)


def mesh_of(value: Mesh | str) -> Mesh:
    """A parsed mesh, or the mesh its word spells (a trace re-runs from its own params)."""
    if isinstance(value, Mesh):
        return value
    try:
        return parse_mesh(value)
    except (ValueError, ArithmeticError):
        raise ParamError("MESH", MESH.expected, value) from None


class Topology(NamedTuple):
    """Which faces each edge lies on and which edges meet at each vertex."""

    edge_faces: dict[Edge, tuple[int, ...]]
    vertex_edges: tuple[tuple[Edge, ...], ...]
    vertex_faces: tuple[tuple[int, ...], ...]

    def boundary(self, e: Edge) -> bool:
        """Is ``e`` on one face only (an open edge)?"""
        return len(self.edge_faces[e]) == 1

    def boundary_edges(self, v: int) -> tuple[Edge, ...]:
        """The boundary edges at vertex ``v`` (none for an interior vertex)."""
        return tuple(e for e in self.vertex_edges[v] if self.boundary(e))


def topology(mesh: Mesh) -> Topology:
    """Adjacency of ``mesh``, refusing what Catmull–Clark cannot subdivide.

    Examples
    --------
    >>> t = topology(NAMED["open-box"])
    >>> t.edge_faces[(4, 5)], t.boundary_edges(4)
    ((1,), ((4, 5), (4, 7)))
    >>> topology(parse_mesh("v 0,0 1,0 0,1 1,1; f 0,1,2"))
    Traceback (most recent call last):
    cgkit.core.errors.ParamError: MESH: expected every vertex on a face, got 'v3 is on no face'
    """
    edge_faces: dict[Edge, list[int]] = {}
    for j, f in enumerate(mesh.faces):
        if len(set(f)) != len(f):
            raise ParamError("MESH", "faces that repeat no vertex",
                             f"f{j} = {','.join(map(str, f))}")
        for i in range(len(f)):
            edge_faces.setdefault(edge(f[i - 1], f[i]), []).append(j)
    n = len(mesh.vertices)
    vertex_edges: list[list[Edge]] = [[] for _ in range(n)]
    vertex_faces: list[list[int]] = [[] for _ in range(n)]
    for e in sorted(edge_faces):
        if len(edge_faces[e]) > 2:
            raise ParamError("MESH", "each edge on at most two faces",
                             f"{edge_name(e)} is on {len(edge_faces[e])} faces")
        vertex_edges[e[0]].append(e)
        vertex_edges[e[1]].append(e)
    for j, f in enumerate(mesh.faces):
        for v in f:
            vertex_faces[v].append(j)
    t = Topology({e: tuple(fs) for e, fs in edge_faces.items()},
                 tuple(tuple(es) for es in vertex_edges), tuple(tuple(fs) for fs in vertex_faces))
    for v in range(n):
        if not vertex_faces[v]:
            raise ParamError("MESH", "every vertex on a face", f"v{v} is on no face")
        b = t.boundary_edges(v)
        if b and len(b) != 2:
            raise ParamError("MESH", "a boundary vertex on exactly two boundary edges",
                             f"v{v} is on {len(b)}")
    return t


def mean(points: Sequence[Point]) -> Point:
    """The exact average of some points.

    Examples
    --------
    >>> mean([(0, 0, 1), (1, 0, 0), (0, 1, 0)])
    (Fraction(1, 3), Fraction(1, 3), Fraction(1, 3))
    """
    weight = Fraction(1, len(points))
    return combine([(weight, p) for p in points])


def combine(terms: Sequence[tuple[Number, Point]]) -> Point:
    """The exact linear combination Σ wᵢ·pᵢ of ``(weight, point)`` terms."""
    try:
        return _combine_rational(cast("Sequence[tuple[int | Fraction, Point]]", terms))
    except AttributeError:  # a float has no numerator: the sum of fraction products
        return tuple(normalize(sum((Fraction(w) * Fraction(p[c]) for w, p in terms),
                                   Fraction(0))) for c in range(len(terms[0][1])))


def _combine_rational(terms: Sequence[tuple[int | Fraction, Point]]) -> Point:
    """:func:`combine` of integers and fractions over one common denominator in integers,
    reduced once: a subdivision sums thousands of terms, and a Fraction per product and
    per partial sum was most of its run."""
    out: list[Number] = []
    for c in range(len(terms[0][1])):
        num, den = 0, 1
        for w, p in terms:
            v = cast("int | Fraction", p[c])
            top, bottom = w.numerator * v.numerator, w.denominator * v.denominator
            num, den = num * bottom + top * den, den * bottom
        whole, rest = divmod(num, den)
        out.append(whole if rest == 0 else Fraction(num, den))
    return tuple(out)
