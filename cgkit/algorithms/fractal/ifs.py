"""Iterated function systems: Barnsley's fern by the chaos game, with a reproducible draw.

Decisions stated once
    *Maps.*  Barnsley's four affine maps f_i(x, y) = (a x + b y + e,
    c x + d y + f) with probabilities p_i, written as exact fractions
    (0.85 = 17/20, 0.04 = 1/25, 1.6 = 8/5, ...): f1 the stem (p = 1/100), f2
    the ever-smaller copies (17/20), f3 and f4 the left and right leaflets
    (7/100 each).  In matrix form (column vectors) f_i(P) = M_i·P + t_i.
    *Random draw.*  Hand tables must be reproducible, so the draw is the
    Park–Miller "minimal standard" generator r_k = 16807·r_{k−1} mod
    (2³¹ − 1), r₀ = the seed, and the map is chosen from the percentile
    d_k = ⌊100·r_k/(2³¹ − 1)⌋ against the cumulative percentages 1, 86, 93,
    100 (d < 1 → f1, d < 86 → f2, d < 93 → f3, else f4).  Because every
    p_i is a whole percentage this is exactly "u < cumulative p" for
    u = r_k/(2³¹ − 1).
    *Exactness.*  The points are exact fractions while they have at most 16
    decimal places (:mod:`cgkit.algorithms.fractal.common`), then floats; a note says
    from which k.
    *Picture.*  The first :data:`PLOT_POINTS` points of the same run, plotted
    like a frame buffer at :data:`PIXELS_PER_UNIT` pixels per unit (pixel =
    ⌊5x + ½⌋, ⌊5y + ½⌋), so ``--grid`` shows the fern in a terminal.

Glossary: k iteration (row 0 is the start point); r_k generator state; d_k
percentile draw; f_i the map applied; (x_k, y_k) the point after it.

Examples
--------
>>> t = ifs(iterations=4)
>>> [(s.r, s.d, s.map) for s in t.steps[1:]]
[(16807, 0, 'f1'), (282475249, 13, 'f2'), (1622650073, 75, 'f2'), (984943658, 45, 'f2')]
>>> [(s.x, s.y) for s in t.steps[2:4]]
[(0, Fraction(8, 5)), (Fraction(8, 125), Fraction(74, 25))]
"""

from __future__ import annotations

import itertools
import math
from bisect import bisect_right
from collections.abc import Iterator
from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated, NamedTuple

from cgkit.algorithms.fractal.common import MAX_PLACES, check_iterations, exact_enough
from cgkit.algorithms.fractal.slips import IFS
from cgkit.core.errors import ParamError
from cgkit.core.exact import Number, normalize
from cgkit.core.kinds import ExactPoint, NonNegative, Positive
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, RASTER, algorithm
from cgkit.core.steps import PLAIN, Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Column, Table, Trace, check_length

MODULUS = 2**31 - 1
MULTIPLIER = 16807
PLOT_POINTS = 2000
PIXELS_PER_UNIT = 5
MAX_ITERATIONS = 1000

_F = Fraction


# Maps and the context are NamedTuples, not dataclasses: a frozen dataclass costs about
# fourteen times as much to create at import, and the command's cold start pays it.
class AffineMap(NamedTuple):
    """f(x, y) = (a x + b y + e, c x + d y + f), chosen with probability p."""

    name: str
    a: Fraction
    b: Fraction
    c: Fraction
    d: Fraction
    e: Fraction
    f: Fraction
    p: Fraction
    role: str

    def __call__(self, x: Number, y: Number) -> tuple[Number, Number]:
        """The image of (x, y); exact for exact input, float for float input."""
        if isinstance(x, float) or isinstance(y, float):
            return (float(self.a) * x + float(self.b) * y + float(self.e),
                    float(self.c) * x + float(self.d) * y + float(self.f))
        return (normalize(self.a * x + self.b * y + self.e),
                normalize(self.c * x + self.d * y + self.f))


FERN = (
    AffineMap("f1", _F(0), _F(0), _F(0), _F(4, 25), _F(0), _F(0), _F(1, 100), "stem"),
    AffineMap("f2", _F(17, 20), _F(1, 25), _F(-1, 25), _F(17, 20), _F(0), _F(8, 5),
              _F(17, 20), "successively smaller leaflets"),
    AffineMap("f3", _F(1, 5), _F(-13, 50), _F(23, 100), _F(11, 50), _F(0), _F(8, 5),
              _F(7, 100), "largest left leaflet"),
    AffineMap("f4", _F(-3, 20), _F(7, 25), _F(13, 50), _F(6, 25), _F(0), _F(11, 25),
              _F(7, 100), "largest right leaflet"),
)
"""Barnsley's fern (decimals 0, 0.16; 0.85, 0.04, −0.04, 0.85, 0, 1.6; ... as fractions)."""

MAPS = {m.name: m for m in FERN}
"""The fern's maps by name."""

CUMULATIVE = tuple(int(sum(m.p for m in FERN[: i + 1]) * 100) for i in range(len(FERN)))
"""Cumulative percentages (1, 86, 93, 100)."""


@dataclass(frozen=True, slots=True)
class IFSStep:
    """One chaos-game step: the generator state, the percentile, the map, the new point."""

    k: int = column("k")
    r: int = column("r_k", aliases=("r", "rk", "state", "random"),
                    meaning="the generator state r_k = 16807·r_(k−1) mod (2³¹ − 1)")
    d: int | None = column("d_k", aliases=("d", "dk", "percentile", "draw"),
                           meaning="the percentile ⌊100·r_k/(2³¹ − 1)⌋")
    map: str | None = column("map", r"\text{map}", kind="text",
                             aliases=("f", "fi", "function", "chosen"),
                             meaning="the map whose band holds d_k")
    x: Number = column("x_k", aliases=("x", "xk"), meaning="x of the map's image of the point")
    y: Number = column("y_k", aliases=("y", "yk"), meaning="y of the map's image of the point")


class ChaosStart(NamedTuple):
    """The chaos game's context: the start point (x₀, y₀) and the seed r₀."""

    start: tuple[Number, Number]
    seed: int


def park_miller(seed: int) -> Iterator[int]:
    """r_k = 16807·r_{k−1} mod (2³¹ − 1) for k = 1, 2, ...

    Examples
    --------
    >>> g = park_miller(1)
    >>> [next(g) for _ in range(3)]
    [16807, 282475249, 1622650073]
    """
    r = seed
    while True:
        r = MULTIPLIER * r % MODULUS
        yield r


def percentile(r: int) -> int:
    """d = ⌊100·r/m⌋: the draw as a whole percentage."""
    return 100 * r // MODULUS


def band(d: int) -> AffineMap:
    """The map whose cumulative band holds the percentile ``d`` (0 <= d < 100)."""
    if not 0 <= d < CUMULATIVE[-1]:
        raise ValueError(f"no map's band holds d = {d}")
    return next(m for m, top in zip(FERN, CUMULATIVE, strict=True) if d < top)


def choose(r: int) -> tuple[int, AffineMap]:
    """The percentile ⌊100·r/m⌋ and the map whose cumulative band holds it."""
    d = percentile(r)
    return d, band(d)


def image(name: str, x: Number, y: Number) -> tuple[Number, Number]:
    """The map ``name``'s image of (x, y): exact while short enough (see common), else floats.

    Examples
    --------
    >>> image("f2", 0, Fraction(8, 5))
    (Fraction(8, 125), Fraction(74, 25))
    """
    x, y = MAPS[name](x, y)  # a KeyError for a name that is no map: no method mark
    return (x, y) if exact_enough(x, y) else (float(x), float(y))


def ifs_step(ctx: ChaosStart, prev: IFSStep | None, k: int, work: Work) -> IFSStep:
    """Step k: the next generator state, its percentile, the map drawn, that map's image.

    Row 0 is the start point: r₀ is the seed and nothing is drawn.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> ifs_step(ChaosStart((0, 0), 1), IFSStep(1, 16807, 0, "f1", 0, 0), 2, PLAIN)
    IFSStep(k=2, r=282475249, d=13, map='f2', x=0, y=Fraction(8, 5))
    """
    if prev is None:
        x0, y0 = ctx.start
        return IFSStep(0, work("r", lambda: ctx.seed), work("d", lambda: None),
                       work("map", lambda: None), work("x", lambda: x0), work("y", lambda: y0))
    r = work("r", lambda: MULTIPLIER * prev.r % MODULUS)
    d = work("d", lambda: percentile(r))
    name = work("map", lambda: band(d).name)
    # x and y from the map the row names, applied to the previous row's point.
    x = work("x", lambda: image(name, prev.x, prev.y)[0])
    y = work("y", lambda: image(name, prev.x, prev.y)[1])
    return IFSStep(k, r, d, name, x, y)


def chaos_game(start: tuple[Number, Number], seed: int) -> Iterator[IFSStep]:
    """The start point (k = 0), then each drawn map's image of the previous point."""
    ctx, prev = ChaosStart(start, seed), None
    for k in itertools.count():
        prev = ifs_step(ctx, prev, k, PLAIN)
        yield prev


def _maps_table() -> Table:
    rows = [{"map": m.name, "matrix": ((m.a, m.b), (m.c, m.d)), "t": (m.e, m.f), "p": m.p,
             "band": f"{lo} ≤ d < {hi}", "role": m.role}
            for m, lo, hi in zip(FERN, (0, *CUMULATIVE), CUMULATIVE, strict=False)]
    columns = (Column("map", "map", r"\text{map}", "text"),
               Column("matrix", "M = [a b; c d]", "M", "matrix"),
               Column("t", "t = (e, f)", "t", "matrix"),
               Column("p", "p", "p"),
               Column("band", "chosen when", r"\text{chosen when}", "text"),
               Column("role", "draws", r"\text{draws}", "text"))
    return Table("maps", "Barnsley's fern: f_i(P) = M_i·P + t_i", columns, tuple(rows))


def _pixels(start: tuple[Number, Number], seed: int) -> list[tuple[int, int]]:
    """The first PLOT_POINTS points in floats, as frame-buffer pixels (the picture only).

    The rows' generator, draw and maps, in the floats ``AffineMap.__call__``
    gives float input, with less work per point since there are 2000 of
    them: each coefficient is converted once; the map is found by comparing
    r_k with the bands' edges, since d_k < top exactly when r_k < ⌈top·m/100⌉
    (no percentile divided out); and r_k is kept in a float, exactly, since
    16807·r < 2⁴⁶ < 2⁵³ and a float's remainder is exact (a two-digit int's
    is several times dearer).

    Examples
    --------
    >>> _pixels((0, 0), 1)[:4]
    [(0, 0), (0, 8), (0, 15), (1, 21)]
    """
    coefficients = [(float(m.a), float(m.b), float(m.e), float(m.c), float(m.d), float(m.f))
                    for m in FERN]
    edges = [float(-(-top * MODULUS // 100)) for top in CUMULATIVE]  # ⌈top·m/100⌉
    floor, scale = math.floor, float(PIXELS_PER_UNIT)  # 5.0·x is 5·x, without converting 5
    x, y = float(start[0]), float(start[1])
    out = [(floor(scale * x + 0.5), floor(scale * y + 0.5))]
    r, multiplier, modulus = float(seed), float(MULTIPLIER), float(MODULUS)
    for _ in range(PLOT_POINTS - 1):
        r = multiplier * r % modulus  # park_miller's step: a generator costs more to resume
        a, b, e, c, d, f = coefficients[bisect_right(edges, r)]
        x, y = a * x + b * y + e, c * x + d * y + f
        out.append((floor(scale * x + 0.5), floor(scale * y + 0.5)))
    return list(dict.fromkeys(out))


def _notes(steps: tuple[IFSStep, ...], counts: dict[str, int]) -> tuple[str, ...]:
    floats = [s.k for s in steps if isinstance(s.x, float)]
    notes = [f"r_k = {MULTIPLIER}·r_(k−1) mod {MODULUS}, d_k = ⌊100·r_k/{MODULUS}⌋; "
             "the map is the one whose band holds d_k.",
             "Maps drawn: " + ", ".join(f"{n} ×{c}" for n, c in counts.items()) + "."]
    if floats:
        notes.append(f"From k = {floats[0]} the points are floats (exact ones would need "
                     f"more than {MAX_PLACES} decimal places).")
    notes.append(f"Picture: the first {PLOT_POINTS} points at {PIXELS_PER_UNIT} pixels per "
                 "unit.")
    return tuple(notes)


@algorithm("fractal", "ifs", "Iterated function system (Barnsley fern)",
           summary="Chaos game on Barnsley's fern: the draw, the map chosen and the exact point "
                   "per step.",
           example="--iterations 8 --seed 1", step=ifs_step, pictures=RASTER | ANIMATED,
           slips=IFS)
def ifs(*, iterations: Annotated[NonNegative,
                                 Arg(f"steps after the start point (0 to {MAX_ITERATIONS})")] = 10,
        seed: Annotated[Positive, Arg(f"generator seed r_0 (1 to {MODULUS - 1})")] = 1,
        start: Annotated[ExactPoint, Arg("start point x_0,y_0 (default 0,0)")] = (0, 0),
        max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """The chaos game on Barnsley's fern: which map each step draws, and the point.

    Parameters
    ----------
    iterations : int
        Steps tabulated after the start point.
    seed : int
        r₀, from 1 to 2³¹ − 2.
    start : (Number, Number)
        (x₀, y₀).
    max_steps : int
        Refuse tables longer than this.

    Examples
    --------
    >>> t = ifs(iterations=2, seed=42)
    >>> [(s.d, s.map) for s in t.steps]
    [(None, None), (0, 'f1'), (52, 'f2')]
    """
    if not 1 <= seed < MODULUS:
        raise ParamError("--seed", f"an integer from 1 to {MODULUS - 1}", seed)
    check_iterations(iterations, "--iterations", 0, MAX_ITERATIONS)
    check_length(iterations + 1, max_steps)
    ctx = ChaosStart(start, seed)
    steps = unfold(ifs_step, ctx, iterations + 1)
    counts = {m.name: sum(s.map == m.name for s in steps) for m in FERN}
    return Trace.of(
        f"Barnsley fern (IFS chaos game), seed {seed}, {iterations} steps",
        {"iterations": iterations, "seed": seed, "start": start},
        columns=columns(IFSStep), steps=steps,
        result={"point": (steps[-1].x, steps[-1].y), "counts": counts,
                "pixels": _pixels(start, seed),
                "marks": [{"role": "result", "kind": "point", "step": s.k,
                           "name": f"the row's point (×{PIXELS_PER_UNIT}, over the run's "
                                   "pixels)",
                           "points": [(PIXELS_PER_UNIT * s.x, PIXELS_PER_UNIT * s.y)]}
                          for s in steps]},
        tables=(_maps_table(),), notes=_notes(steps, counts), context=ctx)
