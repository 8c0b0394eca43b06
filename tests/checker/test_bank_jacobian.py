"""The bank's Jacobian exercises (§3.2, §3.7: Examples 3.1–3.4, 3.11–3.14, exercise 3.6): each key
against an independent computation (central differences of the positions or of the shipped robots'
D-H forward kinematics written out with numpy, explicit numpy products, the digest's numbers), and
typical wrong answers named through `robocalc check` as a student runs it."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from answer_check import _check

from reference import Rx, Rz, dh_fk, robot_rows
from robocalc import parsing
from robocalc.checker import ops
from robocalc.checker.bank import compute_alternatives, load_bank

ROOT = Path(__file__).resolve().parents[2]
ROBOTS = ROOT / "robocalc" / "data" / "robots"
RNG = np.random.default_rng(310)


@pytest.fixture(scope="module")
def bank():
    return load_bank(ROOT / "exercises")


def at(rows, env):
    """A symbolic key (rows of calculator text) at a point: {name: value} (radians, lengths)."""
    return np.array([[float(parsing.evaluate(parsing.parse_expression(x, shorthand=True), env)) for x in r]
                     for r in rows])


def fd(f, q, h=1e-6):
    """∂f/∂q by central differences (independent of sympy and of robocalc)."""
    q = np.asarray(q, float)
    cols = []
    for j in range(q.size):
        e = np.zeros_like(q)
        e[j] = h
        cols.append((np.asarray(f(q + e)) - np.asarray(f(q - e))) / (2 * h))
    return np.column_stack(cols)


def planar(l1, l2):
    return lambda q: np.array([l1 * math.cos(q[0]) + l2 * math.cos(q[0] + q[1]),
                               l1 * math.sin(q[0]) + l2 * math.sin(q[0] + q[1])])


def robot_fk(name):
    """The hand position of a shipped robot from its TOML table (reference.dh_fk), q in the file's order."""
    rows = robot_rows(ROBOTS / f"{name}.toml")

    def p(q):
        tab = [(th + qi, d, a, al) if t == "R" else (th, d + qi, a, al) for (t, th, d, a, al), qi in zip(rows, q)]
        return dh_fk(tab)[:3, 3]
    return p


# ---------------------------------------------------------------- keys against independent methods

@pytest.mark.parametrize("eid", ["example-3.1", "ex-3.6"])
def test_2r_jacobian_is_the_derivative_of_the_tip(bank, eid):
    key = bank.key(eid)["a"]
    for _ in range(5):
        l1, l2 = RNG.uniform(0.2, 2, 2)
        q = RNG.uniform(-math.pi, math.pi, 2)
        got = at(key, {"theta1": q[0], "theta2": q[1], "l1": l1, "l2": l2})
        assert np.allclose(got, fd(planar(l1, l2), q), atol=1e-7)


def test_example_3_2_position_jacobian(bank):
    key = bank.key("example-3.2")["a"]
    d2 = 0.4

    def P(q):
        t1, t2, d3 = q[0], q[1], q[2]
        return np.array([math.cos(t1) * math.sin(t2) * d3 - math.sin(t1) * d2,
                         math.sin(t1) * math.sin(t2) * d3 + math.cos(t1) * d2, math.cos(t2) * d3])
    for _ in range(4):
        q = np.concatenate([RNG.uniform(-math.pi, math.pi, 2), [RNG.uniform(0.2, 1.5)], RNG.uniform(-3, 3, 3)])
        env = dict(zip(["theta1", "theta2", "d3", "theta4", "theta5", "theta6"], q), d2=d2)
        J = at(key, env)
        assert J.shape == (3, 6)
        assert np.allclose(J, fd(P, q), atol=1e-7)
        x, y = P(q)[:2]
        assert np.allclose(J[:2, 0], [-y, x])          # the book's (−y, x, 0)


def test_example_3_3_is_the_product(bank):
    J = np.array([[0, 5, 0], [0, 0, 0], [0, 0, -1], [0, 0, 0], [0, -1, 0], [1, 0, 0]], float)
    D = J @ np.array([0.1, -0.1, 0.5])
    assert np.allclose(bank.key("example-3.3")["a"], D)
    assert np.allclose(D, [-0.5, 0, -0.5, 0, 0.1, 0.1])
    assert np.allclose(compute_alternatives(bank["example-3.3"], "a")["rotations first, [δ; d]"],
                       [0, 0.1, 0.1, -0.5, 0, -0.5])


def test_example_3_4_E_R_inverts_the_rate_matrix(bank):
    key = bank.key("example-3.4")["a"]
    z, x = np.array([0, 0, 1.0]), np.array([1.0, 0, 0])
    for _ in range(6):
        phi, th = RNG.uniform(-math.pi, math.pi), RNG.uniform(0.2, 2.9)
        # ω = B·(φ̇, θ̇, ψ̇): the axes z, Rot(z,φ)·x, Rot(z,φ)·Rot(x,θ)·z (R = Rz Rx Rz)
        B = np.column_stack([z, Rz(phi) @ x, Rz(phi) @ Rx(th) @ z])
        assert np.allclose(at(key, {"phi": phi, "theta": th}) @ B, np.eye(3), atol=1e-9)
    assert np.allclose(bank.key("example-3.4")["b"], [0, math.pi])
    # RPY (Tait-Bryan): the rates fail at cos θ = 0 instead
    assert np.allclose(ops.call("jacobian.rates_singular", {"seq": "rpy"}), [math.pi / 2, 3 * math.pi / 2])


@pytest.mark.parametrize("eid,robot,order", [("example-3.11", "cylindrical", [2, 0, 1]),
                                             ("example-3.12", "spherical", [2, 1, 0])])
def test_cylindrical_and_spherical_J_v_are_the_shipped_robots_columns(bank, eid, robot, order):
    """Book variables (r, α, l) / (r, β, γ); the robots' joints (α, l, r) / (γ, β, r): ``order``
    picks the robot's joint for each book column."""
    key = bank.key(eid)["a"]
    p = robot_fk(robot)
    names = ["r", "alpha", "l"] if robot == "cylindrical" else ["r", "beta", "gamma"]
    for _ in range(5):
        book = {"r": RNG.uniform(0.2, 1.5), "alpha": RNG.uniform(-3, 3), "l": RNG.uniform(0.1, 1),
                "beta": RNG.uniform(0.2, 2.9), "gamma": RNG.uniform(-3, 3)}
        if robot == "cylindrical":
            q = np.array([book["alpha"], book["l"], book["r"]])
        else:
            q = np.array([book["gamma"], book["beta"], book["r"]])
        J = fd(p, q)[:, order]
        assert np.allclose(at(key, {n: book[n] for n in names}), J, atol=1e-7)


def test_example_3_13_velocity(bank):
    r, b, g = 0.25, math.radians(45), math.radians(60)
    J = np.array([[math.sin(b) * math.cos(g), r * math.cos(b) * math.cos(g), -r * math.sin(b) * math.sin(g)],
                  [math.sin(b) * math.sin(g), r * math.cos(b) * math.sin(g), r * math.sin(b) * math.cos(g)],
                  [math.cos(b), -r * math.sin(b), 0]])
    key = bank.key("example-3.13")
    assert np.allclose(key["a"], J)
    assert np.allclose(key["b"], J @ [0.05, 0.02, 0.06])
    assert np.allclose(key["b"], [0.010260, 0.038984, 0.031820], atol=1e-6)     # ch3.md


def test_example_3_14_is_jacob0_of_the_planar_arm(bank):
    key = bank.key("example-3.14")
    l1, l2, q = 0.5, 0.3, np.radians([30, 45])
    env = {"theta1": q[0], "theta2": q[1], "l1": l1, "l2": l2}
    J = at(key["c"], env)
    assert np.allclose(J, [[-0.539778, -0.289778], [0.510658, 0.077646], [0, 0], [0, 0], [0, 0], [1, 1]],
                       atol=1e-6)                                                 # ch3.md: rtb jacob0
    assert np.allclose(at(key["a"], env), J[:3]) and np.allclose(at(key["b"], env), J[3:])
    num = ops.call("jacobian.robot", {"robot": {"name": "planar-2r", "params": {"l1": 0.5, "l2": 0.3}},
                                      "q": [30, 45], "rows": ["dx", "dy", "δz"]})
    assert np.allclose(num, J[[0, 1, 5]])


def test_exercise_3_6_numbers(bank):
    key = bank.key("ex-3.6")
    q = np.radians([167.028, -156.44])
    J = fd(planar(0.5, 0.3), q)
    assert np.allclose(np.linalg.det(J), -0.059956, atol=1e-6)
    assert np.allclose(key["c"], np.linalg.inv(J), atol=1e-6)
    assert np.allclose(key["c"], [[-4.918445, -0.919396], [-3.208129, 2.791381]], atol=1e-5)
    assert np.allclose(key["d"], J @ [1, 3], atol=1e-7)
    assert np.allclose(key["d"], [-0.332732, 0.692329], atol=1e-6)
    env = {"theta1": 0.7, "theta2": 1.1, "l1": 0.5, "l2": 0.3}
    assert np.allclose(at(key["b"], env), np.linalg.inv(fd(planar(0.5, 0.3), [0.7, 1.1])), atol=1e-7)
    # ch3-review.md item 7: θ2 measured absolutely
    alt = compute_alternatives(bank["ex-3.6"], "d")["θ2 measured from x0 (absolute angles)"]
    assert np.allclose(alt, [0.247501, -1.312218], atol=1e-6)


# ---------------------------------------------------------------- through `robocalc check`

def test_book_style_answers_are_graded_correct(cli, tmp_path):
    r, parts = _check(cli, tmp_path, {
        "example-3.1": {"a": [["-l1*S1 - l2*S12", "-l2*S12"], ["l1*C1 + l2*C12", "l2*C12"]]},
        "example-3.13": {"a": "[0.354 0.088 -0.153; 0.612 0.153 0.088; 0.707 -0.177 0]",
                         "b": "[0.0103, 0.0389, 0.0319]"},
        "ex-3.6": {"d": "[-0.3327, 0.6923]",
                   "b": [["C12/(l1*S2)", "S12/(l1*S2)"],
                         ["-(l1*C1 + l2*C12)/(l1*l2*S2)", "-(l1*S1 + l2*S12)/(l1*l2*S2)"]]},
    })
    assert r.code in (0, 1), r.err      # 1: some parts are not (all) answered or wrong
    for k in [("example-3.1", "a"), ("example-3.13", "a"), ("example-3.13", "b"), ("ex-3.6", "d"), ("ex-3.6", "b")]:
        assert parts[k]["status"] == "correct", parts[k]


def test_typical_mistakes_are_named(cli, tmp_path):
    r, parts = _check(cli, tmp_path, {
        "example-3.1": {"a": [["-l1*S1 - l2*S12", "l1*C1 + l2*C12"], ["-l2*S12", "l2*C12"]]},
        "example-3.3": {"a": "[0, 0.1, 0.1, -0.5, 0, -0.5]"},
        "example-3.14": {"c": [["0", "0"], ["0", "0"], ["1", "1"],
                               ["-l1*S1 - l2*S12", "-l2*S12"], ["l1*C1 + l2*C12", "l2*C12"], ["0", "0"]]},
        "example-3.13": {"b": "[0.0176, 0.0308, 0.0353]"},
        "ex-3.6": {"d": "[0.2475, -1.3122]"},
        "example-3.4": {"a": [["0", "cos(phi)", "sin(phi)*sin(theta)"], ["0", "sin(phi)", "-sin(theta)*cos(phi)"],
                              ["1", "0", "cos(theta)"]]},
    })
    assert r.code in (0, 1), r.err      # 1: some parts are not (all) answered or wrong
    expect = {("example-3.1", "a"): "Jᵀ", ("example-3.3", "a"): "translations come first",
              ("example-3.14", "c"): "J_v above J_ω", ("example-3.13", "b"): "rad/s",
              ("ex-3.6", "d"): "relative to link 1", ("example-3.4", "a"): "E_R = B⁻¹"}
    for k, words in expect.items():
        assert parts[k]["status"] == "incorrect", parts[k]
        assert words in str(parts[k]), parts[k]


def test_a_wrong_symbolic_jacobian_names_the_entry(cli, tmp_path):
    # the sign of ∂y/∂θ1 lost in example 3.11
    r, parts = _check(cli, tmp_path, {"example-3.11": {"a": [["cos(alpha)", "-r*sin(alpha)", "0"],
                                                             ["sin(alpha)", "-r*cos(alpha)", "0"], ["0", "0", "1"]]}})
    p = parts[("example-3.11", "a")]
    assert p["status"] == "incorrect", p
    assert p["details"]["entries"] == ["(2,2)"], p
