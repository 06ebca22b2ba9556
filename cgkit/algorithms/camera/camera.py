"""The pinhole camera: intrinsic matrix K from focal length, sensor and image size; P = K[R|t].

Decisions stated once
    *Units.*  Focal length and sensor size in millimetres (``50mm`` or
    ``50``; ``36x24``), image size in pixels; so f_x and f_y are in pixels.
    *Intrinsics.*  f_x = f·W/s_w and f_y = f·H/s_h (the focal length over the
    pixel's width and height); principal point at the image centre
    (c_x, c_y) = (W/2, H/2) unless ``--principal`` gives it; no skew.
    *Sensor by its width.*  ``--sensor 23.5`` (no height) means square
    pixels: s_h = s_w·H/W is the worksheet's first row, so f_x = f_y.
    *Image axes.*  u to the right and v down from the image's top-left
    corner, in continuous coordinates (the centre of pixel (0, 0) is at
    (1/2, 1/2); OpenCV's integer pixel centres put c at (W − 1)/2).
    *Extrinsics.*  [R|t] maps world to camera coordinates, X_c = R·X + t
    (default R = I, t = 0); the camera looks along +z_c.  R is used as given
    and a note says when it is not a rotation.  ``--rotation y=90`` is the
    rotation about one axis (exact at multiples of 30° and 45°, written as
    floats where irrational).
    *Projection.*  (w·u, w·v, w) = P·(X, Y, Z, 1) and (u, v) = (w·u/w, w·v/w);
    w = z_c is the depth.  A point with w = 0 (in the camera's focal plane)
    has no image and is refused; w < 0 (behind the camera) is projected and
    noted.  Everything is exact (Fractions).
    *Vectors.*  Always column vectors, as in computer vision: the
    ``vectors`` convention switch is not consulted.

Glossary: f focal length; s_w, s_h sensor width and height; W, H image width
and height; ρ_w, ρ_h pixel width and height (mm); f_x, f_y focal length in
pixels; (c_x, c_y) principal point; K intrinsic matrix; R rotation and t
translation (world to camera); P = K[R|t] the 3×4 camera matrix;
X = (X, Y, Z) world point; X_c = (x_c, y_c, z_c) camera coordinates;
(u, v) pixel; w its homogeneous weight (the depth z_c).

Examples
--------
A 50 mm lens on a 36 × 24 mm sensor imaged at 6000 × 4000 pixels:

>>> project([(1, 2, 10)], focal=50, sensor=(36, 24), image=(6000, 4000)).result["points"]
[(Fraction(11500, 3), Fraction(11000, 3))]

The intrinsics are worked out in :mod:`.intrinsics`, the inputs read in
:mod:`.kinds`; each row of the projection table is :func:`camera_step` of
its world point, so a checked row's pixel follows from the student's own
w·u, w·v and w.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, NamedTuple

from cgkit.algorithms.camera.intrinsics import (
    given_values,
    k_matrix,
    k_table,
    notes,
    params_of,
    plan,
    title,
)
from cgkit.algorithms.camera.kinds import (
    Focal,
    Image,
    Principal,
    Rotation,
    Sensor,
    Translation,
    WorldPoints,
    rotation_matrix,
)
from cgkit.algorithms.camera.slips import CAMERA
from cgkit.algorithms.display.worksheet import Worked
from cgkit.algorithms.project.projections import (
    Matrix,
    Point3,
    apply,
    fail,
    matmul,
    matrix_table,
    over,
    parsed,
    point3,
    points3,
    spell_points,
    transpose,
)
from cgkit.core.exact import Number, NumberStyle
from cgkit.core.params import Param
from cgkit.core.records import column, columns
from cgkit.core.registry import algorithm
from cgkit.core.steps import Work, unfold
from cgkit.core.trace import DEFAULT_MAX_STEPS, Constant, Trace, check_length

_FRACTIONS = NumberStyle("fractions")
_CAMERA_COORDINATES = ("xc", "yc", "zc")


@dataclass(frozen=True, slots=True)
class CameraStep:
    """One point: X, X_c = R·X + t, (w·u, w·v, w) = P·X and the pixel (u, v)."""

    k: int = column("k")
    X: Number = column("X", meaning="the world point's X")
    Y: Number = column("Y", meaning="the world point's Y")
    Z: Number = column("Z", meaning="the world point's Z")
    xc: Number = column("x_c", aliases=("xc", "Xc"), meaning="x in camera coordinates")
    yc: Number = column("y_c", aliases=("yc", "Yc"), meaning="y in camera coordinates")
    zc: Number = column("z_c", aliases=("zc", "Zc", "depth"),
                        meaning="z in camera coordinates, the depth")
    uw: Number = column("w·u", "w u", aliases=("wu", "u'", "x'"),
                        meaning="the first homogeneous image coordinate")
    vw: Number = column("w·v", "w v", aliases=("wv", "v'", "y'"),
                        meaning="the second homogeneous image coordinate")
    w: Number = column("w", aliases=("z'",), meaning="the homogeneous weight, the depth z_c")
    u: Number = column("u", meaning="the pixel's u = w·u / w")
    v: Number = column("v", meaning="the pixel's v = w·v / w")


# A named tuple, not a dataclass: a plain record, built once and never changed, and a
# dataclass costs every cold start that imports it its class creation.
class Camera(NamedTuple):
    """The context of :func:`camera_step`: the world points, [R|t] and P = K[R|t]."""

    points: tuple[Point3, ...]
    rt: Matrix
    p: Matrix


def camera_step(c: Camera, prev: CameraStep | None, k: int, work: Work) -> CameraStep:
    """Row k: the world point k, X_c = [R|t]·X, (w·u, w·v, w) = P·X, then (u, v).

    Rows do not depend on each other; within a row each cell follows from the
    ones before it (the pixel from this row's w·u, w·v and w).

    Examples
    --------
    >>> from cgkit.core.steps import PLAIN
    >>> rt = ((1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0))
    >>> p = ((10, 0, 5, 0), (0, 10, 5, 0), (0, 0, 1, 0))
    >>> row = camera_step(Camera(((1, 2, 10),), rt, p), None, 0, PLAIN)
    >>> row.w, row.u, row.v
    (10, 6, 7)
    """
    X = work("X", lambda: c.points[k][0])
    Y = work("Y", lambda: c.points[k][1])
    Z = work("Z", lambda: c.points[k][2])
    cam = apply(c.rt, (X, Y, Z, 1))  # world to camera coordinates: X_c = R·X + t
    img = apply(c.p, (X, Y, Z, 1))  # P = K[R|t]: the homogeneous image point
    xc, yc, zc = work("xc", lambda: cam[0]), work("yc", lambda: cam[1]), work("zc", lambda: cam[2])
    uw, vw, w = work("uw", lambda: img[0]), work("vw", lambda: img[1]), work("w", lambda: img[2])
    # The pixel divides by the weight: from the student's own w·u, w·v and w.
    return CameraStep(k, X, Y, Z, xc, yc, zc, uw, vw, w, work("u", lambda: over(uw, w)),
                      work("v", lambda: over(vw, w)))


def _is_rotation(r: Matrix) -> bool:
    """RᵀR = I and det R = 1 (exactly, or to 1e-9 with float entries)."""
    rtr = matmul(transpose(r), r)
    det = (r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1])
           - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
           + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]))
    cells = [rtr[i][j] - (i == j) for i in range(3) for j in range(3)] + [det - 1]
    return all(math.isclose(float(c), 0, abs_tol=1e-9) for c in cells)


def _rotation(p: Param, rotation: object) -> tuple[Matrix, str | None]:
    """R and the text it was given as (None for the default identity)."""
    if rotation is None:
        return ((1, 0, 0), (0, 1, 0), (0, 0, 1)), None
    if isinstance(rotation, str):
        text = parsed(p, rotation)
        return rotation_matrix(text), text
    if isinstance(rotation, tuple | list) and len(rotation) == 3:
        rows = tuple(point3(p, row) for row in rotation)
        return rows, ";".join(",".join(_FRACTIONS.format(c) for c in row) for row in rows)
    fail(p, rotation)


_WORLD = (("X", "X"), ("Y", "Y"), ("Z", "Z"), ("1", "1"))


def _tables(worked: Worked, rt: Matrix, p: Matrix) -> tuple[Any, ...]:
    """K, [R|t] and P as tables."""
    extrinsic = matrix_table(rt, "Rt", "Extrinsic matrix [R|t]", ("[R|t]", "[R|t]"),
                             (("x_c", "x_c"), ("y_c", "y_c"), ("z_c", "z_c")), _WORLD)
    camera = matrix_table(p, "P", "Camera matrix P = K[R|t]", ("P", "P"),
                          (("w·u", "wu"), ("w·v", "wv"), ("w", "w")), _WORLD)
    return k_table(k_matrix(worked.values)), extrinsic, camera


def _constants(worked: Worked) -> tuple[Constant, ...]:
    """f_x, f_y, c_x and c_y, the worksheet rows P is built from."""
    return tuple(Constant(line.key, row.symbol, row.symbol, row.formula, row.value,
                          row.substituted if line.uses else None, line.unit)
                 for line, row in zip(worked.sheet.lines, worked.rows, strict=True)
                 if line.key in ("fx", "fy", "cx", "cy"))


def _project_notes(worked: Worked, r: Matrix, moved: bool,
                   steps: tuple[CameraStep, ...]) -> tuple[str, ...]:
    out = [*notes(worked.values), "(w·u, w·v, w) = P·(X, Y, Z, 1) with P = K[R|t]; w = z_c, "
           "the depth."]
    if not moved:
        out.append("R = I and t = 0: camera and world coordinates coincide.")
    if not _is_rotation(r):
        out.append("R is not a rotation (RᵀR ≠ I or det R ≠ 1); it is used as given.")
    behind = [s.k for s in steps if s.w < 0]
    if behind:
        out.append(f"Behind the camera (w < 0), not seen: row {', '.join(map(str, behind))}.")
    return tuple(out)


@algorithm("camera", "project", "Camera projection P = K[R|t]",
           summary="Project world points to pixels: P = K[R|t], (w·u, w·v, w) = P·(X, Y, Z, 1), "
                   "u = w·u/w, v = w·v/w.",
           example="1,2,10 --focal 50mm --sensor 36x24 --image 6000x4000", step=camera_step,
           slips=CAMERA)
def project(points: WorldPoints, *, focal: Focal, sensor: Sensor, image: Image,
            rotation: Rotation = None, translation: Translation = None,
            principal: Principal = None, max_steps: int = DEFAULT_MAX_STEPS) -> Trace:
    """Project world points to pixels: P = K[R|t], (u, v) = (w·u, w·v)/w with (w·u, w·v, w) = P·X.

    Parameters
    ----------
    points : sequence of (X, Y, Z), or their text
        World points, in table order.
    focal, sensor, image, principal
        The intrinsics, as in :func:`~cgkit.algorithms.camera.intrinsics.intrinsics`.
    rotation : matrix or text, optional
        R (world to camera), default the identity; ``y=90`` is a rotation about y.
    translation : (t_x, t_y, t_z), optional
        t, default 0: X_c = R·X + t.
    max_steps : int
        Refuse more points than this.

    Examples
    --------
    The camera turned 90° about y and moved 5 along its axis: (−5, 2, 1) lands
    at X_c = (1, 2, 10); a point on the optical axis lands on the principal point.

    >>> t = project([(-5, 2, 1), (0, 0, 0)], focal=50, sensor=(36, 24), image=(7200, 4800),
    ...             rotation="y=90", translation=(0, 0, 5))
    >>> t.result["points"]
    [(4600, 4400), (3600, 2400)]
    >>> t.result["matrix"][0]
    (-3600, 0, 10000, 18000)
    """
    ps = {q.name: q for q in project.params}
    given = given_values(project.params, focal, sensor, image, principal)
    worked = plan(given).work()
    pts = points3(ps["points"], points)
    check_length(len(pts), max_steps)
    r, r_text = _rotation(ps["rotation"], rotation)
    t = (0, 0, 0) if translation is None else point3(ps["translation"], translation)
    rt: Matrix = tuple((*r[i], t[i]) for i in range(3))
    p = matmul(k_matrix(worked.values), rt)
    for pt in pts:
        if apply(p, (*pt, 1))[2] == 0:
            fail(ps["points"], spell_points([pt]), "points off the camera's focal plane "
                 "(w = 0: no image)")
    steps = unfold(camera_step, Camera(pts, rt, p), len(pts))
    moved = r_text is not None or t != (0, 0, 0)
    v = worked.values
    return Trace.of(
        title(given, "Camera projection"),
        params_of({**given, "points": spell_points(pts), "rotation": r_text,
                   "translation": None if translation is None else t}),
        constants=_constants(worked),
        columns=tuple(c for c in columns(CameraStep)
                      if moved or c.key not in _CAMERA_COORDINATES),
        steps=steps,
        result={"points": [(s.u, s.v) for s in steps], "matrix": p, "K": k_matrix(v), "Rt": rt,
                "pixels": [], "fx": v["fx"], "fy": v["fy"], "cx": v["cx"], "cy": v["cy"]},
        tables=_tables(worked, rt, p), notes=_project_notes(worked, r, moved, steps),
        context=Camera(pts, rt, p))
