"""Visible-surface detection and ray casting: second methods, peers, properties, bad input.

Second methods: the incremental depths equal the plane equation at every
pixel; the depth buffer does not depend on the drawing order (the frame
buffer only at equal depths); the back-face verdict is the sign of the
projected signed area; Warnock's frame buffer equals the nearest surface at
every pixel centre found by brute force; a ray–sphere hit lies on the sphere
and its roots are numpy's; the exact overlap area of two projections is
shapely's, and the overlap test by signs alone agrees with it.
"""

from __future__ import annotations

import json
import math
from fractions import Fraction
from pathlib import Path
from typing import Any

import pytest
from click.testing import CliRunner
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from cgkit.algorithms.ray.plane import ray_plane
from cgkit.algorithms.ray.raycast import ray_sphere
from cgkit.algorithms.visible.backface import backface
from cgkit.algorithms.visible.subdivision import subdivide
from cgkit.algorithms.visible.zbuffer import depth_at, zbuffer
from cgkit.commands.cli import cli
from cgkit.core.conventions import HB
from cgkit.core.errors import ParamError
from cgkit.maths.overlap import overlap_area, overlaps
from cgkit.maths.polygons import locate, signed_area
from cgkit.maths.space import Polygon3, plane_of
from tests.cliutil import assert_one_line_error
from tests.golden import examples

small = st.integers(min_value=0, max_value=6)
depth = st.integers(min_value=-6, max_value=6)
vertex = st.tuples(small, small, depth)


def _seen(poly: Polygon3) -> bool:
    """Not edge-on: the projection has area (C ≠ 0)."""
    return plane_of(poly)[2] != 0


triangles = st.tuples(vertex, vertex, vertex).filter(_seen)
SMALLER = HB.with_choices(nearer="smaller")


# -- z-buffer -----------------------------------------------------------------
@given(triangles, triangles)
def test_incremental_depth_equals_the_plane_equation_at_every_pixel(s1: Polygon3,
                                                                     s2: Polygon3) -> None:
    t = zbuffer([s1, s2])
    planes = dict(zip(("S1", "S2"), t.result["planes"], strict=True))
    assert t.steps
    for s in t.steps:
        assert s.z == depth_at(planes[s.surface], s.x, s.y)


@given(triangles, triangles)
def test_depth_buffer_is_independent_of_draw_order(s1: Polygon3, s2: Polygon3) -> None:
    a, b = zbuffer([s1, s2]), zbuffer([s2, s1])
    assert a.result["depth_buffer"] == b.result["depth_buffer"]
    rename = {"S1": "S2", "S2": "S1", "·": "·"}
    # The frame buffers agree, surfaces renamed, wherever the two depths differ.
    ties = {(s.x, s.y) for s in a.steps if s.surface == "S2" and s.z == s.stored}
    x0, _, _, y1 = a.result["bounds"]
    for r, (row_a, row_b) in enumerate(zip(a.result["frame_buffer"], b.result["frame_buffer"],
                                           strict=True)):
        for c, (fa, fb) in enumerate(zip(row_a, row_b, strict=True)):
            if (x0 + c, y1 - r) not in ties:
                assert fa == rename[fb]


@given(triangles)
def test_nearer_smaller_on_negated_depths_draws_the_same_frame(s1: Polygon3) -> None:
    flipped = tuple((x, y, -z) for x, y, z in s1)
    a = zbuffer([s1], depth0="empty")
    b = zbuffer([flipped], depth0="empty", convention=SMALLER)
    assert a.result["frame_buffer"] == b.result["frame_buffer"]


def test_pixels_are_the_closed_projection() -> None:
    t = zbuffer([((0, 0, 1), (4, 0, 1), (0, 4, 1))])
    assert {(s.x, s.y) for s in t.steps} == {(x, y) for x in range(5) for y in range(5)
                                             if x + y <= 4}


# -- back faces ----------------------------------------------------------------
@given(triangles)
def test_backface_verdict_is_the_sign_of_the_projected_area(poly: Polygon3) -> None:
    t = backface(poly)
    area = signed_area([v[:2] for v in poly])
    assert t.result["plane"][2] == 2 * area  # C is twice the projected signed area
    assert t.result["back_face"] == (area < 0)


# -- Warnock --------------------------------------------------------------------
def _nearest_at_centres(window: tuple[int, int, int, int],
                        surfaces: list[Polygon3]) -> list[list[str]]:
    x0, y0, x1, y1 = window
    rows = []
    for y in range(y1 - 1, y0 - 1, -1):
        row = []
        for x in range(x0, x1):
            c = (x + Fraction(1, 2), y + Fraction(1, 2))
            best: tuple[Fraction | int, int] | None = None
            for i, s in enumerate(surfaces):
                if locate(c, [v[:2] for v in s]) != "outside":
                    z = depth_at(plane_of(s), *c)
                    if best is None or z > best[0]:
                        best = (z, i)
            row.append("·" if best is None else f"S{best[1] + 1}")
        rows.append(row)
    return rows


@settings(max_examples=30)
@given(triangles, triangles)
def test_subdivision_frame_is_the_nearest_surface_at_every_pixel_centre(
        s1: Polygon3, s2: Polygon3) -> None:
    window = (0, 0, 4, 4)
    t = subdivide([s1, s2], window=window)
    assert t.result["frame_buffer"] == _nearest_at_centres(window, [s1, s2])


# -- ray casting -----------------------------------------------------------------
coord = st.integers(min_value=-5, max_value=5)
point3 = st.tuples(coord, coord, coord)


@given(point3, point3, point3, st.integers(min_value=1, max_value=5))
def test_ray_sphere_hit_lies_on_the_sphere_and_roots_are_numpys(
        p0: tuple[int, int, int], d: tuple[int, int, int], c: tuple[int, int, int],
        r: int) -> None:
    import numpy as np

    assume(d != (0, 0, 0))
    t = ray_sphere(p0, d, center=c, radius=r)
    res = t.result
    if res["discriminant"] < 0:
        assert not res["hit"]
        return
    roots = sorted(np.roots([res["a"], res["b"], res["c"]]).real)
    mine = [float(Fraction(v)) if not isinstance(v, str) else
            next(s.value for s in t.steps if s.exact == v) for v in res["roots"]]
    assert mine == pytest.approx(roots, abs=1e-6)
    positive = [v for v in roots if v > 1e-9]
    assert res["hit"] == bool(positive)
    if res["hit"]:
        assert res["t_decimal"] == pytest.approx(min(positive), abs=1e-6)
        if not isinstance(res["t"], str):  # exact: on the sphere exactly
            assert sum((Fraction(p) - q) ** 2 for p, q in zip(res["point"], c,
                                                               strict=True)) == r * r
        else:
            hit = [p0[i] + res["t_decimal"] * d[i] for i in range(3)]
            assert math.dist(hit, c) == pytest.approx(r)


@given(point3, point3, st.tuples(coord, coord, coord, coord))
def test_ray_plane_hit_lies_on_the_plane(p0: tuple[int, int, int], d: tuple[int, int, int],
                                         plane: tuple[int, int, int, int]) -> None:
    assume(d != (0, 0, 0) and plane[:3] != (0, 0, 0))
    res = ray_plane(p0, d, plane=plane).result
    if res["hit"]:
        assert res["t"] > 0
        assert sum(a * b for a, b in zip(plane, (*res["point"], 1), strict=True)) == 0


@given(point3, point3, point3, point3)
def test_ray_plane_by_a_point_and_a_normal_is_the_coefficient_form(
        p0: tuple[int, int, int], d: tuple[int, int, int], q: tuple[int, int, int],
        n: tuple[int, int, int]) -> None:
    # A second method: the same plane as A,B,C,D with D = −N·Q, worked by the older form.
    assume(d != (0, 0, 0) and n != (0, 0, 0))
    mine = ray_plane(p0, d, point=q, normal=n).result
    theirs = ray_plane(p0, d, plane=(*n, -sum(a * b for a, b in zip(n, q, strict=True)))).result
    assert {k: mine[k] for k in theirs} == theirs
    if mine["hit"]:  # the hit point satisfies N·(P − Q) = 0
        assert sum(a * (p - c) for a, p, c in zip(n, mine["point"], q, strict=True)) == 0


def test_ray_plane_by_a_point_and_a_normal_shows_both_forms() -> None:
    # x + y + z = 6 through Q = (1, 2, 3): N·(Q − P₀) = 6, N·d = 3, t = 2, D = −6.
    t = ray_plane((0, 0, 0), (1, 1, 1), point=(1, 2, 3), normal=(1, 1, 1))
    assert [s.symbol for s in t.steps] == ["D", "Q − P₀", "N·(Q − P₀)", "N·d", "t", "P"]
    assert t.result["plane"] == (1, 1, 1, -6) and t.result["point"] == (2, 2, 2)
    assert any("−(0 + (-6))/3 = 2, the same t" in n for n in t.notes)
    again = ray_plane(**t.params)
    assert again.rows() == t.rows()


@pytest.mark.parametrize("kwargs, name", [
    ({"point": (0, 0, 4)}, "--normal"), ({"normal": (0, 0, 1)}, "--point"), ({}, "--point"),
    ({"point": (0, 0, 4), "normal": (0, 0, 0)}, "--normal"),
    ({"plane": (0, 0, 1, -4), "point": (0, 0, 4), "normal": (0, 0, 1)}, "--plane"),
])
def test_ray_plane_needs_one_form_of_the_plane(kwargs: dict[str, Any], name: str) -> None:
    with pytest.raises(ParamError, match=name):
        ray_plane((0, 0, 0), (1, 0, 0), **kwargs)


# -- projections: peer check with shapely ----------------------------------------
@given(triangles, triangles)
def test_overlap_area_is_shapelys(s1: Polygon3, s2: Polygon3) -> None:
    from shapely.geometry import Polygon

    a, b = [v[:2] for v in s1], [v[:2] for v in s2]
    assert float(overlap_area(a, b)) == pytest.approx(Polygon(a).intersection(Polygon(b)).area,
                                                       abs=1e-9)


@given(triangles, st.tuples(small, small, st.integers(min_value=1, max_value=4),
                            st.integers(min_value=1, max_value=4)))
def test_overlaps_by_signs_is_a_non_zero_overlap_area(s1: Polygon3,
                                                      box: tuple[int, int, int, int]) -> None:
    # Area subdivision's disjoint test against a rectangular area: the separating-axis
    # answer is the clipped area's (and shapely's), touching edges and corners included.
    from shapely.geometry import Polygon

    x, y, w, h = box
    tri, area = [v[:2] for v in s1], [(x, y), (x + w, y), (x + w, y + h), (x, y + h)]
    shapely_area = Polygon(tri).intersection(Polygon(area)).area
    assert overlaps(tri, area) == (overlap_area(tri, area) != 0) == (shapely_area > 1e-9)
    assert overlaps(area, tri) == overlaps(tri, area)


# -- checking a hand-worked table ----------------------------------------------------
def test_own_csv_scores_full_marks_and_a_slip_is_pointed_at(runner: CliRunner,
                                                            tmp_path: Path) -> None:
    args = ["visible", "zbuffer", "0,0,0 4,0,2 0,4,1"]
    table = runner.invoke(cli, [*args, "-f", "csv"]).stdout
    good = tmp_path / "good.csv"
    good.write_text(table, encoding="utf-8")
    report = json.loads(runner.invoke(cli, [*args, "--check", str(good), "-f", "json"]).stdout)
    assert report["score_exact"] == 1 and report["first_error"] is None
    lines = table.splitlines()
    assert lines[3].split(",")[6] == "1.25"  # k = 2: z = 3/4 + 1/2
    lines[3] = lines[3].replace(",1.25,", ",1.5,")
    slip = tmp_path / "slip.csv"
    slip.write_text("\n".join(lines) + "\n", encoding="utf-8")
    report = json.loads(runner.invoke(cli, [*args, "--check", str(slip), "-f", "json"]).stdout)
    assert report["first_error"]["k"] == 2 and report["first_error"]["key"] == "z"
    assert report["counts"]["wrong"] == 1


# -- bad input ------------------------------------------------------------------------
@pytest.mark.parametrize("args, names", [
    (["visible", "backface", "0,0,0 1,1,1 2,2,2"], "POLYGON"),
    (["visible", "backface", "0,0,0 4,0,0 0,4,0 1,1,1"], "POLYGON"),
    (["visible", "backface", "0,0,0 4,0,0 0,4,0", "--view", "0,0,0"], "--view"),
    (["visible", "backface", "0,0 4,0 0,4"], "POLYGON"),
    (["visible", "zbuffer", "0,0,0 4,0,0 4,0,4"], "SURFACES (S1)"),
    (["visible", "zbuffer", "0,0,0 4,0,0 0,4,0", "0,0,0 4,0,0 4,0,4"], "SURFACES (S2)"),
    (["visible", "zbuffer", "--s1", "0,0,0 4,0,0 4,0,4"], "SURFACES (S1)"),
    (["visible", "zbuffer", "0,0,0 100,0,0 0,4,0"], "SURFACES"),
    (["visible", "zbuffer", "0,0,0 4,0,0 0,4,0", "--nearer", "closer"], "--nearer"),
    (["visible", "zbuffer", "0,0,0 4,0,0 0,4,0", "--depth0", "far"], "--depth0"),
    (["visible", "depthsort", "0,0,1 4,0,1 1,1,1 0,4,1", "0,0,2 4,0,2 0,4,2"], "FIRST"),
    (["visible", "subdivide", "0,0,1 4,0,1 0,4,1", "--window", "0,0,6,6"], "--window"),
    (["visible", "subdivide", "0,0,1 4,0,1 0,4,1", "--window", "0,0,64,64"], "--window"),
    (["ray", "plane", "0,0,0", "0,0,0", "--plane", "0,0,1,-4"], "D"),
    (["ray", "plane", "0,0,0", "0,0,1", "--plane", "0,0,0,-4"], "--plane"),
    (["ray", "sphere", "0,0,0", "1,0,0", "--center", "5,0,0", "--radius", "-2"], "--radius"),
])
def test_bad_input_is_one_line_naming_the_argument(args: list[str], names: str,
                                                   runner: CliRunner) -> None:
    assert_one_line_error(runner, args, names)


def test_reference_has_visible_and_ray_examples() -> None:
    assert len(examples("visible-")) >= 12 and len(examples("ray-")) >= 6


# -- older spellings ---------------------------------------------------------------------
@pytest.mark.parametrize("old, new", [
    (["zbuffer", "--s1", "0,0,2 4,0,2 0,4,2", "--s2", "1,1,1 4,1,4 1,4,4", "--nearer", "smaller"],
     ["zbuffer", "0,0,2 4,0,2 0,4,2", "1,1,1 4,1,4 1,4,4", "--nearer", "smaller"]),
    (["subdivide", "--window", "0,0,8,8", "--s1", "0,0,1 8,0,1 8,8,1 0,8,1",
      "--s2", "2,2,5 6,2,5 2,6,5"],
     ["subdivide", "0,0,1 8,0,1 8,8,1 0,8,1", "2,2,5 6,2,5 2,6,5", "--window", "0,0,8,8"]),
    (["scanline", "--s1", "0,0,1 6,0,1 6,4,1 0,4,1", "--s2", "1,1,3 4,1,3 1,3,3",
      "--s3", "3,1,0 5,1,4 5,3,4 3,3,0"],
     ["scanline", "0,0,1 6,0,1 6,4,1 0,4,1 | 1,1,3 4,1,3 1,3,3 | 3,1,0 5,1,4 5,3,4 3,3,0"]),
    (["abuffer", "--s1", "0,0,1 2,0,1 2,2,1 0,2,1", "--s2", "0,0,3 2,0,3 0,2,3",
      "--intensity", "1,1/2", "--opacity", "1,1/2", "--samples", "1"],
     ["abuffer", "0,0,1 2,0,1 2,2,1 0,2,1", "0,0,3 2,0,3 0,2,3", "--intensities", "1", "1/2",
      "--opacities", "1,1/2", "--subpixels", "1"]),
])
def test_older_spellings_trace_the_same_problem(old: list[str], new: list[str],
                                                runner: CliRunner) -> None:
    docs = []
    for args in (old, new):
        result = runner.invoke(cli, ["visible", *args, "-f", "json"])
        assert result.exit_code == 0, result.output
        docs.append(json.loads(result.stdout))
    assert docs[0] == docs[1]


def test_centre_is_accepted_for_center(runner: CliRunner) -> None:
    docs = [runner.invoke(cli, ["ray", "sphere", "0,0,0", "1,0,0", flag, "5,1,0", "--radius",
                                "2", "-f", "json"]).stdout for flag in ("--center", "--centre")]
    assert json.loads(docs[0]) == json.loads(docs[1])
