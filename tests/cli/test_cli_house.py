"""The CLI's one house: one emit (with the overflow check), shared options in every --help,
one table of commands, shared readers (no command module reaches into another's private names)."""

import ast
from pathlib import Path

import pytest

CLI = Path(__file__).resolve().parents[2] / "robocalc" / "cli"

OVERFLOW_LINES = [
    "chain 'trans(1e308,0,0)' 'trans(1e308,0,0)'",
    "fk --dh 'q 0 1e308 0; q 0 1e308 0' 0,0",
]


@pytest.mark.parametrize("line", OVERFLOW_LINES)
@pytest.mark.parametrize("json_flag", ["", " --json"])
def test_an_overflowed_result_is_exit_6_in_every_command(cli, line, json_flag):
    r = cli(line + json_flag)
    assert r.code == 6, (r.out, r.err)
    assert r.out == ""
    assert r.err.count("\n") == 1 and "overflow" in r.err and "Traceback" not in r.err


def test_the_same_fk_in_range_still_prints(cli):
    r = cli("fk --dh 'q 0 1e300 0; q 0 1e300 0' 0,0 --json")
    assert r.code == 0 and r.json["value"][0][3] == pytest.approx(2e300)


def _all_command_paths():
    """Every command and sub-command of the full app, as argv lists."""
    import typer

    from robocalc import cli as cli_mod
    from robocalc.cli.commands import COMMAND_MODULES

    cli_mod._load_commands(COMMAND_MODULES)
    root = typer.main.get_command(cli_mod.app)
    out = []

    def walk(cmd, path):
        subs = getattr(cmd, "commands", None)
        if path:
            out.append(path)
        for name, sub in sorted((subs or {}).items()):
            walk(sub, [*path, name])

    walk(root, [])
    return out


SHARED = ("--json", "--steps", "--exact", "--lang", "--precision", "--rad")


def test_every_command_help_shows_the_shared_options(cli):
    paths = _all_command_paths()
    assert len(paths) > 30     # the walk found the commands and the groups' sub-commands
    for path in paths:
        r = cli([*path, "--help"])
        assert r.code == 0, (path, r.err)
        missing = [f for f in SHARED if f not in r.out]
        assert not missing, (path, missing)


def test_shared_options_are_declared_once():
    from robocalc.cli import options

    names = [o.flag for o in options.SHARED_OPTIONS]
    assert set(SHARED) <= set(names)
    assert options.GLOBAL_FLAGS == {o.flag: o.takes_value for o in options.SHARED_OPTIONS}


def test_a_shared_option_after_a_value_still_works(cli):
    r = cli("trans 1 2 3 --precision 1 --json")
    assert r.code == 0 and r.json["kind"] == "transform"


def test_command_table_is_the_one_list():
    from robocalc.cli import COMMAND_INDEX, COMMAND_MODULES
    from robocalc.cli import commands

    assert COMMAND_MODULES == [m for m, _ in commands.COMMANDS]
    assert COMMAND_INDEX == {c: m for m, cs in commands.COMMANDS for c in cs}


SHARED_MODULES = {"__init__", "options", "output", "read", "commands"}


def _imports(path: Path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("robocalc.cli."):
            yield node.module.rsplit(".", 1)[1], [a.name for a in node.names]


def test_no_command_module_imports_private_names_of_another():
    bad = []
    for path in sorted(CLI.glob("*.py")):
        for mod, names in _imports(path):
            if mod in SHARED_MODULES or mod == path.stem:
                continue
            bad += [f"{path.stem} <- {mod}.{n}" for n in names if n.startswith("_")]
    assert not bad, bad


def test_formatting_lives_in_output_only():
    """No command module defines its own number formatter (fmt, fmt_angle ... are in output)."""
    import re

    pat = re.compile(r"^def (_?fmt\w*|_deg|_num_label|_cell|_val_text|_value_text)\(", re.M)
    found = {p.stem: pat.findall(p.read_text(encoding="utf-8")) for p in CLI.glob("*.py") if p.stem != "output"}
    assert not any(found.values()), found


def test_no_format_specs_outside_output():
    """Numbers shown to people go through output's fmt family (no ad-hoc {x:.2g} in commands or
    catalogues); float(f"{v:.12g}") is a rounding of a JSON value, not display."""
    import re

    spec = re.compile(r"\{[^{}]*:\.?\d*[gef]\}")
    found = [f"{p.stem}:{n}" for p in CLI.glob("*.py") if p.stem != "output"
             for n, line in enumerate(p.read_text(encoding="utf-8").splitlines(), 1)
             if spec.search(line) and 'float(f"' not in line]
    assert not found, found
