"""An algorithm's parameters, read from its signature.

The rule (docs/grammar.md): the problem's data -- what an exam question
hands over to be worked on (endpoints, a radius, the polygon, the control
points, the grid) -- are positional parameters, in the textbook's order;
everything else is a keyword-only parameter and so a ``--option``.  Each
parameter's annotation carries its :class:`~cgkit.core.kinds.Kind` and an
:class:`Arg` with its help text (the textbook's name for it) and any older
spellings still accepted.

Examples
--------
>>> from typing import Annotated
>>> from cgkit.core.kinds import IntPoint, NonNegative
>>> def circle(r: Annotated[NonNegative, Arg("radius r")], *,
...            center: Annotated[IntPoint, Arg("centre X,Y", ("--centre",))] = (0, 0)) -> None:
...     pass
>>> [(p.name, p.kind.name, p.option, p.default, p.display) for p in read_params(circle)]
[('r', 'nonneg', False, None, 'R'), ('center', 'point', True, (0, 0), '--center')]
"""

from __future__ import annotations

import inspect
from collections.abc import Callable
from typing import Any, NamedTuple, get_type_hints

from cgkit.core.kinds import Kind

RESERVED = ("convention", "max_steps")
"""Keyword parameters every algorithm may take that are not problem parameters."""


class Arg(NamedTuple):
    """What an annotation says of a parameter besides its kind.

    ``aliases`` are earlier spellings still accepted (``--points`` for
    control points that are now positional, ``--d`` for ``--distance``);
    they are not shown in ``--help``.  A ``hidden`` parameter is itself an
    earlier spelling that cannot be an alias because it reads differently
    (B-spline's ``--d``: the order or the degree, as a switch says); it is
    accepted but not shown.  ``parts``: the aliases were the items of the
    list one by one (the scene's ``--s1 --s2 --s3``), so they may be given
    together and are joined in their order.
    """

    help: str
    aliases: tuple[str, ...] = ()
    hidden: bool = False
    parts: bool = False


class Param(NamedTuple):
    """One algorithm parameter: a positional argument or, with ``option``, ``--name``."""

    name: str
    kind: Kind
    help: str
    option: bool = False
    default: Any = None
    required: bool = True
    aliases: tuple[str, ...] = ()
    hidden: bool = False
    parts: bool = False

    @property
    def display(self) -> str:
        """How error messages name it: ``P0`` or ``--center``."""
        return self.flag if self.option else self.name.upper()

    @property
    def flag(self) -> str:
        """The option spelling ``--name`` (also for positional ones, in specs' messages)."""
        return f"--{self.name.replace('_', '-')}"

    def words(self, value: Any) -> list[str]:
        """``value`` as command-line words."""
        return self.kind.words(value)

    @property
    def many(self) -> bool:
        """Does it take a list of words (a ``many`` kind)?"""
        return self.kind.many


def read_params(fn: Callable[..., Any]) -> tuple[Param, ...]:
    """The parameters of an algorithm function, from its signature and annotations.

    Positional-or-keyword parameters are positional on the command line,
    keyword-only ones are options; :data:`RESERVED` names are skipped.
    Raises ``TypeError`` for a parameter whose annotation has no
    :class:`~cgkit.core.kinds.Kind` or no :class:`Arg` (a programming error).
    """
    hints = get_type_hints(fn, include_extras=True)
    out = []
    for name, p in inspect.signature(fn).parameters.items():
        if name in RESERVED:
            continue
        meta = getattr(hints.get(name), "__metadata__", ())
        kind = next((m for m in meta if isinstance(m, Kind)), None)
        arg = next((m for m in meta if isinstance(m, Arg)), None)
        if kind is None or arg is None:
            raise TypeError(f"{fn.__qualname__}({name}): annotate it Annotated[Kind..., Arg(...)]")
        has_default = p.default is not inspect.Parameter.empty
        out.append(Param(name, kind, arg.help, p.kind is inspect.Parameter.KEYWORD_ONLY,
                         p.default if has_default else None, not has_default,
                         aliases=arg.aliases, hidden=arg.hidden, parts=arg.parts))
    return tuple(out)


def variadic(params: tuple[Param, ...]) -> Param | None:
    """The positional list that takes several words: the command's only positional list.

    Two positional lists (two curves, lengths and angles) are one word each.
    """
    lists = [p for p in params if not p.option and p.many]
    return lists[0] if len(lists) == 1 else None
