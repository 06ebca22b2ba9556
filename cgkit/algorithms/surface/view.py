"""The cabinet view the surface topic's pictures draw 3-D points in.

Apart from the algorithms so that Catmull–Clark, marching cubes and marching
tetrahedra each import it without importing one another.

Examples
--------
>>> cabinet((1, 2)), cabinet((0, 0, 0))
((1.0, 2.0), (0.0, 0.0))
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from cgkit.core.exact import Number


def cabinet(p: Sequence[Number]) -> tuple[float, float]:
    """Where a point is drawn: (x + z·cos 45°/2, y + z·sin 45°/2); 2D points as they are."""
    z = float(p[2]) / 2 if len(p) == 3 else 0.0
    return float(p[0]) + z * math.cos(math.pi / 4), float(p[1]) + z * math.sin(math.pi / 4)
