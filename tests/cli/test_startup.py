"""Start-up discipline: a command loads only its own module, and numeric ones never sympy."""

import importlib
import json
import subprocess
import sys

import pytest
import typer
from typer.main import get_command

from robocalc.cli import COMMAND_INDEX, COMMAND_MODULES

#: the CLI's shared modules (every command may load them)
SHARED_MODULES = ("options", "output", "read", "commands")


def _registered(module: str) -> set[str]:
    app = typer.Typer()
    app.callback()(lambda: None)   # a group even when the module adds a single command
    importlib.import_module(f"robocalc.cli.{module}").register(app)
    return set(get_command(app).commands)


def test_command_index_matches_what_modules_register():
    actual = {name: mod for mod in COMMAND_MODULES for name in _registered(mod)}
    assert actual == COMMAND_INDEX


NUMERIC_LINES = [
    ["rpy", "[0.354 -0.573 0.739; 0.612 0.739 0.281; -0.707 0.354 0.612]"],
    ["euler", "[1 0 0; 0 1 0; 0 0 1]"],
    ["convert", "rpy", "quat", "10,20,30"],
    ["trans", "5", "7", "4"],
    ["chain", "rot(z,90)", "trans(4,-3,7)", "--apply", "7,3,2"],
    ["fk", "puma560", "10,20,30,40,50,60"],
    ["ik", "planar-2r", "--xy", "1.2,0.5"],
    ["coords", "spherical", "--inverse", "4,8,5"],
    ["delta", "0,0.08,0.04", "0.02,0,0", "--apply", "trans(6,4,8)", "--relative-to", "trans(6,4,8)"],
    ["diff-motion", "simple-6r", "20,35,-50,25,40,60", "0.001,-0.002,0.0015,0.0005,-0.001,0.002", "--steps"],
    ["diff-motion", "--jacobian", "[3 0 0 0 0; -2 0 1 0 0; 0 4 0 0 0; 0 1 0 1 0; -1 0 0 0 1]",
     "--T", "[0 -1 0 2; 1 0 0 4; 0 0 1 5; 0 0 0 1]", "0.08,-0.04,0.06,0.15,0", "--rows", "dx,dy,dz,δx,δy"],
]


@pytest.mark.parametrize("argv", NUMERIC_LINES, ids=lambda a: a[0])
def test_numeric_commands_do_not_import_sympy_or_other_command_modules(argv):
    code = (
        "import sys\n"
        "from robocalc.cli import main, COMMAND_INDEX\n"
        f"rc = main({argv!r})\n"
        "mine = 'robocalc.cli.' + COMMAND_INDEX[sys.argv[1]]\n"
        f"SHARED = {sorted('robocalc.cli.' + m for m in SHARED_MODULES)!r}\n"
        "others = [m for m in sys.modules if m.startswith('robocalc.cli.') and m != mine\n"
        "          and m not in SHARED]\n"
        "import json; print(json.dumps([rc, 'sympy' in sys.modules, sorted(others)]))\n"
    )
    out = subprocess.run([sys.executable, "-c", code, argv[0]], capture_output=True, text=True, check=True)
    rc, sympy_loaded, others = json.loads(out.stdout.strip().splitlines()[-1])
    assert rc == 0, out.stdout + out.stderr
    assert not sympy_loaded
    # the shared readers and output are in their own modules: a numeric command loads no
    # other command module
    assert others == [], others


# ---- issue 9 item 3: what `check FILE` and `--help` leave out at start-up

DEFERRED = ("rich.markdown", "rich.syntax", "rich.traceback", "pygments", "markdown_it",
            "multiprocessing", "concurrent.futures")
SAMPLE = str(__import__("pathlib").Path(__file__).resolve().parents[2] / "answers" / "samples" / "01-all-right.toml")


@pytest.mark.parametrize("argv", [["check", SAMPLE], ["--help"], ["check", "--help"], ["rpy", "--help"]],
                         ids=["check", "help", "check-help", "rpy-help"])
def test_check_and_help_do_not_import_what_they_do_not_use(argv):
    deferred = DEFERRED
    code = (
        "import sys, io\n"
        "from robocalc.cli import main\n"
        "out = io.StringIO(); real = sys.stdout; sys.stdout = out\n"
        f"rc = main({argv!r})\n"
        "sys.stdout = real\n"
        f"bad = sorted(m for m in sys.modules if m in {deferred!r}"
        f" or any(m.startswith(d + '.') for d in {deferred!r}))\n"
        "import json; print(json.dumps([rc, len(out.getvalue()), bad]))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    rc, n, bad = json.loads(out.stdout.strip().splitlines()[-1])
    assert rc == 0 and n > 100, out.stdout + out.stderr
    assert bad == [], bad


def test_help_still_renders_markdown_free_text_and_tracebacks_later():
    """The stand-ins used while typer's help formatter loads are gone afterwards: a later import
    of rich.markdown is the real module."""
    code = (
        "import sys, io\n"
        "from robocalc.cli import main\n"
        "real = sys.stdout; sys.stdout = io.StringIO(); main(['--help']); sys.stdout = real\n"
        "import rich.markdown, rich.traceback, typer.rich_utils as ru\n"
        "print(hasattr(rich.markdown, 'MarkdownIt'), ru.Markdown('*x*').__class__.__module__,"
        " ru.Traceback.__name__)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["True", "rich.markdown", "Traceback"], out.stdout + out.stderr
