"""A-buffer: per-pixel fragment lists with depth, coverage and opacity, then resolved.

Each surface that reaches a pixel leaves a *fragment* in that pixel's list
(Carpenter's A-buffer, as Hearn & Baker describe it: depth, percent of area
coverage, opacity, intensity, surface).  When every surface is in, each list
is sorted from the nearest fragment to the farthest and composited into the
pixel's intensity.

Fragment model (decisions stated once)
    *Pixel* (x, y) is the unit square centred on the grid point (x, y), as
    the depth buffer's pixel (x, y) is that grid point.  It has N × N
    sub-pixel samples (``--subpixels N``, 1 to 4; ``--samples`` is still read) at
    (x − ½ + (2i + 1)/(2N), y − ½ + (2j + 1)/(2N)), i, j = 0 … N − 1.
    *Coverage* is a mask of the samples inside the surface's projection or
    on its boundary (exact), written top row first (``01/11``); the coverage
    fraction is the number of ones over N².
    *Depth* of a fragment is its plane at the pixel centre,
    z = (−Ax − By − D)/C (the depth buffer's z); the ``nearer`` switch as there.
    *Opacity* α and *intensity* I are per surface (``--opacities``,
    ``--intensities``: one value per surface, each 0 to 1; defaults α = 1 and
    I = 1, 1/2, 1/4, … halving); the background intensity is ``--background``.
    *Resolve*: fragments nearest first (equal depths: the surface listed
    first).  Each sample keeps the share T still seen through what is in
    front of it (T = 1 at the start).  A fragment is seen through
    seen = ΣT/N² over its samples, adds α·I·seen, and leaves T·(1 − α) at its
    samples; the background adds its remaining share times its intensity.
    With one sample and opaque surfaces this is the depth buffer; with full
    coverage it is the "over" operator, I = α·I_f + (1 − α)·I_behind.
    *Grid* the pixels whose samples can meet the projections, at most
    :data:`MAX_SIDE` a side.

Glossary: N samples per side; mask a fragment's covered samples; T a
sample's share still seen; seen the share of the pixel the fragment is seen
through; total the pixel's intensity so far.

Examples
--------
A fully covered pixel: S2 (α = 1/2, I = 1/2) in front of an opaque S1 (I = 1).

>>> h = Fraction(1, 2)
>>> sq = [(-h, -h), (h, -h), (h, h), (-h, h)]
>>> t = abuffer([[(x, y, 1) for x, y in sq], [(x, y, 2) for x, y in sq]],
...             opacities=(1, Fraction(1, 2)))
>>> [(s.surface, s.seen, s.contribution, s.total) for s in t.steps]
... # doctest: +NORMALIZE_WHITESPACE
[('S2', 1, Fraction(1, 4), Fraction(1, 4)),
 ('S1', Fraction(1, 2), Fraction(1, 2), Fraction(3, 4))]
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated, NamedTuple

from cgkit.algorithms.visible.conventions import NEARER, nearest_first
from cgkit.algorithms.visible.scene import (
    Surfaces,
    depth_at,
    grid_table,
    pixel_box,
    pixel_rows,
    plane_constants,
    scene,
    shapes,
    sub,
)
from cgkit.algorithms.visible.slips import ABUFFER
from cgkit.core.conventions import HB, Convention
from cgkit.core.errors import ParamError
from cgkit.core.exact import Number, normalize
from cgkit.core.kinds import NUMBERS, Positive, Real
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, RASTER, algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Constant, Trace, check_length
from cgkit.maths.polygons import locate
from cgkit.maths.space import Plane, Polygon3, projection

MAX_SIDE = 16
"""Largest grid side in pixels."""
MAX_SAMPLES = 4
"""Largest number of samples per pixel side."""

Flat = Sequence[tuple[Number, Number]]


@dataclass(frozen=True, slots=True)
class FragmentStep:
    """One fragment of one pixel's list (or the background), as it is composited."""

    k: int = column("k")
    y: int = column("y", aliases=("scanline", "row"), meaning="the pixel's y")
    x: int = column("x", aliases=("column",), meaning="the pixel's x")
    surface: str = column("fragment", r"\text{fragment}", kind="text",
                          aliases=("surface", "s", "frag"),
                          meaning="the surface the fragment comes from, or the background")
    z: Number | None = column("z", aliases=("depth",),
                              meaning="the fragment's depth at the pixel centre")
    mask: str | None = column("mask", r"\text{mask}", kind="text",
                              aliases=("coveragemask", "bitmask", "samples"),
                              meaning="the samples it covers, top row first")
    coverage: Number | None = column("coverage", r"\text{coverage}",
                                     aliases=("cov", "area", "%"),
                                     meaning="the share of the samples it covers")
    opacity: Number | None = column("α", r"\alpha", aliases=("α", "alpha", "opacity", "a"),
                                    meaning="the surface's opacity")
    intensity: Number = column("I", aliases=("intensity", "i"),
                               meaning="the surface's (or the background's) intensity")
    seen: Number = column("seen", r"\text{seen}", aliases=("visible", "t", "share"),
                          meaning="the share of the pixel it is seen through")
    contribution: Number = column("α·I·seen", r"\alpha I \cdot \text{seen}",
                                  aliases=("contribution", "αi·seen", "αiseen", "added"),
                                  meaning="what it adds to the pixel's intensity")
    total: Number = column("pixel I", r"I_{\text{pixel}}",
                           aliases=("total", "pixel", "ipixel", "sum"),
                           meaning="the pixel's intensity so far")


def offsets(n: int) -> list[Fraction]:
    """The sample offsets from the pixel centre along one axis, increasing.

    Examples
    --------
    >>> offsets(2)
    [Fraction(-1, 4), Fraction(1, 4)]
    """
    return [Fraction(2 * i + 1, 2 * n) - Fraction(1, 2) for i in range(n)]


def mask_of(flat: Flat, x: int, y: int, n: int) -> tuple[bool, ...]:
    """Which samples of pixel (x, y) the projection covers, top row first, left to right."""
    # The offsets are (2i + 1 − n)/(2n): sample (x + dx, y + dy) is in the projection
    # exactly when (2n·x + 2i + 1 − n, …) is in it scaled by 2n, a test on integers with
    # no fraction made per sample.
    steps = [2 * i + 1 - n for i in range(n)]
    scaled = [(2 * n * a, 2 * n * b) for a, b in flat]
    return tuple(locate((2 * n * x + dx, 2 * n * y + dy), scaled) != "outside"
                 for dy in reversed(steps) for dx in steps)


def mask_text(mask: Sequence[bool], n: int) -> str:
    """``01/11``: the mask's rows, top first.

    Examples
    --------
    >>> mask_text((False, True, True, True), 2)
    '01/11'
    """
    return "/".join("".join("1" if b else "0" for b in mask[r * n:(r + 1) * n])
                    for r in range(n))


def mask_bits(text: str, n: int) -> tuple[bool, ...]:
    """The samples a mask ``01/11`` covers (a mask of the wrong size is refused).

    Examples
    --------
    >>> mask_bits("01/11", 2)
    (False, True, True, True)
    """
    rows = text.strip().split("/")
    if len(rows) != n or any(len(r) != n or set(r) - {"0", "1"} for r in rows):
        raise ValueError(text)
    return tuple(c == "1" for r in rows for c in r)


class Fragment(NamedTuple):
    """Where the resolve is at one row: the pixel, the fragment's surface (None: the
    background) and T, each sample's share still seen before the fragment."""

    y: int
    x: int
    surface: int | None
    share: tuple[Fraction, ...]
    first: bool


class Resolve(NamedTuple):
    """The A-buffer's context: the projections and planes, the samples, each surface's
    intensity and opacity, the background, and the fragments in resolve order."""

    flats: tuple[Flat, ...]
    planes: tuple[Plane, ...]
    samples: int
    level: tuple[Number, ...]
    alpha: tuple[Number, ...]
    background: Number
    fragments: tuple[Fragment, ...]


def abuffer_step(r: Resolve, prev: FragmentStep | None, k: int, work: Work) -> FragmentStep:
    """Row k: the fragment's depth and mask, the share it is seen through, what it adds and
    the pixel's intensity so far (the row before's, within one pixel).

    Examples
    --------
    >>> h = Fraction(1, 2)
    >>> sq = [(-h, -h), (h, -h), (h, h), (-h, h)]
    >>> t = abuffer([[(x, y, 1) for x, y in sq], [(x, y, 2) for x, y in sq]],
    ...             opacities=(1, h))
    >>> from cgkit.core.steps import PLAIN
    >>> abuffer_step(t.context, t.steps[0], 1, PLAIN).total
    Fraction(3, 4)
    """
    f, n2 = r.fragments[k], r.samples * r.samples
    i = f.surface
    y = work("y", lambda: f.y)
    x = work("x", lambda: f.x)
    name = work("surface", lambda: "background" if i is None else f"S{i + 1}")
    if i is None:
        z = work("z", lambda: None)
        mask, coverage = work("mask", lambda: None), work("coverage", lambda: None)
        opacity = work("opacity", lambda: None)
        intensity = work("intensity", lambda: r.background)
        seen = work("seen", lambda: normalize(sum(f.share, Fraction(0)) / n2))
        part = work("contribution", lambda: normalize(Fraction(seen) * Fraction(intensity)))
    else:
        z = work("z", lambda: depth_at(r.planes[i], x, y))
        mask = work("mask", lambda: mask_text(mask_of(r.flats[i], x, y, r.samples), r.samples))
        coverage = work("coverage", lambda: normalize(Fraction(sum(mask_bits(mask, r.samples)),
                                                               n2)))
        opacity = work("opacity", lambda: r.alpha[i])
        intensity = work("intensity", lambda: r.level[i])
        seen = work("seen", lambda: normalize(sum(
            (t for t, b in zip(f.share, mask_bits(mask, r.samples), strict=True) if b),
            Fraction(0)) / n2))
        part = work("contribution", lambda: normalize(Fraction(opacity) * Fraction(intensity)
                                                      * Fraction(seen)))
    total = work("total", lambda: normalize(part + (0 if f.first or prev is None
                                                    else prev.total)))
    return FragmentStep(k, y, x, name, z, mask, coverage, opacity, intensity, seen, part,
                        total)


def fragments(conv: Convention, flats: Sequence[Flat], planes: Sequence[Plane], samples: int,
              alpha: Sequence[Number], box: tuple[int, int, int, int]) -> list[Fragment]:
    """Every pixel's fragments nearest first, each with the shares T it is seen through,
    and a background row where something of the background is still seen."""
    out: list[Fragment] = []
    for y in range(box[3], box[1] - 1, -1):
        for x in range(box[0], box[2] + 1):
            masks = {i: m for i in range(len(flats)) if any(m := mask_of(flats[i], x, y,
                                                                         samples))}
            share = (Fraction(1),) * (samples * samples)  # T at each sample
            for n, (_, i) in enumerate(nearest_first(conv, [(depth_at(planes[i], x, y), i)
                                                            for i in masks])):
                out.append(Fragment(y, x, i, share, n == 0))
                # What the fragment lets through at its samples is seen by those behind.
                through = Fraction(1 - alpha[i])
                share = tuple(t * through if b else t
                              for t, b in zip(share, masks[i], strict=True))
            if masks and any(share):
                out.append(Fragment(y, x, None, share, False))
    return out


def _per_surface(values: tuple[Number, ...] | None, default: Sequence[Number], n: int,
                 flag: str) -> tuple[Number, ...]:
    chosen = tuple(default[:n]) if values is None else values
    if len(chosen) != n or not all(0 <= v <= 1 for v in chosen):
        raise ParamError(flag, f"{n} value{'s' if n > 1 else ''} from 0 to 1, one per surface",
                         ",".join(str(v) for v in chosen))
    return tuple(normalize(Fraction(v)) for v in chosen)


PerSurface = Annotated[tuple[Number, ...] | None, NUMBERS]


@algorithm("visible", "abuffer", "A-buffer",
           summary="A-buffer: each pixel's fragments (depth, coverage mask, opacity) sorted "
                   "nearest first and composited into the pixel intensity; the intensity and "
                   "nearest-fragment buffers.",
           example="'0,0,1 2,0,1 2,2,1 0,2,1' '0,0,3 2,0,3 0,2,3' --intensities 1,1/2 "
                   "--opacities 1,1/2",
           switches=(NEARER,), step=abuffer_step, pictures=RASTER | ANIMATED,
           slips=ABUFFER)
def abuffer(surfaces: Surfaces, *,
            intensities: Annotated[PerSurface, Arg(
                "each surface's intensity 0..1, 'I1,I2,...' (default 1, 1/2, 1/4, …)",
                ("--intensity",))] = None,
            opacities: Annotated[PerSurface, Arg(
                "each surface's opacity α 0..1, 'A1,A2,...' (default 1 each)",
                ("--opacity",))] = None,
            subpixels: Annotated[Positive, Arg(
                f"N: N×N samples per pixel (1 to {MAX_SAMPLES})", ("--samples",))] = 2,
            background: Annotated[Real, Arg("the background intensity 0..1")] = 0,
            convention: Convention = HB, max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """The A-buffer for any number of surfaces: fragment lists and their resolve.

    Parameters
    ----------
    surfaces : sequence of polygons of (x, y, z)
        Planar polygons, not edge-on, S1 first.
    intensities, opacities : tuple of numbers or None
        One value from 0 to 1 per surface (defaults: I = 1, 1/2, 1/4, …; α = 1).
    subpixels : int
        N, for N × N samples per pixel (1 to 4).
    background : number
        The background intensity, 0 to 1.
    convention : Convention
        Uses ``nearer``.
    max_steps : int
        Refuse traces longer than this.

    Examples
    --------
    One sample per pixel and opaque surfaces: the nearest surface's intensity, as a
    depth buffer would draw it.

    >>> t = abuffer([((0, 0, 1), (2, 0, 1), (2, 2, 1), (0, 2, 1)),
    ...              ((1, 0, 3), (2, 0, 3), (2, 1, 3), (1, 1, 3))], subpixels=1)
    >>> print("\\n".join(" ".join(map(str, r)) for r in t.result["intensity_buffer"]))
    1 1 1
    1 1/2 1/2
    1 1/2 1/2
    """
    samples = subpixels
    if not 1 <= samples <= MAX_SAMPLES:
        raise ParamError("--subpixels", f"1 to {MAX_SAMPLES} samples per pixel side", samples)
    if not 0 <= background <= 1:
        raise ParamError("--background", "an intensity from 0 to 1", background)
    polys, planes = scene(surfaces)
    count = len(polys)
    level = _per_surface(intensities, [Fraction(1, 2**i) for i in range(count)], count,
                         "--intensities")
    alpha = _per_surface(opacities, [1] * count, count, "--opacities")
    flats = tuple(projection(s) for s in polys)
    edge = Fraction(1, 2) - Fraction(1, 2 * samples)  # outermost sample's distance from centre
    box = pixel_box([p for f in flats for p in f], MAX_SIDE, edge)
    xmin, ymin, xmax, ymax = box
    check_length((xmax - xmin + 1) * (ymax - ymin + 1) * (count + 1), max_steps)
    frags = fragments(convention, flats, planes, samples, alpha, box)
    ctx = Resolve(flats, tuple(planes), samples, level, alpha, normalize(Fraction(background)),
                  tuple(frags))
    return _trace(polys, box, unfold(abuffer_step, ctx, len(frags)), ctx, convention)


def _constants(polys: list[Polygon3], r: Resolve) -> tuple[Constant, ...]:
    off = offsets(r.samples)
    return (*plane_constants(polys, r.planes),
            Constant("samples", "N²", "N^2", "N·N", r.samples * r.samples,
                     note="samples per pixel, at offsets " + ", ".join(str(o) for o in off)
                          + " from the centre"),
            *(Constant(f"I{i}", f"I{sub(i)}", f"I_{i}", "", v, note=f"intensity of S{i}")
              for i, v in enumerate(r.level, 1)),
            *(Constant(f"alpha{i}", f"α{sub(i)}", rf"\alpha_{i}", "", v,
                       note=f"opacity of S{i}") for i, v in enumerate(r.alpha, 1)))


def _trace(polys: list[Polygon3], box: tuple[int, int, int, int],
           steps: tuple[FragmentStep, ...], r: Resolve, conv: Convention) -> Trace:
    xmin, ymin, xmax, ymax = box
    xs, rows = range(xmin, xmax + 1), range(ymax, ymin - 1, -1)
    shade = {(s.x, s.y): s.total for s in steps}
    front = {(s.x, s.y): s.surface for s in reversed(steps) if s.surface != "background"}
    shade_rows = [[shade.get((x, y), r.background) for x in xs] for y in rows]
    front_rows = [[front.get((x, y), "·") for x in xs] for y in rows]
    n = len(polys)
    pixels = [(x, y) for y in rows for x in xs if (x, y) in front]
    return Trace.of(
        f"A-buffer: {n} surface{'s' if n > 1 else ''}, {r.samples}×{r.samples} samples, "
        f"x {xmin}..{xmax}, y {ymin}..{ymax}",
        {"surfaces": tuple(polys), "intensities": r.level, "opacities": r.alpha,
         "subpixels": r.samples, "background": r.background},
        constants=_constants(polys, r), columns=columns(FragmentStep), steps=steps,
        result={"pixels": pixels, "intensity_buffer": shade_rows, "front_buffer": front_rows,
                "planes": list(r.planes), "bounds": box, "shapes": shapes(polys),
                "pixel_steps": pixel_rows(pixels, (((s.x, s.y), s.k) for s in steps
                                                   if s.surface != "background"))},
        tables=(grid_table("intensity", "Resolved intensities (top row first)", xs, rows,
                           shade_rows),
                grid_table("front", "Nearest fragment of each pixel", xs, rows, front_rows,
                           "text")),
        notes=(f"Nearer = {conv[NEARER]} z; fragments are composited nearest first; a mask "
               "lists the samples top row first; '·' is a pixel with no fragment "
               "(background).",
               "seen = ΣT/N² over the fragment's samples, T the share still seen there; the "
               "background row is left out when nothing of it is seen."), context=r)
