"""§4.5–4.6 through the command line as a user types it: ``statics`` (τ = JᵀF (4.171) and its
inverse) and ``wrench`` ((4.180), (4.179)); examples 4.11 and 4.9b and exercises 4.6 and 4.8 with
the correct values (ch4.md, ch4-review.md)."""

from __future__ import annotations

import math

import numpy as np
import pytest

J_411 = "'[-10 0 1 0 0 0; 25 0 0 0 0 0; 0 -25 0 0 0 0; 0 0 0 1 0 1; 0 1 0 0 0 -1; 1 0 0 0 -1 0]'"
A_49B = "'[0 1 0 2; 1 0 0 4; 0 0 1 7; 0 0 0 1]'"
A_46 = "'[0 -0.707 0.707 3; 1 0 0 2.5; 0 0.707 0.707 6; 0 0 0 1]'"
A_46_EXACT = "'[0 -sqrt(2)/2 sqrt(2)/2 3; 1 0 0 2.5; 0 sqrt(2)/2 sqrt(2)/2 6; 0 0 0 1]'"
EX_48 = "planar-3r 135,45,225 10,-2 --param l1=10,l2=7,l3=4 --rows dx,dy"


def _ok(r):
    assert r.code == 0, (r.out, r.err)
    return r.json


# ---------------------------------------------------------------- statics

def test_example_4_11_is_J_transpose_F(cli):
    out = _ok(cli(f"statics --jacobian {J_411} 0,0,10,0,0,20 --types RRPRRR --json --steps"))
    assert np.allclose(out["value"], [20, -250, 0, 0, -20, 0])
    assert not np.allclose(out["value"], [10, 0, 0, 20, -20, 0])          # the book's J·F
    assert out["labels"] == ["τ1", "τ2", "F3", "τ4", "τ5", "τ6"]           # joint 3 prismatic: a force
    assert out["meta"]["joint_quantities"][2] == "force"
    J = np.array(out["steps"][0]["value"])
    assert np.allclose(np.array(out["steps"][1]["value"]), J.T)


def test_example_4_11_inverse_gives_back_the_wrench(cli):
    out = _ok(cli(f"statics --jacobian {J_411} --inverse 20,-250,0,0,-20,0 --json"))
    assert np.allclose(out["value"], [0, 0, 10, 0, 0, 20])
    assert out["meta"]["method"] == "inverse"
    assert out["labels"] == ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]


def test_exercise_4_8_planar_3r(cli):
    out = _ok(cli(f"statics {EX_48} --json --steps"))
    assert np.allclose(out["value"], [-76.510, -19.941, -33.941], atol=1e-3)
    r2 = math.sqrt(2)
    assert np.allclose(out["value"], [14 - 64 * r2, 14 - 24 * r2, -24 * r2])
    assert np.allclose(out["steps"][0]["value"], [[-7 * r2, -2 * r2, -2 * r2], [-7 - 3 * r2, -7 + 2 * r2, 2 * r2]])
    assert out["meta"]["rows"] == ["dx", "dy"]


def test_exercise_4_8_exact(cli):
    out = _ok(cli(f"statics {EX_48} --exact --json"))
    assert out["exact"] == ["14 - 64*sqrt(2)", "14 - 24*sqrt(2)", "-24*sqrt(2)"]


def test_given_planar_J_matches_the_robot(cli):
    J = "'[-9.899494937 -2.828427125 -2.828427125; -11.24264069 -4.171572875 2.828427125]'"
    out = _ok(cli(f"statics --jacobian {J} 10,-2 --json"))
    assert np.allclose(out["value"], [-76.510, -19.941, -33.941], atol=1e-3)
    assert out["meta"]["rows"] == ["dx", "dy"] and out["labels"] == ["τ1", "τ2", "τ3"]


def test_inverse_of_a_redundant_planar_J_is_least_squares(cli):
    out = _ok(cli("statics planar-3r 135,45,225 --param l1=10,l2=7,l3=4 --rows dx,dy "
                  "--inverse -76.51,-19.94,-33.94 --json"))
    assert out["meta"]["method"] == "least_squares"
    assert np.allclose(out["value"], [10, -2], atol=1e-3)
    assert out["meta"]["residual"] > 0
    assert any("least squares" in n for n in out["notes"])


def test_inverse_with_more_rows_than_joints_is_minimum_norm(cli):
    out = _ok(cli("statics planar-2r 30,60 --param l1=1,l2=1 --inverse 1,2 --json"))
    assert out["meta"]["method"] == "min_norm"
    assert out["meta"]["residual"] == pytest.approx(0, abs=1e-9)


def test_singular_J_is_exit_5(cli):
    r = cli("statics planar-2r 30,0 --param l1=1,l2=1 --rows dx,dy --inverse 1,2 --json")
    assert r.code == 5
    assert '"statics.singular"' in r.out or "statics.singular" in r.err


def test_forward_at_a_singular_configuration_is_noted(cli):
    out = _ok(cli("statics planar-2r 30,0 10,0 --param l1=1,l2=1 --rows dx,dy --json"))
    assert any("structure holds" in n for n in out["notes"])


def test_tool_and_base_frames_need_the_same_torques_for_the_same_wrench(cli):
    """A 10 N pull along the hand's a axis: (0, 0, 10) in the hand frame, a·10 in the base frame."""
    fk = _ok(cli("fk stanford 10,20,0.5,30,40,50 --json"))
    a = np.array(fk["value"])[:3, 2] * 10
    tool = _ok(cli("statics stanford 10,20,0.5,30,40,50 0,0,10,0,0,0 --frame tool --json"))
    base = _ok(cli(f"statics stanford 10,20,0.5,30,40,50 {a[0]},{a[1]},{a[2]},0,0,0 --json"))
    assert np.allclose(tool["value"], base["value"], atol=1e-9)
    assert tool["labels"][2] == "F3"


def test_statics_lang_mk(cli):
    r = cli(f"statics {EX_48} --lang mk")
    assert r.code == 0 and "основниот координатен систем" in r.out


@pytest.mark.parametrize("line, code", [
    ("statics planar-3r 135,45,225 10,-2,3 --param l1=10,l2=7,l3=4 --rows dx,dy", 2),    # 3 values for 2 rows
    (f"statics --jacobian {J_411} 1,2,3", 2),
    (f"statics --jacobian {J_411} 0,0,10,0,0,20 --types RRP", 2),
    (f"statics --jacobian {J_411} 0,0,10,0,0,20 --frame tool", 2),
    (f"statics --jacobian {J_411} 0,0,10,0,0,20 --inverse 1,2,3,4,5,6", 2),
    ("statics planar-3r 10,20,30 1,2,3,4,5,6 --frame spatial", 2),
    ("statics", 2),
    ("statics planar-3r 10,20,30", 2),
    ("statics planar-3r 10,20,30 1,2 --rows dx,dy --types RRR", 2),
])
def test_statics_errors(cli, line, code):
    r = cli(line)
    assert r.code == code, (r.out, r.err)


# ---------------------------------------------------------------- wrench

def test_example_4_9b_left_handed(cli):
    out = _ok(cli(f"wrench 15,0,0,0,140,0 --to {A_49B} --json --steps"))
    assert np.allclose(out["value"], [0, 15, 0, 35, 0, 60])
    assert np.allclose(out["steps"][0]["value"], [0, -105, 60])             # F × P = −105j + 60k
    assert np.allclose(out["steps"][1]["value"], [0, 35, 60])               # F × P + M = 35j + 60k
    assert any("left-handed" in n for n in out["notes"])


def test_exercise_4_6_rounded_frame_both_routes(cli):
    out = _ok(cli(f"wrench 10,20,15,20,40,10 --to {A_46} --method both --json"))
    proj, jac = out["value"]["projection"]["value"], out["value"]["jacobian"]["value"]
    assert np.allclose(proj, [20, 3.535, 17.675, 25, -90.1425, 54.7925])
    assert np.allclose(jac, proj, atol=0.05) and not np.allclose(jac, proj, atol=1e-6)
    assert any("rounded" in n for n in out["notes"])


def test_exercise_4_6_exact(cli):
    out = _ok(cli(f"wrench 10,20,15,20,40,10 --to {A_46_EXACT} --exact --json"))
    assert out["exact"] == ["20", "5*sqrt(2)/2", "25*sqrt(2)/2", "25", "-255*sqrt(2)/4", "155*sqrt(2)/4"]
    assert not any("rounded" in n for n in out["notes"])


def test_jacobian_route_steps_give_back_F(cli):
    out = _ok(cli(f"wrench 15,0,0,0,140,0 --to {A_49B} --method jacobian --json --steps"))
    assert np.allclose(out["value"], [0, 15, 0, 35, 0, 60])
    assert np.allclose(out["steps"][-1]["value"], [15, 0, 0, 0, 140, 0])


def test_wrench_to_motion_steps_and_back(cli):
    """B given as motion steps; the wrench in B carried back by the inverse frame is F again."""
    out = _ok(cli("wrench 1,2,3,4,5,6 --to 'rot(z,30) trans(1,2,3)' --json"))
    inv = _ok(cli("inverse 'rot(z,30) trans(1,2,3)' --json"))
    FB = ",".join(repr(x) for x in out["value"])
    back = _ok(cli(f"wrench {FB} --to '{inv['value']}' --json"))
    assert np.allclose(back["value"], [1, 2, 3, 4, 5, 6], atol=1e-9)


def test_wrench_lang_mk(cli):
    r = cli(f"wrench 15,0,0,0,140,0 --to {A_49B} --lang mk")
    assert r.code == 0 and "левоориентиран" in r.out


@pytest.mark.parametrize("line, code", [
    (f"wrench 1,2,3 --to {A_49B}", 2),
    ("wrench 1,2,3,4,5,6 --to '[1 0 0; 0 1 0; 0 0 1]'", 2),
    (f"wrench 1,2,3,4,5,6 --to {A_49B} --method other", 2),
    ("wrench 1,2,3,4,5,6 --to '[1 0 0 0; 0 1 0 0; 0 0 0 0; 0 0 0 1]' --method jacobian", 5),
    ("wrench 1,2,3,4,5,6 --to '[1 0 0 0; 0 1 0 0; 0 0 1 0; 1 0 0 1]'", 3),
])
def test_wrench_errors(cli, line, code):
    r = cli(line)
    assert r.code == code, (r.out, r.err)


def test_not_orthonormal_frame_is_noted(cli):
    out = _ok(cli("wrench 1,0,0,0,0,0 --to '[2 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 0 1]' --json"))
    assert np.allclose(out["value"], [2, 0, 0, 0, 0, 0])
    assert any("not orthonormal" in n for n in out["notes"])
