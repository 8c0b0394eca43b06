"""Issue 8 items 1–3 (accuracy, found against scipy and roboticstoolbox), through the command line."""

from __future__ import annotations

import json
import math

import numpy as np

from robocalc.core.euler import matrix_from_angles
from robocalc.core.quaternion import matrix_from_quaternion

NEAR_LOCK = ("[[0.6967067093468255, -0.7173560908994175, 7.898243057012286e-07], "
             "[0.7173560908993372, 0.6967067093472225, 4.314829847437244e-07], "
             "[-8.598028402129291e-07, 2.6596818599516977e-07, 0.9999999999995947]]")
HALF_TURN = ("[[-0.14127635519166032, 0.5123153195889077, 0.8470973998179167], "
             "[0.5123153195889075, -0.6943522071713013, 0.5053790910899045], "
             "[0.8470973998179167, 0.5053790910899043, -0.16437143763703854]]")


def test_euler_near_gimbal_lock_returns_the_true_branch(cli):
    # θ = 9e-7 rad: was the family φ + ψ = 0.8 with φ = 0, which rebuilds R only to ~1e-6
    res = cli(f"euler '{NEAR_LOCK}' --rad --json")
    assert res.code == 0, res.err
    sols = res.json["value"]
    assert len(sols) == 2 and all("family" not in s["meta"] for s in sols)
    np.testing.assert_allclose(sols[0]["value"], [0.5, 9e-7, 0.3], rtol=0, atol=1e-12)
    R = np.array(json.loads(NEAR_LOCK))
    for s in sols:
        assert np.max(np.abs(matrix_from_angles(s["value"], "zyz") - R)) <= 1e-12
    # both branches say that they are near gimbal lock, and the family they approach
    assert all(any("approach the family φ + ψ" in n for n in s["notes"]) for s in sols)


def test_euler_at_gimbal_lock_is_still_a_family(cli):
    res = cli("rpy 'rot(y,90)' --json")
    (s,) = res.json["value"]
    assert "family" in s["meta"]


def test_axis_angle_of_a_tiny_rotation_is_not_the_identity(cli):
    res = cli("axis-angle 'rot([0.48,0.6,0.64],5e-9rad)' --json")
    assert res.code == 0, res.err
    first = res.json["value"][0]
    np.testing.assert_allclose(first["value"]["axis"], [0.48, 0.6, 0.64], atol=1e-7)
    assert abs(math.radians(first["value"]["angle"]) - 5e-9) < 1e-15
    assert "family" not in first["meta"]


def test_quat_from_matrix_half_turn_has_w_plus_zero(cli):
    res = cli(f"quat from-matrix '{HALF_TURN}' --json")
    assert res.code == 0, res.err
    q = res.json["value"]
    # w was −8.5e-17: a tiny w is +0, and the w = 0 rule (first non-zero of x, y, z positive) holds
    assert q[0] == 0.0 and math.copysign(1.0, q[0]) == 1.0
    assert q[1] > 0
    np.testing.assert_allclose(matrix_from_quaternion(q), np.array(json.loads(HALF_TURN)), atol=1e-15)
    # the same rotation with −R's axis: still w = +0, first non-zero of x, y, z positive
    q2 = cli("quat from-matrix 'rot([0,-0.6,0.8],180)' --json").json["value"]
    assert q2[0] == 0.0 and math.copysign(1.0, q2[0]) == 1.0 and q2[1] == 0.0 and q2[2] > 0


def test_puma560_lengths_and_limits_are_the_toolbox_values(cli):
    # roboticstoolbox-python models/DH/Puma560.py: d1 = 26.45 inch, qlim in degrees
    res = cli("robots puma560 --json")
    assert res.code == 0, res.err
    assert res.json["meta"]["params"]["d1"] == 0.67183                # was rounded to 0.6718
    assert [j["limits"] for j in res.json["value"]] == [[-160, 160], [-110, 110], [-135, 135],
                                                        [-266, 266], [-100, 100], [-266, 266]]
