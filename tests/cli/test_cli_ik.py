"""`robocalc ik` through the command line, as a user types it (Examples 2.26–2.29)."""

from __future__ import annotations

import json

import numpy as np

from robocalc.robots import load_robot

D = np.radians


def target(name, q):
    """The 4x4 of FK at known joints (not the book's printed, rounded matrices)."""
    return json.dumps(load_robot(name).fk(np.asarray(q, float)).tolist())


def joint_rows(out):
    rows = []
    for e in out["value"]:
        if e["kind"] == "angles":
            rows.append([round(v, 2) for v in e["value"]])
        else:
            rows.append([round(v["value"], 2) for v in e["value"].values()])
    return rows


def test_example_2_26(cli):
    r = cli("ik planar-rp --xy -3,4 --json")
    assert r.code == 0, r.err
    assert joint_rows(r.json) == [[126.87, 5.0]]


def test_example_2_27_four_branches_from_point(cli):
    p = load_robot("spatial-3r").fk(D([30, 20, 50]))[:3, 3]
    r = cli(f"ik spatial-3r --xyz {float(p[0])!r},{float(p[1])!r},{float(p[2])!r} --json")
    assert r.code == 0, r.err
    assert sorted(joint_rows(r.json)) == sorted([[30.0, 20.0, 50.0], [30.0, 62.38, -50.0],
                                                 [-150.0, 117.62, 50.0], [-150.0, 160.0, -50.0]])


def test_example_2_28_stanford(cli):
    r = cli(f"ik stanford '{target('stanford', [D(30), D(60), 0.8, D(40), D(50), D(20)])}' --json")
    assert r.code == 0, r.err
    out = r.json
    assert out["kind"] == "solutions"
    rows = [x for x in joint_rows(out) if x[2] > 0]
    assert sorted(rows) == sorted([[30.0, 60.0, 0.8, 40.0, 50.0, 20.0], [30.0, 60.0, 0.8, -140.0, -50.0, -160.0],
                                   [-117.8, -60.0, 0.8, 176.81, 40.82, 57.33],
                                   [-117.8, -60.0, 0.8, -3.19, -40.82, -122.67]])
    assert all(e["meta"]["residual"] < 1e-9 for e in out["value"])


def test_example_2_28_steps_show_book_quantities(cli):
    r = cli(f"ik stanford '{target('stanford', [D(30), D(60), 0.8, D(40), D(50), D(20)])}' --steps")
    assert r.code == 0, r.err
    for s in ("(2.215)", "(2.216)", "(2.217)", "3R6", "r = √(p_x² + p_y²)"):
        assert s in r.out


def test_example_2_29_paul(cli):
    r = cli(f"ik simple-6r '{target('simple-6r', D([30, 40, -50, 20, 60, 10]))}' --json")
    assert r.code == 0, r.err
    assert sorted(joint_rows(r.json)) == sorted([[30.0, -4.07, 50.0, -35.93, 60.0, 10.0],
                                                 [30.0, 40.0, -50.0, 20.0, 60.0, 10.0],
                                                 [-150.0, 140.0, 50.0, -20.0, 120.0, -170.0],
                                                 [-150.0, -175.93, -50.0, 35.93, 120.0, -170.0]])


def test_example_2_29_eight_branches(cli):
    r = cli(f"ik simple-6r '{target('simple-6r', D([20, 10, 100, -80, 50, 10]))}' --json")
    assert r.code == 0 and len(r.json["value"]) == 8


def test_fk_json_pipes_into_ik(cli):
    fk = cli("fk puma560 10,20,30,40,50,60 --json")
    assert fk.code == 0, fk.err
    r = cli("ik puma560 - --json", stdin=fk.out)
    assert r.code == 0, r.err
    assert [10.0, 20.0, 30.0, 40.0, 50.0, 60.0] in joint_rows(r.json)


def test_wrist_singularity_family_in_json(cli):
    r = cli(f"ik puma560 '{target('puma560', D([10, 20, 30, 40, 0, 60]))}' --json")
    assert r.code == 0, r.err
    fam = [e for e in r.json["value"] if e["meta"].get("family")]
    assert fam and fam[0]["meta"]["free"] == ["θ4"] and "θ4 + θ6" in fam[0]["notes"][0]


def test_table_output(cli):
    r = cli("ik planar-2r --xy 1.2,0.5")
    assert r.code == 0 and "elbow up" in r.out and "elbow down" in r.out and "FK residual" in r.out


def test_planar_phi_and_param(cli):
    r = cli("ik planar-3r --xy 1.2,0.5 --phi 30 --param l3=0.4 --json")
    assert r.code == 0 and len(r.json["value"]) == 2


def test_numeric_method(cli):
    r = cli(f"ik rrr '{target('rrr', D([30, 45, 60]))}' --json")
    assert r.code == 0, r.err
    assert r.json["meta"]["method"] == "numeric"
    assert [30.0, 45.0, 60.0] in joint_rows(r.json)
    r = cli(f"ik puma560 '{target('puma560', D([10, 20, 30, 40, 50, 60]))}' --method numeric --seeds 8 --json")
    assert r.code == 0 and r.json["meta"]["method"] == "numeric"


def test_unreachable_exit_4(cli):
    r = cli("ik planar-2r --xy 3,0.5")
    assert r.code == 4 and "beyond the reach 2" in r.err and r.err.count("\n") == 1
    r = cli("ik puma560 '[1 0 0 3; 0 1 0 0; 0 0 1 0.5; 0 0 0 1]'")
    assert r.code == 4


def test_non_rigid_exit_3(cli):
    r = cli("ik stanford '[1 0.3 0 0.5; 0 1 0 0.5; 0 0 1 0.4; 0 0 0 1]'")
    assert r.code == 3 and "rotation" in r.err


def test_book_rounding_is_solved_for_the_nearest_rotation(cli):
    # the book's 4-decimal pose (the same limit as every other command): solved, with a note
    T = "[[-0.7599,-0.4272,0.49,0.5],[0.3122,0.4214,0.8515,0.5196],[-0.5702,0.7999,-0.1868,0.4],[0,0,0,1]]"
    r = cli(f"ik stanford '{T}' --json")
    assert r.code == 0 and any("rounded entries" in n for n in r.json["notes"])
    # the 2-decimal pose is too far from any rotation: exit 3, unless --force
    T2 = "[[-0.76,-0.43,0.49,0.5],[0.31,0.42,0.85,0.52],[-0.57,0.8,-0.19,0.4],[0,0,0,1]]"
    assert cli(f"ik stanford '{T2}'").code == 3
    r = cli(f"ik stanford '{T2}' --force --json")
    assert r.code == 0 and any("nearest rotation" in n for n in r.json["notes"])


def test_bad_usage(cli):
    assert cli("ik planar-2r").code == 2
    assert cli("ik rrr '[1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 0 1]' --method analytic").code == 2
    assert cli("ik planar-2r --xy 1,1 --param l9=2").code == 2
