"""Route A of chapter 4 (robocalc.core.lagrange, dynamic_model, energy): the equations from K and P,
the standard form, Christoffel C, the D-terms and the properties of M and C (§4.2–4.5), checked
against an independent derivation (q(t) substituted, sympy's own d/dt) and the ch4 digest."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy

from robocalc import parsing
from robocalc.core import dynamic_model as dm
from robocalc.core import lagrange as lg
from robocalc.core.energy import Link, energies
from robocalc.core.energy import read_links as _read_links
from robocalc.errors import InputError
from reference import CH4, equivalent

REFS = CH4


def read_links(text, qnames=None):
    """The core's reader with robocalc's parser, as the CLI and the checker call it."""
    from robocalc.parsing.shorthand import canonical

    return _read_links(text, qnames, expr=P, angle=lambda v: parsing.parse_angle(v, exact=True), name=canonical)


def P(text):
    return parsing.to_sympy(parsing.parse_expression(text, shorthand=True))


def independent_tau(K, Pe, names):
    """τ by substituting q_i(t) and differentiating in t with sympy (not the chain rule of the core)."""
    t = sympy.Symbol("t")
    q, dq, ddq = lg.coordinate_symbols(names)
    f = [sympy.Function(f"f{i}")(t) for i in range(len(q))]
    to_t = {**{q[i]: f[i] for i in range(len(q))}, **{dq[i]: f[i].diff(t) for i in range(len(q))}}
    L = (K - Pe).xreplace(to_t)
    back = {}
    for i in range(len(q)):
        back[f[i].diff(t, 2)] = ddq[i]
    for i in range(len(q)):
        back[f[i].diff(t)] = dq[i]
    for i in range(len(q)):
        back[f[i]] = q[i]
    out = []
    for i in range(len(q)):
        e = (L.diff(f[i].diff(t)).diff(t) - L.diff(f[i]))
        for k, v in back.items():
            e = e.subs(k, v)
        out.append(sympy.expand(e))
    return out


def rand_arm(n, seed, joints="R"):
    """A planar arm with numeric random parameters (rationals) and general bodies."""
    rng = np.random.default_rng(seed)
    R = lambda: sympy.Rational(int(rng.integers(2, 20)), 10)      # noqa: E731
    return [Link(joints[i % len(joints)], f"theta{i + 1}", R(), R(), "com", lc=R(), inertia=R(),
                 offset=sympy.pi * int(rng.integers(-2, 3)) / 6) for i in range(n)]


# ---------------------------------------------------------------- the equations

def test_example_4_3_matches_the_digest_by_evaluation():
    K = P("((m1 + m2)*l1^2 + m2*l2^2 + 2*m2*l1*l2*cos(q2))*dq1^2/2 + m2*l2^2*dq2^2/2 + (m2*l2^2 + m2*l1*l2*cos(q2))*dq1*dq2")
    Pe = P("(m1 + m2)*g*l1*sin(q1) + m2*g*l2*sin(q1 + q2)")
    m = lg.lagrange(K, Pe, ["theta1", "theta2"])
    ref = REFS["4.3"]
    assert equivalent(m.tau[0], ref["tau1"]) and equivalent(m.tau[1], ref["tau2"])
    for i in range(2):
        assert equivalent(m.G[i], ref["G"][i])
        for j in range(2):
            assert equivalent(m.M[i, j], ref["M"][i][j])
            assert equivalent(m.C[i, j], ref["C_christoffel"][i][j])
    assert m.quadratic and not m.notes


def test_example_4_2_the_coriolis_and_centrifugal_terms_the_book_misses():
    K = P("m2*l2^2*(cos(q2)^2*dq1^2 + dq2^2)/2")
    Pe = P("m1*g*l1 + m2*g*(l1 + l2*sin(q2))")
    m = lg.lagrange(K, Pe, ["theta1", "theta2"])
    ref = REFS["4.2"]
    assert equivalent(m.tau[0], ref["tau1"]) and equivalent(m.tau[1], ref["tau2"])
    assert not equivalent(m.tau[0], ref["book_tau1"].replace("J1", "m2*l2**2*cos(q2)**2"))
    assert equivalent(m.V[0], "-2*m2*l2^2*sin(q2)*cos(q2)*dq1*dq2")


@pytest.mark.parametrize("n,seed", [(2, 1), (2, 2), (3, 3), (3, 4)])
def test_chain_rule_equals_substituting_q_of_t(n, seed):
    K, Pe = energies(rand_arm(n, seed))
    names = [f"theta{i + 1}" for i in range(n)]
    m = lg.lagrange(K, Pe, names)
    ind = independent_tau(K, Pe, names)
    for a, b in zip(m.tau, ind):
        assert lg.residual_zero(a - b)


@pytest.mark.parametrize("n,seed", [(2, 11), (3, 12), (3, 13)])
def test_standard_form_skew_and_v_equals_c_qdot_on_random_arms(n, seed):
    K, Pe = energies(rand_arm(n, seed))
    m = lg.lagrange(K, Pe, [f"theta{i + 1}" for i in range(n)])
    qdd = sympy.Matrix(m.ddq)
    for i in range(n):
        assert lg.residual_zero(m.tau[i] - (m.M * qdd)[i] - m.V[i] - m.G[i])     # (4.67) identically
    c = dm.check(m)
    assert c.symmetric and c.positive_definite and c.cholesky
    assert c.skew and c.energy and c.c_zero and c.v_equals_cqd


def test_a_non_christoffel_c_passes_4_152_but_fails_4_151():
    """ch4-review item 7: (4.51)'s C = [[−2hS2q̇2, −hS2q̇2], [hS2q̇1, 0]] gives the right V."""
    K, Pe = energies(read_links("R l=l1 m=m1; R l=l2 m=m2"))
    m = lg.lagrange(K, Pe, ["theta1", "theta2"])
    h, s2 = P("m2*l1*l2"), sympy.sin(sympy.Symbol("theta2"))
    d1, d2 = m.dq
    other = sympy.Matrix([[-2 * h * s2 * d2, -h * s2 * d2], [h * s2 * d1, 0]])
    qd = sympy.Matrix(m.dq)
    assert all(lg.residual_zero((other * qd)[i] - m.V[i]) for i in range(2))
    Mdot = m.M.applyfunc(lambda e: lg.time_derivative(e, m.q, m.dq, m.ddq))
    assert lg.residual_zero((qd.T * (Mdot / 2 - other) * qd)[0, 0])
    N = Mdot - 2 * other
    assert not lg.residual_zero(N[0, 1] + N[1, 0])


def test_d_terms_both_splits_give_v():
    K, Pe = energies(read_links("R l=l1 m=m1 rod; R l=l2 m=m2 rod"))
    m = lg.lagrange(K, Pe, ["theta1", "theta2"])
    for split in lg.SPLITS:
        D = lg.d_terms(m, split)["D3"]
        for i in range(2):
            v = sum(D[(i, j, k)] * m.dq[j] * m.dq[k] for j in range(2) for k in range(2))
            assert lg.residual_zero(v - m.V[i])
    paul, book = lg.d_terms(m, "paul")["D3"], lg.d_terms(m, "book")["D3"]
    assert lg.residual_zero(paul[(0, 0, 1)] - paul[(0, 1, 0)])
    assert equivalent(paul[(0, 0, 1)], "-m2*l1*l2*sin(q2)/2")        # (4.126): −½m2l²S2
    assert equivalent(book[(0, 0, 1)], "-m2*l1*l2*sin(q2)") and book[(0, 1, 0)] == 0      # (4.61)
    with pytest.raises(InputError):
        lg.d_terms(m, "equal")


def test_a_k_that_is_no_quadratic_form_is_named():
    m = lg.lagrange(P("m*dq1^2/2 + c*dq1"), P("0"), ["theta1"])
    assert not m.quadratic and [n.code for n in m.notes] == ["lagrange.not_quadratic"]


# ---------------------------------------------------------------- energies from links

def test_links_give_the_books_k_and_p():
    K, Pe = energies(read_links("R l=l1 m=m1; R l=l2 m=m2"))
    assert equivalent(K, "((m1 + m2)*l1^2 + m2*l2^2 + 2*m2*l1*l2*cos(q2))*dq1^2/2 + m2*l2^2*dq2^2/2 + (m2*l2^2 + m2*l1*l2*cos(q2))*dq1*dq2")
    assert equivalent(Pe, "(m1 + m2)*g*l1*sin(q1) + m2*g*l2*sin(q1 + q2)")
    K, Pe = energies(read_links("R l=l1 m=m1 rod; R l=l2 m=m2 rod"))
    m = lg.lagrange(K, Pe, ["theta1", "theta2"])
    assert all(equivalent(m.M[i, j], REFS["4.4"]["M"][i][j]) for i in range(2) for j in range(2))
    gen = REFS["4.4"]["general"]
    K, Pe = energies(read_links("R l=l1 m=m1 lc=lc1 I=I1; R l=l2 m=m2 lc=lc2 I=I2"))
    m = lg.lagrange(K, Pe, ["theta1", "theta2"])
    assert equivalent(m.tau[0], gen["tau1"]) and equivalent(m.tau[1], gen["tau2"])


def test_moving_base_exercise_4_5_with_and_without_dh():
    ref = REFS["ex4.5"]
    ren = {"theta1": "x0", "thetad1": "dx0", "thetadd1": "ddx0"}
    m = lg.lagrange(*energies(read_links("P; R l=l m=m", ["x0", "theta2"])), ["x0", "theta2"])
    assert equivalent(m.tau[0], ref["direct"]["F1 (force on base)"], ren)
    assert equivalent(m.tau[1], ref["direct"]["tau2"], ren)
    m = lg.lagrange(*energies(read_links("P; R l=l m=m offset=90", ["x0", "theta2"])), ["x0", "theta2"])
    assert equivalent(m.tau[0], ref["DH"]["F1"], ren) and equivalent(m.tau[1], ref["DH"]["tau2"], ren)


def test_motor_models_of_exercise_4_10():
    links = read_links("R l=l1 m=m_l1 lc=lc1 I=I_l1 Jm=J_m1 mm=m_m1; R l=l2 m=m_l2 lc=lc2 I=I_l2 Jm=J_m2 mm=m_m2")
    for rotor, ref in (("book", REFS["ex4.10"]["book"]), ("exact", REFS["ex4.10"]["exact"])):
        m = lg.lagrange(*energies(links, rotor=rotor), ["theta1", "theta2"])
        assert all(equivalent(m.M[i, j], ref["M"][i][j]) for i in range(2) for j in range(2)), rotor
    assert all(equivalent(m.G[i], REFS["ex4.10"]["book"]["G"][i]) for i in range(2))


@pytest.mark.parametrize("text", ["Q l=1", "R l=", "R wheel", "R body=cloud"])
def test_bad_link_descriptions_are_input_errors(text):
    with pytest.raises(InputError):
        energies(read_links(text))


def test_link_values_are_read_by_the_safe_parser():
    with pytest.raises(InputError):
        read_links("R l=__import__('os') m=1")


# ---------------------------------------------------------------- bounds and k_c1

def _m43():
    return lg.lagrange(*energies(read_links("R l=l1 m=m1; R l=l2 m=m2")), ["theta1", "theta2"])


def test_example_4_8_bounds_are_the_eigenvalues_at_q2_zero():
    m = _m43()
    b = dm.bounds(m, ranges={"theta2": (-math.pi / 2, math.pi / 2)})
    assert b.at_min == {"theta2": 0.0} and b.at_max == {"theta2": 0.0}
    assert equivalent(b.mu1_expr, REFS["4.8"]["mu1"]) and equivalent(b.mu2_expr, REFS["4.8"]["mu2"])
    one = {"m1": 1, "m2": 1, "l1": 1, "l2": 1}
    b = dm.bounds(m, values=one)
    assert b.mu1 == pytest.approx(3 - 2 * math.sqrt(2), abs=1e-9) and b.mu2 == pytest.approx(3 + 2 * math.sqrt(2), abs=1e-9)
    # the book's element-wise values are no bounds: M − μI is indefinite somewhere
    M0 = np.array([[2.0, 1.0], [1.0, 1.0]])          # θ2 = 90°: the book's "lower" matrix
    assert np.linalg.eigvalsh(M0 - 1.0 * np.eye(2)).min() < 0
    _, _, mu1, mu2 = dm.elementwise(m, ranges={"theta2": (-math.pi / 2, math.pi / 2)})
    assert equivalent(mu1, REFS["4.8"]["book"]["mu1"]) and equivalent(mu2, REFS["4.8"]["book"]["mu2"])


def test_bounds_hold_at_random_points():
    m = _m43()
    rng = np.random.default_rng(7)
    vals = {"m1": 0.7, "m2": 1.9, "l1": 1.3, "l2": 0.4}
    b = dm.bounds(m, values=vals)
    q2 = rng.uniform(-math.pi, math.pi, 500)
    env = {**{k: np.full(500, v) for k, v in vals.items()}, "theta2": q2}
    lam = np.linalg.eigvalsh(lg.matrix_numpy(m.M, env, 500))
    assert lam[:, 0].min() >= b.mu1 - 1e-9 and lam[:, -1].max() <= b.mu2 + 1e-9


def test_example_4_9_diagonal_bounds():
    names = ["theta1", "theta2", "theta3"]
    Ms = P("m1 + m2 + m3"), P("m1 + m2"), P("m1")
    qd = lg.coordinate_symbols(names)[1]
    K = sum(Ms[i] * qd[i] ** 2 for i in range(3)) / 2
    m = lg.lagrange(K, P("(m1 + m2 + m3)*g*q1"), names)
    b = dm.bounds(m)
    assert equivalent(b.mu1_expr, "m1") and equivalent(b.mu2_expr, "m1 + m2 + m3")


def test_example_4_10_kc1_and_the_tight_constant():
    C = sympy.Matrix([[P(x) for x in row] for row in REFS["4.10"]["C"]])
    q, dq, _ = lg.coordinate_symbols(["theta1", "theta2"])
    Ck, V = dm.ck_from_c(C, dq)
    for k, name in ((0, "C1"), (1, "C2")):
        assert all(equivalent(Ck[k][i, j], REFS["4.10"][name][i][j]) for i in range(2) for j in range(2))
    k = dm.kc1_of(Ck, V, q, dq)
    assert equivalent(k.kc1, REFS["4.10"]["k_c1"])
    assert k.tight == pytest.approx(1.6445, abs=5e-4)
    # the Christoffel C of the arm equals the given one: the same k_c1 from K
    m = lg.lagrange(*energies(read_links("R l=l1 m=m1 lc=lc1 I=I1; R l=l2 m=m2 lc=lc2 I=I2")), ["theta1", "theta2"])
    assert equivalent(dm.kc1(m).kc1, "4*m2*l1*lc2")


def test_kc1_without_a_common_factor_asks_for_values():
    K = P("(a + b*cos(q2))*dq1^2/2 + c*dq2^2/2 + d*sin(q2)*dq1*dq2")
    m = lg.lagrange(K, P("0"), ["theta1", "theta2"])
    with pytest.raises(InputError):
        dm.kc1(m)
    assert dm.kc1(m, values={"a": 3, "b": 1, "c": 1, "d": 0.5}).tight > 0


def test_notation_prints_the_books_form():
    m = _m43()
    nt = lg.Notation(["theta1", "theta2"], exact=True)
    t2 = nt.equation(m.tau[1], m.ddq)
    assert t2.startswith("(l2²m2 + l1l2m2C2)θ̈1") and "C12" in t2 and "S2θ̇1²" in t2
    assert nt.text(m.C[0, 1]) == "-l1l2m2S2(θ̇1 + θ̇2)"
