"""``cgkit TOPIC ALGORITHM ARGS [OPTIONS]``: one click command per declared algorithm.

The command is built from the declaration: its parameters (positional or
``--option`` as the signature says, list kinds taking one word or several,
older spellings as hidden aliases), the convention switches it reads, and
the options every algorithm shares, defined once here.  :func:`parse_problem`
turns command words into a :class:`~cgkit.core.problem.Problem` with the
same parser, so ``cgkit grade --problem`` and a handout's printed command
read exactly as the CLI does.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from typing import Any

import click

from cgkit.commands import options
from cgkit.commands.show import check_framebuffer, check_table, emit
from cgkit.core import registry
from cgkit.core.conventions import profile
from cgkit.core.kinds import Kind
from cgkit.core.params import Param, variadic
from cgkit.core.problem import Problem
from cgkit.core.trace import DEFAULT_MAX_STEPS, Trace

_NEGATIVE = re.compile(r"^-(\d|\.\d)")
MAX_ECHO = 60
"""Characters of a refused value an error message shows (the rest is cut)."""


def echo(value: str) -> str:
    """A refused value as an error shows it: quoted, and cut if long.

    Examples
    --------
    >>> echo("2;3"), echo("1,1 " * 40)[-19:]
    ("'2;3'", "'… (160 characters)")
    """
    if len(value) <= MAX_ECHO:
        return repr(value)
    return repr(value[:MAX_ECHO]) + f"… ({len(value)} characters)"


class KindType(click.ParamType):  # type: ignore[type-arg]
    """A click type that parses with a cgkit :class:`~cgkit.core.kinds.Kind`."""

    def __init__(self, kind: Kind) -> None:
        self.kind = kind
        self.name = kind.name

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> Any:
        if not isinstance(value, str):
            return value
        try:
            return self.kind.parse(value)
        except (ValueError, ArithmeticError):
            self.fail(f"expected {self.kind.expected}, got {echo(value)}", param, ctx)


def _is_option(token: str) -> bool:
    return token.startswith("-") and not _NEGATIVE.match(token) and token != "-"


class AlgorithmCommand(click.Command):
    """A command whose arguments may be negative points such as ``-6,-1``, and whose
    list options take several words (``--t 0 1/4 1/2``); ``fixed`` are the spellings of
    list options with a fixed number of items, which take words only until they parse."""

    fixed: Mapping[str, Kind] = {}

    def parse_args(self, ctx: click.Context, args: list[str]) -> list[str]:
        known = {opt for p in self.params for opt in (*p.opts, *p.secondary_opts)}
        known.update(ctx.help_option_names)
        multiple = {o for p in self.params if isinstance(p, click.Option) and p.multiple
                    and isinstance(p.type, click.ParamType) and p.name != "pin"
                    for o in p.opts}
        args = _spread(args, multiple, self.fixed)
        for tok in args:
            if tok == "--":
                break
            name = tok.split("=")[0]
            if _is_option(tok) and name not in known:
                raise click.NoSuchOption(name, options.no_picture(name, known), ctx=ctx,
                                         possibilities=sorted(known))
        return super().parse_args(ctx, args)


def _spread(args: list[str], multiple: set[str],
            fixed: Mapping[str, Kind] | None = None) -> list[str]:
    """``--points a b c`` becomes ``--points a --points b --points c``.

    Values run until the next option (a word starting with ``-`` that is not a
    negative number) or ``--``; for a ``fixed`` list, until its words parse (a
    quoted word of several items is the whole list, right or wrong).
    """
    out: list[str] = []
    current: str | None = None
    taken: list[str] = []
    for tok in args:
        if tok == "--" or _is_option(tok):
            current = tok if tok in multiple else None
            taken = []
            if current is None:
                out.append(tok)
            continue
        if current is None:
            out.append(tok)
            continue
        out += [current, tok]
        taken.append(tok)
        whole = len(taken) == 1 and len(tok.split()) > 1
        if fixed and current in fixed and (whole or _parses(fixed[current], taken)):
            current = None  # the list is complete: what follows is positional
    return out


def _parses(kind: Kind, words: list[str]) -> bool:
    try:
        kind.parse("\n".join(words))
    except (ValueError, ArithmeticError):
        return False
    return True


def _alias_dest(p: Param, alias: str) -> str:
    return f"alias_{p.name}_{alias.lstrip('-').replace('-', '_')}"


def _raw(p: Param, spread: Param | None) -> bool:
    """Is the parameter taken as several words (a list option, the variadic positional)?"""
    return p.many and (p.option or p is spread)


def _param_options(params: tuple[Param, ...]) -> list[click.Parameter]:
    """A click parameter per declared parameter, and a hidden option per old spelling.

    Lists taken as several words arrive as raw words and are parsed by
    :func:`_value`; everything else is parsed by click with its kind.
    """
    out: list[click.Parameter] = []
    spread = variadic(params)
    for p in params:
        raw = _raw(p, spread)
        kind = None if raw else KindType(p.kind)
        if p.option:
            extra = {} if p.default is None or raw else {"default": p.default,
                                                        "show_default": True}
            out.append(click.Option([p.flag, p.name], metavar=p.kind.metavar, help=p.help,
                                    multiple=raw, type=kind, hidden=p.hidden, **extra))
        else:
            out.append(click.Argument([p.name], nargs=-1 if raw else 1,
                                      required=p.required and not p.aliases and not raw,
                                      type=kind,
                                      metavar=p.name.upper() + ("..." if raw else "")))
        for alias in p.aliases:
            # An older spelling of a list was an option: it takes several words even where
            # the list is now one word (two list positionals, such as two curves).
            out.append(click.Option([alias, _alias_dest(p, alias)], hidden=True,
                                    multiple=p.many, type=None if p.many else kind))
    return out


def _given(ctx: click.Context, name: str, value: Any) -> bool:
    source = ctx.get_parameter_source(name)
    return value not in (None, ()) and source is not click.core.ParameterSource.DEFAULT


def _value(p: Param, kw: dict[str, Any], ctx: click.Context, spread: Param | None) -> Any:
    """The parameter's value: from its own words or from one of its old spellings."""
    own = kw.get(p.name)
    used = [a for a in p.aliases if kw.get(_alias_dest(p, a)) not in (None, ())]
    if used and _given(ctx, p.name, own):
        raise click.UsageError(f"give {p.display} or {used[0]}, not both", ctx=ctx)
    if len(used) > 1 and not p.parts:  # two old spellings of one list (--line, --polygon)
        raise click.UsageError(f"give {used[0]} or {used[1]}, not both", ctx=ctx)
    raw = _raw(p, spread)
    if not raw and not (used and p.many):
        if used:
            return kw[_alias_dest(p, used[0])]
        if own is None and p.required:
            raise click.MissingParameter(ctx=ctx, param_hint=p.display,
                                         param_type="option" if p.option else "argument")
        return p.default if own is None else own
    words = [*((own or ()) if raw else ()), *(w for a in used for w in kw[_alias_dest(p, a)])]
    if not words:
        if p.required:
            raise click.MissingParameter(ctx=ctx, param_hint=p.display,
                                         param_type="option" if p.option else "argument")
        return p.default
    try:
        return p.kind.parse("\n".join(words))
    except (ValueError, ArithmeticError):
        hint = p.display if p.option else f"'{p.display}'"
        if used and not own:  # given under an older spelling: name that too
            hint += f" ({used[0]})"
        raise click.BadParameter(f"expected {p.kind.expected}, got {echo(' '.join(words))}",
                                 ctx=ctx, param_hint=hint) from None


def _with_kinds(params: tuple[Param, ...], kinds: Mapping[str, Kind] | None
                ) -> tuple[Param, ...]:
    """The parameters, with some kinds replaced (frame-scale bounds for a frame buffer)."""
    if not kinds:
        return params
    return tuple(p._replace(kind=kinds.get(p.kind.name, p.kind)) for p in params)


def problem_of(alg: registry.Algorithm[...], kw: dict[str, Any], ctx: click.Context,
               kinds: Mapping[str, Kind] | None = None) -> Problem:
    """The problem the parsed command-line values state."""
    params_ = _with_kinds(alg.params, kinds)
    spread = variadic(params_)
    params = {p.name: _value(p, kw, ctx, spread) for p in params_}
    conv = profile(kw.get("convention") or "hb")
    if alg.conventions:
        conv = conv.with_choices(**{k: kw.get(f"conv_{k}") for k in alg.conventions})
    return Problem(alg, params, conv, frozenset(kw.get("pin") or ()),
                   kw.get("max_steps", DEFAULT_MAX_STEPS))


def build_command(alg: registry.Algorithm[...],
                  kinds: Mapping[str, Kind] | None = None) -> click.Command:
    """The click command for one declared algorithm (``kinds`` replaces parameter kinds
    by name: the wider bounds a frame-buffer problem may have)."""

    def callback(**kw: Any) -> None:
        ctx = click.get_current_context()
        style = options.style(kw["precision"], kw["fractions"])
        options.check_picture_names(kw)
        problem = problem_of(alg, kw, ctx)
        trace = problem.trace()
        if kw["check"] is None:
            emit(trace, kw["fmt"], style, kw)
        elif options.is_framebuffer(kw["check"], kw["check_as"]):
            check_framebuffer(alg, trace, kw)
        else:
            check_table(alg, trace, kw["check"], kw["fmt"], style, problem.pinned,
                        kw["tolerance"])

    positional = [p for p in alg.params if not p.option]
    arg_help = "\n".join(f"  {p.display:<10} {p.help}" for p in positional)
    arguments = f"\b\nArguments:\n{arg_help}\n\n" if arg_help else ""
    examples = "\n  ".join((alg.example, *alg.examples))
    heading = "Examples" if alg.examples else "Example"
    help_text = f"{alg.summary}\n\n{arguments}\b\n{heading} (exam style):\n  {examples}"
    command = AlgorithmCommand(alg.name,
                               params=[*_param_options(_with_kinds(alg.params, kinds)),
                                       *options.shared(alg)],
                               callback=callback, help=help_text, short_help=alg.title,
                               context_settings={"ignore_unknown_options": True})
    command.fixed = {flag: p.kind for p in alg.params if p.kind.fixed
                     for flag in (p.flag, *p.aliases)}
    return command


def parse_problem(words: Sequence[str], kinds: Mapping[str, Kind] | None = None) -> Problem:
    """A problem written as command words: ``circle midpoint 9 --center 4,-2``.

    ``kinds`` replaces parameter kinds by name (see :func:`build_command`).
    Bad words raise :class:`click.UsageError` naming them.
    """
    topic = words[0] if words else ""
    single = registry.single(topic) if topic in registry.topics() else None
    if single is not None:
        alg, rest = single, list(words[1:])
    else:
        if len(words) < 2:
            raise click.BadParameter("expected TOPIC ALGORITHM ARGS, e.g. 'line bresenham "
                                     "20,10 30,18'", param_hint="--problem")
        try:
            alg = registry.get(words[0], words[1])
        except KeyError:
            raise click.BadParameter(f"no algorithm {echo(' '.join(words[:2]))} (see 'cgkit "
                                     "list')", param_hint="--problem") from None
        rest = list(words[2:])
    command = build_command(alg, kinds)
    with command.make_context(f"cgkit {alg.command}", rest) as ctx:
        return problem_of(alg, dict(ctx.params), ctx, kinds)


def run_problem(words: Sequence[str]) -> tuple[registry.Algorithm[...], Trace, frozenset[str]]:
    """Parse and run: the algorithm, its trace and the switches pinned with ``--pin``."""
    problem = parse_problem(words)
    return problem.algorithm, problem.trace(), problem.pinned


