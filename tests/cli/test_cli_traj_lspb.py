"""``robocalc traj lspb`` (§5.5.5, example 5.6, exercise 5.9; --via: Craig §7.3) and
``robocalc traj sync`` (§5.4), as a user types them."""

import numpy as np
import pytest


def _lspb(r):
    assert r.code == 0, r.err
    return r.json["meta"]["lspb"]


def test_example_5_6(cli):
    r = cli("traj lspb 10 60 --tf 6 --omega 10 --at 0,1,5,6 --json")
    m = _lspb(r)
    assert (m["tb"], m["acc"], m["qA"], m["qB"]) == ([1], [10], [15], [55])
    s = r.json["value"]["samples"]["q"]
    assert np.allclose(s["q"], [10, 15, 55, 60]) and np.allclose(s["dq"], [0, 10, 10, 0])
    segs = r.json["value"]["joints"][0]["segments"]
    assert [(g["t0"], g["t1"]) for g in segs] == [(0, 1), (1, 5), (5, 6)]
    assert np.allclose(segs[2]["coeffs_global"], [-120, 60, -5])          # 60 − 5(6 − t)²


def test_steps_show_tb_the_blend_points_and_the_corrected_right_blend(cli):
    r = cli("traj lspb 10 60 --tf 6 --omega 10 --steps --samples 2")
    assert r.code == 0, r.err
    for text in ("(5.114): 1", "a = ω/t_b (5.74): 10", "q_A = q(t_b) = q_i + ωt_b/2: 15", "q_f − ωt_b/2: 55",
                 "5t² + 10", "10t + 5", "60 - 5(6 - t)²", "10(6 - t) = -10t + 60"):
        assert text in r.out, text
    assert "10(5 - t)" not in r.out
    js = cli("traj lspb 10 60 --tf 6 --omega 10 --steps --json").json["steps"]
    assert js[-1]["value"]["q̈"] == "-10"


def test_exercise_5_9_blend_time_and_exact(cli):
    r = cli("traj lspb 0 30 --tf 2 --tb 0.5 --exact --json")
    m = _lspb(r)
    assert m["omega"] == [20] and m["acc"] == pytest.approx([40])        # ω = Δ/1.5, a = (4/3)Δ
    assert m["exact"]["omega"] == ["20"]
    assert r.json["value"]["joints"][0]["segments"][0]["exact"] == ["0", "0", "20"]


def test_acceleration_given(cli):
    m = _lspb(cli("traj lspb 0 12 --tf 2 --acc 16 --exact --json"))
    assert m["tb"] == [0.5] and m["omega"] == [8]


def test_several_joints(cli):
    r = cli("traj lspb 10,0 60,-30 --tf 6 --omega 10,-7.5 --json")
    m = _lspb(r)
    assert m["tb"] == [1, 2]
    assert [j["name"] for j in r.json["value"]["joints"]] == ["q1", "q2"]


def test_triangular_profile_is_a_note(cli):
    r = cli("traj lspb 0 60 --tf 6 --omega 20")
    assert r.code == 0 and "no linear segment" in r.out


@pytest.mark.parametrize("line,code,text", [
    ("traj lspb 10 60 --tf 6 --omega 17", 3, "the sign of 50 and 8.33333 < |ω| ≤ 16.6667"),
    ("traj lspb 60 10 --tf 6 --omega 10", 3, "sign of q_f − q_i"),      # the book's test passes it
    ("traj lspb 10 60 --tf 6 --tb 4", 3, "0 < t_b ≤ t_f/2 = 3"),
    ("traj lspb 10 60 --tf 6 --acc 5", 3, "a ≥ 4|q_f − q_i|/t_f² = 5.55556"),
    ("traj lspb 10 60 --tf 6 --omega 10 --max-acc 9", 4, "t_f ≥ 4.71405"),
    ("traj lspb 10 60 --tf 6", 2, "exactly one"),
    ("traj lspb 10 60 --tf 6 --omega 10 --tb 1", 2, "exactly one"),
    ("traj lspb 10 60 --omega 10", 2, "--tf"),
    ("traj lspb 10 10 --tf 6 --omega 10", 3, "no motion"),
    ("traj lspb 10 60 --via 30 --acc 50", 2, "--durations"),
    ("traj lspb 10 60 --via 30 --tf 4 --omega 10", 2, "--acc"),
    ("traj lspb 10 60 --via 30 --tf 4 --acc 1", 3, "too small"),
    ("traj lspb 10 60 --via 30 --tf 4 --acc 50 --max-acc 40", 4, "exceeds the limit"),
    ("traj sync 40,-30 60,20 --vmax 0", 3, "positive"),
    ("traj sync 40,-30 60 --vmax 10", 2, "joint values"),
    ("traj sync 40,-30 60,20 --vmax 10,5", 2, "--vmax takes one value, not 2"),
    ("traj lspb 10 60 --tf 6 --omega 10 --max-acc 9,8", 2, "--max-acc takes one value, not 2"),
])
def test_bad_input_is_one_line_and_an_exit_code(cli, line, code, text):
    r = cli(line)
    assert r.code == code, (r.out, r.err)
    assert r.err.count("\n") == 1 and "Traceback" not in r.err and text in r.err, r.err


def test_steps_in_macedonian(cli):
    r = cli("traj lspb 10 60 --tf 6 --omega 10 --steps --lang mk --samples 2")
    assert r.code == 0, r.err
    assert "забрзување на спојувањето a = ω/t_b (5.74): 10" in r.out and "десно спојување" in r.out
    assert "10(6 - t)" in r.out


def test_invalid_omega_in_macedonian(cli):
    r = cli("traj lspb 10 60 --tf 6 --omega 17 --lang mk")
    assert r.code == 3 and "дозволена брзина" in r.err


def test_via_points(cli):
    r = cli("traj lspb 10 60 --via 35,25 --durations 2,2,2 --acc 80 --json --samples 601")
    assert r.code == 0, r.err
    m = r.json["meta"]["lspb_via"]
    assert m["via_times"] == [0, 2, 4, 6] and m["accelerations"] == [80, -80, 80, -80]
    s = r.json["value"]["samples"]["q"]
    assert s["q"][0] == 10 and s["q"][-1] == pytest.approx(60) and s["dq"][-1] == pytest.approx(0, abs=1e-9)
    assert max(abs(a) for a in s["ddq"]) == pytest.approx(80)
    assert not r.json["value"]["joints"][0]["jumps"]["dq"]
    txt = cli("traj lspb 10 60 --via 35,25 --tf 6 --acc 80 --steps --samples 2").out
    assert "Craig" in txt and "passes via point 2 (35) at a distance 0.508" in txt


def test_section_5_4_sync(cli):
    r = cli("traj sync 40,-30 60,20 --vmax 10 --names α,β --json")
    assert r.code == 0, r.err
    m = r.json["meta"]["sync"]
    assert m["unnormalised"]["durations"] == [2, 5]
    assert m["normalised"] == {"T": 5, "speeds": [4, 10]}
    assert [j["name"] for j in r.json["value"]["joints"]] == ["α", "β"]
    txt = cli("traj sync 40,-30 60,20 --vmax 10 --names α,β").out
    assert "α done after 2, β done after 5" in txt and "T = max|Δq_i|/v_max = 5; α at 4, β at 10" in txt
    un = cli("traj sync 40,-30 60,20 --vmax 10 --unnormalised --at 1,3 --json").json["value"]["samples"]["q1"]
    assert un["q"] == [50, 60] and un["dq"] == [10, 0]
    mk = cli("traj sync 40,-30 60,20 --vmax 10 --lang mk")
    assert "нормализирано" in mk.out


def test_sync_lspb_profiles(cli):
    r = cli("traj sync 40,-30 60,20 --vmax 10 --tb 1 --json --at 0.5,3")
    assert r.code == 0, r.err
    m = r.json["meta"]["sync"]
    assert m["profile"] == "lspb" and m["unnormalised"]["durations"] == [3, 6] and m["normalised"]["T"] == 6
    assert r.json["value"]["samples"]["q2"]["dq"] == [5, 10]
    r = cli("traj sync 40,-30 60,20 --vmax 10 --tb 3")
    assert r.code == 3 and "min|Δq_i|/v_max = 2" in r.err


def test_plot(cli, tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "lspb.png"
    r = cli(f"traj lspb 10 60 --tf 6 --omega 10 --plot {out} --max-acc 12")
    assert r.code == 0, r.err
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_downward_motion_states_the_range_of_abs_omega_and_the_sign():
    """q_f < q_i: the range printed as (-8.33, -16.67] read backwards; now the sign of Δ and |ω|."""
    from robocalc.cli import main
    import contextlib
    import io

    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        code = main(["traj", "lspb", "60", "10", "--tf", "6", "--omega", "10"])
    assert code == 3 and "the sign of -50 and 8.33333 < |ω| ≤ 16.6667" in err.getvalue()
