"""fk and dh through the command line: regressions found by using them as a student and a script
author do (§2.8; folded in from the QA round of robots / dh / fk / ik).

Every expected value is computed here from the book's formulas (the D-H product (2.189) of
tests/reference.py), never copied from robocalc's output.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from reference import dh_fk as _fk

D = math.radians


# ---------------------------------------------------------------- symbolic A_i in the book's notation

def test_dh_in_general_symbols_is_2_189_as_printed(cli):
    # (2.189): [[Cθ, −SθCα, SθSα, aCθ], [Sθ, CθCα, −CθSα, aSθ], [0, Sα, Cα, d]]; never "acos(θ)"
    r = cli("dh θ d a α --json")
    assert r.code == 0, r.err
    assert r.json["value"][:3] == [["Cθ", "-SθCα", "SθSα", "aCθ"], ["Sθ", "CθCα", "-CθSα", "aSθ"],
                                   ["0", "Sα", "Cα", "d"]]
    r = cli("dh θ2 0 a2 alpha --json")
    assert r.code == 0, r.err
    row = r.json["value"][0]
    assert row[1] == "-S2·cos(alpha)" and row[3] == "a2C2"
    assert not any("acos" in e or "asin" in e for rw in r.json["value"] for e in rw)



# ---------------------------------------------------------------- fk --exact, dh with offsets, fk --symbolic with a tool

@pytest.mark.parametrize("qtext", ["0.5rad,45,60", "'180^0,45°,pi/3'", "30deg,0.25*pi,60"])
def test_fk_exact_reads_each_joint_value_with_its_unit(cli, qtext):
    import sympy

    r = cli(f"fk rrr {qtext} --exact --json")
    assert r.code == 0, r.err
    num = np.array(r.json["value"])
    ex = np.array([[float(sympy.sympify(e.replace("√", "sqrt"))) for e in row] for row in r.json["exact"]])
    assert np.allclose(ex, num, atol=1e-12), (ex, num)



def test_dh_name_with_sign_or_offset(cli):
    # Rot(z, θ1 + 90°)·Rot(x, 90°): cos(θ1 + 90°) = −S1, sin(θ1 + 90°) = C1
    r = cli("dh 'θ1+90' 0 0 90 --json")
    assert r.code == 0, r.err
    assert r.json["value"][:3] == [["-S1", "0", "C1", "0"], ["C1", "0", "S1", "0"], ["0", "1", "0", "0"]]
    r = cli("dh θ2 -d4 a2 0 --json")
    assert r.code == 0, r.err
    assert r.json["value"][2][3] == "-d4"
    assert cli("dh 'θ1+x' 0 0 0").code == 2



def test_symbolic_fk_says_it_includes_the_tool(cli, tmp_path):
    f = tmp_path / "arm.toml"
    f.write_text('name = "arm"\ntool = [["roty", 90]]\njoints = [{ type = "R", d = 0, a = "l1", alpha = 0 }]\n',
                 encoding="utf-8")
    r = cli(f"fk {f} --symbolic --json")
    assert r.code == 0, r.err
    assert any("tool" in n for n in r.json["notes"])
    # A1·Rot(y,90°): its first column is Rot(z,θ1)·(0, 0, −1) = (0, 0, −1)
    assert [row[0] for row in r.json["value"]["0T1"]["value"][:3]] == ["0", "0", "-1"]



# ---------------------------------------------------------------- a named twist angle

@pytest.mark.parametrize("value", ["90", "pi/2", "90deg"])
def test_named_alpha_takes_degrees_like_every_angle_of_a_table(cli, value):
    # α = 90° was used as 90 rad (cos 90 = −0.448)
    want = _fk([(0.0, 0, 1, D(90)), (0.0, 0, 1, 0)])
    r = cli(f"fk --dh 'q 0 1 al; q 0 1 0' 0,0 --param 'al={value}' --json")
    assert r.code == 0, r.err
    assert np.allclose(r.json["value"], want, atol=1e-12)



def test_named_alpha_in_a_robot_file_numeric_and_symbolic(cli, tmp_path):
    f = tmp_path / "arm.toml"
    f.write_text('name = "arm"\njoints = [{ type = "R", d = 0, a = 1, alpha = "al" }, '
                 '{ type = "R", d = 0, a = 1, alpha = 0 }]\n[params]\nal = 90\n', encoding="utf-8")
    r = cli(f"fk {f} 30,40 --json")
    assert r.code == 0, r.err
    assert np.allclose(r.json["value"], _fk([(D(30), 0, 1, D(90)), (D(40), 0, 1, 0)]), atol=1e-12)
    r = cli(f"fk {f} --symbolic --param al=90 --json")
    assert r.code == 0, r.err
    # Rot(x, 90°) in A1: its third row is (0, 1, 0, 0)
    assert r.json["value"]["A1"]["value"][2] == ["0", "1", "0", "0"]
