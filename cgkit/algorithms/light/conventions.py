"""Where lighting textbooks and worksheets disagree (conventions table rows 22–24).

They were the plain options ``--specular``, ``--normalize`` and ``--clamp``;
as switches the trace records them, ``cgkit conventions`` lists them and the
checker's convention detection tries them.  The flags are unchanged.

Examples
--------
>>> from cgkit.core.conventions import HB
>>> model(HB)
Model(specular='phong', normalize='yes', clamp='yes')
>>> model(HB.with_choices(specular="blinn", clamp="no"))
Model(specular='blinn', normalize='yes', clamp='no')
"""

from __future__ import annotations

from typing import NamedTuple

from cgkit.core.conventions import Convention, Switch

SPECULAR = Switch("specular", 22, "specular term of the illumination model", (
    ("phong", "(R·V)^n_s with the reflection vector R = 2(N·L)N − L (Hearn & Baker's Phong "
              "model)"),
    ("blinn", "(N·H)^n_s with the halfway vector H = (L + V)/|L + V| (Blinn; H&B's "
              "simplified Phong model)"),
))

NORMALIZE = Switch("normalize", 23, "are N, L and V made unit vectors", (
    ("yes", "N, L and V are unit vectors (Hearn & Baker)"),
    ("no", "the vectors as given: the same when they are unit vectors already, else a "
           "worksheet that forgot to normalise"),
), unsound=("no",))

CLAMP = Switch("clamp", 24, "negative dot products in the illumination model", (
    ("yes", "max(0, N·L) and max(0, R·V): a light behind the surface adds nothing (Hearn & "
            "Baker)"),
    ("no", "N·L and R·V used as they are (a negative light)"),
), unsound=("no",))

SWITCHES = (SPECULAR, NORMALIZE, CLAMP)


# A named tuple, not a dataclass: a plain record, built once and never changed, and a
# dataclass costs every cold start that imports it its class creation.
class Model(NamedTuple):
    """The reflection-model choices a convention makes (see the switches above)."""

    specular: str = "phong"
    normalize: str = "yes"
    clamp: str = "yes"


def model(conv: Convention) -> Model:
    """The reflection-model choices of ``conv``."""
    return Model(conv[SPECULAR], conv[NORMALIZE], conv[CLAMP])
