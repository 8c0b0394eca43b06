"""IK through the command line: regressions found by using `robocalc ik` as a student and a script
author do (§2.8–2.9; folded in from the QA round of robots / dh / fk / ik).

Every expected value is computed here from the book's formulas (the D-H product of tests/reference.py,
the law of cosines), never copied from robocalc's output.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from reference import dh_fk as _fk

D = math.radians


def spatial3r(q, l1=1.0, l2=0.8, l3=0.6):
    return _fk([(q[0], l1, 0, D(90)), (q[1], 0, l2, 0), (q[2], 0, l3, 0)])



def simple6r(q, a2=1.0, a3=0.8, a4=0.3):
    al = [90, 0, 0, -90, 90, 0]
    a = [0, a2, a3, a4, 0, 0]
    return _fk([(q[i], 0, a[i], D(al[i])) for i in range(6)])



def rrr(q, L2=1.0):
    return _fk([(q[0], 0, 0, D(-90)), (q[1], 0, L2, D(-90)), (q[2], 0, 0, 0)])



def rows(out):
    """Joint values of every branch of an `ik --json` answer (degrees / lengths)."""
    res = []
    for e in out["value"]:
        if e["kind"] == "angles":
            res.append([float(v) for v in e["value"]])
        else:
            res.append([float(v["value"]) for v in e["value"].values()])
    return res



def same_angles(a, b, tol=1e-6):
    return all(abs(math.remainder(x - y, 360.0)) <= tol for x, y in zip(a, b))



def mat(T):
    return json.dumps(np.asarray(T).tolist())



def printed(T, decimals=4):
    """A matrix as the book (and `robocalc fk`) prints it: rounded entries."""
    return "[" + "; ".join(" ".join(f"{v:.{decimals}f}" for v in r) for r in np.asarray(T)) + "]"



# ---------------------------------------------------------------- workspace boundary

def test_stretched_spatial_3r_is_one_branch_per_side_not_two_elbows(cli):
    # l2 + l3 = 1.4 along x at the shoulder height: the arm is stretched, θ3 = 0 exactly
    r = cli("ik spatial-3r --xyz 1.4,0,1 --json")
    assert r.code == 0, r.err
    got = rows(r.json)
    assert len(got) == 2, got
    assert same_angles(got[0], [0, 0, 0]) and same_angles(got[1], [180, 180, 0])
    assert all("stretched" in e["title"] for e in r.json["value"])



def test_stretched_6r_of_example_2_29_has_no_twin_elbows(cli):
    q = [D(30), D(40), 0.0, D(20), D(60), D(10)]
    r = cli(f"ik simple-6r '{mat(simple6r(q))}' --json")
    assert r.code == 0, r.err
    got = rows(r.json)
    # θ3 = 0: both elbows coincide; front (θ1 = 30°) and back (θ1 = −150°) remain
    assert len(got) == 2, got
    assert all(v[2] == 0.0 for v in got)
    assert any(same_angles(v, [30, 40, 0, 20, 60, 10]) for v in got)



def test_folded_planar_2r_is_labelled_folded(cli):
    r = cli("ik planar-2r --xy 0.1,0 --param l1=1,l2=0.9 --json")
    assert r.code == 0, r.err
    got = rows(r.json)
    assert len(got) == 1 and same_angles(got[0], [0, 180], 1e-9)
    assert "folded" in r.json["value"][0]["title"]



# ---------------------------------------------------------------- target on the base axis

def test_spatial_3r_on_the_axis_has_two_families_not_four(cli):
    r = cli("ik spatial-3r --xyz 0,0,1.5 --json")
    assert r.code == 0, r.err
    got = rows(r.json)
    # z − l1 = 0.5 straight up: cos θ3 = (0.25 − 0.64 − 0.36)/(2·0.8·0.6)
    t3 = math.degrees(math.acos((0.25 - 0.64 - 0.36) / 0.96))
    t2 = 90 - math.degrees(math.atan2(0.6 * math.sin(D(t3)), 0.8 + 0.6 * math.cos(D(t3))))
    assert len(got) == 2, got
    assert same_angles(got[0], [0, t2, t3], 1e-6) and same_angles(got[1], [0, 180 - t2, -t3], 1e-6)
    for e in r.json["value"]:
        assert e["meta"]["free"] == ["θ1"]
        assert "θ1 = 0" in e["meta"]["family"]



def test_spherical_arm_on_the_axis_and_at_the_shoulder(cli):
    r = cli("ik spherical --xyz 0,0,0.5 --json")
    assert r.code == 0, r.err
    assert rows(r.json) == [[0.0, 0.0, 0.5], [0.0, 180.0, -0.5]]
    r = cli("ik spherical --xyz 0,0,0 --json")
    assert r.code == 0, r.err
    assert rows(r.json) == [[0.0, 0.0, 0.0]]
    assert r.json["value"][0]["meta"]["free"] == ["θ1", "θ2"]



def test_family_on_the_axis_shows_the_joint_value_it_names(cli):
    # planar-rp has θ offset 90°: "shown with θ = 0" must show θ1 = 0, not −90°
    r = cli("ik planar-rp --xy 0,0 --json")
    assert r.code == 0, r.err
    assert rows(r.json) == [[0.0, 0.0]]



def test_stanford_with_d2_0_wrist_centre_on_the_axis(cli):
    from robocalc.robots import load_robot

    rb = load_robot("stanford").with_params(d2=0.0)
    q = np.array([D(30), 0.0, 0.5, D(40), D(50), D(20)])
    r = cli(f"ik stanford '{mat(rb.fk(q))}' --param d2=0 --json")
    assert r.code == 0, r.err
    got = rows(r.json)
    # θ1 is free (the wrist makes up for it): one representative per wrist flip
    assert len(got) == 2, got
    assert all(v[0] == 0.0 and v[1] == 0.0 for v in got)
    for e, v in zip(r.json["value"], got):
        assert "θ1" in e["meta"]["free"]
        qv = np.array([D(v[0]), D(v[1]), v[2], D(v[3]), D(v[4]), D(v[5])])
        assert np.allclose(rb.fk(qv), rb.fk(q), atol=1e-9)



# ---------------------------------------------------------------- numeric IK

def test_numeric_rrr_point_target_free_joint_not_sixteen_solutions(cli):
    # p = L2·(C1C2, S1C2, −S2) does not depend on θ3 (its axis passes through the tip)
    r = cli("ik rrr --xyz '0.5,0.5,-sqrt(2)/2' --json")
    assert r.code == 0, r.err
    got = rows(r.json)
    assert len(got) == 2, got
    want = [[45, 45, 0], [-135, 135, 0]]
    assert all(any(same_angles(g, w, 1e-6) for g in got) for w in want)
    for e in r.json["value"]:
        assert e["meta"]["free"] == ["θ3"]
        q = np.radians(e["value"])
        assert np.allclose(rrr(q)[:3, 3], [0.5, 0.5, -math.sqrt(2) / 2], atol=1e-9)



# ---------------------------------------------------------------- rounded (printed) targets

EX_2_6 = "[-0.2924 -0.9563 0 0.6978; 0.9563 -0.2924 0 0.8172; 0 0 1 0; 0 0 0 1]"



def test_exercise_2_6_the_books_matrix_as_printed(cli):
    r = cli(f"ik planar-2r '{EX_2_6}' --json")
    assert r.code == 0, r.err
    got = rows(r.json)
    # l1 = l2 = 1: θ1 = −8.0°, θ2 = 115.0° fit all four printed numbers (θ1 + θ2 = atan2(n_y, n_x))
    assert len(got) == 1, got
    assert abs(got[0][0] + 8.0) < 0.01 and abs(got[0][1] - 115.0) < 0.01
    assert r.json["value"][0]["meta"]["residual"] < 1e-4
    assert any("rounded" in n for n in r.json["notes"])



def test_exercise_2_6_with_the_stated_30_cm_is_still_no_solution(cli):
    r = cli(f"ik planar-2r '{EX_2_6}' --param l1=30,l2=30")
    assert r.code == 4



@pytest.mark.parametrize("name,fk,q", [
    ("rrr", rrr, [30, 45, 60]),                 # numeric (no closed form)
    ("spatial-3r", spatial3r, [30, 45, 60]),    # closed form, 3 joints for a 6-D pose
])
def test_printed_pose_of_an_arm_with_few_joints(cli, name, fk, q):
    T = fk(np.radians(q))
    r = cli(f"ik {name} '{printed(T)}' --json")
    assert r.code == 0, r.err
    got = rows(r.json)
    assert any(same_angles(g, q, 0.01) for g in got), got
    assert all(e["meta"]["residual"] < 1e-3 for e in r.json["value"])



def test_rounded_target_does_not_rescue_a_wrong_pose(cli):
    # the printed 2.6 point with heading 90° (not 107°), rounded: reachable point, impossible pose
    bad = "[0.0001 -1.0 0 0.6978; 1.0 0.0 0 0.8172; 0 0 1 0; 0 0 0 1]"
    r = cli(f"ik planar-2r '{bad}'")
    assert r.code == 4



# ---------------------------------------------------------------- fk and ik take the same options

def test_ik_param_takes_the_comma_form_like_fk(cli):
    a = cli("ik planar-2r --xy 1.2,0.5 --param l1=1,l2=0.9 --json")
    b = cli("ik planar-2r --xy 1.2,0.5 --param l1=1 --param l2=0.9 --json")
    assert a.code == 0 and b.code == 0, a.err + b.err
    assert rows(a.json) == rows(b.json) and len(rows(a.json)) == 2



def test_ik_inline_dh_table_like_fk(cli):
    # the RRR arm of Table 2.2 typed as in fk --dh; the pose of (30°, 45°, 60°)
    T = rrr(np.radians([30, 45, 60]))
    r = cli(f"ik --dh 'θ1* 0 0 -90; θ2* 0 L2 -90; θ3* 0 0 0' '{mat(T)}' --param L2=1 --json")
    assert r.code == 0, r.err
    assert any(same_angles(g, [30, 45, 60], 1e-6) for g in rows(r.json))
    r = cli("ik --dh 'q 0 l1 0; q 0 1 0' --xy 1.2,0.5")
    assert r.code == 2 and "l1" in r.err



def test_ik_reads_a_line_of_fk_batch_jsonl(cli):
    line = cli("fk stanford --batch - --format jsonl", stdin="30,60,0.8,40,50,20\n").out
    r = cli("ik stanford - --json", stdin=line)
    assert r.code == 0, r.err
    assert any(same_angles(g[:2] + g[3:], [30, 60, 40, 50, 20]) and abs(g[2] - 0.8) < 1e-9
               for g in rows(r.json))



# ---------------------------------------------------------------- numeric options and every branch

def test_ik_seed_must_be_a_valid_seed(cli):
    r = cli("ik rrr '[0.5 -0.866 0 0.6; 0.866 0.5 0 0.8; 0 0 1 0; 0 0 0 1]' --seed -5")
    assert r.code == 2 and "--seed" in r.err



def test_numeric_finds_every_branch_of_a_6r_pose_by_default(cli):
    # a pose of the 6R arm of example 2.29 with 8 branches: the closed form is the reference,
    # checked in turn by this file's own FK
    q = [1.87, 0.811, -1.842, 1.725, 2.225, 2.02]
    T = simple6r(q)
    ana = cli(f"ik simple-6r '{mat(T)}' --json").json
    num = cli(f"ik simple-6r '{mat(T)}' --method numeric --json").json
    assert len(ana["value"]) == 8
    for v in rows(ana):
        assert np.allclose(simple6r(np.radians(v)), T, atol=1e-9)
        assert any(same_angles(v, w, 1e-5) for w in rows(num))
    assert len(num["value"]) == 8



# ---------------------------------------------------------------- --lang mk

def test_ik_notes_families_and_errors_in_macedonian(cli):
    from robocalc.robots import load_robot

    T = mat(load_robot("stanford").fk(np.array([D(30), D(60), 0.8, D(40), 0.0, D(20)])))
    r = cli(f"ik stanford '{T}' --lang mk")
    assert r.code == 0, r.err
    assert "сингуларитет на дланката θ5 = 0°: определен е само збирот θ4 + θ6 = 60°" in r.out
    assert "гранки надвор од границите на зглобовите" in r.out
    assert "wrist singularity" not in r.out and "outside the joint limits" not in r.out
    js = cli(f"ik stanford '{T}' --lang mk --json").json
    # scripts keep the stable English family in meta; people read the translated note
    fam = [e for e in js["value"] if e["meta"].get("family")][0]
    assert fam["meta"]["family"].startswith("wrist singularity")
    assert fam["notes"][0].startswith("сингуларитет на дланката")
    r = cli("ik planar-2r --xy 5,0 --lang mk")
    assert r.code == 4
    assert "надвор од дофатот" in r.err and "beyond the reach" not in r.err



def test_redundant_arm_shows_a_few_points_of_its_continuum(cli):
    r = cli("ik --dh 'q 0 1 0; q 0 1 0; q 0 1 0' --xy 1.5,0.5 --json")
    assert r.code == 0, r.err
    got = rows(r.json)
    assert 1 <= len(got) <= 8
    for v in got:   # each a true solution, by this file's FK
        T = _fk([(D(a), 0, 1, 0) for a in v])
        assert np.allclose(T[:2, 3], [1.5, 0.5], atol=1e-9)
    assert any("continuum" in n for n in r.json["notes"])



def test_exercise_2_6_as_point_and_heading(cli):
    # x, y from the book's matrix, φ = θ1 + θ2 = 107° as a student reads it off n
    r = cli("ik planar-2r --xy 0.6978,0.8172 --phi 107 --json")
    assert r.code == 0, r.err
    got = rows(r.json)
    assert len(got) == 1 and abs(got[0][0] + 8.0) < 0.01 and abs(got[0][1] - 115.0) < 0.01
    # a heading that the point cannot have is still no solution, and says why
    r = cli("ik planar-2r --xy 1.2,0.5 --phi 57.3")
    assert r.code == 4 and "heading" in r.err



# ---------------------------------------------------------------- --steps

def test_example_2_29_steps_show_every_formula_of_pauls_method(cli):
    q = np.radians([30, 40, -50, 20, 60, 10])
    r = cli(f"ik simple-6r '{mat(simple6r(q))}' --steps --json")
    assert r.code == 0, r.err
    titles = " ".join(s["title"] for s in r.json["steps"])
    for eq in ("(2.228)", "(2.230)", "(2.231)", "(2.232)", "(2.233)", "(2.235)"):
        assert eq in titles
    th5 = [s for s in r.json["steps"] if "(2.233)" in s["title"]][0]
    assert abs(th5["value"][0] - 60.0) < 1e-9     # front, θ234 of (2.230): the original θ5



# ---------------------------------------------------------------- ik --batch

def test_fk_batch_pipes_into_ik_batch(cli):
    configs = [[30, 60, 0.8, 40, 50, 20], [10, 20, 0.3, 30, 40, 50]]
    csv_in = "".join(",".join(map(str, c)) + "\n" for c in configs)
    for fmt in ("csv", "jsonl"):
        poses = cli(f"fk stanford --batch - --format {fmt}", stdin=csv_in).out
        r = cli("ik stanford --batch -", stdin=poses)
        assert r.code == 0, r.err
        lines = [json.loads(x) for x in r.out.splitlines()]
        assert len(lines) == 2
        assert lines[0]["joints"] == ["θ1", "θ2", "d3", "θ4", "θ5", "θ6"] and lines[0]["unit"] == "deg"
        for c, line in zip(configs, lines):
            qs = [s["q"] for s in line["solutions"]]
            assert len(qs) == 4      # d3 ≥ 0: the book's four (2 shoulders × wrist flip)
            assert any(same_angles(q[:2] + q[3:], c[:2] + c[3:]) and abs(q[2] - c[2]) < 1e-9 for q in qs)



def test_ik_batch_reports_an_unreachable_pose_and_exits_4(cli):
    good = np.eye(4)
    good[:3, 3] = [0.5, 0.4, 0.3]      # r = 0.64 > d2 = 0.2
    bad = np.eye(4)
    bad[:3, 3] = [0.1, 0.0, 0.3]       # r = 0.1 < d2 = 0.2 (2.215)
    r = cli("ik stanford --batch -", stdin=json.dumps([good.tolist(), bad.tolist()]))
    assert r.code == 4
    a, b = (json.loads(x) for x in r.out.splitlines())
    assert a["solutions"] and not b["solutions"] and b["code"] == 4 and "out of reach" in b["error"]
    assert cli("ik stanford --batch -", stdin="garbage").code == 2
    assert cli("ik stanford '[1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 0 1]' --batch -", stdin="").code == 2



def test_ik_batch_exit_code_is_that_of_the_first_failing_pose(cli):
    not_rigid = np.diag([2.0, 1, 1, 1])
    r = cli("ik stanford --batch -", stdin=json.dumps([not_rigid.tolist()]))
    assert r.code == 3
    assert json.loads(r.out)["code"] == 3



def test_scara_elbows_are_left_and_right_seen_from_above(cli):
    # θ2 > 0 turns the forearm counter-clockwise: the elbow lies right of the line to the target
    r = cli("ik scara --xyz 0.3,0.2,0.3 --json")
    assert r.code == 0, r.err
    for e in r.json["value"]:
        th2 = e["value"]["θ2"]["value"]
        assert ("elbow right" in e["title"]) == (th2 > 0) and ("elbow left" in e["title"]) == (th2 < 0)



# ---------------------------------------------------------------- robot files; printed poses at the workspace's edges

def test_misspelt_ik_solver_in_a_robot_file_is_said(cli, tmp_path):
    f = tmp_path / "arm.toml"
    f.write_text('name = "arm"\nik = "planar_2rr"\njoints = [{ type = "R", d = 0, a = 1, alpha = 0 }, '
                 '{ type = "R", d = 0, a = 1, alpha = 0 }]\n', encoding="utf-8")
    r = cli(f"ik {f} --xy 1.2,0.5 --json")
    assert r.code == 0, r.err
    assert r.json["meta"]["method"] == "numeric"
    assert any("planar_2rr" in n and "does not exist" in n for n in r.json["notes"])



@pytest.mark.parametrize("name,fk,q", [
    ("spatial-3r", spatial3r, [45, 45, 0]),    # stretched: 4 decimals move θ3 by ~1°, the fit is exact
    ("spatial-3r", spatial3r, [30, 40, 0]),
])
def test_printed_pose_at_the_edge_of_the_workspace(cli, name, fk, q):
    r = cli(f"ik {name} '{printed(fk(np.radians(q)))}' --json")
    assert r.code == 0, r.err
    assert any(same_angles(g, q, 0.01) for g in rows(r.json)), rows(r.json)



def test_printed_stretched_2r_pose_just_outside_the_reach_is_its_closest_fit(cli):
    T = _fk([(D(30), 0, 1, 0), (0.0, 0, 1, 0)])          # 0.866·2 = 1.7321 → |p| = 2.00004 > 2
    r = cli(f"ik planar-2r '{printed(T)}' --json")
    assert r.code == 0, r.err
    got = rows(r.json)
    assert len(got) == 1 and same_angles(got[0], [30, 0], 0.01)
    # really out of reach stays out of reach, with the closed form's reason
    r = cli("ik planar-2r '[1 0 0 2.5; 0 0.9999 0 0; 0 0 1 0; 0 0 0 1]'")
    assert r.code == 4 and "beyond the reach 2" in r.err



def test_printed_pose_next_to_the_6r_wrist_singularity_is_not_64_solutions(cli):
    q = np.radians([122.77, -93.86, 19.78, 0.0, 0.0, 119.83])       # θ5 = 0, then rounded to 4 decimals
    r = cli(f"ik simple-6r '{printed(simple6r(q))}' --json")
    assert r.code == 0, r.err
    assert 1 <= len(r.json["value"]) <= 8
    assert all(e["meta"]["residual"] < 1e-3 for e in r.json["value"])
