"""Partial-credit policy (issue 8 items 5, 6, 7): copying the given data earns nothing; a
non-unit quaternion is partial and carried forward; trig arguments meant as degrees are named.
Every test grades an answer file through `robocalc check`, as a student does."""

from __future__ import annotations

import math

from answer_check import _check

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
