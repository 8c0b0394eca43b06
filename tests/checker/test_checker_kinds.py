"""Answer kinds: every comparison, its explained verdict, and the student-text parsing."""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest

from robocalc.checker import kinds
from robocalc.checker.compare import compare, grade_value
from robocalc.checker.kinds.base import precision_of
from robocalc.checker.kinds.sets import max_matching
from robocalc.checker.bank import Part
from robocalc.checker.verdict import STATUSES, Verdict
from robocalc.core.euler import matrix_from_angles, angles_from_matrix
from answer_check import _check


def P(kind, *, tolerance=None, labels=None, **options):
    return Part(id="a", kind=kind, prompt={}, key_spec={"value": 0}, tolerance=tolerance or {},
                labels=labels or [], options=options)


def grade(kind, raw, key, **opts) -> Verdict:
    return grade_value(kind, raw, key, kinds.Ctx(P(kind, **opts), raw))


def Rz(deg):
    return matrix_from_angles(np.radians([deg, 0, 0]), "zyz", "moving")


def T_of(R, p):
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p
    return T


def mat_text(M, digits=6):
    return "[" + "; ".join(" ".join(f"{x:.{digits}f}" for x in row) for row in np.asarray(M)) + "]"


# ---------------------------------------------------------------- verdict model

def test_statuses_are_exactly_the_six():
    assert STATUSES == ("correct", "partial", "incorrect", "invalid", "missing", "undecided")


def test_verdict_details_have_metric_error_threshold_near_miss():
    v = grade("scalar", "0.5032", 0.5)
    assert v.status == "incorrect"
    assert set(v.details) >= {"metric", "error", "threshold", "near_miss"}
    assert v.details["near_miss"] is True
    assert v.message == "|Δ| = 3.2e-3 > 2.5e-3"


# ---------------------------------------------------------------- scalar (B1, B2)

def test_scalar_accepts_expressions_and_tolerance_boundary():
    assert grade("scalar", "sqrt(3)/2", math.sqrt(3) / 2).ok
    assert grade("scalar", "0.866", math.sqrt(3) / 2).ok
    # exactly at max(atol, rtol·|t|) is accepted; just beyond is not
    assert grade("scalar", "1.001", 1.0, tolerance={"atol": 1e-3, "rtol": 0}).ok
    assert not grade("scalar", "1.0011", 1.0, tolerance={"atol": 1e-3, "rtol": 0}).ok
    assert grade("scalar", "205", 200.0, tolerance={"atol": 1e-3, "rtol": 0.025}).ok
    assert grade("scalar", "1e-17", 0.0).ok           # near-zero key vs a computed zero


def test_scalar_rounded_answers_and_too_few_sig_figs():
    tol = {"atol": 1e-9, "rtol": 1e-4}
    v = grade("scalar", "0.00298", 0.0029809, tolerance=tol)
    assert v.ok and "correctly rounded to 5 decimals" in v.message
    v = grade("scalar", "0.003", 0.0029809, tolerance=tol)
    assert v.status == "incorrect" and v.hint == "give at least 3 significant figures"


def test_scalar_text_is_kept_1200_vs_12():
    assert precision_of("1.200") == (3, 4)
    assert precision_of("1.2") == (1, 2)
    assert precision_of("2.98e-3") == (5, 3)


def test_integer_kind():
    assert grade("integer", "6", 6).ok
    assert grade("integer", 6, 6).ok
    assert grade("integer", "5", 6).status == "incorrect"
    assert grade("integer", "2.5", 6).status == "invalid"


# ---------------------------------------------------------------- angles (C1, C2)

@pytest.mark.parametrize("raw,key,tol", [("359.95", -0.05, 0.1), ("190", -170, 0.1), ("180.2", -179.9, 0.5),
                                         ("pi/6", 30, 0.1), ("30deg", 30, 0.1), ("0.5236rad", 30, 0.1)])
def test_angle_modulo_360(raw, key, tol):
    assert grade("angle", raw, math.radians(key), tolerance={"deg": tol}).ok


def test_angle_tolerance_is_absolute_not_relative():
    v = grade("angle", "300.2", math.radians(300))
    assert v.status == "incorrect" and "0.1°" in v.message


def test_angle_looks_like_radians_and_degrees():
    v = grade("angle", "0.5236", math.radians(30))
    assert v.code == "unit.radians" and "looks like radians" in v.hint
    v = grade("angle", "30", math.radians(30), unit="rad")
    assert v.code == "unit.degrees" and "looks like degrees" in v.hint
    # an explicit unit wins: no "looks like" hint, but the factor is still named
    v = grade("angle", "0.5236deg", math.radians(30))
    assert "looks like" not in v.hint and v.code == "unit.radians"


# ---------------------------------------------------------------- vectors and matrices

def test_vector_names_offending_entries():
    v = grade("vector", "[1, 2.5, 3]", np.array([1.0, 2, 3]))
    assert v.status == "incorrect" and "wrong: 2 (1 of 3)" in v.message
    assert v.details["entries"] == ["2"]
    assert grade("vector", "[1 2]", np.array([1.0, 2, 3])).status == "invalid"


def test_matrix_per_entry_and_shape():
    key = np.array([[1.0, 2], [3, 4]])
    assert grade("matrix", "[1 2; 3 4]", key).ok
    assert grade("matrix", [[1, 2], [3, 4]], key).ok            # TOML nested arrays
    v = grade("matrix", "[1 2; 3 5]", key)
    assert v.details["entries"] == ["(2,2)"] and "(2,2)" in v.message
    v = grade("matrix", "[1 2 0; 3 4 0]", key)
    assert v.status == "invalid" and "2×2" in v.message and "2×3" in v.message


# ---------------------------------------------------------------- rotations and transforms (C3, C4)

def test_rotation_rounded_passes_reflection_and_non_orthonormal_explained():
    R = Rz(30)
    assert grade("rotation", mat_text(R, 3), R).ok
    bad = R.copy()
    bad[:, 0] *= -1
    v = grade("rotation", mat_text(bad), R)
    assert v.status == "incorrect" and "reflection" in v.message and v.code == "R.left_handed"
    v = grade("rotation", mat_text(2 * R), R)
    assert "not a rotation" in v.message


def test_transform_parts_and_3x4():
    T = T_of(Rz(30), [1, 2, 3])
    assert grade("transform", mat_text(T), T).ok
    v = grade("transform", mat_text(T[:3]), T)
    assert v.status == "invalid" and "[0 0 0 1]" in v.message
    T2 = T.copy()
    T2[3] = [0, 0, 1, 1]
    assert "last row" in grade("transform", mat_text(T2), T).message
    T3 = T.copy()
    T3[:3, 3] = [1, 2, 4]
    v = grade("transform", mat_text(T3), T)
    assert v.status == "partial" and v.score == 0.5 and "position" in v.hint


# ---------------------------------------------------------------- angle triples (C5)

def test_angles_both_branches_through_the_rotation():
    t = np.radians([30, 45, 60])
    R = matrix_from_angles(t, "zyz", "moving")
    for sol in angles_from_matrix(R, "zyz", "moving"):
        raw = "[" + ", ".join(f"{x:.6f}" for x in np.degrees(sol.values)) + "]"
        assert grade("angles", raw, t, convention="zyz").ok


def test_angles_gimbal_family_any_member():
    t = np.radians([10, 90, 20])      # RPY pitch 90°: only φ − η... is determined
    R = matrix_from_angles(t, "zyx", "moving")
    sol = angles_from_matrix(R, "zyx", "moving")[0]
    raw = "[" + ", ".join(f"{x:.6f}" for x in np.degrees(sol.values)) + "]"
    assert grade("angles", raw, t, convention="rpy").ok
    shifted = np.degrees(t) + np.array([25, 0, 25])    # φ and η moved together
    assert grade("angles", "[" + ", ".join(map(str, shifted)) + "]", t, convention="rpy").ok


def test_angles_other_convention_is_named():
    t = np.radians([30, 45, 60])
    R = matrix_from_angles(t, "zyz", "moving")
    s = np.degrees(angles_from_matrix(R, "zyx", "moving")[0].values)
    v = grade("angles", "[" + ", ".join(f"{x:.6f}" for x in s) + "]", t, convention="zyz")
    assert v.status == "incorrect" and v.code == "angles.convention" and "ZYX" in v.hint


def test_joint_angles_without_convention_mod_360():
    t = np.radians([10, -20, 30])
    assert grade("angles", "[370, -20, 30]", t).ok
    assert grade("angles", "[10, 20, 30]", t).details["entries"] == ["2"]


# ---------------------------------------------------------------- quaternion, axis-angle (C6, C7)

def test_quaternion_sign_order_conjugate():
    q = np.array([math.cos(math.pi / 8), 0, 0, math.sin(math.pi / 8)])
    assert grade("quaternion", "[0.92388, 0, 0, 0.382683]", q).ok
    assert grade("quaternion", "[-0.92388, 0, 0, -0.382683]", q).ok
    assert grade("quaternion", "[0, 0, 0.382683, 0.92388]", q).code == "Q.scalar_last"
    assert grade("quaternion", "[0.92388, 0, 0, -0.382683]", q).code == "Q.conjugate"
    v = grade("quaternion", "[1.84776, 0, 0, 0.765367]", q)      # 2q: partial (issue 8 item 6)
    assert v.status == "partial" and v.code == "Q.not_unit" and "not normalised: |q| = 2" in v.hint


@pytest.mark.parametrize("raw", ["[0,0,1], 90deg", "[0,0,-1], -90deg", "[0,0,1], 450deg",
                                 {"axis": "[0, 0, 1]", "angle": "90"}])
def test_axis_angle_equivalences(raw):
    assert grade("axis_angle", raw, (np.array([0.0, 0, 1]), math.pi / 2)).ok


def test_axis_angle_theta_zero_any_axis_and_pi_either_sign():
    assert grade("axis_angle", "[1,0,0], 0deg", (np.array([0.0, 0, 1]), 0.0)).ok
    assert grade("axis_angle", "[0,0,-1], 180deg", (np.array([0.0, 0, 1]), math.pi)).ok
    assert grade("axis_angle", "[0,0,1], -90deg", (np.array([0.0, 0, 1]), math.pi / 2)).code == "K.opposite"


# ---------------------------------------------------------------- solution sets (D1, D2)

def test_solution_set_any_order_and_missing_branch_named():
    key = [np.radians([10, 20, 30]), np.radians([190, -20, 210]), np.radians([0, 0, 0]), np.radians([90, 0, 0])]
    labels = ["elbow up", "elbow down", "home", "turned"]
    v = grade("solution_set", ["[90, 0, 0]", "[10, 20, 30]"], key, element="angles", labels=labels)
    assert v.status == "partial" and v.score == 0.5
    assert "elbow down" in v.hint and "home" in v.hint
    assert "190" not in v.hint                       # the missing value is not revealed
    v = grade("solution_set", ["[190, -20, 210]", "[10, 20, 30]", "[0,0,0]", "[90,0,0]"], key, element="angles")
    assert v.ok


def test_solution_set_extras_cost_credit_and_duplicates_count_once():
    key = [np.array([1.0, 0]), np.array([0.0, 1])]
    v = grade("solution_set", ["[1, 0]", "[0, 1]", "[5, 5]"], key, element="vector")
    assert v.status == "partial" and abs(v.score - 2 / 3) < 1e-9
    v = grade("solution_set", ["[1, 0]", "[1, 0]"], key, element="vector")
    assert v.score == 0.5


def test_optimal_matching_beats_greedy():
    # student 0 matches both keys, student 1 only key 0: greedy (0->0) leaves 1 unmatched
    adj = [[True, True], [True, False]]
    m = max_matching(adj)
    assert sorted(m) == [0, 1]
    key = [np.array([0.0]), np.array([0.004])]
    v = grade("solution_set", ["[0.002]", "[-0.002]"], key, element="vector", tolerance={"atol": 0.003})
    assert v.ok


def test_solution_set_verified_by_a_hook():
    key = [np.array([1.0, 0]), np.array([0.0, 1])]
    part = P("solution_set", element="vector")
    ctx = kinds.Ctx(part, None, verify=lambda v: abs(np.linalg.norm(v) - 1) < 1e-3)
    s = kinds.parse("solution_set", ["[1, 0]", "[0.6, 0.8]"], ctx)
    assert compare("solution_set", s, key, ctx).ok


# ---------------------------------------------------------------- polynomial, choice, yesno

def test_polynomial_reversed_and_leading_zero():
    assert grade("polynomial", "[0, 1, 0, -3]", np.array([1.0, 0, -3])).ok
    v = grade("polynomial", "[-3, 0, 1]", np.array([1.0, 0, -3]))
    assert v.code == "poly.order"
    assert grade("polynomial", "[-3, 0, 1]", np.array([-3.0, 0, 1]), order="ascending").ok


def test_choice_and_yesno():
    choices = {"sum": {"en": "θ1 + θ3"}, "difference": {"en": "θ1 − θ3"}}
    assert grade("choice", "Sum", "sum", choices=choices).ok
    assert grade("choice", "difference", "sum", choices=choices).status == "incorrect"
    assert grade("choice", "product", "sum", choices=choices).status == "invalid"
    for yes in ("yes", "да", "True", True):
        assert grade("yesno", yes, True).ok
    for no in ("no", "не", "false", False):
        assert grade("yesno", no, True).status == "incorrect"
    assert grade("yesno", "maybe", True).status == "invalid"


# ---------------------------------------------------------------- symbolic (E1-E4)

def test_symbolic_shorthand_equivalence_and_counterexample():
    vars_ = {"theta1": "angle", "theta2": "angle", "l1": "length", "l2": "length"}
    assert grade("symbolic", "c1*c2 - s1*s2", "cos(theta1 + theta2)", variables=vars_).ok
    assert grade("symbolic", "c12", "cos(th1)*cos(q2) - sin(theta1)*sin(theta2)", variables=vars_).ok
    v = grade("symbolic", "l1*c1 - l2*c12", "l1*cos(theta1) + l2*cos(theta1+theta2)", variables=vars_)
    assert v.status == "incorrect" and "theta1 = " in v.message and "counterexample" in v.details


def test_symbolic_atan_vs_atan2_quadrant():
    vars_ = {"x": [-2, 2], "y": [-2, 2]}
    v = grade("symbolic", "atan(y/x)", "atan2(y, x)", variables=vars_)
    assert v.status == "incorrect" and v.code == "angle.atan"


def test_symbolic_unknown_variable_is_invalid_with_suggestion():
    v = grade("symbolic", "cos(theta4)", "cos(theta1)", variables={"theta1": "angle"})
    assert v.status == "invalid" and "not a variable" in v.message


def test_symbolic_matrix_names_the_wrong_entry():
    key = [["c1", "-s1"], ["s1", "c1"]]
    opts = {"variables": {"theta1": "angle"}}
    assert grade("symbolic_matrix", [["cos(q1)", "-sin(q1)"], ["sin(q1)", "cos(q1)"]], key, **opts).ok
    assert grade("symbolic_matrix", "[c1 -s1; s1 c1]", key, **opts).ok
    v = grade("symbolic_matrix", [["c1", "s1"], ["s1", "c1"]], key, **opts)
    assert v.status == "incorrect" and v.details["entries"] == ["(1,2)"]
    assert grade("symbolic_matrix", [["c1", "s1"]], key, **opts).status == "invalid"


def test_symbolic_undefined_key_everywhere_is_undecided_not_wrong():
    v = grade("symbolic", "x", "sqrt(-1 - x*x)", variables={"x": [-1, 1]})
    assert v.status == "undecided"


def test_symbolic_proof_is_optional_and_bounded():
    v = grade("symbolic", "c1*c2 - s1*s2", "cos(theta1+theta2)", variables={"theta1": "angle", "theta2": "angle"},
              prove=True)
    assert v.ok and v.message in ("equivalent (proved)", "equivalent (numerically, 12 points)")


def test_numeric_grading_does_not_import_sympy():
    import subprocess

    code = ("import sys, numpy as np\n"
            "from robocalc.checker import kinds, compare, grading, answers, gradebook, feedback\n"
            "from robocalc.checker.bank import Part\n"
            "p = Part(id='a', kind='rotation', prompt={}, key_spec={'value': 0})\n"
            "v = compare.grade_value('rotation', '[1 0 0; 0 1 0; 0 0 1]', np.eye(3), kinds.Ctx(p, None))\n"
            "assert v.ok\n"
            "print('sympy' in sys.modules)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_every_kind_has_a_comparison():
    for k in kinds.REGISTRY.values():
        assert all(callable(f) for f in (k.parse, k.compare, k.literal, k.to_raw, k.how_to_write)), k.name
        assert set(k.title) == {"en", "mk"} and len(k.doc) == 3, k.name
    assert kinds.KINDS == tuple(kinds.REGISTRY)


def test_messages_in_macedonian():
    from robocalc import i18n
    i18n.set_lang("mk")
    try:
        v = grade("transform", mat_text(np.eye(4)[:3]), np.eye(4))
        assert "последниот ред" in v.message
    finally:
        i18n.set_lang(None)


# ---------------------------------------------------------------- properties

from hypothesis import given, strategies as st  # noqa: E402

angles3 = st.tuples(*[st.floats(-179, 179, allow_nan=False)] * 3)


@given(angles3, st.sampled_from(["zyz", "zyx", "zxz", "zxy", "xyz"]), st.sampled_from(["moving", "fixed"]))
def test_every_branch_of_any_rotation_is_accepted(a, seq, axes):
    t = np.radians(a)
    R = matrix_from_angles(t, seq, axes)
    for sol in angles_from_matrix(R, seq, axes):
        raw = "[" + ", ".join(repr(float(x)) for x in np.degrees(sol.values)) + "]"
        assert grade("angles", raw, t, convention=seq, axes=axes).ok


@given(st.floats(-720, 720, allow_nan=False), st.integers(-3, 3))
def test_angle_is_periodic(a, k):
    assert grade("angle", repr(a + 360 * k), math.radians(a)).ok


@given(st.floats(-1e3, 1e3, allow_nan=False), st.floats(0, 0.999))
def test_scalar_within_threshold_is_correct(t, frac):
    thr = max(1e-3, 5e-3 * abs(t))
    assert grade("scalar", repr(t + frac * thr), t).ok


def test_angle_rounded_too_coarsely_gets_more_digits_hint():
    v = grade("angle", "63", math.radians(63.4349), tolerance={"deg": 0.05})
    assert v.status == "incorrect" and v.code == "precision"


def test_empty_answers_are_missing():
    from robocalc.checker.answers import build_submission
    from robocalc.checker.bank import load_bank
    from robocalc.checker.grading import grade_submission

    bank = load_bank(__import__("pathlib").Path(__file__).parents[1] / "data" / "checker" / "bank")
    sub = build_submission({"answers": {"ex-9.1": {"a": "", "d": []}}}, "x.toml", bank)
    res = grade_submission(sub, bank, answered_only=True)
    assert {p.part: p.verdict.status for p in res.parts} == {"a": "missing", "b": "missing", "c": "missing",
                                                             "d": "missing"}


def test_toml_arrays_of_strings_and_numbers():
    assert grade("vector", ["1/2", "sqrt(3)/2", 0], np.array([0.5, math.sqrt(3) / 2, 0])).ok
    assert grade("matrix", [["1", "0"], [0, "cos(0)"]], np.eye(2)).ok
    assert grade("angles", ["30deg", 45, "pi/3"], np.radians([30, 45, 60])).ok
    assert grade("vector", [1, True, 3], np.array([1.0, 1, 3])).status == "invalid"


# ---------------------------------------------------------------- the registry (issue 7)

JOINTS_BANK = Path(__file__).parents[1] / "data" / "checker" / "joints"


def test_joints_prismatic_entry_is_a_length():
    p = P("joints", joint_types="RP")
    v = kinds.parse("joints", "[126.87, 5]", kinds.Ctx(p, None))
    assert v[0] == pytest.approx(math.radians(126.87)) and v[1] == pytest.approx(5.0)
    assert kinds.key_to_raw("joints", np.array([math.radians(126.869897646), 5.0]), p) == "[126.869897646, 5]"
    assert kinds.literal("joints", [126.869897646, 5], {"joint_types": "RP"})[1] == 5.0
    assert grade("joints", "[126.87, 5]", np.array([math.radians(126.869897646), 5.0]), joint_types="RP").ok
    assert not grade("joints", "[126.87, 5.5]", np.array([math.radians(126.869897646), 5.0]), joint_types="RP").ok


def test_check_grades_a_right_answer_to_an_rp_joint_part_correct(cli, tmp_path, monkeypatch):
    monkeypatch.setenv("ROBOCALC_EXERCISES", str(JOINTS_BANK))
    good = tmp_path / "good.toml"
    good.write_text('[student]\nid = "s"\n\n[answers."ex-9.5"]\na = "[126.87, 5]"\nb = ["[126.87, 5]"]\n',
                    encoding="utf-8")
    r = cli(f"check {good} --json")
    assert r.code == 0, r.out + r.err
    rows = {row["part"]: row for row in json.loads(r.out)["value"]}
    assert rows["a"]["kind"] == "joints" and rows["a"]["status"] == "correct"
    assert rows["b"]["status"] == "correct"
    bad = tmp_path / "bad.toml"
    bad.write_text('[student]\nid = "s"\n\n[answers."ex-9.5"]\na = "[126.87, 0.0873]"\n', encoding="utf-8")
    r = cli(f"check {bad} --json")
    assert r.code != 0
    assert json.loads(r.out)["value"][0]["status"] == "incorrect"
    # the key of a joints part writes the prismatic entry as a length, and grades itself correct
    key = tmp_path / "key.toml"
    assert cli(f"key --out {key}").code == 0
    assert 'a = "[126.869897646, 5]"' in key.read_text(encoding="utf-8")
    assert cli(f"check {key}").code == 0


def test_bank_accepts_exactly_the_registered_kinds():
    from robocalc.checker.bank import exercise_from_dict, validate_exercise

    def ex(kind, **opts):
        part = {"id": "a", "kind": kind, "prompt": {"en": "x", "mk": "x"}, "key": {"value": 1}, **opts}
        return exercise_from_dict({"id": "ex-9.9", "number": "9.9", "type": "exercise", "chapter": 9,
                                   "title": {"en": "t", "mk": "t"}, "statement": {"en": "s", "mk": "s"},
                                   "parts": [part]})

    assert any("unknown kind 'vectors'" in p for p in validate_exercise(ex("vectors"), check_ops=False))
    for name in kinds.KINDS:
        assert not any("unknown kind" in p for p in validate_exercise(ex(name), check_ops=False)), name
    assert not validate_exercise(ex("solution_set", element="joints", labels=["one"]), check_ops=False)
    assert "joints" in kinds.element_kinds() and "choice" not in kinds.element_kinds()


def test_docs_table_lists_exactly_the_registered_kinds():
    text = (Path(__file__).parents[2] / "docs" / "exercise-format.md").read_text(encoding="utf-8")
    start = text.index("| kind | key value (Python)")
    table = text[start:text.index("\n\n", start)]
    assert [row.split("|")[1].strip() for row in table.splitlines()[2:]] == list(kinds.KINDS)
    assert table == kinds.docs_table(), "regenerate: python -c 'from robocalc.checker import kinds; " \
                                        "print(kinds.docs_table())'"


def test_how_to_write_comes_from_the_kind():
    from robocalc.cli.exercise import how_to_write

    assert how_to_write(P("joints", joint_types="RP")).startswith("joint values [R, P]")
    assert how_to_write(P("angle", unit="rad")) == "an angle in radians, e.g. 1.107"
    assert kinds.title("axis_angle") == "axis and angle"


# ---------------------------------------------------------------- regressions from grading realistic student answers

_ROUNDED = {          # every number to 3 significant figures, as a student rounds
    ("ex-2.2", "b"): ["[42.0, 33.7]", "[-42.0, 214]"],
    ("example-2.16", "b"): ["[60.8, 63.4]", "[-60.8, 243]"],
    ("example-2.19", "b"): ["[97.8, 20.7, 40.9]", "[-82.2, 159, -139]"],
    ("example-2.26", "c"): ["[127, 5.00]"],
    ("example-2.27", "a"): ["[30.0, 20.0, 50.0]", "[30.0, 62.4, -50.0]", "[-150, 160, -50.0]", "[-150, 118, 50.0]"],
    ("example-2.28", "a"): ["[30.0, 60.0, 0.800, 40.0, 50.0, 20.0]", "[30.0, 60.0, 0.800, -140, -50.0, -160]",
                            "[-118, -60.0, 0.800, 177, 40.8, 57.3]", "[-118, -60.0, 0.800, -3.19, -40.8, -123]"],
    ("example-2.6", "a"): "[0.333, -0.667, -0.667], 73.7deg",
}



def test_answers_correctly_rounded_to_three_significant_figures_are_right(cli, tmp_path):
    """213.69° written 214 (3 s.f.) is correctly rounded: in an angle triple compared through its
    rotation, a joint tuple, an IK solution set; the axis-angle of example 2.6 to 3 s.f. too."""
    answers: dict = {}
    for (eid, pid), v in _ROUNDED.items():
        answers.setdefault(eid, {})[pid] = v
    _, parts = _check(cli, tmp_path, answers)
    for k in _ROUNDED:
        assert parts[k]["status"] == "correct", parts[k]



def test_angles_rounded_too_coarsely_or_clearly_wrong_still_fail(cli, tmp_path):
    # two significant figures are not enough; one degree off is wrong, however it is written
    _, parts = _check(cli, tmp_path, {"example-2.15": {"b": "63"}, "example-2.16": {"b": ["[61, 63]", "[-61, 243]"]},
                                      "example-2.26": {"c": ["[128, 5]"]}})
    assert parts[("example-2.15", "b")]["status"] == "incorrect"
    assert parts[("example-2.15", "b")]["code"] == "precision"
    assert parts[("example-2.16", "b")]["status"] != "correct"
    assert parts[("example-2.26", "c")]["status"] == "incorrect"
    _, parts = _check(cli, tmp_path, {"example-2.15": {"b": "243"}})
    assert parts[("example-2.15", "b")]["status"] == "incorrect"



def test_rounding_allowance_is_per_angle_not_a_looser_rotation_tolerance(cli, tmp_path):
    """Three integer angles may each be off by 0.5°, but one angle 1° off is wrong (a tolerance
    on the rotation of the sum of the roundings accepted 216 for 215.0)."""
    _, parts = _check(cli, tmp_path, {"2.4": {"b": ["[35.0, 50.0, 0]", "[216, 130, 180]"]},
                                      "2.5": {"b": ["[35.0, 50.0, 0]", "[215, -50.0, 181]"]}})
    assert parts[("ex-2.4", "b")]["status"] == "partial"
    assert parts[("ex-2.5", "b")]["status"] == "partial"
    _, parts = _check(cli, tmp_path, {"2.4": {"b": ["[35.0, 50.0, 0]", "[215, 130, 180]"]}})
    assert parts[("ex-2.4", "b")]["status"] == "correct"



def test_all_branches_in_one_string_are_read_as_a_solution_set(cli, tmp_path):
    """b = "[35, 50, 0], [215, 130, 180]" (every branch in one string) was invalid ("expected a
    vector, got a 2×3 matrix"); a single matrix answer is still one solution."""
    _, parts = _check(cli, tmp_path, {
        "ex-2.4": {"b": "[[35, 50, 0], [215, 130, 180]]"},
        "ex-2.5": {"b": "[35, 50, 0], [215, -50, 180]"},
        "example-2.17": {"b": "[30 45 60; 210 -45 240]"},
        "example-2.16": {"b": "[60.8deg, 63.4deg], [-60.8, 243]"},
        "example-2.3": {"a": "[0.866 0 0.5 7; 0.5 0 -0.866 4; 0 1 0 9; 0 0 0 1]"},
        "example-2.27": {"a": "[30, 20, 50], [30, 62.4, -50"},
    })
    for k in [("ex-2.4", "b"), ("ex-2.5", "b"), ("example-2.17", "b"), ("example-2.16", "b")]:
        assert parts[k]["status"] == "correct", parts[k]
    assert parts[("example-2.3", "a")]["status"] == "partial"          # one of the two frames
    assert parts[("example-2.27", "a")]["status"] == "invalid"
    assert "solution 2" in parts[("example-2.27", "a")]["message"]



def test_a_triple_given_twice_is_not_both_euler_or_rpy_branches(cli, tmp_path):
    """Both RPY (or ZYZ) branches describe one rotation, and a triple is compared through its
    rotation: [35, 50, 0] written twice (or as [35, 50, 360]) matched both branches and scored
    full marks; one triple of the second branch was told the second branch was missing."""
    _, parts = _check(cli, tmp_path, {"2.4": {"b": ["[35, 50, 0]", "[35, 50, 360]"]},
                                      "2.5": {"b": ["[35, 50, 0]", "[35, 50, 0]"]},
                                      "example-2.17": {"b": ["[210, -45, 240]"]}})
    for k in [("ex-2.4", "b"), ("ex-2.5", "b")]:
        assert parts[k]["status"] == "partial" and parts[k]["score"] == 0.5, parts[k]
        assert "solution 2 repeats a branch already given" in parts[k]["hint"]
    assert parts[("ex-2.4", "b")]["hint"].startswith("missing: |ϑ| > 90°")
    assert parts[("example-2.17", "b")]["hint"] == "missing: θ ∈ (0°, 180°)"
    _, parts = _check(cli, tmp_path, {"2.4": {"b": ["[215, 130, 180]"]},
                                      "2.5": {"b": ["[215, -50, 180]", "[35, 50, 0]"]}})
    assert parts[("ex-2.4", "b")]["hint"] == "missing: ϑ ∈ (−90°, 90°)"
    assert parts[("ex-2.5", "b")]["status"] == "correct"



def test_verified_ik_solutions_do_not_count_a_listed_branch_again():
    """With verify = "fk", a tuple that repeats a listed branch with θ + 360° reaches the target
    too, and was counted as a further, unlisted solution (full marks with one branch)."""
    import math

    import numpy as np

    from robocalc.checker import kinds
    from robocalc.checker.compare import compare
    from robocalc.checker.bank import Part

    part = Part(id="a", kind="solution_set", prompt={}, key_spec={"value": 0}, labels=["up", "down"],
                options={"element": "angles"})
    key = [np.radians([30.0, 20.0]), np.radians([30.0, -20.0])]
    reach = lambda q: any(np.allclose(np.cos(q - k), 1) for k in key)      # "FK reaches the target"
    raw = ["[30, 20]", "[390, 20]"]
    ctx = kinds.Ctx(part, raw, verify=reach)
    v = compare("solution_set", kinds.parse("solution_set", raw, ctx), key, ctx)
    assert v.status == "partial" and v.details["matched"] == 1 and "repeats" in v.hint
    assert math.isclose(v.score, 0.5)



def test_two_slightly_different_copies_of_one_triple_are_still_one_branch():
    """Near θ = 0 a ZYZ triple may trade φ for ψ and stay within the rotation tolerance while
    each angle moves more than the angle tolerance: two such copies are one branch, not both."""
    import numpy as np

    from robocalc.checker import kinds
    from robocalc.checker.compare import compare
    from robocalc.checker.bank import Part

    part = Part(id="b", kind="solution_set", prompt={}, key_spec={"value": 0}, labels=["θ > 0", "θ < 0"],
                tolerance={"rot": 0.25, "deg": 0.1}, options={"element": "angles", "convention": "zyz"})
    key = [np.radians([30.0, 10.0, 60.0]), np.radians([210.0, -10.0, 240.0])]
    raw = ["[30.5, 10, 59.5]", "[29.5, 10, 60.5]"]
    ctx = kinds.Ctx(part, raw)
    v = compare("solution_set", kinds.parse("solution_set", raw, ctx), key, ctx)
    assert v.status == "partial" and v.details["matched"] == 1 and "repeats" in v.hint
    raw = ["[30.5, 10, 59.5]", "[209.5, -10, 240.5]"]
    ctx = kinds.Ctx(part, raw)
    assert compare("solution_set", kinds.parse("solution_set", raw, ctx), key, ctx).ok



def test_yes_no_in_latin_transliteration(cli, tmp_path):
    """Macedonian students type да / не in Latin letters too ("Ne" was invalid)."""
    _, parts = _check(cli, tmp_path, {"ex-1.9": {"a": "Ne"}, "ex-1.2": {"a": "da", "b": "ne."}})
    assert all(p["status"] == "correct" for p in parts.values() if p["status"] != "missing")
    assert parts[("ex-1.9", "a")]["status"] == "correct"



def test_axis_angle_forms_and_the_format_message(cli, tmp_path):
    """The format message showed doubled braces ("{{ axis = ... }}"); k/θ names and a pair
    [axis, angle] are read too."""
    _, parts = _check(cli, tmp_path, {"example-2.6": {"a": {"x": "1"}}})
    msg = parts[("example-2.6", "a")]["message"]
    assert parts[("example-2.6", "a")]["status"] == "invalid" and "{ axis" in msg and "{{" not in msg
    for a in (["[1/3, -2/3, -2/3]", "73.74"], {"k": "[1/3, -2/3, -2/3]", "theta": "73.74"},
              {"l": [0.333, -0.667, -0.667], "angle": 73.7}):
        _, parts = _check(cli, tmp_path, {"example-2.6": {"a": a}})
        assert parts[("example-2.6", "a")]["status"] == "correct", (a, parts)
    _, parts = _check(cli, tmp_path, {"example-2.6": {"a": {"k": "[1/3, -2/3, -2/3]", "theta": "1.287"}}})
    assert parts[("example-2.6", "a")]["code"] == "unit.radians"



def test_greek_letters_name_the_variables_spelled_out(cli, tmp_path):
    """Example 2.18's variables are phi, theta, psi: cos(φ)·cos(ψ) − … was invalid ("'φ' is not a
    variable of this exercise") although θ1 is read as theta1."""
    a = [["cos(φ)*cos(ψ) - sin(φ)*sin(ψ)*cos(θ)", "-cos(φ)*sin(ψ) - sin(φ)*cos(ψ)*cos(θ)", "sin(φ)*sin(θ)"],
         ["sin(φ)*cos(ψ) + cos(φ)*sin(ψ)*cos(θ)", "-sin(φ)*sin(ψ) + cos(φ)*cos(ψ)*cos(θ)", "-cos(φ)*sin(θ)"],
         ["sin(ψ)*sin(θ)", "cos(ψ)*sin(θ)", "cos(θ)"]]
    _, parts = _check(cli, tmp_path, {"example-2.18": {"a": a}})
    assert parts[("example-2.18", "a")]["status"] == "correct", parts[("example-2.18", "a")]

