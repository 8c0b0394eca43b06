"""``robocalc dynamics`` and ``robocalc simulate`` as a user types them (§4.4, issue 11)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from reference import EX47_LINKS_TOML

EX47 = '''
name = "example-4.7"
convention = "standard"
gravity = [0, "-g", 0]
joints = [
  { type = "R", d = 0, a = "l", alpha = 0 },
  { type = "R", d = 0, a = "l", alpha = 0 },
]
# example 4.7: the pseudo-inertia (4.124) given the book's way, moments about the frame axes
''' + EX47_LINKS_TOML

# ch4.md, example 4.7 (4.126)–(4.128), as sympy text (this test's own reference, read by sympy)
BOOK_47 = {
    "D11": "m1*l**2/3 + 4*m2*l**2/3 + m2*l**2*cos(θ2)", "D12": "m2*l**2/3 + m2*l**2*cos(θ2)/2",
    "D22": "m2*l**2/3", "D111": "0", "D112": "-m2*l**2*sin(θ2)/2", "D121": "-m2*l**2*sin(θ2)/2",
    "D122": "-m2*l**2*sin(θ2)/2", "D211": "m2*l**2*sin(θ2)/2", "D212": "0", "D221": "0", "D222": "0",
    "D1": "m1*g*l*cos(θ1)/2 + m2*g*l*cos(θ1 + θ2)/2 + m2*g*l*cos(θ1)", "D2": "m2*g*l*cos(θ1 + θ2)/2",
    "τ1": "(m1*l**2/3 + 4*m2*l**2/3 + m2*l**2*cos(θ2))*ddθ1 + (m2*l**2/3 + m2*l**2*cos(θ2)/2)*ddθ2"
          " - m2*l**2*sin(θ2)*dθ2**2/2 - m2*l**2*sin(θ2)*dθ1*dθ2 + m1*g*l*cos(θ1)/2 + m2*g*l*cos(θ1 + θ2)/2"
          " + m2*g*l*cos(θ1) + I1act*ddθ1",
    "τ2": "(m2*l**2/3 + m2*l**2*cos(θ2)/2)*ddθ1 + m2*l**2*ddθ2/3 + m2*l**2*sin(θ2)*dθ1**2/2"
          " + m2*g*l*cos(θ1 + θ2)/2 + I2act*ddθ2",
}


def _same(a: str, b: str) -> bool:
    import sympy

    return sympy.simplify(sympy.sympify(a) - sympy.sympify(b)) == 0


def test_example_4_7_every_d_term_and_the_equations(cli, tmp_path):
    f = tmp_path / "ex47.toml"
    f.write_text(EX47, encoding="utf-8")
    out = cli(f"dynamics {f} --symbolic --json").json
    rows = {r["term"]: r["sympy"] for r in out["value"]}
    for term, ref in BOOK_47.items():
        assert _same(rows[term], ref), (term, rows[term])
    assert _same(rows["J1act"], "I1act")
    # the book's notation in the text: C2, S2, C12
    text = cli(f"dynamics {f}").out
    assert "C12" in text and "S2" in text and "D112" in text


def test_symbolic_steps_show_u_matrices_and_pseudo_inertias(cli):
    out = cli("dynamics planar-2r --steps --json").json
    titles = [s["title"] for s in out["steps"]]
    assert "U21 = ∂⁰T2/∂q1 (4.102)" in titles and "U212 = ∂U21/∂q2 (4.103)" in titles
    assert "U12 = ∂⁰T1/∂q2 (4.102)" not in titles          # zero for j > i (4.78)
    U21 = out["steps"][titles.index("U21 = ∂⁰T2/∂q1 (4.102)")]["value"]
    assert U21[0] == ["-S12", "-C12", "0", "-l1S1 - l2S12"]           # (4.123)
    J1 = out["steps"][titles.index("J1: pseudo-inertia of link 1 (4.87)")]["value"]
    assert J1[0] == ["(1/3)·l1²m1", "0", "0", "-(1/2)·l1m1"]           # (4.124)


def test_param_substitutes_in_symbols(cli):
    out = cli("dynamics planar-2r --param l1=1,l2=1,m1=3 --json").json
    rows = {r["term"]: r["sympy"] for r in out["value"]}
    assert _same(rows["D22"], "m2/3") and _same(rows["D11"], "1 + 4*m2/3 + m2*cos(θ2)")
    assert out["meta"]["params"] == {"l1": 1.0, "l2": 1.0, "m1": 3.0}


def _tau_2r(q, dq, ddq, m1=1.0, m2=1.0, l1=1.0, l2=1.0, g=9.81):
    # example 4.4 (4.59)/(4.60) written out (route A)
    c1, c2, c12, s2 = math.cos(q[0]), math.cos(q[1]), math.cos(q[0] + q[1]), math.sin(q[1])
    M = np.array([[m1 * l1**2 / 3 + m2 * (l1**2 + l2**2 / 3 + l1 * l2 * c2), m2 * (l2**2 / 3 + l1 * l2 * c2 / 2)],
                  [m2 * (l2**2 / 3 + l1 * l2 * c2 / 2), m2 * l2**2 / 3]])
    h = m2 * l1 * l2 * s2
    V = np.array([-h * dq[0] * dq[1] - h / 2 * dq[1] ** 2, h / 2 * dq[0] ** 2])
    G = np.array([(m1 / 2 + m2) * g * l1 * c1 + m2 * g * l2 * c12 / 2, m2 * g * l2 * c12 / 2])
    return M @ ddq + V + G, M, V, G


@pytest.mark.parametrize("at", ["30,45;10,-20;5,7", "30,45,10,-20,5,7", "0.5236rad,0.7854rad;10,-20;5,7"])
def test_inverse_dynamics_at_a_state_equals_example_4_4(cli, at):
    out = cli(f"dynamics planar-2r --at '{at}' --param m2=2,l2=0.5 --json").json
    q = [math.radians(30), math.radians(45)]
    dq, ddq = np.radians([10, -20]), np.radians([5, 7])
    tau, M, V, G = _tau_2r(q, dq, ddq, m2=2, l2=0.5)
    tol = 1e-12 if "rad" not in at else 1e-3
    np.testing.assert_allclose(out["value"], tau, atol=tol)
    if "rad" not in at:
        np.testing.assert_allclose(out["meta"]["M"], M, atol=1e-12)
        np.testing.assert_allclose(out["meta"]["V"], V, atol=1e-12)
        np.testing.assert_allclose(out["meta"]["G"], G, atol=1e-12)
        assert out["meta"]["dq"] == pytest.approx([10, -20])


def test_inverse_flag_and_rad(cli):
    a = cli("dynamics planar-2r --at '0.5,0.8;0.1,0.2;0.3,0.4' --rad --inverse --json").json
    tau, *_ = _tau_2r([0.5, 0.8], [0.1, 0.2], [0.3, 0.4])
    np.testing.assert_allclose(a["value"], tau, atol=1e-12)


def test_forward_dynamics_gives_back_the_accelerations(cli):
    tau, *_ = _tau_2r([math.radians(30), math.radians(45)], np.radians([10, 0]), np.radians([50, -20]))
    out = cli(f"dynamics planar-2r --at '30,45;10,0' --forward {float(tau[0])!r},{float(tau[1])!r} --json").json
    np.testing.assert_allclose(out["value"], [50, -20], atol=1e-9)                 # °/s²
    np.testing.assert_allclose(out["meta"]["ddq_si"], np.radians([50, -20]), atol=1e-11)


def test_puma_numbers_and_steps(cli):
    out = cli("dynamics puma560 --at '0,45,-90,0,30,0;10,0,0,0,0,0;0,20,0,0,0,0' --steps --json").json
    M = np.asarray(out["meta"]["M"])
    np.testing.assert_allclose(M, M.T, atol=1e-14)
    np.testing.assert_allclose(out["value"], M @ np.radians([0, 20, 0, 0, 0, 0]) + np.asarray(out["meta"]["V"])
                               + np.asarray(out["meta"]["G"]), atol=1e-12)
    assert any(n.startswith("actuators:") for n in out["notes"])
    assert len(out["steps"]) == 3 + 6 + 2


def test_check_passes_on_the_shipped_arms(cli):
    for robot in ("planar-2r", "puma560"):
        out = cli(f"dynamics {robot} --check --json").json
        assert all(out["meta"]["passed"].values()) and out["meta"]["states"] == 20
        assert all(r["result"] is True for r in out["value"])
    one = cli("dynamics planar-2r --check --at '10,20;1,2;3,4' --json").json
    assert one["meta"]["states"] == 1


def test_simulate_free_arm_reports_a_small_drift(cli):
    out = cli("simulate planar-2r --q0 0,0 --dt 0.005 --duration 1 --samples 5 --json").json
    assert out["meta"]["steps"] == 200 and len(out["value"]) == 5
    assert out["meta"]["relative_drift"] < 1e-6
    assert out["value"][0]["t"] == 0 and out["value"][-1]["t"] == pytest.approx(1.0)
    text = cli("simulate planar-2r --steps-count 10").out
    assert "energy drift" in text and "RK4" in text


def test_simulate_held_by_its_gravity_torque_stays(cli):
    _, _, _, G = _tau_2r([math.radians(30), math.radians(20)], [0, 0], [0, 0])
    out = cli(f"simulate planar-2r --q0 30,20 --tau {float(G[0])!r},{float(G[1])!r} --steps-count 20 --json").json
    np.testing.assert_allclose(out["meta"]["q_final"], [30, 20], atol=1e-8)


def test_macedonian(cli):
    assert "динамика на planar-2r" in cli("dynamics planar-2r --lang mk").out
    assert "отстапување на енергијата" in cli("simulate planar-2r --steps-count 3 --lang mk").out
    assert "проверка" in cli("dynamics planar-2r --check --lang mk").out


@pytest.mark.parametrize("line, code, text", [
    ("dynamics stanford --at '0,0,0,0,0,0;0,0,0,0,0,0;0,0,0,0,0,0'", 2, "no inertial data"),
    ("dynamics planar-2r --at '30,45;10,0'", 2, "Q;DQ;DDQ"),
    ("dynamics planar-2r --at '30,45;10,0;1'", 2, "q̈: planar-2r has 2 joints"),
    ("dynamics planar-2r --forward 1,2", 2, "--forward TAU needs"),
    ("dynamics planar-2r --at '30,45;0,0' --forward 1,2,3", 2, "τ: planar-2r has 2 joints"),
    ("dynamics", 2, "give a robot"),
    ("dynamics planar-2r --inverse", 2, "--inverse needs the state"),
    ("simulate planar-2r --duration -1", 2, "--duration must be positive"),
    ("simulate planar-2r --dt 0", 2, "--dt must be positive"),
    ("simulate planar-2r --dt 0.01 --steps-count 5 --duration 1", 2, "not both"),
    ("simulate planar-2r --steps-count 300000", 6, "at most"),
])
def test_errors(cli, line, code, text):
    r = cli(line)
    assert r.code == code and text in r.err, r.err


def test_missing_values_are_named(cli, tmp_path):
    f = tmp_path / "ex47.toml"
    f.write_text(EX47, encoding="utf-8")
    r = cli(f"dynamics {f} --at '0,0;0,0;0,0'")
    assert r.code == 2 and "no value for I1act, I2act, g, l, m1, m2:" in r.err


def test_a_too_large_symbolic_model_is_exit_6_with_the_way_out(cli, monkeypatch):
    monkeypatch.setenv("ROBOCALC_EXACT_SECONDS", "0.3")
    r = cli("dynamics puma560 --symbolic")
    assert r.code == 6 and "use --at (numeric)" in r.err
