"""Escape-time iteration of z ↦ z² + c: is c in the Mandelbrot set, z₀ in the Julia set of c?

Decisions stated once
    *Iteration.*  z_{k+1} = z_k² + c, in real and imaginary parts
    x_{k+1} = x_k² − y_k² + a, y_{k+1} = 2·x_k·y_k + b for c = a + bi.  The
    Mandelbrot test starts from z₀ = 0 (so z₁ = c); the Julia test from the
    given z₀ with c fixed.
    *Bail-out.*  z escapes at the first k with |z_k|² = x_k² + y_k² > 4
    (|z| > 2); the comparison is strict, so |z|² = 4 exactly does not
    escape (c = −2 stays on the circle and is in the Mandelbrot set).  No
    escape by k = N (``--iterations``) is reported as "bounded after N".
    The table stops at the escaping row.
    *Exactness.*  Rational c and z₀ give exact fractions while x_k, y_k and
    |z_k|² have at most 16 decimal places (:mod:`cgkit.algorithms.fractal.common`);
    squaring doubles the digits each step, so from then on the iteration
    continues in floats and a note says from which k.
    *Input.*  Complex numbers are written ``A+Bi`` (``-1+0.5i``, ``1/4``,
    ``0.3-0.5i``); a lone negative imaginary is ``0-i`` on the command line.

Glossary: k iteration; z_k = x_k + i·y_k (columns ``re``, ``im``); c = a + bi;
r2 = |z_k|².

Examples
--------
>>> [(s.k, s.re, s.r2, s.escaped) for s in mandelbrot((1, 0)).steps]
[(0, 0, 0, 'no'), (1, 1, 1, 'no'), (2, 2, 4, 'no'), (3, 5, 25, 'yes')]
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Annotated, Any

from cgkit.algorithms.fractal.common import MAX_PLACES, check_iterations, exact_enough
from cgkit.algorithms.fractal.slips import JULIA, MANDELBROT
from cgkit.core.exact import EXACT, Number, normalize
from cgkit.core.kinds import Complex, NonNegative
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, FIGURE, algorithm
from cgkit.core.steps import PLAIN, Work, unfold_while
from cgkit.core.trace import DEFAULT_MAX_STEPS, Constant, Trace, check_length

BAILOUT = 4
"""z escapes when |z|² > BAILOUT."""

MAX_ITERATIONS = 1000



@dataclass(frozen=True, slots=True)
class EscapeStep:
    """One iterate z_k = x_k + i·y_k, its |z_k|² and whether it is beyond the bail-out."""

    k: int = column("k")
    re: Number = column("Re zₖ", r"\operatorname{Re} z_k",
                        aliases=("re", "rez", "rezk", "x", "xk", "real"),
                        meaning="the real part x_k of z_k")
    im: Number = column("Im zₖ", r"\operatorname{Im} z_k",
                        aliases=("im", "imz", "imzk", "y", "yk", "imaginary", "imag"),
                        meaning="the imaginary part y_k of z_k")
    r2: Number = column("|zₖ|²", "|z_k|^2", aliases=("|z|2", "|zk|2", "r2", "modulus2", "x2+y2"),
                        meaning="|z_k|² = x_k² + y_k²")
    escaped: str = column("|zₖ|² > 4", "|z_k|^2 > 4", kind="text",
                          aliases=("escaped", "escape", "|z|2>4", "|z|>2", "out"),
                          meaning="whether |z_k|² exceeds the bail-out 4")


@dataclass(frozen=True, slots=True)
class Orbit:
    """The iteration's context: where it starts, the constant c and the last k tried."""

    z0: Complex
    c: Complex
    iterations: int

    def more(self, prev: EscapeStep | None) -> bool:
        """Is there a row after ``prev``?  Not after an escape, nor past the last k."""
        return prev is None or (prev.escaped == "no" and prev.k < self.iterations)


def square_plus_c(z: Complex, c: Complex) -> Complex:
    """z² + c in real and imaginary parts: (x² − y² + a, 2·x·y + b)."""
    (x, y), (a, b) = z, c
    return x * x - y * y + a, 2 * x * y + b


def iterate(ctx: Orbit, prev: EscapeStep | None) -> Complex:
    """z_k: z₀, or z_{k−1}² + c; in floats once an exact z_k would be too long (see common).

    Examples
    --------
    >>> iterate(Orbit((0, 0), (1, 0), 5), EscapeStep(2, 2, 0, 4, "no"))
    (5, 0)
    """
    x, y = ctx.z0 if prev is None else square_plus_c((prev.re, prev.im), ctx.c)
    if not exact_enough(x, y, x * x + y * y):
        return float(x), float(y)
    return normalize(x), normalize(y)


def escape_step(ctx: Orbit, prev: EscapeStep | None, k: int, work: Work) -> EscapeStep:
    """Row k: z_k from the previous row's z, then |z_k|² and the bail-out test.

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> escape_step(Orbit((0, 0), (0, 1), 20), EscapeStep(1, 0, 1, 1, "no"), 2, PLAIN)
    EscapeStep(k=2, re=-1, im=1, r2=2, escaped='no')
    """
    re = work("re", lambda: iterate(ctx, prev)[0])
    im = work("im", lambda: iterate(ctx, prev)[1])
    r2 = work("r2", lambda: normalize(re * re + im * im))
    escaped = work("escaped", lambda: "yes" if r2 > BAILOUT else "no")
    return EscapeStep(k, re, im, r2, escaped)


def orbit(z0: Complex, c: Complex, n: int) -> Iterator[EscapeStep]:
    """z_0, z_1, ... up to z_n, stopping at the first |z_k|² > 4.

    Examples
    --------
    >>> [(s.re, s.im) for s in orbit((0, 0), (0, 1), 3)]
    [(0, 0), (0, 1), (-1, 1), (0, -1)]
    """
    ctx, prev = Orbit(z0, c, n), None
    for k in itertools.count():
        if not ctx.more(prev):
            return
        prev = escape_step(ctx, prev, k, PLAIN)
        yield prev


def escape_time(z0: Complex, c: Complex, n: int) -> int | None:
    """The first k with |z_k|² > 4, or None if z_0..z_n all stay within.

    Examples
    --------
    >>> escape_time((0, 0), (-2, 0), 50), escape_time((0, 0), (1, 0), 50)
    (None, 3)
    """
    for step in orbit(z0, c, n):
        if step.escaped == "yes":
            return step.k
    return None


def spell(z: Complex) -> str:
    """``-1+0.5i`` as typed on the command line.

    Examples
    --------
    >>> from fractions import Fraction
    >>> spell((-1, Fraction(1, 2))), spell((0, -1)), spell((Fraction(1, 4), 0))
    ('-1+0.5i', '0-1i', '0.25')
    """
    re_, im = (EXACT.format(v) for v in z)
    if z[1] == 0:
        return re_
    return f"{re_}{'' if im.startswith('-') else '+'}{im}i"


def _notes(who: str, verdict: str, steps: tuple[EscapeStep, ...]) -> tuple[str, ...]:
    floats = [s.k for s in steps if isinstance(s.re, float)]
    notes = [f"{who}: {verdict}.",
             "x_{k+1} = x_k² − y_k² + a, y_{k+1} = 2·x_k·y_k + b; escape when x² + y² > 4."]
    if floats:
        notes.append(f"From k = {floats[0]} the values are floats (exact ones would need "
                     f"more than {MAX_PLACES} decimal places).")
    return tuple(notes)


def _shapes(steps: tuple[EscapeStep, ...]) -> list[dict[str, Any]]:
    points = [(float(s.re), float(s.im)) for s in steps]
    # Segment z_k → z_{k+1} appears with row k + 1.
    shapes: list[dict[str, Any]] = [
        {"role": "original", "kind": "segment", "points": [p, q], "step": i + 1,
         "name": "orbit"}
        for i, (p, q) in enumerate(itertools.pairwise(points))]
    shapes.append({"role": "result", "kind": "point", "points": [points[-1]],
                   "step": len(points) - 1, "name": "last point",
                   "labels": [f"z{_sub(len(points) - 1)}"]})
    return shapes


def _trace(kind: str, z0: Complex, c: Complex, iterations: int, max_steps: int) -> Trace:
    check_iterations(iterations, "--iterations", 0, MAX_ITERATIONS)
    check_length(iterations + 1, max_steps)
    ctx = Orbit(z0, c, iterations)
    steps = unfold_while(escape_step, ctx, ctx.more, iterations + 1)
    last = steps[-1]
    escaped = last.escaped == "yes"
    verdict = (f"escapes at k = {last.k} (|z_{last.k}|² > 4)" if escaped
               else f"bounded after {iterations} iterations")
    who = f"c = {spell(c)}" if kind == "mandelbrot" else f"z₀ = {spell(z0)}"
    a, b = c
    title = ("Mandelbrot escape time, c = " + spell(c) if kind == "mandelbrot"
             else f"Julia escape time, z₀ = {spell(z0)}, c = {spell(c)}")
    return Trace.of(
        title, ({"z0": z0} if kind == "julia" else {}) | {"c": c, "iterations": iterations},
        constants=(Constant("a", "a", "a", "Re c", a), Constant("b", "b", "b", "Im c", b),
                   Constant("bailout", "|z|²_max", r"|z|^2_{\max}", "2²", BAILOUT,
                            note="escape when |z_k|² exceeds it")),
        columns=columns(EscapeStep), steps=steps,
        result={"escaped": escaped, "escape_k": last.k if escaped else None,
                "iterations": iterations, "verdict": verdict,
                "ideal": {"kind": "circle", "center": (0, 0), "r": 2,
                          "name": "escape circle |z| = 2"},
                "shapes": _shapes(steps)},
        notes=_notes(who, verdict, steps), context=ctx)


def _sub(n: int) -> str:
    """``n`` in subscript digits (z₁₂)."""
    return str(n).translate(str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉"))


Iterations = Annotated[NonNegative, Arg(f"last k tried (0 to {MAX_ITERATIONS}, default 20)")]


@algorithm("fractal", "mandelbrot", "Mandelbrot escape time",
           summary="Mandelbrot test of c: z_{k+1} = z_k² + c from z_0 = 0 until |z|² > 4, "
                   "exactly.",
           example="1/2", step=escape_step, pictures=FIGURE | ANIMATED,
           slips=MANDELBROT)
def mandelbrot(c: Annotated[Complex, Arg("the point c = A+Bi tested")], *,
               iterations: Iterations = 20, max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Escape-time test of c for the Mandelbrot set (z₀ = 0).

    Examples
    --------
    >>> t = mandelbrot((-1, 0), iterations=4)
    >>> [s.re for s in t.steps], t.result["verdict"]
    ([0, -1, 0, -1, 0], 'bounded after 4 iterations')
    """
    return _trace("mandelbrot", (0, 0), c, iterations, max_steps)


@algorithm("fractal", "julia", "Julia escape time",
           summary="Julia test of z_0 for c: z_{k+1} = z_k² + c until |z|² > 4, exactly.",
           example="1/2+1/2i --c -1", step=escape_step, pictures=FIGURE | ANIMATED,
           slips=JULIA)
def julia(z0: Annotated[Complex, Arg("the start z_0 = A+Bi tested")], *,
          c: Annotated[Complex, Arg("the constant c = A+Bi")],
          iterations: Iterations = 20, max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Escape-time test of z₀ for the filled Julia set of c.

    Examples
    --------
    >>> julia((1, 1), c=(0, 0)).result["escape_k"]
    2
    """
    return _trace("julia", z0, c, iterations, max_steps)
