"""The command line: a thin typer layer that parses, calls ``robocalc.core`` and renders.

Each command family lives in its own module of this package and exposes
``register(app)``; the one table of them is :mod:`robocalc.cli.commands`. The shared options
(``--json``, ``--precision`` ...) are the table :data:`robocalc.cli.options.SHARED_OPTIONS`.
Numeric commands must not import sympy at module level (start-up time matters).
"""

from __future__ import annotations

import contextlib
import errno
import gc
import importlib
import importlib.util
import inspect
import os
import sys
import types
from typing import Optional

import typer

from robocalc import errors, i18n
from robocalc.cli import options
from robocalc.cli.commands import COMMAND_INDEX, COMMAND_MODULES

app = typer.Typer(
    name="robocalc",
    help="Calculator and exercise checker for «Вовед во роботиката» (Lazarevska, 2021).\n\n"
         "Angles are degrees unless written with a unit (0.5rad) or --rad is given.",
    no_args_is_help=True,
    # --install-completion / --show-completion: typer imports their module anyway; building the
    # two options costs ~0.3 ms of start-up (measured with bench/run.py, issue 8 item 18)
    add_completion=True,
    pretty_exceptions_enable=False,
    context_settings={"help_option_names": ["-h", "--help"]},
)


def _root(**values) -> None:
    """Options shared by all commands; they may be typed anywhere on the line."""
    if values.pop("version", False):
        from robocalc import __version__

        typer.echo(f"robocalc {__version__}")
        raise typer.Exit(0)
    options.apply(values)
    i18n.set_lang(options.current.lang)
    _collect_garbage_again()


def _root_signature() -> inspect.Signature:
    """The root callback's parameters, made from the one table options.SHARED_OPTIONS."""
    params = []
    for o in options.SHARED_OPTIONS:
        kw = {"min": o.limits[0], "max": o.limits[1]} if o.limits else {}
        default = typer.Option(None if o.takes_value else False, o.flag, help=o.help, **kw)
        params.append(inspect.Parameter(o.dest, inspect.Parameter.KEYWORD_ONLY, default=default,
                                        annotation=Optional[o.value] if o.takes_value else bool))
    params.append(inspect.Parameter("version", inspect.Parameter.KEYWORD_ONLY, annotation=bool,
                                    default=typer.Option(False, "--version", help="Print the version and exit.")))
    return inspect.Signature(params)


_root.__signature__ = _root_signature()
app.callback()(_root)


class lazy_module:
    """A module imported at its first attribute: a command module's core module that only its
    commands use is not imported by ``robocalc --help`` (issue 9 item 3)."""

    def __init__(self, name: str):
        self.__name = name

    def __getattr__(self, attr: str):
        return getattr(importlib.import_module(self.__name), attr)


_loaded: set[str] = set()


def _load_commands(modules: list[str]) -> None:
    for name in modules:
        if name in _loaded:
            # a group that loads only the sub-command typed (traj) adds the one typed now (in-process reuse)
            more = getattr(sys.modules.get(f"robocalc.cli.{name}"), "load_more", None)
            if more is not None:
                more()
            continue
        modname = f"robocalc.cli.{name}"
        if importlib.util.find_spec(modname) is None:
            continue
        importlib.import_module(modname).register(app)
        _loaded.add(name)


def _first_command(args: list[str]) -> str | None:
    i = 0
    while i < len(args):
        a = args[i]
        if a == "--":
            return None
        if a.startswith("-"):
            if options.GLOBAL_FLAGS.get(a.split("=", 1)[0]) and "=" not in a:
                i += 1
            i += 1
            continue
        return a
    return None


#: the arguments of the command line being run (a group may load only the sub-command typed)
command_args: list[str] = []


def _command(args: list[str]):
    global command_args
    command_args = list(args)
    name = _first_command(args)
    wanted = COMMAND_INDEX.get(name) if name else None
    _load_commands([wanted] if wanted else COMMAND_MODULES)
    _use_usage_classes(app)
    if name is None and _wants_help(args):
        with _listed_only():
            root = typer.main.get_command(app)
    else:
        root = typer.main.get_command(app)
    _add_shared_help(root)
    return root


@contextlib.contextmanager
def _listed_only():
    """The root's help lists each command by its name and help text only: the commands'
    parameters (typer reads every signature and its type hints, a third of ``--help``) are
    not built for it (issue 9 item 3)."""
    import copy

    real = typer.main.get_command_from_info

    def listed(command_info, **kw):
        cb = command_info.callback

        def stub() -> None:
            pass

        stub.__name__, stub.__qualname__, stub.__doc__ = cb.__name__, cb.__qualname__, cb.__doc__
        info = copy.copy(command_info)
        info.callback = stub
        return real(info, **kw)

    typer.main.get_command_from_info = listed
    try:
        yield
    finally:
        typer.main.get_command_from_info = real


def _add_shared_help(group) -> None:
    """Every sub-command's --help ends with the shared options (they stand anywhere on the line,
    but click would list them only in the root's help)."""
    epilog = options.help_epilog()
    for cmd in getattr(group, "commands", {}).values():
        cmd.epilog = epilog
        _add_shared_help(cmd)


def _early_lang(args: list[str]) -> None:
    """Set the language before parsing, so that usage errors are in it too."""
    for i, a in enumerate(args):
        value = a.split("=", 1)[1] if a.startswith("--lang=") else (
            args[i + 1] if a == "--lang" and i + 1 < len(args) else None)
        if value in i18n.LANGUAGES:
            i18n.set_lang(value)


def _click_exceptions():
    """Typer >= 0.25 vendors click as ``typer._click``; older releases use click itself."""
    try:
        from typer._click.exceptions import ClickException, NoArgsIsHelpError
        from typer.exceptions import Abort, Exit
    except ImportError:  # pragma: no cover - older typer
        from click.exceptions import Abort, ClickException, Exit, NoArgsIsHelpError
    return ClickException, NoArgsIsHelpError, Exit, Abort


def _click_module():
    """click's exceptions module (vendored by typer >= 0.25) and its control-character escape."""
    try:
        from typer._click import exceptions
        from typer._click.utils import _escape_control_characters as escape
    except ImportError:  # pragma: no cover - older typer
        from click import exceptions

        try:
            from click.utils import _escape_control_characters as escape
        except ImportError:
            def escape(text: str) -> str:
                return text
    return exceptions, escape


# ---------------------------------------------------------------- usage errors as notes
#
# click words its usage errors in English. Each is rendered instead from the exception's type
# and attributes through a catalogue code (robocalc/messages.py, "command line"); two that click
# raises as a bare UsageError (an unknown command, extra arguments) get their fields from the
# group and command classes below. A note whose English differs from click's own text (a click
# release that words it otherwise) falls back to click's text, so English never changes.

class _UsageGroup(typer.core.TyperGroup):
    """A group that remembers the unknown command name it refuses (as ``err.robocalc_note``)."""

    def resolve_command(self, ctx, args):
        exceptions, _ = _click_module()
        try:
            return super().resolve_command(ctx, args)
        except exceptions.UsageError as e:
            if type(e) is exceptions.UsageError and args and self.get_command(ctx, args[0]) is None:
                import difflib

                from robocalc.core.notes import note

                matches = difflib.get_close_matches(args[0], list(self.commands)) \
                    if getattr(self, "suggest_commands", False) and self.commands else []
                e.robocalc_note = (note("cli.no_such_command_suggest", name=args[0],
                                        suggestions=", ".join(f"{m!r}" for m in matches))
                                   if matches else note("cli.no_such_command", name=args[0]))
            raise


class _UsageCommand(typer.core.TyperCommand):
    """A command that names the extra arguments it refuses (as ``err.robocalc_note``)."""

    def parse_args(self, ctx, args):
        if ctx.allow_extra_args or ctx.resilient_parsing:
            return super().parse_args(ctx, args)
        ctx.allow_extra_args = True      # let click parse, then refuse the rest here
        try:
            rest = super().parse_args(ctx, args)
        finally:
            ctx.allow_extra_args = False
        if rest:
            from robocalc.core.notes import note

            exceptions, escape = _click_module()
            typo = _misspelt_option(self, rest)
            if typo is not None:
                # the commands read negative numbers as values (ignore_unknown_options), so a
                # misspelt option lands here: say which option was meant, not "extra argument"
                n = note("cli.unknown_option_suggest", name=typo[0], suggestion=typo[1])
                err = exceptions.UsageError(str(n), ctx)
                err.robocalc_note = n
                raise err
            extra = " ".join(escape(str(a)) for a in rest)
            err = exceptions.UsageError(f"Got unexpected extra argument(s) ({extra})", ctx)
            err.robocalc_note = note("cli.extra_arguments", args=extra)
            raise err
        return rest


def _misspelt_option(command, rest) -> tuple[str, str] | None:
    """(``--seqq``, ``--seq``): the first left-over word that looks like an option and is close to
    one of the command's own or the shared options (issue 8 item 13)."""
    import difflib

    known = {o for p in command.params for o in (*p.opts, *p.secondary_opts) if o.startswith("--")}
    known |= set(options.GLOBAL_FLAGS)
    for word in rest:
        word = str(word)
        if word.startswith("--") and len(word) > 2:
            name = word.split("=", 1)[0]
            close = difflib.get_close_matches(name, sorted(known), n=1, cutoff=0.6)
            if close:
                return name, close[0]
    return None


def _use_usage_classes(typer_app) -> None:
    """Every group and command of the app is built with the classes above (the modules that
    register them need not know)."""
    from typer.models import DefaultPlaceholder

    if isinstance(typer_app.info.cls, DefaultPlaceholder) or typer_app.info.cls in (None, typer.core.TyperGroup):
        typer_app.info.cls = _UsageGroup
    for info in typer_app.registered_commands:
        if info.cls in (None, typer.core.TyperCommand):
            info.cls = _UsageCommand
    for group in typer_app.registered_groups:
        if group.typer_instance is not None:
            _use_usage_classes(group.typer_instance)


def _param_hint(e) -> str | None:
    """The parameter a BadParameter names, as click writes it ("'--chapter' / '-c'")."""
    hint = e.param_hint if e.param_hint is not None else (
        e.param.get_error_hint(e.ctx) if e.param is not None else None)
    if hint is not None and not isinstance(hint, str):
        hint = " / ".join(repr(x) for x in hint)
    return hint


def _usage_candidate(e):
    """The note of a click usage error, from its type and attributes (None: not known)."""
    from robocalc.core.notes import note

    exceptions, _ = _click_module()
    given = getattr(e, "robocalc_note", None)
    if given is not None:
        return given
    if isinstance(e, exceptions.MissingParameter):
        hint = _param_hint(e)
        kind = e.param_type or (e.param.param_type_name if e.param is not None else None)
        msg = e.message
        if e.param is not None:
            try:
                extra = e.param.type.get_missing_message(param=e.param, ctx=e.ctx)
            except TypeError:  # pragma: no cover - older click: (param) only
                extra = e.param.type.get_missing_message(e.param)
            if extra:
                msg = f"{msg}. {extra}" if msg else extra
        extra = f" {msg}" if msg else ""
        if not hint:
            return None
        if kind == "argument":
            return note("cli.missing_argument", name=hint, extra=extra)
        if kind == "option":
            return note("cli.missing_option", name=hint, extra=extra)
        return None
    if isinstance(e, exceptions.BadParameter):
        hint = _param_hint(e)
        if hint is None:
            return note("cli.invalid_value", reason=e.message)
        return note("cli.invalid_value_for", name=hint, reason=e.message)
    if isinstance(e, exceptions.NoSuchOption):
        if e.possibilities:
            return note("cli.no_such_option_possible", name=e.option_name,
                        options=", ".join(sorted(e.possibilities)))
        return note("cli.no_such_option", name=e.option_name)
    if isinstance(e, exceptions.BadOptionUsage):
        for n in (note("cli.option_needs_value", name=e.option_name),
                  note("cli.option_takes_no_value", name=e.option_name)):
            if str(n) == e.format_message():
                return n
    return None


def usage_note(e):
    """A click usage error as a Note: its message, and the --help hint when it has a context.
    The English is click's own text exactly."""
    from robocalc.core.notes import note

    text = e.format_message()
    n = _usage_candidate(e)
    if n is None or str(n) != text:
        n = note("cli.usage", text=text)
    ctx = getattr(e, "ctx", None)
    if ctx is not None:
        n = note("cli.see_help", what=n, path=ctx.command_path)
    return n


_WRITE_ERRNOS = {getattr(errno, n) for n in ("ENOSPC", "EDQUOT", "EFBIG", "EIO") if hasattr(errno, n)}

i18n.register({
    "cli.exact_time": {"en": "the exact computation took longer than {s} s of CPU: leave out --exact for the numeric result",
                       "mk": "точното пресметување трае подолго од {s} s процесорско време: изоставете --exact за нумеричкиот резултат"},
    "cli.symbolic_time": {"en": "the symbolic computation took longer than {s} s of CPU: leave out --symbolic for the "
                                "numeric result, or make fewer joints symbolic",
                          "mk": "симболичкото пресметување трае подолго од {s} s процесорско време: изоставете --symbolic за "
                                "нумеричкиот резултат или направете помалку зглобови симболички"},
    "cli.unwritable": {"en": "cannot write the output: {msg}", "mk": "излезот не може да се запише: {msg}"},
})


#: the deadline of --exact and --symbolic work, in seconds of CPU (sympy has no bound of its own); the environment
#: variable ROBOCALC_EXACT_SECONDS sets another (README, "Exit codes")
EXACT_SECONDS = 10.0


def exact_seconds() -> float:
    """The CPU bound of symbolic work: ROBOCALC_EXACT_SECONDS, else :data:`EXACT_SECONDS`."""
    try:
        return float(os.environ.get("ROBOCALC_EXACT_SECONDS", EXACT_SECONDS))
    except ValueError:
        return EXACT_SECONDS


def symbolic_deadline(key: str):
    """The time bound of a command's symbolic work, exit 6 with the catalogue text ``key``
    (fields: ``s``, the bound), which says what to do instead: :func:`robocalc.errors.time_limit`
    on CPU time — a loaded machine must not stop an ordinary command."""
    seconds = exact_seconds()

    def error():
        from robocalc.cli.output import fmt_sig

        return errors.LimitError(i18n.t(key, s=fmt_sig(seconds, 3)))

    return errors.time_limit(seconds, error, cpu=True)


def _exact_deadline(args: list[str]):
    """The time bound of a command line with ``--exact`` or ``--symbolic`` (issue 9 item 7)."""
    words = args[:args.index("--")] if "--" in args else args
    flag = "--symbolic" if "--symbolic" in words else "--exact" if "--exact" in words else None
    if flag is None:
        return contextlib.nullcontext()
    return symbolic_deadline("cli.symbolic_time" if flag == "--symbolic" else "cli.exact_time")


def _drop_stdout() -> None:
    """Send what is left of stdout to /dev/null, so that the interpreter's own flush at exit
    neither fails again nor prints "Exception ignored"."""
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, OSError, ValueError):   # not a real file (tests, wrappers)
        return
    with contextlib.suppress(OSError):
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, fd)
        os.close(null)


class _DeferredClass(type):
    """A stand-in for a class of a module not imported yet: calling it or reading an attribute
    imports the module and uses the real class."""

    def __getattr__(cls, name):
        return getattr(cls._real(), name)

    def __call__(cls, *args, **kwargs):
        return cls._real()(*args, **kwargs)


def _deferred_class(module: str, name: str) -> type:
    def real():
        return getattr(importlib.import_module(module), name)

    return _DeferredClass(name, (), {"_real": staticmethod(real)})


class _StubModule(types.ModuleType):
    """A stand-in module (see _import_help_formatter): any other name read from it imports the
    real module, which replaces the stand-in in sys.modules."""

    def __getattr__(self, attr: str):
        if attr.startswith("__"):           # the import system asks for __path__ and the like
            raise AttributeError(attr)
        if sys.modules.get(self.__name__) is self:
            del sys.modules[self.__name__]
        return getattr(importlib.import_module(self.__name__), attr)


def _import_help_formatter() -> None:
    """typer's help formatter (typer.rich_utils) without rich.markdown and rich.traceback, which
    it imports up front and uses only for markup_mode="markdown" and for pretty tracebacks
    (robocalc uses neither): they bring markdown_it and pygments, a third of the start-up of
    ``--help`` (issue 9 item 3). Stand-ins are in sys.modules only while typer.rich_utils loads,
    so any later ``import rich.markdown`` gets the real module."""
    if "typer.rich_utils" in sys.modules:
        return
    stubs = {}
    # fractions (and decimal, which it imports): rich._ratio's Fraction serves only
    # rich.layout's ratio_resolve, which help never calls
    for module, name in (("rich.markdown", "Markdown"), ("rich.traceback", "Traceback"), ("fractions", "Fraction")):
        if module not in sys.modules:
            stub = _StubModule(module)
            setattr(stub, name, _deferred_class(module, name))
            stubs[module] = stub
    sys.modules.update(stubs)
    try:
        importlib.import_module("typer.rich_utils")
    except ImportError:       # typer without rich: it formats help itself
        pass
    finally:
        for module, stub in stubs.items():
            if sys.modules.get(module) is stub:
                del sys.modules[module]
    _emoji_table_on_demand()


def _emoji_table_on_demand() -> None:
    """rich's emoji replacement imports its table of ~4,000 emoji codes (2.5 ms) at its first
    call, also for a text with no code in it: it is called here only for a text where its own
    pattern finds one (the same output: without a match it returns the text as it is)."""
    for name in ("rich.console", "rich.markup", "rich.emoji"):
        mod = sys.modules.get(name)
        real = getattr(mod, "_emoji_replace", None)
        defaults = getattr(real, "__defaults__", None) or ()
        pattern = getattr(defaults[-1], "__self__", None) if defaults else None
        if getattr(real, "robocalc_on_demand", False) or not hasattr(pattern, "search"):
            continue

        def replace(text, *args, _real=real, _search=pattern.search, **kwargs):
            return _real(text, *args, **kwargs) if _search(text) else text

        replace.robocalc_on_demand = True
        setattr(mod, "_emoji_replace", replace)


def _wants_help(args: list[str]) -> bool:
    words = args[:args.index("--")] if "--" in args else args
    return not words or "--help" in words or "-h" in words


#: whether the garbage collector was on when main started (it is off during start-up)
_gc_was_enabled = False


def _collect_garbage_again() -> None:
    if _gc_was_enabled:
        gc.enable()


def main(argv: list[str] | None = None) -> int:
    """Run robocalc with ``argv`` (default ``sys.argv[1:]``); return the exit code."""
    global _gc_was_enabled

    # no garbage collection while the command is loaded and its parser built (or the help
    # printed): start-up makes few cycles, and the collections cost ~3 ms of `--help` (issue 9
    # item 3); the command itself runs with the collector on again (_root)
    _gc_was_enabled = gc.isenabled()
    gc.disable()
    try:
        return _main(argv)
    finally:
        _collect_garbage_again()


_SHELLS = ("bash", "zsh", "fish", "powershell", "pwsh")


def _completion_for_named_shell(args: list[str]) -> int | None:
    """``--show-completion SHELL`` / ``--install-completion SHELL``: typer's options are switches
    that detect the shell from the parent process, so a named shell was ignored (and detection
    fails where no shell is a parent: a CI runner, a service); the name given wins."""
    if len(args) != 2 or args[0] not in ("--show-completion", "--install-completion") \
            or args[1] not in _SHELLS:
        return None
    from typer._completion_shared import get_completion_script, install

    if args[0] == "--show-completion":
        sys.stdout.write(get_completion_script(prog_name="robocalc", complete_var="_ROBOCALC_COMPLETE",
                                               shell=args[1]) + "\n")
        return 0
    shell, path = install(shell=args[1], prog_name="robocalc", complete_var="_ROBOCALC_COMPLETE")
    sys.stdout.write(f"{shell} completion installed in {path}\nCompletion will take effect once you "
                     "restart the terminal\n")
    return 0


def _main(argv: list[str] | None) -> int:
    from robocalc.cli.output import error_line

    ClickException, NoArgsIsHelpError, Exit, Abort = _click_exceptions()

    args = list(sys.argv[1:] if argv is None else argv)
    options.current = options.Options()
    i18n.set_lang(None)
    if "--version" in args:
        from robocalc import __version__

        sys.stdout.write(f"robocalc {__version__}\n")
        return 0
    shell_script = _completion_for_named_shell(args)
    if shell_script is not None:
        return shell_script
    args = options.hoist_global_flags(args)
    _early_lang(args)
    # --json is known before click parses, so that a usage error is JSON too
    as_json = "--json" in (args[:args.index("--")] if "--" in args else args)
    debug = bool(os.environ.get("ROBOCALC_DEBUG"))
    if not debug:
        # overflow and the like are checked and reported as one-line errors; numpy's own
        # RuntimeWarning lines on stderr would only precede them
        import warnings

        warnings.simplefilter("ignore", RuntimeWarning)
    if _wants_help(args):
        _import_help_formatter()
    try:
        try:
            with _exact_deadline(args):
                rv = _command(args).main(args=args, prog_name="robocalc", standalone_mode=False)
        finally:
            # a full disk or a closed pipe is met here, not in the interpreter's last flush
            sys.stdout.flush()
        # non-standalone click returns the code of a `raise typer.Exit(n)` instead of raising
        return rv if isinstance(rv, int) else 0
    except Exit as e:
        return e.exit_code
    except SystemExit as e:
        if type(sys.stdout).__name__ == "PacifyFlushWrapper":
            # click met a closed pipe (EPIPE) itself, wrapped stdout and exits 1: the reader
            # left (`robocalc ... | head`), which is not our error
            _drop_stdout()
            return 0
        # typer's --install-completion / --show-completion and click's completion mode end with
        # sys.exit: main returns the code like any other command
        return e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
    except NoArgsIsHelpError as e:  # bare group: help text, usage exit code
        if e.ctx is not None:
            sys.stdout.write(e.ctx.get_help() + "\n")
        return errors.EXIT_BAD_INPUT
    except ClickException as e:
        error_line(usage_note(e), errors.EXIT_BAD_INPUT, as_json=as_json or None)
        return errors.EXIT_BAD_INPUT
    except Abort:
        return 130
    except errors.RobocalcError as e:
        if debug:
            raise
        error_line(e.note if e.note is not None else str(e), e.exit_code, as_json=as_json or None,
                   column=getattr(e, "column", None), line=getattr(e, "line", None))
        return e.exit_code
    except BrokenPipeError:
        # e.g. `robocalc ... | head`: the reader left, which is not our error
        _drop_stdout()
        return 0
    except OSError as e:
        if debug or e.errno not in _WRITE_ERRNOS:
            raise
        # `robocalc ... > /dev/full`: the output was not written, which is an error of its own
        _drop_stdout()
        error_line(i18n.t("cli.unwritable", msg=e.strerror or str(e)), errors.EXIT_BAD_INPUT,
                   as_json=as_json or None)
        return errors.EXIT_BAD_INPUT
    except RecursionError:
        if debug:
            raise
        from robocalc.core.notes import note

        error_line(note("limit.input_depth"), errors.EXIT_LIMIT, as_json=as_json or None)
        return errors.EXIT_LIMIT
    except Exception as e:  # a bug: one line, not a traceback
        if debug:
            raise
        error_line(i18n.t("internal", msg=f"{type(e).__name__}: {e}"), errors.EXIT_INTERNAL,
                   as_json=as_json or None)
        return errors.EXIT_INTERNAL
