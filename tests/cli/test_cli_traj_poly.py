"""``robocalc traj poly|cubic|quintic`` as a user types them (§5.5; examples 5.2–5.4, exercises
5.1–5.3, 5.5, 5.6, 5.8)."""

import json
import subprocess
import sys

import numpy as np
import pytest


def _seg(r, joint=0):
    assert r.code == 0, r.err
    return r.json["value"]["joints"][joint]["segments"][0]


def test_poly_exercise_5_1_minimum_degree_and_rank_trace(cli):
    r = cli("traj poly q(0)=0 q(1)=1 dq(0)=0 dq(1)=0 ddq(0)=0 --json --steps")
    seg = _seg(r)
    assert seg["degree"] == 4 and np.allclose(seg["coeffs"], [0, 0, 0, 4, -3])
    meta = r.json["meta"]
    assert meta["minimum"] == 4 and meta["mode"] == "exact"
    assert [(t["degree"], t["rank"], t["rank_aug"]) for t in meta["tries"]][-2:] == [(3, 4, 5), (4, 5, 5)]
    assert meta["system"]["A"][1] == [1, 1, 1, 1, 1]
    assert "q(t) = -3t⁴ + 4t³" in cli("traj poly q(0)=0 q(1)=1 dq(0)=0 dq(1)=0 ddq(0)=0").out


@pytest.mark.parametrize("spelling", ['"q\'(0)=0" "q\'\'(1)=-12"', "q̇(0)=0 q̈(1)=-12", "dq(0)=0 ddq(1)=-12"])
def test_poly_reads_every_spelling_of_a_derivative(cli, spelling):
    r = cli(f"traj poly q(0)=0 q(1)=1 {spelling} dq(1)=0 --json")
    assert np.allclose(_seg(r)["coeffs"], [0, 0, 0, 4, -3])


def test_poly_exercise_5_2_impossible_quadratic_says_why(cli):
    r = cli("traj poly q(0)=1 dq(0)=1 dq(1)=-1 ddq(1)=2 --degree 2 --json")
    assert r.code == 0, r.err
    m = r.json["meta"]
    assert m["possible"] is False and (m["rank"], m["rank_aug"]) == (3, 4) and m["minimum"] == 3
    assert np.allclose(m["minimum_coeffs"], [1, 1, -3, 4 / 3])
    text = cli("traj poly q(0)=1 dq(0)=1 dq(1)=-1 ddq(1)=2 --degree 2 --steps").out
    assert "rank A = 3, rank [A|b] = 4" in text and "constant q̈ = 2·a2" in text
    assert "q̇(0) = 1, q̇(1) = −1 force q̈(1) = −2" in text
    mk = cli("--lang mk traj poly q(0)=1 dq(0)=1 dq(1)=-1 ddq(1)=2 --degree 2").out
    assert "невозможно со степен 2" in mk and "константно q̈" in mk


def test_poly_steps_show_example_5_2_matrix_correctly(cli):
    # (5.17) prints row 3 as [1 0 25 125]; the system is [1 5 25 125]
    r = cli("traj poly q(0)=30 q(5)=75 dq(0)=0 dq(5)=0 --steps --json")
    assert r.json["meta"]["system"]["A"] == [[1, 0, 0, 0], [1, 5, 25, 125], [0, 1, 0, 0], [0, 1, 10, 75]]
    assert np.allclose(_seg(r)["coeffs"], [30, 0, 5.4, -0.72])
    out = cli("traj poly q(0)=30 q(5)=75 dq(0)=0 dq(5)=0 --steps --exact").out
    assert "[30, 0, 27/5, -18/25]" in out and "│ 1  5  25  125 │" in out


def test_poly_steps_show_example_5_4_matrix_correctly(cli):
    r = cli("traj poly q(0)=5 q(1)=-5 dq(0)=0 dq(1)=0 ddq(0)=0 ddq(1)=0 --json")
    A = r.json["meta"]["system"]["A"]
    assert A[1] == [1, 1, 1, 1, 1, 1] and A[3] == [0, 1, 2, 3, 4, 5] and A[5] == [0, 0, 2, 6, 12, 20]
    assert np.allclose(_seg(r)["coeffs"], [5, 0, 0, -100, 150, -60])


def test_poly_not_unique_and_higher_requested_degree(cli):
    r = cli("traj poly dq(0)=1 --json")
    assert _seg(r)["degree"] == 1 and r.json["meta"]["free"] == [[1, 0]]
    assert any("not unique" in n for n in r.json["notes"])


def test_poly_local_time_for_a_late_start(cli):
    r = cli("traj poly q(2)=10 q(3)=30 dq(2)=-20 dq(3)=-50 --json")
    seg = _seg(r)
    assert np.allclose(seg["coeffs"], [10, -20, 150, -110])                 # exercise 5.8, local τ = t − 2
    assert np.allclose(seg["coeffs_global"], [1530, -1940, 810, -110])
    assert "q(t) = -110t³ + 810t² - 1940t + 1530" in cli(
        "traj poly q(2)=10 q(3)=30 dq(2)=-20 dq(3)=-50 --time global").out


def test_poly_with_symbols_is_symbolic(cli):
    sympy = pytest.importorskip("sympy")
    from robocalc.parsing import parse_expression, to_sympy

    r = cli("traj poly q(0)=qi q(T)=qf dq(0)=0 dq(T)=0 --json")
    assert r.code == 0, r.err
    assert r.json["kind"] == "traj_symbolic"
    qi, qf, T = sympy.symbols("qi qf T")
    got = [to_sympy(parse_expression(c)) for c in r.json["value"]["coeffs"]]
    want = [qi, 0, 3 * (qf - qi) / T ** 2, -2 * (qf - qi) / T ** 3]          # (5.16)
    assert all(sympy.simplify(a - b) == 0 for a, b in zip(got, want))
    g = cli("traj poly q(ti)=qi q(tf)=qf dq(ti)=vi dq(tf)=vf --json").json["value"]
    assert g["var"] == "τ" and g["coeffs"][:2] == ["qi", "vi"]


def test_cubic_examples_and_exercises(cli):
    assert np.allclose(_seg(cli("traj cubic 30 75 --tf 5 --json"))["coeffs"], [30, 0, 5.4, -0.72])
    r = cli("traj cubic 45 -45 --tf 1 --at 0.25,0.5,0.75 --json")
    assert np.allclose(r.json["value"]["samples"]["q"]["q"], [30.9375, 0, -30.9375])
    seg = _seg(cli("traj cubic 10 30 --t0 2 --tf 3 --v0 -20 --vf -50 --exact --json"))
    assert seg["exact"] == ["10", "-20", "150", "-110"]


def test_cubic_max_acc_gives_the_exercise_5_6_duration(cli):
    r = cli("traj cubic 0 90 --max-acc 100 --json")
    assert r.code == 0, r.err
    assert r.json["meta"]["duration"] == pytest.approx(np.sqrt(5.4))
    assert abs(r.json["value"]["joints"][0]["extremes"]["ddq"][0][1]) == pytest.approx(100)
    assert "every t_f > 2.3238 keeps |q̈| < 100" in cli("traj cubic 0 90 --max-acc 100").out.replace("\n", " ")
    s = cli("traj cubic th0 thf --max-acc A --json")
    assert s.code == 0, s.err
    assert s.json["meta"]["tf_min"].replace(" ", "") in ("sqrt(6*abs(thf-th0)/A)", "sqrt(6*abs(th0-thf)/A)")


def test_quintic_example_5_4_and_exercise_5_5(cli):
    assert np.allclose(_seg(cli("traj quintic 5 -5 --tf 1 --json"))["coeffs"], [5, 0, 0, -100, 150, -60])
    seg = _seg(cli("traj quintic 0 75 --tf 3 --a0 10 --af -10 --exact --json"))
    assert seg["exact"] == ["0", "0", "5", "190/9", "-100/9", "40/27"]
    r = cli("traj quintic 0 10 --tf 2 --v0 1 --vf -2 --a0 3 --af 4 --at 0,2 --json")
    s = r.json["value"]["samples"]["q"]
    assert np.allclose(s["q"], [0, 10]) and np.allclose(s["dq"], [1, -2]) and np.allclose(s["ddq"], [3, 4])


def test_mk_titles(cli):
    assert "полином од трет степен" in cli("--lang mk traj cubic 30 75 --tf 5").out
    assert "полином од петти степен" in cli("--lang mk traj quintic 5 -5 --tf 1").out


@pytest.mark.parametrize("line,code", [
    ("traj poly q0=1", 2),
    ("traj poly x(0)=1", 2),
    ("traj poly q(0)=", 2),
    ("traj poly q(0)=0 q(0)=1", 4),                  # contradictory: no degree at all
    ("traj poly q(0)=1 --degree -1", 2),
    ("traj poly q(0)=1 q(1)=(2", 2),
    ("traj cubic 0 1", 2),                            # neither --tf nor --max-acc
    ("traj cubic 0 1 --tf 1 --max-acc 3", 2),
    ("traj cubic 0 1 --max-acc 0", 3),
    ("traj cubic 0 1 --tf 0", 3),
    ("traj quintic 0 1 --tf 0", 3),
    ("traj poly q(0)=qi q(1)=qf --at 0.5", 2),         # symbols have no numbers: refused, not ignored
    ("traj cubic qi qf --tf T --plot x.png", 2),
    ("traj quintic qi qf --tf T --at 1", 2),
])
def test_bad_input_is_one_line_and_an_exit_code(cli, line, code):
    r = cli(line)
    assert r.code == code, (r.out, r.err)
    assert r.err.count("\n") == 1 and "Traceback" not in r.err


def test_no_eval_of_condition_text(cli):
    r = cli("traj poly q(0)=__import__('os') q(1)=1")
    assert r.code == 2 and "Traceback" not in r.err


@pytest.mark.parametrize("argv", [
    ["traj", "cubic", "0", "90", "--tf", "3"],
    ["traj", "cubic", "0", "90", "--max-acc", "100"],
    ["traj", "quintic", "0", "75", "--tf", "3", "--a0", "10", "--af", "-10"],
    ["traj", "poly", "q(0)=0", "q(1)=1", "dq(0)=0", "dq(1)=0", "ddq(0)=0", "--steps"],
    ["traj", "poly", "q(0)=1", "dq(0)=1", "dq(1)=-1", "ddq(1)=2", "--degree", "2"],
], ids=lambda a: "-".join(a[1:3]))
def test_numeric_traj_commands_do_not_import_sympy(argv):
    code = ("import sys, io, contextlib, json\nfrom robocalc.cli import main\n"
            f"with contextlib.redirect_stdout(io.StringIO()): rc = main({argv!r})\n"
            "print(json.dumps([rc, 'sympy' in sys.modules]))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    rc, sympy_loaded = json.loads(out.stdout.strip().splitlines()[-1])
    assert rc == 0 and not sympy_loaded, out.stderr


def test_float_data_keep_their_digits(cli):
    # normalised time and one refinement step: q(0) = 0.1 is 0.1, not 0.0999999999999994
    seg = _seg(cli("traj poly q(0)=0.1 q(1)=pi/2 --json"))
    assert seg["coeffs"][0] == 0.1 and abs(seg["coeffs"][1] - (np.pi / 2 - 0.1)) < 1e-15


def test_several_joints_at_once(cli):
    # regression: the symbol test read "15,0" as one number (exit 2)
    j = cli("traj cubic 15,0 45,90 --tf 10 --json").json["value"]["joints"]
    assert [x["name"] for x in j] == ["q1", "q2"]
    assert np.allclose(j[1]["segments"][0]["coeffs"], [0, 0, 2.7, -0.18])
    j = cli("traj quintic 5,0 -5,10 --tf 1 --json").json["value"]["joints"]
    assert np.allclose(j[0]["segments"][0]["coeffs"], [5, 0, 0, -100, 150, -60])
    # --max-acc: one duration for all, the slowest joint's, so every joint stays within the bound
    r = cli("traj cubic 0,0 90,10 --max-acc 100 --json")
    assert r.json["meta"]["duration"] == pytest.approx(np.sqrt(5.4))
    assert all(abs(x["extremes"]["ddq"][0][1]) <= 100 + 1e-9 for x in r.json["value"]["joints"])
