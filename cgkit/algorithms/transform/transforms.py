"""2-D and 3-D transformations in homogeneous coordinates, as exams tabulate them.

``cgkit transform 2d "scale 2 about 4,2" 0,0 1,1 4,2`` writes one row
per elementary matrix in the order applied, a row for the composite, and a
table of each vertex before and after.  The spec language is in
:mod:`cgkit.algorithms.transform.transform_spec`, exact surds in
:mod:`cgkit.maths.surds`, matrix arithmetic in :mod:`cgkit.maths.matrices`.

Decisions stated once
    *Vectors* (conventions row 18).  Column vectors (Hearn & Baker, the
    default): P′ = M·P with M = Mₙ·…·M₂·M₁, so the composite reads right to
    left.  Row vectors: P′ = P·M with M = M₁·M₂·…·Mₙ, every matrix the
    transpose of its column form.  The transformed points are the same.
    *Exact values.*  Rationals are ``Fraction``; cosines and sines of
    multiples of 15° and lengths such as √5 are exact surds; other angles are
    floats (a note says so).  In a trace, and so in JSON, a surd is a string
    ``"√2/2"``, ``"(√2+√6)/4"``, ``"2√5/5"`` (rational part first, radicands
    ascending, over a common denominator); ``result["points_approx"]`` and
    ``result["matrix_approx"]`` give every value as a float.
    *No step function.*  A row does not follow from the row before: each
    elementary matrix is read off the spec, and the composite is the product
    of all of them, so the rows are checked cell by cell.
    *Cells.*  Matrices are tuples of rows (column kind ``matrix``, shown
    ``[a b c; d e f; 0 0 1]``); a vertex is a tuple of coordinates in a
    ``matrix`` column too, shown ``(x, y)``.
    *Result.*  ``matrix`` (the composite as the convention writes it),
    ``order`` (``M = T(4, 2)·S(2, 2)·T(-4, -2)``), ``points`` (the images),
    ``original``, the ``*_approx`` floats, and ``pixels`` empty (nothing is
    rasterised).  ``shapes`` holds the original and the transformed polygon
    for ``--plot`` (a 3-D polygon is drawn by its x and y, i.e. projected
    onto z = 0).

Glossary: k the step (1 = the first matrix applied); M₁ … Mₙ the elementary
matrices; M the composite; P a vertex, P′ its image.

Examples
--------
The syllabus' triangle scaled ×2 about (4, 2):

>>> t = transform_2d("scale 2 about 4,2", ((0, 0), (1, 1), (4, 2)))
>>> [s.name for s in t.steps]
['T(-4, -2)', 'S(2, 2)', 'T(4, 2)', 'M = T(4, 2)·S(2, 2)·T(-4, -2)']
>>> t.result["matrix"], t.result["points"]
(((2, 0, -4), (0, 2, -2), (0, 0, 1)), ((-4, -2), (-2, 0), (4, 2)))
>>> transform_2d("rotate 45", ((1, 1),)).result["points"]
((0, '√2'),)
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Annotated, Any

from cgkit.algorithms.transform.conventions import VECTORS
from cgkit.algorithms.transform.slips import TRANSFORM
from cgkit.algorithms.transform.transform_spec import Plan, num, parse, vec
from cgkit.core.conventions import HB, Convention
from cgkit.core.errors import ParamError
from cgkit.core.exact import Number
from cgkit.core.kinds import TEXT, Points, Points3
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import ANIMATED, FIGURE, algorithm
from cgkit.core.trace import DEFAULT_MAX_STEPS, Column, Table, Trace, check_length
from cgkit.maths import matrices as mx
from cgkit.maths.surds import Scalar, Surd, is_exact, shown

Point = tuple[Number, ...]
Shown = tuple[tuple[Number | str, ...], ...]


@dataclass(frozen=True, slots=True)
class MatrixStep:
    """One row: an elementary matrix (k = 1 … n) or the composite (k = n + 1)."""

    k: int = column("k")
    op: str = column("operation", r"\text{operation}", kind="text",
                     meaning="what the matrix does, or how the composite is formed")
    name: str = column("matrix", r"\text{matrix}", kind="text",
                       meaning="the matrix's symbol: T(4, 2), R(θ), M = …")
    matrix: Shown = column("entries", r"\text{entries}", kind="matrix",
                           meaning="the matrix in the convention's form, rows top down")


def _shown(m: mx.Matrix) -> Shown:
    return tuple(tuple(shown(x) for x in row) for row in m)


def _approx(v: Sequence[Scalar]) -> tuple[Number, ...]:
    return tuple(x if isinstance(x, int) else float(x) for x in v)


def _plot(v: Sequence[Scalar]) -> list[Number]:
    return [x if isinstance(x, int) else float(x) for x in v[:2]]


def _labels(n: int) -> list[str]:
    return [chr(ord("A") + i) for i in range(n)] if n <= 26 else [f"P{i + 1}" for i in range(n)]


def _point_table(points: Sequence[Point], images: Sequence[tuple[Scalar, ...]],
                 rule: str) -> Table:
    """Each vertex before and after (with decimals when an image is irrational)."""
    irrational = any(isinstance(x, Surd | float) for q in images for x in q)
    columns: tuple[Column, ...] = (
        Column("vertex", "vertex", r"\text{vertex}", "text"),
        Column("p", "P", "P", "matrix"),
        Column("image", rule, rule.replace("′", "'").replace("·", r" \cdot "), "matrix"))
    if irrational:
        columns += (Column("approx", "P′ ≈", r"P' \approx", "matrix"),)
    rows = []
    for label, p, q in zip(_labels(len(points)), points, images, strict=True):
        row: dict[str, Any] = {"vertex": label, "p": tuple(p), "image": tuple(map(shown, q))}
        if irrational:
            row["approx"] = tuple(x if isinstance(x, int) else round(float(x), 4) for x in q)
        rows.append(row)
    return Table("points", "Vertices before and after", columns, tuple(rows))


def _derived_table(plan: Plan) -> Table:
    """The quantities an arbitrary line or axis needs (cos θ, d, ...), as exact text."""
    return Table(
        "derived", "Derived quantities",
        (Column("item", "operation", r"\text{operation}", "text"),
         Column("symbol", "quantity", r"\text{quantity}", "text"),
         Column("formula", "formula", r"\text{formula}", "text"),
         Column("value", "value", r"\text{value}", "text")),
        tuple({"item": d.item, "symbol": d.symbol, "formula": d.formula,
               "value": vec(d.value) if isinstance(d.value, tuple) else num(d.value)}
              for d in plan.derived))


def _notes(row: bool, order: str, composite: mx.Matrix,
           images: Sequence[tuple[Scalar, ...]], dim: int) -> tuple[str, ...]:
    values = [x for r in composite for x in r] + [x for q in images for x in q]
    notes = [f"Row vectors: P′ = P·M, M = M1·M2·…·Mn read left to right; each matrix is the "
             f"transpose of its column-vector form. M = {order}." if row else
             f"Column vectors (Hearn & Baker): P′ = M·P, M = Mn·…·M2·M1 read right to left. "
             f"M = {order}."]
    if not all(is_exact(x) for x in values):
        notes.append("Angles that are not multiples of 15° are evaluated in floating point.")
    elif any(isinstance(x, Surd) for x in values):
        notes.append("Surds are exact (√2/2 = 0.7071…); P′ ≈ gives decimals.")
    if dim == 3:
        notes.append("The picture shows x and y (the polygons projected onto z = 0).")
    return tuple(notes)


def _products(plan: Plan) -> list[mx.Matrix]:
    """Mₖ·(Mₖ₋₁·…·M₁) for each k, in column form: one product a row, not k."""
    out: list[mx.Matrix] = []
    m = mx.identity(plan.dim + 1)
    for e in plan.steps:
        m = mx.matmul(e.matrix, m)
        out.append(m)
    return out


def _stages(plan: Plan, points: Sequence[Point],
            products: Sequence[mx.Matrix]) -> list[dict[str, Any]]:
    """For pictures: the vertices after the first k matrices (``products[k - 1]``), shown
    in row k.

    The stages are the same for row and column vectors (the product is
    transposed, not reordered), so they are computed in column form.
    """
    return [{"role": "viewport", "kind": "polygon", "step": row, "until": row,
             "points": [_plot(mx.apply(m, p)) for p in points],
             "name": "after the matrices so far",
             "labels": [f"{c}{_sub(row + 1)}" for c in _labels(len(points))]}
            for row, m in enumerate(products)]


def _composite(plan: Plan, forms: Sequence[mx.Matrix], row: bool,
               products: Sequence[mx.Matrix]) -> mx.Matrix:
    """M = Mn·…·M1 (column vectors) or M1·…·Mn (rows, the transposes)."""
    if len(products) > 1 and all(is_exact(x) for e in plan.steps for r in e.matrix for x in r):
        # Exact products are associative, and every entry a product makes is in its one
        # canonical form: Mn·(…·(M2·M1)), the last stage's product, has the same entries as
        # the chain multiplied again from the left.  Float products are not associative:
        # with a float entry the chain is multiplied in its own order.
        return mx.transpose(products[-1]) if row else products[-1]
    return mx.product(forms if row else forms[::-1], plan.dim + 1)


def _sub(n: int) -> str:
    """``n`` in subscript digits: after M₁ the vertices are A₁, B₁, …"""
    return str(n).translate(str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉"))


def _run(plan: Plan, spec: str, points: Sequence[Point], convention: Convention,
         max_steps: int) -> Trace:
    if not points:  # the CLI refuses an empty list; a Python caller may pass one
        raise ParamError("POINTS", "at least one point", "none")
    check_length(len(plan.steps) + 1, max_steps)
    row = convention[VECTORS] == "row"
    forms = [mx.transpose(e.matrix) if row else e.matrix for e in plan.steps]
    names = [e.name for e in plan.steps]
    # Column vectors: M = Mn·…·M1 (the first matrix applied is rightmost); rows: M1·…·Mn.
    products = _products(plan)
    composite = _composite(plan, forms, row, products)
    order = "·".join(names if row else names[::-1]) or "I"
    images = [mx.apply_row(composite, p) if row else mx.apply(composite, p) for p in points]
    steps = [MatrixStep(k, e.op, e.name, _shown(m))
             for k, (e, m) in enumerate(zip(plan.steps, forms, strict=True), 1)]
    n = len(steps)
    rule = "P′ = P·M" if row else "P′ = M·P"
    symbols = "·".join(f"M{i}" for i in (range(1, n + 1) if row else range(n, 0, -1)))
    ascii_rule = rule.replace("′", "'")  # LaTeX text mode has no ′
    steps.append(MatrixStep(n + 1, f"composite M = {symbols or 'I'} ({ascii_rule})",
                            f"M = {order}", _shown(composite)))
    tables = [_point_table(points, images, rule)]
    if plan.derived:
        tables.append(_derived_table(plan))
    return Trace.of(
        f"{plan.dim}-D transformation: {spec.strip()}",
        {"spec": spec.strip(), "points": tuple(tuple(p) for p in points)},
        columns=columns(MatrixStep), steps=tuple(steps),
        result={
            "pixels": [],
            "matrix": _shown(composite),
            "order": f"M = {order}",
            "points": tuple(tuple(map(shown, q)) for q in images),
            "original": tuple(tuple(p) for p in points),
            "matrix_approx": tuple(_approx(r) for r in composite),
            "points_approx": tuple(_approx(q) for q in images),
            "shapes": [
                {"role": "original", "kind": "polygon", "points": [_plot(p) for p in points],
                 "name": "before: P", "labels": _labels(len(points))},
                {"role": "result", "kind": "polygon", "points": [_plot(q) for q in images],
                 "name": f"after: {rule}", "labels": [f"{c}′" for c in _labels(len(points))],
                 "step": n}],
            "marks": _stages(plan, points, products),
        },
        tables=tuple(tables),
        notes=_notes(row, order, composite, images, plan.dim))



Spec2 = Annotated[str, TEXT, Arg(
    "operations separated by ';', applied left to right: translate, rotate [about P], scale "
    "[about P], reflect LINE, shear (words may be joined by ':')")]
Spec3 = Annotated[str, TEXT, Arg(
    "operations separated by ';', applied left to right: translate, scale [about P], rotate "
    "A x|y|z, rotate A axis P1 P2, reflect xy|yz|zx, shear (words may be joined by ':')")]
Vertices2 = Annotated[Points, Arg("the vertices X,Y ...", ("--points",))]
Vertices3 = Annotated[Points3, Arg("the vertices X,Y,Z ...", ("--points",))]


@algorithm("transform", "2d", "2-D transformation",
           summary="Homogeneous 3×3 matrices step by step (translate, rotate, scale, reflect, "
                   "shear; fixed points, arbitrary lines), the composite and the transformed "
                   "vertices.",
           example='"scale 2 about 4,2" 0,0 1,1 4,2', switches=(VECTORS,),
           pictures=FIGURE | ANIMATED, slips=TRANSFORM)
def transform_2d(spec: Spec2, points: Vertices2, *, convention: Convention = HB,
                 max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Apply a 2-D spec (``"translate 2,3; rotate 45; scale 2,1"``) to ``points``.

    Parameters
    ----------
    spec : str
        Operations separated by ``;``, applied left to right (see
        :mod:`cgkit.algorithms.transform.transform_spec`).
    points : sequence of (x, y)
        The vertices, exact.
    convention : Convention
        Uses ``vectors`` (column: P′ = M·P; row: P′ = P·M).
    max_steps : int
        Refuse more elementary matrices than this.

    Examples
    --------
    Reflection about y = 2x + 1 (T·R·Rf·R⁻¹·T⁻¹, five matrices):

    >>> t = transform_2d("reflect y=2x+1", ((0, 0), (2, 0), (1, 3)))
    >>> [s.name for s in t.steps][:5]
    ['T(0, -1)', 'R(-θ)', 'Rf(x-axis)', 'R(θ)', 'T(0, 1)']
    >>> t.steps[1].matrix[0]
    ('√5/5', '2√5/5', 0)
    >>> t.result["points"]
    ((Fraction(-4, 5), Fraction(2, 5)), (-2, 2), (1, 3))

    Row vectors transpose each matrix and reverse the order, not the answer:

    >>> r = transform_2d("translate 2,3", ((0, 0),), convention=HB.with_choices(vectors="row"))
    >>> r.result["matrix"], r.result["points"]
    (((1, 0, 0), (0, 1, 0), (2, 3, 1)), ((2, 3),))
    """
    return _run(parse(spec, 2), spec, points, convention, max_steps)


@algorithm("transform", "3d", "3-D transformation",
           summary="Homogeneous 4×4 matrices step by step (translate, scale, rotate about "
                   "x/y/z or an arbitrary axis in seven steps, reflect about planes, shear) and "
                   "the vertices.",
           example='"rotate 30 axis 0,0,0 1,1,1" 1,0,0 0,1,0 0,0,1', switches=(VECTORS,),
           pictures=FIGURE | ANIMATED, slips=TRANSFORM)
def transform_3d(spec: Spec3, points: Vertices3, *, convention: Convention = HB,
                 max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Apply a 3-D spec (``"rotate 90 z"``, ``"rotate 30 axis 0,0,0 1,1,1"``) to ``points``.

    Parameters
    ----------
    spec : str
        Operations separated by ``;``, applied left to right.
    points : sequence of (x, y, z)
        The vertices, exact.
    convention : Convention
        Uses ``vectors``.
    max_steps : int
        Refuse more elementary matrices than this.

    Examples
    --------
    A rotation of 120° about the axis through (0, 0, 0) and (1, 1, 1) cycles the axes:

    >>> t = transform_3d("rotate 120 axis 0,0,0 1,1,1", ((1, 0, 0), (0, 1, 0)))
    >>> t.steps[1].matrix[1]
    (0, '√2/2', '-√2/2', 0)
    >>> t.result["matrix"][:3]
    ((0, 0, 1, 0), (1, 0, 0, 0), (0, 1, 0, 0))
    >>> t.result["points"]
    ((0, 1, 0), (0, 0, 1))
    """
    return _run(parse(spec, 3), spec, points, convention, max_steps)
