"""Examples 2.1–2.16 through the command line, as a student types them, against values
recomputed here with explicit numpy products (not the book's printed numbers where it errs)."""

import math

import numpy as np
import pytest
from reference import rotx, roty, rotz, trans, rotx as Rx, roty as Ry, rotz as Rz

D = np.pi / 180


def Tr(x, y, z):
    T = np.eye(4)
    T[:3, 3] = x, y, z
    return T


def H(p):
    return np.r_[p, 1.0]


def ok(r):
    assert r.code == 0, r.err
    return r.json


# ---------------------------------------------------------------- 2.1–2.5

def test_example_2_1_homogeneous_and_unit_vector(cli):
    assert ok(cli("point 4,6,7 --w 3 --json"))["value"] == [12, 18, 21, 3]
    v = ok(cli("point 4,6,7 --unit --json"))["value"]
    p = np.array([4, 6, 7.0])
    assert np.allclose(v, np.r_[p / np.linalg.norm(p), 0])       # 0.398, not the book's 0.4
    assert np.allclose(ok(cli("point 4,6,7 --direction --json"))["value"], [4, 6, 7, 0])


def test_example_2_2_frame_from_angle_and_origin(cli):
    v = ok(cli("chain 'rot(z,30)' 'trans(6,8,4)' --json"))["value"]
    assert np.allclose(v, Tr(6, 8, 4) @ Rz(30 * D))
    r = ok(cli("chain 'rot(z,30)' 'trans(6,8,4)' --exact --json"))
    assert r["exact"][0][:2] == ["sqrt(3)/2", "-1/2"]


def test_example_2_3_frame_completion_right_handed_only(cli):
    r = ok(cli("frame complete '[? 0 ? 7; 1/2 ? ? 4; ? 1 0 9; 0 0 0 1]' --json"))
    mats = [np.array(s["value"]) for s in r["value"]]
    assert len(mats) == 2
    for sx in (1, -1):
        n, o = np.array([sx * np.sqrt(3) / 2, 0.5, 0]), np.array([0, 0, 1.0])
        F = np.eye(4)
        F[:3, :3] = np.column_stack([n, o, np.cross(n, o)])
        F[:3, 3] = 7, 4, 9
        assert any(np.allclose(F, m) for m in mats)
    book_226 = np.array([[-np.sqrt(3) / 2, 0, -0.5, 7], [0.5, 0, -np.sqrt(3) / 2, 4], [0, 1, 0, 9], [0, 0, 0, 1]])
    assert not any(np.allclose(book_226, m) for m in mats)
    r = ok(cli("frame complete '[? 0 ? 7; 1/2 ? ? 4; ? 1 0 9; 0 0 0 1]' --left-handed --json"))
    assert len(r["value"]) == 4
    assert any(np.allclose(book_226, s["value"]) and not s["meta"]["right_handed"] for s in r["value"])
    # the book's (2.26) is rejected by the checker of frames
    c = cli("frame check '" + str(book_226.tolist()) + "'")
    assert c.code == 3 and "left-handed" in c.out


def test_example_2_3_exact(cli):
    r = ok(cli("frame complete '[? 0 ? 7; 1/2 ? ? 4; ? 1 0 9; 0 0 0 1]' --exact --json"))
    assert r["value"][0]["exact"][0] == ["sqrt(3)/2", "0", "1/2", "7"]


def test_example_2_4_translation_of_a_frame(cli):
    F = np.array([[0, 0, -1, 5], [1, 0, 0, 3], [0, -1, 0, 6], [0, 0, 0, 1.0]])
    v = ok(cli("chain 'trans(5,7,4)' --start '[0 0 -1 5; 1 0 0 3; 0 -1 0 6; 0 0 0 1]' --json"))["value"]
    assert np.allclose(v, Tr(5, 7, 4) @ F)
    assert np.allclose(ok(cli("trans 5 7 4 --json"))["value"], Tr(5, 7, 4))


def test_example_2_5_rotation_of_attached_point(cli):
    expect = (Ry(np.pi / 2) @ H([3, 1, 5]))[:3]
    assert np.allclose(ok(cli("apply 'rot(y,pi/2)' 3,1,5 --json"))["value"], expect)
    assert np.allclose(ok(cli("chain 'rot(y,90)' --apply 3,1,5 --json"))["value"], [5, 1, -3])
    assert np.allclose(ok(cli("rot y 90 --3x3 --json"))["value"], Ry(np.pi / 2)[:3, :3])


# ---------------------------------------------------------------- 2.6 axis–angle

def test_example_2_6_axis_angle(cli):
    R = np.array([[0.36, 0.48, -0.8], [-0.8, 0.6, 0], [0.48, 0.64, 0.6]])
    r = ok(cli("axis-angle '[0.36 0.48 -0.8; -0.8 0.6 0; 0.48 0.64 0.6]' --json"))
    (a, b) = r["value"]
    th = np.degrees(np.arccos((np.trace(R) - 1) / 2))
    assert a["value"]["angle"] == pytest.approx(th) and b["value"]["angle"] == pytest.approx(-th)
    assert np.allclose(a["value"]["axis"], [1 / 3, -2 / 3, -2 / 3])
    assert np.allclose(b["value"]["axis"], [-1 / 3, 2 / 3, 2 / 3])
    # back through rot with a vector axis (2.59)
    m = ok(cli(f"rot 1,-2,-2 {float(th)!r} --3x3 --json"))
    assert np.allclose(m["value"], R, atol=1e-12)
    ex = ok(cli("axis-angle '[0.36 0.48 -0.8; -0.8 0.6 0; 0.48 0.64 0.6]' --exact --json"))
    assert ex["value"][0]["exact"][0] == ["1/3", "-2/3", "-2/3"]


def test_axis_angle_180_and_identity(cli):
    r = ok(cli("axis-angle '[-1 0 0; 0 1 0; 0 0 -1]' --json"))
    assert [s["value"]["angle"] for s in r["value"]] == [pytest.approx(180)] * 2
    r = ok(cli("axis-angle '[1 0 0; 0 1 0; 0 0 1]' --json"))
    assert len(r["value"]) == 1 and r["value"][0]["meta"]["free"] == [0, 1, 2]


# ---------------------------------------------------------------- 2.7–2.10 sequences

def test_example_2_7_fixed_sequence(cli):
    P = [4, 2, 6]                         # the book's (2.70) prints [7 3 2 1] (typo)
    expect = (Ry(90 * D) @ Rx(180 * D) @ Tr(-4, -2, 0) @ H(P))[:3]
    r = ok(cli("chain 'trans(-4,-2,0)' 'rot(x,180)' 'rot(y,90)' --apply 4,2,6 --json"))
    assert np.allclose(r["value"], expect) and np.allclose(expect, [-6, 0, 0])
    assert r["meta"]["product"] == "R(y,90°)·R(x,180°)·Trans(-4,-2,0)"
    # with the printed vector the result is different: the book's vector is a typo
    typo = ok(cli("chain 'trans(-4,-2,0)' 'rot(x,180)' 'rot(y,90)' --apply 7,3,2 --json"))["value"]
    assert np.allclose(typo, [-2, -1, -3])


def test_example_2_8_other_order(cli):
    T = Tr(-4, -2, 0) @ Rx(180 * D) @ Ry(90 * D)
    r = ok(cli("chain 'rot(y,90)' 'rot(x,180)' 'trans(-4,-2,0)' --apply 4,2,6 --steps --json"))
    assert np.allclose(r["value"], (T @ H([4, 2, 6]))[:3]) and np.allclose(r["value"], [2, -4, 4])
    assert np.allclose(r["meta"]["transform"], T)
    assert np.allclose(r["steps"][1]["value"], Rx(180 * D) @ Ry(90 * D))    # partial product


def test_example_2_9_moving_sequence(cli):
    T = Ry(90 * D) @ Rx(180 * D) @ Tr(-4, -2, 0)      # post-multiplied in time order
    r = ok(cli("chain 'rot(o,90)' 'rot(n,180)' 'moving:trans(-4,-2,0)' --apply 4,2,6 --json"))
    assert np.allclose(r["value"], (T @ H([4, 2, 6]))[:3]) and np.allclose(r["value"], [-6, 0, 0])
    typo = ok(cli("chain 'rot(o,90)' 'rot(n,180)' 'moving:trans(-4,-2,0)' --apply 6,2,4 --json"))["value"]
    assert np.allclose(typo, [-4, 0, -2])                 # the printed (2.72) vector gives this
    same = ok(cli("chain 'rot(o,90)' 'rot(n,180)' 'trans(-4,-2,0)' --default moving --apply 4,2,6 --json"))
    assert np.allclose(same["value"], r["value"])


def test_example_2_10_mixed_sequence(cli):
    T = Tr(5, 0, 0) @ Ry(np.pi) @ Rz(-np.pi / 2) @ Tr(0, 0, 5)
    line = "chain 'rot(y,pi)' 'rot(a,-pi/2)' 'trans(5,0,0)' 'moving:trans(0,0,5)'"
    r = ok(cli(line + " --json"))
    assert np.allclose(r["value"], T)
    assert r["meta"]["product"] == "Trans(5,0,0)·R(y,180°)·R(a,-90°)·Trans(0,0,5)"
    p = ok(cli(line + " --apply -3,5,-5 --steps --json"))
    assert np.allclose(p["value"], (T @ H([-3, 5, -5]))[:3]) and np.allclose(p["value"], [0, 3, 0])
    # the intermediate product the book misprints in (2.75): (3,3) is −1
    inter = p["steps"][2]["value"]
    assert np.allclose(inter, Tr(5, 0, 0) @ Ry(np.pi) @ Rz(-np.pi / 2)) and inter[2][2] == pytest.approx(-1)
    assert np.allclose((Tr(5, 0, 0) @ Ry(np.pi))[2, 2], -1)


def test_one_argument_with_several_steps(cli):
    a = ok(cli("chain 'rot(z,90) trans(4,-3,7) rot(y,90)' --apply 7,3,2 --json"))["value"]
    b = ok(cli("chain 'rot(z,90)' 'trans(4,-3,7)' 'rot(y,90)' --apply 7,3,2 --json"))["value"]
    assert np.allclose(a, b) and np.allclose(a, (Ry(90 * D) @ Tr(4, -3, 7) @ Rz(90 * D) @ H([7, 3, 2]))[:3])


def test_vector_axis_and_point_steps(cli):
    k = np.array([1, 1, 0]) / np.sqrt(2)
    r = ok(cli("chain 'rot([1,1,0],30)' --json"))
    from robocalc.core.transforms import matrix_from_axis_angle
    assert np.allclose(np.array(r["value"])[:3, :3], matrix_from_axis_angle(k, 30 * D))
    r = ok(cli("rot z 90 --point 1,0,0 --json"))
    assert np.allclose(r["value"], Tr(1, 0, 0) @ Rz(90 * D) @ Tr(-1, 0, 0))
    r = cli("rot 1,1,1 120")
    assert r.code == 0 and "normalised" in r.out


# ---------------------------------------------------------------- 2.11–2.13 inverses, chains

def test_example_2_11_inverse_of_rotation(cli):
    r = ok(cli("inverse 'rot(x,30)' --json"))
    assert np.allclose(r["value"], np.linalg.inv(Rx(30 * D))) and np.allclose(r["value"], Rx(-30 * D))
    ex = ok(cli("chain 'rot(x,30)' --inverse --exact --json"))
    assert ex["exact"][1] == ["0", "sqrt(3)/2", "1/2", "0"]


def test_example_2_12_inverse_of_transform(cli):
    T = np.array([[1, 0, 0, 4], [0, 0.707, -0.707, 5], [0, 0.707, 0.707, 7], [0, 0, 0, 1]])
    r = ok(cli("inverse '[1 0 0 4; 0 0.707 -0.707 5; 0 0.707 0.707 7; 0 0 0 1]' --steps --json"))
    R, p = T[:3, :3], T[:3, 3]
    expect = np.eye(4)
    expect[:3, :3], expect[:3, 3] = R.T, -R.T @ p                    # (2.83)
    assert np.allclose(r["value"], expect)
    assert np.round(np.array(r["value"])[:3, 3], 1).tolist() == [-4, -8.5, -1.4]
    assert any("rounded" in n for n in r["notes"])                 # 0.707 is not exact: noted
    assert len(r["steps"]) == 3


def test_example_2_13_chain_equation(cli):
    T0P = "[0 1 0 5; -1 0 0 1; 0 0 1 0; 0 0 0 1]"
    TPK = "[0 1 0 -4; -1 0 0 0; 0 0 1 0; 0 0 0 1]"
    r = ok(cli(f"frame solve 'T0H * THK = T0P * TPK' --let THK='rot(z,-90)' --let T0P='{T0P}' "
               f"--let TPK='{TPK}' --json"))
    a, b = np.array(eval_m(T0P)), np.array(eval_m(TPK))
    expect = a @ b @ np.linalg.inv(Rz(-90 * D))
    assert np.allclose(r["value"], expect)
    assert np.allclose(expect, [[0, 1, 0, 5], [-1, 0, 0, 5], [0, 0, 1, 0], [0, 0, 0, 1]])
    r2 = ok(cli(f"frame solve 'T0P = T0H * THK * inv(TPK)' --let THK='rot(z,-90)' --let T0P='{T0P}' "
                f"--let TPK='{TPK}' --json"))
    assert np.allclose(r2["value"], expect)


def eval_m(text):
    from robocalc.parsing import parse_matrix
    return parse_matrix(text)


# ---------------------------------------------------------------- 2.14–2.16 position kinematics

def test_example_2_14_cartesian(cli):
    assert np.allclose(ok(cli("coords cartesian 4 8 5 --json"))["value"], Tr(4, 8, 5))
    (s,) = ok(cli("coords cartesian --inverse 4,8,5 --json"))["value"]
    assert [s["value"][k]["value"] for k in ("px", "py", "pz")] == [4, 8, 5]


def test_example_2_15_cylindrical(cli):
    r = ok(cli("coords cylindrical --inverse 4,8,5 --json"))
    (s,) = r["value"]
    v = s["value"]
    assert v["r"]["value"] == pytest.approx(np.hypot(4, 8)) and round(v["r"]["value"], 2) == 8.94  # book: 8.93
    assert v["alpha"]["value"] == pytest.approx(np.degrees(np.arctan2(8, 4)))
    assert v["l"]["value"] == 5
    assert any("243.4349" in n and "rejected" in n for n in r["notes"])
    # the un-rotated matrix (2.101) as input, and forward back to p
    r2 = ok(cli("coords cylindrical --inverse '[1 0 0 4; 0 1 0 8; 0 0 1 5; 0 0 0 1]' --json"))
    assert r2["value"][0]["value"]["r"]["value"] == pytest.approx(np.sqrt(80))
    f = ok(cli(f"coords cylindrical {float(np.sqrt(80))!r} {float(np.degrees(np.arctan2(8, 4)))!r} 5 --json"))
    assert np.allclose(np.array(f["value"])[:3, 3], [4, 8, 5])
    ex = ok(cli("coords cylindrical --inverse 4,8,5 --exact --json"))
    assert ex["value"][0]["value"]["r"]["exact"] == "4*sqrt(5)"


def test_example_2_16_spherical_two_branches(cli):
    r = ok(cli("coords spherical --inverse 4,8,5 --json"))
    assert len(r["value"]) == 2
    got = [[b["value"][k]["value"] for k in ("r", "beta", "gamma")] for b in r["value"]]
    rr, rho = np.sqrt(105), np.hypot(4, 8)
    assert np.allclose(got[0], [rr, np.degrees(np.arctan2(rho, 5)), np.degrees(np.arctan2(8, 4))])
    assert np.allclose(got[1], [rr, -np.degrees(np.arctan2(rho, 5)), np.degrees(np.arctan2(8, 4)) + 180])
    for r_, b, g in got:                   # both reach P: T_sph = R(z,γ)R(y,β)Trans(0,0,r) (2.103)
        assert np.allclose((Rz(g * D) @ Ry(b * D) @ Tr(0, 0, r_))[:3, 3], [4, 8, 5])
    u = ok(cli(f"coords spherical {got[1][0]!r} {got[1][1]!r} {got[1][2]!r} --unrotated --json"))
    assert np.allclose(u["value"], Tr(4, 8, 5))                       # (2.104)


def test_anthropomorphic_round_trip(cli):
    f = ok(cli("coords anthropomorphic 30 45 -60 --a2 2 --a3 1.5 --json"))
    p = np.array(f["value"])[:3, 3]
    r = ok(cli(f"coords anthropomorphic --inverse {float(p[0])!r},{float(p[1])!r},{float(p[2])!r} --a2 2 --a3 1.5 --json"))
    sols = [[b["value"][k]["value"] for k in ("theta1", "theta2", "theta3")] for b in r["value"]]
    assert len(sols) == 4 and any(np.allclose(s, [30, 45, -60]) for s in sols)
    out = cli("coords anthropomorphic --inverse 9,0,0 --a2 2 --a3 1.5")
    assert out.code == 4 and "reach" in out.err


def test_pose_example_2_20_shape(cli):
    # T = T_cyl(5, 32°, 6)·R_ZXY(−47°, 10°, 78.76°) reproduces the matrix printed in Ex. 2.20
    r = ok(cli("pose cylindrical 5 32 6 --orient 'rot(a,-47) rot(n,10) rot(o,78.76)' --json"))
    T = Tr(0, 0, 6) @ Rz(32 * D) @ Tr(5, 0, 0) @ Rz(-47 * D) @ Rx(10 * D) @ Ry(78.76 * D)
    assert np.allclose(r["value"], T)
    assert np.allclose(np.array(r["value"])[:3, 3], [4.24, 2.65, 6], atol=0.01)
    d = ok(cli("pose spherical --decompose '" + str(T.tolist()) + "' --json"))
    for b in d["value"]:
        v = b["value"]
        Tp = Rz(v["gamma"]["value"] * D) @ Ry(v["beta"]["value"] * D) @ Tr(0, 0, v["r"]["value"])
        Ro = np.eye(4)
        Ro[:3, :3] = v["orientation"]["value"]
        assert np.allclose(Tp @ Ro, T)


# ---------------------------------------------------------------- errors, options

def test_not_a_rotation_exits_3_naming_error_and_det(cli):
    r = cli("axis-angle '[1 0 0; 0 2 0; 0 0 1]'")
    assert r.code == 3 and "orthonormality error" in r.err and "det" in r.err
    assert r.err.count("\n") == 1
    r = cli("inverse '[1 0 0 1; 0 0.9 0 0; 0 0 1 0; 0 0 0 1]'")
    assert r.code == 3 and "det = 0.9" in r.err


def test_force_goes_on_with_the_nearest_rotation(cli):
    r = cli("axis-angle '[0.9 0 0; 0 1 0; 0 0 1]' --force --json")
    assert r.code == 0
    j = r.json
    assert any("--force" in n for n in j["notes"])
    r = cli("inverse '[1 0 0 1; 0 0.9 0 0; 0 0 1 0; 0 0 0 1]' --force --json")
    assert r.code == 0 and np.allclose(r.json["value"], Tr(-1, 0, 0))


@pytest.mark.parametrize("line", [
    "trans 1 2", "rot w 30", "rot z abc", "chain 'rot(z,90'", "chain 'spin(z,90)'", "chain 'fixed:rot(n,30)'",
    "apply '[1 0; 0 1]' 1,2,3", "frame complete '[? 0; 1 ?; 0]'", "frame solve 'A*X = B'",
    "frame solve 'A*X' --let A=I", "coords cylindrical 1 2", "point 1,2", "chain 'rot(z,90)' --default sideways",
])
def test_malformed_input_is_exit_2_one_line(cli, line):
    r = cli(line)
    assert r.code == 2, (line, r.code, r.err)
    assert r.err.count("\n") == 1 and "Traceback" not in r.err


def test_negative_numbers_are_values_not_options(cli):
    assert np.allclose(ok(cli("trans -4 -2 0 --json"))["value"], Tr(-4, -2, 0))
    assert np.allclose(ok(cli("apply I -3,5,-5 --json"))["value"], [-3, 5, -5])
    assert np.allclose(ok(cli("rot z -90 --json"))["value"], Rz(-90 * D))


def test_rad_and_units(cli):
    assert np.allclose(ok(cli("rot z 0.5 --rad --json"))["value"], Rz(0.5))
    assert np.allclose(ok(cli("rot z 0.5rad --json"))["value"], Rz(0.5))
    a = ok(cli("axis-angle '[0 -1 0; 1 0 0; 0 0 1]' --rad --json"))
    assert a["value"][0]["value"]["angle"] == pytest.approx(np.pi / 2) and a["value"][0]["unit"] == "rad"


def test_macedonian_labels(cli):
    r = cli("--lang mk coords spherical --inverse 4,8,5")
    assert r.code == 0 and "сферни координати" in r.out
    r = cli("frame complete '[? 0 ? 7; 1/2 ? ? 4; ? 1 0 9; 0 0 0 1]' --lang mk")
    assert "левоориентиран" in r.out


def test_stdin_and_json_round_trip(cli):
    m = cli("rot x 30 --json").out
    r = ok(cli("inverse - --json", stdin=m))
    assert np.allclose(r["value"], Rx(-30 * D))


def test_frame_check_report(cli):
    r = cli("frame check '[0 0 -1 5; 1 0 0 3; 0 -1 0 6; 0 0 0 1]' --json")
    assert r.code == 0 and r.json["meta"]["valid"]
    r = cli("frame check '[1 0 0 0; 0 2 0 0; 0 0 1 0; 0 0 0 1]'")
    assert r.code == 3 and "not a valid frame" in r.err


# ---------------------------------------------------------------- the documented commands run

def _doc_commands(path):
    import pathlib
    import re
    text = (pathlib.Path(__file__).resolve().parents[2] / path).read_text(encoding="utf-8")
    return [c[len("robocalc "):] for c in re.findall(r"`(robocalc [^`]*)`", text) if "..." not in c]


@pytest.mark.parametrize("line", _doc_commands("docs/commands/ch2a.md"))
def test_commands_doc_examples_run(cli, line):
    r = cli(line)
    assert r.code == 0, (line, r.err)


def test_pose_with_angles_examples_2_17_and_2_20(cli):
    # Ex. 2.20: T = T_cyl(r, α, l)·R_ZXY(θ1, θ2, θ3) about moving axes; decompose the printed matrix
    M = "[0.233 0.255 0.939 4.24; 0.113 0.951 -0.287 2.65; -0.966 0.173 0.192 6; 0 0 0 1]"
    T = np.array(eval_m(M))
    d = ok(cli(f"pose cylindrical --decompose '{M}' --seq zxy --json"))
    assert len(d["value"]) == 2
    for b in d["value"]:
        v = b["value"]
        t1, t2, t3 = np.array(v["angles"]["value"]) * D
        Tb = (Tr(0, 0, v["l"]["value"]) @ Rz(v["alpha"]["value"] * D) @ Tr(v["r"]["value"], 0, 0)
              @ Rz(t1) @ Rx(t2) @ Ry(t3))
        assert np.allclose(Tb, T, atol=3e-3)              # the printed entries are rounded
    assert any(abs(b["value"]["angles"]["value"][1] - 170.04) < 0.01 for b in d["value"])
    # forward with the same angles
    f = ok(cli("pose cylindrical 5 32 6 --seq zxy --angles -47,10,78.76 --json"))
    assert np.allclose(f["value"], T, atol=3e-3)
    # Ex. 2.17: Cartesian-Euler, ZYZ: branch 2 has θ = −45°, not the book's 225°
    M17 = "[-0.1268 -0.78 0.6124 4; 0.9268 0.1268 0.3535 8; -0.3535 0.6124 0.7071 5; 0 0 0 1]"
    e = ok(cli(f"pose cartesian --decompose '{M17}' --seq zyz --json"))
    thetas = sorted(round(b["value"]["angles"]["value"][1]) for b in e["value"])
    assert thetas == [-45, 45]


def test_axis_angle_to_matrix(cli):
    th = float(np.degrees(np.arccos(0.28)))
    r = ok(cli(f"axis-angle --to-matrix 1,-2,-2 {th!r} --json"))
    assert np.allclose(r["value"], [[0.36, 0.48, -0.8], [-0.8, 0.6, 0], [0.48, 0.64, 0.6]])
    assert cli("axis-angle 1,1,1 30").code == 2


# ---------------------------------------------------------------- regressions: input spellings

def test_sqrt_sign_in_a_space_separated_matrix(cli):
    # '[1 0 0; 0 √3/2 -1/2 ...]' is how the book prints R(x,30°) (Ex. 2.11); it was a parse error
    T = "[1 0 0 0; 0 √3/2 -1/2 0; 0 1/2 √3/2 0; 0 0 0 1]"
    v = ok(cli(f"inverse '{T}' --json"))["value"]
    assert np.allclose(v, rotx(-30 * D))
    r = ok(cli(f"inverse '{T}' --exact --json"))
    assert r["exact"][1][1:3] == ["sqrt(3)/2", "1/2"]
    v = ok(cli("euler '[1 0 0; 0 √3/2 −√3/2; 0 1/2 √3/2]' --force --json"))
    assert v["value"]



def test_identity_is_read_wherever_a_matrix_is(cli):
    assert np.allclose(ok(cli("inverse I --json"))["value"], np.eye(4))
    assert ok(cli("inverse I --exact --json"))["exact"][0] == ["1", "0", "0", "0"]
    assert ok(cli("frame check I --json"))["meta"]["valid"]
    sols = ok(cli("axis-angle I --exact --json"))["value"]
    assert len(sols) == 1 and sols[0]["meta"]["family"]



def test_a_product_with_dots_is_the_matrix_product_in_written_order(cli):
    # the book's product for Ex. 2.10, copied as printed: Trans(5,0,0)·R(y,180°)·R(a,−90°)·Trans(0,0,5)
    T = trans(5, 0, 0) @ roty(math.pi) @ rotz(-math.pi / 2) @ trans(0, 0, 5)
    r = ok(cli("chain 'Trans(5,0,0)·R(y,180°)·R(a,−90°)·Trans(0,0,5)' --json"))
    assert np.allclose(r["value"], T)
    p = ok(cli("chain 'Trans(5,0,0)·R(y,180°)·R(a,−90°)·Trans(0,0,5)' --apply -3,5,-5 --json"))["value"]
    assert np.allclose(p, (T @ [-3, 5, -5, 1])[:3])                    # (0, 3, 0)
    # Ex. 2.7 written as the book's product; '*' works too; and as a --let / inverse value
    T7 = roty(math.pi / 2) @ rotx(math.pi) @ trans(-4, -2, 0)
    p = ok(cli("chain 'rot(y,90)*rot(x,180)*trans(-4,-2,0)' --apply 4,2,6 --json"))["value"]
    assert np.allclose(p, (T7 @ [4, 2, 6, 1])[:3])                     # (−6, 0, 0)
    v = ok(cli("inverse 'rot(x,30)·trans(1,2,3)' --json"))["value"]
    assert np.allclose(v, np.linalg.inv(rotx(30 * D) @ trans(1, 2, 3)))
    # steps in time order are unchanged
    v = ok(cli("chain 'rot(z,90) trans(4,-3,7)' --json"))["value"]
    assert np.allclose(v, trans(4, -3, 7) @ rotz(math.pi / 2))



def test_a_product_mixed_with_time_order_steps_is_refused(cli):
    r = cli("chain 'rot(y,90)·rot(x,180) trans(1,2,3)'")
    assert r.code == 2 and "product" in r.err



# ---------------------------------------------------------------- regressions: --exact

def test_exact_inverse_of_piped_json_recognises_surds(cli):
    js = cli("rot x 30 --json").out
    r = ok(cli("inverse - --exact --json", stdin=js))
    assert r["exact"][1][1:3] == ["sqrt(3)/2", "1/2"]
    js3 = cli("rot x 30 --3x3 --json").out
    r = ok(cli("inverse - --exact --json", stdin=js3))
    assert r["exact"][2][1:] == ["-1/2", "sqrt(3)/2"]



def test_axis_angle_exact_is_shown_in_text_and_at_180(cli):
    # Ex. 2.6: k = (1/3, −2/3, −2/3), cos θ = 7/25
    r = cli("axis-angle '[0.36 0.48 -0.8; -0.8 0.6 0; 0.48 0.64 0.6]' --exact")
    assert r.code == 0 and "k = [1/3, -2/3, -2/3]" in r.out and "acos(7/25)" in r.out
    # θ = 180° about (0, 1, 1)/√2
    k = np.array([0, 1, 1]) / math.sqrt(2)
    R = 2 * np.outer(k, k) - np.eye(3)
    assert np.allclose(R, [[-1, 0, 0], [0, 0, 1], [0, 1, 0]])
    r = ok(cli("axis-angle '[-1 0 0; 0 0 1; 0 1 0]' --exact --json"))
    ex = [s["exact"] for s in r["value"]]
    assert ex[0] == [["0", "sqrt(2)/2", "sqrt(2)/2"], "pi"]
    assert ex[1] == [["0", "-sqrt(2)/2", "-sqrt(2)/2"], "pi"]
    assert "√2/2" in cli("axis-angle '[-1 0 0; 0 0 1; 0 1 0]' --exact").out



def test_exact_angles_are_radian_expressions_shown_after_the_degrees(cli):
    # Ex. 2.16: γ = atan(2), β = atan(√80/5); read back, an expression with atan/pi is radians
    r = ok(cli("coords spherical --inverse 4,8,5 --exact --json"))
    g = r["value"][0]["value"]["gamma"]
    assert g["exact"] == "atan(2)" and math.isclose(g["value"], math.degrees(math.atan(2)))
    assert r["value"][1]["value"]["gamma"]["exact"] == "atan(2) + pi"
    out = cli("coords spherical --inverse 4,8,5 --exact").out
    assert "γ = 63.4349° (atan(2))" in out
    out = cli("euler '[sqrt(3)/2 -1/2 0; 1/2 sqrt(3)/2 0; 0 0 1]' --exact").out
    assert "ψ = 30° (π/6)" in out and "pi/6" not in out
    sols = ok(cli("axis-angle '[0.36 0.48 -0.8; -0.8 0.6 0; 0.48 0.64 0.6]' --exact --json"))["value"]
    assert sols[0]["exact"][1] == "acos(7/25)"
    assert math.isclose(math.cos(math.radians(sols[0]["value"]["angle"])), 7 / 25)



# ---------------------------------------------------------------- regressions: output and --lang mk

def test_cylindrical_negative_r_branch_is_listed_not_rejected(cli):
    r = ok(cli("coords cylindrical --inverse 4,8,5 --negative-r --json"))
    assert len(r["value"]) == 2 and not any("rejected" in n for n in r["notes"])
    neg = r["value"][1]["value"]
    a = math.radians(neg["alpha"]["value"])
    assert np.allclose([neg["r"]["value"] * math.cos(a), neg["r"]["value"] * math.sin(a)], [4, 8])
    assert any("rejected" in n for n in ok(cli("coords cylindrical --inverse 4,8,5 --json"))["notes"])



# ---------------------------------------------------------------- regressions: frame complete (Ex. 2.3)

def test_frame_complete_with_the_books_rounded_entries(cli):
    # 0.866 for √3/2: (2.20) holds only to the rounding, the completion is still found
    r = ok(cli("frame complete '[0.866 0 ? 7; 0.5 ? ? 4; ? 1 0 9; 0 0 0 1]' --json"))
    assert len(r["value"]) == 1 and any("rounded" in n for n in r["notes"])
    M = np.array(r["value"][0]["value"])
    n = np.array([0.866, 0.5, 0.0])
    o = np.array([0.0, 0.0, 1.0])
    assert np.allclose(M[:3, 0], n) and np.allclose(M[:3, 1], o)
    assert np.allclose(M[:3, 2], np.cross(n, o), atol=1e-3)          # a = n × o, right-handed
    r = ok(cli("frame complete '[0.707 ? 0; 0.707 ? 0; 0 ? 1]' --json"))
    assert np.allclose(r["value"][0]["value"], [[0.707, -0.707, 0], [0.707, 0.707, 0], [0, 0, 1]], atol=1e-3)
    # the book's exact data still gives the 2 right-handed frames without a note
    r = ok(cli("frame complete '[? 0 ? 7; 1/2 ? ? 4; ? 1 0 9; 0 0 0 1]' --json"))
    assert len(r["value"]) == 2 and not r["notes"][:-1]



def test_frame_complete_entry_outside_unit_range_is_no_solution(cli):
    r = cli("frame complete '[2 ? ?; ? ? ?; ? ? ?]'")
    assert r.code == 4 and "[−1, 1]" in r.err



def test_w_with_a_homogeneous_point_is_refused(cli):
    assert cli("apply 'trans(1,2,3)' 2,2,2,2 --w 5").code == 2
    assert cli("chain 'trans(1,2,3)' --apply 2,2,2,2 --w 5").code == 2
    assert np.allclose(ok(cli("apply 'trans(1,2,3)' 2,2,2,2 --json"))["value"], [2, 3, 4])



# ---------------------------------------------------------------- regressions: coords anthropomorphic

def _arm(t, a2, a3, d1=0.0):
    """Position of the 3R arm from its D-H rows (θ1, d1, 0, 90°), (θ2, 0, a2, 0), (θ3, 0, a3, 0)."""
    A1 = rotz(t[0]) @ trans(0, 0, d1) @ rotx(math.pi / 2)
    return (A1 @ rotz(t[1]) @ trans(a2, 0, 0) @ rotz(t[2]) @ trans(a3, 0, 0))[:3, 3]



def _branches(r):
    return [[s["value"][k]["value"] * D for k in ("theta1", "theta2", "theta3")] for s in r["value"]]



def test_anthropomorphic_straight_or_folded_elbow_is_one_branch_per_shoulder(cli):
    # folded elbow (θ3 = 180°) listed θ3 = 180° and −180° as two "elbows": 4 branches for 2
    for p, n_elbow in (("1,0,0", "folded"), ("3,0,0", "stretched")):
        r = ok(cli(f"coords anthropomorphic --inverse {p} --a2 2 --a3 1 --json"))
        bs = _branches(r)
        assert len(bs) == 2 and all(n_elbow in s["title"] for s in r["value"])
        for t in bs:
            assert np.allclose(_arm(t, 2, 1), [float(x) for x in p.split(",")], atol=1e-9)
    out = cli("coords anthropomorphic --inverse 1,0,0 --a2 2 --a3 1 --lang mk").out
    assert "лактот свиткан" in out and "elbow" not in out
    # a general point still has 4 branches
    t0 = [0.3, 0.4, -0.7]
    p = _arm(t0, 2, 1.5, 0.5)
    r = ok(cli(["coords", "anthropomorphic", "--inverse", ",".join(repr(float(x)) for x in p), "--a2", "2", "--a3", "1.5",
                "--d1", "0.5", "--json"]))
    assert len(_branches(r)) == 4
    assert all(np.allclose(_arm(t, 2, 1.5, 0.5), p, atol=1e-9) for t in _branches(r))



def test_anthropomorphic_wrist_at_the_shoulder_is_a_family(cli):
    # a2 = a3 and p at the shoulder: θ3 = 180°, θ1 and θ2 free (θ2 came out ±90° from rounding noise)
    r = ok(cli("coords anthropomorphic --inverse 0,0,0 --a2 1 --a3 1 --json"))
    assert len(r["value"]) == 1
    b = r["value"][0]
    assert b["meta"]["free"] == ["theta1", "theta2"] and b["value"]["theta3"]["value"] == 180
    for t1, t2 in ((0.3, -1.0), (2.0, 0.5)):
        assert np.allclose(_arm([t1, t2, math.pi], 1, 1), 0, atol=1e-12)
    assert cli("coords anthropomorphic --inverse 0,0,0 --a2 2 --a3 1").code == 4



# ---------------------------------------------------------------- regressions: huge inputs

def test_overflow_is_an_error_not_nan(cli):
    # w·p = 1e308·3 overflows: was printed as x = nan, exit 0
    for line in ("point 1,2,3 --w 1e308", "chain 'trans(1e308,0,0)' 'trans(1e308,0,0)'",
                 "quat mul 1e200,0,0,0 1e200,0,0,0"):
        r = cli(line)
        assert r.code == 6 and "overflow" in r.err and "nan" not in r.out, line



def test_huge_but_representable_values_are_computed(cli):
    r = ok(cli("coords spherical --inverse 1e308,1e308,1e308 --json"))       # r = √3·1e308 < 1.8e308
    assert math.isclose(r["value"][0]["value"]["r"]["value"], math.sqrt(3) * 1e308)
    v = ok(cli("point 1e308,1e308,1e308 --unit --json"))["value"]
    assert np.allclose(v, [1 / math.sqrt(3)] * 3 + [0])             # was (0, 0, 0)
    assert math.isclose(ok(cli("quat norm 1e200,1e200,0,0 --json"))["value"], math.sqrt(2) * 1e200)
    assert np.allclose(ok(cli("quat normalize 1e200,1e200,0,0 --json"))["value"], [2 ** -0.5, 2 ** -0.5, 0, 0])
    assert np.allclose(ok(cli("quat rotate 1e300,1e300,0,0 0,1,0 --json"))["value"], [0, 0, 1])   # Rx(90°)



def test_anthropomorphic_with_huge_links_is_a_limit_not_an_internal_error(cli):
    # was exit 70 (OverflowError in the --steps formula after a nan cos θ3)
    r = cli("coords anthropomorphic --inverse -0.172,0.145,1.285 --a2 180 --a3 1e308 --d1 90 --steps")
    assert r.code == 6 and "overflow" in r.err



# ---------------------------------------------------------------- regressions: spellings, JSON unknowns, 4-entry points, stdin

def test_macedonian_spelling_of_handedness_and_post_multiplication(cli):
    out = cli("frame complete '[? 0 ? 7; 1/2 ? ? 4; ? 1 0 9; 0 0 0 1]' --lang mk").out
    assert "десноориентиран" in out and "деснооо" not in out          # was "деснооориентиран"
    out = cli("chain 'rot(a,30)' --steps --lang mk").out
    assert "множење оддесно" in out                                   # the book's term (§2.5)



def test_frame_complete_reads_json_with_quoted_unknowns(cli):
    # JSON needs "?" in quotes; was "unexpected character '\"'"
    r = ok(cli('''frame complete '[["?",0,"?",7],["1/2","?","?",4],["?",1,0,9],[0,0,0,1]]' --json'''))
    s3 = math.sqrt(3) / 2
    assert np.allclose(r["value"][0]["value"], [[s3, 0, 0.5, 7], [0.5, 0, -s3, 4], [0, 1, 0, 9], [0, 0, 0, 1]])



def test_point_of_four_entries_is_dehomogenised(cli):
    # (2.6): [12 18 21 3] is the point (4, 6, 7) of Ex. 2.1; the JSON of `point --w 3` reads back
    assert np.allclose(ok(cli("point 12,18,21,3 --json"))["value"], [4, 6, 7])
    js = cli("point 4,6,7 --w 3 --json").out
    assert np.allclose(ok(cli("point - --json", stdin=js))["value"], [4, 6, 7])
    assert ok(cli("point 1,2,3,7 --exact --json"))["exact"] == ["1/7", "2/7", "3/7"]
    r = ok(cli("point 4,6,7,0 --json"))
    assert r["kind"] == "vector" and r["value"] == [4, 6, 7]
    assert cli("point 4,6,7,3 --w 2").code == 2
    assert cli("point 1,2").code == 2 and "needs 3 values" in cli("point 1,2").err



def test_exact_inverse_coordinates_from_stdin(cli):
    r = ok(cli("coords cylindrical --inverse - --exact --json", stdin="4,8,5"))
    assert r["value"][0]["value"]["r"]["exact"] == "4*sqrt(5)"               # √80



def test_chain_apply_from_stdin_with_exact(cli):
    r = ok(cli("chain 'rot(z,30)' --apply - --exact --json", stdin="2,0,0"))
    assert r["exact"][:2] == ["sqrt(3)", "1"]                                  # 2·(cos 30°, sin 30°)
