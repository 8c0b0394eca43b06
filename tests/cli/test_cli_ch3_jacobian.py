"""``robocalc jacobian`` as a user types it: the digest's worked examples of chapter 3 (3.1, 3.2,
3.4, 3.11–3.14, exercise 3.7a and the 6R comparison of ch3.md §7), asserting the correct values."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest
from reference import EX37A

SIXR = "simple-6r 20,35,-50,25,40,60"
J0_6R = [[-0.645507, -0.39337, 0.145616, -0.048953, 0.0, 0.0],
         [1.773515, -0.143175, 0.053, -0.017817, 0.0, 0.0],
         [0.0, 1.887335, 1.068183, 0.295442, 0.0, 0.0],
         [0.0, 0.34202, 0.34202, 0.34202, -0.163176, 0.856849],
         [0.0, -0.939693, -0.939693, -0.939693, -0.059391, -0.50334],
         [1.0, 0.0, 0.0, 0.0, 0.984808, 0.111619]]
T6J_6R = [[0.606578, 1.640227, 1.017214, 0.259808, 0.0, 0.0],
          [-1.050624, 1.021751, 0.288226, 0.15, 0.0, 0.0],
          [-1.445783, -0.054331, 0.217323, 0.0, 0.0, 0.0],
          [0.91938, -0.321394, -0.321394, -0.321394, 0.866025, 0.0],
          [0.377203, 0.55667, 0.55667, 0.55667, 0.5, 0.0],
          [0.111619, 0.766044, 0.766044, 0.766044, 0.0, 1.0]]


def test_6r_base_frame_matches_jacob0(cli):
    r = cli(f"jacobian {SIXR} --json")
    assert r.code == 0, r.err
    out = r.json
    np.testing.assert_allclose(out["value"], J0_6R, atol=1e-6)
    assert out["meta"]["det"] == pytest.approx(-0.743465, abs=1e-6)
    assert out["meta"]["rank"] == 6 and out["meta"]["rows"] == ["dx", "dy", "dz", "δx", "δy", "δz"]
    assert out["meta"]["manipulability"] == pytest.approx(0.743465, abs=1e-6)


def test_6r_tool_frame_is_paul_with_the_sign_corrected(cli):
    out = cli(f"jacobian {SIXR} --frame tool --json").json
    np.testing.assert_allclose(out["value"], T6J_6R, atol=1e-6)
    assert out["meta"]["det"] == pytest.approx(-0.743465, abs=1e-6)   # det J does not depend on the frame


def test_spatial_frame_is_I_p_cross_times_J0(cli):
    out = cli(f"jacobian {SIXR} --frame spatial --json").json
    fk = cli("fk simple-6r 20,35,-50,25,40,60 --json").json
    p = np.asarray(fk["value"])[:3, 3]
    J0 = np.asarray(J0_6R)
    expect = J0.copy()
    expect[:3] += np.cross(p, J0[3:].T).T            # d = v + p × ω
    np.testing.assert_allclose(out["value"], expect, atol=2e-6)


def test_example_3_14_planar_2r(cli):
    out = cli("jacobian planar-2r 30,45 --param l1=0.5,l2=0.3 --json").json
    np.testing.assert_allclose(out["value"], [[-0.539778, -0.289778], [0.510658, 0.077646], [0, 0], [0, 0],
                                              [0, 0], [1, 1]], atol=1e-6)
    assert out["meta"]["det"] is None and out["meta"]["manipulability_form"] == "JᵀJ"
    sym = cli("jacobian planar-2r --symbolic --json").json
    assert sym["value"] == [["-l1S1 - l2S12", "-l2S12"], ["l1C1 + l2C12", "l2C12"], ["0", "0"], ["0", "0"],
                            ["0", "0"], ["1", "1"]]


def test_symbolic_tool_and_spatial_frames(cli):
    tool = cli("jacobian planar-2r --symbolic --frame tool --json").json
    assert tool["value"][:2] == [["l1S2", "0"], ["l2 + l1C2", "l2"]]     # ᵀJ of the 2R, no C² + S² left
    sp = cli("jacobian stanford --symbolic --frame spatial --json").json
    assert [row[0] for row in sp["value"]] == ["0", "0", "0", "0", "0", "1"]   # joint 1 passes through O


def test_rows_pick_by_name_and_det_of_the_2x2(cli):
    out = cli("jacobian planar-2r 30,45 --param l1=0.5,l2=0.3 --rows dx,dy --json").json
    assert out["meta"]["rows"] == ["dx", "dy"]
    assert out["meta"]["det"] == pytest.approx(0.5 * 0.3 * math.sin(math.radians(45)), abs=1e-12)
    same = cli("jacobian planar-2r 30,45 --param l1=0.5,l2=0.3 --rows vx,vy --json").json
    assert same["value"] == out["value"]
    sym = cli("jacobian planar-2r --symbolic --rows dx,dy --json").json
    assert sym["meta"]["det"] == "l1l2S2"


def test_singular_configuration_is_reported(cli):
    out = cli("jacobian planar-2r 40,0 --rows dx,dy --json").json
    assert out["meta"]["rank"] == 1 and out["meta"]["singular"] and out["meta"]["det"] == 0
    assert any("singular configuration" in n for n in out["notes"])
    near = cli("jacobian planar-2r 40,0.01 --rows dx,dy --json").json
    assert near["meta"]["near_singular"] and not near["meta"]["singular"]


def test_example_3_1_mapping_symbolic(cli):
    out = cli("jacobian --of 'l1*cos(q1) + l2*cos(q1+q2); l1*sin(q1) + l2*sin(q1+q2)' --wrt q1,q2 --json").json
    assert out["value"] == [["-l1S1 - l2S12", "-l2S12"], ["l1C1 + l2C12", "l2C12"]]
    assert out["meta"]["det"] == "l1l2S2" and out["meta"]["angles"] == ["θ1", "θ2"]


def test_example_3_1_mapping_numeric_in_degrees(cli):
    line = "jacobian --of 'l1*cos(q1) + l2*cos(q1+q2); l1*sin(q1) + l2*sin(q1+q2)' --wrt q1,q2 --at q1=30,q2=45,l1=0.5,l2=0.3 --json"
    out = cli(line).json
    np.testing.assert_allclose(out["value"], [[-0.539778, -0.289778], [0.510658, 0.077646]], atol=1e-6)
    rad = cli(line.replace("q1=30,q2=45", f"q1={math.pi / 6},q2={math.pi / 4}") + " --rad").json
    np.testing.assert_allclose(rad["value"], out["value"], atol=1e-12)


def test_example_3_2_stanford_position_jacobian(cli):
    f = "C1*S2*d3 - S1*d2; S1*S2*d3 + C1*d2; C2*d3"
    out = cli(f"jacobian --of '{f}' --wrt θ1,θ2,d3,θ4,θ5,θ6 --at θ1=30,θ2=60,d3=0.8,d2=0.2 --json").json
    t1, t2, d2, d3 = math.radians(30), math.radians(60), 0.2, 0.8
    x = math.cos(t1) * math.sin(t2) * d3 - math.sin(t1) * d2
    y = math.sin(t1) * math.sin(t2) * d3 + math.cos(t1) * d2
    book = [[-y, math.cos(t1) * math.cos(t2) * d3, math.cos(t1) * math.sin(t2), 0, 0, 0],
            [x, math.sin(t1) * math.cos(t2) * d3, math.sin(t1) * math.sin(t2), 0, 0, 0],
            [0, -math.sin(t2) * d3, math.cos(t2), 0, 0, 0]]
    np.testing.assert_allclose(out["value"], book, atol=1e-12)


def test_examples_3_11_and_3_12_dets(cli):
    cyl = cli("jacobian --of 'r*cos(alpha); r*sin(alpha); l' --wrt r,alpha,l --json").json
    assert cyl["meta"]["det"] == "r"
    assert cyl["value"][0] == ["Cα", "-rSα", "0"]
    sph = cli("jacobian --of 'r*sin(β)*cos(γ); r*sin(β)*sin(γ); r*cos(β)' --wrt r,β,γ --json").json
    assert sph["meta"]["det"] == "r²Sβ"                  # r² sin β (3.88)


def test_example_3_13_spherical_numbers(cli):
    out = cli("jacobian --of 'r*sin(β)*cos(γ); r*sin(β)*sin(γ); r*cos(β)' --wrt r,β,γ --at r=0.25,β=45,γ=60 --json").json
    np.testing.assert_allclose(out["value"], [[0.353553, 0.088388, -0.153093], [0.612372, 0.153093, 0.088388],
                                              [0.707107, -0.176777, 0]], atol=1e-6)
    v = np.asarray(out["value"]) @ [0.05, 0.02, 0.06]
    np.testing.assert_allclose(v, [0.010260, 0.038984, 0.031820], atol=1e-6)


def test_example_3_4_E_R_for_zxz(cli):
    import sympy

    out = cli("jacobian --analytic zxz --symbolic --json").json
    assert out["value"][1] == ["Cφ", "Sφ", "0"] and out["value"][0][2] == "1"
    # the machine-readable E_R equals the book's (3.39) at random angles
    phi, th = sympy.symbols("φ θ", real=True)
    from robocalc.parsing import parse_expression, to_sympy

    S, C = sympy.sin, sympy.cos
    book = [[-S(phi) * C(th) / S(th), C(phi) * C(th) / S(th), 1], [C(phi), S(phi), 0], [S(phi) / S(th), -C(phi) / S(th), 0]]
    for i in range(3):
        for k in range(3):
            e = to_sympy(parse_expression(out["meta"]["sympy"][i][k]))
            at = {"φ": 0.7, "θ": 1.1}
            got = float(e.xreplace({s: at[s.name] for s in e.free_symbols}))
            assert got == pytest.approx(float(sympy.S(book[i][k]).xreplace({phi: 0.7, th: 1.1})))
    assert "sin θ = 0" in out["meta"]["singular_when"]


def test_analytic_jacobian_and_its_singular_case(cli):
    out = cli(f"jacobian {SIXR} --analytic zxz --json").json
    assert out["meta"]["rows"][3:] == ["dφ", "dθ", "dψ"]
    np.testing.assert_allclose(np.asarray(out["value"])[:3], np.asarray(J0_6R)[:3], atol=1e-6)
    r = cli("jacobian planar-2r 10,20 --analytic zyz")           # θ = 0: E_R does not exist
    assert r.code == 5 and "E_R (3.39) does not exist" in r.err
    mk = cli("jacobian planar-2r 10,20 --analytic zyz --lang mk")
    assert mk.code == 5 and "не постои" in mk.err
    # rows by the rates' names: fixed-axes ZYX of a planar arm, only the first angle (about z) moves
    fixed = cli("jacobian planar-2r 30,45 --analytic zyx --axes fixed --rows dx,dy,dphi,dη --json").json
    assert fixed["meta"]["rows"] == ["dx", "dy", "dφ", "dη"]
    np.testing.assert_allclose(np.asarray(fixed["value"])[2:], [[1, 1], [0, 0]], atol=1e-12)
    bad = cli(f"jacobian {SIXR} --analytic zxz --frame tool")
    assert bad.code == 2


def test_exercise_3_7a_modified_dh_det_is_minus_sin_theta5(cli, tmp_path):
    path = tmp_path / "ex37a.toml"
    path.write_text(EX37A, encoding="utf-8")
    sym = cli(f"jacobian {path} --symbolic --json").json
    assert sym["meta"]["det"] == "-S5"
    assert [row[3:] for row in sym["value"][3:]] == [["0", "S4", "-C4S5"], ["1", "0", "C5"], ["0", "C4", "S4S5"]]
    at = cli(f"jacobian {path} 0.1,0.2,0.3,30,0,40 --json").json
    assert at["meta"]["rank"] == 5 and at["meta"]["det"] == 0
    at = cli(f"jacobian {path} 0.1,0.2,0.3,30,50,40 --json").json
    assert at["meta"]["det"] == pytest.approx(-math.sin(math.radians(50)), abs=1e-12)


def test_inline_dh_and_steps(cli):
    out = cli("jacobian --dh 'q 0 0.5 0; q 0 0.3 0' 30,45 --steps --json").json
    np.testing.assert_allclose(np.asarray(out["value"])[:2], [[-0.539778, -0.289778], [0.510658, 0.077646]], atol=1e-6)
    titles = [s["title"] for s in out["steps"]]
    assert titles[0].startswith("0T0") and any(t.startswith("J2 = [z1 × (p − p1); z1]") for t in titles)
    tool = cli("jacobian --dh 'q 0 0.5 0; q 0 0.3 0' 30,45 --frame tool --steps --json").json
    assert [s["title"].split(" ")[0] for s in tool["steps"]] == ["0T2", "1T2"]


def test_exact_values(cli):
    out = cli("jacobian planar-2r 30,60 --rows dx,dy --exact --json").json
    # l1 = l2 = 1 at θ = (30°, 60°): l2C12 = cos 90° = 0, l1C1 + l2C12 = √3/2, -l2S12 = -1
    assert out["exact"][1] == ["sqrt(3)/2", "0"]
    assert out["exact"][0] == ["-3/2", "-1"]


def test_errors(cli):
    assert cli("jacobian planar-2r").code == 2
    assert cli("jacobian planar-2r 30,45 --frame hand").code == 2
    assert cli("jacobian planar-2r 30,45 --rows dq").code == 2
    assert cli("jacobian --of 'q1*q2'").code == 2
    r = cli("jacobian --of 'l1*cos(q1)' --wrt q1 --at q1=30")
    assert r.code == 2 and "l1" in r.err
    # the parser refuses code: no eval anywhere
    r = cli("jacobian --of '__import__(\"os\")' --wrt q1")
    assert r.code == 2


def test_numeric_jacobian_does_not_import_sympy():
    code = ("import sys\nfrom robocalc.cli import main\n"
            "rc = main(['jacobian', 'puma560', '10,20,30,40,50,60', '--frame', 'spatial', '--steps'])\n"
            "rc2 = main(['jacobian', 'simple-6r', '20,35,-50,25,40,60', '--analytic', 'rpy', '--rows', 'dx,dy'])\n"
            "import json; print(json.dumps([rc, rc2, 'sympy' in sys.modules]))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert json.loads(out.stdout.strip().splitlines()[-1]) == [0, 0, False]


@pytest.mark.parametrize("frame", ["base", "tool", "spatial"])
def test_exact_jacobian_equals_the_numbers(cli, frame):
    from robocalc.parsing import parse_scalar

    out = cli(f"jacobian simple-6r 30,60,-45,0,90,120 --frame {frame} --exact --json").json
    exact = np.array([[float(parse_scalar(e)) for e in row] for row in out["exact"]])
    np.testing.assert_allclose(exact, out["value"], atol=1e-12)
