"""``robocalc traj line`` and ``robocalc traj taylor`` (§5.6, example 5.7, Taylor's algorithm) as typed."""

import math
import struct

import numpy as np
import pytest

Y = (1 + math.sqrt(3)) / 2
LINE = "traj line planar-2r 1.366,1.366 -1.366,1.366"
EXACT = "traj line planar-2r '(1+sqrt(3))/2,(1+sqrt(3))/2' '-(1+sqrt(3))/2,(1+sqrt(3))/2'"
TAYLOR = "traj taylor planar-2r '(1+sqrt(3))/2,(1+sqrt(3))/2' '-(1+sqrt(3))/2,(1+sqrt(3))/2'"
CORRECT_POS_ROW6 = (43.08, 93.84)
CORRECT_NEG_ROW6 = (136.92, -93.84)


def _col(value, name):
    i = value["columns"].index(name)
    return np.array([np.nan if row[i] is None else row[i] for row in value["rows"]], float)


def test_example_5_7_table_json(cli):
    r = cli(EXACT + " --segments 10 --json")
    assert r.code == 0, r.err
    v = r.json["value"]
    assert r.json["kind"] == "cartesian_path" and v["unit"] == "deg"
    assert v["columns"] == ["#", "x", "y", "θ1", "θ2", "deviation"]
    assert np.allclose(_col(v, "x"), Y - 0.2 * Y * np.arange(11))
    assert np.allclose([_col(v, "θ1")[5], _col(v, "θ2")[5]], CORRECT_POS_ROW6, atol=0.006)
    assert np.allclose(_col(v, "θ1")[[0, -1]], [30, 120]) and np.allclose(_col(v, "θ2")[[0, -1]], 30)
    assert max(_col(v, "deviation")) < 1e-12 and v["unreachable"] == [] and v["jumps"] == []
    assert "θ2 > 0" in v["branch"]


def test_both_branches(cli):
    r = cli(EXACT + " --branch all --json")
    assert r.code == 0, r.err
    assert r.json["kind"] == "solutions" and len(r.json["value"]) == 2
    second = r.json["value"][1]["value"]
    assert np.allclose([_col(second, "θ1")[5], _col(second, "θ2")[5]], CORRECT_NEG_ROW6, atol=0.006)
    assert np.allclose(_col(second, "θ1")[[0, -1]], [60, 150])
    one = cli(EXACT + " --branch 2 --json").json["value"]
    assert np.allclose(_col(one, "θ2"), _col(second, "θ2"))


def test_the_printed_inputs_and_the_text_table(cli):
    r = cli(LINE + " --segments 10")
    assert r.code == 0, r.err
    assert "FK check" in r.out and "θ1 (°)" in r.out and "elbow down (θ2 > 0)" in r.out
    assert "43.0785" in r.out                       # θ1 at x = 0


def test_samples_is_the_number_of_points(cli):
    a = cli(EXACT + " --samples 6 --json").json["value"]
    b = cli(EXACT + " --segments 5 --json").json["value"]
    assert len(a["rows"]) == 6 and a["rows"] == b["rows"]
    r = cli(EXACT + " --samples 6 --segments 5")
    assert r.code == 2 and r.err.count("\n") == 1


def test_compare_joint_space_reproduces_the_book_columns(cli):
    r = cli(LINE + " --compare-joint-space '30,30;150,-30' --json")
    assert r.code == 0, r.err
    c = r.json["value"]["compare_joint_space"]
    assert np.allclose(_col(c, "θ1"), [30, 33.36, 42.48, 55.92, 72.24, 90, 107.76, 124.08, 137.52, 146.64, 150],
                       atol=0.006)
    assert abs(c["max_to_point"] - 0.634) < 5e-4 and abs(c["max_to_line"] - 0.634) < 5e-4
    assert abs(_col(c, "to_point")[1] - 0.2261) < 5e-4 and abs(_col(c, "to_line")[1] - 0.0642) < 5e-4
    txt = cli(LINE + " --compare-joint-space '30,30;150,-30'").out
    assert "to point" in txt and "to line" in txt and "0.634" in txt


def test_differential_method_reports_its_drift(cli):
    r = cli(EXACT + " --method differential --json")
    assert r.code == 0, r.err
    v = r.json["value"]
    assert "error" in v["columns"] and abs(v["max_deviation"] - 0.4419) < 5e-4
    fine = cli(EXACT + " --method differential --segments 1000 --json").json["value"]
    assert fine["max_deviation"] < 0.01


def test_out_of_reach_points_and_jumps_are_notes(cli):
    r = cli("traj line planar-2r 1.9,0.9 -1.9,0.9 --segments 6 --json")
    assert r.code == 0, r.err
    v = r.json["value"]
    assert v["unreachable"] == [1, 7] and v["rows"][0][3] is None
    assert any("outside the workspace" in n for n in r.json["notes"])
    j = cli("traj line planar-2r 0.5,0.001 -0.5,0.001 --json").json
    assert {p["point"] for p in j["value"]["jumps"]} >= {6, 7}
    assert any("joint jump" in n for n in j["notes"])
    assert "—" in cli("traj line planar-2r 1.9,0.9 -1.9,0.9 --segments 6").out


def test_time_step_with_a_cubic_scaling(cli):
    v = cli(EXACT + " --dt 0.5 --tf 2 --scaling cubic --json").json["value"]
    assert v["columns"][:2] == ["#", "t"]
    assert np.allclose(_col(v, "t"), [0, 0.5, 1, 1.5, 2]) and abs(_col(v, "x")[2]) < 1e-12


def test_puma_poses(cli, tmp_path):
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    a.write_text(cli("fk puma560 10,20,30,40,50,60 --json").out)
    b.write_text(cli("fk puma560 -30,10,40,20,60,-20 --json").out)
    r = cli(f"traj line puma560 @{a} @{b} --segments 4 --json")
    assert r.code == 0, r.err
    v = r.json["value"]
    assert v["columns"][:4] == ["#", "x", "y", "z"]
    assert np.allclose(v["rows"][0][4:10], [10, 20, 30, 40, 50, 60], atol=1e-6)
    assert np.allclose(v["rows"][-1][4:10], [-30, 10, 40, 20, 60, -20], atol=1e-6)
    txt = cli(f"traj line puma560 @{a} @{b} --segments 4").out
    assert max(len(line) for line in txt.splitlines()) <= 80


def test_steps_show_the_loop(cli):
    r = cli(LINE + " --steps")
    assert r.code == 0, r.err
    assert "the loop of §5.6" in r.out and "Δp = (P_f − P_0)/N" in r.out
    assert "elbow up (θ2 < 0)" in r.out                   # every branch at point 1
    d = cli(LINE + " --method differential --steps")
    assert "D_q = J⁻¹D" in d.out


def test_lang_mk(cli):
    r = cli(LINE + " --lang mk")
    assert r.code == 0, r.err
    assert "Праволиниска траекторија" in r.out and "FK проверка" in r.out
    t = cli(TAYLOR + " --eps 0.1 --lang mk")
    assert "Тајлоров алгоритам" in t.out


def test_taylor_counts(cli):
    for eps, n in ((0.1, 4), (0.05, 6), (0.01, 16), (0.001, 40)):
        r = cli(TAYLOR + f" --eps {eps} --json")
        assert r.code == 0, r.err
        v = r.json["value"]
        assert v["segments"] == n and len(v["rows"]) == n + 1 and not v["depth_limit_reached"]
    v = cli(TAYLOR + " --eps 0.1 --json").json["value"]
    assert abs(v["levels"][0] - 0.5658) < 5e-4 and abs(v["levels"][1] - 0.2201) < 5e-4


def test_taylor_depth_limit_and_steps(cli):
    r = cli(TAYLOR + " --eps 0.001 --max-depth 3 --json")
    assert r.code == 0 and r.json["value"]["depth_limit_reached"]
    assert any("depth limit 3" in n for n in r.json["notes"])
    s = cli(TAYLOR + " --eps 0.05 --steps")
    assert "joint midpoint q_m = (q_a + q_b)/2" in s.out and "0.5658" in s.out


def _png_size(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


def test_plot(cli, tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "line.png"
    r = cli(LINE + f" --plot {out}")
    assert r.code == 0, r.err
    w, h = _png_size(out)
    assert w > 300 and h > 300 and "plot written" in r.out


@pytest.mark.parametrize("line,code", [
    (LINE + " --segments 0", 2),
    (LINE + " --branch 7", 2),
    (LINE + " --branch sideways", 2),
    (LINE + " --method guess", 2),
    (LINE + " --dt 0.1", 2),
    (LINE + " --compare-joint-space 30,30", 2),
    ("traj line planar-2r 1,1 1,1,1", 2),
    ("traj line planar-2r '[1 2; 3 4]' 1,1", 2),
    ("traj line planar-2r 3,0 3,1", 4),
    (TAYLOR + " --eps 0", 2),
    (TAYLOR + " --eps 0.1 --max-depth 50", 2),
    (LINE + " --plot out.pdf", 2),
    (LINE + " --via 0,1.9 --method differential", 2),      # before: the arc was silently ignored
    (LINE + " --via 0,1.9 --dt 0.5 --tf 2", 2),
])
def test_bad_input_is_one_line_and_an_exit_code(cli, line, code):
    r = cli(line)
    assert r.code == code, (r.out, r.err)
    assert r.err.count("\n") == 1 and "Traceback" not in r.err
