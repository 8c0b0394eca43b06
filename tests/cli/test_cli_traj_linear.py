"""``robocalc traj linear`` (5.6) and what every trajectory command shares (rendering, --exact,
--time, --samples, --plot), as a user types it."""

import struct

import numpy as np
import pytest


def test_example_5_1_values_at_the_asked_times(cli):
    r = cli("traj linear 15 45 --tf 10 --at 2,4,6,8 --json")
    assert r.code == 0, r.err
    seg = r.json["value"]["joints"][0]["segments"][0]
    assert np.allclose(seg["coeffs"], [15, 3]) and seg["degree"] == 1
    assert np.allclose(r.json["value"]["samples"]["q"]["q"], [21, 27, 33, 39])


def test_text_shows_the_book_polynomial_and_the_table(cli):
    r = cli("traj linear 15 45 --tf 10 --samples 3")
    assert r.code == 0, r.err
    assert "q(t) = 3t + 15" in r.out and "q̇(t) = 3" in r.out
    assert "30" in r.out.split("samples")[1]          # q(5) in the table


def test_local_and_global_time_describe_the_same_motion(cli):
    loc = cli("traj linear 10 30 --t0 2 --tf 4 --json").json["value"]["joints"][0]["segments"][0]
    assert np.allclose(loc["coeffs"], [10, 10])                 # q(τ) = 10 + 10τ
    assert np.allclose(loc["coeffs_global"], [-10, 10])         # q(t) = 10t − 10
    txt = cli("traj linear 10 30 --t0 2 --tf 4 --time global").out
    assert "q(t) = 10t - 10" in txt
    assert "q(τ) = 10τ + 10" in cli("traj linear 10 30 --t0 2 --tf 4").out


def test_exact_keeps_fractions(cli):
    r = cli("traj linear 0 10 --tf 3 --exact --json")
    assert r.json["value"]["joints"][0]["segments"][0]["exact"] == ["0", "10/3"]
    assert "10/3·t" in cli("traj linear 0 10 --tf 3 --exact").out


def test_several_joints_at_once(cli):
    r = cli("traj linear 15,0 45,90 --tf 10 --json")
    joints = r.json["value"]["joints"]
    assert [j["name"] for j in joints] == ["q1", "q2"]
    assert np.allclose(joints[1]["segments"][0]["coeffs"], [0, 9])


@pytest.mark.parametrize("line,code", [
    ("traj linear 0 1 --tf 0", 3),               # no duration
    ("traj linear 0 1 --tf 1 --samples 1", 2),
    ("traj linear 0 1 --tf 1 --time sideways", 2),
    ("traj linear 0,1 1,2,3 --tf 1", 2),
    ("traj linear 0 1 --tf 1 --plot out.pdf", 2),
])
def test_bad_input_is_one_line_and_an_exit_code(cli, line, code):
    r = cli(line)
    assert r.code == code, (r.out, r.err)
    assert r.err.count("\n") == 1 and "Traceback" not in r.err


def _png_size(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


def test_plot_writes_a_png(cli, tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "lin.png"
    r = cli(f"traj linear 15 45 --tf 10 --plot {out}")
    assert r.code == 0, r.err
    w, h = _png_size(out)
    assert w > 300 and h > 300


def test_without_matplotlib_one_line_says_how_to_install(cli, tmp_path, monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "matplotlib", None)
    r = cli(f"traj linear 15 45 --tf 10 --plot {tmp_path / 'x.png'}")
    assert r.code == 2 and "robocalc[plot]" in r.err and r.err.count("\n") == 1


def test_the_table_of_traj_subcommands_is_what_their_modules_register():
    """cli/trajectory.SUBCOMMANDS loads only the module of the sub-command typed (start-up); it must
    name every sub-command each module registers, and no other."""
    import importlib

    import typer

    from robocalc.cli.trajectory import SUBCOMMAND_MODULES, SUBCOMMANDS

    found = {}
    for mod in SUBCOMMAND_MODULES:
        app = typer.Typer()
        importlib.import_module(f"robocalc.cli.{mod}").register(app)
        for c in app.registered_commands:
            found[c.name] = mod
    assert found == SUBCOMMANDS


def test_a_traj_command_loads_only_its_own_module():
    import subprocess
    import sys

    code = ("import sys; from robocalc.cli import main; main(['traj', 'cubic', '0', '90', '--tf', '3']); "
            "print(sorted(m for m in sys.modules if m.startswith('robocalc.cli.traj_')), file=sys.stderr)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert r.stderr.strip().splitlines()[-1] == "['robocalc.cli.traj_poly']"
    assert cli_help_lists_all()


def cli_help_lists_all():
    from robocalc.cli import main
    import contextlib
    import io

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        main(["traj", "--help"])
    return all(name in buf.getvalue() for name in ("linear", "via", "lspb", "taylor"))


def test_in_one_process_each_traj_command_finds_its_module(cli):
    """main() run twice in one process (as the tests and an embedding script do): the second
    traj command's module is registered then, not only the first one's."""
    assert cli("traj linear 0 1 --tf 1").code == 0
    assert cli("traj lspb 10 60 --tf 6 --omega 10").code == 0
    assert cli("traj taylor planar-2r 1.366,1.366 -1.366,1.366 --eps 0.1").code == 0
