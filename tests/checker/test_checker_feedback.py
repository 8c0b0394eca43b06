"""Feedback rules: each typical mistake is recognised and named (one fixture per rule)."""

from __future__ import annotations

import math

import numpy as np

from robocalc.checker import kinds
from robocalc.checker.bank import Part
from robocalc.checker.compare import compare
from robocalc.checker.feedback import RULE_CODES
from robocalc.core.transforms import inverse_transform
from robocalc.core.euler import matrix_from_angles, angles_from_matrix
from answer_check import _check


def P(kind, **options):
    tol = options.pop("tolerance", {})
    return Part(id="a", kind=kind, prompt={}, key_spec={"value": 0}, tolerance=tol, options=options)


def verdict(kind, s, t, raw=None, alternatives=None, **opts):
    return compare(kind, s, t, kinds.Ctx(P(kind, **opts), raw, alternatives or {}))


R = matrix_from_angles(np.radians([30, 45, 60]), "zyz", "moving")
T = np.eye(4)
T[:3, :3], T[:3, 3] = R, [1, 2, 3]

seen: set[str] = set()


def check(v, code, text=None):
    assert v.status in ("incorrect", "partial"), v
    assert v.code == code, (v.code, v.hint)
    if text:
        assert text in v.hint, v.hint
    seen.add(code)


def test_transposed_matrix():
    M = np.array([[1.0, 2], [3, 4]])
    check(verdict("matrix", M.T, M), "M.transposed", "transposed matrix")


def test_inverse_matrix():
    M = np.array([[2.0, 1], [0, 1]])
    check(verdict("matrix", np.linalg.inv(M), M), "M.inverse", "inverse")


def test_one_entry_sign_flipped():
    M = np.array([[2.0, 1], [5, 1]])
    S = M.copy()
    S[1, 0] = -5
    check(verdict("matrix", S, M), "sign.entry", "entry (2,1)")


def test_rotation_transposed_is_the_inverse():
    check(verdict("rotation", R.T, R), "R.transposed", "ᴮR_A instead of ᴬR_B")


def test_left_handed_frame():
    S = R.copy()
    S[:, 1] *= -1
    v = verdict("rotation", S, R)
    check(v, "R.left_handed", "the o column has the wrong sign")
    assert "det R = -1" in v.message


def test_inverse_transform():
    check(verdict("transform", inverse_transform(T), T), "T.inverse", "ᴮT_A instead of ᴬT_B")


def test_transform_rotation_block_transposed():
    S = T.copy()
    S[:3, :3] = R.T
    check(verdict("transform", S, T), "T.rot_transposed", "rotation part is transposed")


def test_reversed_multiplication_order_from_bank_alternatives():
    A = np.eye(4)
    A[:3, :3] = matrix_from_angles(np.radians([90, 0, 0]), "zyz", "moving")
    B = np.eye(4)
    B[:3, 3] = [5, 0, 0]
    key, wrong = A @ B, B @ A
    v = verdict("transform", wrong, key, alternatives={"reversed order (fixed vs moving frame)": wrong})
    check(v, "alt.reversed_order_fixed_vs_moving_frame", "reversed order")


def test_vector_negated():
    check(verdict("vector", -np.array([1.0, 2, 3]), np.array([1.0, 2, 3])), "sign.all")


def test_scalar_sign_and_decimal_point():
    check(verdict("scalar", -0.75, 0.75), "sign.value", "sign")
    check(verdict("scalar", 7.5, 0.75), "decimal_point", "decimal point")


def test_scalar_degrees_for_radians():
    check(verdict("scalar", math.degrees(0.6), 0.6), "unit.degrees", "degrees")


def test_angle_degrees_radians_both_ways():
    t = math.radians(40)
    check(verdict("angle", 40.0, t, raw="40rad"), "unit.degrees", "degrees given")
    check(verdict("angle", math.radians(t), t, raw="0.698deg"), "unit.radians", "radians given")


def test_atan_instead_of_atan2():
    t = math.radians(120)
    check(verdict("angle", math.radians(-60), t, raw="-60"), "angle.atan", "atan2")


def test_angle_sign():
    t = math.radians(35)
    check(verdict("angle", -t, t, raw="-35"), "sign.value")


def test_wrong_euler_convention():
    t = np.radians([30, 45, 60])
    s = angles_from_matrix(matrix_from_angles(t, "zyx", "moving"), "zyz", "moving")[0].values
    check(verdict("angles", s, t, raw="[..]", convention="rpy"), "angles.convention",
          "these are ZYZ (moving axes) angles; the exercise asks for ZYX (moving axes)")


def test_one_angle_off_by_180_in_a_triple():
    t = np.radians([30, 45, 60])
    s = t.copy()
    s[0] += math.pi
    check(verdict("angles", s, t, raw="[..]", convention="zyz"), "angle.atan", "angle 1 is off by 180°")


def test_one_angle_sign_in_a_triple():
    t = np.radians([30, 45, 60])
    check(verdict("angles", t * [1, 1, -1], t, raw="[..]", convention="zyz"), "sign.angle", "angle 3")


def test_angles_of_the_transposed_rotation():
    t = np.radians([30, 45, 60])
    s = angles_from_matrix(matrix_from_angles(t, "zyz", "moving").T, "zyz", "moving")[0].values
    check(verdict("angles", s, t, raw="[..]", convention="zyz"), "angles.inverse", "angles of Rᵀ")


def test_angles_in_reverse_order_joint_tuple():
    t = np.radians([10, 20, 30])
    check(verdict("angles", t[::-1], t, raw="[..]"), "angles.order", "reverse order")


def test_quaternion_order_and_conjugate():
    q = np.array([math.cos(0.3), math.sin(0.3) * 0.6, 0, math.sin(0.3) * 0.8])
    check(verdict("quaternion", np.roll(q, -1), q), "Q.scalar_last", "[w, x, y, z]")
    check(verdict("quaternion", q * [1, -1, -1, -1], q), "Q.conjugate", "conjugate")


def test_axis_angle_opposite_and_units():
    k = np.array([0.0, 0.6, 0.8])
    check(verdict("axis_angle", (k, -1.0), (k, 1.0)), "K.opposite")
    check(verdict("axis_angle", (k, math.degrees(1.0)), (k, 1.0), raw={"axis": "[0,0.6,0.8]", "angle": "57.3rad"}),
          "unit.degrees")


def test_polynomial_order():
    check(verdict("polynomial", np.array([5.0, 0, 2, 1]), np.array([1.0, 2, 0, 5])), "poly.order", "reverse order")


def test_trig_argument_in_degrees_read_as_radians():
    # issue 8 item 7: cos(30) is cos of 30 rad; read as cosd(30) the answer is right
    raw = "[cos(30) -sin(30); sin(30) cos(30)]"
    M = np.array([[math.cos(30), -math.sin(30)], [math.sin(30), math.cos(30)]])
    c, sn = math.cos(math.radians(30)), math.sin(math.radians(30))
    check(verdict("matrix", M, np.array([[c, -sn], [sn, c]]), raw=raw), "trig.radians", "cosd(30)")


def test_unrecognised_mistake_gets_the_parts_hint():
    part = Part(id="a", kind="scalar", prompt={}, key_spec={"value": 0}, hints={"en": ["Use (2.12)."]})
    v = compare("scalar", 3.3, 1.0, kinds.Ctx(part, "3.3"))
    assert v.hint == "Use (2.12)." and v.code == ""


def test_every_rule_has_a_fixture():
    # runs last in this file: the fixtures above covered every built-in rule code
    missing = set(RULE_CODES) - seen
    assert not missing, missing


# ---------------------------------------------------------------- regressions from grading realistic student answers (through the CLI)

def test_symbolic_mistakes_named_degrees_in_a_dh_table_and_swapped_atan2(cli, tmp_path):
    """α = 90 in a D-H table that asks for radians, and atan2(x, y), got only a generic hint."""
    _, parts = _check(cli, tmp_path, {
        "ex-2.7": {"b": [["th1", "l1", "0", "90"], ["th2", "0", "l2", "0"], ["th3", "0", "l3", "0"]]},
        "example-2.26": {"a": "atan2(x, y)"}, "ex-2.6": {"a": "atan2(nx, ny)"}})
    b = parts[("ex-2.7", "b")]
    assert b["status"] == "incorrect" and b["code"] == "unit.degrees" and "(1,4)" in b["message"]
    assert "degrees" in b["hint"] and "pi/2" in b["hint"]
    for k in [("example-2.26", "a"), ("ex-2.6", "a")]:
        assert parts[k]["status"] == "incorrect" and "swapped" in parts[k]["hint"], parts[k]
    _, parts = _check(cli, tmp_path, {"ex-2.7": {"b": [["th1", "l1", "0", "90deg"], ["th2", "0", "l2", "0"],
                                                       ["th3", "0", "l3", "0"]]}})
    assert parts[("ex-2.7", "b")]["status"] == "correct"



def test_exercise_1_9_typical_mistakes_are_named(cli, tmp_path):
    _, parts = _check(cli, tmp_path, {"1.9": {"a": "no", "b": "[0, 83]", "c": "-6"}})
    assert parts[("ex-1.9", "b")]["status"] == "incorrect" and "|44 − 39|" in parts[("ex-1.9", "b")]["hint"]
    assert parts[("ex-1.9", "c")]["status"] == "incorrect" and "top of the back" in parts[("ex-1.9", "c")]["hint"]
    _, parts = _check(cli, tmp_path, {"1.9": {"a": "no", "b": "[5, 83]", "c": "-4.0"}})
    assert all(p["status"] == "correct" for p in parts.values())



def test_example_2_1_direction_not_normalised_is_named(cli, tmp_path):
    _, parts = _check(cli, tmp_path, {"example-2.1": {"b": "[4, 6, 7, 0]"}})
    b = parts[("example-2.1", "b")]
    assert b["status"] == "incorrect" and "not yet a unit vector" in b["hint"]



def test_missing_branches_and_answer_kinds_named_in_macedonian(cli, tmp_path):
    """--lang mk named the missing IK branches in English ("back, elbow up") and showed the
    answer kind as its id ("вид на одговор: vector")."""
    _, parts = _check(cli, tmp_path, {"example-2.27": {"a": ["[30, 20, 50]", "[30, 62.38, -50]", "[-150, 160, -50]"]},
                                      "example-2.28": {"a": ["[30, 60, 0.8, 40, 50, 20]"]}}, "--lang mk")
    assert parts[("example-2.27", "a")]["hint"] == "недостасува: назад, лактот горе"
    assert "рамото лево (−√), S5 > 0" in parts[("example-2.28", "a")]["hint"]
    _, parts = _check(cli, tmp_path, {"example-2.27": {"a": ["[30, 20, 50]"]}})
    assert "back, elbow up" in parts[("example-2.27", "a")]["hint"]
    r = cli("exercise show 2.4 --lang mk")
    assert "вид на одговор: вектор" in r.out and "множество решенија" in r.out and "vector" not in r.out
    r = cli("exercise show 2.4 --lang mk --json")
    assert r.json["value"]["parts"]["value"]["a"]["value"]["kind"] == "vector"
    r = cli("exercise template example-2.29 --lang mk")
    assert "рамото напред, θ234 (2.230), лактот долу, θ5 > 0" in r.out



def test_counts_of_solutions_agree_in_number(cli, tmp_path):
    """"1 дадени решенија не одговараат" / "листа од 2 решение(ија)": the counts now agree."""
    _, parts = _check(cli, tmp_path, {"2.4": {"b": ["[35, 50, 0]", "[1, 2, 3]"]}}, "--lang mk")
    assert "1 дадено решение не одговара на ниедна гранка" in parts[("ex-2.4", "b")]["hint"]
    _, parts = _check(cli, tmp_path, {"2.4": {"b": ["[35, 50, 0]", "[1, 2, 3]", "[3, 2, 1]"]}})
    assert "2 given solutions match no branch" in parts[("ex-2.4", "b")]["hint"]
    r = cli("exercise template 2.4 example-2.26 --lang mk")
    assert "листа од 2 решенија, секое" in r.out and "листа од едно решение," in r.out and "(ија)" not in r.out

