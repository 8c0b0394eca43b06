"""§3.10: [v; ω] = J·q̇ (3.27), q̇ = J⁻¹·[v; ω] (3.119), row deletion (3.134), the pseudo-inverse done
right (not (3.135)), damped least squares, and example 3.16's equations as an independent check."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from robocalc.core import joint_rates as jr
from robocalc.core.jacobian import fk_jacobian, jacobian, row_indices
from robocalc.errors import InputError, SingularError
from robocalc.robots import list_robots, load_robot

SIX = ["puma560", "simple-6r", "stanford"]


def _q(robot, rng):
    """A random configuration: angles in (−π, π), slides in (0.2, 1.2)."""
    return np.array([rng.uniform(-np.pi, np.pi) if j.revolute else rng.uniform(0.2, 1.2) for j in robot.joints])


# ---------------------------------------------------------------- velocity then joint rates

@pytest.mark.parametrize("name", SIX)
@given(seed=st.integers(0, 2 ** 31 - 1))
def test_velocity_then_joint_rates_round_trips(name, seed):
    r = load_robot(name)
    rng = np.random.default_rng(seed)
    q, qdot = _q(r, rng), rng.normal(size=r.n)
    J = jacobian(r, q)
    assume(jr.conditioning(J)[2] < 1e6)          # away from a singularity
    twist = jr.velocity(J, qdot)
    sol = jr.joint_rates(J, twist)
    assert sol.method == "inverse" and sol.rows == list(range(6))
    assert np.allclose(sol.qdot, qdot, atol=1e-8 * max(1.0, jr.conditioning(J)[2] / 1e3))
    assert np.allclose(sol.achieved, twist, atol=1e-9)


# ---------------------------------------------------------------- finite differences of FK

def _twist_fd(r, q, qdot, h=1e-6):
    """[v; ω] from FK alone: ṗ and (Ṙ·Rᵀ)'s axial vector by central differences along q̇."""
    Tp, Tm, T = r.fk(q + h * qdot), r.fk(q - h * qdot), r.fk(q)
    v = (Tp[:3, 3] - Tm[:3, 3]) / (2 * h)
    W = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ T[:3, :3].T
    return np.concatenate([v, [W[2, 1], W[0, 2], W[1, 0]]])


@pytest.mark.parametrize("name", list_robots())
def test_velocity_agrees_with_finite_differences_of_fk(name):
    r = load_robot(name)
    rng = np.random.default_rng(7)
    for _ in range(5):
        q, qdot = _q(r, rng), rng.normal(size=r.n)
        assert np.allclose(jr.velocity(jacobian(r, q), qdot), _twist_fd(r, q, qdot), atol=1e-6)


# ---------------------------------------------------------------- the pseudo-inverse (3.135 corrected)

def test_redundant_arm_uses_the_right_pseudo_inverse():
    rng = np.random.default_rng(1)
    J = rng.normal(size=(6, 7))
    x = rng.normal(size=6)
    sol = jr.joint_rates(J, x)
    assert sol.method == "right_pseudo"
    Jp = sol.inverse
    assert np.allclose(J @ Jp @ J, J) and np.allclose(Jp @ J @ Jp, Jp)
    assert np.allclose(J @ Jp, np.eye(6))                        # Jᵀ(JJᵀ)⁻¹ is a right inverse
    assert np.allclose(Jp, np.linalg.pinv(J))
    assert np.allclose(sol.qdot, np.linalg.lstsq(J, x, rcond=None)[0])   # the minimum-norm rates
    assert np.allclose(J @ sol.qdot, x)


def test_the_books_3_135_cannot_be_inverted_for_a_redundant_arm():
    """(3.135) J⁺ = (JᵀJ)⁻¹Jᵀ for a 6×100 J: JᵀJ (100×100) has rank 6 (docs/errata.md)."""
    J = np.random.default_rng(2).normal(size=(6, 100))
    assert np.linalg.matrix_rank(J.T @ J) == 6
    assert np.linalg.cond(J.T @ J) > 1e12
    assert np.allclose(J @ jr.joint_rates(J, np.ones(6)).inverse, np.eye(6))


def test_fewer_joints_than_rows_is_least_squares():
    r = load_robot("scara")
    q = np.array([0.5, 0.7, 0.1, 0.3])
    J = jacobian(r, q)
    x = np.array([0.1, 0.2, 0.3, 0.05, 0.0, 0.2])
    sol = jr.joint_rates(J, x, list(range(6)))
    assert sol.method == "left_pseudo"
    assert np.allclose(J @ sol.inverse @ J, J) and np.allclose(sol.inverse @ J, np.eye(4))
    assert np.allclose(sol.qdot, np.linalg.lstsq(J, x, rcond=None)[0])
    assert sol.residual == pytest.approx(0.05) and any(n.code == "rates.residual" for n in sol.notes)


def test_row_deletion_3_134_for_a_scara():
    r = load_robot("scara")
    assert jr.default_rows(r) == [0, 1, 2, 5]                     # vx vy vz ωz, as (3.134)
    q = np.array([0.5, 0.7, 0.1, 0.3])
    J = jacobian(r, q)
    qdot = np.array([0.2, -0.1, 0.05, 0.3])
    x = jr.velocity(J, qdot)
    sol = jr.joint_rates(J, x, [0, 1, 2, 5])
    assert sol.method == "inverse" and np.allclose(sol.qdot, qdot)
    assert not sol.notes                                         # δx, δy are 0 for the arm too


@pytest.mark.parametrize("name,rows", [("planar-2r", ["dx", "dy"]), ("planar-3r", ["dx", "dy", "δz"]),
                                       ("spherical", ["dx", "dy", "dz"]), ("cylindrical", ["dx", "dy", "dz"]),
                                       ("scara", ["dx", "dy", "dz", "δz"]), ("puma560", list(jr.ROW_NAMES))])
def test_default_rows_are_the_rows_the_arm_controls(name, rows):
    assert [jr.ROW_NAMES[i] for i in jr.default_rows(load_robot(name))] == rows


def test_rows_by_name():
    assert row_indices(["dx", "vy", "δz", "wx"]) == [0, 1, 5, 3]
    with pytest.raises(InputError):
        row_indices(["dq"])
    with pytest.raises(InputError):
        row_indices(["dx", "vx"])


def test_a_dropped_row_the_arm_does_not_follow_is_reported():
    r = load_robot("planar-2r")
    J = jacobian(r, np.radians([30, 45]))
    sol = jr.joint_rates(J, np.array([0.1, 0.2, 0, 0, 0, 0]), [0, 1])
    assert [n.code for n in sol.notes] == ["rates.dropped_rows"]       # ωz ≠ 0 though 0 was asked
    assert not jr.joint_rates(J, np.array([0.1, 0.2, 0, 0, 0, 0]), [0, 1], asked_all=False).notes


# ---------------------------------------------------------------- singular and damped

def test_a_singular_square_jacobian_is_an_error_naming_the_cause():
    r = load_robot("puma560")
    J = jacobian(r, np.radians([10, 20, 30, 40, 0, 60]))          # θ5 = 0: axes 4 and 6 line up
    with pytest.raises(SingularError) as e:
        jr.joint_rates(J, np.ones(6), joint_names=r.joint_names)
    n = e.value.note
    assert n.code == "rates.singular" and n.fields["rank"] == 5
    assert "the axes of θ4 and θ6 are collinear" in str(e.value)
    assert e.value.exit_code == 5


def test_stretched_2r_is_singular_and_damped_least_squares_goes_through():
    r = load_robot("planar-2r")
    J = jacobian(r, np.radians([30, 0]))
    x = np.array([0.1, 0.2, 0, 0, 0, 0])
    with pytest.raises(SingularError):
        jr.joint_rates(J, x, [0, 1])
    sol = jr.joint_rates(J, x, [0, 1], damped=True)
    assert sol.method == "damped" and sol.damping > 0 and np.all(np.isfinite(sol.qdot))
    Jr = J[[0, 1]]
    lam = sol.damping
    assert np.allclose(sol.qdot, Jr.T @ np.linalg.solve(Jr @ Jr.T + lam ** 2 * np.eye(2), x[:2]))
    assert sol.notes[0].code == "rates.damped"


def test_damping_is_zero_away_from_a_singularity():
    r = load_robot("simple-6r")
    J = jacobian(r, np.radians([20, 35, -50, 25, 40, 60]))
    x = np.arange(6.0)
    d = jr.joint_rates(J, x, damped=True)
    assert d.damping == 0 and np.allclose(d.qdot, np.linalg.solve(J, x))
    assert [n.code for n in d.notes] == ["rates.not_damped"]


def test_near_a_singularity_the_rates_come_with_a_warning():
    r = load_robot("puma560")
    J = jacobian(r, np.radians([10, 20, 30, 40, 0.01, 60]))
    sol = jr.joint_rates(J, np.ones(6))
    assert sol.method == "inverse" and any(n.code == "rates.near_singular" for n in sol.notes)
    assert jr.joint_rates(J, np.ones(6), damped=True).damping > 0


def test_explicit_damping():
    J = jacobian(load_robot("simple-6r"), np.radians([20, 35, -50, 25, 40, 60]))
    sol = jr.joint_rates(J, np.ones(6), damping=0.1)
    assert sol.damping == 0.1 and sol.residual > 0
    with pytest.raises(InputError):
        jr.joint_rates(J, np.ones(6), damping=-1)


# ---------------------------------------------------------------- example 3.16 as an independent check

def test_example_3_16_recovers_the_digests_rates():
    """ch3.json 3.16: a2 = 1, a3 = 0.8, a4 = 0.3, q = (20, 35, −50, 25, 40, 60)°."""
    r = load_robot("simple-6r")
    q = np.radians([20, 35, -50, 25, 40, 60])
    dq = np.array([0.3, -0.2, 0.5, 0.1, -0.4, 0.25])
    T, J = fk_jacobian(r, q)
    dT = jr.frame_rate(T, jr.velocity(J, dq))
    assert np.allclose(jr.differential_ik_6r(q, 1.0, 0.8, 0.3, T, dT), dq, atol=1e-12)
    assert np.linalg.det(J) == pytest.approx(-0.743465, abs=1e-6)


@given(seed=st.integers(0, 2 ** 31 - 1))
def test_example_3_16_equations_agree_with_the_inverse_jacobian(seed):
    rng = np.random.default_rng(seed)
    a2, a3, a4 = rng.uniform(0.3, 1.5, 3)
    r = load_robot("simple-6r").with_params(a2=a2, a3=a3, a4=a4)
    q, x = _q(r, rng), rng.normal(size=6)
    T, J = fk_jacobian(r, q)
    # the equations' denominators: reach, S5, S3, and the artefacts C2, C6 (ch3.md, example 3.16)
    assume(abs(np.sin(q[4])) > 0.05 and abs(np.sin(q[2])) > 0.05 and abs(np.cos(q[1])) > 0.05
           and abs(np.cos(q[5])) > 0.05 and abs(T[0, 3] * np.cos(q[0]) + T[1, 3] * np.sin(q[0])) > 0.05)
    assert np.allclose(jr.differential_ik_6r(q, a2, a3, a4, T, jr.frame_rate(T, x)), np.linalg.solve(J, x),
                       atol=1e-7)


def test_example_3_16_names_a_vanishing_denominator():
    r = load_robot("simple-6r")
    q = np.radians([20, 35, -50, 25, 0, 60])
    T, J = fk_jacobian(r, q)
    with pytest.raises(SingularError) as e:
        jr.differential_ik_6r(q, 1.0, 0.8, 0.3, T, jr.frame_rate(T, np.ones(6)))
    assert e.value.note.code == "rates.equation_singular"
