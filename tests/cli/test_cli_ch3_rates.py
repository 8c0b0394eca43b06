"""§3.10 through the command line as a user types it: ``velocity`` and ``joint-rates``, the worked
examples 3.13 and 3.16 and exercise 3.6 with the correct values (ch3.md / ch3.json)."""

from __future__ import annotations

import ast
import math
from pathlib import Path

import numpy as np
import pytest

from robocalc import messages

ROOT = Path(__file__).resolve().parents[2]


def _ok(r):
    assert r.code == 0, (r.out, r.err)
    return r.json


# ---------------------------------------------------------------- velocity

def test_example_3_13_spherical_arm_velocity(cli):
    """r = 0.25, β = 45°, γ = 60°; ṙ = 0.05 m/s, β̇ = 0.02 rad/s, γ̇ = 0.06 rad/s (θ1 = γ, θ2 = β, d3 = r)."""
    out = _ok(cli("velocity spherical 60,45,0.25 0.06rad,0.02rad,0.05 --json --steps"))
    assert np.allclose(out["value"][:3], [0.010260, 0.038984, 0.031820], atol=1e-6)
    assert out["meta"]["speed"] == pytest.approx(0.051357, abs=1e-6)
    J = np.array(out["steps"][0]["value"])
    # J_v of example 3.13 (ch3.json computed_answer), columns (r, β, γ) = (d3, θ2, θ1)
    Jv = np.array([[0.353553, 0.088388, -0.153093], [0.612372, 0.153093, 0.088388], [0.707107, -0.176777, 0.0]])
    assert np.allclose(J[:3, [2, 1, 0]], Jv, atol=1e-6)


def test_exercise_3_6c_velocity_of_the_2r_arm(cli):
    out = _ok(cli("velocity planar-2r 167.028,-156.44 1rad,3rad --param l1=0.5,l2=0.3 --json"))
    assert np.allclose(out["value"][:2], [-0.332732, 0.692329], atol=1e-6)
    assert out["value"][5] == pytest.approx(math.degrees(4))          # ω_z = 4 rad/s, shown in °/s
    assert out["meta"]["units"]["omega"] == "deg/s"
    rad = _ok(cli("velocity planar-2r 167.028deg,-156.44deg 1,3 --param l1=0.5,l2=0.3 --rad --json"))
    assert rad["value"][5] == pytest.approx(4) and rad["meta"]["units"]["omega"] == "rad/s"


def test_velocity_rows_and_inline_dh(cli):
    out = _ok(cli("velocity --dh 'q 0 1 0; q 0 1 0' 30,45 10,20 --rows dx,dy --json"))
    t1, t12 = math.radians(30), math.radians(75)
    w1, w2 = math.radians(10), math.radians(20)
    vx = -(math.sin(t1) + math.sin(t12)) * w1 - math.sin(t12) * w2
    vy = (math.cos(t1) + math.cos(t12)) * w1 + math.cos(t12) * w2
    assert out["labels"] == ["vx", "vy"] and np.allclose(out["value"], [vx, vy])


# ---------------------------------------------------------------- joint rates

def test_exercise_3_6b_inverse_of_the_2r_jacobian(cli):
    out = _ok(cli("joint-rates planar-2r 167.028deg,-156.44deg -0.332732,0.692329 --param l1=0.5,l2=0.3 "
                  "--rad --steps --json"))
    assert out["meta"]["rows"] == ["dx", "dy"] and out["meta"]["method"] == "inverse"
    inv = next(s for s in out["steps"] if s["title"].startswith("J⁻¹"))["value"]
    assert np.allclose(inv, [[-4.918445, -0.919396], [-3.208129, 2.791381]], atol=1e-5)
    assert np.allclose(out["value"], [1, 3], atol=1e-5)            # back to 1 rad/s and 3 rad/s
    assert any("rows kept: dx, dy" in n for n in out["notes"])


def test_example_3_16_equations_and_the_inverse_jacobian_agree(cli, tmp_path):
    """ch3.json 3.16: at q = (20, 35, −50, 25, 40, 60)° the rates (0.3, −0.2, 0.5, 0.1, −0.4, 0.25) rad/s
    come back from the twist they give, by example 3.16's equations and by J⁻¹."""
    q = "20,35,-50,25,40,60"
    tw = _ok(cli(f"velocity simple-6r {q} 0.3rad,-0.2rad,0.5rad,0.1rad,-0.4rad,0.25rad --json"))
    f = tmp_path / "twist.json"
    f.write_text(__import__("json").dumps(tw))
    dq = np.degrees([0.3, -0.2, 0.5, 0.1, -0.4, 0.25])
    eq = _ok(cli(f"joint-rates simple-6r {q} @{f} --method equations --json"))
    inv = _ok(cli(f"joint-rates simple-6r {q} @{f} --json"))
    assert np.allclose(eq["value"], dq, atol=1e-9) and np.allclose(inv["value"], dq, atol=1e-9)
    assert eq["meta"]["method"] == "equations" and inv["meta"]["method"] == "inverse"


def test_the_scara_keeps_the_rows_of_3_134(cli):
    out = _ok(cli("joint-rates scara 30,40,0.1,20 0.1,0.2,0.3,0,0,10 --json"))
    assert out["meta"]["rows"] == ["dx", "dy", "dz", "δz"] and out["meta"]["method"] == "inverse"
    assert out["labels"] == ["θ\u03071", "θ\u03072", "d\u03073", "θ\u03074"]   # a dot over the letter
    back = _ok(cli(f"velocity scara 30,40,0.1,20 {','.join(map(str, out['value']))} --json"))
    assert np.allclose(back["value"], [0.1, 0.2, 0.3, 0, 0, 10], atol=1e-9)


def test_only_the_rows_kept_may_be_given(cli):
    a = _ok(cli("joint-rates planar-3r 10,20,30 0.1,0.2,5 --rows dx,dy,δz --json"))
    b = _ok(cli("joint-rates planar-3r 10,20,30 0.1,0.2,0,0,0,5 --json"))
    assert np.allclose(a["value"], b["value"])
    r = cli("joint-rates planar-3r 10,20,30 0.1,0.2 --rows dx,dy,δz")
    assert r.code == 2 and "6 values" in r.err


def test_least_squares_with_all_rows_reports_the_residual(cli):
    out = _ok(cli("joint-rates scara 30,40,0.1,20 0.1,0.2,0.3,5,0,10 --rows all --json"))
    assert out["meta"]["method"] == "left_pseudo" and out["meta"]["residual"] > 0.05
    assert any("only approximately" in n for n in out["notes"])


def test_a_redundant_inline_arm_gets_the_minimum_norm_rates(cli):
    dh = "q 0.1 0.5 90; q 0 0.4 -90; q 0.2 0.3 90; q 0 0.3 -90; q 0.1 0.2 90; q 0 0.1 -90; q 0.1 0.1 0"
    out = _ok(cli(f"joint-rates --dh '{dh}' 10,20,30,40,50,60,70 0.1,0.2,0.3,1,2,3 --json"))
    assert out["meta"]["method"] == "right_pseudo"
    assert any("not (3.135)" in n for n in out["notes"])
    assert np.allclose(out["meta"]["achieved"], [0.1, 0.2, 0.3, 1, 2, 3], atol=1e-9)


# ---------------------------------------------------------------- frames: tool (3.120) and spatial (§3.9)

def test_tool_frame_rates_are_3_120(cli, tmp_path):
    """ᵀ⁶D = ᵀ⁶J·D_q and D_q = ᵀ⁶J⁻¹·ᵀ⁶D (3.120): the twist in hand axes, blockdiag(Rᵀ, Rᵀ)·[v; ω]."""
    import json

    from robocalc.robots import load_robot

    q, qdot = "20,35,-50,25,40,60", "10,20,30,40,50,60"
    base = _ok(cli(f"velocity simple-6r {q} {qdot} --json"))
    tool = _ok(cli(f"velocity simple-6r {q} {qdot} --frame tool --json"))
    R = load_robot("simple-6r").fk(np.radians([20, 35, -50, 25, 40, 60]))[:3, :3]
    vb, vt = np.array(base["value"]), np.array(tool["value"])
    assert np.allclose(vt[:3], R.T @ vb[:3]) and np.allclose(vt[3:], R.T @ vb[3:])
    f = tmp_path / "t.json"
    f.write_text(json.dumps(tool))
    back = _ok(cli(f"joint-rates simple-6r {q} @{f} --frame tool --json"))
    assert np.allclose(back["value"], [10, 20, 30, 40, 50, 60]) and back["meta"]["frame"] == "tool"


def test_spatial_frame_velocity_is_that_of_the_base_origin_point(cli):
    from robocalc.robots import load_robot

    base = np.array(_ok(cli("velocity stanford 30,60,0.8,40,50,20 10,20,0.1,30,40,50 --json"))["value"])
    sp = np.array(_ok(cli("velocity stanford 30,60,0.8,40,50,20 10,20,0.1,30,40,50 --frame spatial --json"))["value"])
    p = load_robot("stanford").fk(np.array([np.radians(30), np.radians(60), 0.8, *np.radians([40, 50, 20])]))[:3, 3]
    w = np.radians(base[3:])                      # ω is shown in °/s
    assert np.allclose(sp[:3], base[:3] - np.cross(w, p)) and np.allclose(sp[3:], base[3:])


# ---------------------------------------------------------------- singular configurations

def test_a_singular_jacobian_is_exit_5_and_names_the_singularity(cli):
    r = cli("joint-rates puma560 10,20,30,40,0,60 0.1,0.2,0.3,0,0,10")
    assert r.code == 5 and r.out == ""
    assert "the axes of θ4 and θ6 are collinear" in r.err and "--damped" in r.err
    j = cli("joint-rates puma560 10,20,30,40,0,60 0.1,0.2,0.3,0,0,10 --json")
    assert j.code == 5 and __import__("json").loads(j.err)["code"] == "rates.singular"


def test_damped_least_squares_reports_its_damping(cli):
    out = _ok(cli("joint-rates planar-2r 30,0 0.1,0.2 --rows dx,dy --damped --json"))
    assert out["meta"]["method"] == "damped" and out["meta"]["damping"] > 0
    assert any("λ =" in n for n in out["notes"])
    fixed = _ok(cli("joint-rates planar-2r 30,0 0.1,0.2 --rows dx,dy --damping 0.05 --json"))
    assert fixed["meta"]["damping"] == 0.05


def test_near_singular_warns(cli):
    out = _ok(cli("joint-rates puma560 10,20,30,40,0.01,60 0.1,0.2,0.3,0,0,10 --json"))
    assert any("near a singular configuration" in n for n in out["notes"])


# ---------------------------------------------------------------- options, errors, languages

@pytest.mark.parametrize("line,code", [
    ("joint-rates planar-2r 30,45 0.1,0.2 --damped --exact", "rates.no_exact_damped"),
    ("joint-rates simple-6r 20,35,-50,25,40,60 1,2,3,4,5,6 --method equations --exact", "rates.no_exact_equations"),
    ("joint-rates planar-2r 30,45 0.1,0.2 --frame hand", "jacobian.unknown_frame"),
    ("joint-rates simple-6r 20,35,-50,25,40,60 1,2,3,4,5,6 --frame tool --method equations", "rates.equations_frame"),
    ("joint-rates planar-2r 30,45 0.1,0.2 --method equations", "rates.equations_robot"),
    ("joint-rates planar-2r 30,45 0.1,0.2 --rows dx,dq", "jacobian.unknown_row"),
    ("velocity planar-2r 30,45 10", "rates.n_values"),
])
def test_refusals_are_exit_2_with_their_code(cli, line, code):
    r = cli(line + " --json")
    assert r.code == 2 and __import__("json").loads(r.err)["code"] == code, r.err


def test_macedonian(cli):
    r = cli("joint-rates puma560 10,20,30,40,0,60 0.1,0.2,0.3,0,0,10 --lang mk")
    assert r.code == 5 and "сингуларна конфигурација" in r.err and "колинеарни" in r.err
    r = cli("joint-rates scara 30,40,0.1,20 0.1,0.2,0.3,0,0,10 --lang mk")
    assert r.code == 0 and "задржани редови" in r.out


def test_text_output_has_units(cli):
    r = cli("velocity spherical 60,45,0.25 0.06rad,0.02rad,0.05")
    assert r.code == 0 and "ω in °/s" in r.out and "vx = 0.0103" in r.out


def test_every_note_code_of_the_rates_modules_is_in_both_languages():
    codes = set()
    for rel in ("robocalc/core/joint_rates.py", "robocalc/cli/rates.py"):
        for n in ast.walk(ast.parse((ROOT / rel).read_text(encoding="utf-8"))):
            if isinstance(n, ast.Call) and getattr(n.func, "id", None) == "note":
                assert isinstance(n.args[0], ast.Constant)
                codes.add(n.args[0].value)
    assert len(codes) > 15 and not messages.problems(codes)


@pytest.mark.parametrize("argv", [["velocity", "spherical", "60,45,0.25", "0.06rad,0.02rad,0.05"],
                                  ["joint-rates", "puma560", "10,20,30,40,50,60", "0.1,0.2,0.3,0,0,10", "--steps"]],
                         ids=lambda a: a[0])
def test_rates_commands_are_numeric_without_sympy(argv):
    import json
    import subprocess
    import sys

    code = ("import sys, json\nfrom robocalc.cli import main\n"
            f"rc = main({argv!r})\n"
            "print(json.dumps([rc, 'sympy' in sys.modules]))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert json.loads(out.stdout.strip().splitlines()[-1]) == [0, False]


@pytest.mark.parametrize("line", [
    "velocity spherical 60,45,0.25 0.06rad,0.02rad,0.05",                         # example 3.13
    "velocity planar-2r 30,45 10,20 --param l1=1,l2=1 --frame tool",
    "joint-rates planar-2r 30,60 1,1 --param l1=1,l2=1",                           # square J_v (3.134)
    "joint-rates planar-3r 30,60,30 1,1 --rows dx,dy",                             # Jᵀ(JJᵀ)⁻¹
    "joint-rates simple-6r 30,30,-60,0,90,0 0.1,0,0,0,0,1",
])
def test_exact_rates_are_exact_and_agree_with_the_numbers(cli, line):
    # issue 10 item 1: velocity and joint-rates refused --exact (exit 2)
    import sympy

    out = _ok(cli(line + " --exact --json"))
    ex = out.get("exact")
    assert ex is not None and len(ex) == len(out["value"])
    assert np.allclose([float(sympy.sympify(e)) for e in ex], out["value"], atol=1e-10)
    assert any("sqrt" in str(e) for e in ex)
    text = cli(line + " --exact")
    assert text.code == 0 and "√" in text.out


def test_exact_rates_of_awkward_angles_stay_numbers(cli):
    # exercise 3.6's 167.028° leaves cos/sin in J: no exact inverse, the numbers stand
    out = _ok(cli("joint-rates planar-2r 167.028deg,-156.44deg -0.332732,0.692329 --param l1=0.5,l2=0.3 "
                  "--rad --exact --json"))
    assert out.get("exact") is None and np.allclose(out["value"], [1, 3], atol=1e-5)
