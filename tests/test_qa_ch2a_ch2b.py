"""QA regressions for the commands of §2.1–2.7 (point ... quat), as a student or a script types them.

Expected values are recomputed here with explicit numpy products (tests/reference.py), never the
book's printed numbers where it errs.
"""

import math

import numpy as np
from reference import Ry, Rz, rotx, roty, rotz, trans

D = math.pi / 180


def ok(r):
    assert r.code == 0, r.err
    return r.json


# ---------------------------------------------------------------- input spellings

def test_sqrt_sign_in_a_space_separated_matrix(cli):
    # '[1 0 0; 0 √3/2 -1/2 ...]' is how the book prints R(x,30°) (Ex. 2.11); it was a parse error
    T = "[1 0 0 0; 0 √3/2 -1/2 0; 0 1/2 √3/2 0; 0 0 0 1]"
    v = ok(cli(f"inverse '{T}' --json"))["value"]
    assert np.allclose(v, rotx(-30 * D))
    r = ok(cli(f"inverse '{T}' --exact --json"))
    assert r["exact"][1][1:3] == ["sqrt(3)/2", "1/2"]
    v = ok(cli("euler '[1 0 0; 0 √3/2 −√3/2; 0 1/2 √3/2]' --force --json"))
    assert v["value"]


def test_identity_is_read_wherever_a_matrix_is(cli):
    assert np.allclose(ok(cli("inverse I --json"))["value"], np.eye(4))
    assert ok(cli("inverse I --exact --json"))["exact"][0] == ["1", "0", "0", "0"]
    assert ok(cli("frame check I --json"))["meta"]["valid"]
    sols = ok(cli("axis-angle I --exact --json"))["value"]
    assert len(sols) == 1 and sols[0]["meta"]["family"]


def test_a_product_with_dots_is_the_matrix_product_in_written_order(cli):
    # the book's product for Ex. 2.10, copied as printed: Trans(5,0,0)·R(y,180°)·R(a,−90°)·Trans(0,0,5)
    T = trans(5, 0, 0) @ roty(math.pi) @ rotz(-math.pi / 2) @ trans(0, 0, 5)
    r = ok(cli("chain 'Trans(5,0,0)·R(y,180°)·R(a,−90°)·Trans(0,0,5)' --json"))
    assert np.allclose(r["value"], T)
    p = ok(cli("chain 'Trans(5,0,0)·R(y,180°)·R(a,−90°)·Trans(0,0,5)' --apply -3,5,-5 --json"))["value"]
    assert np.allclose(p, (T @ [-3, 5, -5, 1])[:3])                    # (0, 3, 0)
    # Ex. 2.7 written as the book's product; '*' works too; and as a --let / inverse value
    T7 = roty(math.pi / 2) @ rotx(math.pi) @ trans(-4, -2, 0)
    p = ok(cli("chain 'rot(y,90)*rot(x,180)*trans(-4,-2,0)' --apply 4,2,6 --json"))["value"]
    assert np.allclose(p, (T7 @ [4, 2, 6, 1])[:3])                     # (−6, 0, 0)
    v = ok(cli("inverse 'rot(x,30)·trans(1,2,3)' --json"))["value"]
    assert np.allclose(v, np.linalg.inv(rotx(30 * D) @ trans(1, 2, 3)))
    # steps in time order are unchanged
    v = ok(cli("chain 'rot(z,90) trans(4,-3,7)' --json"))["value"]
    assert np.allclose(v, trans(4, -3, 7) @ rotz(math.pi / 2))


def test_a_product_mixed_with_time_order_steps_is_refused(cli):
    r = cli("chain 'rot(y,90)·rot(x,180) trans(1,2,3)'")
    assert r.code == 2 and "product" in r.err


# ---------------------------------------------------------------- --exact

def test_exact_inverse_of_piped_json_recognises_surds(cli):
    js = cli("rot x 30 --json").out
    r = ok(cli("inverse - --exact --json", stdin=js))
    assert r["exact"][1][1:3] == ["sqrt(3)/2", "1/2"]
    js3 = cli("rot x 30 --3x3 --json").out
    r = ok(cli("inverse - --exact --json", stdin=js3))
    assert r["exact"][2][1:] == ["-1/2", "sqrt(3)/2"]


def test_axis_angle_exact_is_shown_in_text_and_at_180(cli):
    # Ex. 2.6: k = (1/3, −2/3, −2/3), cos θ = 7/25
    r = cli("axis-angle '[0.36 0.48 -0.8; -0.8 0.6 0; 0.48 0.64 0.6]' --exact")
    assert r.code == 0 and "k = [1/3, -2/3, -2/3]" in r.out and "acos(7/25)" in r.out
    # θ = 180° about (0, 1, 1)/√2
    k = np.array([0, 1, 1]) / math.sqrt(2)
    R = 2 * np.outer(k, k) - np.eye(3)
    assert np.allclose(R, [[-1, 0, 0], [0, 0, 1], [0, 1, 0]])
    r = ok(cli("axis-angle '[-1 0 0; 0 0 1; 0 1 0]' --exact --json"))
    ex = [s["exact"] for s in r["value"]]
    assert ex[0] == [["0", "sqrt(2)/2", "sqrt(2)/2"], "pi"]
    assert ex[1] == [["0", "-sqrt(2)/2", "-sqrt(2)/2"], "pi"]
    assert "√2/2" in cli("axis-angle '[-1 0 0; 0 0 1; 0 1 0]' --exact").out


def test_exact_angles_are_radian_expressions_shown_after_the_degrees(cli):
    # Ex. 2.16: γ = atan(2), β = atan(√80/5); read back, an expression with atan/pi is radians
    r = ok(cli("coords spherical --inverse 4,8,5 --exact --json"))
    g = r["value"][0]["value"]["gamma"]
    assert g["exact"] == "atan(2)" and math.isclose(g["value"], math.degrees(math.atan(2)))
    assert r["value"][1]["value"]["gamma"]["exact"] == "atan(2) + pi"
    out = cli("coords spherical --inverse 4,8,5 --exact").out
    assert "γ = 63.4349° (atan(2))" in out
    out = cli("euler '[sqrt(3)/2 -1/2 0; 1/2 sqrt(3)/2 0; 0 0 1]' --exact").out
    assert "ψ = 30° (π/6)" in out and "pi/6" not in out
    sols = ok(cli("axis-angle '[0.36 0.48 -0.8; -0.8 0.6 0; 0.48 0.64 0.6]' --exact --json"))["value"]
    assert sols[0]["exact"][1] == "acos(7/25)"
    assert math.isclose(math.cos(math.radians(sols[0]["value"]["angle"])), 7 / 25)


# ---------------------------------------------------------------- output and --lang mk

def test_cylindrical_negative_r_branch_is_listed_not_rejected(cli):
    r = ok(cli("coords cylindrical --inverse 4,8,5 --negative-r --json"))
    assert len(r["value"]) == 2 and not any("rejected" in n for n in r["notes"])
    neg = r["value"][1]["value"]
    a = math.radians(neg["alpha"]["value"])
    assert np.allclose([neg["r"]["value"] * math.cos(a), neg["r"]["value"] * math.sin(a)], [4, 8])
    assert any("rejected" in n for n in ok(cli("coords cylindrical --inverse 4,8,5 --json"))["notes"])


def test_macedonian_identity_note_and_step_table_headers(cli):
    out = cli("quat to-axis-angle 1,0,0,0 --lang mk").out
    assert "every axis" not in out and "секоја оска" in out
    out = cli("convert quat axis-angle 1,0,0,0 --lang mk").out
    assert "every axis" not in out and "секоја оска" in out
    out = cli("rpy '[0 -1 0; 1 0 0; 0 0 1]' --steps --lang mk").out
    assert "агол" in out and "формула" in out and "вредност" in out and "formula" not in out
    r = ok(cli("rpy '[0 -1 0; 1 0 0; 0 0 1]' --steps --lang mk --json"))
    assert r["steps"][0]["meta"]["columns"] == ["angle", "formula", "y", "x", "value"]   # JSON keys stay


# ---------------------------------------------------------------- pipes

def test_a_single_solution_pipes_into_the_next_command(cli):
    # gimbal lock: one ZYZ answer, (0, 0, 90°) for R(z,90°)
    js = cli("euler '[0 -1 0; 1 0 0; 0 0 1]' --json").out
    assert np.allclose(ok(cli("convert euler matrix - --json", stdin=js))["value"], Rz(math.pi / 2))
    js = cli("coords cylindrical --inverse 4,8,5 --json").out   # a record: still not one value
    assert cli("coords cylindrical -", stdin=js).code == 2
    js = cli("euler '[0.36 0.48 -0.8; -0.8 0.6 0; 0.48 0.64 0.6]' --json").out
    r = cli("convert euler matrix -", stdin=js)
    assert r.code == 2 and "2 solutions" in r.err


# ---------------------------------------------------------------- frame complete (Ex. 2.3)

def test_frame_complete_with_the_books_rounded_entries(cli):
    # 0.866 for √3/2: (2.20) holds only to the rounding, the completion is still found
    r = ok(cli("frame complete '[0.866 0 ? 7; 0.5 ? ? 4; ? 1 0 9; 0 0 0 1]' --json"))
    assert len(r["value"]) == 1 and any("rounded" in n for n in r["notes"])
    M = np.array(r["value"][0]["value"])
    n = np.array([0.866, 0.5, 0.0])
    o = np.array([0.0, 0.0, 1.0])
    assert np.allclose(M[:3, 0], n) and np.allclose(M[:3, 1], o)
    assert np.allclose(M[:3, 2], np.cross(n, o), atol=1e-3)          # a = n × o, right-handed
    r = ok(cli("frame complete '[0.707 ? 0; 0.707 ? 0; 0 ? 1]' --json"))
    assert np.allclose(r["value"][0]["value"], [[0.707, -0.707, 0], [0.707, 0.707, 0], [0, 0, 1]], atol=1e-3)
    # the book's exact data still gives the 2 right-handed frames without a note
    r = ok(cli("frame complete '[? 0 ? 7; 1/2 ? ? 4; ? 1 0 9; 0 0 0 1]' --json"))
    assert len(r["value"]) == 2 and not r["notes"][:-1]


def test_frame_complete_entry_outside_unit_range_is_no_solution(cli):
    r = cli("frame complete '[2 ? ?; ? ? ?; ? ? ?]'")
    assert r.code == 4 and "[−1, 1]" in r.err


def test_w_with_a_homogeneous_point_is_refused(cli):
    assert cli("apply 'trans(1,2,3)' 2,2,2,2 --w 5").code == 2
    assert cli("chain 'trans(1,2,3)' --apply 2,2,2,2 --w 5").code == 2
    assert np.allclose(ok(cli("apply 'trans(1,2,3)' 2,2,2,2 --json"))["value"], [2, 3, 4])


# ---------------------------------------------------------------- coords anthropomorphic

def _arm(t, a2, a3, d1=0.0):
    """Position of the 3R arm from its D-H rows (θ1, d1, 0, 90°), (θ2, 0, a2, 0), (θ3, 0, a3, 0)."""
    A1 = rotz(t[0]) @ trans(0, 0, d1) @ rotx(math.pi / 2)
    return (A1 @ rotz(t[1]) @ trans(a2, 0, 0) @ rotz(t[2]) @ trans(a3, 0, 0))[:3, 3]


def _branches(r):
    return [[s["value"][k]["value"] * D for k in ("theta1", "theta2", "theta3")] for s in r["value"]]


def test_anthropomorphic_straight_or_folded_elbow_is_one_branch_per_shoulder(cli):
    # folded elbow (θ3 = 180°) listed θ3 = 180° and −180° as two "elbows": 4 branches for 2
    for p, n_elbow in (("1,0,0", "folded"), ("3,0,0", "stretched")):
        r = ok(cli(f"coords anthropomorphic --inverse {p} --a2 2 --a3 1 --json"))
        bs = _branches(r)
        assert len(bs) == 2 and all(n_elbow in s["title"] for s in r["value"])
        for t in bs:
            assert np.allclose(_arm(t, 2, 1), [float(x) for x in p.split(",")], atol=1e-9)
    out = cli("coords anthropomorphic --inverse 1,0,0 --a2 2 --a3 1 --lang mk").out
    assert "лактот свиткан" in out and "elbow" not in out
    # a general point still has 4 branches
    t0 = [0.3, 0.4, -0.7]
    p = _arm(t0, 2, 1.5, 0.5)
    r = ok(cli(["coords", "anthropomorphic", "--inverse", ",".join(repr(float(x)) for x in p), "--a2", "2", "--a3", "1.5",
                "--d1", "0.5", "--json"]))
    assert len(_branches(r)) == 4
    assert all(np.allclose(_arm(t, 2, 1.5, 0.5), p, atol=1e-9) for t in _branches(r))


def test_anthropomorphic_wrist_at_the_shoulder_is_a_family(cli):
    # a2 = a3 and p at the shoulder: θ3 = 180°, θ1 and θ2 free (θ2 came out ±90° from rounding noise)
    r = ok(cli("coords anthropomorphic --inverse 0,0,0 --a2 1 --a3 1 --json"))
    assert len(r["value"]) == 1
    b = r["value"][0]
    assert b["meta"]["free"] == ["theta1", "theta2"] and b["value"]["theta3"]["value"] == 180
    for t1, t2 in ((0.3, -1.0), (2.0, 0.5)):
        assert np.allclose(_arm([t1, t2, math.pi], 1, 1), 0, atol=1e-12)
    assert cli("coords anthropomorphic --inverse 0,0,0 --a2 2 --a3 1").code == 4


# ---------------------------------------------------------------- huge inputs

def test_overflow_is_an_error_not_nan(cli):
    # w·p = 1e308·3 overflows: was printed as x = nan, exit 0
    for line in ("point 1,2,3 --w 1e308", "chain 'trans(1e308,0,0)' 'trans(1e308,0,0)'",
                 "quat mul 1e200,0,0,0 1e200,0,0,0"):
        r = cli(line)
        assert r.code == 6 and "overflow" in r.err and "nan" not in r.out, line


def test_huge_but_representable_values_are_computed(cli):
    r = ok(cli("coords spherical --inverse 1e308,1e308,1e308 --json"))       # r = √3·1e308 < 1.8e308
    assert math.isclose(r["value"][0]["value"]["r"]["value"], math.sqrt(3) * 1e308)
    v = ok(cli("point 1e308,1e308,1e308 --unit --json"))["value"]
    assert np.allclose(v, [1 / math.sqrt(3)] * 3 + [0])             # was (0, 0, 0)
    assert math.isclose(ok(cli("quat norm 1e200,1e200,0,0 --json"))["value"], math.sqrt(2) * 1e200)
    assert np.allclose(ok(cli("quat normalize 1e200,1e200,0,0 --json"))["value"], [2 ** -0.5, 2 ** -0.5, 0, 0])
    assert np.allclose(ok(cli("quat rotate 1e300,1e300,0,0 0,1,0 --json"))["value"], [0, 0, 1])   # Rx(90°)


def test_anthropomorphic_with_huge_links_is_a_limit_not_an_internal_error(cli):
    # was exit 70 (OverflowError in the --steps formula after a nan cos θ3)
    r = cli("coords anthropomorphic --inverse -0.172,0.145,1.285 --a2 180 --a3 1e308 --d1 90 --steps")
    assert r.code == 6 and "overflow" in r.err


def test_orientation_commands_take_motion_steps_like_every_transform_argument(cli):
    # 'rot(z,30) rot(y,45)' in time order about fixed axes is Ry(45°)·Rz(30°): ZYZ (0, 45°, 30°)
    R = Ry(45 * D) @ Rz(30 * D)
    sols = ok(cli("euler 'rot(z,30) rot(y,45)' --json"))
    assert not sols["notes"]                                   # no "p = [0, 0, 0]" note for steps
    for s in sols["value"]:
        f, t, p = np.radians(s["value"])
        assert np.allclose(Rz(f) @ Ry(t) @ Rz(p), R)
    sols = ok(cli("euler 'rot(z,30)·rot(y,45)·rot(z,60)' --json"))["value"]
    assert np.allclose(sols[0]["value"], [30, 45, 60])
    q = ok(cli("quat from-matrix 'rot(z,90)' --json"))["value"]
    assert np.allclose(q, [2 ** -0.5, 0, 0, 2 ** -0.5])
    assert "p = [1, 2, 3]" in " ".join(ok(cli("rpy 'trans(1,2,3)' --json"))["notes"])


def test_pose_decompose_steps_show_the_position_then_the_angles(cli):
    # Ex. 2.20: α = atan2(2.65, 4.24), then θ1, θ2, θ3 of R_orient = Rz(α)ᵀ·R
    T = "[0.233 0.255 0.939 4.24; 0.113 0.951 -0.287 2.65; -0.966 0.173 0.192 6; 0 0 0 1]"
    r = ok(cli(f"pose cylindrical --decompose '{T}' --seq zxy --steps --json"))
    steps = r["steps"]
    assert math.isclose(steps[0]["value"], math.degrees(math.atan2(2.65, 4.24)))
    tables = [s for s in steps if s["kind"] == "table"]
    assert len(tables) == 2
    R = np.array([[0.233, 0.255, 0.939], [0.113, 0.951, -0.287], [-0.966, 0.173, 0.192]])
    Ro = Rz(math.atan2(2.65, 4.24)).T @ R
    th2 = math.degrees(math.atan2(Ro[2, 1], math.hypot(Ro[2, 0], Ro[2, 2])))
    assert math.isclose(tables[0]["value"][1]["value"], th2, abs_tol=1e-9)          # 9.96°, not 10°
    assert "формула" in cli(f"pose cylindrical --decompose '{T}' --seq zxy --steps --lang mk").out


def test_pose_decompose_gimbal_note_in_macedonian(cli):
    T = "[1 0 0 0; 0 1 0 0; 0 0 1 5; 0 0 0 1]"
    out = cli(f"pose spherical --decompose '{T}' --seq zyz --lang mk").out
    assert "only the" not in out and "сингуларитет на координатите" in out and "подвижни оски" in out
    r = ok(cli(f"pose spherical --decompose '{T}' --seq zyz --json"))
    assert "only the sum" in r["value"][0]["value"]["angles"]["notes"][0]


def test_macedonian_spelling_of_handedness_and_post_multiplication(cli):
    out = cli("frame complete '[? 0 ? 7; 1/2 ? ? 4; ? 1 0 9; 0 0 0 1]' --lang mk").out
    assert "десноориентиран" in out and "деснооо" not in out          # was "деснооориентиран"
    out = cli("chain 'rot(a,30)' --steps --lang mk").out
    assert "множење оддесно" in out                                   # the book's term (§2.5)


def test_frame_complete_reads_json_with_quoted_unknowns(cli):
    # JSON needs "?" in quotes; was "unexpected character '\"'"
    r = ok(cli('''frame complete '[["?",0,"?",7],["1/2","?","?",4],["?",1,0,9],[0,0,0,1]]' --json'''))
    s3 = math.sqrt(3) / 2
    assert np.allclose(r["value"][0]["value"], [[s3, 0, 0.5, 7], [0.5, 0, -s3, 4], [0, 1, 0, 9], [0, 0, 0, 1]])


def test_convert_takes_angles_written_apart_like_trans(cli):
    R = Rz(-30 * D) @ Ry(45 * D) @ Rz(-60 * D)
    assert np.allclose(ok(cli("convert euler matrix -30 45 -60 --json"))["value"], R)
    assert np.allclose(ok(cli("convert euler matrix −30 45 −60 --json"))["value"], R)
    assert np.allclose(ok(cli("convert quat matrix 0 0 0 1 --json"))["value"], Rz(math.pi))
    assert np.allclose(ok(cli("convert axis-angle matrix z 90 --json"))["value"], Rz(math.pi / 2))
    assert cli("convert euler matrix 30 45").code == 2
    assert cli("convert euler matrix 30,45,60 90").code == 2


def test_point_of_four_entries_is_dehomogenised(cli):
    # (2.6): [12 18 21 3] is the point (4, 6, 7) of Ex. 2.1; the JSON of `point --w 3` reads back
    assert np.allclose(ok(cli("point 12,18,21,3 --json"))["value"], [4, 6, 7])
    js = cli("point 4,6,7 --w 3 --json").out
    assert np.allclose(ok(cli("point - --json", stdin=js))["value"], [4, 6, 7])
    assert ok(cli("point 1,2,3,7 --exact --json"))["exact"] == ["1/7", "2/7", "3/7"]
    r = ok(cli("point 4,6,7,0 --json"))
    assert r["kind"] == "vector" and r["value"] == [4, 6, 7]
    assert cli("point 4,6,7,3 --w 2").code == 2
    assert cli("point 1,2").code == 2 and "needs 3 values" in cli("point 1,2").err


def test_exact_inverse_coordinates_from_stdin(cli):
    r = ok(cli("coords cylindrical --inverse - --exact --json", stdin="4,8,5"))
    assert r["value"][0]["value"]["r"]["exact"] == "4*sqrt(5)"               # √80


def test_chain_apply_from_stdin_with_exact(cli):
    r = ok(cli("chain 'rot(z,30)' --apply - --exact --json", stdin="2,0,0"))
    assert r["exact"][:2] == ["sqrt(3)", "1"]                                  # 2·(cos 30°, sin 30°)
