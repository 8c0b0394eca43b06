"""`robocalc robots` and `robocalc fk` as a user types them (examples 2.22-2.25 of §2.8)."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest
import sympy

from robocalc.core import symbolic
from robocalc.robots import load_robot


def fk_json(cli, line):
    r = cli(line)
    assert r.code == 0, r.err
    obj = r.json
    assert obj["kind"] == "transform"
    return np.array(obj["value"]), obj


# ---------------------------------------------------------------- the book's examples

def test_example_2_22_rrr(cli):
    T, obj = fk_json(cli, "fk rrr 30,45,60 --json")
    np.testing.assert_allclose(T[:3], [[0.7392, -0.2803, -0.6124, 0.6124], [-0.5732, -0.7392, -0.3536, 0.3536],
                                       [-0.3536, 0.6124, -0.7071, -0.7071]], atol=6e-5)
    assert obj["meta"]["q"] == [30, 45, 60] and obj["meta"]["params"] == {"L2": 1.0}


def test_example_2_23_planar_3r(cli):
    T, _ = fk_json(cli, "fk planar-3r 30,45,-60 --json")
    np.testing.assert_allclose(T[:3], [[0.9659, -0.2588, 0, 1.556], [0.2588, 0.9659, 0, 1.4022], [0, 0, 1, 0]],
                               atol=6e-5)


def test_example_2_24_six_r(cli):
    T, _ = fk_json(cli, "fk simple-6r 30,40,-50,20,60,10 --param a2=1,a3=0.8 --param a4=0.3 --json")
    np.testing.assert_allclose(T[:3], [[-0.0326, -0.147, 0.9886, 1.6016], [0.966, -0.2585, -0.0066, 0.9247],
                                       [0.2565, 0.9548, 0.1504, 0.556]], atol=6e-5)


def test_example_2_25_stanford(cli):
    T, _ = fk_json(cli, "fk stanford 30,60,0.8,40,50,20 --param d2=0.2 --json")
    np.testing.assert_allclose(T[:3], [[-0.7599, -0.4272, 0.49, 0.5], [0.3122, 0.4214, 0.8515, 0.5196],
                                       [-0.5702, 0.7999, -0.1868, 0.4]], atol=6e-5)
    assert T[1, 1] == pytest.approx(0.4214, abs=1e-4)  # o_y; the book's printed formula gives 0.3478


def test_stanford_against_explicit_product(cli):
    T, obj = fk_json(cli, "fk stanford 10,20,0.3,30,40,50 --json")
    q = [math.radians(10), math.radians(20), 0.3, math.radians(30), math.radians(40), math.radians(50)]
    np.testing.assert_allclose(T, load_robot("stanford").fk(q), atol=1e-15)
    assert obj["meta"]["q"] == [10, 20, 0.3, 30, 40, 50]
    assert obj["meta"]["joints"] == ["θ1", "θ2", "d3", "θ4", "θ5", "θ6"]


def test_inline_table_2_2_equals_shipped_rrr(cli):
    T1, _ = fk_json(cli, "fk --dh 'θ1* 0 0 -90; θ2* 0 L2 -90; θ3* 0 0 0' 30,45,60 --param L2=1 --json")
    T2, _ = fk_json(cli, "fk rrr 30,45,60 --json")
    np.testing.assert_allclose(T1, T2, atol=1e-15)


def test_inline_table_q_syntax_offsets_and_units(cli):
    # the RP arm of 2.26 typed inline: offset on θ, prismatic d
    T, _ = fk_json(cli, "fk --dh 'q+90 0 0 90; 0 q 0 0' 126.8699,5 --json")
    np.testing.assert_allclose(T[:3, 3], [-3, 4, 0], atol=1e-4)
    T, _ = fk_json(cli, "fk --dh 'q 0 1 pi/2; q 0 1 0' 0.5rad,30deg --json")
    R = load_robot("planar-2r")  # only for the product helper
    del R
    from robocalc.core.dh import dh_matrix
    np.testing.assert_allclose(T, dh_matrix(0.5, 0, 1, math.pi / 2) @ dh_matrix(math.radians(30), 0, 1, 0), atol=1e-12)


def test_inline_modified_convention(cli):
    T, obj = fk_json(cli, "fk --dh 'q 0 0 0; q 0 0.7 0' 35,-70 --convention modified --json")
    assert obj["meta"]["convention"] == "modified"
    assert T[0, 3] == pytest.approx(0.7 * math.cos(math.radians(35)))


def test_negative_first_value_and_rad(cli):
    T, _ = fk_json(cli, "fk rrr -30,20,10 --json")
    np.testing.assert_allclose(T, load_robot("rrr").fk(np.radians([-30, 20, 10])), atol=1e-15)
    T, obj = fk_json(cli, "fk rrr 0.5,0.2,0.1 --rad --json")
    np.testing.assert_allclose(T, load_robot("rrr").fk([0.5, 0.2, 0.1]), atol=1e-15)
    assert obj["meta"]["q"] == [0.5, 0.2, 0.1]


def test_steps_give_A_i_and_partial_products(cli):
    r = cli("fk rrr 30,45,60 --steps --json")
    assert r.code == 0, r.err
    obj = r.json
    steps = obj["steps"]
    assert [s["title"].split(" ")[0] for s in steps] == ["A1", "A2", "A3", "0T1", "0T2"]
    A = [np.array(s["value"]) for s in steps[:3]]
    np.testing.assert_allclose(np.array(steps[4]["value"]), A[0] @ A[1], atol=1e-15)
    np.testing.assert_allclose(np.array(obj["value"]), A[0] @ A[1] @ A[2], atol=1e-15)
    human = cli("fk rrr 30,45,60 --steps")
    assert "A1 (θ1 = 30°)" in human.out and "0T2 = A1·A2" in human.out


def test_toml_file(cli, tmp_path):
    f = tmp_path / "two.toml"
    f.write_text('name = "two"\njoints = [{type = "R", a = "l1"}, {type = "P", theta = "90deg", alpha = 0}]\n'
                 '[params]\nl1 = "sqrt(2)"\n')
    T, obj = fk_json(cli, f"fk {f} 45,0.5 --json")
    np.testing.assert_allclose(T[:3, 3], [1, 1, 0.5], atol=1e-12)
    assert obj["meta"]["robot"] == "two"


def test_limits_note(cli):
    r = cli("fk puma560 170,0,0,0,0,0 --json")
    assert r.code == 0
    assert any("θ1" in n and "limits" in n for n in r.json["notes"])


def test_exact(cli):
    r = cli("fk planar-2r 30,60 --exact --json")
    assert r.code == 0, r.err
    exact = r.json["exact"]
    assert exact[0][3] == "sqrt(3)/2" and exact[1][3] == "3/2" and exact[0][0] == "0"


# ---------------------------------------------------------------- symbolic

def _check_symbolic_json(robot_name, obj, params=None):
    r = load_robot(robot_name)
    key = f"0T{r.n}"
    rows = obj["value"][key]["value"]
    assert all(isinstance(e, str) for row in rows for e in row)
    # the machine-readable sympy text equals the plain product of the A_i
    syms = {s.name: s for s in symbolic.joint_symbols(r)}
    syms.update({k: symbolic.length_symbol(k) for k in r.symbols()})
    got = sympy.Matrix([[sympy.sympify(e, locals=syms) for e in row] for row in obj["value"][key]["meta"]["sympy"]])
    raw = symbolic.raw_fk(r, params=params)
    rng = np.random.default_rng(1)
    for _ in range(4):
        vals = {s: rng.uniform(-3, 3) for s in set(syms.values())}
        np.testing.assert_allclose(np.array(got.subs(vals).evalf(), dtype=float),
                                   np.array(raw.subs(vals).evalf(), dtype=float), atol=1e-10)
    return rows


def test_symbolic_2_22(cli):
    r = cli("fk rrr --symbolic --json")
    assert r.code == 0, r.err
    rows = _check_symbolic_json("rrr", r.json)
    assert rows[0] == ["C1C2C3 + S1S3", "-C1C2S3 + S1C3", "-C1S2", "L2C1C2"]
    assert r.json["value"]["A2"]["value"][0] == ["C2", "0", "-S2", "L2C2"]


def test_symbolic_2_23_and_2_24(cli):
    rows = _check_symbolic_json("planar-3r", cli("fk planar-3r --symbolic --json").json)
    assert rows[0][3] == "l1C1 + l2C12 + l3C123"
    rows = _check_symbolic_json("simple-6r", cli("fk simple-6r --symbolic --json").json)
    assert rows[0][0] == "C1(C234C5C6 - S234S6) - S1S5C6"
    assert rows[2][1] == "C234C6 - S234C5S6"


def test_symbolic_2_25_correct_o_y(cli):
    rows = _check_symbolic_json("stanford", cli("fk stanford --symbolic --json").json)
    assert rows[1][1] == "C1(C4C6 - S4C5S6) + S1[-C2(C4C5S6 + S4C6) + S2S5S6]"
    assert rows[2][3] == "C2d3"


def test_symbolic_with_param_and_people_view(cli):
    r = cli("fk planar-2r --symbolic --param l2=0.5 --json")
    rows = _check_symbolic_json("planar-2r", r.json, params={"l2": 0.5})
    assert rows[0][3] == "l1C1 + 0.5·C12"
    human = cli("fk stanford --symbolic")
    assert "o_y: C1(C4C6 - S4C5S6)" in human.out
    steps = cli("fk rrr --symbolic --steps --json").json
    assert [s["title"] for s in steps["steps"]] == ["0T1 = A1", "0T2 = A1·A2"]


# ---------------------------------------------------------------- batch

def test_batch_csv_and_jsonl(cli, tmp_path):
    rng = np.random.default_rng(4)
    Q = np.column_stack([rng.uniform(-180, 180, 30), rng.uniform(-180, 180, 30), rng.uniform(0.1, 1, 30),
                         rng.uniform(-180, 180, (30, 3))])
    f = tmp_path / "q.csv"
    f.write_text("q1,q2,q3,q4,q5,q6\n" + "\n".join(",".join(repr(float(v)) for v in row) for row in Q) + "\n")
    r = cli(f"fk stanford --batch {f}")
    assert r.code == 0, r.err
    lines = r.out.strip().splitlines()
    assert lines[0].startswith("q1,q2,q3,q4,q5,q6,nx,ny,nz,ox")
    robot = load_robot("stanford")
    Qr = Q.copy()
    Qr[:, [0, 1, 3, 4, 5]] = np.radians(Qr[:, [0, 1, 3, 4, 5]])
    for k in (0, 13, 29):
        vals = [float(x) for x in lines[k + 1].split(",")]
        T = robot.fk(Qr[k])
        np.testing.assert_allclose(vals[6:], T[:3, :].T.ravel(), atol=1e-12)
        np.testing.assert_allclose(vals[:6], Q[k], rtol=1e-11)
    r = cli("fk stanford --batch - --json", stdin="\n".join(json.dumps({"q": row.tolist()}) for row in Q[:5]))
    out = [json.loads(line) for line in r.out.strip().splitlines()]
    assert len(out) == 5
    np.testing.assert_allclose(out[3]["T"], robot.fk(Qr[3]), atol=1e-12)


def test_batch_json_array_with_expressions(cli):
    r = cli("fk planar-2r --batch - --format csv --precision 3", stdin='[[30, 60], ["pi/2", "0deg"]]')
    assert r.code == 0, r.err
    rows = r.out.strip().splitlines()
    assert rows[1].split(",")[-3:] == ["0.866", "1.500", "0.000"]
    assert rows[2].split(",")[:2] == ["90.000", "0.000"]


@pytest.mark.parametrize("line, stdin, code", [
    ("fk planar-2r --batch -", "1,2,3\n", 2),
    ("fk planar-2r --batch -", "", 2),
    ("fk planar-2r --batch -", "1,foo(\n", 2),
    ("fk planar-2r --batch - --format xml", "1,2\n", 2),
    ("fk planar-2r 1,2 --batch -", "1,2\n", 2),
])
def test_batch_errors(cli, line, stdin, code):
    r = cli(line, stdin=stdin)
    assert r.code == code and r.err.startswith("robocalc: error:")


# ---------------------------------------------------------------- robots and errors

def test_robots_list_and_table(cli):
    r = cli("robots --json")
    assert r.code == 0
    names = [row["name"] for row in r.json["value"]]
    assert "stanford" in names and "puma560" in names and len(names) == 11
    r = cli("robots stanford --json")
    rows = r.json["value"]
    assert rows[2]["type"] == "P" and rows[2]["d"] == {"variable": "d3"} and rows[2]["theta"] == 0
    assert rows[1]["d"] == "d2" and rows[0]["alpha"] == -90
    assert r.json["meta"]["ik"] == "stanford"
    human = cli("robots rrr")
    assert "θ1*" in human.out and "-90°" in human.out and "L2" in human.out


@pytest.mark.parametrize("line, code, text", [
    ("fk r2d2 1,2", 2, "unknown robot"),
    ("fk rrr 1,2", 2, "3 joints"),
    ("fk rrr", 2, "joint values"),
    ("fk rrr 1,2,3 --symbolic", 2, "no joint values"),
    ("fk rrr 1,2,3 --param L9=1", 2, "no length named L9"),
    ("fk rrr 1,2,3 --param L2", 2, "name=value"),
    ("fk rrr 1,2,3 --convention modified", 2, "--dh"),
    ("fk --dh 'q 0 l7 0' 10", 2, "--param l7"),
    ("fk --dh 'q q 0 0' 10", 2, "exactly one joint variable"),
    ("fk rrr 1,2,x", 2, "x"),
])
def test_errors(cli, line, code, text):
    r = cli(line)
    assert r.code == code, r.out
    assert text in r.err


def test_numeric_fk_does_not_import_sympy():
    code = ("import sys; from robocalc.cli import main; "
            "rc = main(['fk', 'stanford', '10,20,0.3,30,40,50', '--steps']); "
            "rc2 = main(['robots', 'puma560']); "
            "print(rc, rc2, 'sympy' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip().splitlines()[-1] == "0 0 False"


# ---------------------------------------------------------------- dh (one link)

def test_dh_numeric_symbolic_and_exact(cli):
    from robocalc.core.dh import dh_matrix

    r = cli("dh 30 0.2 1 -90 --json")
    assert r.code == 0, r.err
    np.testing.assert_allclose(r.json["value"], dh_matrix(math.radians(30), 0.2, 1, -math.pi / 2), atol=1e-15)
    r = cli("dh 30 0.2 1 -90 --convention modified --json")
    np.testing.assert_allclose(r.json["value"], dh_matrix(math.radians(30), 0.2, 1, -math.pi / 2, "modified"),
                               atol=1e-15)
    r = cli("dh θ2 0 L2 -90 --json")       # A2 of (2.196)
    assert r.json["kind"] == "matrix"
    assert r.json["value"][:3] == [["C2", "0", "-S2", "L2C2"], ["S2", "0", "C2", "L2S2"], ["0", "-1", "0", "0"]]
    r = cli("dh 30 0 1 -90 --exact --json")
    assert r.json["exact"][0] == ["sqrt(3)/2", "0", "-1/2", "sqrt(3)/2"]
    r = cli("dh q3 0 a3 45 --exact")
    assert "(√2/2)·S3" in r.out


def test_dh_errors(cli):
    assert cli("dh 30 0 1").code == 2
    assert cli("dh 30 0 1 -90 --convention sideways").code == 2
    assert cli("dh 30 0 1+ -90").code == 2
