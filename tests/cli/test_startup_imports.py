"""issue 9 item 3: what `robocalc check FILE`, `robocalc --help` and a calculator command leave
out at start-up (modules that are checked, not timed: the times are in `make bench`)."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SAMPLE = str(ROOT / "tests" / "data" / "check-chapter2.toml")

# the probe itself imports neither json nor anything it asks about (ast reads its arguments)
_PROBE = (
    "import sys, io, ast\n"
    "from robocalc.cli import main\n"
    "out = io.StringIO(); sys.stdout, sys.stderr = out, io.StringIO()\n"
    "rc = main(ast.literal_eval(sys.argv[1]))\n"
    "sys.stdout, sys.stderr = sys.__stdout__, sys.__stderr__\n"
    "names = ast.literal_eval(sys.argv[2])\n"
    "print(repr([rc, len(out.getvalue()), sorted(n for n in names if n in sys.modules)]))\n"
)


def _loaded(argv: list[str], names: list[str]):
    out = subprocess.run([sys.executable, "-c", _PROBE, repr(argv), repr(names)],
                         capture_output=True, text=True, check=True, cwd=ROOT)
    return ast.literal_eval(out.stdout.strip().splitlines()[-1])


def test_check_to_a_file_loads_neither_rich_console_nor_table():
    # the table is printed by robocalc.cli.text_table as rich would print it (not a terminal)
    rc, n, loaded = _loaded(["check", SAMPLE], ["rich.console", "rich.table", "rich.text", "sympy",
                                                 "multiprocessing", "typer.rich_utils", "csv"])
    assert rc == 0 and n > 500
    assert loaded == []


def test_root_help_loads_no_core_module_a_command_module_only_uses_in_its_commands():
    rc, n, loaded = _loaded(["--help"], ["robocalc.core.differential", "robocalc.core.coordinates",
                                         "robocalc.core.solutions", "json", "sympy",
                                         "fractions", "decimal"])   # rich._ratio's, for rich.layout only
    assert rc == 0 and n > 1000
    assert loaded == []


@pytest.mark.parametrize("argv", [["rpy", "[0.354 -0.573 0.739; 0.612 0.739 0.281; -0.707 0.354 0.612]"],
                                  ["trans", "5", "7", "4"]], ids=["rpy", "trans"])
def test_calculator_command_loads_no_json_rich_console_or_differential(argv):
    rc, n, loaded = _loaded(argv, ["json", "rich.console", "rich.table", "robocalc.core.differential",
                                   "robocalc.checker", "sympy"])
    assert rc == 0 and n > 20
    assert loaded == []


def test_a_command_still_loads_the_core_module_it_uses():
    """The lazy core modules of the command modules (robocalc.cli.lazy_module, imports inside the
    commands) are loaded when a command runs."""
    rc, _, loaded = _loaded(["coords", "spherical", "--inverse", "4,8,5"], ["robocalc.core.coordinates"])
    assert rc == 0 and loaded == ["robocalc.core.coordinates"]
    rc, _, loaded = _loaded(["delta", "0,0.08,0.04", "0.02,0,0"], ["robocalc.core.differential"])
    assert rc == 0 and loaded == ["robocalc.core.differential"]
    rc, n, loaded = _loaded(["--json", "rpy", "[1 0 0; 0 1 0; 0 0 1]"], ["json"])
    assert rc == 0 and loaded == ["json"]


def test_options_are_plain_objects_with_the_same_defaults():
    from robocalc.cli import options

    o = options.Options()
    assert (o.json, o.precision, o.precision_given, o.exact, o.steps, o.lang, o.rad, o.force) == \
        (False, 4, False, False, False, None, False, False)
    assert options.Options(precision=6) != o and options.Options() == o
    with pytest.raises(TypeError):
        options.Options(jsn=True)


def test_fraction_stand_in_of_the_help_formatter_is_the_real_class_later():
    code = ("import sys, io\n"
            "from robocalc.cli import main\n"
            "sys.stdout = io.StringIO(); main(['--help']); sys.stdout = sys.__stdout__\n"
            "import fractions, rich._ratio as r\n"
            "print(type(r.Fraction(1, 3)) is fractions.Fraction, fractions.Fraction(1, 3) + 1)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    assert out.stdout.split() == ["True", "4/3"], out.stdout + out.stderr


def test_the_command_runs_with_the_garbage_collector_on_and_main_restores_it():
    """main turns the collector off for start-up only (loading the command, --help)."""
    code = ("import gc, sys, io\n"
            "import robocalc.cli.output as out\n"
            "from robocalc.cli import main\n"
            "seen = []\n"
            "real = out.emit\n"
            "out.emit = lambda r: (seen.append(gc.isenabled()), real(r))\n"
            "sys.stdout = io.StringIO()\n"
            "main(['rpy', '[1 0 0; 0 1 0; 0 0 1]']); main(['--help']); after_help = gc.isenabled()\n"
            "gc.disable(); main(['--help']); still_off = not gc.isenabled()\n"
            "sys.stdout = sys.__stdout__\n"
            "print(seen, after_help, still_off)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    assert out.stdout.split() == ["[True]", "True", "True"], out.stdout + out.stderr


def test_help_loads_the_emoji_table_only_for_a_text_with_an_emoji_code():
    code = ("import sys, io\n"
            "from robocalc.cli import main\n"
            "sys.stdout = io.StringIO(); main(['--help']); n = len(sys.stdout.getvalue())\n"
            "sys.stdout = sys.__stdout__\n"
            "before = 'rich._emoji_codes' in sys.modules\n"
            "from rich.text import Text\n"
            "import rich.console\n"
            "con = rich.console.Console(file=io.StringIO()); con.print('a :thumbs_up: b')\n"
            "print(n > 1000, before, Text.from_markup('a :smile: b').plain == 'a \\U0001F604 b',"
            " con.file.getvalue() == 'a \\U0001F44D b\\n')\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    assert out.stdout.split() == ["True", "False", "True", "True"], out.stdout + out.stderr
