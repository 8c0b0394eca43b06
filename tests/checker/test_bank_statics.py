"""§4.5–4.6 in the bank: examples 4.11 and 4.9b, exercises 4.6 and 4.8, keys computed by
checker/ops/statics.py against the values of ch4.md and ch4-review.md, and the readings and
mistakes they name."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from robocalc.checker import ops
from robocalc.checker.bank import compute_accepted, compute_alternatives, load_bank
from robocalc.checker.grading import grade_exercise

ROOT = Path(__file__).resolve().parents[2]
R2 = math.sqrt(2)


@pytest.fixture(scope="module")
def bank():
    return load_bank(ROOT / "exercises")


def _grade(bank, eid, answers):
    return {r.part: r.verdict for r in grade_exercise(bank[eid], answers, bank)}


def test_keys_are_the_digests_values(bank):
    assert np.allclose(bank.key("example-4.11")["a"], [20, -250, 0, 0, -20, 0])
    k = bank.key("example-4.9b")
    assert np.allclose(k["a"], [0, 35, 60]) and np.allclose(k["b"], [0, 15, 0, 35, 0, 60])
    k = bank.key("ex-4.6")
    assert np.allclose(k["a"], [102.5, 25, -25])
    assert np.allclose(k["b"], [20, 3.535, 17.675, 25, -90.1425, 54.7925])
    k = bank.key("ex-4.8")
    assert np.allclose(k["a"], [[-7 * R2, -2 * R2, -2 * R2], [-7 - 3 * R2, -7 + 2 * R2, 2 * R2]])
    assert np.allclose(k["b"], [14 - 64 * R2, 14 - 24 * R2, -24 * R2])


def test_example_4_11_names_the_printed_J_F(bank):
    alt = compute_alternatives(bank["example-4.11"], bank["example-4.11"].parts[0])
    assert np.allclose(alt["J·F instead of JᵀF"], [10, 0, 0, 20, -20, 0])
    v = _grade(bank, "example-4.11", {"a": "[10, 0, 0, 20, -20, 0]"})["a"]
    assert v.status == "incorrect" and v.code == "book.printed"


def test_exercise_4_6_accepts_the_exact_and_the_jacobian_readings(bank):
    ex = bank["ex-4.6"]
    acc = compute_accepted(ex, ex.parts[1])
    assert np.allclose(acc["exact √2/2 for 0.707"], [20, 5 * R2 / 2, 25 * R2 / 2, 25, -255 * R2 / 4, 155 * R2 / 4])
    for answer in ("[20, 3.5355, 17.6777, 25, -90.1561, 54.8008]", "[20, 3.5361, 17.6803, 25, -90.1697, 54.8091]"):
        assert _grade(bank, "ex-4.6", {"b": answer})["b"].status == "correct", answer
    # the moment left at the reference origin: ᴬm = Rᵀm
    v = _grade(bank, "ex-4.6", {"b": "[20, 3.535, 17.675, 40, -7.07, 21.21]"})["b"]
    assert v.status == "incorrect" and "not m alone" in v.hint, v


def test_exercise_4_8_names_the_absolute_angle_reading(bank):
    """ch4-review.md item 3: absolute angles give J = [[−7.071, −4.950, 2.828], [−7.071, 4.950, −2.828]],
    τ = [−56.57, −59.40, 33.94]."""
    ex = bank["ex-4.8"]
    alt_a = compute_alternatives(ex, ex.parts[0])["absolute angles (each θ_i from x0)"]
    alt_b = compute_alternatives(ex, ex.parts[1])["absolute angles (each θ_i from x0)"]
    assert np.allclose(alt_a, [[-7.071, -4.950, 2.828], [-7.071, 4.950, -2.828]], atol=1e-3)
    assert np.allclose(alt_b, [-56.57, -59.40, 33.94], atol=1e-2)
    v = _grade(bank, "ex-4.8", {"b": "[-56.57, -59.40, 33.94]"})["b"]
    assert v.status == "incorrect" and "absolute-angle J" in v.hint, v


def test_the_statics_ops_agree_with_each_other():
    robot = {"name": "planar-3r", "params": {"l1": 10, "l2": 7, "l3": 4}}
    q, F = [135, 45, 225], [10, -2]
    J = ops.call("statics.robot_jacobian", {"robot": robot, "q": q, "rows": ["dx", "dy"]})
    Jp = ops.call("statics.planar_jacobian", {"lengths": [10, 7, 4], "angles": q})
    assert np.allclose(J, Jp, atol=1e-12)                       # the robot's J0 and the planar formula
    tau = ops.call("statics.robot_torques", {"robot": robot, "q": q, "F": F, "rows": ["dx", "dy"]})
    assert np.allclose(tau, ops.call("statics.torques", {"J": J.tolist(), "F": F}))
    Fh = ops.call("statics.held_wrench", {"J": J.tolist(), "tau": tau.tolist()})
    assert np.allclose(Fh, F)
    A = [[0, 1, 0, 2], [1, 0, 0, 4], [0, 0, 1, 7], [0, 0, 0, 1]]
    FB = ops.call("wrench.in_frame", {"T": A, "F": [15, 0, 0, 0, 140, 0], "method": "jacobian"})
    assert np.allclose(ops.call("wrench.to_reference", {"T": A, "F": FB.tolist()}), [15, 0, 0, 0, 140, 0])
