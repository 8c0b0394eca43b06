"""``robocalc singularities`` as a user types it: Example 3.17 (planar 2R, rows dx, dy) and
exercise 3.7a (3P3R, Craig's modified D-H: det J = −S5), symbolic and at a configuration."""

from __future__ import annotations

import math

import numpy as np
import pytest
from reference import EX37A


def test_example_3_17_symbolic(cli):
    out = cli("singularities planar-2r --rows dx,dy --json").json
    assert out["meta"]["det"] == "l1l2S2" and out["meta"]["form"] == "det J"
    (fam,) = [r for r in out["value"] if r["kind"] == "joint"]
    assert fam["factor"] == "S2" and fam["joint"] == "θ2" and fam["values"] == [0, 180]
    assert fam["rank"] == 1
    assert sorted(r["factor"] for r in out["value"] if r["kind"] == "parameter") == ["l1", "l2"]
    text = cli("singularities planar-2r --rows dx,dy").out
    assert "θ2 = 0°, θ2 = 180°" in text and "1 of 2" in text
    mk = cli("singularities planar-2r --rows dx,dy --lang mk").out
    assert "1 од 2" in mk and "нула при" in mk


@pytest.mark.parametrize("q2", [0, 180])
def test_example_3_17_rank_one_at_both_families(cli, q2):
    # (3.141) corrected: for any θ1 the columns are parallel (rank 1), not only at θ1 = 0
    out = cli(f"singularities planar-2r --rows dx,dy --at 40,{q2} --param l1=0.5,l2=0.3 --json").json
    m = out["meta"]
    assert m["rank"] == 1 and m["singular"] and m["det"] == 0 and m["condition"] is None
    J = np.asarray(out["value"])
    (v,) = m["null_directions"]
    np.testing.assert_allclose(J @ np.asarray(v), 0, atol=1e-12)
    assert np.abs(J[0]).max() > 0.1                 # the first row is not zero (the book's (3.141) is)


def test_default_rows_of_the_2r_are_never_singular(cli):
    out = cli("singularities planar-2r --json").json
    assert out["meta"]["rows"] == ["dx", "dy", "δz"] and out["meta"]["form"] == "det(JᵀJ)"
    assert not [r for r in out["value"] if r["kind"] in ("joint", "surface")]
    assert any("--rows dx,dy" in n for n in out["notes"])


def test_exercise_3_7a_det_is_minus_sin_theta5(cli, tmp_path):
    path = tmp_path / "ex37a.toml"
    path.write_text(EX37A, encoding="utf-8")
    out = cli(f"singularities {path} --json").json
    assert out["meta"]["det"] == "-S5" and out["meta"]["block_triangular"]
    assert [(r["factor"], r["values"], r["rank"]) for r in out["value"]] == [("S5", [0, 180], 5)]
    # not θ4: the z_(i-1) rule applied to these frames would say −S4
    assert "θ4" not in out["meta"]["det"] and "S4" not in out["meta"]["det"]
    at = cli(f"singularities {path} --at 0.1,0.2,0.3,30,180,40 --json").json
    assert at["meta"]["rank"] == 5
    (v,) = at["meta"]["null_directions"]
    # axes 4 and 6 collinear: turning θ4 and θ6 in opposite senses (here at θ5 = 180°, the same sense)
    assert v[:3] == [0, 0, 0] and abs(v[4]) < 1e-12 and abs(abs(v[3]) - abs(v[5])) < 1e-12
    near = cli(f"singularities {path} --at 0.1,0.2,0.3,30,0.01,40 --json").json
    assert near["meta"]["near_singular"] and near["meta"]["det"] == pytest.approx(-math.sin(math.radians(0.01)))


def test_stanford_block_and_steps(cli):
    out = cli("singularities stanford --steps --json").json
    assert out["meta"]["det"] == "S2S5d3²"
    assert out["steps"][0]["value"][2] == ["0", "-S2d3", "C2", "0", "0", "0"]


def test_errors_and_deadline(cli, monkeypatch):
    assert cli("singularities").code == 2
    assert cli("singularities planar-2r --rows dq").code == 2
    monkeypatch.setenv("ROBOCALC_EXACT_SECONDS", "0.01")
    r = cli("singularities puma560")
    assert r.code == 6 and "--at" in r.err


def test_simple_6r_det_from_a_middle_frame_not_a_false_block_claim(cli):
    # issue 10 item 1: simple-6r took ~10 s (a Laplace expansion of J0) and said "J is block
    # triangular" although its wrist is offset (a4 ≠ 0); det is now taken in frame {3} (det 1 change)
    out = cli("singularities simple-6r --param a2=1,a3=0.8,a4=0.3 --json").json
    assert not out["meta"]["block_triangular"]
    assert any("frame {3}" in n for n in out["notes"])
    assert not any("block triangular" in n for n in out["notes"])
    rng = np.random.default_rng(7)
    for _ in range(3):
        q = rng.uniform(-180, 180, 6)
        at = cli(f"singularities simple-6r --param a2=1,a3=0.8,a4=0.3 --at {','.join(map(str, q))} --json").json
        t = np.radians(q)
        expect = 0.8 * np.sin(t[2]) * np.sin(t[4]) * (np.cos(t[1]) + 0.8 * np.cos(t[1] + t[2])
                                                       + 0.3 * np.cos(t[1] + t[2] + t[3]))
        assert at["meta"]["det"] == pytest.approx(expect, abs=1e-9)
    fams = {r["factor"]: r for r in out["value"] if r["kind"] in ("joint", "surface")}
    assert fams["S3"]["values"] == [0, 180] and fams["S5"]["values"] == [0, 180]
    assert all(r["rank"] == 5 for r in fams.values())


def test_simple_6r_rows_in_another_order_flip_the_sign_of_det(cli):
    # [ω; v] (as modern_robotics orders them) is three row swaps: det changes sign (ch3-review.md 8)
    rows = "--rows δx,δy,δz,dx,dy,dz --param a2=1,a3=0.8,a4=0.3"
    out = cli(f"singularities simple-6r {rows} --json")
    assert out.code == 0, out.err
    q = "17,-40,65,20,35,-50"
    at = cli(f"singularities simple-6r {rows} --at {q} --json").json
    base = cli(f"singularities simple-6r --param a2=1,a3=0.8,a4=0.3 --at {q} --json").json
    assert at["meta"]["det"] == pytest.approx(-base["meta"]["det"], abs=1e-12) and abs(at["meta"]["det"]) > 1e-3
    assert out.json["meta"]["det"].startswith("-")
