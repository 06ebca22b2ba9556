"""Window-to-viewport mapping: the scale factors, the composite matrix, the mapped point.

Decisions stated once
    *Formulas* as Hearn & Baker write them: s_x = (xv_max − xv_min) /
    (xw_max − xw_min), s_y likewise, and x_v = xv_min + (x_w − xw_min)·s_x,
    y_v = yv_min + (y_w − yw_min)·s_y.  The same map as one matrix (column
    vectors, P′ = M·P, read right to left): M = T(xv_min, yv_min) ·
    S(s_x, s_y) · T(−xw_min, −yw_min), whose translation column is
    t_x = xv_min − s_x·xw_min, t_y = yv_min − s_y·yw_min.
    *Exactness.*  Every value is an exact fraction (1/100, not 0.01).
    *Input.*  Window and viewport are ``XMIN,YMIN,XMAX,YMAX`` with XMIN <
    XMAX and YMIN < YMAX; the point need not lie inside the window (it is
    mapped all the same, and a note says it falls outside the viewport).
    s_x ≠ s_y distorts shapes; a note says so.
    *No step function.*  The worksheet's lines are formulas of the problem,
    not a recurrence: a line does not follow from the line before it (t_x
    needs s_x, two lines up), so the worksheet is checked cell by cell.

Glossary: (x_w, y_w) the point in world (window) coordinates; (x_v, y_v)
its image in the viewport; s_x, s_y scale factors; t_x, t_y the composite's
translation; T translation matrix, S scaling matrix, M the composite.

Examples
--------
The course issue's case: the window [0, 100]² onto the unit square.

>>> t = viewport((50, 25), window=(0, 0, 100, 100), viewport=(0, 0, 1, 1))
>>> t.result["point"], t.result["sx"]
((Fraction(1, 2), Fraction(1, 4)), Fraction(1, 100))
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Annotated, Any

from cgkit.core.errors import ParamError
from cgkit.core.exact import EXACT, Number, normalize, spell_point
from cgkit.core.kinds import WINDOW, ExactPoint, Window
from cgkit.core.params import Arg
from cgkit.core.records import column, columns
from cgkit.core.registry import FIGURE, algorithm
from cgkit.core.trace import Column, Expr, Table, Trace

Point = tuple[Number, Number]
Rect = tuple[Number, Number, Number, Number]
Matrix = tuple[tuple[Number, Number, Number], ...]



@dataclass(frozen=True, slots=True)
class ViewportStep:
    """One line of the worksheet: the quantity, its formula, the substitution and the value.

    ``k`` numbers the lines; the worksheet does not show it.
    """

    k: int
    name: str = column("quantity", r"\text{quantity}", kind="text",
                       meaning="what the line works out")
    symbol: str = column("symbol", r"\text{symbol}", kind="text",
                         meaning="its symbol: s_x, s_y, t_x, t_y, x_v, y_v")
    formula: str = column("formula", r"\text{formula}", kind="text",
                          meaning="Hearn & Baker's formula for it")
    substituted: Expr = column("substituted", r"\text{substituted}", kind="expr",
                               meaning="the formula with the problem's numbers")
    value: Number = column("value", r"\text{value}", meaning="its exact value")


def _n(v: Number) -> Number:
    return normalize(Fraction(v))



def _check(rect: Rect | None, flag: str) -> None:
    if rect is None:  # a required option left out (the CLI passes None through)
        raise ParamError(flag, WINDOW.expected, "(missing)")
    if len(rect) != 4 or not (rect[0] < rect[2] and rect[1] < rect[3]):
        raise ParamError(flag, WINDOW.expected, ",".join(EXACT.format(v) for v in rect))


def translation(tx: Number, ty: Number) -> Matrix:
    """T(t_x, t_y) for column vectors."""
    return ((1, 0, tx), (0, 1, ty), (0, 0, 1))


def scaling(sx: Number, sy: Number) -> Matrix:
    """S(s_x, s_y) about the origin."""
    return ((sx, 0, 0), (0, sy, 0), (0, 0, 1))


def multiply(a: Matrix, b: Matrix) -> Matrix:
    """The product a·b of 3×3 matrices, exactly.

    Examples
    --------
    >>> multiply(translation(2, 3), scaling(4, 5))
    ((4, 0, 2), (0, 5, 3), (0, 0, 1))
    """
    def cell(i: int, j: int) -> Number:
        return _n(sum(Fraction(a[i][k]) * Fraction(b[k][j]) for k in range(3)))

    return tuple((cell(i, 0), cell(i, 1), cell(i, 2)) for i in range(3))


def _worksheet(point: Point, window: Rect, view: Rect) -> tuple[ViewportStep, ...]:
    """The six lines: s_x, s_y, t_x, t_y, then x_v and y_v, each with its substitution."""
    xw, yw = point
    xwmin, ywmin, xwmax, ywmax = window
    xvmin, yvmin, xvmax, yvmax = view
    sx = _n(Fraction(xvmax - xvmin) / (xwmax - xwmin))
    sy = _n(Fraction(yvmax - yvmin) / (ywmax - ywmin))
    tx, ty = _n(xvmin - sx * xwmin), _n(yvmin - sy * ywmin)
    xv, yv = _n(xvmin + (xw - xwmin) * sx), _n(yvmin + (yw - ywmin) * sy)
    rows = [
        ("scale in x", "s_x", "(xv_max − xv_min) / (xw_max − xw_min)",
         Expr("({a} − {b}) / ({c} − {d})", (("a", xvmax), ("b", xvmin), ("c", xwmax),
                                            ("d", xwmin))), sx),
        ("scale in y", "s_y", "(yv_max − yv_min) / (yw_max − yw_min)",
         Expr("({a} − {b}) / ({c} − {d})", (("a", yvmax), ("b", yvmin), ("c", ywmax),
                                            ("d", ywmin))), sy),
        ("translation in x", "t_x", "xv_min − s_x·xw_min",
         Expr("{a} − {s}·{b}", (("a", xvmin), ("s", sx), ("b", xwmin))), tx),
        ("translation in y", "t_y", "yv_min − s_y·yw_min",
         Expr("{a} − {s}·{b}", (("a", yvmin), ("s", sy), ("b", ywmin))), ty),
        ("viewport x", "x_v", "xv_min + (x_w − xw_min)·s_x",
         Expr("{a} + ({x} − {b})·{s}", (("a", xvmin), ("x", xw), ("b", xwmin), ("s", sx))), xv),
        ("viewport y", "y_v", "yv_min + (y_w − yw_min)·s_y",
         Expr("{a} + ({y} − {b})·{s}", (("a", yvmin), ("y", yw), ("b", ywmin), ("s", sy))), yv),
    ]
    return tuple(ViewportStep(k, *row) for k, row in enumerate(rows))


WorldPoint = Annotated[ExactPoint, Arg("the point X,Y in world coordinates")]
WorldWindow = Annotated[Window, Arg("world window XMIN,YMIN,XMAX,YMAX")]
Viewport = Annotated[Window, Arg("viewport XMIN,YMIN,XMAX,YMAX")]


@algorithm("viewport", "viewport", "Window-to-viewport mapping",
           summary="Window to viewport: s_x, s_y, the composite T·S·T matrix and the mapped "
                   "point, exactly.",
           example="50,25 --window 0,0,100,100 --viewport 0,0,1,1", pictures=FIGURE)
def viewport(point: WorldPoint, *, window: WorldWindow, viewport: Viewport) -> Trace:
    """Map a world point through the window-to-viewport transformation.

    Parameters
    ----------
    point : (Number, Number)
        The point (x_w, y_w) in world coordinates.
    window, viewport : (xmin, ymin, xmax, ymax)
        The world window and the viewport.

    Examples
    --------
    A window [10, 50] × [20, 60] onto the viewport [0, 1] × [0, 2]:

    >>> t = viewport((30, 40), window=(10, 20, 50, 60), viewport=(0, 0, 1, 2))
    >>> [(s.symbol, s.value) for s in t.steps]  # doctest: +NORMALIZE_WHITESPACE
    [('s_x', Fraction(1, 40)), ('s_y', Fraction(1, 20)), ('t_x', Fraction(-1, 4)),
     ('t_y', -1), ('x_v', Fraction(1, 2)), ('y_v', 1)]
    >>> t.result["matrix"][0]
    (Fraction(1, 40), 0, Fraction(-1, 4))
    """
    _check(window, "--window")
    _check(viewport, "--viewport")
    steps = _worksheet(point, window, viewport)
    sx, sy, tx, ty, xv, yv = (s.value for s in steps)
    xw, yw = point
    xwmin, ywmin, xwmax, ywmax = window
    xvmin, yvmin = viewport[:2]
    to_origin = translation(_n(-xwmin), _n(-ywmin))
    scale = scaling(sx, sy)
    to_viewport = translation(xvmin, yvmin)
    m = multiply(to_viewport, multiply(scale, to_origin))
    image = tuple(_n(sum(Fraction(m[i][j]) * Fraction(v) for j, v in enumerate((xw, yw, 1))))
                  for i in range(3))
    assert image[:2] == (xv, yv) and image[2] == 1  # the matrix and the formulas agree
    notes = [f"{spell_point(point)} maps to {spell_point((xv, yv))}.",
             "M = T(xv_min, yv_min) · S(s_x, s_y) · T(−xw_min, −yw_min), column vectors: "
             "P′ = M·P."]
    if sx != sy:
        notes.append("s_x ≠ s_y: shapes are stretched (the aspect ratios differ).")
    if not (xwmin <= xw <= xwmax and ywmin <= yw <= ywmax):
        notes.append("The point is outside the window, so its image is outside the viewport.")
    return Trace.of(
        f"Window {spell_point(window)} to viewport {spell_point(viewport)}: {spell_point(point)}",
        {"point": point, "window": window, "viewport": viewport},
        columns=columns(ViewportStep), steps=steps,
        result={"point": (xv, yv), "sx": sx, "sy": sy, "tx": tx, "ty": ty, "matrix": m,
                "shapes": _shapes(point, (xv, yv), window, viewport)},
        tables=(_matrix_table((("T(−xw_min, −yw_min)", to_origin), ("S(s_x, s_y)", scale),
                               ("T(xv_min, yv_min)", to_viewport), ("M", m)),
                              (xw, yw), image),),
        notes=tuple(notes))


def _matrix_table(matrices: tuple[tuple[str, Matrix], ...], point: Point,
                  image: tuple[Number, ...]) -> Table:
    """Each factor and the composite, then P and P′ = M·P as homogeneous vectors."""
    rows: list[dict[str, Any]] = [{"name": name, "value": mat} for name, mat in matrices]
    rows += [{"name": "P = (x_w, y_w, 1)", "value": (*point, 1)},
             {"name": "P′ = M·P", "value": image}]
    columns = (Column("name", "matrix", r"\text{matrix}", "text"),
               Column("value", "value", r"\text{value}", "matrix"))
    return Table("matrices", "Composite M = T(xv_min, yv_min)·S(s_x, s_y)·T(−xw_min, −yw_min)",
                 columns, tuple(rows))


def _shapes(point: Point, image: Point, window: Rect, view: Rect) -> list[dict[str, Any]]:
    def outline(r: Rect) -> list[Point]:
        return [(r[0], r[1]), (r[2], r[1]), (r[2], r[3]), (r[0], r[3])]

    return [{"role": "window", "kind": "polygon", "points": outline(window)},
            {"role": "viewport", "kind": "polygon", "points": outline(view)},
            {"role": "original", "kind": "point", "points": [point]},
            {"role": "result", "kind": "point", "points": [image]}]

