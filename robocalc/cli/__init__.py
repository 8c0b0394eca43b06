"""The command line: a thin typer layer that parses, calls ``robocalc.core`` and renders.

Each command family lives in its own module of this package and exposes
``register(app)``; the one table of them is :mod:`robocalc.cli.commands`. The shared options
(``--json``, ``--precision`` ...) are the table :data:`robocalc.cli.options.SHARED_OPTIONS`.
Numeric commands must not import sympy at module level (start-up time matters).
"""

from __future__ import annotations

import importlib
import importlib.util
import inspect
import os
import sys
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
    add_completion=False,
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


_loaded: set[str] = set()


def _load_commands(modules: list[str]) -> None:
    for name in modules:
        if name in _loaded:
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


def _command(args: list[str]):
    name = _first_command(args)
    wanted = COMMAND_INDEX.get(name) if name else None
    _load_commands([wanted] if wanted else COMMAND_MODULES)
    root = typer.main.get_command(app)
    _add_shared_help(root)
    return root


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


def main(argv: list[str] | None = None) -> int:
    """Run robocalc with ``argv`` (default ``sys.argv[1:]``); return the exit code."""
    from robocalc.cli.output import error_line

    ClickException, NoArgsIsHelpError, Exit, Abort = _click_exceptions()

    args = list(sys.argv[1:] if argv is None else argv)
    options.current = options.Options()
    i18n.set_lang(None)
    if "--version" in args:
        from robocalc import __version__

        sys.stdout.write(f"robocalc {__version__}\n")
        return 0
    args = options.hoist_global_flags(args)
    _early_lang(args)
    debug = bool(os.environ.get("ROBOCALC_DEBUG"))
    if not debug:
        # overflow and the like are checked and reported as one-line errors; numpy's own
        # RuntimeWarning lines on stderr would only precede them
        import warnings

        warnings.simplefilter("ignore", RuntimeWarning)
    try:
        rv = _command(args).main(args=args, prog_name="robocalc", standalone_mode=False)
        # non-standalone click returns the code of a `raise typer.Exit(n)` instead of raising
        return rv if isinstance(rv, int) else 0
    except Exit as e:
        return e.exit_code
    except NoArgsIsHelpError as e:  # bare group: help text, usage exit code
        if e.ctx is not None:
            sys.stdout.write(e.ctx.get_help() + "\n")
        return errors.EXIT_BAD_INPUT
    except ClickException as e:
        hint = ""
        ctx = getattr(e, "ctx", None)
        if ctx is not None:
            hint = f" (see '{ctx.command_path} --help')"
        error_line(e.format_message() + hint)
        return errors.EXIT_BAD_INPUT
    except Abort:
        return 130
    except errors.RobocalcError as e:
        if debug:
            raise
        error_line(str(e))
        return e.exit_code
    except BrokenPipeError:
        # e.g. `robocalc ... | head`: the reader left, which is not our error
        try:
            sys.stdout = open(os.devnull, "w")
        except OSError:
            pass
        return 0
    except RecursionError:
        if debug:
            raise
        error_line("input nested too deeply")
        return errors.EXIT_LIMIT
    except Exception as e:  # a bug: one line, not a traceback
        if debug:
            raise
        error_line(i18n.t("internal", msg=f"{type(e).__name__}: {e}"))
        return errors.EXIT_INTERNAL
