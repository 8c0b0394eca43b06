"""`robocalc delta` as a student types it: Examples 3.5–3.10 and exercises 3.1–3.4 (§3.3–3.5),
against values recomputed here with numpy (the correct ones where the book's data err)."""

import json
import subprocess
import sys

import numpy as np
import pytest
from reference import Rx, Ry, Rz, rotx, trans

T37 = "'[1 0 0 6; 0 1 0 4; 0 0 1 8; 0 0 0 1]'"
EX31_T = "'[0.7071 -0.7071 0 -2.1213; 0.6124 0.6124 0.5 12.1856; -0.3536 -0.3536 0.866 -5.3033; 0 0 0 1]'"
EX32_T = "'[0 -1 0 0; 0.515 0 0.857 5; -0.857 0 0.515 3; 0 0 0 1]'"
EX32_DT = "'[-0.0583 0 0.00004 0.02; 0.00857 -0.03 -0.00515 0.03; -0.00515 0.05 0.00857 0.09; 0 0 0 0]'"
EX33_T = "'[0 -0.707 0.707 4; 1 0 0 6; 0 0.707 0.707 3; 0 0 0 1]'"
EX34_T1 = "'[0.5 -0.866 0 2; 0.866 0.5 0 1; 0 0 1 4; 0 0 0 1]'"
EX34_T2 = "'[0.5 -0.866 0.05 2.4; 0.866 0.5 -0.1 0.7; 0.0616 0.0933 1 4.3; 0 0 0 1]'"


def M(text):
    return np.array(json.loads(text) if text.startswith("[[") else
                    [[float(x) for x in row.split()] for row in text.strip("'[]").split(";")])


def skew4(d, r):
    return np.array([[0, -r[2], r[1], d[0]], [r[2], 0, -r[0], d[1]], [-r[1], r[0], 0, d[2]], [0, 0, 0, 0.0]])


def ok(r):
    assert r.code == 0, r.err
    return r.json


def val(obj, key):
    return np.array(obj["value"][key]["value"], dtype=float)


def test_example_3_5_rk_of_three_small_rotations(cli):
    o = ok(cli("delta 0,0,0 0.04,0.06,0.08 --json --steps"))
    assert np.allclose(val(o, "R"), [[1, -0.08, 0.06, 0], [0.08, 1, -0.04, 0], [-0.06, 0.04, 1, 0], [0, 0, 0, 1]])
    # the exact product Rx·Ry·Rz is in the steps, and (3.50) is within 0.005 of it (first order)
    prod = Rx(0.04) @ Ry(0.06) @ Rz(0.08)
    steps = {s["title"]: np.array(s["value"]) for s in o["steps"]}
    got = next(v for k, v in steps.items() if "(3.49)" in k)
    assert np.allclose(got[:3, :3], prod)
    assert 0.004 < o["value"]["R_error"]["value"] < 0.0051


def test_example_3_6_delta_from_d_and_delta(cli):
    o = ok(cli("delta 0.02,0.06,0.04 0.01,0.05,0.03 --json"))
    assert np.allclose(val(o, "Delta"), skew4([0.02, 0.06, 0.04], [0.01, 0.05, 0.03]))
    assert np.allclose(val(o, "d"), [0.02, 0.06, 0.04]) and np.allclose(val(o, "delta"), [0.01, 0.05, 0.03])
    assert o["notes"] == []


def test_back_from_delta_to_d_and_delta(cli):
    D = skew4([0.02, 0.06, 0.04], [0.01, 0.05, 0.03])
    o = ok(cli("delta --from I --dT '" + json.dumps(D.tolist()) + "' --json"))
    assert np.allclose(val(o, "d"), [0.02, 0.06, 0.04]) and np.allclose(val(o, "delta"), [0.01, 0.05, 0.03])
    assert o["value"]["skew_residual"]["value"] == 0 and o["meta"]["misprint"] is None


def test_examples_3_7_and_3_8_apply_to_a_frame(cli):
    o = ok(cli(f"delta 0,0.08,0.04 0.02,0,0 --apply {T37} --json"))
    T = trans(6, 4, 8)
    D = skew4([0, 0.08, 0.04], [0.02, 0, 0])
    assert np.allclose(val(o, "dT"), D @ T)
    assert np.allclose(val(o, "dT"), [[0, 0, 0, 0], [0, 0, -0.02, -0.08], [0, 0.02, 0, 0.12], [0, 0, 0, 0]])
    assert np.allclose(val(o, "T_new"), [[1, 0, 0, 6], [0, 1, -0.02, 3.92], [0, 0.02, 1, 8.12], [0, 0, 0, 1]])
    # (3.62): the columns' norms (not their sums) are 1 only to first order
    assert np.allclose(val(o, "column_norms"), [1, 1.0002, 1.0002], atol=1e-6)
    exact = trans(0, 0.08, 0.04) @ rotx(0.02) @ T
    assert o["value"]["exact_error"]["value"] == pytest.approx(np.max(np.abs(T + D @ T - exact)))


def test_the_frame_may_be_given_as_motion_steps(cli):
    a = ok(cli(f"delta 0,0.08,0.04 0.02,0,0 --apply {T37} --json"))
    b = ok(cli("delta 0,0.08,0.04 0.02,0,0 --apply 'trans(6,4,8)' --json"))
    assert np.allclose(val(a, "T_new"), val(b, "T_new"))


def test_examples_3_9_and_3_10_relative_to_the_frame(cli):
    o = ok(cli(f"delta 0,0.08,0.04 0.02,0,0 --relative-to {T37} --json --steps"))
    assert np.allclose(val(o, "T_Delta"), [[0, 0, 0, 0], [0, 0, -0.02, -0.08], [0, 0.02, 0, 0.12], [0, 0, 0, 0]])
    assert np.allclose(val(o, "T_d"), [0, -0.08, 0.12]) and np.allclose(val(o, "T_delta"), [0.02, 0, 0])
    steps = {s["title"]: np.array(s["value"]) for s in o["steps"]}
    assert np.allclose(steps["δ × p"], [0, -0.16, 0.08]) and np.allclose(steps["δ × p + d"], [0, -0.08, 0.12])
    assert np.allclose(steps["T⁻¹ (3.67)"], trans(-6, -4, -8))
    assert np.allclose(steps["ᵀΔ = T⁻¹·Δ·T (3.65)"], val(o, "T_Delta"))
    assert o["value"]["similarity_difference"]["value"] < 1e-12


def test_exercise_3_1_new_location(cli):
    o = ok(cli(f"delta 0.10,0.15,0.35 0.05,0,0.02 --apply {EX31_T} --json"))
    T = M(EX31_T)
    D = skew4([0.10, 0.15, 0.35], [0.05, 0, 0.02])
    assert np.allclose(val(o, "T_new"), T + D @ T)
    assert np.allclose(val(o, "T_new")[:3, 3], [-2.265012, 12.558339, -4.34402], atol=1e-5)   # ch3.md


def test_exercise_3_2_recovers_d_delta_and_names_the_misprinted_dn_z(cli):
    o = ok(cli(f"delta --from {EX32_T} --dT {EX32_DT} --json"))
    assert np.allclose(val(o, "d"), [0.02, 0.06, 0.04], atol=1e-4)
    assert np.allclose(val(o, "delta"), [0.01, 0.05, 0.03], atol=1e-4)
    assert np.allclose(val(o, "T_d"), [-0.06168, -0.02, 0.07206], atol=2e-4)
    assert np.allclose(val(o, "T_delta"), [0.00004, -0.01, 0.0583], atol=1e-5)
    mis = o["meta"]["misprint"]
    assert mis["entry"] == "dn_z" and mis["given"] == -0.00515 and mis["value"] == pytest.approx(0.00515, abs=1e-6)
    assert o["value"]["skew_residual"]["value"] == pytest.approx(0.00883, abs=1e-5)
    assert any("dn_z" in n and "0.00515" in n for n in o["notes"])
    # the corrected data are consistent: no misprint, Δ skew-symmetric
    fixed = EX32_DT.replace("-0.00515 0.05", "0.00515 0.05")
    o2 = ok(cli(f"delta --from {EX32_T} --dT {fixed} --json"))
    assert o2["meta"]["misprint"] is None and o2["value"]["skew_residual"]["value"] < 1e-4


def test_exercise_3_2_as_two_frames_names_the_entry_of_T2(cli):
    T, dT = M(EX32_T), M(EX32_DT)
    T2 = T + dT                                   # the printed dT added: n_z of T2 carries the misprint
    text = "'[" + "; ".join(" ".join(repr(float(x)) for x in row) for row in T2) + "]'"
    o = ok(cli(f"delta --from {EX32_T} {text} --json"))
    mis = o["meta"]["misprint"]
    assert mis["entry"] == "n_z" and (mis["row"], mis["col"]) == (2, 0)
    assert mis["given"] == pytest.approx(-0.857 - 0.00515) and mis["value"] == pytest.approx(-0.857 + 0.00515)
    assert np.allclose(val(o, "delta"), [0.01, 0.05, 0.03], atol=1e-4)


def test_exercise_3_2_misprint_in_macedonian(cli):
    r = cli(f"delta --from {EX32_T} --dT {EX32_DT} --lang mk")
    assert r.code == 0, r.err
    assert "печатна грешка" in r.out and "dn_z" in r.out and "кососиметрична" in r.out


def test_exercise_3_3_both_operators(cli):
    o = ok(cli(f"delta 0.08,0.3,0.25 0.2,0.1,0.3 --relative-to {EX33_T} --json"))
    assert np.allclose(val(o, "Delta"), skew4([0.08, 0.3, 0.25], [0.2, 0.1, 0.3]))
    assert np.allclose(val(o, "T_delta"), [0.1, 0.0707, 0.3535], atol=1e-6)
    assert np.allclose(val(o, "T_d"), [0.9, 1.74629, -0.26159], atol=1e-5)      # (3.69)
    # T⁻¹ΔT with the rounded T differs in the 4th decimal, and it is said
    assert 1e-4 < o["value"]["similarity_difference"]["value"] < 1e-3
    assert any("(3.69)" in n for n in o["notes"]) and any("0.374" in n for n in o["notes"])


def test_exercise_3_4_Q_delta_d_delta_from_two_frames(cli):
    o = ok(cli(f"delta --from {EX34_T1} {EX34_T2} --json"))
    assert np.allclose(val(o, "Q"), [[1, 0, 0.05, 0.2], [0, 1, -0.1, 0.1], [-0.05, 0.1, 1, 0.3], [0, 0, 0, 1]],
                       atol=1e-4)
    T1, T2 = M(EX34_T1), M(EX34_T2)
    assert np.allclose(val(o, "Q"), T2 @ np.linalg.inv(T1))
    assert np.allclose(val(o, "d"), [0.2, 0.1, 0.3], atol=1e-4) and np.allclose(val(o, "delta"), [0.1, 0.05, 0],
                                                                               atol=1e-4)
    assert o["meta"]["misprint"] is None


def test_exact_is_sympy_only_when_asked(cli):
    o = ok(cli(f"delta --from {EX34_T1} {EX34_T2} --exact --json"))
    assert o["value"]["d"]["exact"] == ["1/5", "1/10", "3/10"]
    o = ok(cli("delta 1/50,3/50,1/25 1/100,1/20,3/100 --exact --json"))
    assert o["value"]["Delta"]["exact"][0] == ["0", "-3/100", "1/20", "1/50"]
    code = ("import sys\nfrom robocalc.cli import main\n"
            "rc = main(['delta', '0.02,0.06,0.04', '0.01,0.05,0.03', '--apply', 'trans(6,4,8)', '--relative-to', "
            "'trans(6,4,8)'])\n"
            "print(rc, 'sympy' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split()[-2:] == ["0", "False"]


def test_exact_relative_operator_follows_3_69_like_the_numbers(cli):
    # with a rounded T (0.707) the exact inverse would give ᵀδz = 250/707 = 0.35361, not (3.69)'s 0.3535
    o = ok(cli(f"delta 0.08,0.3,0.25 0.2,0.1,0.3 --relative-to {EX33_T} --exact --json"))
    from fractions import Fraction

    for key in ("T_d", "T_delta"):
        ex = [float(Fraction(x)) for x in o["value"][key]["exact"]]
        assert np.allclose(ex, o["value"][key]["value"], atol=1e-12), key
    assert o["value"]["T_delta"]["exact"][2] == "707/2000"


def test_delta_accepts_a_unit_on_the_rotation(cli):
    a = ok(cli("delta 0,0,0 1deg,0,0 --json"))
    assert np.allclose(val(a, "delta"), [np.radians(1), 0, 0])


def test_precision_and_text_output(cli):
    r = cli("delta 0,0.08,0.04 0.02,0,0 --apply 'trans(6,4,8)' --precision 2")
    assert r.code == 0 and "3.92" in r.out and "8.12" in r.out


@pytest.mark.parametrize("line", [
    "delta",
    "delta 0.02,0.06 0.01,0.05,0.03",
    f"delta 0,0,0 0,0,0 --dT {EX32_DT}",
    f"delta --from {EX32_T}",
    f"delta --from {EX32_T} {EX32_T} --dT {EX32_DT}",
    f"delta --from {EX32_T} {EX32_T} --apply {EX32_T}",
    "delta --from '[1 0; 0 1]' '[1 0; 0 1]'",
])
def test_usage_errors_exit_2(cli, line):
    r = cli(line)
    assert r.code == 2, (r.out, r.err)
    assert "Traceback" not in r.err
