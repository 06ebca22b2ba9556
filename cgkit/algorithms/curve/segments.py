"""The first columns of a piecewise curve's table: the row, the segment k and its local u.

Cardinal splines and Kochanek–Bartels splines tabulate the same way (one row
per segment and u, the blending values, then the point), so their step
records share these three columns: one declaration of their headings and of
the spellings the checker reads for them.
"""

from __future__ import annotations

from dataclasses import dataclass

from cgkit.core.exact import Number
from cgkit.core.records import column


@dataclass(frozen=True, slots=True)
class SegmentRow:
    """The columns a segment-by-segment curve row starts with: the row, k and u."""

    k: int = column("row", r"\text{row}", aliases=("row", "#", "step"))
    segment: int = column("k", given=True, aliases=("k", "segment", "seg"),
                          meaning="the segment k, from P_k to P_k+1")
    u: Number = column("u", given=True, meaning="the local parameter u of the row")
