"""§2.7.2–2.7.3 through the command line, as a student types it: examples 2.17–2.21 against the correct
values (computed here from explicit products, not copied from the book), and the commands' contracts."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import reference as ref

from robocalc.core.euler import AXES, SEQUENCES

EX_2_17 = "[-0.1268 -0.78 0.6124 4; 0.9268 0.1268 0.3535 8; -0.3535 0.6124 0.7071 5; 0 0 0 1]"
EX_2_20 = "[0.233 0.255 0.939 4.24; 0.113 0.951 -0.287 2.65; -0.966 0.173 0.192 6; 0 0 0 1]"


def Rx(d):
    c, s = math.cos(math.radians(d)), math.sin(math.radians(d))
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def Ry(d):
    c, s = math.cos(math.radians(d)), math.sin(math.radians(d))
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def Rz(d):
    c, s = math.cos(math.radians(d)), math.sin(math.radians(d))
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


ROT = {"x": Rx, "y": Ry, "z": Rz}


def product(angles_deg, seq, axes="moving"):
    M = [ROT[seq[n]](angles_deg[n]) for n in range(3)]
    return M[0] @ M[1] @ M[2] if axes == "moving" else M[2] @ M[1] @ M[0]


def matrix_of(text):
    rows = [[float(x) for x in r.split()] for r in text.strip("[]").split(";")]
    return np.array(rows)[:3, :3]


def branches(res):
    assert res.code == 0, res.err
    obj = res.json
    assert obj["kind"] == "solutions"
    for sol in obj["value"]:
        assert sol["kind"] == "angles" and sol["unit"] == "deg" and "title" in sol and "notes" in sol
    return [np.array(s["value"]) for s in obj["value"]], obj


def close_deg(a, b, tol):
    d = (np.asarray(a) - np.asarray(b) + 180) % 360 - 180
    return np.all(np.abs(d) <= tol)


# ---------------------------------------------------------------- Example 2.17 (ZYZ)

def test_example_2_17_both_branches(cli):
    R = matrix_of(EX_2_17)
    # the printed matrix is R_ZYZ(30°, 45°, 60°) rounded
    true1 = [30, 45, 60]
    assert np.abs(product(true1, "zyz") - R).max() < 1e-3
    # the mirrored branch (φ+180°, −θ, ψ+180°) is the same rotation: check by the explicit product
    true2 = [210, -45, 240]
    np.testing.assert_allclose(product(true2, "zyz"), product(true1, "zyz"), atol=1e-12)

    (b1, b2), obj = branches(cli(f"euler '{EX_2_17}' --json"))
    assert close_deg(b1, true1, 0.02) and close_deg(b2, true2, 0.02)
    assert b2[1] == pytest.approx(-45, abs=0.02)          # not the book's 225°
    for b in (b1, b2):
        assert np.abs(product(b, "zyz") - R).max() < 1e-3
    # the book's second triple (210°, 225°, 240°) is a different orientation
    assert np.abs(product([210, 225, 240], "zyz") - R).max() > 1
    assert any("4x4" in n for n in obj["notes"])          # rotation part of the transform, said so


def test_example_2_17_steps_show_book_formulas(cli):
    res = cli(f"euler '{EX_2_17}' --json --steps")
    steps = res.json["steps"]
    assert len(steps) == 2 and all(s["kind"] == "table" for s in steps)
    rows = steps[0]["value"]
    assert rows[0]["formula"] == "atan2(a_y, a_x)"
    assert rows[0]["y"] == pytest.approx(0.3535) and rows[0]["x"] == pytest.approx(0.6124)
    assert rows[0]["value"] == pytest.approx(30, abs=0.01)
    assert steps[1]["value"][0]["formula"] == "atan2(−a_y, −a_x)"


# ---------------------------------------------------------------- Example 2.18 (ZXZ)

def test_example_2_18_forward_element_21(cli):
    f, t, p = 30, 45, 60
    res = cli(f"convert zxz matrix {f},{t},{p} --json")
    assert res.code == 0, res.err
    M = np.array(res.json["value"])
    F, T, P = (math.radians(x) for x in (f, t, p))
    correct = math.sin(F) * math.cos(P) + math.cos(F) * math.cos(T) * math.sin(P)
    printed = math.sin(F) * math.sin(P) + math.cos(F) * math.cos(T) * math.sin(P)   # the book's (2.115)
    assert M[1, 0] == pytest.approx(correct) and abs(M[1, 0] - printed) > 0.1
    np.testing.assert_allclose(M, product([f, t, p], "zxz"), atol=1e-12)


def test_example_2_18_inverse_and_both_singularities(cli):
    R = product([30, 45, 60], "zxz")
    txt = json.dumps(R.tolist())
    (b1, b2), _ = branches(cli(["euler", txt, "--seq", "zxz", "--json"]))
    assert close_deg(b1, [30, 45, 60], 1e-9) and close_deg(b2, [-150, -45, -120], 1e-9)
    # θ = 0: only φ + ψ; θ = 180°: only φ − ψ (the book names only θ = 0)
    for theta, combo, value in ((0, "φ + ψ", 65), (180, "φ − ψ", -15)):
        R = product([20, theta, 45 if theta == 0 else 35], "zxz")
        (b,), obj = branches(cli(["angles", json.dumps(R.tolist()), "--seq", "zxz", "--json"]))
        sol = obj["value"][0]
        assert sol["meta"]["combination"]["angles"] == combo
        assert sol["meta"]["combination"]["value"] == pytest.approx(value)
        assert sol["meta"]["free"] == [0] and b[0] == 0
        assert "only the" in sol["notes"][0]
        np.testing.assert_allclose(product(b, "zxz"), R, atol=1e-9)


# ---------------------------------------------------------------- Example 2.19 (RPY)

def test_example_2_19_rpy(cli):
    R = matrix_of(EX_2_17)
    R0 = product([30, 45, 60], "zyz")        # the rotation the printed matrix rounds
    # RPY of R0, solved here from Rz(φ)Ry(ϑ)Rx(η) element by element
    yaw = math.degrees(math.atan2(R0[1, 0], R0[0, 0]))
    pitch = math.degrees(math.asin(-R0[2, 0]))
    roll = math.degrees(math.atan2(R0[2, 1], R0[2, 2]))
    np.testing.assert_allclose(product([yaw, pitch, roll], "zyx"), R0, atol=1e-12)
    (b1, b2), obj = branches(cli(f"rpy '{EX_2_17}' --json"))
    assert close_deg(b1, [yaw, pitch, roll], 0.02)
    assert close_deg(b2, [yaw + 180, 180 - pitch, roll + 180], 0.02)
    assert obj["value"][0]["labels"] == ["φ (yaw)", "ϑ (pitch)", "η (roll)"]
    for b in (b1, b2):
        assert np.abs(product(b, "zyx") - R).max() < 1e-3
    # every printed triple of the book fails to reproduce the matrix
    for book in ([-36.2, -28.6, 60], [143.8, 151.4, 240]):
        assert np.abs(product(book, "zyx") - R).max() > 1


# ---------------------------------------------------------------- Example 2.20 (ZXY Tait-Bryan)

def test_example_2_20_zxy_both_solutions(cli):
    R = matrix_of(EX_2_20)
    (b1, b2), _ = branches(cli(f"angles '{EX_2_20}' --seq zxy --json"))
    for b in (b1, b2):
        assert np.abs(product(b, "zxy") - R).max() < 2e-3
    # the second solution changes θ2 too: 180° − θ2
    assert b2[1] == pytest.approx(180 - b1[1], abs=1e-9)
    assert b2[1] == pytest.approx(170, abs=0.1) and b1[1] == pytest.approx(10, abs=0.1)
    # θ1 = θ1' − α with α from the position column (cylindrical arm)
    alpha = math.degrees(math.atan2(2.65, 4.24))
    assert b1[0] - alpha == pytest.approx(-47, abs=0.1)
    # the book's second solution (θ1' = 165°, θ2 unchanged 10°, θ3 = 258.76°) is wrong
    assert np.abs(product([165, 10, 258.76], "zxy") - R).max() > 1
    assert np.abs(product([165, 170, 258.76], "zxy") - R).max() < 2e-3


def test_example_2_20_gimbal(cli):
    # (2.139): θ2 = 90° keeps only θ1 + θ3; at θ2 = −90° only θ1 − θ3 (not in the book)
    for t2, combo, value in ((90, "θ1 + θ3", 50), (-90, "θ1 − θ3", -10)):
        R = product([20, t2, 30], "zxy")
        (b,), obj = branches(cli(["angles", json.dumps(R.tolist()), "--seq", "zxy", "--json"]))
        c = obj["value"][0]["meta"]["combination"]
        assert c["angles"] == combo and c["value"] == pytest.approx(value)
        np.testing.assert_allclose(product(b, "zxy"), R, atol=1e-9)


# ---------------------------------------------------------------- Example 2.21 (quaternion)

def test_example_2_21_rotate(cli):
    q = cli("quat from-axis-angle z 90 --json")
    assert q.code == 0, q.err
    np.testing.assert_allclose(q.json["value"], [math.sqrt(0.5), 0, 0, math.sqrt(0.5)])
    res = cli(["quat", "rotate", q.out.strip(), "1,0,0", "--json", "--steps"])
    assert res.code == 0, res.err
    np.testing.assert_allclose(res.json["value"], Rz(90) @ [1, 0, 0], atol=1e-15)
    # q·i·q* = j
    np.testing.assert_allclose(res.json["steps"][-1]["value"], [0, 0, 1, 0], atol=1e-15)


def test_example_2_21_exact(cli):
    res = cli("quat from-axis-angle z 90 --exact --json")
    assert res.json["exact"] == ["sqrt(2)/2", "0", "0", "sqrt(2)/2"]


# ---------------------------------------------------------------- the commands' contracts

@pytest.mark.parametrize("seq", SEQUENCES)
@pytest.mark.parametrize("axes", AXES)
def test_convert_and_back_all_24(cli, seq, axes):
    a = [25, -70, 140] if seq[0] != seq[2] else [25, 70, 140]
    m = cli(f"convert angles matrix {a[0]},{a[1]},{a[2]} --seq {seq} --axes {axes} --json")
    assert m.code == 0, m.err
    np.testing.assert_allclose(m.json["value"], product(a, seq, axes), atol=1e-12)
    sols, _ = branches(cli(["angles", m.out.strip(), "--seq", seq, "--axes", axes, "--json"]))
    assert len(sols) == 2 and any(close_deg(s, a, 1e-9) for s in sols)
    for s in sols:
        np.testing.assert_allclose(product(s, seq, axes), product(a, seq, axes), atol=1e-9)


def test_convert_between_kinds(cli):
    res = cli("convert rpy quat 90,0,0 --json")
    np.testing.assert_allclose(res.json["value"], [math.sqrt(0.5), 0, 0, math.sqrt(0.5)])
    res = cli("convert euler rpy 30,45,60 --json")
    sols, _ = branches(res)
    np.testing.assert_allclose(product(sols[0], "zyx"), product([30, 45, 60], "zyz"), atol=1e-12)
    res = cli("convert quat axis-angle 0,0,0,-1 --json")      # 180° about ∓z: both signs of the axis
    axes_ = sorted(tuple(np.round(s["value"]["axis"], 12)) for s in res.json["value"])
    assert axes_ == [(0, 0, -1), (0, 0, 1)] and all(abs(s["value"]["angle"]) == 180 for s in res.json["value"])
    res = cli("convert axis-angle matrix '[1,1,0], 60deg' --json")
    k = np.array([1, 1, 0]) / math.sqrt(2)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    Rr = np.eye(3) + math.sin(math.pi / 3) * K + (1 - math.cos(math.pi / 3)) * K @ K
    np.testing.assert_allclose(res.json["value"], Rr, atol=1e-12)
    res = cli("convert matrix quat '[-1 0 0; 0 -1 0; 0 0 1]' --json")
    np.testing.assert_allclose(res.json["value"], [0, 0, 0, 1], atol=1e-12)


def test_convert_exact_matrix(cli):
    res = cli("convert euler matrix 30,45,60 --exact --json")
    assert res.json["exact"][2][2] == "sqrt(2)/2"


def test_exact_angles_from_exact_matrix(cli):
    res = cli("euler '[sqrt(3)/2 -1/2 0; 1/2 sqrt(3)/2 0; 0 0 1]' --exact --json")
    assert res.json["value"][0]["exact"] == ["0", "0", "pi/6"]


def test_negative_first_angle_is_a_value(cli):
    res = cli("convert euler matrix -30,45,60 --json")
    assert res.code == 0, res.err
    np.testing.assert_allclose(res.json["value"], product([-30, 45, 60], "zyz"), atol=1e-12)


def test_rad_option(cli):
    res = cli("convert euler matrix 0.5,0.2,0.1 --rad --json")
    np.testing.assert_allclose(res.json["value"], product(np.degrees([0.5, 0.2, 0.1]), "zyz"), atol=1e-12)
    res2 = cli(["euler", json.dumps(res.json["value"]), "--rad", "--json"])
    assert res2.json["value"][0]["unit"] == "rad"
    np.testing.assert_allclose(res2.json["value"][0]["value"], [0.5, 0.2, 0.1], atol=1e-12)


def test_not_a_rotation_exit_3_and_force(cli):
    bad = "'[1 0.1 0; 0 1 0; 0 0 1]'"
    res = cli(f"euler {bad}")
    assert res.code == 3 and "det" in res.err and "orthonormality" in res.err
    res = cli(f"euler {bad} --force --json")
    assert res.code == 0 and any("nearest rotation" in n for n in res.json["notes"])
    # a reflection is not a rotation either
    assert cli("rpy '[1 0 0; 0 1 0; 0 0 -1]'").code == 3


def test_book_three_decimal_matrices_accepted(cli):
    res = cli(f"rpy '{EX_2_20}' --json")
    assert res.code == 0 and any("rounded" in n for n in res.json["notes"])


def test_bad_inputs(cli):
    assert cli("angles '[1 0 0; 0 1 0; 0 0 1]'").code == 2             # --seq missing
    assert cli("angles '[1 0 0; 0 1 0; 0 0 1]' --seq zzy").code == 2
    assert cli("angles '[1 0 0; 0 1 0; 0 0 1]' --seq zyz --axes sideways").code == 2
    assert cli("euler '[1 0; 0 1]'").code == 2
    assert cli("euler '[1 0 0; 0 1 0; 0 0 1]' --seq zyx").code == 2      # Tait-Bryan: use angles
    assert cli("convert euler banana 1,2,3").code == 2
    assert cli("quat inv 0,0,0,0").code == 3
    assert cli("quat mul 1,0,0,0").code == 2


def test_macedonian_labels(cli):
    res = cli("rpy '[0 0 1; 0 1 0; -1 0 0]' --lang mk")
    assert res.code == 0
    assert "RPY агли" in res.out and "скршнување" in res.out and "сингуларитет" in res.out


def test_quat_commands(cli):
    j = lambda line: cli(line + " --json").json["value"]  # noqa: E731
    np.testing.assert_allclose(j("quat mul 0,1,0,0 0,0,1,0"), [0, 0, 0, 1])      # i·j = k
    np.testing.assert_allclose(j("quat mul 0,0,1,0 0,1,0,0"), [0, 0, 0, -1])     # j·i = −k
    np.testing.assert_allclose(j("quat conj 1,2,3,4"), [1, -2, -3, -4])
    np.testing.assert_allclose(j("quat inv 1,1,0,0"), [0.5, -0.5, 0, 0])
    assert j("quat norm 1,1,1,1") == pytest.approx(2)
    np.testing.assert_allclose(j("quat normalize 1,1,0,0"), [math.sqrt(0.5), math.sqrt(0.5), 0, 0])
    np.testing.assert_allclose(j("quat to-matrix 0.5,0.5,0.5,0.5"), [[0, 0, 1], [1, 0, 0], [0, 1, 0]], atol=1e-15)
    q = j("quat from-matrix '[0 0 1; 1 0 0; 0 1 0]'")
    np.testing.assert_allclose(q, [0.5, 0.5, 0.5, 0.5])
    # q and −q: the same matrix
    np.testing.assert_allclose(j("quat to-matrix -0.5,-0.5,-0.5,-0.5"), j("quat to-matrix 0.5,0.5,0.5,0.5"))
    q = j("quat from-euler 30,45,60 --seq zyz")
    np.testing.assert_allclose(j(f"quat to-matrix {','.join(map(str, q))}"), product([30, 45, 60], "zyz"), atol=1e-12)
    sols = cli("quat to-euler 0.9238795325,0,0.3826834324,0 --seq zyx --json").json["value"]
    np.testing.assert_allclose(sols[0]["value"], [0, 45, 0], atol=1e-8)
    aa = cli("quat to-axis-angle 0.7071067811865476,0,0,0.7071067811865476 --json").json["value"]
    np.testing.assert_allclose(aa[0]["value"]["axis"], [0, 0, 1])
    assert aa[0]["value"]["angle"] == pytest.approx(90)


def test_quat_product_is_matrix_product_cli(cli):
    q1, q2 = "0.8,0.2,-0.4,0.4", "0.5,-0.5,0.5,0.5"
    qp = cli(f"quat mul {q1} {q2} --json").json["value"]
    R1 = np.array(cli(f"quat to-matrix {q1} --json").json["value"])
    R2 = np.array(cli(f"quat to-matrix {q2} --json").json["value"])
    Rp = np.array(cli(f"quat to-matrix {','.join(map(str, qp))} --json").json["value"])
    np.testing.assert_allclose(Rp, R1 @ R2, atol=1e-12)


def test_rpy_does_not_import_sympy():
    import subprocess
    import sys

    code = ("import sys; from robocalc.cli import main; "
            "main(['rpy', '[0.354 -0.573 0.739; 0.612 0.739 0.281; -0.707 0.354 0.612]']); "
            "print('SYMPY' if 'sympy' in sys.modules else 'NOSYMPY', file=sys.stderr)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.stderr.strip().endswith("NOSYMPY"), out.stderr


def test_quat_from_matrix_magnitudes_2_170(cli):
    """For Rx(60°) the steps show |x| = sin(30°) = 0.5 (the book's (2.170) prints sin φ / 2)."""
    res = cli("quat from-matrix '[1 0 0; 0 0.5 -0.866; 0 0.866 0.5]' --steps --json")
    mags = res.json["steps"][1]["value"]
    assert mags[1] == pytest.approx(math.sin(math.radians(30)), abs=1e-4)
    assert mags[0] == pytest.approx(math.cos(math.radians(30)), abs=1e-4)


def test_quat_macedonian(cli):
    res = cli("quat from-matrix '[0 -1 0; 1 0 0; 0 0 1]' --lang mk")
    assert res.code == 0 and "единичен кватернион" in res.out


def test_fixed_axes_gimbal_frees_first_angle(cli):
    R = product([20, 90, 30], "xyz", "fixed")
    (b,), obj = branches(cli(["angles", json.dumps(R.tolist()), "--seq", "xyz", "--axes", "fixed", "--json"]))
    assert b[0] == 0 and obj["value"][0]["meta"]["free"] == [0]
    np.testing.assert_allclose(product(b, "xyz", "fixed"), R, atol=1e-9)


def test_near_gimbal_note(cli):
    R = product([10, 0.01, 20], "zyz")
    sols, obj = branches(cli(["euler", json.dumps(R.tolist()), "--json"]))
    assert len(sols) == 2 and any("close to gimbal lock" in n for n in obj["value"][0]["notes"])


@pytest.mark.parametrize("seq", ["zyz", "zxz", "zyx", "xyz", "yxy"])
def test_exact_angles_agree_with_numbers(cli, seq):
    m = cli(f"convert angles matrix 30,45,60 --seq {seq} --exact --json")
    exact_matrix = "[" + "; ".join(" ".join(r) for r in m.json["exact"]) + "]"
    res = cli(["angles", exact_matrix, "--seq", seq, "--exact", "--json"])
    assert res.code == 0, res.err
    first = res.json["value"][0]
    assert "exact" in first
    np.testing.assert_allclose(first["value"], [30, 45, 60], atol=1e-9)


# ---------------------------------------------------------------- regressions: orientation commands as a student or a script types them

# the 3×3 rotations of these take radians: tests/reference.py's, not this file's (degrees)
D = math.pi / 180


def ok(r):
    assert r.code == 0, r.err
    return r.json



def test_macedonian_identity_note_and_step_table_headers(cli):
    out = cli("quat to-axis-angle 1,0,0,0 --lang mk").out
    assert "every axis" not in out and "секоја оска" in out
    out = cli("convert quat axis-angle 1,0,0,0 --lang mk").out
    assert "every axis" not in out and "секоја оска" in out
    out = cli("rpy '[0 -1 0; 1 0 0; 0 0 1]' --steps --lang mk").out
    assert "агол" in out and "формула" in out and "вредност" in out and "formula" not in out
    r = ok(cli("rpy '[0 -1 0; 1 0 0; 0 0 1]' --steps --lang mk --json"))
    assert r["steps"][0]["meta"]["columns"] == ["angle", "formula", "y", "x", "value"]   # JSON keys stay



def test_a_single_solution_pipes_into_the_next_command(cli):
    # gimbal lock: one ZYZ answer, (0, 0, 90°) for R(z,90°)
    js = cli("euler '[0 -1 0; 1 0 0; 0 0 1]' --json").out
    assert np.allclose(ok(cli("convert euler matrix - --json", stdin=js))["value"], ref.Rz(math.pi / 2))
    js = cli("coords cylindrical --inverse 4,8,5 --json").out   # a record: still not one value
    assert cli("coords cylindrical -", stdin=js).code == 2
    js = cli("euler '[0.36 0.48 -0.8; -0.8 0.6 0; 0.48 0.64 0.6]' --json").out
    r = cli("convert euler matrix -", stdin=js)
    assert r.code == 2 and "2 solutions" in r.err



def test_orientation_commands_take_motion_steps_like_every_transform_argument(cli):
    # 'rot(z,30) rot(y,45)' in time order about fixed axes is Ry(45°)·Rz(30°): ZYZ (0, 45°, 30°)
    R = ref.Ry(45 * D) @ ref.Rz(30 * D)
    sols = ok(cli("euler 'rot(z,30) rot(y,45)' --json"))
    assert not sols["notes"]                                   # no "p = [0, 0, 0]" note for steps
    for s in sols["value"]:
        f, t, p = np.radians(s["value"])
        assert np.allclose(ref.Rz(f) @ ref.Ry(t) @ ref.Rz(p), R)
    sols = ok(cli("euler 'rot(z,30)·rot(y,45)·rot(z,60)' --json"))["value"]
    assert np.allclose(sols[0]["value"], [30, 45, 60])
    q = ok(cli("quat from-matrix 'rot(z,90)' --json"))["value"]
    assert np.allclose(q, [2 ** -0.5, 0, 0, 2 ** -0.5])
    assert "p = [1, 2, 3]" in " ".join(ok(cli("rpy 'trans(1,2,3)' --json"))["notes"])



def test_pose_decompose_steps_show_the_position_then_the_angles(cli):
    # Ex. 2.20: α = atan2(2.65, 4.24), then θ1, θ2, θ3 of R_orient = Rz(α)ᵀ·R
    T = "[0.233 0.255 0.939 4.24; 0.113 0.951 -0.287 2.65; -0.966 0.173 0.192 6; 0 0 0 1]"
    r = ok(cli(f"pose cylindrical --decompose '{T}' --seq zxy --steps --json"))
    steps = r["steps"]
    assert math.isclose(steps[0]["value"], math.degrees(math.atan2(2.65, 4.24)))
    tables = [s for s in steps if s["kind"] == "table"]
    assert len(tables) == 2
    R = np.array([[0.233, 0.255, 0.939], [0.113, 0.951, -0.287], [-0.966, 0.173, 0.192]])
    Ro = ref.Rz(math.atan2(2.65, 4.24)).T @ R
    th2 = math.degrees(math.atan2(Ro[2, 1], math.hypot(Ro[2, 0], Ro[2, 2])))
    assert math.isclose(tables[0]["value"][1]["value"], th2, abs_tol=1e-9)          # 9.96°, not 10°
    assert "формула" in cli(f"pose cylindrical --decompose '{T}' --seq zxy --steps --lang mk").out



def test_pose_decompose_gimbal_note_in_macedonian(cli):
    T = "[1 0 0 0; 0 1 0 0; 0 0 1 5; 0 0 0 1]"
    out = cli(f"pose spherical --decompose '{T}' --seq zyz --lang mk").out
    assert "only the" not in out and "сингуларитет на координатите" in out and "подвижни оски" in out
    r = ok(cli(f"pose spherical --decompose '{T}' --seq zyz --json"))
    assert "only the sum" in r["value"][0]["value"]["angles"]["notes"][0]



def test_convert_takes_angles_written_apart_like_trans(cli):
    R = ref.Rz(-30 * D) @ ref.Ry(45 * D) @ ref.Rz(-60 * D)
    assert np.allclose(ok(cli("convert euler matrix -30 45 -60 --json"))["value"], R)
    assert np.allclose(ok(cli("convert euler matrix −30 45 −60 --json"))["value"], R)
    assert np.allclose(ok(cli("convert quat matrix 0 0 0 1 --json"))["value"], ref.Rz(math.pi))
    assert np.allclose(ok(cli("convert axis-angle matrix z 90 --json"))["value"], ref.Rz(math.pi / 2))
    assert cli("convert euler matrix 30 45").code == 2
    assert cli("convert euler matrix 30,45,60 90").code == 2

