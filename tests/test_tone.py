"""Antialiasing, halftoning and dithering: properties, second methods, peers, CLI errors.

Peers and second methods: Bayer matrices against the bit-interleaving closed
form; Floyd–Steinberg against an independent numpy implementation and the
exact conservation law; area sampling against shapely's intersection areas;
supersampling against area sampling with an exact error bound that shrinks
as n grows; Wu's line against the floating-point listing it comes from.
"""

from __future__ import annotations

import csv
import io
import math
from fractions import Fraction
from pathlib import Path

import pytest
from click.testing import CliRunner
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from cgkit.algorithms.antialias.area import area_sampling
from cgkit.algorithms.antialias.coverage import thick_line
from cgkit.algorithms.antialias.supersample import supersample
from cgkit.algorithms.antialias.wu import wu
from cgkit.algorithms.halftone.diffusion import floyd_steinberg
from cgkit.algorithms.halftone.dither import ordered_dither
from cgkit.algorithms.halftone.halftone import dither_matrices, halftone_pattern
from cgkit.check.compare import check
from cgkit.commands.cli import cli
from cgkit.core.conventions import HB
from cgkit.core.registry import get
from cgkit.maths.polygons import locate, simplicity_problem
from cgkit.views import render
from tests.cliutil import assert_one_line_error

# -- Bayer matrices ------------------------------------------------------------


def _bayer_closed_form(i: int, j: int, bits: int) -> int:
    """Bayer's index: bit-reverse the interleaving of (i XOR j) and i (Wikipedia)."""
    x, y = i ^ j, i
    v = 0
    for b in range(bits):  # interleave: bit b of x to 2b, of y to 2b + 1
        v |= ((x >> b) & 1) << (2 * b) | ((y >> b) & 1) << (2 * b + 1)
    return int(f"{v:0{2 * bits}b}"[::-1], 2)


@pytest.mark.parametrize("bits", [1, 2, 3, 4])
def test_bayer_matrices_equal_the_bit_interleaving_closed_form(bits: int) -> None:
    n = 1 << bits
    bayer = dither_matrices(n, "bayer")[-1]
    assert bayer == tuple(tuple(_bayer_closed_form(i, j, bits) for j in range(n))
                          for i in range(n))
    # Hearn & Baker's family is the same matrix with its rows reversed.
    assert dither_matrices(n, "hb")[-1] == bayer[::-1]
    assert sorted(v for row in bayer for v in row) == list(range(n * n))


@pytest.mark.parametrize("n", [2, 3, 4])
def test_halftone_patterns_grow_one_cell_per_level(n: int) -> None:
    previous: set[tuple[int, int]] = set()
    for level in range(n * n + 1):
        grid = halftone_pattern(n, level).result["pattern"]
        on = {(i, j) for i, row in enumerate(grid) for j, v in enumerate(row) if v}
        assert len(on) == level and previous <= on
        previous = on


@pytest.mark.parametrize("n", [2, 4])
@pytest.mark.parametrize("matrix", ["hb", "bayer"])
def test_dithering_a_flat_block_gives_the_halftone_pattern(n: int, matrix: str) -> None:
    for level in range(n * n + 1):
        flat = tuple(tuple(level for _ in range(n)) for _ in range(n))
        conv = HB.with_choices(matrix=matrix)
        out = ordered_dither(flat, matrix_size=n, convention=conv).result["output"]
        assert out == halftone_pattern(n, level, convention=conv).result["pattern"]


# -- Floyd–Steinberg -----------------------------------------------------------

images = st.integers(1, 4).flatmap(lambda h: st.integers(1, 4).flatmap(
    lambda w: st.lists(st.lists(st.fractions(0, 1, max_denominator=8), min_size=w,
                                max_size=w), min_size=h, max_size=h)))


def _fs_numpy(image: list[list[Fraction]], serpentine: bool) -> tuple[object, object]:
    """An independent Floyd–Steinberg: pad the buffer, mirror the kernel on reversed rows."""
    import numpy as np

    h, w = len(image), len(image[0])
    buf = np.zeros((h + 1, w + 2), dtype=object)
    buf[:h, 1:w + 1] = np.array(image, dtype=object)
    buf[:, 0] = buf[:, -1] = Fraction(0)
    buf[h, :] = Fraction(0)
    kernel = np.array([[0, 0, 7], [3, 5, 1]], dtype=object) * Fraction(1, 16)
    out = np.zeros((h, w), dtype=object)
    old = np.zeros((h, w), dtype=object)
    for i in range(h):
        backwards = serpentine and i % 2 == 1
        k = kernel[:, ::-1] if backwards else kernel
        for j in (range(w - 1, -1, -1) if backwards else range(w)):
            v = buf[i, j + 1]
            old[i, j] = v
            out[i, j] = 1 if 2 * v >= 1 else 0
            buf[i:i + 2, j:j + 3] += (v - out[i, j]) * k
    return out, old


@given(images, st.booleans())
@settings(max_examples=60)
def test_floyd_steinberg_agrees_with_numpy_and_conserves_intensity(
        image: list[list[Fraction]], serpentine: bool) -> None:
    t = floyd_steinberg(image, convention=HB.with_choices(serpentine="yes" if serpentine
                                                          else "no"))
    out, old = _fs_numpy(image, serpentine)
    assert [list(r) for r in t.result["output"]] == out.tolist()
    assert all(Fraction(s.old) == old[s.i, s.j] for s in t.steps)
    # Exact conservation: what is not output was lost over the border.
    assert t.result["sum_out"] == t.result["sum_in"] - t.result["lost"]
    for s in t.steps:
        shares = [v for v in (s.e7, s.e3, s.e5, s.e1) if v is not None]
        assert sum(shares, Fraction(0)) + s.lost == s.e


# -- area sampling and supersampling -----------------------------------------

coord = st.integers(-6, 6).map(lambda v: Fraction(v, 2))
lines = st.tuples(st.tuples(coord, coord), st.tuples(coord, coord)).filter(
    lambda ab: ab[0] != ab[1])
triangles = st.lists(st.tuples(st.integers(-8, 8), st.integers(-8, 8)), min_size=3,
                     max_size=3).map(lambda ps: tuple((Fraction(x, 2), Fraction(y, 3))
                                                      for x, y in ps))


@given(triangles)
@settings(max_examples=60)
def test_area_sampling_equals_shapely_intersections(tri: tuple[tuple[Fraction, ...], ...]
                                                    ) -> None:
    from shapely.geometry import Polygon, box

    assume(simplicity_problem(list(tri)) is None)
    t = area_sampling(tri)
    shape = Polygon([(float(x), float(y)) for x, y in tri])
    got = {(s.x, s.y): float(s.area) for s in t.steps}
    for x in range(-5, 6):
        for y in range(-4, 5):
            peer = shape.intersection(box(x - 0.5, y - 0.5, x + 0.5, y + 0.5)).area
            assert math.isclose(got.get((x, y), 0.0), peer, abs_tol=1e-12)
    assert math.isclose(float(t.result["total_area"]), shape.area, abs_tol=1e-12)


def _bound(poly: tuple[tuple[Fraction, ...], ...], n: int) -> Fraction:
    """Σ|I_n − A| ≤ (sub-cells the boundary passes through) / n²: only they can err."""
    cells = sum(n * (abs(b[0] - a[0]) + abs(b[1] - a[1])) + 2
                for a, b in zip(poly, poly[1:] + poly[:1], strict=True))
    return Fraction(cells) / (n * n)


@given(lines, st.sampled_from([Fraction(1), Fraction(1, 2), Fraction(3, 2)]))
@settings(max_examples=25)
def test_supersampling_approaches_the_area_as_n_grows(
        ab: tuple[tuple[Fraction, Fraction], tuple[Fraction, Fraction]], w: Fraction) -> None:
    areas = {(s.x, s.y): s.area for s in area_sampling(ab, width=w).steps}
    poly = thick_line(*ab, w)
    for n in (3, 12):
        box_mask = {(s.x, s.y): s.intensity for s in supersample(ab, width=w, subpixels=n).steps}
        error = sum(abs(Fraction(box_mask.get(p, 0)) - Fraction(areas.get(p, 0)))
                    for p in set(areas) | set(box_mask))
        assert error <= _bound(poly, n)


@given(lines)
@settings(max_examples=40)
def test_area_intensities_add_up_to_the_line_area(
        ab: tuple[tuple[Fraction, Fraction], tuple[Fraction, Fraction]]) -> None:
    (x0, y0), (x1, y1) = ab
    t = area_sampling(ab, width=1)
    # A parallelogram: base × height = (major-axis extent) × w.
    assert t.result["total_area"] == max(abs(x1 - x0), abs(y1 - y0))
    assert all(0 < s.area <= 1 for s in t.steps)


@given(lines, st.sampled_from([Fraction(1), Fraction(1, 3), Fraction(5, 2)]),
       st.integers(1, 5))
@settings(max_examples=25)
def test_supersample_patterns_are_each_centre_located_as_written(
        ab: tuple[tuple[Fraction, Fraction], tuple[Fraction, Fraction]], w: Fraction,
        n: int) -> None:
    # The pattern's integer-scaled test against the decision as written: each sub-pixel
    # centre x − ½ + (2a + 1)/(2n), y + ½ − (2b + 1)/(2n) located in the exact shape.
    poly = thick_line(*ab, w)
    for s in supersample(ab, width=w, subpixels=n).steps:
        written = tuple(tuple(int(locate((s.x - Fraction(1, 2) + Fraction(2 * a + 1, 2 * n),
                                          s.y + Fraction(1, 2) - Fraction(2 * b + 1, 2 * n)),
                                         poly) != "outside") for a in range(n))
                        for b in range(n))
        assert s.pattern == written and s.count == sum(map(sum, written)) > 0


def test_weighted_mask_is_hearn_and_bakers() -> None:
    t = supersample(((0, 0), (4, 2)), subpixels=3)
    assert [r["weights"] for r in t.tables[0].rows] == [(1, 2, 1), (2, 4, 2), (1, 2, 1)]


# -- Wu's line -----------------------------------------------------------------

points = st.tuples(st.integers(-15, 15), st.integers(-15, 15))


def _wu_listing(x0: float, y0: float, x1: float, y1: float) -> dict[tuple[int, int], float]:
    """The floating-point listing (Wikipedia's, with the x-gap endpoints)."""
    out: dict[tuple[int, int], float] = {}
    steep = abs(y1 - y0) > abs(x1 - x0)
    if steep:
        x0, y0, x1, y1 = y0, x0, y1, x1
    if x0 > x1:
        x0, x1, y0, y1 = x1, x0, y1, y0
    gradient = (y1 - y0) / (x1 - x0) if x1 != x0 else 1.0

    def plot(x: float, y: float, c: float) -> None:
        key = (int(y), int(x)) if steep else (int(x), int(y))
        out[key] = out.get(key, 0.0) + c

    def fpart(v: float) -> float:
        return v - math.floor(v)

    def end(x: float, y: float, gap: float) -> None:
        xend = math.floor(x + 0.5)
        yend = y + gradient * (xend - x)
        plot(xend, math.floor(yend), (1 - fpart(yend)) * gap)
        plot(xend, math.floor(yend) + 1, fpart(yend) * gap)

    end(x0, y0, 1 - fpart(x0 + 0.5))
    end(x1, y1, fpart(x1 + 0.5))
    intery = y0 + gradient
    for x in range(int(x0) + 1, int(x1)):
        plot(x, math.floor(intery), 1 - fpart(intery))
        plot(x, math.floor(intery) + 1, fpart(intery))
        intery += gradient
    return out


@given(points, points)
def test_wu_gap_agrees_with_the_floating_point_listing(a: tuple[int, int],
                                                       b: tuple[int, int]) -> None:
    assume(a != b)
    t = wu(a, b, convention=HB.with_choices(ends="gap"))
    exact = {(x, y): float(i) for x, y, i in t.result["intensity"]}
    listing = {p: v for p, v in _wu_listing(*map(float, a), *map(float, b)).items() if v > 1e-9}
    assert exact.keys() == listing.keys()
    assert all(math.isclose(exact[p], listing[p], abs_tol=1e-9) for p in exact)


@given(points, points)
def test_wu_pixels_straddle_the_line_and_share_full_intensity(a: tuple[int, int],
                                                              b: tuple[int, int]) -> None:
    t = wu(a, b)
    for s in t.steps:
        assert s.i1 + s.i2 == 1 and s.floor <= s.exact < s.floor + 1
        minor = 0 if abs(b[1] - a[1]) > abs(b[0] - a[0]) else 1
        # Second method: each pixel's intensity is 1 − its distance along the minor axis.
        assert s.i1 == 1 - abs(s.exact - s.p1[minor]) and s.i2 == 1 - abs(s.exact - s.p2[minor])
    assert len(t.steps) == max(abs(b[0] - a[0]), abs(b[1] - a[1])) + 1


# -- checking hand-worked tables ----------------------------------------------


@pytest.mark.parametrize("command", [
    ["antialias", "supersample", "--line", "0,0", "4,2"],
    ["antialias", "area", "--polygon", "0,0 2,0 2,1 1,1 1,2 0,2"],
    ["antialias", "wu", "0,0", "5,2"],
    ["halftone", "pattern", "3", "4"],
    ["halftone", "dither", "0 1 2 3; 4 3 2 1"],
    ["halftone", "floyd-steinberg", "96 96 96; 10 200 30", "--max", "255"],
])
def test_own_csv_scores_full_marks_and_one_wrong_cell_is_found(command: list[str],
                                                               runner: CliRunner) -> None:
    alg = get(command[0], command[1])
    result = runner.invoke(cli, [*command, "-f", "csv"])
    assert result.exit_code == 0, result.output
    text = result.stdout
    trace = alg.run(**_args(alg, command[2:]))
    assert render(trace, "csv") == text
    assert check(alg, trace, text).score == 1
    rows = list(csv.reader(io.StringIO(text)))
    col = len(rows[0]) - 1  # the last column, a graded value
    rows[2][col] = "99"
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerows(rows)
    report = check(alg, trace, buf.getvalue())
    assert report.score < 1
    wrong = [c for c in report.cells if c.verdict == "wrong"]
    assert len(wrong) == 1 and wrong[0].index == 1 and wrong[0].column == rows[0][col]


def _args(alg: object, words: list[str]) -> dict[str, object]:
    """Parse command words the way the CLI does (via the real click command)."""
    from cgkit.commands.algorithm import parse_problem

    return dict(parse_problem([*alg.command.split(), *words]).params)  # type: ignore[attr-defined]


# -- bad input -----------------------------------------------------------------


@pytest.mark.parametrize("args, names", [
    (["antialias", "supersample", "--line", "0,0"], "POINTS"),
    (["antialias", "supersample", "--line", "1,1", "1,1"], "POINTS"),
    (["antialias", "supersample", "1,1"], "POINTS"),
    (["antialias", "supersample", "0,0", "4,2", "--line", "0,0", "4,2"], "--line"),
    (["antialias", "area", "0,0 1,0 0,1", "--width", "2"], "--width"),
    (["antialias", "supersample", "--line", "0,0", "4,2", "--polygon", "0,0 1,0 0,1"],
     "--polygon"),
    (["antialias", "area"], "POINTS"),
    (["antialias", "area", "--polygon", "0,0 4,4 4,0 0,4"], "POINTS"),
    (["antialias", "area", "--line", "0,0", "4,2", "--width", "0"], "--width"),
    (["antialias", "supersample", "--line", "0,0", "4,2", "--n", "17"], "--subpixels"),
    (["antialias", "area", "--line", "0,0", "100000,1"], "--max-steps"),
    (["antialias", "supersample", "--polygon", "0,0 1e9,0 0,1e9"], "--max-steps"),
    (["antialias", "wu", "0,0", "100000,3"], "--max-steps"),
    (["antialias", "wu", "0,0", "5,2", "--ends", "sideways"], "--ends"),
    (["halftone", "pattern", "5", "1"], "N"),
    (["halftone", "pattern", "3", "10"], "LEVEL"),
    (["halftone", "dither", "1 2; 3", "--n", "2"], "IMAGE"),
    (["halftone", "dither", "1 2; 3 9"], "IMAGE"),
    (["halftone", "dither", "1 2; 3 4", "--n", "3"], "--matrix-size"),
    (["halftone", "dither", "1 2; 3 4", "--max", "0"], "--max"),
    (["halftone", "floyd-steinberg", "0.5 2"], "IMAGE"),
    (["halftone", "floyd-steinberg", "0.5 0.2", "--serpentine", "maybe"], "--serpentine"),
    (["halftone", "floyd-steinberg", "; ".join(["0 " * 33] * 2)], "IMAGE"),
])
def test_bad_input_is_one_line_naming_the_argument(args: list[str], names: str,
                                                   runner: CliRunner) -> None:
    assert_one_line_error(runner, args, names)


def test_plot_draws_the_intensity_pixels(runner: CliRunner, tmp_path: Path) -> None:
    out = tmp_path / "wu.png"
    result = runner.invoke(cli, ["antialias", "wu", "0,0", "5,2", "--plot", str(out)])
    assert result.exit_code == 0 and out.read_bytes()[:4] == b"\x89PNG"
