"""The bank's chapter-3 differential-operator exercises (§3.3–3.5): keys against the digest's
recomputation (ch3.md), both readings of exercises 3.2 and 3.4 accepted and named, typical mistakes
named, and the misprinted dT of exercise 3.2 handled by the operation."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from answer_check import _check

from robocalc.checker import ops
from robocalc.checker.bank import compute_accepted, compute_alternatives, load_bank

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def bank():
    return load_bank(ROOT / "exercises")


#: ch3.md §3–4 (numpy/sympy recomputation independent of robocalc)
DIGEST = {
    ("ex-3.1", "b"): [[0.694852, -0.719348, -0.01, -2.265012], [0.644222, 0.615938, 0.4567, 12.558339],
                      [-0.32298, -0.32298, 0.891, -4.34402], [0, 0, 0, 1]],
    ("ex-3.2", "a"): [0.02, 0.06, 0.04],
    ("ex-3.2", "b"): [0.01, 0.05, 0.03],
    ("ex-3.2", "c"): [[0, -0.0583, -0.01, -0.06168], [0.0583, 0, -0.00004, -0.02], [0.01, 0.00004, 0, 0.07206],
                      [0, 0, 0, 0]],
    ("ex-3.3", "b"): [[0, -0.3535, 0.0707, 0.9], [0.3535, 0, -0.1, 1.74629], [-0.0707, 0.1, 0, -0.26159],
                      [0, 0, 0, 0]],
    ("ex-3.4", "a"): [[1, 0, 0.05, 0.2], [0, 1, -0.1, 0.1], [-0.05, 0.1, 1, 0.3], [0, 0, 0, 1]],
    ("ex-3.4", "c"): [0.2, 0.1, 0.3],
    ("ex-3.4", "d"): [0.1, 0.05, 0],
    ("example-3.8", "a"): [[1, 0, 0, 6], [0, 1, -0.02, 3.92], [0, 0.02, 1, 8.12], [0, 0, 0, 1]],
    ("example-3.9", "a"): [0, -0.08, 0.12],
    ("example-3.10", "a"): [[1, 0, 0, -6], [0, 1, 0, -4], [0, 0, 1, -8], [0, 0, 0, 1]],
}


@pytest.mark.parametrize("eid,pid", sorted(DIGEST))
def test_key_matches_the_digest(bank, eid, pid):
    assert np.allclose(bank.key(eid)[pid], DIGEST[(eid, pid)], atol=2e-4)


def test_exercise_3_2_accepts_the_relative_reading(bank):
    acc = compute_accepted(bank["ex-3.2"], "a")
    assert np.allclose(acc["relative to T (ᵀd)"], [-0.06168, -0.02, 0.07206], atol=2e-4)
    acc = compute_accepted(bank["ex-3.2"], "b")
    assert np.allclose(acc["relative to T (ᵀδ)"], [0.00004, -0.01, 0.0583], atol=1e-5)


def test_exercise_3_2_with_the_printed_dT_is_corrected_by_the_operation(bank):
    g = bank["ex-3.2"].given
    printed = ops.call("differential.from_change", {"T": g["T"], "dT": g["dT_printed"], "what": "delta"})
    assert np.allclose(printed, bank.key("ex-3.2")["b"], atol=1e-6)


def test_exercise_3_4_accepts_the_post_multiplied_reading(bank):
    acc = compute_accepted(bank["ex-3.4"], "d")
    assert np.allclose(acc["relative to T1 (ᵀδ)"], [0.0933, -0.0616, 0], atol=1e-4)
    T1 = np.array([[0.5, -0.866, 0, 2], [0.866, 0.5, 0, 1], [0, 0, 1, 4], [0, 0, 0, 1]])
    T2 = np.array([[0.5, -0.866, 0.05, 2.4], [0.866, 0.5, -0.1, 0.7], [0.0616, 0.0933, 1, 4.3], [0, 0, 0, 1]])
    assert np.allclose(compute_accepted(bank["ex-3.4"], "a")["relative to T1 (T2 = T1·Q')"],
                       np.linalg.inv(T1) @ T2)


def test_typical_mistakes_are_named(bank):
    alts = compute_alternatives(bank["ex-3.4"], "b")
    assert np.allclose(alts["Q instead of Δ"], DIGEST[("ex-3.4", "a")], atol=1e-4)
    alts = compute_alternatives(bank["example-3.5"], "a")
    assert np.allclose(alts["the operator Δ instead of R(k, dθ)"], np.array(bank.key("example-3.5")["a"]) - np.eye(4))


def test_a_student_reading_relative_to_T_is_graded_correct_and_told_so(cli, tmp_path):
    r, parts = _check(cli, tmp_path, {"ex-3.2": {"a": "[-0.0617, -0.02, 0.0721]", "b": "[0.01, 0.05, 0.03]"},
                                      "ex-3.4": {"b": "[1 0 0.05 0.2; 0 1 -0.1 0.1; -0.05 0.1 1 0.3; 0 0 0 1]"}})
    assert parts[("ex-3.2", "a")]["status"] == "correct"
    assert "ᵀd" in str(parts[("ex-3.2", "a")])
    assert parts[("ex-3.2", "b")]["status"] == "correct"
    assert parts[("ex-3.4", "b")]["status"] != "correct"
    assert "Q instead of Δ" in str(parts[("ex-3.4", "b")]) or "Q = I + Δ" in str(parts[("ex-3.4", "b")])
