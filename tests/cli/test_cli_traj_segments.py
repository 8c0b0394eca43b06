"""``robocalc traj via`` and ``robocalc traj piecewise`` as a user types them (examples 5.3, 5.5,
exercises 5.4, 5.10, the 3-2-3 system (5.49))."""

import numpy as np
import pytest


def _segs(r):
    return r.json["value"]["joints"][0]["segments"]


def test_via_example_5_3_exact_second_leg_and_the_jump(cli):
    r = cli("traj via 0,5,8 30,75,105 --exact --json")
    assert r.code == 0, r.err
    assert _segs(r)[1]["exact"] == ["75", "0", "10", "-20/9"]
    (t, a, b), = r.json["value"]["joints"][0]["jumps"]["ddq"]
    assert t == 5 and a == pytest.approx(-10.8) and b == pytest.approx(20)
    out = cli("traj via 0,5,8 30,75,105").out
    assert "q(τ) = -2.2222τ³ + 10τ² + 75" in out and "q̈ jumps at t = 5: -10.8 → 20" in out


def test_via_exercise_5_4_global_time(cli):
    r = cli("traj via 0,1,2 45,-45,45 --json")
    assert np.allclose(_segs(r)[1]["coeffs"], [-45, 0, 270, -180])
    assert np.allclose(_segs(r)[1]["coeffs_global"], [405, -1080, 810, -180])
    assert r.json["value"]["joints"][0]["jumps"]["ddq"] == []


def test_via_rules(cli):
    sp = cli("traj via 0,1,3,4 0,2,1,3 --rule spline --json")
    assert sp.json["value"]["joints"][0]["jumps"]["ddq"] == []
    assert sp.json["meta"]["velocities"] == pytest.approx([0, 1.5, 1.5, 0])
    h = cli("traj via 0,1,2,3 0,2,6,4 --rule heuristic --json")
    assert h.json["meta"]["velocities"] == pytest.approx([0, 3, 0, 0])
    g = cli("traj via 0,1 0,1 --velocities 1,1 --json")
    assert g.json["meta"]["rule"] == "given" and np.allclose(_segs(g)[0]["coeffs"], [0, 1, 0, 0])


def test_via_steps_show_the_corrected_5_20_rows(cli):
    out = cli("traj via 0,5,8 30,75,105 --steps --samples 2").out
    assert "│ 1  3  9  27 │" in out         # (5.20) prints [1 0 9 27]


def test_piecewise_4_2_example_5_5(cli):
    r = cli("traj piecewise 4-2 --durations 1,1 --start 0,0,0 --end 1,0 --exact --json")
    assert r.code == 0, r.err
    segs = _segs(r)
    assert segs[0]["exact"] == ["0", "0", "0", "16/13", "-9/13"] and segs[1]["exact"] == ["7/13", "12/13", "-6/13"]
    assert r.json["meta"]["rank"] == 8 and r.json["meta"]["square"] is True


def test_piecewise_symbolic_example_5_5(cli):
    r = cli("traj piecewise 4-2 --durations t1,t2-t1 --start 0,0,0 --end q2,0 --json")
    assert r.code == 0, r.err
    assert r.json["value"]["b2"].replace(" ", "") in ("-6·q2/(t1^2-6·t1·t2+6·t2^2)",)


def test_piecewise_3_2_3_steps_matrix_row_7(cli):
    out = cli("traj piecewise 3-2-3 --durations 1,2,1 --start 0,0,0 --end 10,0 --steps --samples 2").out
    assert "│ 0  0  0  0   1   2   4  -1   0   0  0 │" in out       # τ2f = 2, τ2f² = 4
    assert "τ1f² where τ2f² belongs" in out


def test_piecewise_3_2_3_with_known_vias_has_no_solution(cli):
    r = cli("traj piecewise 3-2-3 --durations 1,2,1 --start 0,0,0 --end 10,0 --via 3,7")
    assert r.code == 4 and "13 equations, 11 unknowns" in r.err
    mk = cli("traj piecewise 3-2-3 --durations 1,2,1 --start 0,0,0 --end 10,0 --via 3,7 --lang mk")
    assert mk.code == 4 and "13 равенки" in mk.err


@pytest.mark.parametrize("scheme", ["4-3-4", "3-5-3"])
def test_piecewise_via_schemes(cli, scheme):
    r = cli(f"traj piecewise {scheme} --durations 1,2,1 --start 0,0,0 --via 3,7 --end 10,0,0 --at 1,3 --json")
    assert r.code == 0, r.err
    assert r.json["value"]["samples"]["q"]["q"] == pytest.approx([3, 7])
    assert any("not in the book" in n for n in r.json["notes"])


def test_piecewise_min_example_5_5_and_exercise_5_10(cli):
    r = cli("traj piecewise min --durations t1,t2-t1 --start 0,0,0 --end q2,0 --json")
    assert r.code == 0, r.err
    assert r.json["meta"]["min_max_degree"] == 3 and r.json["meta"]["least_max_degree"] == [[3, 3]]
    r = cli("traj piecewise min --durations t1,T --start q0,0 --end q2,0 --continuity q,dq "
            "--cond ddq2(0)=0 --json")
    assert [2, 3] in r.json["meta"]["least_max_degree"] and [3, 0] in r.json["meta"]["least_max_degree"]
    assert "not unique" in " ".join(r.json["notes"])


def test_piecewise_exercise_5_10_degrees(cli):
    r = cli("traj piecewise 2,3 --durations 1,1 --start 0,0 --end 1,0 --continuity q,dq --cond 'ddq2(0)=0' "
            "--exact --json")
    assert r.code == 0, r.err
    assert _segs(r)[1]["exact"] == ["3/7", "6/7", "0", "-2/7"]


@pytest.mark.parametrize("line,code", [
    ("traj via 0,1 0,1,2", 2),
    ("traj via 0,0 0,1", 3),
    ("traj via 0,1 0,1 --rule sideways", 2),
    ("traj piecewise 9-9-9x --durations 1", 2),
    ("traj piecewise 3-2-3 --durations 1,1 --start 0,0,0 --end 1,0", 2),
    ("traj piecewise 4,2 --durations 1,0 --start 0 --end 1", 3),
    ("traj piecewise 4,2 --durations 1,1 --cond 'x(0)=1'", 2),
    ("traj piecewise 4,2 --durations 1,1 --continuity q,jerk", 2),
    ("traj piecewise 1 --durations 1 --start 0,0 --end 1", 4),
])
def test_bad_input_is_one_line_and_an_exit_code(cli, line, code):
    r = cli(line)
    assert r.code == code, (r.out, r.err)
    assert r.err.count("\n") == 1 and "Traceback" not in r.err


def test_macedonian(cli):
    out = cli("traj via 0,5,8 30,75,105 --lang mk --samples 2").out
    assert "меѓуточките" in out and "скока" in out
