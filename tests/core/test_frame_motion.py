"""§3.9 joint motion → frame motion (robocalc/core/frame_motion.py): both recipes against FK(q + D_q)
on every shipped robot, the book's numbers of Example 3.15 and exercise 3.5 (ch3.md §3, §4)."""

from __future__ import annotations

import numpy as np
import pytest

from robocalc.core import frame_motion as fm
from robocalc.core.jacobian import jacobian_tool
from robocalc.errors import InputError
from robocalc.robots import list_robots, load_robot
from reference import random_q

S3 = np.sqrt(3)
T315 = np.array([[0, -1, 0, 2], [1, 0, 0, 4], [0, 0, 1, 5], [0, 0, 0, 1.0]])
J315 = np.array([[3, 0, 0, 0, 0], [-2, 0, 1, 0, 0], [0, 4, 0, 0, 0], [0, 1, 0, 1, 0], [-1, 0, 0, 0, 1.0]])
DQ315 = [0.08, -0.04, 0.06, 0.15, 0]
T35 = np.array([[1, 0, 0, 5 * S3], [0, -1, 0, 5], [0, 0, -1, 0], [0, 0, 0, 1]])
J35_7 = np.array([[-15, -5, 0, 0], [5 * S3, 5 * S3, 0, 0], [0, 0, -1, 0], [0, 0, 0, 0], [0, 0, 0, 0],
                  [0, 0, 0, 0], [1, 1, 0, -1]])
DQ35 = [0.025, -0.02, 0.235, 0.015]


def _robots():
    out = []
    for name in list_robots():
        r = load_robot(name)
        if not r.missing_params():
            out.append(r)
    return out


@pytest.mark.parametrize("robot", _robots(), ids=lambda r: r.name)
def test_exact_recipe_matches_fk_to_second_order_and_book_is_off_by_delta_cross_p(robot):
    rng = np.random.default_rng(310)
    for _ in range(3):
        q = random_q(robot, rng)
        u = rng.uniform(-1, 1, robot.n)
        errs = []
        for eps in (1e-3, 5e-4):
            res = fm.robot_frame_motion(robot, q, eps * u, recipe="exact")
            errs.append(res.fk_error["exact"])
            book, exact = res.motions["book"], res.motions["exact"]
            # only the origin differs, by δ × p (the book counts it twice)
            assert np.allclose(book.T_new[:, :3], exact.T_new[:, :3], atol=1e-14)
            assert np.allclose(book.T_new[:3, 3] - exact.T_new[:3, 3], res.cross, atol=1e-14)
            # the exact recipe's origin moves by J_v·D_q (the point velocity of §3.7)
            assert np.allclose(exact.dT[:3, 3], res.v, atol=1e-14)
            assert res.fk_error["book"] >= res.fk_error["exact"] - 1e-15
        # O(ε²): halving D_q quarters the error
        assert errs[0] < 10 * 1e-6 * max(1.0, np.max(np.abs(res.T[:3, 3]))) ** 2
        if errs[0] > 1e-12:
            assert 2.5 < errs[0] / errs[1] < 6


@pytest.mark.parametrize("robot", _robots(), ids=lambda r: r.name)
def test_exact_relative_operator_is_pauls_hand_frame_route(robot):
    # §3.9's second route: ᵀD = ᵀJ·D_q (3.107) into ᵀΔ gives the same dT = T·ᵀΔ (3.63)
    rng = np.random.default_rng(311)
    q = random_q(robot, rng)
    dq = 1e-3 * rng.uniform(-1, 1, robot.n)
    res = fm.robot_frame_motion(robot, q, dq, recipe="exact")
    tD = jacobian_tool(robot, q) @ dq
    TD = res.chosen.T_Delta
    assert np.allclose(TD[:3, 3], tD[:3], atol=1e-12)
    assert np.allclose([TD[2, 1], TD[0, 2], TD[1, 0]], tD[3:], atol=1e-12)


def test_example_3_15_book_numbers_and_the_exact_reading():
    r = fm.frame_motion(J315, DQ315, T315, rows=["dx", "dy", "dz", "δx", "δy"], tol=0.005)
    m = r.chosen
    assert r.recipe == "book"
    assert np.allclose(m.D, [0.24, -0.1, -0.16, 0.11, -0.08, 0])
    assert np.allclose(m.Delta, [[0, 0, -0.08, 0.24], [0, 0, -0.11, -0.1], [0.08, 0.11, 0, -0.16], [0, 0, 0, 0]])
    assert np.allclose(m.dT, [[0, 0, -0.08, -0.16], [0, 0, -0.11, -0.65], [0.11, -0.08, 0, 0.44], [0, 0, 0, 0]])
    assert np.allclose(m.T_new, [[0, -1, -0.08, 1.84], [1, 0, -0.11, 3.35], [0.11, -0.08, 1, 5.44], [0, 0, 0, 1]])
    assert np.allclose(r.motions["exact"].T_new[:3, 3], [2.24, 3.90, 4.84])
    assert r.difference == pytest.approx(0.6)
    assert [n.code for n in r.notes] == ["frame_motion.book_given"]


def test_exercise_3_5_seven_rows_and_both_readings():
    r = fm.frame_motion(J35_7, DQ35, T35, tol=0.0005)
    assert [n.code for n in r.notes] == ["frame_motion.zero_rows_dropped", "frame_motion.book_given"]
    m = r.chosen
    assert np.allclose(m.D, [-0.275, 0.043301, -0.235, 0, 0, -0.01], atol=1e-6)
    assert np.allclose(m.dT, [[0, -0.01, 0, -0.225], [-0.01, 0, 0, -0.043301], [0, 0, 0, -0.235], [0, 0, 0, 0]],
                       atol=1e-6)
    assert np.allclose(m.T_new[:3, 3], [8.435254, 4.956699, -0.235], atol=1e-6)
    assert np.allclose(m.T_Delta[:3, 3], [-0.225, 0.043301, 0.235], atol=1e-6)
    ex = fm.frame_motion(J35_7, DQ35, T35, recipe="exact", tol=0.0005)
    assert np.allclose(ex.chosen.T_new[:3, 3], [8.385254, 5.043301, -0.235], atol=1e-6)
    assert "frame_motion.exact_given" in [n.code for n in ex.notes]


def test_scara_with_the_exercise_lengths_gives_the_printed_J_and_p_y_15():
    # J of exercise 3.5 is the SCARA's J0 at l1 = l2 = 10, θ = (90°, −60°, 0, 30°), where p_y = 15, not 5
    robot = load_robot("scara").with_params(a1=10, a2=10, d1=0, d4=0)
    q = np.radians([90, -60, 0, 30])
    res = fm.robot_frame_motion(robot, q, DQ35)
    assert np.allclose(res.J, np.delete(J35_7, 3, axis=0), atol=1e-12)
    assert np.allclose(res.T[:3, 3], [5 * S3, 15, 0], atol=1e-12)


def test_rows_and_sizes_are_checked():
    with pytest.raises(InputError):
        fm.frame_motion(J315, DQ315, T315)                 # 5 rows, not named
    with pytest.raises(InputError):
        fm.frame_motion(J315, DQ315, T315, rows=["dx", "dy"])
    with pytest.raises(InputError):
        fm.frame_motion(J315, DQ315[:4], T315, rows=["dx", "dy", "dz", "δx", "δy"])
    with pytest.raises(InputError):
        fm.frame_motion(J315, DQ315, T315, rows=["dx", "dy", "dz", "δx", "δy"], recipe="paul")
    with pytest.raises(InputError):                         # 10 rows, only 3 of them zero
        fm.frame_motion(np.vstack([J35_7, np.ones((3, 4))]), DQ35, T35)
    J2 = np.vstack([J35_7[:3], np.zeros((1, 4)), np.ones((1, 4)), np.zeros((2, 4)), J35_7[6:]])
    with pytest.raises(InputError):                         # zero rows apart: dropping one is ambiguous
        fm.frame_motion(J2, DQ35, T35)


def test_a_dropped_row_of_a_robot_is_zero_with_a_note():
    robot = load_robot("simple-6r")
    q = np.radians([20, 35, -50, 25, 40, 60])
    dq = 1e-3 * np.array([1, -2, 1.5, 0.5, -1, 2])
    res = fm.robot_frame_motion(robot, q, dq, rows=["dx", "dy", "dz", "δx", "δy"])
    assert res.chosen.D[5] == 0
    assert any(n.code == "frame_motion.row_dropped" and n.fields["row"] == "δz" for n in res.notes)
