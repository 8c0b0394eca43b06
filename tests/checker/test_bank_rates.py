"""§3.10 in the bank: exercise 3.6 (J_v, J_v⁻¹, v of a planar 2R) and example 3.16 (the 6R arm's
differential IK), keys computed by checker/ops/rates.py, values from ch3.json."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from robocalc.checker import ops
from robocalc.checker.bank import load_bank

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def bank():
    return load_bank(ROOT / "exercises")


def test_exercise_3_6_keys(bank):
    key = bank.key("ex-3.6")
    # (the bank's ex-3.6: (a) J_v, (b) J_v⁻¹ symbolic, (c) J_v⁻¹ at the data, (d) v)
    assert np.allclose(key["c"], [[-4.918445, -0.919396], [-3.208129, 2.791381]], atol=1e-6)
    assert np.allclose(key["d"], [-0.332732, 0.692329], atol=1e-6)
    J = ops.call("rates.jacobian_inverse", {"robot": {"name": "planar-2r", "params": {"l1": 0.5, "l2": 0.3}},
                                            "q": [167.028, -156.44], "rows": ["dx", "dy"]})
    assert np.allclose(J, key["c"], atol=1e-9)           # the two topic modules agree


def test_example_3_16_key_is_the_digests_rates(bank):
    assert np.allclose(bank.key("example-3.16")["a"], [0.3, -0.2, 0.5, 0.1, -0.4, 0.25], atol=1e-12)


def test_the_rates_ops_agree_with_each_other():
    robot = {"name": "simple-6r"}
    q = [10, 50, -30, 20, 70, 15]
    qdot = [0.1, 0.2, -0.3, 0.4, -0.5, 0.6]
    tw = ops.call("rates.velocity", {"robot": robot, "q": q, "qdot": qdot})
    assert np.allclose(ops.call("rates.joint_rates", {"robot": robot, "q": q, "twist": list(tw)}), qdot)
    assert np.allclose(ops.call("rates.differential_ik_6r", {"robot": robot, "q": q, "twist": list(tw)}), qdot)
    inv = ops.call("rates.jacobian_inverse", {"robot": robot, "q": q})
    assert np.allclose(inv @ tw, qdot)


def test_the_stanford_jacobian_rows_are_example_3_2s():
    """J_P of example 3.2: [[−y, C1C2d3, C1S2], [x, S1C2d3, S1S2], [0, −S2d3, C2]] for the first columns."""
    rows = ops.call("rates.jacobian_symbolic", {"robot": "stanford", "rows": ["dx", "dy", "dz"]})
    assert rows[0][:3] == ["-d2*cos(theta1) - d3*sin(theta1)*sin(theta2)", "d3*cos(theta1)*cos(theta2)",
                           "sin(theta2)*cos(theta1)"]
    assert rows[2][:3] == ["0", "-d3*sin(theta2)", "cos(theta2)"]


def test_answers_to_exercise_3_6_are_graded(cli, tmp_path):
    f = tmp_path / "a.toml"
    f.write_text('[answers."ex-3.6"]\n'
                 'a = "[-l1*S1 - l2*S12, -l2*S12; l1*C1 + l2*C12, l2*C12]"\n'
                 'b = "[l2*C12/(l1*l2*S2), l2*S12/(l1*l2*S2); (-l1*C1 - l2*C12)/(l1*l2*S2), '
                 '(-l1*S1 - l2*S12)/(l1*l2*S2)]"\n'
                 'c = "[-4.918 -0.919; -3.208 2.791]"\n'
                 'd = "[-0.333, 0.692]"\n', encoding="utf-8")
    r = cli(f"check {f} --json")
    assert r.code == 0, r.out + r.err
    wrong = tmp_path / "w.toml"
    wrong.write_text('[answers."ex-3.6"]\nd = "[0.2475, -1.3122]"\n', encoding="utf-8")   # θ2 read absolutely
    assert cli(f"check {wrong}").code == 1
