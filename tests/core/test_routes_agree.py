"""Routes A and B agree (issue 11): on several arms, M, V and G from Lagrange's equations on K and P
(route A: K and P from a planar link description, core/energy.energies, and from the robot file's
[[links]] through the frames, core/energy.robot_energies) equal the Uicker–Paul D-terms (route B,
core/dynamics.symbolic_dynamics) symbolically, and both equal recursive Newton–Euler numerically
at seeded random states."""

from __future__ import annotations

import functools
import tomllib

import numpy as np
import pytest

from robocalc.core import dynamics as dyn
from robocalc.core import energy
from robocalc.core import lagrange as lg
from robocalc.core import newton_euler as ne
from robocalc.robots import load_robot, robot_from_dict
from reference import EX47_LINKS_TOML

PLANAR_3R = """
name = "planar-3r-links"
joints = [{ type = "R", a = "l1" }, { type = "R", a = "l2" }, { type = "R", a = "l3" }]
gravity = [0, "-g", 0]
[params]
l1 = 1.0
l2 = 0.8
l3 = 0.5
m1 = 1.5
m2 = 1.2
m3 = 0.7
lc2 = 0.3
I2 = 0.05
g = 9.81
[[links]]                       # a uniform rod
mass = "m1"
com = ["-l1/2", 0, 0]
inertia = [0, "m1*l1^2/12", "m1*l1^2/12", 0, 0, 0]
[[links]]                       # CoM lc2 from the joint, centroidal I2 about z
mass = "m2"
com = ["lc2 - l2", 0, 0]
inertia = [0, 0, "I2", 0, 0, 0]
[[links]]                       # a point mass at the end
mass = "m3"
"""
PLANAR_3R_LINKS = "R l=l1 m=m1 rod; R l=l2 m=m2 lc=lc2 I=I2; R l=l3 m=m3"

# planar-rp's table (θ1 offset 90°, α1 = 90°: z1 along the arm, y1 out of the plane)
PLANAR_RP = """
name = "planar-rp-links"
joints = [{ type = "R", alpha = 90, offset = 90 }, { type = "P", theta = 0 }]
gravity = [0, "-g", 0]
[params]
m1 = 2.0
m2 = 1.0
lc1 = 0.4
b = 0.25
I1 = 0.1
I2 = 0.03
g = 9.81
[[links]]
mass = "m1"
com = [0, 0, "lc1"]
inertia = [0.2, "I1", 0.2, 0, 0, 0]
[[links]]                       # the slide's CoM b behind its end
mass = "m2"
com = [0, 0, "-b"]
inertia = [0.1, "I2", 0.1, 0, 0, 0]
"""

# example 4.7 (4.119)-(4.128): the book's pseudo-inertias (4.124) as moments about the frame axes
# (Jxx = 0, Jyy = Jzz = ml²/3), r̄ = [−l/2, 0, 0], g along −y0, actuator inertias I1act, I2act
EXAMPLE_4_7 = """
name = "example-4.7"
joints = [{ type = "R", a = "l" }, { type = "R", a = "l" }]
gravity = [0, "-g", 0]
[params]
l = 0.9
m1 = 1.3
m2 = 0.8
I1act = 0.02
I2act = 0.01
g = 9.81
""" + EX47_LINKS_TOML
EXAMPLE_4_7_LINKS = [energy.Link("R", "theta1"), energy.Link("R", "theta2")]


def _spatial(joints: str, seed: int, name: str) -> str:
    """A spatial table with seeded numeric inertias (positive definite tensors, CoMs off the axes)."""
    rng = np.random.default_rng(seed)
    n = joints.count("type")
    text = f'name = "{name}"\njoints = [{joints}]\ngravity = [0, 0, "-g"]\n[params]\ng = 9.81\nl1 = 1.0\nl2 = 0.8\n' \
           f'l3 = 0.6\nd2 = 0.2\n'
    for _ in range(n):
        A = rng.normal(size=(3, 3))
        I = A @ A.T / 4 + 0.05 * np.eye(3)
        c = rng.normal(size=3) * 0.2
        text += (f"[[links]]\nmass = {rng.uniform(0.5, 3):.3f}\ncom = [{c[0]:.3f}, {c[1]:.3f}, {c[2]:.3f}]\n"
                 f"inertia = [{I[0, 0]:.4f}, {I[1, 1]:.4f}, {I[2, 2]:.4f}, {I[0, 1]:.4f}, {I[1, 2]:.4f}, "
                 f"{I[0, 2]:.4f}]\n")
    return text


SPATIAL_3R = _spatial('{ type = "R", d = "l1", alpha = 90 }, { type = "R", a = "l2" }, { type = "R", a = "l3" }',
                      7, "spatial-3r-links")
STANFORD_RRP = _spatial('{ type = "R", alpha = -90 }, { type = "R", d = "d2", alpha = 90 }, { type = "P", theta = 0 }',
                        8, "stanford-rrp-links")


def _robot(text: str):
    return robot_from_dict(tomllib.loads(text))


def _planar_rp_links():
    import sympy

    m1, m2, lc1, b, I1, I2 = sympy.symbols("m1 m2 lc1 b I1 I2")
    return [energy.Link("R", "theta1", mass=m1, body="com", lc=lc1, inertia=I1),
            energy.Link("P", "d2", mass=m2, body="com", lc=-b, inertia=I2)]


def _example_4_7_links():
    import sympy

    l, m1, m2, J1, J2 = sympy.symbols("l m1 m2 I1act I2act")
    return [energy.Link("R", "theta1", length=l, mass=m1, body="rod", rotor=J1),
            energy.Link("R", "theta2", length=l, mass=m2, body="rod", rotor=J2)]


def _planar_links(text):
    def expr(v):
        from robocalc import parsing

        return parsing.to_sympy(parsing.parse_expression(v, shorthand=True))

    from robocalc.parsing.shorthand import canonical

    return lambda: energy.read_links(text, None, expr=expr, angle=float, name=canonical)


#: (robot, planar link description for energies() or None)
ARMS = {
    "planar-2r": (lambda: load_robot("planar-2r"), _planar_links("R l=l1 m=m1 rod; R l=l2 m=m2 rod")),
    "planar-3r": (lambda: _robot(PLANAR_3R), _planar_links(PLANAR_3R_LINKS)),
    "planar-rp": (lambda: _robot(PLANAR_RP), _planar_rp_links),
    "example-4.7": (lambda: _robot(EXAMPLE_4_7), _example_4_7_links),
    "spatial-3r": (lambda: _robot(SPATIAL_3R), None),
    "stanford-rrp": (lambda: _robot(STANFORD_RRP), None),
}


def _route_b(robot, names):
    """Route B's M, V, G in route A's plain symbols (θ1 -> theta1, dθ1 -> thetad1, l1 -> l1)."""
    import sympy

    s = dyn.symbolic_dynamics(robot)
    q, dq, _ = lg.coordinate_symbols(names)
    rep = dict(zip(s.q, q)) | dict(zip(s.dq, dq))
    free = set().union(*(e.free_symbols for e in [*s.M, *s.V, *s.G]))
    rep |= {x: sympy.Symbol(x.name) for x in free if x not in rep}
    return s.M.xreplace(rep), s.V.xreplace(rep), s.G.xreplace(rep)


def _same(a, b, model, params, rng) -> None:
    """a ≡ b: the difference simplifies to 0, or is < 1e-12 at seeded random states."""
    if lg.residual_zero(a - b):
        return
    env = {k: np.full(5, v) for k, v in params.items()}
    for x in model.q + model.dq:
        env[x.name] = rng.uniform(-2, 2, 5)
    d = lg.to_numpy(a - b, env)
    assert np.max(np.abs(d)) < 1e-12, (a, b)


@functools.lru_cache(maxsize=None)     # each arm's models once for both tests (a spatial 3R takes ~10 s)
def _models(which):
    make_robot, make_links = ARMS[which]
    robot = make_robot()
    names = energy.coordinate_names(robot)
    K, P, _ = energy.robot_energies(robot, names)
    models = {"robot file": lg.lagrange(K, P, names)}
    if make_links is not None:
        K2, P2 = energy.energies(make_links())
        models["planar links"] = lg.lagrange(K2, P2, names)
    return robot, names, models


@pytest.mark.parametrize("which", list(ARMS))
def test_route_a_equals_route_b_symbolically(which):
    robot, names, models = _models(which)
    M, V, G = _route_b(robot, names)
    rng = np.random.default_rng(3)
    n = robot.n
    for model in models.values():
        for i in range(n):
            for j in range(n):
                _same(model.M[i, j], M[i, j], model, robot.params, rng)
            _same(model.V[i], V[i], model, robot.params, rng)
            _same(model.G[i], G[i], model, robot.params, rng)


@pytest.mark.parametrize("which", list(ARMS))
def test_route_a_equals_newton_euler_numerically(which):
    robot, names, models = _models(which)
    rng = np.random.default_rng(11)
    S = 6
    q, dq, ddq = rng.uniform(-2, 2, size=(3, S, robot.n))
    tau_ne = ne.rne(robot, q, dq, ddq)
    Mne = np.array([ne.mass_matrix(robot, x) for x in q])
    Gne = ne.gravity_torque(robot, q)
    for label, model in models.items():
        env = {k: np.full(S, v) for k, v in robot.params.items()}
        for k, x in enumerate(model.q):
            env[x.name] = q[:, k]
            env[model.dq[k].name] = dq[:, k]
            env[model.ddq[k].name] = ddq[:, k]
        import sympy

        tau = lg.matrix_numpy(sympy.Matrix(model.tau), env, S)[:, :, 0]
        np.testing.assert_allclose(tau, tau_ne, atol=1e-9, err_msg=label)
        np.testing.assert_allclose(lg.matrix_numpy(model.M, env, S), Mne, atol=1e-9, err_msg=label)
        np.testing.assert_allclose(lg.matrix_numpy(model.G, env, S)[:, :, 0], Gne, atol=1e-9, err_msg=label)


def test_example_4_7_route_a_gives_the_books_d_terms():
    """(4.126) with the actuator inertias on the diagonal (4.115), from the robot file's K and P."""
    import sympy

    robot, names, models = _models("example-4.7")
    model = models["robot file"]
    l, m1, m2, g, J1, J2 = sympy.symbols("l m1 m2 g I1act I2act")
    C2, S2 = sympy.cos(model.q[1]), sympy.sin(model.q[1])
    M = sympy.Matrix([[m1 * l**2 / 3 + 4 * m2 * l**2 / 3 + m2 * l**2 * C2 + J1, m2 * l**2 / 3 + m2 * l**2 * C2 / 2],
                      [m2 * l**2 / 3 + m2 * l**2 * C2 / 2, m2 * l**2 / 3 + J2]])
    assert all(lg.residual_zero(x) for x in model.M - M)
    D = lg.d_terms(model)["D3"]
    assert lg.residual_zero(D[(0, 0, 1)] + m2 * l**2 * S2 / 2) and lg.residual_zero(D[(1, 0, 0)] - m2 * l**2 * S2 / 2)
    q1 = model.q[0]
    assert lg.residual_zero(model.G[0] - (m1 * g * l * sympy.cos(q1) / 2 + m2 * g * l * sympy.cos(q1 + model.q[1]) / 2
                                          + m2 * g * l * sympy.cos(q1)))


def test_spatial_kinetic_energy_is_the_numeric_one():
    """K and P of the spatial file's links equal Newton–Euler's numeric energies (core/newton_euler)."""
    robot = _robot(SPATIAL_3R)
    names = energy.coordinate_names(robot)
    K, P, _ = energy.robot_energies(robot, names)
    rng = np.random.default_rng(5)
    q, dq = rng.uniform(-2, 2, size=(2, 4, robot.n))
    env = {k: np.full(4, v) for k, v in robot.params.items()}
    qs, dqs, _ = lg.coordinate_symbols(names)
    for k in range(robot.n):
        env[qs[k].name], env[dqs[k].name] = q[:, k], dq[:, k]
    np.testing.assert_allclose(lg.to_numpy(K, env), [ne.kinetic_energy(robot, a, b) for a, b in zip(q, dq)], atol=1e-12)
    Pn = np.array([ne.potential_energy(robot, a) for a in q])
    # a potential is defined up to a constant
    np.testing.assert_allclose(lg.to_numpy(P, env) - Pn, (lg.to_numpy(P, env) - Pn)[0], atol=1e-12)
