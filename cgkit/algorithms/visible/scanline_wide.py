"""The scan-line method's step record for a scene of four to eight surfaces.

:class:`~cgkit.algorithms.visible.scanline.SpanScan` imports it only for such a
scene: an exam's has at most three, and creating this record on every run of
the method would cost about as much as the rest of its module.

Examples
--------
>>> [f for f in WideSpanStep.__dataclass_fields__][-5:]
['z4', 'z5', 'z6', 'z7', 'z8']
"""

from __future__ import annotations

from dataclasses import dataclass

from cgkit.algorithms.visible.scanline import SpanStep, depth_column
from cgkit.core.exact import Number


@dataclass(frozen=True, slots=True)
class WideSpanStep(SpanStep):
    """A span of a scene of four or more surfaces: their depths too."""

    z4: Number | None = depth_column(4)  # noqa: RUF009
    z5: Number | None = depth_column(5)  # noqa: RUF009
    z6: Number | None = depth_column(6)  # noqa: RUF009
    z7: Number | None = depth_column(7)  # noqa: RUF009
    z8: Number | None = depth_column(8)  # noqa: RUF009
