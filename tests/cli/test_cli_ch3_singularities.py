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
    assert out["meta"]["det"] == "S2S5d3^2"
    assert out["steps"][0]["value"][2] == ["0", "-S2d3", "C2", "0", "0", "0"]


def test_errors_and_deadline(cli, monkeypatch):
    assert cli("singularities").code == 2
    assert cli("singularities planar-2r --rows dq").code == 2
    monkeypatch.setenv("ROBOCALC_EXACT_SECONDS", "0.01")
    r = cli("singularities puma560")
    assert r.code == 6 and "--at" in r.err
