"""Assignment specs: TOML read, validated, and turned into typed questions.

A spec is written once by the instructor (examples in ``assignments/``; the
format in docs/assignments.md)::

    [assignment]
    id = "lines-hw"
    variants = "v2"                     # the variant scheme (default; "v1": cgkit 0.1's)
    [[question]]
    id = "q1"
    problem = "line bresenham"          # TOPIC ALGORITHM, as on the command line
    submit = "table"                    # table | framebuffer | code | value
    pin = ["tie"]                       # other conventions of these switches lose marks
    prompt = "Trace Bresenham's algorithm from {start} to {end}."
    [question.params]
    start = { x = [0, 20], y = [0, 20] }
    end = { template = "{x},{y}", x = [10, 40], y = { choice = [0, 30] } }
    [question.constraints]
    steps = [8, 14]

Parameter spaces (:class:`Space`): a point ``{x = [lo, hi], y = [lo, hi]}``
or a fixed ``[x, y]``; an integer ``[lo, hi]`` or a fixed number;
``{choice = [...]}`` (values as typed on the command line); a ``template``,
the command-line text with each ``{part}`` drawn from its own range or
choice (how polygons, grids and lists vary); or a fixed command-line string.
Every error names the file, the key and what was expected.

A parameter may be given under an older spelling it is still accepted by on
the command line (``polygon`` for supersample's ``points``, ``n`` for its
``subpixels``): specs written before a rename keep working, their prompts'
``{polygon}`` too, and the values are drawn under the name the spec wrote,
so a released student's parameters never change with a rename.  A setting
that has become a convention switch (``serpentine``, ``matrix``) may still
be given a fixed choice in ``[question.params]``.

Decisions
    *Bounded.*  A spec is at most :data:`MAX_SPEC_BYTES` and its arrays and
    inline tables nest at most :data:`MAX_DEPTH` deep (checked before
    ``tomllib``, which recurses once per level and would overflow the stack).
    *No unknown keys*, in ``[assignment]`` as in ``[[question]]``: a
    misspelt ``variants`` would otherwise silently change every student's
    parameters.
"""

from __future__ import annotations

import re
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cgkit.assign.coursekeys import SCHEMES, V2
from cgkit.assign.errors import SpecError as SpecError  # its home; re-exported for callers
from cgkit.assign.grading import GRADING_KEYS, grading_policy
from cgkit.assign.nesting import nesting
from cgkit.assign.spaces import Space as Space  # re-exported: specs hold spaces
from cgkit.assign.spaces import fill as fill
from cgkit.assign.spaces import read_params
from cgkit.assign.spaces import spellings as spellings
from cgkit.assign.spaces import string as _str
from cgkit.check.compare import Policy
from cgkit.core import registry
from cgkit.core.conventions import PROFILES, Convention, profile, switch
from cgkit.core.problem import Problem

SUBMIT_KINDS = ("table", "framebuffer", "code", "value")
_ID = re.compile(r"^[a-z0-9][a-z0-9_-]{0,63}$")
_ASSIGNMENT_KEYS = {"id", "title", "instructions", "variants"}
MAX_SPEC_BYTES = 1_000_000
"""Largest spec read (the shipped ones are a few kilobytes)."""
MAX_DEPTH = 16
"""Deepest nesting of arrays and inline tables (a parameter space needs 3)."""


@dataclass(frozen=True)
class Question:
    """One validated question."""

    id: str
    title: str
    algorithm: registry.Algorithm[...]
    submit: str
    points: int
    convention: Convention
    pinned: frozenset[str]
    params: Mapping[str, Space]
    constraints: Mapping[str, Any]
    prompt: str
    answer: str = ""
    function: str = ""
    libraries: tuple[str, ...] = ()
    min_distinct: int = 0  # assign check fails below min(min_distinct, students) variants
    few_variants: str = ""  # why the question cannot give every student their own variant
    variant_scheme: str = V2
    """The draws of :mod:`cgkit.assign.variants` (the assignment's ``variants``)."""
    grading: Policy = field(default_factory=Policy)  # required columns (cgkit.assign.grading)

    def problem(self, params: Mapping[str, Any]) -> Problem:
        """This question for one student's parameters (a variant's ``params``)."""
        return Problem(self.algorithm, params, self.convention, self.pinned)

    def policy(self) -> Policy:
        """How a table answer is graded: the grading keys, ``pin`` and ``points``."""
        return self.grading._replace(pinned=self.pinned, max_score=self.points)


@dataclass(frozen=True)
class Assignment:
    """A validated assignment spec."""

    id: str
    title: str
    instructions: str
    questions: tuple[Question, ...]
    source: str = ""
    text: str = field(default="", repr=False)
    variant_scheme: str = V2

    def question(self, qid: str) -> Question:
        """The question with id ``qid``."""
        for q in self.questions:
            if q.id == qid:
                return q
        raise SpecError(self.source, "question", "one of " + ", ".join(
            q.id for q in self.questions), qid)


def load(path: Path) -> Assignment:
    """Read and validate a spec file."""
    name = str(path)
    try:
        with path.open("rb") as f:
            data = f.read(MAX_SPEC_BYTES + 1)
        text = data.decode("utf-8")
    except OSError as e:
        raise SpecError(name, "file", "a readable TOML file", e.strerror) from None
    except UnicodeDecodeError:
        raise SpecError(name, "file", "UTF-8 text") from None
    if len(data) > MAX_SPEC_BYTES:
        raise SpecError(name, "file", f"at most {MAX_SPEC_BYTES} bytes")
    return parse(text, name)


def parse(text: str, name: str = "<spec>") -> Assignment:
    """Validate spec text (see the module docstring for the format)."""
    if len(text) > MAX_SPEC_BYTES:
        raise SpecError(name, "file", f"at most {MAX_SPEC_BYTES} characters")
    deepest = nesting(text)
    if deepest > MAX_DEPTH:
        raise SpecError(name, "file", f"arrays and inline tables nested at most {MAX_DEPTH} "
                        f"deep, got {deepest}")
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise SpecError(name, "file", "valid TOML", str(e)) from None
    unknown = set(data) - {"assignment", "question"}
    if unknown:
        raise SpecError(name, sorted(unknown)[0], "only [assignment] and [[question]] tables")
    head = _table(data, "assignment", name, "assignment")
    aid, scheme = _head(head, name)
    questions_raw = data.get("question")
    if not isinstance(questions_raw, list) or not questions_raw:
        raise SpecError(name, "question", "at least one [[question]] table")
    questions = tuple(_question(q, i, name, scheme) for i, q in enumerate(questions_raw))
    ids = [q.id for q in questions]
    dup = next((q for q in ids if ids.count(q) > 1), None)
    if dup:
        raise SpecError(name, f"question {dup!r}", "unique question ids", dup)
    return Assignment(aid, _str(head.get("title", aid), name, "assignment.title"),
                      _str(head.get("instructions", ""), name, "assignment.instructions"),
                      questions, name, text, scheme)


def _head(head: Mapping[str, Any], name: str) -> tuple[str, str]:
    """The ``[assignment]`` table's id and variant scheme, its keys checked."""
    extra = sorted(set(head) - _ASSIGNMENT_KEYS)
    if extra:
        raise SpecError(name, f"assignment.{extra[0]}", "one of "
                        + ", ".join(sorted(_ASSIGNMENT_KEYS)))
    chosen = head.get("variants", "v2")
    scheme = SCHEMES.get(chosen) if isinstance(chosen, str) else None
    if scheme is None:
        raise SpecError(name, "assignment.variants", "the variant scheme, one of "
                        + ", ".join(f"'{k}'" for k in SCHEMES), chosen)
    return _id(head.get("id"), name, "assignment.id"), scheme


def _table(data: Mapping[str, Any], key: str, name: str, where: str) -> dict[str, Any]:
    v = data.get(key)
    if not isinstance(v, dict):
        raise SpecError(name, where, "a table")
    return v


def _id(v: Any, name: str, key: str) -> str:
    if not isinstance(v, str) or not _ID.match(v):
        raise SpecError(name, key, "an id of lowercase letters, digits, '-' or '_'", v)
    return v


_QUESTION_KEYS = {"id", "title", "problem", "submit", "points", "convention", "switches", "pin",
                  "params", "constraints", "prompt", "answer", "function", "libraries",
                  "min_distinct", "few_variants", *GRADING_KEYS}

LIBRARIES = ("numpy",)
"""Packages a code question may let student code import in the sandbox (``libraries``)."""


def _question(raw: Any, index: int, name: str, scheme: str) -> Question:
    where = f"question[{index}]"
    if not isinstance(raw, dict):
        raise SpecError(name, where, "a table")
    unknown = sorted(set(raw) - _QUESTION_KEYS)
    if unknown:
        raise SpecError(name, f"{where}.{unknown[0]}", "one of " + ", ".join(sorted(
            _QUESTION_KEYS)))
    qid = _id(raw.get("id"), name, f"{where}.id")
    where = f"question {qid!r}"
    problem = _str(raw.get("problem"), name, f"{where}.problem").split()
    try:
        alg = registry.get(*problem) if len(problem) == 2 else None
    except KeyError:
        alg = None
    if alg is None:
        known = ", ".join(a.command for a in registry.algorithms())
        raise SpecError(name, f"{where}.problem", f"TOPIC ALGORITHM, one of {known}",
                        raw.get("problem"))
    submit = raw.get("submit", "table")
    if submit not in SUBMIT_KINDS:
        raise SpecError(name, f"{where}.submit", "one of " + ", ".join(SUBMIT_KINDS), submit)
    points = raw.get("points", 1)
    if not isinstance(points, int) or isinstance(points, bool) or not 1 <= points <= 1000:
        raise SpecError(name, f"{where}.points", "an integer from 1 to 1000", points)
    raw = _old_switches(raw, alg, name, where)
    conv = _convention(raw, alg, name, where)
    pin = raw.get("pin", [])
    if not isinstance(pin, list) or any(p not in alg.conventions for p in pin):
        raise SpecError(name, f"{where}.pin", "a list of switches of this algorithm ("
                        + ", ".join(alg.conventions) + ")", pin)
    params = read_params(raw.get("params", {}), alg, name, where)
    from cgkit.assign.variants import check_constraints_spec

    constraints = raw.get("constraints", {})
    if not isinstance(constraints, dict):
        raise SpecError(name, f"{where}.constraints", "a table")
    check_constraints_spec(constraints, alg, name, where)
    prompt = _str(raw.get("prompt", ""), name, f"{where}.prompt")
    names = set(spellings(alg))
    for m in re.finditer(r"\{([A-Za-z_][A-Za-z0-9_]*)\}", prompt):
        if m[1] not in names and m[1] != "k":
            raise SpecError(name, f"{where}.prompt", "placeholders among "
                            + ", ".join("{" + n + "}" for n in sorted(names)), "{" + m[1] + "}")
    answer = raw.get("answer", "")
    if submit == "value" and not answer:
        raise SpecError(name, f"{where}.answer", "the result key a value question asks for")
    function = raw.get("function", "")
    if submit == "code" and not function:
        raise SpecError(name, f"{where}.function", "the function name students implement")
    libraries = raw.get("libraries", [])
    if (not isinstance(libraries, list) or any(lib not in LIBRARIES for lib in libraries)
            or (libraries and submit != "code")):
        raise SpecError(name, f"{where}.libraries", "for a code question, a list of packages "
                        "among " + ", ".join(LIBRARIES), libraries)
    return Question(qid, _str(raw.get("title", qid), name, f"{where}.title"), alg, submit,
                    points, conv, frozenset(pin), params, constraints,
                    prompt, _str(answer, name, f"{where}.answer"),
                    _str(function, name, f"{where}.function"), tuple(libraries),
                    *_pool_keys(raw, name, where), scheme, grading_policy(raw, name, where))


def _pool_keys(raw: Mapping[str, Any], name: str, where: str) -> tuple[int, str]:
    """``min_distinct`` and ``few_variants`` (see :class:`Question`)."""
    least = raw.get("min_distinct", 0)
    if not isinstance(least, int) or isinstance(least, bool) or not 0 <= least <= 1_000_000:
        raise SpecError(name, f"{where}.min_distinct", "an integer from 0 to 1000000", least)
    return least, _str(raw.get("few_variants", ""), name, f"{where}.few_variants").strip()


def _convention(raw: Mapping[str, Any], alg: registry.Algorithm[...], name: str,
                where: str) -> Convention:
    base = raw.get("convention", "hb")
    if base not in PROFILES:
        raise SpecError(name, f"{where}.convention", "one of " + ", ".join(PROFILES), base)
    switches = raw.get("switches", {})
    if not isinstance(switches, dict):
        raise SpecError(name, f"{where}.switches", "a table of switch = choice")
    for key, value in switches.items():
        if key not in alg.conventions:
            raise SpecError(name, f"{where}.switches.{key}", "a switch of this algorithm ("
                            + ", ".join(alg.conventions) + ")")
        if value not in switch(key).names:
            raise SpecError(name, f"{where}.switches.{key}", "one of "
                            + ", ".join(switch(key).names), value)
    return profile(base).with_choices(**switches)


def _old_switches(raw: dict[str, Any], alg: registry.Algorithm[...], name: str,
                  where: str) -> dict[str, Any]:
    """The question with any switch its params give (an older spelling) moved to its switches.

    Settings such as Floyd–Steinberg's ``serpentine`` were parameters before
    they became convention switches; a spec giving one a fixed value in
    ``[question.params]`` still means that choice.
    """
    params = raw.get("params", {})
    if not isinstance(params, dict):
        return raw
    moved = {k: v for k, v in params.items() if k in alg.conventions and k not in spellings(alg)}
    if not moved:
        return raw
    switches = raw.get("switches", {})
    if not isinstance(switches, dict):
        return raw  # refused as it is by _convention
    for key, value in moved.items():
        if not isinstance(value, str):
            raise SpecError(name, f"{where}.params.{key}", f"one choice of the {key} switch "
                            "(a switch is the same for every student)", value)
        if switches.get(key, value) != value:
            raise SpecError(name, f"{where}.params.{key}", f"the same choice as "
                            f"switches.{key}", value)
    return {**raw, "params": {k: v for k, v in params.items() if k not in moved},
            "switches": {**moved, **switches}}
