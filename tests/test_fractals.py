"""Fractals (§10): closed forms against the recurrences, second constructions, peers, the CLI."""

from __future__ import annotations

import itertools
import json
import math
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner
from hypothesis import given, settings
from hypothesis import strategies as st

from cgkit.algorithms.fractal.common import exact_enough
from cgkit.algorithms.fractal.dimension import dimension
from cgkit.algorithms.fractal.escape import escape_time, julia, mandelbrot, orbit
from cgkit.algorithms.fractal.hilbert import DRAWN, d2xy, hilbert
from cgkit.algorithms.fractal.ifs import (
    CUMULATIVE,
    FERN,
    PLOT_POINTS,
    chaos_game,
    choose,
    ifs,
    park_miller,
)
from cgkit.algorithms.fractal.koch import koch, koch_vertices
from cgkit.algorithms.fractal.lattice import STEPS, area2
from cgkit.algorithms.fractal.sierpinski import sierpinski, sierpinski_triangles
from cgkit.commands.cli import cli
from cgkit.core.errors import ParamError
from cgkit.core.exact import NumberStyle
from tests.cliutil import assert_one_line_error

lengths = st.fractions(min_value=Fraction(1, 50), max_value=100, max_denominator=50)


# -- Koch -------------------------------------------------------------------------------
@given(n=st.integers(0, 8), length=lengths)
def test_koch_recurrences_equal_the_closed_forms(n: int, length: Fraction) -> None:
    for s in koch(iterations=n, length=length).steps:
        k = s.k
        assert s.segments == 4**k and s.length == length / 3**k
        assert s.total == length * Fraction(4, 3) ** k and s.perimeter == 3 * s.total
        assert s.sides == 3 * 4**k and s.added == (3 * 4 ** (k - 1) if k else 0)
        assert s.area == (8 - 3 * Fraction(4, 9) ** k) / 5


@pytest.mark.parametrize("n", range(5))
def test_koch_points_count_and_length_match_the_formula(n: int) -> None:
    t = koch(iterations=n, length=27)
    [curve] = t.result["shapes"]  # one polyline through the 4ⁿ + 1 points
    assert curve["kind"] == "polyline"
    segments = list(itertools.pairwise(curve["points"]))
    assert len(segments) == 4**n  # 4ⁿ segments, 4ⁿ + 1 points
    measured = math.fsum(math.dist(a, b) for a, b in segments)
    assert math.isclose(measured, float(27 * Fraction(4, 3) ** n), rel_tol=1e-12)
    assert segments[0][0] == (0, 0) and np.allclose(segments[-1][1], (27, 0))
    if n:  # the peak of the first bump is the highest point: (√3/6)·L
        top = max(p[1] for seg in segments for p in seg)
        assert math.isclose(top, math.sqrt(3) / 6 * 27)


@pytest.mark.parametrize("n", range(6))
def test_koch_vertices_are_unit_lattice_steps_without_repeats(n: int) -> None:
    vertices = koch_vertices(n)
    steps = {(b[0] - a[0], b[1] - a[1]) for a, b in itertools.pairwise(vertices)}
    assert steps <= set(STEPS)
    assert len(set(vertices)) == len(vertices) == 4**n + 1  # a simple curve
    assert vertices[-1] == (3**n, 0)


# -- Sierpinski ---------------------------------------------------------------------------
@given(n=st.integers(0, 12), side=lengths)
def test_sierpinski_recurrences_equal_the_closed_forms(n: int, side: Fraction) -> None:
    for s in sierpinski(iterations=n, side=side).steps:
        k = s.k
        assert (s.triangles, s.side, s.holes) == (3**k, side / 2**k, (3**k - 1) // 2)
        assert s.area == Fraction(3, 4) ** k and s.removed == 1 - s.area
        assert s.perimeter == 3 * side * Fraction(3, 2) ** k


@pytest.mark.parametrize("n", range(7))
def test_sierpinski_triangles_count_like_odd_binomials(n: int) -> None:
    # Second method: the odd entries of Pascal's triangle's first 2ⁿ rows (Lucas) number 3ⁿ.
    odd = sum(math.comb(r, c) % 2 for r in range(2**n) for c in range(r + 1))
    triangles = sierpinski_triangles(n)
    assert len(triangles) == odd == 3**n
    # Area kept, from the triangles themselves (lattice shoelace), is (3/4)ⁿ of the whole.
    whole = area2((0, 0), (2**n, 0), (0, 2**n))
    assert Fraction(sum(area2(*t) for t in triangles), whole) == Fraction(3, 4) ** n
    assert len({frozenset(t) for t in triangles}) == len(triangles)


# -- Hilbert ------------------------------------------------------------------------------
def recursive_hilbert(k: int) -> list[tuple[int, int]]:
    """Independent construction: four copies of order k − 1 (transposed, translated twice,
    anti-transposed)."""
    if k == 0:
        return [(0, 0)]
    c, h = recursive_hilbert(k - 1), 2 ** (k - 1)
    return ([(y, x) for x, y in c] + [(x, y + h) for x, y in c]
            + [(x + h, y + h) for x, y in c] + [(2 * h - 1 - y, h - 1 - x) for x, y in c])


@pytest.mark.parametrize("k", range(1, 7))
def test_d2xy_equals_the_recursive_construction(k: int) -> None:
    n = 2**k
    cells = [d2xy(n, d) for d in range(n * n)]
    assert cells == recursive_hilbert(k)
    assert len(set(cells)) == n * n and all(0 <= x < n and 0 <= y < n for x, y in cells)
    assert all(abs(a[0] - b[0]) + abs(a[1] - b[1]) == 1
               for a, b in itertools.pairwise(cells))
    assert cells[0] == (0, 0) and cells[-1] == (n - 1, 0)


@given(order=st.integers(1, 16))
def test_hilbert_counts(order: int) -> None:
    t = hilbert(iterations=order)
    for s in t.steps:
        assert (s.n, s.cells, s.segments) == (2**s.k, 4**s.k, 4**s.k - 1)
        assert s.length == Fraction(4**s.k - 1, 2**s.k) == s.segments * s.h
    drawn = min(order, DRAWN)
    assert len(t.tables[0].rows) == len(t.pixels) == 4**drawn


# -- dimension ----------------------------------------------------------------------------
@given(n=st.integers(1, 10**6),
       s=st.fractions(min_value=Fraction(1, 10**4), max_value=Fraction(9999, 10**4),
                      max_denominator=10**4))
def test_dimension_satisfies_n_s_to_the_d_is_one(n: int, s: Fraction) -> None:
    d = dimension(n, s).result["D"]
    assert math.isclose(n * float(s) ** float(d), 1, rel_tol=1e-9)


@given(b=st.integers(2, 12), p=st.integers(1, 6), q=st.integers(1, 6))
def test_dimension_is_exact_for_powers_of_one_base(b: int, p: int, q: int) -> None:
    t = dimension(b**p, Fraction(1, b**q))
    assert t.result["rational"] and t.result["D"] == Fraction(p, q)


@pytest.mark.parametrize(("n", "s"), [(4, Fraction(1, 3)), (3, Fraction(1, 2)),
                                      (12, Fraction(1, 3)), (8, Fraction(2, 3))])
def test_dimension_irrational_cases_are_floats(n: int, s: Fraction) -> None:
    t = dimension(n, s)
    assert not t.result["rational"] and isinstance(t.result["D"], float)
    assert t.result["D"] == math.log(n) / math.log(1 / s)


# -- IFS ----------------------------------------------------------------------------------
def test_park_miller_published_check_value() -> None:
    # Park & Miller (1988): from seed 1 the 10 000th state is 1043618065.
    g = park_miller(1)
    for _ in range(9999):
        next(g)
    assert next(g) == 1043618065


def test_fern_maps_are_the_decimals_and_match_the_matrix_form() -> None:
    decimals = [("0", "0", "0", "0.16", "0", "0", "0.01"),
                ("0.85", "0.04", "-0.04", "0.85", "0", "1.6", "0.85"),
                ("0.2", "-0.26", "0.23", "0.22", "0", "1.6", "0.07"),
                ("-0.15", "0.28", "0.26", "0.24", "0", "0.44", "0.07")]
    rng = np.random.default_rng(7)
    pts = rng.uniform(-3, 3, size=(50, 2))
    for m, row in zip(FERN, decimals, strict=True):
        assert (m.a, m.b, m.c, m.d, m.e, m.f, m.p) == tuple(Fraction(v) for v in row)
        h = np.array([[float(m.a), float(m.b), float(m.e)], [float(m.c), float(m.d), float(m.f)],
                      [0, 0, 1]])
        images = (h @ np.c_[pts, np.ones(len(pts))].T).T[:, :2]
        assert np.allclose(images, [m(float(x), float(y)) for x, y in pts])
    assert sum(m.p for m in FERN) == 1 and CUMULATIVE == (1, 86, 93, 100)


def test_map_frequencies_follow_the_probabilities() -> None:
    draws = [choose(r)[1].name for r, _ in zip(park_miller(12345), range(20000),
                                                   strict=False)]
    for m in FERN:
        assert abs(draws.count(m.name) / len(draws) - float(m.p)) < 0.01


@given(seed=st.integers(1, 2**31 - 2), n=st.integers(0, 30))
@settings(max_examples=40)
def test_chaos_game_exact_rows_agree_with_floats_and_are_reproducible(seed: int, n: int) -> None:
    t = ifs(iterations=n, seed=seed)
    again = [s for s, _ in zip(chaos_game((0, 0), seed), range(n + 1), strict=False)]
    assert list(t.steps) == again
    x = y = 0.0
    for s in t.steps[1:]:
        m = next(f for f in FERN if f.name == s.map)
        assert choose(s.r) == (s.d, m)
        x, y = m(x, y)
        assert math.isclose(float(s.x), x, abs_tol=1e-9) and math.isclose(float(s.y), y,
                                                                           abs_tol=1e-9)
        if not isinstance(s.x, float):
            assert exact_enough(s.x, s.y)


@given(seed=st.integers(1, 2**31 - 2),
       start=st.tuples(st.fractions(-3, 3, max_denominator=8), st.fractions(-3, 3,
                                                                            max_denominator=8)))
@settings(max_examples=25)
def test_picture_pixels_are_the_chaos_game_by_the_rows_own_steps(
        seed: int, start: tuple[Fraction, Fraction]) -> None:
    # The picture's faster loop against the plain one: park_miller, choose and the map's
    # own float image, rounded to the nearest pixel at 5 per unit.
    x, y = float(start[0]), float(start[1])
    plain = [(math.floor(5 * x + 0.5), math.floor(5 * y + 0.5))]
    for r, _ in zip(park_miller(seed), range(PLOT_POINTS - 1), strict=False):
        x, y = choose(r)[1](x, y)
        plain.append((math.floor(5 * x + 0.5), math.floor(5 * y + 0.5)))
    assert ifs(iterations=0, seed=seed, start=start).pixels == list(dict.fromkeys(plain))


# -- escape time --------------------------------------------------------------------------
def numpy_escape(c: np.ndarray, n: int) -> np.ndarray:
    """A vectorised complex escape-time count: first k with |z_k|² > 4, else −1."""
    z = np.zeros_like(c)
    out = np.full(c.shape, -1)
    for k in range(n + 1):
        fresh = (out < 0) & (z.real**2 + z.imag**2 > 4)
        out[fresh] = k
        z = np.where(out < 0, z * z + c, z)
    return out


def test_mandelbrot_escape_counts_match_numpy_on_a_grid() -> None:
    xs, ys = [Fraction(i, 8) for i in range(-18, 7)], [Fraction(j, 8) for j in range(-10, 11)]
    grid = np.array([[complex(x, y) for x in xs] for y in ys])
    expected = numpy_escape(grid, 40)
    ours = np.array([[-1 if (e := escape_time((0, 0), (x, y), 40)) is None else e
                      for x in xs] for y in ys])
    assert (ours == expected).all()
    assert 0 < (ours < 0).sum() < ours.size  # both inside and outside points were tested


@given(x=st.fractions(-2, 2, max_denominator=16), y=st.fractions(-2, 2, max_denominator=16),
       a=st.fractions(-2, 1, max_denominator=8), b=st.fractions(-1, 1, max_denominator=8))
@settings(max_examples=60)
def test_julia_orbit_is_the_complex_recurrence(x: Fraction, y: Fraction, a: Fraction,
                                               b: Fraction) -> None:
    z, c = complex(x, y), complex(a, b)
    steps = list(orbit((x, y), (a, b), 12))
    for s in steps:
        assert abs(complex(s.re, s.im) - z) <= 1e-9 * max(1, abs(z))
        assert (s.escaped == "yes") == (s.r2 > 4)
        if not isinstance(s.re, float):
            assert s.r2 == s.re**2 + s.im**2
        z = z * z + c
    assert all(s.escaped == "no" for s in steps[:-1])


def test_bailout_is_strict() -> None:
    assert escape_time((0, 0), (-2, 0), 100) is None  # |z|² = 4 forever
    assert escape_time((2, 0), (0, 0), 5) == 1  # |z0|² = 4 stays, z1 = 4 escapes
    assert escape_time((3, 0), (0, 0), 5) == 0


# -- the command line ---------------------------------------------------------------------
@pytest.mark.parametrize(("args", "names"), [
    (["koch", "--iterations", "-1"], "--iterations"),
    (["koch", "--iterations", "21"], "--iterations"),
    (["koch", "--iterations", "2", "--length", "0"], "--length"),
    (["koch"], "--iterations"),
    (["sierpinski", "--iterations", "2", "--side", "-3"], "--side"),
    (["hilbert", "--iterations", "0"], "--iterations"),
    (["hilbert", "--order", "17"], "--iterations"),  # the older spelling, the same check
    (["dimension", "4", "3"], "S"),
    (["dimension", "4", "0"], "S"),
    (["dimension", "0", "1/2"], "N"),
    (["ifs", "--seed", "2147483647"], "--seed"),
    (["ifs", "--iterations", "5000"], "--iterations"),
    (["ifs", "--start", "1;2"], "--start"),
    (["mandelbrot", "1+2"], "C"),
    (["mandelbrot", "1+i", "--iterations", "5000"], "--iterations"),
    (["mandelbrot", "1+i", "--iterations", "200", "--max-steps", "50"], "--max-steps"),
    (["julia", "0"], "--c"),
    (["julia", "0", "--c", "i+"], "--c"),
])
def test_bad_input_is_one_line_naming_the_argument(args: list[str], names: str,
                                                   runner: CliRunner) -> None:
    assert_one_line_error(runner, ["fractal", *args], names)


def test_degenerate_inputs_raise_param_errors() -> None:
    with pytest.raises(ParamError):
        dimension(4, 1)


@pytest.mark.parametrize("args", [
    ["koch", "--iterations", "3"],
    ["sierpinski", "--iterations", "2"],
    ["hilbert", "--iterations", "2"],
    ["dimension", "4", "1/3"],
    ["ifs", "--iterations", "9"],
    ["mandelbrot", "1/2"],
    ["julia", "1/2+1/2i", "--c", "-1"],
])
def test_own_csv_checks_back_to_full_marks_and_a_slip_is_found(args: list[str],
                                                               runner: CliRunner,
                                                               tmp_path: Path) -> None:
    words = ["fractal", *args]
    shown = runner.invoke(cli, [*words, "--format", "csv"])
    assert shown.exit_code == 0, shown.stderr
    own = tmp_path / "own.csv"
    own.write_text(shown.stdout, encoding="utf-8")
    doc = json.loads(runner.invoke(cli, [*words, "--check", str(own), "-f", "json"]).stdout)
    assert doc["score_exact"] == 1 and doc["first_error"] is None, doc["counts"]
    lines = shown.stdout.splitlines()
    cells = lines[2].split(",")
    target = next(i for i, c in enumerate(cells)
                  if i > 0 and c not in ("", "0") and c.lstrip("-").replace(".", "").isdigit())
    cells[target] = "12345"  # a slip in row k = 1 (the second data row)
    lines[2] = ",".join(cells)
    slip = tmp_path / "slip.csv"
    slip.write_text("\n".join(lines) + "\n", encoding="utf-8")
    doc = json.loads(runner.invoke(cli, [*words, "--check", str(slip), "-f", "json"]).stdout)
    assert doc["score_exact"] != 1 and doc["first_error"]["row"] == 2
    assert doc["first_error"]["got"] == 12345


@pytest.mark.parametrize("args", [["koch", "--iterations", "4", "--length", "81"],
                                  ["sierpinski", "--iterations", "5", "--side", "32"],
                                  ["hilbert", "--order", "4"], ["ifs"], ["mandelbrot", "-1+i"]])
def test_pictures_are_written(args: list[str], runner: CliRunner, tmp_path: Path) -> None:
    out = tmp_path / "fractal.png"
    result = runner.invoke(cli, ["fractal", *args, "--plot", str(out)])
    assert result.exit_code == 0, result.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_fern_fits_the_terminal_grid(runner: CliRunner) -> None:
    result = runner.invoke(cli, ["fractal", "ifs", "--grid"])
    assert result.exit_code == 0, result.stderr
    assert result.stdout.count("██") > 300


def test_homework_escape_choices_stay_exact() -> None:
    # The handout promises exact tables: no variant of q2/q3 may switch to floats.
    from cgkit.assign.spec import load

    spec = load(Path(__file__).resolve().parent.parent / "assignments" / "fractals-hw.toml")
    for q in spec.questions[1:]:
        space = q.params["c" if q.id == "q2" else "z0"]
        iterations = q.params["iterations"].value
        for value in space.values:
            t = (mandelbrot(value, iterations=iterations) if q.id == "q2"
                 else julia(value, c=q.params["c"].value, iterations=iterations))
            assert not any(isinstance(s.re, float) or isinstance(s.r2, float) for s in t.steps)


def test_hilbert_older_spelling_traces_the_same(runner: CliRunner) -> None:
    new = runner.invoke(cli, ["fractal", "hilbert", "--iterations", "3", "-f", "json"])
    old = runner.invoke(cli, ["fractal", "hilbert", "--order", "3", "-f", "json"])
    assert new.exit_code == old.exit_code == 0 and new.stdout == old.stdout
    both = runner.invoke(cli, ["fractal", "hilbert", "--iterations", "3", "--order", "3"])
    assert both.exit_code == 2 and "not both" in both.stderr


@pytest.mark.parametrize(("side", "exact"), [(1, "√3/4"), (2, "√3"), (3, "9√3/4")])
def test_the_initial_area_is_shown_as_a_surd(side: int, exact: str) -> None:
    # A₀ = (√3/4)·L²: L = 3 gives (√3/4)·9 = 9√3/4 ≈ 3.8971 (worked by hand).
    from cgkit.views.cells import derivation

    a0 = sierpinski(iterations=1, side=side).constants[0]
    assert f"= {exact} = " in derivation(a0, NumberStyle())
    assert a0.value == pytest.approx(3 ** 0.5 / 4 * side * side)
