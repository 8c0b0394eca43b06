"""`robocalc diff-motion` as a student types it (§3.9): Example 3.15 and exercise 3.5 with the J the
book gives, and robots, against values recomputed here with numpy (ch3.md §3, §4; FK for robots)."""

import numpy as np
import pytest
from reference import trans

J315 = "'[3 0 0 0 0; -2 0 1 0 0; 0 4 0 0 0; 0 1 0 1 0; -1 0 0 0 1]'"
T315 = "'[0 -1 0 2; 1 0 0 4; 0 0 1 5; 0 0 0 1]'"
EX315 = f"diff-motion --jacobian {J315} --T {T315} 0.08,-0.04,0.06,0.15,0 --rows dx,dy,dz,δx,δy"
J35 = "'[-15 -5 0 0; 5*sqrt(3) 5*sqrt(3) 0 0; 0 0 -1 0; 0 0 0 0; 0 0 0 0; 0 0 0 0; 1 1 0 -1]'"
T35 = "'[1 0 0 5*sqrt(3); 0 -1 0 5; 0 0 -1 0; 0 0 0 1]'"
EX35 = f"diff-motion --jacobian {J35} --T {T35} 0.025,-0.02,0.235,0.015"
S3 = np.sqrt(3)


def ok(r):
    assert r.code == 0, r.err
    return r.json


def val(o, key):
    return np.array(o["value"][key]["value"], dtype=float)


def skew4(d, r):
    return np.array([[0, -r[2], r[1], d[0]], [r[2], 0, -r[0], d[1]], [-r[1], r[0], 0, d[2]], [0, 0, 0, 0.0]])


def test_example_3_15_the_books_recipe(cli):
    o = ok(cli(EX315 + " --json --steps"))
    J = np.array([[3, 0, 0, 0, 0], [-2, 0, 1, 0, 0], [0, 4, 0, 0, 0], [0, 1, 0, 1, 0], [-1, 0, 0, 0, 1.0]])
    D = J @ [0.08, -0.04, 0.06, 0.15, 0]
    T = trans(2, 4, 5) @ np.array([[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
    Delta = skew4(D[:3], [D[3], D[4], 0])
    assert np.allclose(val(o, "D"), [0.24, -0.1, -0.16, 0.11, -0.08])
    assert o["value"]["D"]["labels"] == ["dx", "dy", "dz", "δx", "δy"]
    assert np.allclose(val(o, "Delta"), Delta)
    assert np.allclose(val(o, "dT"), Delta @ T)
    assert np.allclose(val(o, "T_new"), [[0, -1, -0.08, 1.84], [1, 0, -0.11, 3.35], [0.11, -0.08, 1, 5.44], [0, 0, 0, 1]])
    assert np.allclose(val(o, "other_T_new")[:3, 3], [2.24, 3.90, 4.84])
    assert o["meta"]["recipe"] == "book" and o["meta"]["dq_unit"] == "rad"
    assert any("recipe 'exact'" in n for n in o["notes"])


def test_example_3_15_exact_recipe_moves_the_origin_by_J_v_dq(cli):
    o = ok(cli(EX315 + " --recipe exact --json"))
    assert np.allclose(val(o, "T_new")[:3, 3], [2.24, 3.90, 4.84])
    assert np.allclose(val(o, "dT")[:3, 3], [0.24, -0.1, -0.16])
    # d = v + p × ω with ω = (0.11, −0.08, 0), p = (2, 4, 5)
    assert np.allclose(val(o, "D"), [0.64, 0.45, -0.76, 0.11, -0.08])


def test_example_3_15_exact_fractions(cli):
    r = cli(EX315 + " --exact")
    assert r.code == 0, r.err
    assert "46/25" in r.out and "67/20" in r.out          # 1.84, 3.35


def test_exercise_3_5_seven_rows_and_both_readings(cli):
    o = ok(cli(EX35 + " --json"))
    assert np.allclose(val(o, "D"), [-0.275, 5 * S3 * 0.005, -0.235, 0, 0, -0.01])
    assert np.allclose(val(o, "dT"), [[0, -0.01, 0, -0.225], [-0.01, 0, 0, -0.05 * S3 / 2], [0, 0, 0, -0.235],
                                      [0, 0, 0, 0]])
    assert np.allclose(val(o, "T_new")[:3, 3], [5 * S3 - 0.225, 5 - 0.05 * S3 / 2, -0.235])
    assert np.allclose(val(o, "Delta")[:3, 3], [-0.275, 0.05 * S3 / 2, -0.235])
    assert any("7 rows" in n for n in o["notes"])
    e = ok(cli(EX35 + " --recipe exact --json"))
    assert np.allclose(val(e, "T_new")[:3, 3], [5 * S3 - 0.275, 5 + 0.05 * S3 / 2, -0.235])


def test_exercise_3_5_in_macedonian(cli):
    r = cli(EX35 + " --lang mk")
    assert r.code == 0, r.err
    assert "7 редови" in r.out and "рецептот од книгата" in r.out


def test_the_scara_of_exercise_3_5_has_p_y_15(cli):
    o = ok(cli("diff-motion scara 90,-60,0,30 0.025,-0.02,0.235,0.015 --param a1=10 --param a2=10 "
               "--param d1=0 --param d4=0 --recipe exact --json"))
    p_new = [5 * S3 - 0.275, 15 + 0.05 * S3 / 2, -0.235]
    assert np.allclose(val(o, "T_new")[:3, 3], p_new)
    assert np.allclose(val(o, "fk")[:3, 3], p_new, atol=5e-3)     # O(dq²) with links of 10
    err = o["value"]["fk_error"]["value"]
    assert err[1] < 5e-3 and err[0] > 0.1        # the book's recipe is off by δ × p = (0.15, −0.0866, 0)


def test_robot_exact_recipe_against_fk(cli):
    o = ok(cli("diff-motion simple-6r 20,35,-50,25,40,60 0.001,-0.002,0.0015,0.0005,-0.001,0.002 "
               "--recipe exact --json"))
    assert np.max(np.abs(val(o, "T_new") - val(o, "fk"))) < 1e-5
    assert o["meta"]["robot"] == "simple-6r"


def test_degrees_in_dq_are_converted(cli):
    a = ok(cli("diff-motion planar-2r 30,45 0.01,0.02 --json"))
    b = ok(cli(f"diff-motion planar-2r 30,45 {np.degrees(0.01)}deg,{np.degrees(0.02)}deg --json"))
    assert np.allclose(val(a, "T_new"), val(b, "T_new"))


@pytest.mark.parametrize("line, code", [
    (f"diff-motion --jacobian {J315} 0.08,-0.04,0.06,0.15,0", 2),                     # no --T
    (f"diff-motion --jacobian {J315} --T {T315} 0.08,-0.04,0.06,0.15,0", 2),         # 5 rows unnamed
    (f"diff-motion --jacobian {J315} --T {T315} 0.08,0.06 --rows dx,dy,dz,δx,δy", 2),
    ("diff-motion planar-2r 30,45 0.01,0.02 --recipe paul", 2),
    ("diff-motion planar-2r 30,45", 2),
    (f"diff-motion planar-2r 30,45 0.01,0.02 --T {T315}", 2),
])
def test_bad_lines_exit_2(cli, line, code):
    assert cli(line).code == code


def test_exercise_3_5_grades_both_readings_and_names_the_exact_one(cli, tmp_path):
    f = tmp_path / "a.toml"
    f.write_text('[answers."ex-3.5"]\n'
                 'a = "[0 -0.01 0 -0.225; -0.01 0 0 -0.043301; 0 0 0 -0.235; 0 0 0 0]"\n'
                 'b = "[1 -0.01 0 8.385254; -0.01 -1 0 5.043301; 0 0 -1 -0.235; 0 0 0 1]"\n'
                 'c = "[0 0.01 0 -0.275; -0.01 0 0 0.043301; 0 0 0 -0.235; 0 0 0 0]"\n', encoding="utf-8")
    r = cli(f"check {f} --json")
    rows = {row["part"]: row for row in r.json["value"]}
    assert [rows[p]["status"] for p in "abc"] == ["correct"] * 3
    assert "code" not in rows["a"] and "point-velocity" in rows["b"]["message"]
    # the book's and the exact T_new are told apart (they differ by δ × p = (0.05, −0.0866, 0))
    assert rows["b"]["code"] == "accepted"


@pytest.mark.parametrize("line", [
    "diff-motion planar-2r 30,60 0.01,0.02 --param l1=1,l2=1",
    "diff-motion planar-2r 30,60 0.01,0.02 --param l1=1,l2=1 --recipe exact",
    "diff-motion scara 90,-60,0,30 0.025,-0.02,0.235,0.015 --param a1=10 --param a2=10 --param d1=0 "
    "--param d4=0 --rows dx,dy,dz,δz",
])
def test_robot_form_exact_is_exact_and_agrees_with_the_numbers(cli, line):
    # issue 10 item 1: the robot form of diff-motion had no exact view (--exact printed decimals only)
    import sympy

    o = ok(cli(line + " --exact --json"))
    for key in ("D", "Delta", "dT", "T_new"):
        ex = o["value"][key].get("exact")
        assert ex is not None, key
        num = np.array(sympy.Matrix(ex).evalf(), dtype=float).reshape(np.shape(val(o, key)))
        assert np.allclose(num, val(o, key), atol=1e-12), key
    assert any("sqrt(3)" in str(e) for e in np.ravel(o["value"]["T_new"]["exact"]))
    r = cli(line + " --exact")
    assert r.code == 0 and "√3" in r.out
