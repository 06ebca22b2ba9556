"""A problem: one algorithm with its parameters, convention and pinned switches.

The course side passes problems around (an assignment's variant, a grading
job, a handout's question), never command words: a :class:`Problem` runs
its trace directly, and :meth:`Problem.words` spells the command that traces
it -- the one spelling function, tested to read back as the same problem
for every shipped question (``cgkit.commands.algorithm.parse_problem``).

Examples
--------
>>> from cgkit.core import registry
>>> p = Problem(registry.get("circle", "midpoint"), {"r": 9, "center": (4, -2)})
>>> p.command
'cgkit circle midpoint 9 --center 4,-2'
>>> p.trace().pixels[:2]
[(4, 7), (4, -11)]
"""

from __future__ import annotations

import shlex
from collections.abc import Mapping
from typing import Any, NamedTuple

from cgkit.core.conventions import HB, PROFILES, Convention
from cgkit.core.params import variadic
from cgkit.core.registry import Algorithm
from cgkit.core.trace import DEFAULT_MAX_STEPS, Trace


class Problem(NamedTuple):
    """What to trace: an algorithm, its parameters (by name), its convention.

    ``params`` may leave out parameters that have defaults; ``pinned`` names
    switches a checked table must follow (no full marks for another
    convention's table, ``--pin``).
    """

    algorithm: Algorithm[...]
    params: Mapping[str, Any]
    convention: Convention = HB
    pinned: frozenset[str] = frozenset()
    max_steps: int = DEFAULT_MAX_STEPS

    def arguments(self) -> dict[str, Any]:
        """Keyword arguments for the algorithm: every parameter, defaults filled in."""
        args = {p.name: self.params.get(p.name, p.default) for p in self.algorithm.params}
        if "convention" in self.algorithm.takes:
            args["convention"] = self.convention
        if "max_steps" in self.algorithm.takes:
            args["max_steps"] = self.max_steps
        return args

    def trace(self) -> Trace:
        """Run it."""
        return self.algorithm(**self.arguments())

    def words(self) -> list[str]:
        """The command words after ``cgkit`` that trace this problem.

        Parameters equal to their default are left out; convention switches
        are spelled against the profile they override.
        """
        alg = self.algorithm
        words = alg.command.split()
        spread = variadic(alg.params)
        for p in alg.params:
            if p.name not in self.params or (p.option and self.params[p.name] == p.default):
                continue
            value = p.words(self.params[p.name])
            if not p.option and p.many and p is not spread:
                value = [" ".join(value)]  # one of two lists: one word each
            words += [p.flag, *value] if p.option else value
        base = PROFILES.get(self.convention.base, HB)
        if alg.conventions and base.profile != "hb":
            words += ["--convention", base.profile]
        for s in alg.switches:
            if self.convention[s] != base[s]:
                words += [s.flag, self.convention[s]]
        for key in sorted(self.pinned):
            words += ["--pin", key]
        return words

    @property
    def command(self) -> str:
        """The shell command that traces it: ``cgkit line bresenham 20,10 30,18``."""
        return "cgkit " + shlex.join(self.words())
