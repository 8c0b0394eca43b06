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
    ["statics", "stanford", "10,20,0.5,30,40,50", "0,0,10,0,0,20", "--frame", "tool", "--steps"],
    ["statics", "planar-3r", "135,45,225", "--param", "l1=10,l2=7,l3=4", "--rows", "dx,dy", "--inverse", "-76.5,-19.9,-33.9"],
    ["wrench", "10,20,15,20,40,10", "--to", "[0 -0.707 0.707 3; 1 0 0 2.5; 0 0.707 0.707 6; 0 0 0 1]", "--method", "both",
     "--steps"],
    ["dynamics", "planar-2r", "--at", "30,45;10,0;0,0", "--steps"],
    ["dynamics", "puma560", "--at", "10,20,30,40,50,60;1,2,3,4,5,6;0,0,0,0,0,0"],
    ["dynamics", "planar-2r", "--at", "30,45;0,0", "--forward", "1,2"],
    ["dynamics", "puma560", "--check"],
    ["simulate", "planar-2r", "--steps-count", "5"],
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
SAMPLE = str(__import__("pathlib").Path(__file__).resolve().parents[2] / "tests" / "data" / "check-chapter2.toml")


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


# ---- issue 9 item 3: `check FILE` reads only the exercises the file answers

ONE_EXERCISE = '[answers."ex-2.4"]\na = "[4, 6, 9]"\nb = ["[-145.0, 130.01, 180]", "[35.0, 49.99, 0]"]\n'

_READS = (
    "import sys, io, json, tomllib\n"
    "reads = []\n"
    "real_load = tomllib.load\n"
    "def load(f, **kw):\n"
    "    reads.append(getattr(f, 'name', '?'))\n"
    "    return real_load(f, **kw)\n"
    "tomllib.load = load\n"
    "from robocalc.cli import main\n"
    "from robocalc.checker.bank import load_bank\n"
    "out, err = io.StringIO(), io.StringIO(); sys.stdout, sys.stderr = out, err\n"
    "rc = main(sys.argv[1:])\n"
    "sys.stdout, sys.stderr = sys.__stdout__, sys.__stderr__\n"
    "bank = load_bank()\n"
    "print(json.dumps([rc, bank.loaded, sorted(r.rsplit('/', 1)[-1] for r in reads"
    " if str(bank.root) in str(r)), len(bank), err.getvalue()]))\n"
)


def _reads(argv, tmp_path, env=None):
    import os

    out = subprocess.run([sys.executable, "-c", _READS, *argv], capture_output=True, text=True, check=True,
                         env={**os.environ, **(env or {})}, cwd=tmp_path)
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_check_of_one_exercise_parses_only_that_exercise(tmp_path):
    f = tmp_path / "one.toml"
    f.write_text(ONE_EXERCISE, encoding="utf-8")
    rc, loaded, files, n, err = _reads(["check", str(f)], tmp_path)
    assert rc == 0, err
    assert loaded == ["ex-2.4"] and files == ["ex-2.4.toml"]
    assert n > 50                      # the ids of the whole bank are known (file names)


def test_unknown_exercise_is_still_named_with_a_suggestion_without_reading_the_bank(tmp_path):
    f = tmp_path / "typo.toml"
    f.write_text(ONE_EXERCISE.replace("ex-2.4", "ex-2.44") + '[answers."2.4"]\na = "[4, 6, 9]"\n',
                 encoding="utf-8")
    rc, loaded, files, _, err = _reads(["check", str(f)], tmp_path)
    assert "ex-2.44" in err and "ex-2.4" in err.split("ex-2.44", 1)[1]     # "did you mean 'ex-2.4'"
    assert loaded == ["ex-2.4"] and files == ["ex-2.4.toml"]            # "2.4" resolved by name


def _small_bank(tmp_path, broken: str | None = None, misnamed: bool = False):
    from pathlib import Path

    src = Path(__file__).resolve().parents[2] / "robocalc" / "data" / "exercises"
    bank = tmp_path / "bank"
    bank.mkdir()
    for eid in ("ex-2.4", "ex-1.5"):
        (bank / f"{eid}.toml").write_text((src / f"{eid}.toml").read_text(encoding="utf-8"), encoding="utf-8")
    if broken:
        (bank / f"{broken}.toml").write_text("id = [\n", encoding="utf-8")
    if misnamed:
        (bank / "ex-1.5.toml").rename(bank / "ex-1.6.toml")
    return {"ROBOCALC_EXERCISES": str(bank)}


def test_lazy_bank_reads_a_broken_exercise_only_when_it_is_used(tmp_path):
    env = _small_bank(tmp_path, broken="ex-3.1")
    f = tmp_path / "one.toml"
    f.write_text(ONE_EXERCISE, encoding="utf-8")
    rc, loaded, _, n, err = _reads(["check", str(f)], tmp_path, env)
    assert rc == 0 and loaded == ["ex-2.4"] and n == 3, err
    # a whole-bank command still stops at the broken file first, with the same message (exit 2)
    rc, _, _, _, err = _reads(["grade", str(f), "--jobs", "1"], tmp_path, env)
    assert rc == 2 and "ex-3.1.toml: not valid TOML" in err, err
    rc, _, _, _, err = _reads(["check", str(f), "--all"], tmp_path, env)
    assert rc == 2 and "ex-3.1.toml: not valid TOML" in err, err


def test_lazy_bank_checks_that_a_file_is_named_by_its_id(tmp_path):
    env = _small_bank(tmp_path, misnamed=True)       # ex-1.6.toml declares id "ex-1.5"
    f = tmp_path / "one.toml"
    f.write_text('[answers."ex-1.6"]\na = 7\n', encoding="utf-8")
    rc, _, _, _, err = _reads(["check", str(f)], tmp_path, env)
    assert rc == 2 and "ex-1.6.toml: exercise id 'ex-1.5' does not match the file name" in err, err


def test_root_help_builds_no_command_parameters():
    """The root's --help lists names and help texts: typer builds no command's parameters for it
    (only the root's shared options), and a command's own help is built in full as before."""
    code = (
        "import sys, io, json, typer.main as tm\n"
        "real = tm.get_params_convertors_ctx_param_name_from_function; seen = []\n"
        "def spy(f):\n"
        "    out = real(f); seen.extend(p.name for p in out[0]); return out\n"
        "tm.get_params_convertors_ctx_param_name_from_function = spy\n"
        "original = tm.get_command_from_info\n"
        "from robocalc.cli import main\n"
        "sys.stdout = io.StringIO(); main(['--help']); root = sys.stdout.getvalue()\n"
        "n_root = len(seen); sys.stdout = io.StringIO(); main(['rpy', '--help']); rpy = sys.stdout.getvalue()\n"
        "sys.stdout = sys.__stdout__\n"
        "print(json.dumps([n_root, len(seen) - n_root, 'rpy' in root and 'check' in root,"
        " 'Arguments' in rpy and 'matrix' in seen, tm.get_command_from_info is original]))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    n_root, n_rpy, listed, rpy_options, restored = json.loads(out.stdout.strip().splitlines()[-1])
    assert listed and restored, out.stdout
    assert n_root < 20, n_root                # the shared options; 150+ with every command's
    assert n_rpy >= 1 and rpy_options, out.stdout
