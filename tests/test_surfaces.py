"""Surfaces: Catmull–Clark against the bicubic B-spline masks, metaball falloffs, and
marching squares against scikit-image's find_contours."""

from __future__ import annotations

import csv
import io
import math
from collections import Counter
from collections.abc import Mapping
from fractions import Fraction
from pathlib import Path
from typing import Any

import pytest
from click.testing import CliRunner
from hypothesis import given, settings
from hypothesis import strategies as st

from cgkit.algorithms.surface.catmull_clark import catmull_clark
from cgkit.algorithms.surface.cubes import CORNERS, EDGES, marching_cubes
from cgkit.algorithms.surface.implicit import Blob, contribution, metaball
from cgkit.algorithms.surface.marching import marching_squares
from cgkit.algorithms.surface.mesh import NAMED, Mesh, combine, edge
from cgkit.algorithms.surface.tetrahedra import TETRAHEDRA, marching_tetrahedra
from cgkit.check.compare import check
from cgkit.commands.cli import cli
from cgkit.core import registry
from cgkit.core.exact import NumberStyle
from cgkit.core.trace import Trace
from cgkit.views import render
from tests.cliutil import assert_one_line_error

HALF = Fraction(1, 2)
coord = st.fractions(min_value=-4, max_value=4, max_denominator=4)
point3 = st.tuples(coord, coord, coord)


def torus(n: int, m: int, heights: list[tuple[Fraction, Fraction, Fraction]]) -> Mesh:
    """An n × m quad grid wrapped both ways: every vertex has valence 4 (a regular mesh)."""
    vertices = tuple((i + heights[j * n + i][0], j + heights[j * n + i][1], heights[j * n + i][2])
                     for j in range(m) for i in range(n))
    faces = tuple((j * n + i, j * n + (i + 1) % n, ((j + 1) % m) * n + (i + 1) % n,
                   ((j + 1) % m) * n + i) for j in range(m) for i in range(n))
    return Mesh(vertices, faces)


@st.composite
def tori(draw: st.DrawFn) -> tuple[int, int, Mesh]:
    n, m = draw(st.integers(3, 4)), draw(st.integers(3, 4))
    return n, m, torus(n, m, draw(st.lists(point3, min_size=n * m, max_size=n * m)))


def _weighted(terms: list[tuple[int, tuple[Fraction, ...]]], den: int) -> tuple[Fraction, ...]:
    return tuple(sum(Fraction(w) * p[c] for w, p in terms) / den for c in range(3))


# -- Catmull–Clark ---------------------------------------------------------------------------

@settings(max_examples=25)
@given(tori())
def test_regular_mesh_follows_the_bicubic_bspline_masks(case: tuple[int, int, Mesh]) -> None:
    # Second method: on a valence-4 mesh Catmull–Clark is uniform bicubic B-spline refinement,
    # vertex mask [1 6 1; 6 36 6; 1 6 1]/64 and edge mask [1 1; 6 6; 1 1]/16.
    n, m, mesh = case
    t = catmull_clark(mesh)
    v = mesh.vertices

    def at(i: int, j: int) -> tuple[Fraction, ...]:
        return tuple(Fraction(c) for c in v[(j % m) * n + i % n])

    for j in range(m):
        for i in range(n):
            mask = [(36, at(i, j))] + [(6, at(i + di, j + dj)) for di, dj in
                                       ((1, 0), (-1, 0), (0, 1), (0, -1))]
            mask += [(1, at(i + di, j + dj)) for di in (-1, 1) for dj in (-1, 1)]
            assert t.result["vertex_points"][j * n + i] == _weighted(mask, 64)
            e = edge(j * n + i, j * n + (i + 1) % n)
            edge_mask = [(6, at(i, j)), (6, at(i + 1, j))] + [
                (1, at(i + di, j + dj)) for di in (0, 1) for dj in (-1, 1)]
            assert t.result["edge_points"][mesh.edges.index(e)] == _weighted(edge_mask, 16)


@pytest.mark.parametrize("name", list(NAMED))
def test_counts_and_euler_characteristic(name: str) -> None:
    mesh = NAMED[name]
    t = catmull_clark(name)
    nv, ne, nf = len(mesh.vertices), len(mesh.edges), len(mesh.faces)
    assert t.result["new_counts"]["V"] == nv + ne + nf == len(t.result["vertices"])
    assert t.result["new_counts"]["F"] == len(t.result["faces"])
    new_edges = Counter(edge(f[i - 1], f[i]) for f in t.result["faces"] for i in range(4))
    assert len(new_edges) == t.result["new_counts"]["E"]
    assert t.constant("chi'") == t.constant("chi") == nv - ne + nf
    # The new mesh is still manifold; each open edge is split in two open edges.
    assert max(new_edges.values()) <= 2
    assert sum(c == 1 for c in new_edges.values()) == 2 * t.result["boundary_edges"]


def test_cube_corner_moves_to_five_ninths() -> None:
    points = catmull_clark("cube").result["vertex_points"]
    assert {abs(c) for p in points for c in p} == {Fraction(5, 9)}


@settings(max_examples=20)
@given(st.sampled_from(list(NAMED)), point3)
def test_translating_the_mesh_translates_every_new_point(name: str,
                                                         shift: tuple[Fraction, ...]) -> None:
    mesh = NAMED[name]
    moved = Mesh(tuple(tuple(c + d for c, d in zip(p, shift, strict=True))
                       for p in mesh.vertices), mesh.faces)
    before, after = catmull_clark(mesh), catmull_clark(moved)
    for p, q in zip(before.result["vertices"], after.result["vertices"], strict=True):
        assert tuple(b - a for a, b in zip(p, q, strict=True)) == shift


def test_new_faces_keep_the_orientation() -> None:
    # A consistently oriented closed mesh stays so: every directed edge occurs once.
    for name in ("cube", "tetrahedron", "pyramid"):
        faces = catmull_clark(name).result["faces"]
        directed = Counter((f[i - 1], f[i]) for f in faces for i in range(4))
        assert max(directed.values()) == 1 and all((b, a) in directed for a, b in directed)


def test_a_trace_reruns_from_its_params() -> None:
    for t in (catmull_clark("v 0,0 2,0 2,2 0,2; f 0,1,2,3"),
              metaball((1, 0), blobs=("0,0:d=2", "2,0:d=2:b=1/2"), falloff="wyvill"),
              marching_squares("1,2; 3,4", iso=Fraction(5, 2))):
        again = registry.get(t.topic, t.algorithm).run(**t.params)
        assert again.rows() == t.rows() and again.result == t.result


# -- metaballs -------------------------------------------------------------------------------

positive = st.fractions(min_value=Fraction(1, 4), max_value=4, max_denominator=6)


@given(positive, positive)
def test_wyvill_is_half_at_half_the_radius(d: Fraction, b: Fraction) -> None:
    assert contribution(Blob((0, 0), s=b, r=d), (d / 2) ** 2, "wyvill")[2] == b / 2


@given(positive, positive, st.sampled_from(["wyvill", "quadratic", "nishimura"]))
def test_bounded_falloffs_are_b_at_the_centre_and_zero_from_d_on(
        d: Fraction, b: Fraction, falloff: str) -> None:
    blob = Blob((0, 0), s=b, r=d)
    assert contribution(blob, Fraction(0), falloff)[2] == b
    assert contribution(blob, d * d, falloff)[2] == 0
    assert contribution(blob, 4 * d * d, falloff)[2] == 0


@given(positive, positive)
def test_nishimura_pieces_meet_at_a_third_of_the_radius(d: Fraction, b: Fraction) -> None:
    blob = Blob((0, 0), s=b, r=d)
    inner = b * (1 - 3 * Fraction(1, 9))
    outer = Fraction(3, 2) * b * (1 - Fraction(1, 3)) ** 2
    assert contribution(blob, (d / 3) ** 2, "nishimura")[2] == inner == outer


@given(st.lists(st.tuples(st.integers(-3, 3), st.integers(-3, 3)), min_size=1, max_size=5),
       st.tuples(st.integers(-3, 3), st.integers(-3, 3)))
def test_blinn_field_is_the_sum_of_exponentials(centres: list[tuple[int, int]],
                                               at: tuple[int, int]) -> None:
    t = metaball(at, blobs=[Blob(c) for c in centres], falloff="blinn")
    expected = sum(math.exp(-((at[0] - x) ** 2 + (at[1] - y) ** 2)) for x, y in centres)
    assert t.result["field"] == pytest.approx(expected, rel=1e-12)
    assert t.result["inside"] == (expected > 0.5)


# -- marching squares ------------------------------------------------------------------------

grids = st.integers(2, 5).flatmap(lambda w: st.lists(
    st.lists(st.integers(0, 9), min_size=w, max_size=w), min_size=2, max_size=5))


@settings(max_examples=40)
@given(grids, st.integers(0, 8))
def test_crossings_are_skimage_find_contours_points(rows: list[list[int]], level: int) -> None:
    import numpy as np
    from skimage.measure import find_contours

    iso = Fraction(2 * level + 1, 2)  # never equal to a grid value: both tie rules agree
    text = "; ".join(",".join(map(str, r)) for r in reversed(rows))  # typed top row first
    ours = {(round(float(x), 9), round(float(y), 9))
            for x, y in marching_squares(text, iso=iso).result["crossings"]}
    theirs = {(round(float(c), 9), round(float(r), 9))  # skimage gives (row, col) = (y, x)
              for contour in find_contours(np.array(rows, dtype=float), float(iso))
              for r, c in contour}
    assert ours == theirs


@given(grids, st.integers(0, 9))
def test_each_crossing_interpolates_to_the_iso_value(rows: list[list[int]], iso: int) -> None:
    t = marching_squares("; ".join(",".join(map(str, r)) for r in rows), iso=iso)
    for row in next(tb for tb in t.tables if tb.key == "crossings").rows:
        (x0, y0), (x1, y1) = row["edge"]
        assert (x1 - x0, y1 - y0) in ((1, 0), (0, 1))  # walked in +x or +y
        assert 0 <= row["t"] <= 1 and row["v0"] + row["t"] * (row["v1"] - row["v0"]) == iso
    for s in t.steps:
        assert s.case == sum(8 >> i for i, v in enumerate(s.corners) if v >= iso)
        assert len(s.segments) == (2 if s.case in (5, 10) else 0 if s.case in (0, 15) else 1)


# -- checking and bad input ------------------------------------------------------------------

@pytest.mark.parametrize("words", [
    ["surface", "catmull-clark", "open-box"],
    ["surface", "metaball", "1,1", "--blobs", "0,0:d=2", "3,1:d=3:b=2", "--falloff",
     "quadratic"],
    ["surface", "marching", "1,2,3; 0,5,6; 5,0,1", "--iso", "2"],
    ["surface", "marching-cubes", "2,3,4; 0,1,2 | 6,7,8; 4,5,6", "--iso", "5/2"],
    ["surface", "marching-tetrahedra", "2,3; 0,1 | 6,7; 4,5", "--iso", "5/2"],
])
def test_own_csv_scores_full_marks_and_a_slip_is_pointed_at(words: list[str],
                                                            tmp_path: Path) -> None:
    from cgkit.commands.algorithm import run_problem

    alg, trace, _ = run_problem(words)
    text = render(trace, "csv", NumberStyle())
    assert check(alg, trace, text, fmt="csv").score == 1
    rows = list(csv.reader(io.StringIO(text)))
    column = next(i for i, h in enumerate(rows[0]) if h in ("n", "r2", "case"))
    rows[2][column] = str(int(rows[2][column]) + 1)  # one slip in the row k = 1
    path = tmp_path / "mine.csv"
    with path.open("w", newline="", encoding="utf-8") as f:
        csv.writer(f).writerows(rows)
    report = check(alg, trace, path)
    assert report.score < 1 and report.first_error is not None
    assert report.first_error.k == 1 and report.first_error.column == rows[0][column]
    assert report.counts()["wrong"] == 1


@pytest.mark.parametrize("args, names", [
    (["surface", "catmull-clark", "sphere"], "MESH"),
    (["surface", "catmull-clark", "v 0,0 1,0 0,1; f 0,1,7"], "MESH"),
    (["surface", "catmull-clark", "v 0,0,0 1,0,0 0,1,0 0,0,1 1,1,1; f 0,1,2 0,1,3 0,1,4"],
     "3 faces"),
    (["surface", "catmull-clark", "v 0,0 1,0 0,1 1,1; f 0,1,2"], "v3 is on no face"),
    (["surface", "catmull-clark", "v 0,0 1,0 0,1 2,0 2,1; f 0,1,2 1,3,4"], "boundary vertex"),
    (["surface", "catmull-clark", "v 0,0 1,0 1,1; f 0,1,1"], "repeat no vertex"),
    (["surface", "catmull-clark", "v " + " ".join(f"{i},0" for i in range(65)) + "; f 0,1,2"],
     "MESH"),
    (["surface", "metaball", "1,0", "--blobs", "0,0,0"], "--blobs"),
    (["surface", "metaball", "1,0", "--blobs", "0,0:d=-1"], "--blobs"),
    (["surface", "metaball", "1,0", "--blobs", "0,0:q=1"], "--blobs"),
    (["surface", "metaball", "1,0", "--blobs", "0,0", "--falloff", "gauss"], "--falloff"),
    (["surface", "metaball", "1,0"], "--blobs"),
    (["surface", "marching", "1,2; 3", "--iso", "1"], "VALUES"),
    (["surface", "marching", "1,2; 3,4"], "--iso"),
    (["surface", "marching", "; ".join(["1,2"] * 21), "--iso", "1"], "VALUES"),
    (["surface", "marching", "1,1,1; 1,9,1; 1,1,1", "--iso", "5", "--max-steps", "3"],
     "--max-steps"),
    (["surface", "marching-cubes", "1,2; 3,4", "--iso", "1"], "VALUES"),  # one layer: no cell
    (["surface", "marching-cubes", "1,2; 3,4 | 1,2,3; 4,5,6", "--iso", "1"], "VALUES"),
    (["surface", "marching-cubes", "1,2; 3,4 | 1,2; x,4", "--iso", "1"], "VALUES"),
    (["surface", "marching-cubes", " | ".join(["1,2; 3,4"] * 7), "--iso", "1"], "VALUES"),
    (["surface", "marching-cubes", "; ".join(["1,2"] * 7) + " | " + "; ".join(["1,2"] * 7),
      "--iso", "1"], "VALUES"),
    (["surface", "marching-cubes", "1,2; 3,4 | 5,6; 7,8"], "--iso"),
    (["surface", "marching-tetrahedra", "1,2; 3,4 | 5,6; 7,8", "--iso", "x"], "--iso"),
    (["surface", "marching-tetrahedra", "1,2; 3,4 | 5,6; 7,8", "--iso", "4", "--max-steps", "5"],
     "--max-steps"),
])
def test_bad_input_is_one_line_naming_the_argument(args: list[str], names: str,
                                                   runner: CliRunner) -> None:
    assert_one_line_error(runner, args, names)


def test_pictures_draw(tmp_path: Path, runner: CliRunner) -> None:
    for args in (["surface", "catmull-clark", "open-box"],
                 ["surface", "metaball", "1,0", "--blobs", "0,0:d=2", "2,0:d=2", "--falloff",
                  "wyvill"],
                 ["surface", "marching", "1,1,1; 1,9,1; 1,1,1", "--iso", "5"],
                 ["surface", "marching-cubes", "0,0; 12,0 | 0,9; 0,0", "--iso", "3"],
                 ["surface", "marching-tetrahedra", "2,3; 0,1 | 6,7; 4,5", "--iso", "5/2"]):
        out = tmp_path / f"{args[1]}.png"
        assert runner.invoke(cli, [*args, "--plot", str(out)]).exit_code == 0
        assert out.read_bytes()[:4] == b"\x89PNG"


# -- marching cubes and tetrahedra -----------------------------------------------------------

Volume3 = list[list[list[int]]]

volumes = st.tuples(st.integers(2, 4), st.integers(2, 3), st.integers(2, 3)).flatmap(
    lambda n: st.lists(st.lists(st.lists(st.integers(0, 9), min_size=n[0], max_size=n[0]),
                                min_size=n[1], max_size=n[1]), min_size=n[2], max_size=n[2]))


def word(volume: Volume3) -> str:
    """``volume[z][y][x]`` typed as the grammar reads it: layers from z = 0, rows top down."""
    return " | ".join("; ".join(",".join(map(str, row)) for row in reversed(layer))
                      for layer in volume)


def crossings_table(t: Trace) -> tuple[Mapping[str, Any], ...]:
    return next(tb for tb in t.tables if tb.key == "crossings").rows


def _close(ours: list[tuple[float, ...]], theirs: object) -> tuple[list[bool], list[bool]]:
    """Which of our points have one of theirs within 1e-5, and which of theirs one of ours."""
    import numpy as np

    d = np.abs(np.array(ours)[:, None, :] - np.asarray(theirs)[None, :, :]).max(axis=2)
    return list(d.min(axis=1) < 1e-5), list(d.min(axis=0) < 1e-5)


@settings(max_examples=40)
@given(volumes, st.integers(0, 8))
def test_cube_crossings_are_skimage_marching_cubes_vertices(volume: Volume3, level: int) -> None:
    import numpy as np
    from skimage.measure import marching_cubes as skimage_mc

    values = [v for layer in volume for row in layer for v in row]
    iso = Fraction(2 * level + 1, 2)  # never a grid value: both libraries' tie rules agree
    if not min(values) < iso < max(values):
        return  # skimage refuses a level outside the data
    crossings = marching_cubes(word(volume), iso=iso).result["crossings"]
    ours = [tuple(float(c) for c in p) for p in crossings]
    array = np.array(volume, dtype=float)  # indexed [z][y][x]: skimage's vertices are (z, y, x)
    lorensen = skimage_mc(array, float(iso), method="lorensen")[0][:, ::-1]
    mine, theirs = _close(ours, lorensen)
    assert all(mine) and all(theirs) and len(ours) == len(lorensen)
    # Lewiner's table (skimage's default) adds a vertex inside some ambiguous cells; every
    # vertex it puts on a grid edge is one of ours.
    lewiner = skimage_mc(array, float(iso))[0][:, ::-1]
    mine, theirs = _close(ours, lewiner)
    assert all(mine)
    for p, found in zip(lewiner, theirs, strict=True):
        assert found or sum(abs(c - round(c)) > 1e-5 for c in p) >= 2


@given(volumes, st.integers(0, 9))
def test_cube_cases_and_crossings_follow_the_definitions(volume: Volume3, iso: int) -> None:
    t = marching_cubes(word(volume), iso=iso)
    for row in crossings_table(t):
        (p0, p1), v0, v1, tt = row["edge"], row["v0"], row["v1"], row["t"]
        assert sorted(b - a for a, b in zip(p0, p1, strict=True)) == [0, 0, 1]  # +x, +y or +z
        assert 0 <= tt <= 1 and v0 + tt * (v1 - v0) == iso
        assert row["point"] == tuple(a + tt * (b - a) for a, b in zip(p0, p1, strict=True))
    for s in t.steps:
        assert tuple(volume[s.cell[2] + dz][s.cell[1] + dy][s.cell[0] + dx]
                     for dx, dy, dz in CORNERS) == s.corners
        inside = [v >= iso for v in s.corners]
        assert s.case == int(s.bits, 2) == sum(2 ** c for c in range(8) if inside[c])
        crossed = [e for e, (a, b) in enumerate(EDGES) if inside[a] != inside[b]]
        assert (s.edges or "").split() == [str(e) for e in crossed]
        assert len(s.points) == len(crossed)


# Paul Bourke's edgeTable[0..15] (his index sets bit c when v_c < iso): the crossed edges.
BOURKE_EDGE_TABLE = (0x0, 0x109, 0x203, 0x30A, 0x406, 0x50F, 0x605, 0x70C,
                     0x80C, 0x905, 0xA0F, 0xB06, 0xC0A, 0xD03, 0xE09, 0xF00)


@pytest.mark.parametrize("index", range(16))
def test_crossed_edges_are_bourkes_edge_table(index: int) -> None:
    v = [0 if index >> c & 1 else 1 for c in range(8)]  # corner c is below iso in Bourke's bit
    layers = [f"{v[3]},{v[2]}; {v[0]},{v[1]}", f"{v[7]},{v[6]}; {v[4]},{v[5]}"]  # top row first
    s = marching_cubes(" | ".join(layers), iso=Fraction(1, 2)).steps[0]
    assert s.case == 255 - index
    assert sum(1 << int(e) for e in (s.edges or "").split()) == BOURKE_EDGE_TABLE[index]


@given(volumes, st.integers(0, 8))
def test_negating_the_field_complements_the_case(volume: Volume3, level: int) -> None:
    iso = Fraction(2 * level + 1, 2)
    t = marching_cubes(word(volume), iso=iso)
    negated = [[[-v for v in row] for row in layer] for layer in volume]
    u = marching_cubes(word(negated), iso=-iso)
    assert [255 - c for c in t.result["cases"]] == u.result["cases"]
    assert t.result["crossings"] == u.result["crossings"]


small = st.integers(-3, 3)


@settings(max_examples=40)
@given(st.tuples(small, small, small, small), st.tuples(st.integers(2, 3), st.integers(2, 3),
                                                        st.integers(2, 3)),
       st.fractions(min_value=-6, max_value=6, max_denominator=4))
def test_tetrahedra_are_exact_on_a_linear_field(coef: tuple[int, int, int, int],
                                                size: tuple[int, int, int],
                                                iso: Fraction) -> None:
    # Second method: linear interpolation of a linear field is exact, so every crossing and every
    # triangle vertex lies on the plane f = iso, whatever segment (edge or diagonal) it is on.
    a, b, c, d = coef

    def f(p: tuple[Fraction, ...]) -> Fraction:
        return a * p[0] + b * p[1] + c * p[2] + d

    nx, ny, nz = size
    volume = [[[a * x + b * y + c * z + d for x in range(nx)] for y in range(ny)]
              for z in range(nz)]
    t = marching_tetrahedra(word(volume), iso=iso)
    assert all(f(p) == iso for p in t.result["crossings"])
    assert all(f(p) == iso for tri in t.result["triangles"] for p in tri)
    assert all(f(p) == iso for p in marching_cubes(word(volume), iso=iso).result["crossings"])
    for s in t.steps:
        inside = sum(v >= iso for v in s.values)
        assert s.triangles == {0: 0, 1: 1, 2: 2, 3: 1, 4: 0}[inside]
        assert s.case == int(s.bits, 2)


@given(volumes, st.integers(0, 9))
def test_tetrahedra_share_the_cube_crossings_on_cell_edges(volume: Volume3, iso: int) -> None:
    t = marching_tetrahedra(word(volume), iso=iso)
    on_edges = {row["point"] for row in crossings_table(t) if row["kind"] == "cell edge"}
    assert on_edges == set(marching_cubes(word(volume), iso=iso).result["crossings"])
    for row in crossings_table(t):
        (p0, p1), v0, v1, tt = row["edge"], row["v0"], row["v1"], row["t"]
        steps = [b - a for a, b in zip(p0, p1, strict=True)]
        assert set(steps) <= {0, 1} and 0 <= tt <= 1 and v0 + tt * (v1 - v0) == iso
    for s in t.steps:
        tet = TETRAHEDRA[s.tet]
        assert s.corners == " ".join(map(str, tet))
        assert s.values == tuple(volume[s.cell[2] + CORNERS[c][2]][s.cell[1] + CORNERS[c][1]]
                                 [s.cell[0] + CORNERS[c][0]] for c in tet)


def test_the_six_tetrahedra_fill_the_cube() -> None:
    # A point of the cube with three different coordinates lies inside exactly one tetrahedron
    # (barycentric coordinates by Cramer's rule, all positive): no gaps, no overlaps.
    def det(m: list[tuple[Fraction, ...]]) -> Fraction:
        (a, b, c), (d, e, f), (g, h, i) = m
        return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)

    def inside(tet: tuple[int, int, int, int], p: tuple[Fraction, ...]) -> bool:
        o, *rest = (tuple(map(Fraction, CORNERS[c])) for c in tet)
        m = [tuple(q[k] - o[k] for q in rest) for k in range(3)]  # columns: the edges from o
        rhs = tuple(p[k] - o[k] for k in range(3))
        whole = det(m)
        weights = [det([tuple(rhs[k] if j == col else m[k][j] for j in range(3))
                        for k in range(3)]) / whole for col in range(3)]
        return all(w > 0 for w in weights) and sum(weights) < 1

    grid = [Fraction(n, 7) for n in range(1, 7)]
    for p in ((x, y, z) for x in grid for y in grid for z in grid):
        if len(set(p)) == 3:
            assert sum(inside(t, p) for t in TETRAHEDRA) == 1, p


def test_marching_3d_traces_rerun_from_their_params() -> None:
    for t in (marching_cubes("2,3,4; 0,1,2 | 6,7,8; 4,5,6", iso=Fraction(5, 2)),
              marching_tetrahedra("3,0; 9,1 | 0,0; 0,0", iso=4)):
        again = registry.get(t.topic, t.algorithm).run(**t.params)
        assert again.rows() == t.rows() and again.result == t.result


# -- the grammar: grids read as printed, the iso-value named --iso ---------------------------

def test_a_grid_is_typed_top_row_first() -> None:
    """'1,2; 3,4' prints as it is typed: 1, 2 on top (y = 1), 3, 4 at the bottom (y = 0)."""
    t = marching_squares("1,2; 3,4", iso=Fraction(5, 2))
    assert t.steps[0].corners == (1, 2, 4, 3)  # tl, tr, br, bl
    grid = next(tb for tb in t.tables if tb.key == "grid").rows
    assert [(r["y"], r["x0"], r["x1"]) for r in grid] == [(1, 1, 2), (0, 3, 4)]
    assert t.params["values"] == "1,2; 3,4"  # spelled back as typed
    cubes = marching_cubes("3,0; 9,1 | 0,0; 0,0", iso=4)  # layer z = 0: 9 at (0, 0, 0)
    assert cubes.steps[0].corners == (9, 1, 0, 3, 0, 0, 0, 0)


def test_entries_may_be_separated_by_spaces() -> None:
    assert (marching_squares("1 2; 3 4", iso=2).rows()
            == marching_squares("1,2; 3,4", iso=2).rows())


def test_threshold_is_the_older_spelling_of_iso(runner: CliRunner) -> None:
    import json

    words = ["surface", "metaball", "1,1", "--blobs", "0,0:d=2", "3,1:d=3:b=2",
             "--falloff", "quadratic"]
    new = json.loads(runner.invoke(cli, [*words, "--iso", "1", "-f", "json"]).stdout)
    old = json.loads(runner.invoke(cli, [*words, "--threshold", "1", "-f", "json"]).stdout)
    assert new == old and new["params"]["iso"] == 1 and new["result"]["verdict"] == "outside"
    assert_one_line_error(runner, [*words, "--iso", "1", "--threshold", "1"], "--threshold")


# -- method marks: the step functions carry a slip forward -----------------------------------

def _method(words: list[str], row: int, written: dict[str, Any]) -> dict[str, Any]:
    from cgkit.check.method import method_values
    from cgkit.commands.algorithm import run_problem

    alg, trace, _ = run_problem(words)
    rows = trace.rows()
    return method_values(alg, trace, rows[row - 1] if row else None, row,
                         {**rows[row], **written})


def test_a_wrong_bit_carries_into_the_case_and_the_edges() -> None:
    # Cell (1, 1) of the bump is 0001 (only its bottom-left corner, the 9, is inside); a
    # student who wrote 0011 gets the case 3 and the edges right top of their own bits.
    got = _method(["surface", "marching", "1,1,1; 1,9,1; 1,1,1", "--iso", "5"], 3,
                  {"bits": "0011"})
    assert got["bits"] == "0001" and got["case"] == 3
    assert got["edges"] == "right left"


def test_a_wrong_contribution_carries_into_the_sums() -> None:
    words = ["surface", "metaball", "1,0", "--blobs", "0,0:d=2", "2,0:d=2", "--falloff",
             "wyvill"]
    first = _method(words, 0, {"field": Fraction(3, 4)})
    assert first["field"] == HALF and first["total"] == Fraction(3, 4)  # their own f₀
    second = _method(words, 1, {})  # from the reference's row 0: 1/2 + 1/2
    assert second["total"] == 1
    from cgkit.check.method import method_values
    from cgkit.commands.algorithm import run_problem

    alg, trace, _ = run_problem(words)
    rows = trace.rows()
    carried = method_values(alg, trace, {**rows[0], "total": Fraction(3, 4)}, 1, rows[1])
    assert carried["total"] == Fraction(3, 4) + HALF  # from the student's own running sum


def test_a_vertex_point_follows_the_students_own_valence_and_means() -> None:
    # The cube's v6 = (1, 1, 1): n = 3, F = R·½ … P′ = (F + 2R + (n − 3)P)/n = 5/9 each way.
    words = ["surface", "catmull-clark", "cube"]
    from cgkit.commands.algorithm import run_problem

    _, trace, _ = run_problem(words)
    row = next(i for i, r in enumerate(trace.rows()) if r["element"] == "v6")
    third = Fraction(1, 3)
    got = _method(words, row, {"mid_mean": (third, third, third)})
    # (F + 2R)/3 with F = (1/3, 1/3, 1/3) and their R = (1/3, 1/3, 1/3): 1/3 each way.
    assert got["point"] == (third, third, third)
    assert got["mid_mean"] == (Fraction(2, 3),) * 3


# -- real coordinates: a corner and a spacing ------------------------------------------------
spacing_values = st.fractions(min_value=Fraction(1, 4), max_value=6, max_denominator=4)


@given(grids, st.integers(0, 9), st.tuples(coord, coord),
       st.tuples(spacing_values, spacing_values))
def test_squares_on_real_coordinates_are_the_unit_grid_placed(
        rows: list[list[int]], iso: int, corner: tuple[Fraction, Fraction],
        spacing: tuple[Fraction, Fraction]) -> None:
    # A second method: work on the unit grid, then place each point at corner + p·spacing.
    text = "; ".join(",".join(map(str, r)) for r in rows)
    unit = marching_squares(text, iso=iso).result
    real = marching_squares(text, iso=iso, corner=corner, spacing=spacing).result

    def place(p: tuple[Any, ...]) -> tuple[Fraction, ...]:
        return tuple(c + s * x for c, s, x in zip(corner, spacing, p, strict=True))
    assert real["crossings"] == [place(p) for p in unit["crossings"]]
    assert real["segments"] == [(place(a), place(b)) for a, b in unit["segments"]]
    assert real["cases"] == unit["cases"]


@settings(max_examples=30)
@given(volumes, st.integers(0, 8), st.tuples(coord, coord, coord),
       st.tuples(spacing_values, spacing_values, spacing_values))
def test_cubes_on_real_coordinates_are_skimages_with_spacing(
        volume: Volume3, level: int, corner: tuple[Fraction, ...],
        spacing: tuple[Fraction, ...]) -> None:
    import numpy as np
    from skimage.measure import marching_cubes as skimage_mc

    values = [v for layer in volume for row in layer for v in row]
    iso = Fraction(2 * level + 1, 2)
    if not min(values) < iso < max(values):
        return
    ours = [tuple(float(c) for c in p) for p in marching_cubes(
        word(volume), iso=iso, corner=corner, spacing=spacing).result["crossings"]]
    # skimage scales its (z, y, x) vertices by spacing; the corner is a plain offset.
    verts = skimage_mc(np.array(volume, dtype=float), float(iso), method="lorensen",
                       spacing=tuple(float(s) for s in reversed(spacing)))[0][:, ::-1]
    theirs = verts + np.array([float(c) for c in corner])
    mine, found = _close(ours, theirs)
    assert all(mine) and all(found) and len(ours) == len(theirs)


@settings(max_examples=30)
@given(volumes, st.integers(0, 8), st.tuples(coord, coord, coord),
       st.tuples(spacing_values, spacing_values, spacing_values))
def test_tetrahedra_on_real_coordinates_are_the_unit_grid_placed(
        volume: Volume3, level: int, corner: tuple[Fraction, ...],
        spacing: tuple[Fraction, ...]) -> None:
    # A second method: the unit grid's crossings and triangles, each point then placed at
    # corner + p·spacing (an affine map keeps t along every edge and diagonal).
    iso = Fraction(2 * level + 1, 2)
    unit = marching_tetrahedra(word(volume), iso=iso).result
    real = marching_tetrahedra(word(volume), iso=iso, corner=corner, spacing=spacing).result

    def place(p: tuple[Any, ...]) -> tuple[Fraction, ...]:
        return tuple(c + s * x for c, s, x in zip(corner, spacing, p, strict=True))
    assert real["crossings"] == [place(p) for p in unit["crossings"]]
    assert real["triangles"] == [tuple(place(p) for p in f) for f in unit["triangles"]]
    assert real["cases"] == unit["cases"]


def test_a_cell_given_by_its_corner_and_edges() -> None:
    # The corner (6, 5), edges 5 × 3: bottom t = 3/4 → x = 6 + 15/4; top t = 1/6 → x = 6 + 5/6.
    t = marching_squares("2,8; 0,4", iso=3, corner=(6, 5), spacing=(5, 3))
    assert t.result["segments"] == [((Fraction(39, 4), 5), (Fraction(41, 6), 8))]
    assert t.params["corner"] == (6, 5) and t.params["spacing"] == (5, 3)
    assert marching_squares(**t.params).rows() == t.rows()
    # One spacing for every axis, spelt --edge as questions say "edge 2".
    same = marching_squares("2,8; 0,4", iso=3, corner=(6, 5), spacing=(5,))
    assert same.params["spacing"] == (5, 5)
    # The unit grid records nothing new: older traces and goldens stay as they were.
    assert "corner" not in marching_squares("2,8; 0,4", iso=3).params


@pytest.mark.parametrize("args, name", [
    (["surface", "marching", "2,8; 0,4", "--iso", "3", "--spacing", "0"], "--spacing"),
    (["surface", "marching", "2,8; 0,4", "--iso", "3", "--spacing", "1,2,3"], "--spacing"),
    (["surface", "marching-cubes", "3,0; 9,1 | 0,0; 0,0", "--iso", "4", "--spacing", "1,-2,3"],
     "--spacing"),
    (["surface", "marching-cubes", "3,0; 9,1 | 0,0; 0,0", "--iso", "4", "--corner", "1,2"],
     "--corner"),
    (["surface", "marching-tetrahedra", "3,0; 9,1 | 0,0; 0,0", "--iso", "4", "--spacing",
      "0,1,1"], "--spacing"),
    (["surface", "marching-tetrahedra", "3,0; 9,1 | 0,0; 0,0", "--iso", "4", "--corner",
      "1,2"], "--corner"),
])
def test_a_bad_placement_names_its_option(args: list[str], name: str, runner: CliRunner) -> None:
    assert_one_line_error(runner, args, name)


def test_edge_is_spacing(runner: CliRunner) -> None:
    a, b = (runner.invoke(cli, ["surface", "marching", "2,8; 0,4", "--iso", "3", "--corner", "6,5",
                                opt, "5,3", "-f", "json"]) for opt in ("--spacing", "--edge"))
    assert a.exit_code == b.exit_code == 0 and a.stdout == b.stdout


# -- the plane equation of a polygon ----------------------------------------------------------
def test_plane_of_three_vertices_by_hand() -> None:
    # x + y + z − 1 = 0 through the unit points; the origin gives −1 (inside).
    t = registry.get("surface", "plane").run(polygon="1,0,0 0,1,0 0,0,1", points="0,0,0 1,1,1")
    assert t.result["plane"] == (1, 1, 1, -1)
    assert t.result["values"] == [-1, 2]
    assert t.result["sides"] == ["inside (behind)", "outside (in front)"]
    assert any("x + y + z − 1 = 0" in n for n in t.notes)


@given(point3, point3, point3)
def test_plane_is_the_cross_product_and_holds_every_vertex(a: Any, b: Any, c: Any) -> None:
    # A second method: N = (V2 − V1) × (V3 − V1) by numpy, D = −N·V1.
    import numpy as np

    n = np.cross(np.array(b, dtype=object) - a, np.array(c, dtype=object) - a)
    if not any(n):
        return
    t = registry.get("surface", "plane").run(polygon=(a, b, c))
    assert t.result["normal"] == tuple(n) and t.result["plane"][3] == -sum(n * np.array(a))
    assert t.result["planar"]


def test_a_non_planar_polygon_is_an_answer_not_an_error() -> None:
    t = registry.get("surface", "plane").run(polygon="0,0,0 2,0,0 2,2,0 0,2,1")
    assert t.result["plane"] == (0, 0, 4, 0) and not t.result["planar"]
    assert any("vertex 4 is off the plane" in n for n in t.notes)


def test_collinear_vertices_give_no_plane(runner: CliRunner) -> None:
    assert_one_line_error(runner, ["surface", "plane", "0,0,0 1,1,1 2,2,2"], "POLYGON")


# -- polygon tables ---------------------------------------------------------------------------
def test_tables_built_from_the_polygons_of_a_closed_mesh_are_consistent() -> None:
    # A second method: the cube's own faces (mesh.NAMED), numbered from 1; a closed
    # polyhedron's tables pass every check, with E = 12 edges each in two polygons.
    cube = NAMED["cube"]
    faces = "; ".join(",".join(str(v + 1) for v in f) for f in cube.faces)
    verts = " ".join(",".join(map(str, v)) for v in cube.vertices)
    t = registry.get("surface", "tables").run(vertices=verts, faces=faces)
    assert t.result["consistent"] and len(t.result["edges"]) == 12
    assert all(len(p) == 2 for p in t.result["polygons_of_edges"])


def test_a_lone_polygon_shares_no_edge() -> None:
    lone = registry.get("surface", "tables").run(vertices="0,0,0 1,0,0 0,1,0", faces="1,2,3")
    assert [r.holds for r in lone.steps] == ["yes", "yes", "yes", "no"]
    assert lone.steps[3].failing == "S1"


@pytest.mark.parametrize("args, name", [
    (["surface", "tables", "0,0,0 1,0,0", "--faces", "1,2,3"], "--faces"),
    (["surface", "tables", "0,0,0 1,0,0 0,1,0", "--edges", "1,2"], "--surfaces"),
    (["surface", "tables", "0,0,0 1,0,0 0,1,0", "--edges", "1,1", "--surfaces", "1"], "--edges"),
    (["surface", "tables", "0,0,0 1,0,0 0,1,0", "--edges", "1,2", "--surfaces", "2"],
     "--surfaces"),
    (["surface", "tables", "0,0,0 1,0,0 0,1,0"], "--edges"),
])
def test_bad_tables_name_their_option(args: list[str], name: str, runner: CliRunner) -> None:
    assert_one_line_error(runner, args, name)


rationals = st.fractions(min_value=-8, max_value=8, max_denominator=12)


@given(st.lists(st.tuples(rationals, st.tuples(rationals, rationals, rationals)), min_size=1,
                max_size=6))
def test_combine_over_one_denominator_is_the_sum_of_fraction_products(
        terms: list[tuple[Fraction, tuple[Fraction, Fraction, Fraction]]]) -> None:
    # The integer path of combine against the plain sum, value and type (int when whole).
    given = [(int(w) if w.denominator == 1 else w, p) for w, p in terms]
    expected = [sum((w * p[c] for w, p in terms), Fraction(0)) for c in range(3)]
    got = combine(given)
    assert list(got) == expected
    assert [type(v) for v in got] == [int if v.denominator == 1 else Fraction
                                      for v in expected]
