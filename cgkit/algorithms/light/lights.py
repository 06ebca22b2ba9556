"""What a command that takes lights needs before it lights anything: the light and its kind.

``light phong`` and ``shade gouraud``/``shade phong`` declare ``--light``
with :data:`LIGHTS`; they live here, apart from the model
(:mod:`cgkit.algorithms.light.model`), so that declaring the shading
commands (and running the ones that are given intensities) does not import
the model's records.  :mod:`cgkit.algorithms.light.model` re-exports them.

Examples
--------
>>> parse_light("3,0,4")
Light(x=3, y=0, z=4, intensity=1)
>>> from fractions import Fraction
>>> vec_text((0, Fraction(3, 5), Fraction(4, 5)))
'(0, 0.6, 0.8)'
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

from cgkit.core.exact import EXACT, Number, parse_number
from cgkit.core.kinds import Kind, listing, parse_point3
from cgkit.maths import vectors as v

__all__ = ["LIGHT", "LIGHTS", "MAX_LIGHTS", "Light", "parse_light", "vec_text"]

MAX_LIGHTS = 8


class Light(NamedTuple):
    """A point light: its position and intensity I_l (a flat tuple, spelled ``X,Y,Z,I``)."""

    x: Number
    y: Number
    z: Number
    intensity: Number = 1

    @property
    def position(self) -> v.Vec:
        """(x, y, z)."""
        return self.x, self.y, self.z


def parse_light(text: str) -> Light:
    """``X,Y,Z`` (intensity 1) or ``X,Y,Z,I``.

    Examples
    --------
    >>> parse_light("1,2,2,0.8")
    Light(x=1, y=2, z=2, intensity=Fraction(4, 5))
    """
    parts = text.strip().strip("()").split(",")
    if len(parts) not in (3, 4):
        raise ValueError(text)
    x, y, z = parse_point3(",".join(parts[:3]))
    i = parse_number(parts[3]) if len(parts) == 4 else 1
    if i < 0:
        raise ValueError(text)
    return Light(x, y, z, i)


LIGHT = Kind("light", "X,Y,Z[,I]", "a light X,Y,Z or X,Y,Z,I (intensity I >= 0), e.g. 1,2,2,0.8",
             parse_light)
LIGHTS = listing(LIGHT, "lights", f"1 to {MAX_LIGHTS} lights X,Y,Z or X,Y,Z,I (intensity "
                 "I >= 0), e.g. 3,0,4 0,0,2,0.5", 1, MAX_LIGHTS)


def vec_text(a: Sequence[Number]) -> str:
    """``(0, 0.6, 0.8)`` for titles."""
    return "(" + ", ".join(EXACT.format(x) for x in a) + ")"
