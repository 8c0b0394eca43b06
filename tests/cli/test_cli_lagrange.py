"""`robocalc lagrange` (§4.2–4.5, route A) as a user types it: every worked example and exercise of
the bank that it covers, compared with the ch4 digest's references by evaluation (never by text)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from reference import CH4 as REFS, equivalent

K43 = "((m1 + m2)*l1^2 + m2*l2^2 + 2*m2*l1*l2*C2)*dq1^2/2 + m2*l2^2*dq2^2/2 + (m2*l2^2 + m2*l1*l2*C2)*dq1*dq2"
P43 = "(m1 + m2)*g*l1*S1 + m2*g*l2*S12"


def run(cli, line):
    r = cli(line + " --json")
    assert r.code == 0, r.err
    return r.json["meta"]


def test_example_4_1_one_dof(cli):
    m = run(cli, "lagrange --K 'm2*l2^2*cos(alpha)^2*dq1^2/2' --P 'm1*g*l1 + m2*g*(l1 + l2*sin(alpha))' --q q1")
    assert equivalent(m["tau"][0], REFS["4.1"]["tau1"]) and m["G"] == ["0"] and m["C"] == [["0"]]


def test_example_4_2_has_the_terms_the_book_leaves_out(cli):
    m = run(cli, "lagrange --K 'm2*l2^2*(cos(q2)^2*dq1^2 + dq2^2)/2' --P 'm1*g*l1 + m2*g*(l1 + l2*sin(q2))' --q q1,q2")
    ref = REFS["4.2"]
    assert equivalent(m["tau"][0], ref["tau1"]) and equivalent(m["tau"][1], ref["tau2"])
    assert not equivalent(m["tau"][0], "m2*l2^2*cos(q2)^2*ddq1")        # the book's (4.27)


def test_example_4_3_text_json_and_steps(cli):
    m = run(cli, f"lagrange --K '{K43}' --P '{P43}' --q q1,q2")
    ref = REFS["4.3"]
    assert equivalent(m["tau"][0], ref["tau1"]) and equivalent(m["tau"][1], ref["tau2"])
    assert all(equivalent(m["M"][i][j], ref["M"][i][j]) for i in range(2) for j in range(2))
    assert all(equivalent(m["C"][i][j], ref["C_christoffel"][i][j]) for i in range(2) for j in range(2))
    assert equivalent(m["D"]["D112"], "-m2*l1*l2*sin(q2)") and equivalent(m["D"]["D121"], "-m2*l1*l2*sin(q2)")
    r = cli(f"lagrange --K '{K43}' --P '{P43}' --q q1,q2 --steps")
    assert r.code == 0
    for label in ("L = K − P (4.4)", "∂L/∂θ̇1", "d/dt ∂L/∂θ̇1", "∂L/∂θ2", "C_1 = [c_ij1] (4.154)", "D-terms (4.62)"):
        assert label in r.out, label
    assert "(l1²m1 + l1²m2 + l2²m2 + 2l1l2m2C2)θ̈1" in r.out and "gl2m2C12" in r.out


def test_example_4_4_from_links_and_the_book_split(cli):
    m = run(cli, "lagrange --links 'R l=l1 m=m1 rod; R l=l2 m=m2 rod' --split book")
    ref = REFS["4.4"]
    assert equivalent(m["tau"][0], ref["tau1"]) and equivalent(m["tau"][1], ref["tau2"])
    assert all(equivalent(m["G"][i], ref["G"][i]) for i in range(2))
    assert equivalent(m["D"]["D112"], "-m2*l1*l2*sin(q2)") and m["D"]["D121"] == "0"     # (4.61)
    assert m["coordinates"] == ["theta1", "theta2"]


def test_example_4_8_bounds_not_the_books(cli):
    m = run(cli, f"lagrange --K '{K43}' --P '{P43}' --q q1,q2 --bounds --range q2=-90:90")
    b = m["bounds"]
    assert equivalent(b["mu1"], REFS["4.8"]["mu1"]) and equivalent(b["mu2"], REFS["4.8"]["mu2"])
    assert b["at_min"] == {"theta2": 0.0}
    m = run(cli, f"lagrange --K '{K43}' --P '{P43}' --q q1,q2 --bounds --range q2=-90:90 --at m1=1,m2=1,l1=1,l2=1")
    assert m["bounds"]["mu1_value"] == pytest.approx(3 - 2 * math.sqrt(2), abs=1e-9)
    assert m["bounds"]["mu2_value"] == pytest.approx(3 + 2 * math.sqrt(2), abs=1e-9)


def test_example_4_9_cartesian_arm(cli):
    m = run(cli, "lagrange --K '((m1 + m2 + m3)*dq1^2 + (m1 + m2)*dq2^2 + m1*dq3^2)/2' --P '(m1 + m2 + m3)*g*q1' "
                 "--q q1,q2,q3 --bounds --check")
    assert all(equivalent(m["M"][i][j], REFS["4.9"]["M"][i][j]) for i in range(3) for j in range(3))
    assert equivalent(m["bounds"]["mu1"], "m1") and equivalent(m["bounds"]["mu2"], "m1 + m2 + m3")
    assert m["checks"]["positive_definite"] and m["C"] == [["0"] * 3] * 3


def test_example_4_10_kc1_four_h_and_the_tight_value(cli):
    m = run(cli, "lagrange --links 'R l=l1 m=m1 lc=lc1 I=I1; R l=l2 m=m2 lc=lc2 I=I2' --bounds")
    assert equivalent(m["bounds"]["kc1"], REFS["4.10"]["k_c1"])
    assert m["bounds"]["tight"] == pytest.approx(1.6445, abs=5e-4)
    assert equivalent(m["bounds"]["tight_factor"], "m2*l1*lc2")


def test_check_reports_every_property(cli):
    m = run(cli, f"lagrange --K '{K43}' --P '{P43}' --q q1,q2 --check")
    c = m["checks"]
    assert all(c[k] for k in ("symmetric", "positive_definite", "cholesky", "skew", "energy", "c_zero", "v_equals_cqd"))
    assert c["drawn"] == ["g", "l1", "l2", "m1", "m2"]
    r = cli(f"lagrange --K '{K43}' --P '{P43}' --q q1,q2 --check --lang mk")
    assert r.code == 0 and "својства (§4.5)" in r.out and "да" in r.out


def test_at_gives_numbers(cli):
    m = run(cli, f"lagrange --K '{K43}' --P '{P43}' --q q1,q2 --at m1=1,m2=1,l1=1,l2=1,g=9.81,q1=0,q2=90,dq1=1,dq2=0,ddq1=0,ddq2=0")
    # τ2 = m2l1l2S2q̇1² + m2gl2C12 at θ1 = 0, θ2 = 90°: 1 + 9.81·cos 90° = 1
    assert m["tau_at"][1] == pytest.approx(1.0, abs=1e-12)
    assert np.allclose(m["M_at"], [[3.0, 1.0], [1.0, 1.0]], atol=1e-12)


@pytest.mark.parametrize("args,ref,ren", [
    ("--K 'm*dx^2/2' --P 'k*x^2/2' --q x", [REFS["ex4.1"]["F"]], {"theta1": "x", "thetad1": "dx", "thetadd1": "ddx"}),
    ("--links 'P m=m1; R l=l m=m2 offset=-90' --P 'k*x^2/2' --q x,q2", [REFS["ex4.2"]["F"], REFS["ex4.2"]["tau"]],
     {"theta1": "x", "thetad1": "dx", "thetadd1": "ddx"}),
    ("--links 'R l=l1 m=m1; R l=l2 m=m2'", [REFS["ex4.3"]["A"]["tau1"], REFS["ex4.3"]["A"]["tau2"]], None),
    ("--K '(m1 + m2)*l1^2*dq1^2/2 + m2*l2^2*dq2^2/2 + m2*l1*l2*cos(q1 - q2)*dq1*dq2' "
     "--P '-(m1 + m2)*g*l1*cos(q1) - m2*g*l2*cos(q2)' --q q1,q2", [REFS["ex4.3"]["B"]["tau1"], REFS["ex4.3"]["B"]["tau2"]], None),
    ("--links 'R l=l m=m'", [REFS["ex4.4"]["tau1"]], None),
    ("--links 'R l=l m=m offset=-90'", [REFS["ex4.4"]["alternatives"]["theta from downward vertical"]], None),
    ("--links 'R l=l m=m' --gravity none", [REFS["ex4.4"]["alternatives"]["horizontal plane (vertical joint axis)"]], None),
    ("--links 'P; R l=l m=m' --q x0,q2", [REFS["ex4.5"]["direct"]["F1 (force on base)"], REFS["ex4.5"]["direct"]["tau2"]],
     {"theta1": "x0", "thetad1": "dx0", "thetadd1": "ddx0"}),
    ("--links 'P; R l=l m=m offset=90' --q x0,q2", [REFS["ex4.5"]["DH"]["F1"], REFS["ex4.5"]["DH"]["tau2"]],
     {"theta1": "x0", "thetad1": "dx0", "thetadd1": "ddx0"}),
], ids=["ex4.1", "ex4.2", "ex4.3A", "ex4.3B", "ex4.4", "ex4.4-down", "ex4.4-flat", "ex4.5", "ex4.5-DH"])
def test_exercises(cli, args, ref, ren):
    m = run(cli, f"lagrange {args}")
    assert len(m["tau"]) == len(ref)
    for a, b in zip(m["tau"], ref):
        assert equivalent(a, b, ren), (a, b)


@pytest.mark.parametrize("rotor", ["book", "exact"])
def test_exercise_4_10_motor_models(cli, rotor):
    links = "R l=l1 m=m_l1 lc=lc1 I=I_l1 Jm=J_m1 mm=m_m1; R l=l2 m=m_l2 lc=lc2 I=I_l2 Jm=J_m2 mm=m_m2"
    m = run(cli, f"lagrange --links '{links}' --rotor {rotor}")
    ref = REFS["ex4.10"][rotor]["M"]
    assert all(equivalent(m["M"][i][j], ref[i][j]) for i in range(2) for j in range(2))


@pytest.mark.parametrize("line,needle", [
    ("lagrange --K 'm*dq1^2/2'", "--K and --P"),
    ("lagrange --K 'm*dq1^2/2' --P '0'", "--q"),
    ("lagrange --K 'm*dq3^2/2' --P '0' --q q1", "none of the rates"),
    ("lagrange --K 'm*dq1^2/2' --P 'eval(1)' --q q1", ""),
    ("lagrange --K 'm*dq1^2/2' --P '0' --q q1 --split even", "Coriolis split"),
    ("lagrange --links 'X l=1'", "R or P"),
    ("lagrange --links 'R l=1' --gravity down", "gravity"),
    ("lagrange --K 'm*dq1^2/2' --P '0' --q q1 --at m", "name=value"),
    ("lagrange --K 'm*dq1^2/2' --P '0' --q q1 --at z=1", "not in the model"),
    ("lagrange --K 'm*dq1^2/2' --P '0' --q q1 --bounds --range q1=10", "name=lo:hi"),
])
def test_errors_are_one_line_exit_2(cli, line, needle):
    r = cli(line)
    assert r.code == 2 and needle in r.err and "Traceback" not in r.err, r.err


def test_time_limit_is_exit_6(cli, monkeypatch):
    monkeypatch.setenv("ROBOCALC_EXACT_SECONDS", "0.01")
    links = "; ".join(f"R l=l{i} m=m{i} lc=lc{i} I=I{i}" for i in range(1, 7))
    r = cli(f"lagrange --links '{links}' --check")
    assert r.code == 6 and "took longer than" in r.err


def test_macedonian_title_and_notes(cli):
    r = cli("lagrange --links 'R l=l1 m=m1 rod; R l=l2 m=m2 rod' --lang mk")
    assert r.code == 0 and "равенки на движењето" in r.out and "Кориолисовите" in r.out


def test_bounds_over_a_length_need_its_range(cli):
    """A prismatic coordinate has no natural range: --bounds over r asked for one (it used r ∈ [−π, π]
    and printed r in degrees)."""
    line = "lagrange --K 'm*(dr^2 + r^2*dq1^2)/2' --P 'm*g*r*sin(q1)' --q q1,r --bounds"
    r = cli(line)
    assert r.code == 2 and "--range r=" in r.err
    m = run(cli, line + " --range r=0.5:2")
    assert equivalent(m["bounds"]["mu1"], "m/4") and equivalent(m["bounds"]["mu2"], "4*m")
    assert m["bounds"]["at_min"] == {"r": 0.5} and m["bounds"]["at_max"] == {"r": 2.0}


# ---------------------------------------------------------------- --robot: K and P from a robot file's [[links]]

SPATIAL_2R = """
name = "spatial-2r"
joints = [{ type = "R", d = "l1", alpha = 90 }, { type = "R", a = "l2" }]
gravity = [0, 0, "-g"]
[params]
l1 = 0.5
l2 = 0.7
m2 = 1.5
g = 9.81
[[links]]
mass = 2.0
com = [0, -0.2, 0]
inertia = [0.05, 0.02, 0.04, 0, 0, 0]
[[links]]
mass = "m2"
com = ["-l2/2", 0, 0.05]
inertia = [0.01, "m2*l2^2/12", "m2*l2^2/12", 0, 0, 0.002]
"""


def test_robot_planar_2r_is_example_4_4_and_the_links_description(cli):
    m = run(cli, "lagrange --robot planar-2r")
    ref = REFS["4.4"]
    assert equivalent(m["tau"][0], ref["tau1"]) and equivalent(m["tau"][1], ref["tau2"])
    links = run(cli, "lagrange --links 'R l=l1 m=m1 rod; R l=l2 m=m2 rod'")
    assert all(equivalent(a, b) for a, b in zip(m["tau"], links["tau"]))
    assert m["coordinates"] == ["theta1", "theta2"]
    r = cli("lagrange --robot planar-2r --steps")
    assert r.code == 0 and "K (kinetic energy)" in r.out and "P (potential energy)" in r.out
    assert "P = −Σm_i gᵀ ⁰T_i r̄_i (4.110), g = [0, -g, 0]" in r.out


def test_robot_spatial_file_equals_dynamics_at_a_state(cli, tmp_path):
    """A spatial arm (α1 = 90°, off-axis CoMs, a product of inertia): route A on the file's K and P
    gives route B's (and Newton–Euler's) τ of `robocalc dynamics` at the same state."""
    path = tmp_path / "arm.toml"
    path.write_text(SPATIAL_2R, encoding="utf-8")
    state = "q1=0.5,q2=-0.8,dq1=0.5,dq2=-1,ddq1=0.2,ddq2=0.3"
    m = run(cli, f"lagrange --robot {path} --rad --at l1=0.5,l2=0.7,m2=1.5,g=9.81,{state}")
    d = cli(f"dynamics {path} --rad --at '0.5,-0.8;0.5,-1;0.2,0.3' --json")
    assert d.code == 0, d.err
    np.testing.assert_allclose(m["tau_at"], d.json["meta"]["tau"], atol=1e-12)
    np.testing.assert_allclose(m["M_at"], d.json["meta"]["M"], atol=1e-12)
    # --param gives a name its value, the others stay symbols
    p = run(cli, f"lagrange --robot {path} --param g=9.81")
    assert "g" in m["P"] and "g" not in p["P"] and "m2" in p["P"]


@pytest.mark.parametrize("line,needle", [
    ("lagrange --robot planar-2r --K 'm*dq1^2/2'", "leave out --K"),
    ("lagrange --robot planar-2r --links 'R l=1'", "leave out --K"),
    ("lagrange --robot stanford", "stanford"),
    ("lagrange --robot planar-2r --q q1", "coordinates"),
    ("lagrange --links 'R l=l1 m=m1' --param g=9.81", "use it with --robot"),
])
def test_robot_errors_are_one_line_exit_2(cli, line, needle):
    r = cli(line)
    assert r.code == 2 and needle in r.err and "Traceback" not in r.err, r.err


def test_robot_time_limit_is_exit_6(cli, monkeypatch):
    monkeypatch.setenv("ROBOCALC_EXACT_SECONDS", "0.01")
    r = cli("lagrange --robot puma560")
    assert r.code == 6 and "took longer than" in r.err


def test_robot_note_in_macedonian(cli):
    r = cli("lagrange --robot planar-2r --lang mk")
    assert r.code == 0 and "K и P од сегментите на planar-2r" in r.out
