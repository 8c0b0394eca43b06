"""Partial-credit policy (issue 8 items 5, 6, 7): copying the given data earns nothing; a
non-unit quaternion is partial and carried forward; trig arguments meant as degrees are named.
Every test grades an answer file through `robocalc check`, as a student does."""

from __future__ import annotations

import math

import numpy as np

from answer_check import _check

F = "[0 0 -1 5; 1 0 0 3; 0 -1 0 6; 0 0 0 1]"          # example 2.4's given frame
F_NEW = "[0 0 -1 10; 1 0 0 10; 0 -1 0 10; 0 0 0 1]"     # Trans(5, 7, 4)·F, the key
I4 = "[1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 0 1]"


# ---------------------------------------------------------------- item 5: the given data

def test_the_given_frame_unchanged_earns_nothing(cli, tmp_path):
    """example-2.4 (a) answered with F itself scored 0.5 'the rotation is right'."""
    _, parts = _check(cli, tmp_path, {"example-2.4": {"a": F}})
    p = parts[("example-2.4", "a")]
    assert p["status"] == "incorrect" and p["score"] == 0, p
    assert "given F" in p["hint"] and "no credit" in p["hint"], p["hint"]


def test_the_identity_earns_nothing(cli, tmp_path):
    """example-2.14 (a) answered with the identity (key Trans(4, 8, 5)): the rotation part is
    right only because the key's rotation is the identity."""
    _, parts = _check(cli, tmp_path, {"example-2.14": {"a": I4}})
    p = parts[("example-2.14", "a")]
    assert p["status"] == "incorrect" and p["score"] == 0, p
    assert "identity" in p["hint"], p["hint"]


def test_a_copied_position_earns_nothing_in_macedonian_too(cli, tmp_path):
    """example-2.14: the given point copied into the last column, the rotation wrong."""
    _, parts = _check(cli, tmp_path, {"example-2.14": {"a": "[0 -1 0 4; 1 0 0 8; 0 0 1 5; 0 0 0 1]"}},
                      "--lang mk")
    p = parts[("example-2.14", "a")]
    assert p["status"] == "incorrect" and p["score"] == 0, p
    assert "дадената вредност P" in p["hint"] and p["code"] == "T.copied", p["hint"]


def test_a_part_the_student_computed_still_earns_partial_credit(cli, tmp_path):
    """The policy takes credit only for a part equal to the given data: example 2.4 with the
    right position and a wrong rotation is still half right (the position was computed)."""
    _, parts = _check(cli, tmp_path, {"example-2.4": {"a": "[0 -1 0 10; 1 0 0 10; 0 0 1 10; 0 0 0 1]"}})
    p = parts[("example-2.4", "a")]
    assert p["status"] == "partial" and p["score"] == 0.5, p
    _, parts = _check(cli, tmp_path, {"example-2.4": {"a": F_NEW}})
    assert parts[("example-2.4", "a")]["status"] == "correct"


# ---------------------------------------------------------------- item 6: unit quaternions

def test_a_non_unit_quaternion_is_partial_and_carried_forward(cli, tmp_path):
    """example-2.21: q = [1, 0, 0, 1] points the right way but |q| = √2; b = [0, 2, 0] is
    exactly q·p·q̄ for that q (|q|² = 2 scales p), so (b) is carried forward."""
    _, parts = _check(cli, tmp_path, {"example-2.21": {"a": "[1, 0, 0, 1]", "b": "[0, 2, 0]"}})
    a, b = parts[("example-2.21", "a")], parts[("example-2.21", "b")]
    assert a["status"] == "partial" and a["score"] == 0.5 and a["code"] == "Q.not_unit", a
    assert "not normalised" in a["hint"] and "1.414" in a["hint"], a["hint"]
    assert b["status"] == "correct" and b["code"] == "ecf", b
    assert "consistent with your (a)" in b["message"]


def test_a_non_unit_quaternion_then_the_true_point_is_right(cli, tmp_path):
    _, parts = _check(cli, tmp_path, {"example-2.21": {"a": "[2, 0, 0, 2]", "b": "[0, 1, 0]"}})
    assert parts[("example-2.21", "a")]["status"] == "partial"
    assert parts[("example-2.21", "b")]["status"] == "correct"
    assert parts[("example-2.21", "b")].get("code") != "ecf"


def test_a_unit_quaternion_and_its_rounding_stay_correct(cli, tmp_path):
    c = math.sqrt(0.5)
    _, parts = _check(cli, tmp_path, {"example-2.21": {"a": f"[{c}, 0, 0, {c}]", "b": "[0, 1, 0]"}})
    assert parts[("example-2.21", "a")]["status"] == "correct"
    _, parts = _check(cli, tmp_path, {"example-2.21": {"a": "[0.707, 0, 0, 0.707]"}})
    assert parts[("example-2.21", "a")]["status"] == "correct"


def test_a_wrong_non_unit_quaternion_is_not_partial(cli, tmp_path):
    _, parts = _check(cli, tmp_path, {"example-2.21": {"a": "[1, 0, 1, 0]"}})
    p = parts[("example-2.21", "a")]
    assert p["status"] == "incorrect" and p["score"] == 0, p


# ---------------------------------------------------------------- item 7: cos(30) in radians

ROT30 = "[cos(30) -sin(30) 0 6; sin(30) cos(30) 0 8; 0 0 1 4; 0 0 0 1]"


def test_cos_30_read_as_radians_is_named(cli, tmp_path):
    """example-2.2 (a): cos(30) is cos of 30 radians; the verdict stays wrong, and the
    feedback says why (it used to be 'half wrong' with no word)."""
    _, parts = _check(cli, tmp_path, {"example-2.2": {"a": ROT30}})
    p = parts[("example-2.2", "a")]
    assert p["status"] == "incorrect" and p["code"] == "trig.radians", p
    assert "cos(30) reads 30 as radians" in p["hint"] and "cosd(30)" in p["hint"], p["hint"]
    _, parts = _check(cli, tmp_path, {"example-2.2": {"a": ROT30}}, "--lang mk")
    assert "радијани" in parts[("example-2.2", "a")]["hint"]


def test_degree_trig_functions_are_right(cli, tmp_path):
    _, parts = _check(cli, tmp_path, {"example-2.2": {
        "a": "[cosd(30) -sind(30) 0 6; sind(30) cosd(30) 0 8; 0 0 1 4; 0 0 0 1]"}})
    assert parts[("example-2.2", "a")]["status"] == "correct"


def test_trig_radians_in_a_toml_array(cli, tmp_path):
    """The rule reads a matrix written as a TOML array of texts as well."""
    rows = [["cos(30)", "-sin(30)", "0", "6"], ["sin(30)", "cos(30)", "0", "8"], [0, 0, 1, 4], [0, 0, 0, 1]]
    _, parts = _check(cli, tmp_path, {"example-2.2": {"a": rows}})
    assert parts[("example-2.2", "a")]["code"] == "trig.radians"


def test_a_wrong_answer_with_trig_is_not_called_radians(cli, tmp_path):
    """Read as degrees it is still wrong (the rotation's sense): no trig.radians."""
    _, parts = _check(cli, tmp_path, {"example-2.2": {
        "a": "[cos(30) sin(30) 0 6; -sin(30) cos(30) 0 8; 0 0 1 4; 0 0 0 1]"}})
    assert parts[("example-2.2", "a")].get("code") != "trig.radians"
    _, parts = _check(cli, tmp_path, {"example-2.2": {
        "a": "[cos(pi/3) -sin(pi/3) 0 6; sin(pi/3) cos(pi/3) 0 8; 0 0 1 4; 0 0 0 1]"}})
    assert parts[("example-2.2", "a")].get("code") != "trig.radians"


def test_trig_radians_in_a_scalar_answer():
    """A scalar written as 8*cos(30) (8·cos 30° wanted)."""
    from robocalc.checker import kinds
    from robocalc.checker.bank import Part
    from robocalc.checker.compare import compare

    part = Part(id="a", kind="scalar", prompt={}, key_spec={"value": 0})
    raw = "8*cos(30)"
    v = compare("scalar", 8 * math.cos(30), 8 * math.cos(math.radians(30)), kinds.Ctx(part, raw))
    assert v.status == "incorrect" and v.code == "trig.radians", v
    raw = "[8*cos(30), 8*sin(30), 0]"
    part = Part(id="a", kind="vector", prompt={}, key_spec={"value": 0})
    t = np.array([8 * math.cos(math.radians(30)), 4, 0])
    v = compare("vector", np.array([8 * math.cos(30), 8 * math.sin(30), 0]), t, kinds.Ctx(part, raw))
    assert v.code == "trig.radians" and "cos(30)" in v.hint, v
