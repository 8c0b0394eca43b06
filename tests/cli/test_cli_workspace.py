"""``robocalc workspace ROBOT`` (§1.12) as a user types it, and --plot (files, the terminal, the
missing extra, and that a numeric command never imports matplotlib)."""

import math
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest


def test_two_link_arm_reports_the_exact_annulus_and_sampled_figures(cli):
    r = cli("workspace planar-2r --param l1=3,l2=1 --grid --samples 441 --json")
    assert r.code == 0, r.err
    v = r.json["value"]
    assert v["planar"] and v["annulus"] == [2.0, 4.0] and v["method"] == "grid" and v["samples"] == 441
    assert v["reach"]["axis"] == pytest.approx([2.0, 4.0], abs=1e-12)
    assert v["reach"]["z"] == [0, 0] and v["reach"]["x"][1] == pytest.approx(4.0)
    assert [x["source"] for x in v["ranges"]] == ["full_turn", "full_turn"]
    assert v["ranges"][0]["lo"] == -180 and v["ranges"][0]["hi"] == 180       # degrees at the user's side
    txt = cli("workspace planar-2r --param l1=3,l2=1").out
    assert "exact (annulus)" in txt and "[2, 4]" in txt


def test_puma_reach_over_its_limits(cli):
    r = cli("workspace puma560 --samples 5000 --json")
    v = r.json["value"]
    assert [x["source"] for x in v["ranges"]] == ["limits"] * 6
    assert [x["lo"] for x in v["ranges"]] == pytest.approx([-160, -110, -135, -266, -100, -266])
    assert [x["moves_tip"] for x in v["ranges"]] == [True] * 3 + [False] * 3
    d1, a2, d3, a3, d4 = 0.67183, 0.4318, 0.15005, 0.0203, 0.4318
    reach = math.hypot(d3, a2 + math.hypot(a3, d4))
    lo, hi = v["reach"]["axis"]
    assert d3 - 1e-9 <= lo and hi <= reach + 1e-9
    assert v["annulus"] is None and not v["planar"]
    assert v["reach"]["z"][1] <= d1 + reach + 1e-9


def test_seed_and_samples_change_only_what_they_should(cli):
    a = cli("workspace puma560 --samples 300 --seed 3 --json").json["value"]["reach"]
    b = cli("workspace puma560 --samples 300 --seed 3 --json").json["value"]["reach"]
    c = cli("workspace puma560 --samples 300 --seed 4 --json").json["value"]["reach"]
    assert a == b and a != c


def test_range_overrides_a_joint_and_q_names_it(cli):
    v = cli("workspace stanford --range q3=0:0.5 --range θ2=-90:90 --samples 200 --json").json["value"]
    r = {x["joint"]: x for x in v["ranges"]}
    assert r["d3"]["source"] == "given" and r["d3"]["hi"] == 0.5
    assert r["θ2"]["source"] == "given" and r["θ2"]["lo"] == -90
    assert v["reach"]["origin"][1] <= math.hypot(0.2, 0.5) + 1e-9


def test_prismatic_without_limits_is_said(cli):
    r = cli("workspace cylindrical --samples 50")
    assert r.code == 0 and "default range [0, 1]" in r.out.replace("\n", " ")


def test_steps_show_the_ranges_and_mk_translates(cli):
    r = cli("workspace puma560 --samples 50 --steps")
    assert "joint ranges sampled" in r.out and "-160°" in r.out and "robot file limits" in r.out
    mk = cli("workspace puma560 --samples 50 --lang mk")
    assert "работен простор" in mk.out and "растојание од почетокот на базата" in mk.out
    assert "врвот не зависи од θ4, θ5, θ6" in mk.out.replace("\n", " ").replace("  ", " ")


@pytest.mark.parametrize("line,code", [
    ("workspace", 2),
    ("workspace nosuchrobot", 2),
    ("workspace puma560 --samples 0", 2),
    ("workspace puma560 --samples 3000000", 6),
    ("workspace puma560 --range q2=1", 2),
    ("workspace puma560 --range q9=0:1", 2),
    ("workspace puma560 --range q2=90:-90", 2),
    ("workspace puma560 --plot ws.pdf", 2),
    ("workspace --dh 'θ1* 0 L 0'", 2),                 # L has no value
])
def test_bad_input_is_one_line_and_an_exit_code(cli, line, code):
    r = cli(line)
    assert r.code == code, (r.out, r.err)
    assert r.err.count("\n") == 1 and "Traceback" not in r.err


def test_inline_table_with_a_param(cli):
    v = cli("workspace --dh 'θ1* 0 L 0; θ2* 0 1 0' --param L=2 --grid --samples 441 --json").json["value"]
    assert v["annulus"] == [1.0, 3.0] and v["reach"]["axis"] == pytest.approx([1.0, 3.0])


def _png_size(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def test_plot_png_and_svg(cli, tmp_path):
    pytest.importorskip("matplotlib")
    r = cli(f"workspace puma560 --samples 500 --plot {tmp_path / 'ws.png'}")
    assert r.code == 0, r.err and "plot written" in r.out
    assert _png_size(tmp_path / "ws.png") == (1300, 460)
    r = cli(f"workspace planar-2r --samples 500 --plot {tmp_path / 'ws.svg'}")
    root = ET.parse(tmp_path / "ws.svg").getroot()
    assert root.tag.endswith("svg") and float(root.get("width")[:-2]) == pytest.approx(6 * 72)


def test_plot_in_the_terminal_and_json_stays_parseable(cli):
    r = cli("workspace planar-2r --samples 500 --plot -")
    assert r.code == 0 and "x–y" in r.out and any(0x2801 <= ord(c) <= 0x28FF for c in r.out)
    j = cli("workspace planar-2r --samples 500 --plot - --json")
    assert j.json["kind"] == "workspace" and "x–y" in j.err


def test_traj_plot_in_the_terminal(cli):
    r = cli("traj linear 15 45 --tf 10 --plot -")
    assert r.code == 0 and "q̈" in r.out and "plot written" not in r.out
    top = next(ln for ln in r.out.splitlines() if "┤" in ln)
    assert top.split("┤")[0].strip() == "45"


def test_without_matplotlib_one_line_says_how_to_install(cli, tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    r = cli(f"workspace puma560 --samples 10 --plot {tmp_path / 'x.png'}")
    assert r.code == 2 and "robocalc[plot]" in r.err and r.err.count("\n") == 1
    # the terminal needs no matplotlib
    assert cli("workspace puma560 --samples 10 --plot -").code == 0


@pytest.mark.parametrize("argv", [["workspace", "puma560", "--samples", "100"], ["--help"],
                                  ["workspace", "--help"], ["traj", "linear", "0", "1", "--tf", "1"],
                                  ["workspace", "planar-2r", "--plot", "-", "--samples", "50"]])
def test_numeric_commands_and_help_never_import_matplotlib(argv):
    code = ("import sys; from robocalc.cli import main; main(%r); "
            "print('MPL' if 'matplotlib' in sys.modules else 'NOMPL', file=sys.stderr)" % (argv,))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.stderr.strip().endswith("NOMPL"), out.stderr


@pytest.mark.parametrize("number", ["1.7", "1.8", "1.10"])
def test_workspace_exercises_point_to_the_command_and_stay_hand_graded(cli, number):
    r = cli(f"exercise show {number} --key --json")
    notes = " ".join(r.json["notes"])
    assert "robocalc workspace puma560 --plot ws.png" in notes and "auto-gradable" in notes
    mk = " ".join(cli(f"exercise show {number} --key --json --lang mk").json["notes"])
    assert "robocalc workspace puma560 --plot ws.png" in mk and "рачно" in mk


@pytest.mark.parametrize("line", ["workspace --help", "traj linear --help"])
def test_help_names_the_plot_extra(cli, line):
    # regression: rich read "[plot]" in the option help as markup and printed pip install 'robocalc'
    r = cli(line)
    assert r.code == 0 and "robocalc[plot]" in r.out, r.out


def test_terminal_plot_title_is_in_the_language_asked(cli):
    r = cli("workspace planar-2r --samples 200 --plot - --lang mk")
    assert r.out.splitlines()[0].startswith("работен простор на planar-2r")
    r = cli("traj linear 15 45 --tf 10 --plot - --lang mk")
    assert r.out.splitlines()[0].startswith("линеарна траекторија")
