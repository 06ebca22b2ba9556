"""Parameter kinds: how command-line words become an algorithm argument, and back.

Each :class:`Kind` parses text (with a parser of :mod:`cgkit.core.parsing`) and
says what it expected when it cannot;
the CLI, assignment specs, the checker and the browser all use these same
parsers, and :meth:`Kind.words` spells a value back so that a printed
command reads back as the same problem.

The grammar (docs/grammar.md)
    *Lists* (``many`` kinds: a polygon, control points, number lists, the
    surfaces of a scene) take one quoted word or several words, which are
    the same list: ``'2,2 5,2'`` and ``2,2 5,2``.  Points are ``X,Y`` (or
    ``X,Y,Z``); points in a list are separated by spaces; numbers in a list
    by spaces or commas; polygons in a list are separate words, or one word
    with ``|`` between them.
    *Matrices and grids* read as they are printed: rows from the top down,
    separated by ``;`` (or ``/`` for a grid of characters), entries by spaces
    or commas.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Annotated, Any, NamedTuple

from cgkit.core.exact import Number, parse_number

# The parsers live in cgkit.core.parsing; callers have always read them from here too.
from cgkit.core.parsing import MAX_IMAGE_SIDE as MAX_IMAGE_SIDE
from cgkit.core.parsing import MAX_REGION_SIDE as MAX_REGION_SIDE
from cgkit.core.parsing import MAX_VERTICES as MAX_VERTICES
from cgkit.core.parsing import at_least as at_least
from cgkit.core.parsing import one_of as one_of
from cgkit.core.parsing import parse_complex as parse_complex
from cgkit.core.parsing import parse_exact_point as parse_exact_point
from cgkit.core.parsing import parse_image as parse_image
from cgkit.core.parsing import parse_int as parse_int
from cgkit.core.parsing import parse_plane as parse_plane
from cgkit.core.parsing import parse_point as parse_point
from cgkit.core.parsing import parse_point3 as parse_point3
from cgkit.core.parsing import parse_polygon as parse_polygon
from cgkit.core.parsing import parse_polygon3 as parse_polygon3
from cgkit.core.parsing import parse_quantity as parse_quantity
from cgkit.core.parsing import parse_region as parse_region
from cgkit.core.parsing import parse_resolution as parse_resolution
from cgkit.core.parsing import parse_text as parse_text
from cgkit.core.parsing import parse_window as parse_window
from cgkit.core.parsing import size_inches as size_inches
from cgkit.core.parsing import spell_image as spell_image


class Kind(NamedTuple):
    """A parameter kind: a parser, the phrase for what it accepts, and its spellings.

    ``many`` kinds are lists (see the module docstring): the command line may
    give them as one word or several, joined by newlines before ``parse``.
    ``spell`` writes a value as one command-line word where the generic
    spelling (``X,Y``; pairs space-separated; ``n/d``) would not read back;
    ``show`` how a handout's prompt shows it where the generic one
    (``(2, 1), (7, 3)``) is not what the textbook writes.  A ``matrix`` kind
    holds rows (an image, a grid, a region): its ``expected`` states the row
    orientation, which is always the top row first.  A ``fixed`` list has a
    fixed number of items (a triangle's vertices): as an option it takes words
    only until they make the list, so a positional after it stays one
    (``--intensities 0.2,0.6,1 4,5``: 4,5 is the point).
    """

    name: str
    metavar: str
    expected: str
    parse: Callable[[str], Any]
    spell: Callable[[Any], str] | None = None
    many: bool = False
    show: Callable[[Any], str] | None = None
    matrix: bool = False
    fixed: bool = False

    def words(self, value: Any) -> list[str]:
        """``value`` as command-line words that :attr:`parse` reads back.

        Examples
        --------
        >>> POINT.words((20, 10)), POLYGON.words(((0, 0), (4, 0), (2, 3)))
        (['20,10'], ['0,0', '4,0', '2,3'])
        """
        if self.spell is not None:
            return [self.spell(value)]
        if self.many and isinstance(value, tuple | list):
            return [word(v) for v in value]
        return [word(value)]

    def shown(self, value: Any) -> str:
        """``value`` as a handout shows it: ``(2, 1), (7, 3)``.

        Examples
        --------
        >>> POLYGON.shown(((2, 1), (7, 3), (5, 6))), WINDOW.shown((0, 0, 10, 5))
        ('(2, 1), (7, 3), (5, 6)', '(xmin, ymin, xmax, ymax) = (0, 0, 10, 5)')
        """
        if self.show is not None:
            return self.show(value)
        if self.spell is not None:
            return self.spell(value)
        if isinstance(value, tuple | list) and value and isinstance(value[0], tuple | list):
            return ", ".join(Kind("", "", "", str).shown(v) for v in value)
        if isinstance(value, tuple | list):
            return "(" + ", ".join(str(v) for v in value) + ")"
        return str(value)


def as_list(kind: Kind, fixed: bool = True) -> Kind:
    """``kind`` read as a list: one quoted word or several words (joined by newlines).

    ``fixed``: it has a fixed number of items (see :class:`Kind`).

    Its values are still spelled and shown as before (one word, ``(2, 1), (7, 3)``), so
    printed commands and handouts read the same.

    Examples
    --------
    >>> tri = as_list(Kind("triangle", "'X,Y X,Y X,Y'", "three vertices", str.split))
    >>> tri.many, tri.parse("0,0 4,0 0,3"), tri.words(((0, 0), (4, 0), (0, 3)))
    (True, ['0,0', '4,0', '0,3'], ['0,0 4,0 0,3'])
    """
    return kind._replace(many=True, spell=kind.spell or word,
                         show=kind.show or kind.shown, fixed=fixed)


def word(value: Any) -> str:
    """A value as one command-line word in the generic spelling.

    A pair is ``X,Y``, a list of pairs or triples space-separated, a fraction ``n/d``.

    Examples
    --------
    >>> from fractions import Fraction
    >>> word((20, 10)), word(Fraction(1, 2)), word(((0, 0), (Fraction(5, 2), 1, 3)))
    ('20,10', '1/2', '0,0 5/2,1,3')
    """
    if isinstance(value, tuple | list):
        if value and all(isinstance(v, tuple | list) for v in value):
            return " ".join(word(v) for v in value)
        return ",".join(str(v) for v in value)
    return str(value)


def _dims(value: Any) -> str:
    return "x".join(str(v) for v in value)


POINT = Kind("point", "X,Y", "a point X,Y with integer coordinates", parse_point)
INTEGER = Kind("integer", "N", "an integer", parse_int)
NONNEG = Kind("nonneg", "N", "an integer >= 0", at_least(0))
POSITIVE = Kind("positive", "N", "an integer >= 1", at_least(1))
RESOLUTION = Kind("resolution", "WxH", "a resolution WxH in pixels, e.g. 1280x1024",
                  parse_resolution, _dims, show=_dims)
NUMBER = Kind("number", "V", "a number such as 12, 2.5 or -35/4", parse_number)


def quantity(unit: str, example: str) -> Kind:
    """A positive quantity in ``unit`` with optional SI prefix (``200ns``)."""
    return Kind(f"quantity[{unit}]", f"V[{unit}]" if unit else "V",
                f"a positive quantity such as {example}",
                lambda text: parse_quantity(text, unit))


SIZE = Kind("size", "WxH", "a size WxH in inches, e.g. 12x9.6", size_inches, _dims, show=_dims)


EXACT_POINT = Kind("exact-point", "X,Y", "a point X,Y such as 2,3 or 1.5,-2", parse_exact_point)
WINDOW = Kind("window", "XMIN,YMIN,XMAX,YMAX",
              "a window XMIN,YMIN,XMAX,YMAX with XMIN < XMAX and YMIN < YMAX", parse_window,
              show=lambda w: "(xmin, ymin, xmax, ymax) = (" + ", ".join(map(str, w)) + ")")
POLYGON = Kind("polygon", "'X,Y X,Y X,Y ...'",
               f"a polygon of 3 to {MAX_VERTICES} vertices 'X,Y X,Y X,Y'", parse_polygon,
               many=True)
TEXT = Kind("text", "TEXT", "a non-empty text of at most 500 characters", parse_text)


REGION = Kind("region", "'ROW/ROW/...'",
              f"a frame-buffer region 'ROW/ROW/...' (top row first, equal lengths, at most "
              f"{MAX_REGION_SIDE}×{MAX_REGION_SIDE}), e.g. '#####/#...#/#####'", parse_region,
              "/".join, matrix=True)


IMAGE = Kind("image", "'A B; C D'",
             f"an intensity matrix 'A B; C D' (top row first, rows separated by ;, equal "
             f"lengths, at most {MAX_IMAGE_SIDE}×{MAX_IMAGE_SIDE})", parse_image, spell_image,
             matrix=True)


def choice(name: str, options: tuple[str, ...]) -> Kind:
    """One word out of ``options`` (a mask name, a traversal order)."""
    return Kind(f"choice[{name}]", "|".join(options), "one of " + ", ".join(options),
                one_of(options))


POINT3 = Kind("point3", "X,Y,Z", "a 3-D point X,Y,Z such as 1,2,-3 or 0.5,0,1/3", parse_point3)
PLANE = Kind("plane", "A,B,C,D",
             "a plane A,B,C,D (Ax + By + Cz + D = 0) with A, B, C not all 0", parse_plane)
POLYGON3 = Kind("polygon3", "'X,Y,Z X,Y,Z X,Y,Z ...'",
                f"a 3-D polygon of 3 to {MAX_VERTICES} vertices 'X,Y,Z X,Y,Z X,Y,Z'",
                parse_polygon3, many=True)


COMPLEX = Kind("complex", "A+Bi", "a complex number such as -1+0.5i, 1/4 or 0.3-0.5i",
               parse_complex)


def listing(item: Kind, name: str, expected: str, lo: int = 1, hi: int = MAX_VERTICES,
            separator: str = r"\s+") -> Kind:
    """A list kind of ``item`` values, ``lo`` to ``hi`` of them.

    ``separator`` splits the text into items: spaces and newlines for points,
    ``[\\s,]+`` for numbers, newlines or ``|`` for polygons.

    Examples
    --------
    >>> NUMBERS.parse("0 1/4,1/2"), POINTS.parse("2,2 5,2")
    ((0, Fraction(1, 4), Fraction(1, 2)), ((2, 2), (5, 2)))
    >>> POLYGONS3.parse("0,0,1 4,0,1 0,4,1 | 1,1,2 2,1,2 1,2,2")[1]
    ((1, 1, 2), (2, 1, 2), (1, 2, 2))
    """
    def parse(text: str) -> tuple[Any, ...]:
        items = tuple(item.parse(w) for w in re.split(separator, text.strip()) if w.strip())
        if not lo <= len(items) <= hi:
            raise ValueError(text)
        return items

    def spell(values: Any) -> str:
        return " | ".join(word(v) for v in values) if item.many else word(tuple(values))

    return Kind(name, f"{item.metavar}...", expected, parse,
                spell if item.many else None, many=True)


POINTS = listing(EXACT_POINT, "points", f"1 to {MAX_VERTICES} points X,Y such as 0,0 1,2 3,2")
NUMBERS = listing(NUMBER, "numbers", "numbers such as 0 1/4 1/2 or 0.2,0.6,1",
                  separator=r"[\s,]+")
POINTS3 = listing(POINT3, "points3",
                  f"1 to {MAX_VERTICES} 3-D points X,Y,Z such as 0,0,0 1,2,3")
POLYGONS3 = listing(POLYGON3, "polygons3", "3-D polygons, one word each (or separated by |), "
                    "such as '0,0,2 4,0,2 0,4,2' '1,1,1 4,1,4 1,4,4'", hi=26,
                    separator=r"\s*[|\n]\s*")

# Annotations an algorithm's parameters are declared with (cgkit.core.params).
IntPoint = Annotated[tuple[int, int], POINT]
ExactPoint = Annotated[tuple[Number, Number], EXACT_POINT]
Point3 = Annotated[tuple[Number, Number, Number], POINT3]
Points3 = Annotated[tuple[tuple[Number, Number, Number], ...], POINTS3]
Points = Annotated[tuple[tuple[Number, Number], ...], POINTS]
Polygon = Annotated[tuple[tuple[Number, Number], ...], POLYGON]
Polygon3 = Annotated[tuple[tuple[Number, Number, Number], ...], POLYGON3]
Polygons3 = Annotated[tuple[tuple[tuple[Number, Number, Number], ...], ...], POLYGONS3]
Numbers = Annotated[tuple[Number, ...], NUMBERS]
Integer = Annotated[int, INTEGER]
NonNegative = Annotated[int, NONNEG]
Positive = Annotated[int, POSITIVE]
Real = Annotated[Number, NUMBER]
Window = Annotated[tuple[Number, Number, Number, Number], WINDOW]
Resolution = Annotated[tuple[int, int], RESOLUTION]
Region = Annotated[tuple[str, ...], REGION]
Image = Annotated[tuple[tuple[Number, ...], ...], IMAGE]
Plane = Annotated[tuple[Number, Number, Number, Number], PLANE]
Complex = Annotated[tuple[Number, Number], COMPLEX]
Text = Annotated[str, TEXT]
