"""Statics τ = JᵀF (4.171) and the wrench transformation (4.179)–(4.180): virtual work, round trips,
the two routes against each other, power invariance, and modern_robotics' Ad_Tᵀ as a peer."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, strategies as st

from robocalc.core import statics, wrench
from robocalc.errors import InputError, SingularError
from reference import Rx, Ry, Rz

SEEDS = st.integers(0, 2 ** 32 - 1)

# example 4.11 (4.172): a Stanford-type arm, joint 3 prismatic; F in the hand frame
J_411 = np.array([[-10, 0, 1, 0, 0, 0], [25, 0, 0, 0, 0, 0], [0, -25, 0, 0, 0, 0],
                  [0, 0, 0, 1, 0, 1], [0, 1, 0, 0, 0, -1], [1, 0, 0, 0, -1, 0]], float)
F_411 = np.array([0, 0, 10, 0, 0, 20], float)


def frame(rng, left=False):
    R = Rz(rng.uniform(-np.pi, np.pi)) @ Ry(rng.uniform(-np.pi, np.pi)) @ Rx(rng.uniform(-np.pi, np.pi))
    if left:
        R = R @ np.diag([1, 1, -1])
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, rng.uniform(-5, 5, 3)
    return T


def test_example_4_11_is_J_transpose_F_not_J_F():
    tau = statics.joint_torques(J_411, F_411)
    # τ_i = 10·J_3i + 20·J_6i written out: the third and sixth rows of J
    assert np.allclose(tau, 10 * J_411[2] + 20 * J_411[5])
    assert np.allclose(tau, [20, -250, 0, 0, -20, 0])
    assert not np.allclose(tau, J_411 @ F_411)        # the book's [10, 0, 0, 20, −20, 0]


@given(SEEDS, st.integers(1, 7), st.sampled_from([2, 3, 6]))
def test_torques_do_the_virtual_work_of_the_wrench(seed, n, m):
    """Fᵀ·(J·dq) = τᵀ·dq (4.168) for every dq."""
    rng = np.random.default_rng(seed)
    J, F, dq = rng.normal(size=(m, n)), rng.normal(size=m), rng.normal(size=n)
    tau = statics.joint_torques(J, F)
    assert F @ (J @ dq) == pytest.approx(tau @ dq, abs=1e-10)


@given(SEEDS, st.integers(1, 8))
def test_inverse_holds_the_torques(seed, n):
    rng = np.random.default_rng(seed)
    J, tau = rng.normal(size=(6, n)), rng.normal(size=n)
    sol = statics.wrench_from_torques(J, tau)
    if n <= 6:                       # square or m > n: JᵀF = τ exactly
        assert np.allclose(J.T @ sol.F, tau, atol=1e-9)
        assert sol.method == ("inverse" if n == 6 else "min_norm")
        assert np.allclose(sol.F, np.linalg.pinv(J.T) @ tau, atol=1e-8)
    else:                            # redundant: least squares, the residual reported
        assert sol.method == "least_squares"
        assert np.allclose(sol.F, np.linalg.lstsq(J.T, tau, rcond=None)[0], atol=1e-8)
        assert sol.residual == pytest.approx(np.linalg.norm(J.T @ sol.F - tau))


def test_inverse_of_example_4_11_gives_back_the_wrench():
    sol = statics.wrench_from_torques(J_411, [20, -250, 0, 0, -20, 0])
    assert sol.method == "inverse" and np.allclose(sol.F, F_411)


def test_singular_J_is_reported_not_divided():
    J = np.array([[1.0, 2.0], [2.0, 4.0]])
    with pytest.raises(SingularError) as e:
        statics.wrench_from_torques(J, [1, 2])
    assert e.value.note.code == "statics.singular"
    assert statics.singular_note(J).code == "statics.singular_config"
    assert statics.singular_note(np.eye(2)) is None


def test_shapes_are_checked():
    with pytest.raises(InputError):
        statics.joint_torques(np.eye(3), [1, 2])
    with pytest.raises(InputError):
        statics.wrench_from_torques(np.eye(3), [1, 2])
    with pytest.raises(InputError):
        wrench.wrench_in_frame(np.eye(4), [1, 2, 3])


def test_robot_jacobian_reuses_core_jacobian():
    from robocalc.core.jacobian import jacobian, jacobian_tool
    from robocalc.robots import load_robot

    r = load_robot("stanford")
    q = np.array([0.3, -0.4, 0.5, 0.2, 0.6, -0.1])
    assert np.allclose(statics.robot_jacobian(r, q, "base"), jacobian(r, q))
    assert np.allclose(statics.robot_jacobian(r, q, "tool"), jacobian_tool(r, q))
    assert np.allclose(statics.robot_jacobian(r, q, "base", [0, 1]), jacobian(r, q)[:2])
    with pytest.raises(InputError):
        statics.robot_jacobian(r, q, "spatial")


def test_hand_wrench_and_base_wrench_need_the_same_torques():
    """The same physical wrench, in hand axes with ᵀJ or in base axes with J0, needs the same τ."""
    from robocalc.core.jacobian import fk_jacobian, jacobian_tool
    from robocalc.robots import load_robot

    r = load_robot("puma560")
    rng = np.random.default_rng(4)
    q = rng.uniform(-1, 1, 6)
    T, J0 = fk_jacobian(r, q)
    R = T[:3, :3]
    Fh = rng.normal(size=6)
    F0 = np.concatenate([R @ Fh[:3], R @ Fh[3:]])
    assert np.allclose(statics.joint_torques(jacobian_tool(r, q), Fh), statics.joint_torques(J0, F0))


# ---------------------------------------------------------------- (4.179)–(4.180)

def test_example_4_9b():
    A = np.array([[0, 1, 0, 2], [1, 0, 0, 4], [0, 0, 1, 7], [0, 0, 0, 1]], float)
    F = [15, 0, 0, 0, 140, 0]
    fxp, mm = wrench.projection_terms(A, F)
    assert np.allclose(fxp, [0, -105, 60]) and np.allclose(mm, [0, 35, 60])
    assert np.allclose(wrench.wrench_in_frame(A, F), [0, 15, 0, 35, 0, 60])
    assert np.allclose(wrench.wrench_in_frame_jacobian(A, F), [0, 15, 0, 35, 0, 60])
    assert [n.code for n in wrench.frame_notes(A)] == ["wrench.left_handed"]


def test_exercise_4_6_rounded_and_exact():
    c = 0.707
    B = np.array([[0, -c, c, 3], [1, 0, 0, 2.5], [0, c, c, 6], [0, 0, 0, 1]])
    F = [10, 20, 15, 20, 40, 10]
    assert np.allclose(wrench.wrench_in_frame(B, F), [20, 3.535, 17.675, 25, -90.1425, 54.7925])
    assert [n.code for n in wrench.frame_notes(B)] == ["wrench.rounded"]
    s = np.sqrt(2) / 2
    Be = np.array([[0, -s, s, 3], [1, 0, 0, 2.5], [0, s, s, 6], [0, 0, 0, 1]])
    exact = [20, 5 * np.sqrt(2) / 2, 25 * np.sqrt(2) / 2, 25, -255 * np.sqrt(2) / 4, 155 * np.sqrt(2) / 4]
    assert np.allclose(wrench.wrench_in_frame(Be, F), exact)
    assert wrench.frame_notes(Be) == []
    # the two routes differ only by the rounding of 0.707
    assert np.max(np.abs(wrench.wrench_in_frame_jacobian(B, F) - wrench.wrench_in_frame(B, F))) < 0.05


def test_exact_projection():
    import sympy

    h = sympy.sqrt(2) / 2
    B = sympy.Matrix([[0, -h, h, 3], [1, 0, 0, sympy.Rational(5, 2)], [0, h, h, 6], [0, 0, 0, 1]])
    fB, mB, fxp, mm = wrench.wrench_in_frame_exact(B, [10, 20, 15, 20, 40, 10])
    assert list(fB) == [20, 5 * sympy.sqrt(2) / 2, 25 * sympy.sqrt(2) / 2]
    assert list(mB) == [25, -255 * sympy.sqrt(2) / 4, 155 * sympy.sqrt(2) / 4]
    assert list(fxp) == [sympy.Rational(165, 2), -15, -35]


def test_not_orthonormal_and_singular_frames():
    B = np.diag([2.0, 1.0, 1.0, 1.0])
    assert "wrench.not_orthonormal" in [n.code for n in wrench.frame_notes(B)]
    with pytest.raises(SingularError):
        wrench.wrench_in_frame_jacobian(np.diag([1.0, 1.0, 0.0, 1.0]), np.ones(6))


@given(SEEDS, st.booleans())
def test_round_trip_and_two_routes(seed, left):
    rng = np.random.default_rng(seed)
    T, F = frame(rng, left), rng.normal(size=6) * 10
    FB = wrench.wrench_in_frame(T, F)
    assert np.allclose(wrench.wrench_in_frame_jacobian(T, F), FB, atol=1e-9)
    assert np.allclose(wrench.wrench_to_reference(T, FB), F, atol=1e-9)
    # back by the inverse frame B⁻¹ (the reference frame seen from B): only for a right-handed B,
    # since a moment (a cross product) flips sign under a reflection
    from robocalc.core.transforms import homogeneous_inverse

    back = wrench.wrench_in_frame(homogeneous_inverse(T), FB)
    assert np.allclose(back, F, atol=1e-9) != left


@given(SEEDS)
def test_power_is_invariant(seed):
    """ᴮFᵀ·ᴮD = FᵀD with ᴮD = ᴮJ·D (4.176)."""
    rng = np.random.default_rng(seed)
    T, F, D = frame(rng), rng.normal(size=6), rng.normal(size=6)
    BD = wrench.wrench_jacobian(T) @ D
    assert wrench.wrench_in_frame(T, F) @ BD == pytest.approx(F @ D, abs=1e-9)


def test_wrench_jacobian_is_the_differential_transform_of_3_69():
    """ᴮJ·D = (ᴮd, ᴮδ) of (3.69): ᴮd = (n·(δ×p + d), …), ᴮδ = (n·δ, o·δ, a·δ)."""
    rng = np.random.default_rng(7)
    T, D = frame(rng), rng.normal(size=6)
    R, p, d, dl = T[:3, :3], T[:3, 3], D[:3], D[3:]
    assert np.allclose(wrench.wrench_jacobian(T) @ D, np.concatenate([R.T @ (np.cross(dl, p) + d), R.T @ dl]))


mr = pytest.importorskip("modern_robotics", reason="peer check needs the test extra: pip install modern_robotics")


@given(SEEDS)
def test_agrees_with_modern_robotics_adjoint(seed):
    """F_b = Ad_{T_sb}ᵀ·F_s (Lynch & Park (3.95)), MR's wrenches ordered [m; f]."""
    rng = np.random.default_rng(seed)
    T, F = frame(rng), rng.normal(size=6)
    Fs = np.concatenate([F[3:], F[:3]])
    Fb = mr.Adjoint(T).T @ Fs
    assert np.allclose(wrench.wrench_in_frame(T, F), np.concatenate([Fb[3:], Fb[:3]]), atol=1e-9)


@pytest.mark.parametrize("name", ["stanford", "puma560", "scara"])
def test_robot_torques_agree_with_modern_robotics_jacobians(name):
    """τ = JᵀF with J0 (F at the hand origin, base axes) = J_sᵀ·[m + p×f; f] (MR's space Jacobian,
    the moment about the base origin), and with Paul's ᵀJ (F in the hand frame) = J_bᵀ·[m; f]."""
    from robocalc.core.jacobian import fk_jacobian
    from robocalc.robots import load_robot

    r = load_robot(name)
    tab = r.numeric_table()
    T, screws = np.eye(4), []
    for (th, d, a, al), kind in zip(tab, r.types):          # the zero configuration, screws about z_{i-1}
        w, p = T[:3, 2], T[:3, 3]
        screws.append(np.r_[w, -np.cross(w, p)] if kind == "R" else np.r_[0, 0, 0, w])
        A = np.eye(4)
        A[:3, :3] = Rz(th) @ Rx(al)
        A[:3, 3] = [a * np.cos(th), a * np.sin(th), d]
        T = T @ A
    S = np.array(screws).T
    B = mr.Adjoint(mr.TransInv(T)) @ S
    rng = np.random.default_rng(11)
    for _ in range(10):
        q = rng.uniform(-1.2, 1.2, r.n)
        Te, _ = fk_jacobian(r, q)
        F = rng.normal(size=6)
        f, m, p = F[:3], F[3:], Te[:3, 3]
        tau0 = statics.joint_torques(statics.robot_jacobian(r, q, "base"), F)
        assert np.allclose(tau0, mr.JacobianSpace(S, q).T @ np.r_[m + np.cross(p, f), f], atol=1e-9)
        tau_h = statics.joint_torques(statics.robot_jacobian(r, q, "tool"), F)
        assert np.allclose(tau_h, mr.JacobianBody(B, q).T @ np.r_[m, f], atol=1e-9)
