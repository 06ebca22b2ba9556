"""The typical slips of the visible-surface tables (docs/topics/visible.md), declared once.

The back-face test's two: V taken towards the viewer (the right method for
−V; only the V·N row changes) and the vertices taken clockwise (the right
method on the reversed polygon: A, B, C and V·N negated).  The depth
buffer's (the other depth nearer, equal depths settled the other way) are
its switches, found by convention detection.  Depth sort's are a test
answered by the wrong rule on the values it compares: the depth extents
compared at the wrong ends (z_min(S) ≤ z_max(P), true of any overlapping
pair, for z_max(S) ≤ z_min(P)), and the plane tests' signs exchanged (S behind
P taken as ≥ 0, P in front of S as ≤ 0); each holds only when the student's
table stops, or goes on, where the slipped answer says it would.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from fractions import Fraction
from typing import TYPE_CHECKING, Any

from cgkit.core.slips import Slip, consistent, rerun
from cgkit.core.trace import Expr

if TYPE_CHECKING:
    from cgkit.core.attempt import Attempt, Row


def _view_reversed(a: Attempt) -> Sequence[Row] | None:
    """The V·N row for −V; no other row may differ (the plane is worked from the vertices)."""
    rows = a.rerun(view=tuple(-v for v in a.params["view"]))
    if rows is None:
        return None
    return [dict(row) if ref.get("symbol") == "V·N" else {}
            for row, ref in zip(rows, a.reference, strict=False)]


VIEW_REVERSED = Slip(
    "backface-view-reversed", "V towards the viewer",
    "Your V·N has the sign of V reversed: V is the viewing direction, from the eye into the "
    "scene (Hearn & Baker: V = (0, 0, −1)), and V·N > 0 is a back face.", _view_reversed)

CLOCKWISE = Slip(
    "backface-clockwise", "Vertices taken clockwise",
    "Your A, B, C are the reference's negated: the vertices were taken in the other order. "
    "The plane's normal N = (A, B, C) points out of the surface when the vertices are "
    "counter-clockwise seen from outside.",
    consistent(rerun(polygon=lambda p: tuple(p["polygon"])[::-1])))

BACKFACE = (VIEW_REVERSED, CLOCKWISE)
"""The back-face test's slips, in the order tried."""


def _values(row: Row) -> list[Any]:
    """The numbers a depth-sort test compares (its values column's bindings)."""
    ev = row.get("evidence")
    return [v for _, v in ev.bindings] if isinstance(ev, Expr) else []


def _stops_where(a: Attempt, rows: Sequence[Row]) -> Sequence[Row] | None:
    """The slipped answers, if the student's table ends where they would end it: at the
    first test that holds, or past the reference's last when that one no longer holds."""
    answers = [r.get("holds", ref.get("holds")) for r, ref in zip(rows, a.reference,
                                                                  strict=True)]
    if answers == [ref.get("holds") for ref in a.reference]:
        return None  # the slip changes nothing here
    stop = next((i for i, h in enumerate(answers) if h == "yes"), None)
    if stop is not None and len(a.rows) != stop + 1:
        return None
    if stop is None and len(a.rows) <= len(a.reference):
        return None
    return rows


def _depth_ends(a: Attempt) -> Sequence[Row] | None:
    """The depth test as z_min(S) ≤ z_max(P): the extents' other ends."""
    rows: list[Row] = []
    for ref in a.reference:
        v = _values(ref)
        rows.append({"holds": "yes" if v[0] <= v[3] else "no"}
                    if ref.get("test") == "depth" and len(v) == 4 else {})
    return _stops_where(a, rows)


def _plane_signs(a: Attempt) -> Sequence[Row] | None:
    """The plane tests with their inequalities exchanged."""
    rows: list[Row] = []
    for ref in a.reference:
        v, test = _values(ref), ref.get("test")
        if test == "S behind P" and v:
            rows.append({"holds": "yes" if all(x >= 0 for x in v) else "no"})
        elif test == "P in front of S" and v:
            rows.append({"holds": "yes" if all(x <= 0 for x in v) else "no"})
        else:
            rows.append({})
    return _stops_where(a, rows)


DEPTH_ENDS = Slip(
    "depthsort-depth-ends", "The depth extents compared at the wrong ends",
    "Your depth test compares the wrong ends of the extents: S can be painted first at once "
    "only when it lies wholly behind P, z_max(S) ≤ z_min(P) (viewer on +z); z_min(S) ≤ "
    "z_max(P) holds for every overlapping pair.", consistent(_depth_ends))

PLANE_SIGNS = Slip(
    "depthsort-plane-signs", "The plane tests' signs exchanged",
    "Your plane tests have their signs exchanged: with each plane turned to face the viewer "
    "(C > 0), S is behind P's plane when every vertex of S gives A·x + B·y + C·z + D ≤ 0, "
    "and P is in front of S's plane when every vertex of P gives ≥ 0.",
    consistent(_plane_signs))

DEPTHSORT = (DEPTH_ENDS, PLANE_SIGNS)
"""Depth sort's slips, in the order tried."""


_INSIDE_OUT = {"surrounding": "contained", "contained": "surrounding"}


def _relations(row: Row) -> dict[str, str]:
    """The surface columns (S1, S2, …) of an area-subdivision row."""
    return {k: v for k, v in row.items()
            if k[:1] == "s" and k[1:].isdigit() and isinstance(v, str)}


def _inside_out(a: Attempt) -> list[Row] | None:
    """The first area with two or more surrounding/contained labels, each exchanged, when the
    student's row shows every one of them exchanged (one changed label is a typo's size)."""
    for i, ref in enumerate(a.reference):
        changed = {k: _INSIDE_OUT[v] for k, v in _relations(ref).items() if v in _INSIDE_OUT}
        if len(changed) < 2:
            continue
        mine = a.rows[i] if i < len(a.rows) else {}
        if any(str(mine.get(k, "")).strip().casefold() != v for k, v in changed.items()):
            return None
        return [*({} for _ in range(i)), changed]
    return None


INSIDE_OUT = Slip(
    "subdivide-inside-out", "Surrounding and contained confused",
    "Your labels exchange surrounding and contained: a surface surrounds the area when the "
    "area lies inside the polygon, and is contained when the polygon lies inside the area "
    "(every vertex in the closed area).", _inside_out, first=True)

_OVERLAP = {"intersecting": "contained", "contained": "intersecting"}


def _overlap(a: Attempt) -> list[Row]:
    """Every area's intersecting and contained labels exchanged."""
    return [{k: _OVERLAP[v] for k, v in _relations(ref).items() if v in _OVERLAP}
            for ref in a.reference]


OVERLAP = Slip(
    "subdivide-contained-intersecting", "Contained and intersecting confused",
    "Your labels exchange contained and intersecting: a surface is contained when every "
    "vertex lies in the area (the polygon wholly inside it), and intersecting when its "
    "boundary crosses the area's.", consistent(_overlap))

SUBDIVIDE = (INSIDE_OUT, OVERLAP)
"""Area subdivision's slips, in the order tried."""


def _flags_kept(a: Attempt) -> list[Row]:
    """Each span's flags with none turned off: every surface entered so far on its line."""
    rows: list[Row] = []
    seen: set[str] = set()
    line = None
    for ref in a.reference:
        if ref.get("y") != line:
            line, seen = ref.get("y"), set()
        seen |= {f.strip() for f in str(ref.get("flags") or "").split(",") if f.strip()}
        kept = ", ".join(sorted(seen, key=lambda f: (len(f), f)))
        rows.append({"flags": kept} if kept != ref.get("flags") else {})
    return rows


FLAGS_KEPT = Slip(
    "scanline-flag-kept", "A flag not turned off",
    "Your flags stay on after a surface's second edge: each edge crossed toggles its "
    "surface's flag, on at the first (left) edge and off at the second, so past its right "
    "edge a surface is no longer on the span.", consistent(_flags_kept), first=True)

def _depth_sign(a: Attempt) -> list[Row] | None:
    """Each depth z = (A·x + B·y + D)/C, the minus left out, and the surface it then shows
    (the other extreme of the depths, on that span and on the spans repeating it)."""
    rows: list[Row] = []
    shown: dict[Any, Any] = {}  # a span's edges → the surface the slip shows there
    for ref in a.reference:
        depths = {f"S{k[1:]}": v for k, v in ref.items()
                  if k[:1] == "z" and k[1:].isdigit() and v is not None}
        if len(depths) > 1 and ref.get("visible") in depths:
            nearer = max if depths[ref["visible"]] == max(depths.values()) else min
            other = min if nearer is max else max
            pick = other(depths, key=lambda name: depths[name])
            shown[ref.get("edges")] = pick
            rows.append({**{f"z{n[1:]}": -v for n, v in depths.items()}, "visible": pick})
        elif str(ref.get("rule", "")).startswith("coherence") and ref.get("edges") in shown:
            rows.append({"visible": shown[ref.get("edges")]})
        else:
            rows.append({})
    return rows if shown else None


DEPTH_SIGN = Slip(
    "scanline-depth-sign", "The depth's minus left out",
    "Your depths have the wrong sign: from the plane A·x + B·y + C·z + D = 0 the depth at "
    "(x, y) is z = (−A·x − B·y − D)/C, so the nearer surface is the other one.",
    consistent(_depth_sign), first=True)

SCANLINE = (FLAGS_KEPT, DEPTH_SIGN)
"""The scan-line method's slips, in the order tried."""


def _composite(a: Attempt, passed: Callable[[Any], Any], masks: bool) -> list[Row]:
    """Each pixel's fragments resolved nearest first with share T·passed(α) left behind a
    fragment (the method: 1 − α), over the covered samples (or, ``masks`` false, the whole
    pixel).

    Examples
    --------
    The method itself (``1 − α`` over the masks) gives back the reference's seen column:

    >>> from cgkit.core.attempt import Attempt
    >>> from cgkit.core.registry import get
    >>> h = Fraction(1, 2)
    >>> t = get("visible", "abuffer").run(
    ...     surfaces=(((0, 0, 1), (2, 0, 1), (2, 2, 1), (0, 2, 1)),
    ...               ((0, 0, 3), (2, 0, 3), (0, 2, 3))), intensities=(1, h), opacities=(1, h))
    >>> a = Attempt({}, t.rows(), [], lambda **c: None)
    >>> [r["seen"] for r in _composite(a, lambda alpha: 1 - alpha, True)] == [
    ...     r["seen"] for r in t.rows()]
    True
    """
    rows: list[Row] = []
    shares: list[Any] = []
    pixel, total = None, Fraction(0)
    for ref in a.reference:
        if (ref.get("x"), ref.get("y")) != pixel:
            pixel, total = (ref.get("x"), ref.get("y")), Fraction(0)
            shares = []
        mask = str(ref.get("mask") or "").replace("/", "")
        if not shares:
            shares = [Fraction(1)] * max(len(mask), 1) if masks else [Fraction(1)]
        covered = ([i for i, c in enumerate(mask) if c == "1"] if masks and mask
                   else list(range(len(shares))))
        seen = sum((shares[i] for i in covered), Fraction(0)) / len(shares)
        alpha = ref.get("opacity")
        weight = Fraction(1) if alpha is None else Fraction(alpha)
        part = weight * Fraction(ref.get("intensity") or 0) * seen
        total += part
        rows.append({"seen": seen, "contribution": part, "total": total})
        if alpha is not None:
            for i in covered:
                shares[i] *= passed(Fraction(alpha))
    return rows


COVERAGE_IGNORED = Slip(
    "abuffer-coverage-ignored", "Coverage ignored",
    "Your fragments are composited as if each covered the whole pixel: a fragment is seen "
    "through the share T still left at its own covered samples only, seen = ΣT/N² over its "
    "mask, and leaves T·(1 − α) there.",
    consistent(lambda a: _composite(a, lambda alpha: 1 - alpha, masks=False)))

OPACITY_WEIGHT = Slip(
    "abuffer-opacity-weight", "α passed on for 1 − α",
    "Your shares behind a fragment are T·α: a fragment of opacity α lets 1 − α of what is "
    "behind it through, so it leaves T·(1 − α) at its covered samples (an opaque one, α = 1, "
    "hides everything behind it).",
    consistent(lambda a: _composite(a, lambda alpha: alpha, masks=True)))

ABUFFER = (COVERAGE_IGNORED, OPACITY_WEIGHT)
"""The A-buffer's slips, in the order tried."""


_ORDER = r"(\w+) first: (.*); then (\w+); then (\w+): (.*)"
"""A traversal row's outcome (compiled, and cached by ``re``, only when a table is checked:
every run of a method of this topic imports this module)."""
_OTHER = {"front": "back", "back": "front"}


def _names(text: str) -> list[str]:
    return [] if text.strip() == "—" else [n.strip() for n in text.split(",")]


def _near_first(rows: Sequence[Row]) -> list[Row]:
    """The view rows of one subtree (its node's first) traversed with the eye's side read
    the other way at every node: the other subtree first, each drawn in reverse."""
    if not rows:
        return []
    top, rest = rows[0], rows[1:]
    found = re.fullmatch(_ORDER, str(top.get("outcome", "")))
    if found is None or top.get("side") not in _OTHER:
        raise ValueError("not a traversal row")  # the eye on a line: no side to misread
    first, one, node, second, two = found.groups()
    one_names, two_names = _names(one), _names(two)
    n1 = sum(1 for r in rest if r.get("node") in one_names)
    order = (f"{second} first: {', '.join(reversed(two_names)) or '—'}; then {node}; "
             f"then {first}: {', '.join(reversed(one_names)) or '—'}")
    row = {key: top.get(key) for key in ("stage", "piece", "node", "f1")}
    row.update(side=_OTHER[str(top["side"])], outcome=order)
    return [row, *_near_first(rest[n1:]), *_near_first(rest[:n1])]


def _eye_side(a: Attempt) -> list[Row] | None:
    """The build rows as they are, then the traversal with every eye side read reversed."""
    view = [i for i, r in enumerate(a.reference) if r.get("stage") == "view"]
    if not view:
        return None
    return [*({} for _ in range(view[0])), *_near_first(a.reference[view[0]:])]


EYE_SIDE = Slip(
    "bsp-eye-side", "The eye's side read the other way",
    "Your traversal draws the eye's side of each line first: f(E) > 0 puts the eye in front, "
    "so the back subtree is drawn first, then the node, then the front (back to front, the "
    "painter's order); f(E) < 0 the other way round.", consistent(_eye_side))

BSP = (EYE_SIDE,)
"""The BSP traversal's slips."""
