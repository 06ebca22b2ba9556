"""What the polygon clippers share: the polygon they clip, the window as their titles write
it, and what their rows draw, the ``marks`` of their pictures and animations.

Weiler–Atherton takes the first two from here rather than from Sutherland–Hodgman's module,
which would create that algorithm's records too (a command's cold start pays for them).

Sutherland–Hodgman: during a pass, the window boundary it clips against
and the vertex list entering it; in each row, the edge V₁V₂ tested and the
vertices it outputs (kept until the pass ends).  Weiler–Atherton: every
vertex and intersection named as the tables name it, and in each row the
point reached and the stretch of the walk that led there.  The result
polygons (``shapes``) appear with the last row.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Annotated, Any

from cgkit.core.exact import Number
from cgkit.core.kinds import Polygon as PolygonKind
from cgkit.core.params import Arg
from cgkit.maths.polygons import Point, number_text, text

Window = tuple[Number, Number, Number, Number]

SubjectPolygon = Annotated[PolygonKind, Arg("the polygon's vertices in order, 'X,Y X,Y X,Y ...'",
                                            ("--polygon",))]
"""The polygon clipped (``POLYGON``, or ``--polygon``)."""


def window_text(window: Window) -> str:
    """``[0, 10] × [0, 10]``."""
    x0, y0, x1, y1 = (number_text(v) for v in window)
    return f"[{x0}, {x1}] × [{y0}, {y1}]"

Pass = tuple[Any, Sequence[Point], int, int]
"""A Sutherland–Hodgman pass: its boundary (with ``axis`` and ``value``: the line
axis = value), the list entering it, its first and its last row."""


def boundary_segment(window: Window, b: Any) -> list[Point]:
    """The window's side on boundary ``b`` (the line ``b.axis`` = ``b.value``).

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> boundary_segment((0, 0, 10, 5), SimpleNamespace(axis=0, value=10))
    [(10, 0), (10, 5)]
    """
    xmin, ymin, xmax, ymax = window
    return [(b.value, ymin), (b.value, ymax)] if b.axis == 0 else [(xmin, b.value),
                                                                    (xmax, b.value)]


def sh_marks(window: Window, passes: Sequence[Pass], steps: Sequence[Any]) -> list[dict[str, Any]]:
    """Sutherland–Hodgman's marks (see the module docstring)."""
    out: list[dict[str, Any]] = []
    end_of: dict[int, int] = {}
    for n, (b, entering, first, last) in enumerate(passes):
        if last < first:
            continue  # an empty list: the pass has no rows
        end_of.update(dict.fromkeys(range(first, last + 1), last))
        out.append({"role": "step", "kind": "segment", "points": boundary_segment(window, b),
                    "step": first, "until": last, "name": "boundary of this pass"})
        if n > 0:
            out.append({"role": "viewport", "kind": "polygon", "points": list(entering),
                        "step": first, "until": last, "name": "list entering this pass"})
    for i, s in enumerate(steps):
        out.append({"role": "focus", "kind": "segment", "points": [s.v1, s.v2], "step": i,
                    "until": i, "name": "edge V₁V₂ of this row"})
        for p in (s.out1, s.out2):
            if p is not None:
                out.append({"role": "result", "kind": "point", "points": [p], "step": i,
                            "until": end_of[i], "name": "vertex output in this pass"})
    return out


def named_shapes(clip: Sequence[Point], polygon: Sequence[Point],
                 polygons: Sequence[Sequence[Point]], rows: int,
                 names: Mapping[Point, str] | None = None) -> list[dict[str, Any]]:
    """Window (or clip polygon), original and result polygons, named for the legend.

    With ``names`` (Weiler–Atherton's P1…, C1…) the vertices are labelled;
    without, the result's vertices are labelled with their coordinates
    (what an exam asks for).  The results appear with the last row.
    """
    def labels(points: Sequence[Point]) -> list[str]:
        return [names.get(p, "") if names else "" for p in points]

    out: list[dict[str, Any]] = [
        {"role": "window", "kind": "polygon", "points": list(clip), "name": "clip window",
         "labels": labels(clip)},
        {"role": "original", "kind": "polygon", "points": [tuple(v) for v in polygon],
         "name": "polygon", "labels": labels([(v[0], v[1]) for v in polygon])}]
    for p in polygons:
        out.append({"role": "result", "kind": "polygon", "points": list(p),
                    "name": "clipped polygon", "step": max(0, rows - 1),
                    "labels": [] if names else [text(v) for v in p]})
    return out


def wa_marks(steps: Sequence[Any], intersections: Sequence[Mapping[str, Any]]
             ) -> list[dict[str, Any]]:
    """Weiler–Atherton's marks: the intersections, and the walk row by row."""
    out: list[dict[str, Any]] = [
        {"role": "result", "kind": "point", "points": [row["point"]], "labels": [row["name"]],
         "name": "intersection"} for row in intersections]
    for i, s in enumerate(steps):
        out.append({"role": "step", "kind": "point", "points": [s.point], "step": i,
                    "until": i, "name": "point reached in this row"})
        if i > 0 and steps[i - 1].polygon == s.polygon:
            out.append({"role": "focus", "kind": "segment",
                        "points": [steps[i - 1].point, s.point], "step": i,
                        "name": "walk so far"})
    return out
