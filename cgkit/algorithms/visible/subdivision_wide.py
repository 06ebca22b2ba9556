"""Area subdivision's step record for a scene of three to eight surfaces.

:class:`~cgkit.algorithms.visible.subdivision.Areas` imports it only for such a
scene: an exam's has two, and creating this record on every run of the method
would cost about as much as the rest of its module.

Examples
--------
>>> [f for f in WideAreaStep.__dataclass_fields__][-6:]
['s3', 's4', 's5', 's6', 's7', 's8']
"""

from __future__ import annotations

from dataclasses import dataclass

from cgkit.algorithms.visible.subdivision import AreaStep, relation_column


@dataclass(frozen=True, slots=True)
class WideAreaStep(AreaStep):
    """An area of a scene of three or more surfaces: their relations too."""

    s3: str | None = relation_column(3)
    s4: str | None = relation_column(4)
    s5: str | None = relation_column(5)
    s6: str | None = relation_column(6)
    s7: str | None = relation_column(7)
    s8: str | None = relation_column(8)
