"""Supersampling: n × n sub-pixels per pixel, counted (box mask) and weighted.

Decisions stated once
    *Sub-pixels.*  Pixel (x, y) is split into n × n sub-pixels; sub-pixel
    (a, b) (column a from the left, row b from the top) has its centre at
    (x − ½ + (2a + 1)/(2n), y + ½ − (2b + 1)/(2n)).
    *Covered*: the centre lies inside the closed shape or on its boundary
    (exact test; the shape is the thick line or polygon of
    :mod:`cgkit.algorithms.antialias.coverage`).
    *Intensity* (box mask) I = c/n² for c covered sub-pixels.
    *Weighted mask* w(a, b) = C(n − 1, a)·C(n − 1, b): for n = 3 Hearn &
    Baker's 1-2-1 / 2-4-2 / 1-2-1 (sum 16); I_w = (sum of the covered
    weights) / (sum of all weights).  ``--mask`` gives any other n × n mask
    as it is printed, top row first (``'1 2 2 1; 2 3 3 2; 2 3 3 2; 1 2 2 1'``,
    total 32); its side is n.  Weights are exact non-negative numbers, not
    all zero.  A second table writes every pixel's weighted sum out,
    W = w + w + … over its covered sub-pixels, and I_w = W/ΣW.
    *Rows* are the pixels with at least one covered sub-pixel, column by
    column (x, then y ascending): row k's pixel is the next such pixel after
    row k−1's (:func:`super_step`), then its pattern, c, I, W and I_w, each
    from the one before.

Glossary: n sub-pixels per side; c covered count; W covered weight; ΣW the
mask's total weight; I box intensity; I_w weighted intensity; pattern the
covered sub-pixels as a 0/1 matrix, top row first (as drawn).

Examples
--------
A line of width 1 from (0, 0) to (4, 2) on a 3 × 3 grid:

>>> t = supersample(((0, 0), (4, 2)))
>>> [(s.x, s.y, s.count, str(s.intensity), str(s.weighted)) for s in t.steps[:3]]
[(0, 0, 6, '2/3', '3/4'), (0, 1, 1, '1/9', '1/16'), (1, 0, 5, '5/9', '5/8')]
>>> t.steps[2].pattern  # (1, 0): centres on the line's lower edge count as covered
((1, 1, 1), (1, 1, 0), (0, 0, 0))

A 4 × 4 mask of the notes, total 32, on a square covering pixel (0, 0)'s
four central sub-pixels: W = 3 + 3 + 3 + 3 = 12, I_w = 12/32 = 3/8 (the box
gives 4/16 = 1/4).

>>> notes = parse_mask("1 2 2 1; 2 3 3 2; 2 3 3 2; 1 2 2 1")
>>> s = supersample(((-0.25, -0.25), (0.25, -0.25), (0.25, 0.25), (-0.25, 0.25)),
...                 mask=notes).steps[0]
>>> s.count, s.intensity, s.weight, s.weighted
(4, Fraction(1, 4), 12, Fraction(3, 8))
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from fractions import Fraction
from functools import cache
from math import comb
from typing import Annotated, NamedTuple

from cgkit.algorithms.antialias.constraints import ANTIALIAS
from cgkit.algorithms.antialias.coverage import (
    HALF,
    Candidates,
    ShapePoints,
    Width,
    rows_until_done,
    shape_of,
    shape_shapes,
)
from cgkit.algorithms.antialias.slips import SUPERSAMPLE
from cgkit.core.errors import ParamError
from cgkit.core.exact import EXACT, Number, normalize
from cgkit.core.kinds import Kind, Positive, parse_image, spell_image
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, RASTER, algorithm
from cgkit.core.steps import Work
from cgkit.core.trace import DEFAULT_MAX_STEPS, Column, Constant, Expr, Table, Trace
from cgkit.maths.polygons import Point, locate

MAX_N = 16
"""Largest sub-pixel grid side (16 × 16 = 256 sub-pixels per pixel)."""

Weights = tuple[tuple[Number, ...], ...]
Pattern = tuple[tuple[int, ...], ...]


def parse_mask(text: str) -> Weights:
    """``'1 2 1; 2 4 2; 1 2 1'``: a square mask of exact weights >= 0, not all zero.

    Examples
    --------
    >>> parse_mask("1 2; 2 1/2")
    ((1, 2), (2, Fraction(1, 2)))
    """
    weights = parse_image(text)
    if (len(weights) != len(weights[0]) or len(weights) > MAX_N
            or any(w < 0 for row in weights for w in row) or not any(map(any, weights))):
        raise ValueError(text)
    return weights


def _show_mask(mask: Weights | None) -> str:
    """A mask as a handout shows it; none given is the binomial mask."""
    return "the binomial mask" if mask is None else spell_image(mask)


MASK = Kind("mask", "'W W; W W'",
            f"a square weighting mask 'W W; W W' (top row first, rows separated by ;, at "
            f"most {MAX_N}×{MAX_N}, weights >= 0 and not all 0)", parse_mask, spell_image,
            show=_show_mask, matrix=True)


PIXEL_X = ("xk", "pixelx", "xpixel")
PIXEL_Y = ("yk", "pixely", "ypixel")


@dataclass(frozen=True, slots=True)
class SuperStep:
    """One pixel: its covered sub-pixels, the box and the weighted intensity."""

    k: int = column("k")
    x: int = column("x", aliases=PIXEL_X, meaning="x of the pixel")
    y: int = column("y", aliases=PIXEL_Y, meaning="y of the pixel")
    pattern: tuple[tuple[int, ...], ...] = column(
        "covered", r"\text{covered}", kind="matrix",
        aliases=("pattern", "subpixels", "coveredsubpixels", "mask", "samples"),
        meaning="the covered sub-pixels as a 0/1 matrix, top row first")
    count: int = column("c", aliases=("count", "covered#", "n", "hits", "coveredcount"),
                        meaning="how many sub-pixels are covered")
    intensity: Number = column("I = c/n²", "I = c/n^2",
                               aliases=("i", "intensity", "i=c/n2", "c/n2", "ibox", "box"),
                               meaning="the box-mask intensity c/n²")
    weight: Number = column("W", aliases=("w", "weight", "coveredweight", "sumw",
                                          "weightedsum"),
                         meaning="the weights of the covered sub-pixels, summed")
    weighted: Number = column("I_w = W/ΣW", r"I_w = W/\Sigma W",
                              aliases=("iw", "iw=w/σw", "w/σw", "weighted", "iweighted"),
                              meaning="the weighted-mask intensity W/ΣW")


class Sampling(NamedTuple):  # not a dataclass: cheaper to create at import (cold start)
    """What every row works from: the shape, the pixels it may meet, n and the mask."""

    shape: tuple[Point, ...]
    candidates: Candidates
    n: int
    weights: Weights

    @property
    def total(self) -> Number:
        """ΣW, the mask's total weight."""
        return normalize(sum(w for row in self.weights for w in row))  # exact: int or Fraction

    def after(self, prev: SuperStep | None,
              covered: Callable[[int, int], Pattern] | None = None) -> tuple[int, int]:
        """The first pixel after ``prev``'s (column by column) with a covered sub-pixel;
        ``covered`` gives a pixel's pattern (default :func:`pattern`)."""
        def hit(x: int, y: int) -> bool:
            found = pattern(self.shape, x, y, self.n) if covered is None else covered(x, y)
            return any(map(any, found))

        return self.candidates.after(None if prev is None else (prev.x, prev.y), hit)


def binomial_mask(n: int) -> tuple[tuple[int, ...], ...]:
    """The weighted mask C(n − 1, a)·C(n − 1, b).

    Examples
    --------
    >>> binomial_mask(3)
    ((1, 2, 1), (2, 4, 2), (1, 2, 1))
    """
    row = [comb(n - 1, i) for i in range(n)]
    return tuple(tuple(r * c for c in row) for r in row)


def centre(x: int, y: int, a: int, b: int, n: int) -> Point:
    """The centre of sub-pixel (a, b) of pixel (x, y): a from the left, b from the top."""
    return (normalize(x - HALF + Fraction(2 * a + 1, 2 * n)),
            normalize(y + HALF - Fraction(2 * b + 1, 2 * n)))


def pattern(poly: Sequence[Point], x: int, y: int, n: int) -> Pattern:
    """1 where the sub-pixel's centre is inside the closed shape, top row first.

    Each centre is tested in integers, the shape and the centres scaled by
    2n·(the shape's common denominator): a positive scale changes no inside,
    boundary or outside answer, and no Fraction is built per centre.

    Examples
    --------
    >>> from cgkit.algorithms.antialias.coverage import thick_line
    >>> pattern(thick_line((0, 0), (4, 2), 1), 1, 0, 3)
    ((1, 1, 1), (1, 1, 0), (0, 0, 0))
    """
    scale = 2 * n * math.lcm(*(Fraction(c).denominator for v in poly for c in v))
    shape = [(int(v[0] * scale), int(v[1] * scale)) for v in poly]
    unit = scale // (2 * n)  # centre(x, y, a, b, n)·scale, in steps of 1/(2n)
    left, top = (2 * n * x - n + 1) * unit, (2 * n * y + n - 1) * unit
    return tuple(tuple(int(locate((left + 2 * a * unit, top - 2 * b * unit), shape) != "outside")
                       for a in range(n)) for b in range(n))


def super_step(ctx: Sampling, prev: SuperStep | None, k: int, work: Work) -> SuperStep:
    """Row k: the next covered pixel, its covered sub-pixels, then c, I, W and I_w from them.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> from cgkit.algorithms.antialias.coverage import thick_line
    >>> shape = thick_line((0, 0), (4, 2), 1)
    >>> ctx = Sampling(shape, Candidates.of(shape, 100), 3, binomial_mask(3))
    >>> super_step(ctx, super_step(ctx, super_step(ctx, None, 0, PLAIN), 1, PLAIN), 2, PLAIN)
    ... # doctest: +NORMALIZE_WHITESPACE
    SuperStep(k=2, x=1, y=0, pattern=((1, 1, 1), (1, 1, 0), (0, 0, 0)), count=5,
              intensity=Fraction(5, 9), weight=10, weighted=Fraction(5, 8))
    """
    n = ctx.n
    patterns: dict[tuple[int, int], Pattern] = {}  # the row's pixel's, found while seeking it

    def covered(x: int, y: int) -> Pattern:
        if (x, y) not in patterns:
            patterns[x, y] = pattern(ctx.shape, x, y, n)
        return patterns[x, y]

    pixel = cache(lambda: ctx.after(prev, covered))
    x = work("x", lambda: pixel()[0])
    y = work("y", lambda: pixel()[1])
    pat = work("pattern", lambda: covered(x, y))
    count = work("count", lambda: sum(map(sum, pat)))
    intensity = work("intensity", lambda: normalize(Fraction(count, n * n)))
    weight = work("weight", lambda: normalize(sum(  # exact weights: int or Fraction
        ctx.weights[b][a] for b in range(n) for a in range(n) if pat[b][a])))
    weighted = work("weighted", lambda: normalize(Fraction(weight) / Fraction(ctx.total)))
    return SuperStep(k, x, y, pat, count, intensity, weight, weighted)


@algorithm("antialias", "supersample", "Supersampling (box and weighted masks)",
           summary="Supersampling: per pixel, the n×n sub-pixel centres inside a thick line or "
                   "polygon, I = c/n² and the weighted-mask intensity (1-2-1 / 2-4-2 / 1-2-1 "
                   "for n = 3, or any --mask) with its weighted sum written out.",
           example="0,0 4,2 --width 1 --subpixels 3", step=super_step,
           pictures=RASTER | ANIMATED, constraints=ANTIALIAS, slips=SUPERSAMPLE)
def supersample(points: ShapePoints, *, width: Width = None,
                subpixels: Annotated[Positive, Arg("sub-pixels per side n (default 3)",
                                                   ("--n",))] = 3,
                mask: Annotated[Weights | None, MASK,
                                Arg("a weighting mask 'W W; W W', top row first (its side "
                                    "is n; default the binomial mask)")] = None,
                max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Supersample a thick line (two points) or a polygon on an n × n sub-pixel grid.

    Parameters
    ----------
    points : sequence of points
        A line's two endpoints, or a simple polygon's vertices.
    width : Number, optional
        A line's width w (vertical span for |m| ≤ 1; default 1).
    subpixels : int
        Sub-pixels per side n (1 to 16); with a mask, its side (3, the default,
        is then ignored).
    mask : matrix of Number, optional
        The weights w(a, b), top row first; default C(n − 1, a)·C(n − 1, b).
    max_steps : int
        Refuse shapes meeting more pixels than this.

    Examples
    --------
    The unit square [0, 1]² covers a quarter of pixel (0, 0):

    >>> t = supersample(((0, 0), (1, 0), (1, 1), (0, 1)), subpixels=2)
    >>> [(s.x, s.y, s.pattern, s.intensity) for s in t.steps[:2]]
    [(0, 0, ((0, 1), (0, 0)), Fraction(1, 4)), (0, 1, ((0, 0), (0, 1)), Fraction(1, 4))]
    """
    n = _side(subpixels, mask)
    shape = shape_of(points, width)
    weights = binomial_mask(n) if mask is None else _checked(mask)
    ctx = Sampling(shape.vertices, Candidates.of(shape.vertices, max_steps), n, weights)
    total = ctx.total
    steps = rows_until_done(super_step, ctx, len(ctx.candidates.pixels))
    constants = (
        *shape.constants,
        Constant("n", "n", "n", "", n, note="sub-pixels per side"),
        Constant("samples", "n²", "n^2", "", n * n, Expr("{n}·{n}", (("n", n),)),
                 note="sub-pixels per pixel; I = c / n²"),
        _total_constant(n, weights, total, mask is None),
    )
    return Trace.of(
        f"Supersampling {n}×{n}: {shape.description.split(':')[0]}",
        {**shape.params, "subpixels": n, **({} if mask is None else {"mask": weights})},
        constants=constants, columns=columns(SuperStep), steps=steps,
        result={"pixels": [(s.x, s.y) for s in steps],
                "intensity": [(s.x, s.y, s.intensity) for s in steps],
                "intensities": [(s.x, s.y, s.intensity) for s in steps],
                "weighted": [(s.x, s.y, s.weighted) for s in steps],
                "shapes": shape_shapes(shape),
                "pixel_steps": list(range(len(steps))),
                "intensity_steps": list(range(len(steps)))},
        tables=(_mask_table(weights, total), _sums_table(steps, weights, total)),
        notes=(f"Shape: {shape.description}.",
               "A sub-pixel is covered when its centre is inside the shape or on its boundary; "
               "covered rows are listed top row first."),
        context=ctx)


def _side(subpixels: int, mask: Weights | None) -> int:
    """n: the mask's side, else ``--subpixels``; a mask and a different ``--subpixels`` clash."""
    n = subpixels if mask is None else len(mask)
    if mask is not None and subpixels not in (3, n):  # 3 is the default, not a choice
        raise ParamError("--subpixels", f"{n}, the side of the mask (or leave it out)",
                         subpixels)
    if not 1 <= n <= MAX_N:
        raise ParamError("--subpixels", f"a sub-pixel grid side from 1 to {MAX_N}", n)
    return n


def _checked(mask: Weights) -> Weights:
    """A mask given from Python is held to the rules the command line's parser applies."""
    try:
        return parse_mask(spell_image(mask))
    except (ValueError, ArithmeticError):
        raise ParamError("--mask", MASK.expected, spell_image(mask)) from None


def _total_constant(n: int, weights: Weights, total: Number, binomial: bool) -> Constant:
    """ΣW: (2^(n−1))² for the binomial mask, else the mask's row sums added."""
    if binomial:
        return Constant("mask_total", "ΣW", r"\Sigma W", "(Σₐ C(n − 1, a))²", total,
                        Expr("{s}²", (("s", 2 ** (n - 1)),)), note="I_w = W / ΣW")
    sums = [normalize(sum(Fraction(w) for w in row)) for row in weights]
    return Constant("mask_total", "ΣW", r"\Sigma W", "the mask's weights added, row by row",
                    total, Expr(" + ".join(f"{{r{b}}}" for b in range(n)),
                                tuple((f"r{b}", v) for b, v in enumerate(sums))),
                    note="I_w = W / ΣW")


def _mask_table(weights: Weights, total: Number) -> Table:
    """The mask as given (or the binomial one), row by row, top row first."""
    return Table("mask", f"Weighted mask, ΣW = {EXACT.format(total)}",
                 (Column("b", "row", r"\text{row}"),
                  Column("weights", "weights", r"\text{weights}", "matrix")),
                 tuple({"b": b, "weights": row} for b, row in enumerate(weights)))


def _sums_table(steps: Sequence[SuperStep], weights: Weights, total: Number) -> Table:
    """Every pixel's weighted sum written out: the covered weights, top row first."""
    rows = []
    for s in steps:
        covered = [weights[b][a] for b, line in enumerate(s.pattern)
                   for a, hit in enumerate(line) if hit]
        terms = " + ".join(f"{{w{i}}}" for i in range(len(covered))) or "0"
        rows.append({"k": s.k, "pixel": (s.x, s.y),
                     "sum": Expr(terms, tuple((f"w{i}", w) for i, w in enumerate(covered))),
                     "weight": s.weight,
                     "ratio": Expr("{w} / {t}", (("w", s.weight), ("t", total))),
                     "weighted": s.weighted})
    return Table("sums", "Weighted sums: W over the covered sub-pixels, I_w = W/ΣW",
                 (Column("k", "k", "k"), Column("pixel", "pixel", r"\text{pixel}", "point"),
                  Column("sum", "W =", "W =", "expr"), Column("weight", "W", "W"),
                  Column("ratio", "W/ΣW", r"W/\Sigma W", "expr"),
                  Column("weighted", "I_w", "I_w")), tuple(rows))
