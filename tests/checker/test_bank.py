"""The exercise bank: every file loads and validates, every key computes, and the keys agree with
independent checks (plain numpy products and the digests' recomputed values, not the core)."""

from __future__ import annotations

import json
import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from robocalc.checker import values
from robocalc.checker.ops import robots as robot_ops
from robocalc.checker.kinds import KINDS
from robocalc.checker.bank import (compute_accepted, compute_alternatives,
                                   compute_part_key, exercise_from_dict, load_bank, validate_exercise)
from robocalc.errors import InputError
from reference import Rx, Ry, Rz

ROOT = Path(__file__).resolve().parents[2]
EXPECTED_IDS = ([f"ex-1.{i}" for i in range(1, 11)] + [f"ex-2.{i}" for i in range(1, 8)]
                + [f"example-2.{i}" for i in range(1, 30)]
                + [f"ex-3.{i}" for i in range(1, 7)] + ["ex-3.7a", "ex-3.7b"]
                + [f"example-3.{i}" for i in range(1, 18)]
                + ["ex-4.6", "ex-4.8"] + [f"example-4.{i}" for i in range(5, 8)] + ["example-4.9b", "example-4.11"]
                + [f"ex-4.{i}" for i in (1, 2, 3, 4, 5, 7, 10)]      # no exercise 4.9 in the book
                + [f"example-4.{i}" for i in (1, 2, 3, 4, 8, 9, 10)]
                + [f"ex-5.{i}" for i in (1, 2, 3, 5, 6, 8)]            # one polynomial per joint (§5.5)
                + [f"example-5.{i}" for i in (1, 2, 4)]
                + ["ex-5.7", "ex-5.9", "example-5.0", "example-5.6", "example-5.7"]
                + ["example-5.3", "example-5.5", "ex-5.4", "ex-5.10"])   # example-5.0: the unnumbered one of §5.4


@pytest.fixture(scope="module")
def bank():
    return load_bank(ROOT / "exercises")


def deg(*xs):
    return np.radians(np.array(xs, dtype=float))


# ---------------------------------------------------------------- independent numpy helpers


ELEM = {"x": Rx, "y": Ry, "z": Rz}


def moving(seq, angles):
    """R = R1(a)·R2(b)·R3(c) about moving axes (the book's convention)."""
    return ELEM[seq[0]](angles[0]) @ ELEM[seq[1]](angles[1]) @ ELEM[seq[2]](angles[2])


def H(R=np.eye(3), p=(0, 0, 0)):
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p
    return T


def dh_A(theta, d, a, alpha):
    """Standard D-H (2.189) written out: Rot(z,θ)·Trans(0,0,d)·Trans(a,0,0)·Rot(x,α)."""
    return H(Rz(theta)) @ H(p=(0, 0, d)) @ H(p=(a, 0, 0)) @ H(Rx(alpha))


def fk_numpy(robot, q):
    """Forward kinematics from the robot's table, with this file's own A_i."""
    tab = robot.numeric_table()
    T = np.eye(4)
    for (th, d, a, al), j, qi in zip(tab, robot.joints, q):
        T = T @ (dh_A(th + qi, d, a, al) if j.revolute else dh_A(th, d + qi, a, al))
    return T


def ang_close(a, b, tol_deg):
    d = (np.asarray(a) - np.asarray(b) + math.pi) % (2 * math.pi) - math.pi
    return np.all(np.abs(d) <= math.radians(tol_deg))


def given_matrix(ex, name):
    return values.matrix(ex.given[name])


# ---------------------------------------------------------------- loading and schema

def test_bank_holds_every_exercise_and_example(bank):
    assert sorted(bank) == sorted(EXPECTED_IDS)
    assert list(bank)[:3] == ["ex-1.1", "ex-1.2", "ex-1.3"]       # book order, not file order
    assert list(bank)[-1] == "example-5.7"


@pytest.mark.parametrize("eid", EXPECTED_IDS)
def test_exercise_validates(bank, eid):
    ex = bank[eid]
    assert validate_exercise(ex) == []
    assert ex.path == f"{eid}.toml"
    for lang in ("en", "mk"):
        assert ex.title[lang].strip() and ex.statement[lang].strip()
        assert ex.number in ex.statement[lang]          # the statement cites the book's number
    assert re.search(r"[\u0400-\u04FF]", ex.statement["mk"])   # Macedonian is Cyrillic
    if ex.notes:
        assert set(ex.notes) == {"en", "mk"}


@pytest.mark.parametrize("eid", EXPECTED_IDS)
def test_key_computes_with_the_declared_shapes(bank, eid):
    ex = bank[eid]
    key = bank.key(eid)
    assert list(key) == ex.part_ids
    for p in ex.parts:
        v = key[p.id]
        assert p.kind in KINDS
        if p.kind == "solution_set":
            assert isinstance(v, list) and len(v) == len(p.labels) > 0, p.id
            for el in v:
                _check_shape(p.element, el, p)
        else:
            _check_shape(p.kind, v, p)
        for name, alt in compute_alternatives(ex, p).items():
            assert not _same(p, alt, v), f"{eid}/{p.id}: mistake {name!r} equals the key"
        for name, acc in compute_accepted(ex, p).items():
            assert not _same(p, acc, v), f"{eid}/{p.id}: reading {name!r} equals the key"


def _check_shape(kind, v, part):
    shapes = {"transform": (4, 4), "rotation": (3, 3), "quaternion": (4,)}
    if kind in shapes:
        assert np.shape(v) == shapes[kind]
    elif kind in ("vector", "angles", "matrix"):
        assert isinstance(v, np.ndarray) and np.all(np.isfinite(v))
    elif kind in ("scalar", "angle"):
        assert isinstance(v, float) and math.isfinite(v)
    elif kind == "integer":
        assert isinstance(v, int)
    elif kind == "yesno":
        assert isinstance(v, bool)
    elif kind == "choice":
        assert v in part.options["choices"]
    elif kind == "axis_angle":
        k, th = v
        assert np.shape(k) == (3,) and abs(np.linalg.norm(k) - 1) < 1e-9
    elif kind == "symbolic":
        assert isinstance(v, str)
    elif kind == "symbolic_matrix":
        assert all(isinstance(x, str) for row in v for x in row)
    elif kind == "piecewise":     # the conditions, and a reference solution with one list per segment
        assert v["conditions"] and len(v["reference"]) == v["segments"] == len(v["durations"])


def _same(part, a, b):
    if isinstance(a, str) or isinstance(b, str):
        return a == b
    if isinstance(a, list) and isinstance(b, list):
        if any(isinstance(x, str) for r in a + b for x in (r if isinstance(r, list) else [r])):
            return a == b          # symbolic matrices (text); `robocalc key --self-test` grades them
        return len(a) == len(b) and all(np.allclose(x, y, atol=1e-9) for x, y in zip(a, b))
    if isinstance(a, tuple):
        return np.allclose(a[0], b[0]) and abs(a[1] - b[1]) < 1e-12
    return np.shape(a) == np.shape(b) and np.allclose(a, b, atol=1e-9)


def test_branch_labels_follow_the_core(bank):
    """A solution set's labels name the core's branches in key order (feedback names them)."""
    checked = 0
    for eid, ex in bank.items():
        for p in ex.parts:
            if p.kind == "solution_set":
                core = bank.branch_labels(eid, p.id)
                if core is not None:
                    assert p.labels == core, (eid, p.id)
                    checked += 1
    assert checked >= 12


def test_figure_only_exercises_say_why(bank):
    manual = {e.id for e in bank.values() if not e.auto_gradable}
    assert manual == {"ex-1.7", "ex-1.8", "ex-1.10", "ex-3.7b", "ex-4.7"}
    for eid in manual:
        assert "figure" in bank[eid].reason and not bank[eid].parts


def test_resolve_spellings(bank):
    assert bank.resolve("2.4") == "ex-2.4"                # a bare number: the exercise first
    assert bank.resolve("2.17") == "example-2.17"         # ... else the worked example
    assert bank.resolve("example-2.4") == "example-2.4"
    assert bank.resolve("Example 2.4") == "example-2.4"
    assert bank.resolve("ex-1.9") == bank.resolve("exercise 1.9") == "ex-1.9"
    with pytest.raises(InputError):
        bank.resolve("2.99")


def test_validation_finds_broken_definitions():
    base = {"id": "ex-2.4", "number": "2.4", "type": "exercise", "chapter": 2,
            "title": {"en": "t", "mk": "т"}, "statement": {"en": "2.4", "mk": "2.4 задача"}}
    bad = dict(base, parts=[
        {"id": "a", "kind": "vektor", "prompt": {"en": "p"}, "key": {"op": "no.such.op", "args": {}}},
        {"id": "b", "kind": "solution_set", "element": "angles", "prompt": {"en": "p", "mk": "п"},
         "key": {"op": "transform.trans", "args": {"d": "$missing", "extra": 1}}},
        {"id": "c", "kind": "choice", "prompt": {"en": "p", "mk": "п"}, "key": {"value": "z"},
         "choices": {"x": {"en": "x"}}, "ecf": "later"},
    ])
    problems = "\n".join(validate_exercise(exercise_from_dict(bad)))
    for needle in ("unknown kind 'vektor'", "prompt lacks mk", "unknown operation 'no.such.op'",
                   "needs labels", "unknown argument 'extra'", "$missing names no given value",
                   "not among the choices", "ecf names 'later'"):
        assert needle in problems
    with pytest.raises(InputError):
        exercise_from_dict({"id": "ex-2.4"})                       # required fields
    wrong_id = dict(base, id="example-2.4", parts=[])
    assert any("does not match type" in p for p in validate_exercise(exercise_from_dict(wrong_id)))


def test_env_var_selects_another_directory(tmp_path, monkeypatch):
    (tmp_path / "ex-9.1.toml").write_text(
        'id = "ex-9.1"\nnumber = "9.1"\ntype = "exercise"\nchapter = 9\n'
        '[title]\nen = "x"\nmk = "х"\n[statement]\nen = "9.1"\nmk = "9.1 з"\n'
        '[[parts]]\nid = "a"\nkind = "integer"\nprompt = { en = "n", mk = "н" }\nkey = { value = 7 }\n',
        encoding="utf-8")
    monkeypatch.setenv("ROBOCALC_EXERCISES", str(tmp_path))
    b = load_bank()
    assert list(b) == ["ex-9.1"] and b.key("9.1") == {"a": 7}


def test_loading_and_numeric_keys_do_not_import_sympy():
    code = ("import sys; from robocalc.checker.bank import load_bank; b = load_bank(); "
            "[b.key(e) for e in ('ex-2.4', 'example-2.17', 'example-2.27', 'ex-2.1', 'example-2.20')]; "
            "print('sympy' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, check=True)
    assert out.stdout.strip() == "False"


def test_no_code_in_exercise_files():
    for path in (ROOT / "exercises").glob("*.toml"):
        text = path.read_text(encoding="utf-8")
        assert not re.search(r"\b(eval|exec|lambda|import)\b|__\w+__", text), path.name


# ---------------------------------------------------------------- references, ECF, readings

def test_error_carried_forward(bank):
    ex = bank["example-2.5"]
    # a student's (wrong) R = I: part b graded against I·P = P
    assert np.allclose(compute_part_key(ex, "b", overrides={"a": np.eye(3)}), [3, 1, 5])
    assert np.allclose(compute_part_key(ex, "b"), [5, 1, -3])
    ex7 = bank["example-2.7"]
    assert np.allclose(compute_part_key(ex7, "b", overrides={"a": np.eye(4)}), [4, 2, 6])


def test_ambiguous_exercise_2_1_accepts_both_readings(bank):
    ex = bank["ex-2.1"]
    s2 = math.sqrt(2) / 2
    assert np.allclose(bank.key("ex-2.1")["a"], [1, 5 - s2, 6 + 7 * s2])
    acc = compute_accepted(ex, "a")
    assert np.allclose(acc["translation along the moving axes"], [-6, -5 * s2, 15 * s2])
    # independent: reading A = Trans(2,5,6)·Rx(45)·Rz(90)·P, reading B = Rx(45)·Rz(90)·Trans(2,5,6)·P
    P = np.array([3, 1, 4, 1.0])
    A = H(p=(2, 5, 6)) @ H(Rx(deg(45)[0])) @ H(Rz(deg(90)[0]))
    B = H(Rx(deg(45)[0])) @ H(Rz(deg(90)[0])) @ H(p=(2, 5, 6))
    assert np.allclose((A @ P)[:3], bank.key("ex-2.1")["a"])
    assert np.allclose((B @ P)[:3], acc["translation along the moving axes"])


def test_alternatives_name_the_typical_mistakes(bank):
    alts = compute_alternatives(bank["example-2.4"], "a")
    F = given_matrix(bank["example-2.4"], "F")
    assert np.allclose(alts["post-multiplied (moving frame)"], F @ H(p=(5, 7, 4)))
    alts = compute_alternatives(bank["example-2.15"], "b")
    assert math.isclose(math.degrees(alts["α + 180° (needs r < 0)"]), 63.43494882 - 180, abs_tol=1e-6)
    assert compute_alternatives(bank["example-2.26"], "a")["atan(y/x) (quadrant lost)"] == "atan(y/x)"


# ---------------------------------------------------------------- independent cross-checks of the keys

#: values recomputed in the research digests (ch2a/ch2b/ch2c, ch5), not by the core
DIGEST = {
    ("example-2.1", "a"): [12, 18, 21, 3],
    ("example-2.1", "b"): [0.3980, 0.5970, 0.6965, 0],
    ("example-2.4", "a"): [[0, 0, -1, 10], [1, 0, 0, 10], [0, -1, 0, 10], [0, 0, 0, 1]],
    ("example-2.5", "b"): [5, 1, -3],
    ("example-2.7", "b"): [-6, 0, 0],
    ("example-2.8", "a"): [[0, 0, 1, -4], [0, -1, 0, -2], [1, 0, 0, 0], [0, 0, 0, 1]],
    ("example-2.8", "b"): [2, -4, 4],
    ("example-2.9", "b"): [-6, 0, 0],
    ("example-2.10", "a"): [[0, -1, 0, 5], [-1, 0, 0, 0], [0, 0, -1, -5], [0, 0, 0, 1]],
    ("example-2.10", "b"): [0, 3, 0],
    ("example-2.12", "a"): [[1, 0, 0, -4], [0, 0.707, 0.707, -8.484], [0, -0.707, 0.707, -1.414], [0, 0, 0, 1]],
    ("example-2.13", "a"): [[0, 1, 0, 5], [-1, 0, 0, 5], [0, 0, 1, 0], [0, 0, 0, 1]],
    ("example-2.15", "a"): 8.9443,
    ("example-2.16", "a"): 10.2470,
    ("example-2.20", "a"): 5.00001,
    ("example-2.21", "b"): [0, 1, 0],
    ("ex-2.2", "a"): 5.3852,
    ("ex-2.3", "a"): 2.4495,
    ("ex-2.4", "a"): [4, 6, 9],
    ("ex-1.9", "b"): [5, 83],
    ("ex-1.9", "c"): -4,
}
DIGEST_ANGLES = {   # degrees, each branch
    ("example-2.15", "b"): [63.4349],
    ("example-2.16", "b"): [[60.7941, 63.4349], [-60.7941, 243.4349]],
    ("example-2.17", "b"): [[29.995, 45.000, 60.013], [210.005, -45.000, 240.013]],
    ("example-2.19", "b"): [[97.790, 20.702, 40.906], [-82.210, 159.298, -139.094]],
    ("example-2.20", "d"): [[-47.016, 9.962, 78.759], [132.98, 170.04, -101.24]],
    ("ex-2.2", "b"): [[42.031, 33.690], [-42.031, 213.690]],
    ("ex-2.3", "b"): [[60, 45], [-60, 225]],
    ("ex-2.4", "b"): [[35, 50, 0], [215, 130, 180]],
    ("ex-2.5", "b"): [[35, 50, 0], [215, -50, 180]],
    ("ex-2.6", "b"): [-8.0, 115.0],
    ("example-2.27", "a"): [[30, 20, 50], [30, 62.378, -50], [-150, 117.622, 50], [-150, 160, -50]],
}


@pytest.mark.parametrize("eid,pid", sorted(DIGEST))
def test_key_matches_the_digest(bank, eid, pid):
    assert np.allclose(bank.key(eid)[pid], DIGEST[(eid, pid)], atol=2e-3)


@pytest.mark.parametrize("eid,pid", sorted(DIGEST_ANGLES))
def test_angle_keys_match_the_digest(bank, eid, pid):
    key = bank.key(eid)[pid]
    want = DIGEST_ANGLES[(eid, pid)]
    key = key if isinstance(key, list) else [key]
    want = want if isinstance(want[0], list) else [want]
    assert len(key) == len(want)
    for w in want:                        # the digests round; the book's matrices are rounded too
        assert sum(ang_close(k, np.radians(w), 0.05) for k in key) == 1, ([np.degrees(k) for k in key], w)
    assert ang_close(key[0], np.radians(want[0]), 0.05)     # branch 1 first


@pytest.mark.parametrize("eid,pid,seq,matrix", [
    ("example-2.17", "b", "zyz", "T"), ("example-2.18", "b", "zxz", "R"), ("example-2.19", "b", "zyx", "T"),
    ("ex-2.4", "b", "zyx", "T"), ("ex-2.5", "b", "zyz", "T"),
])
def test_every_angle_branch_reproduces_the_matrix(bank, eid, pid, seq, matrix):
    R = given_matrix(bank[eid], matrix)[:3, :3]
    for angles in bank.key(eid)[pid]:
        assert np.max(np.abs(moving(seq, angles) - R)) < 2e-3      # the book rounds to 3-4 decimals


def test_tait_bryan_pose_of_2_20_reproduces_T(bank):
    T = given_matrix(bank["example-2.20"], "T")
    k = bank.key("example-2.20")
    r, alpha, l = k["a"], k["b"], k["c"]
    Tcyl = H(p=(0, 0, l)) @ H(Rz(alpha)) @ H(p=(r, 0, 0))           # (2.99)
    for th in k["d"]:
        assert np.max(np.abs(Tcyl @ H(moving("zxy", th)) - T)) < 2e-3


@pytest.mark.parametrize("eid,pid,T_name", [("example-2.16", "b", None), ("ex-2.2", "b", "T"), ("ex-2.3", "b", "T")])
def test_spherical_branches_reach_the_point(bank, eid, pid, T_name):
    ex = bank[eid]
    p = values.vector(ex.given["P"]) if T_name is None else given_matrix(ex, T_name)[:3, 3]
    r = float(np.linalg.norm(p))
    for beta, gamma in bank.key(eid)[pid]:
        q = r * np.array([math.sin(beta) * math.cos(gamma), math.sin(beta) * math.sin(gamma), math.cos(beta)])
        assert np.allclose(q, p)
    if eid == "ex-2.3":       # (b): Rot(z,γ)·Rot(y,β)·Trans(0,0,r) for each branch (2.103)
        for (beta, gamma), T in zip(bank.key(eid)["b"], bank.key(eid)["c"]):
            assert np.allclose(H(Rz(gamma)) @ H(Ry(beta)) @ H(p=(0, 0, r)), T)


def test_frame_completions_of_2_3(bank):
    F = values.unknown_matrix(bank["example-2.3"].given["F"])
    known = ~np.isnan(F)
    sols = bank.key("example-2.3")["a"]
    for T in sols:
        R = T[:3, :3]
        assert np.allclose(R.T @ R, np.eye(3)) and np.isclose(np.linalg.det(R), 1)
        assert np.allclose(np.cross(R[:, 0], R[:, 1]), R[:, 2])
        assert np.allclose(T[known], F[known])
    s = math.sqrt(3) / 2
    assert {round(T[0, 0], 6) for T in sols} == {round(s, 6), round(-s, 6)}
    left = compute_alternatives(bank["example-2.3"], "a")["left-handed completions included"]
    assert len(left) == 4 and sum(np.linalg.det(T[:3, :3]) < 0 for T in left) == 2


def test_axis_angle_of_2_6_rebuilds_R(bank):
    k, th = bank.key("example-2.6")["a"]
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    R = np.eye(3) + math.sin(th) * K + (1 - math.cos(th)) * K @ K          # Rodrigues = (2.59)
    assert np.allclose(R, given_matrix(bank["example-2.6"], "R"), atol=1e-12)
    assert np.allclose(k, [1 / 3, -2 / 3, -2 / 3]) and math.isclose(math.cos(th), 0.28)


def test_quaternion_of_2_21(bank):
    q = bank.key("example-2.21")["a"]
    a, b, c, d = q
    R = np.array([[a*a + b*b - c*c - d*d, 2*(b*c - a*d), 2*(a*c + b*d)],
                  [2*(a*d + b*c), a*a - b*b + c*c - d*d, 2*(c*d - a*b)],
                  [2*(b*d - a*c), 2*(a*b + c*d), a*a - b*b - c*c + d*d]])           # (2.160)
    assert np.allclose(R, Rz(math.pi / 2))


@pytest.mark.parametrize("eid,pid,target", [
    ("example-2.27", "a", "tip"), ("example-2.28", "a", "T"), ("example-2.29", "b", "T"),
    ("example-2.26", "c", "tip"), ("ex-2.6", "b", "p"),
])
def test_every_ik_branch_reproduces_the_target(bank, eid, pid, target):
    ex = bank[eid]
    robot = robot_ops.read_robot(ex.given["robot"])
    from robocalc.checker.bank import _resolve_ref

    val = _resolve_ref(f"${target}", ex, None, None, ())
    val = getattr(val, "value", val)
    tgt = values.matrix(val) if not isinstance(val, np.ndarray) else val
    branches = bank.key(eid)[pid]
    branches = branches if isinstance(branches, list) else [branches]
    for q in branches:
        T = fk_numpy(robot, q)
        if tgt.shape == (4, 4):
            assert np.allclose(T, tgt, atol=1e-9)
        else:
            t = np.ravel(tgt)
            assert np.allclose(T[: t.size, 3], t, atol=1e-9)
    if "q_instance" in ex.given:          # the instance itself is one of the branches
        q0 = robot_ops.joint_values(robot, ex.given["q_instance"])
        rev = np.array([j.revolute for j in robot.joints])
        assert any(ang_close(q[rev], q0[rev], 1e-6) and np.allclose(q[~rev], q0[~rev]) for q in branches)
    for q in branches:
        prism = [i for i, j in enumerate(robot.joints) if not j.revolute]
        assert all(q[i] >= 0 for i in prism)


def test_2_6_uses_the_branch_consistent_with_the_orientation(bank):
    T = given_matrix(bank["ex-2.6"], "T")
    th = bank.key("ex-2.6")["b"]
    assert ang_close(th[0] + th[1], math.atan2(T[1, 0], T[0, 0]), 0.01)


def _evaluate(text, env, shorthand=True):
    from robocalc import parsing

    return float(parsing.evaluate(parsing.parse_expression(text, shorthand=shorthand), env))


@pytest.mark.parametrize("eid,pid,build", [
    ("example-2.22", "d", "fk"), ("example-2.23", "a", "fk"), ("example-2.24", "a", "fk"),
    ("example-2.25", "a", "fk"), ("ex-2.7", "c", "fk"), ("example-2.29", "a", "tail"),
    ("example-2.18", "a", "zxz"), ("example-2.28", "b", "wrist0"),
])
def test_symbolic_keys_agree_with_numeric_products(bank, eid, pid, build):
    ex = bank[eid]
    key = bank.key(eid)[pid]
    rng = np.random.default_rng(7)
    for _ in range(3):
        if build == "zxz":
            phi, theta, psi = rng.uniform(-math.pi, math.pi, 3)
            env = {"phi": phi, "theta": theta, "psi": psi}
            want = moving("zxz", (phi, theta, psi))
        else:
            robot = robot_ops.read_robot(ex.given["robot"])
            names = {n: float(rng.uniform(0.3, 1.5)) for n in robot.symbols()}
            robot = robot.with_params(**names)
            q = rng.uniform(-math.pi, math.pi, robot.n)
            for i, j in enumerate(robot.joints):
                if not j.revolute:
                    q[i] = rng.uniform(0.2, 1.5)
            env = {n.lower(): v for n, v in names.items()}
            env.update({(f"theta{i + 1}" if j.revolute else f"d{i + 1}"): q[i]
                        for i, j in enumerate(robot.joints)})
            if build == "fk":
                want = fk_numpy(robot, q)
            elif build == "tail":        # A2·…·A6 = A1⁻¹·⁰T6 (2.227)
                want = np.linalg.inv(dh_A(q[0], 0, 0, math.pi / 2)) @ fk_numpy(robot, q)
            else:                        # ³R6 with θ5 = 0 is Rz(θ4 + θ6)
                want = Rz(q[3] + q[5])
        got = np.array([[_evaluate(x, env) for x in row] for row in key])
        assert np.allclose(got, want[: got.shape[0], : got.shape[1]], atol=1e-9)


def test_dh_table_of_2_7(bank):
    assert bank.key("ex-2.7")["b"] == [["theta1", "l1", "0", "pi/2"], ["theta2", "0", "l2", "0"],
                                       ["theta3", "0", "l3", "0"]]


def test_rp_arm_formulas_of_2_26_invert_the_forward_map(bank):
    k = bank.key("example-2.26")
    for x, y in [(-3, 4), (1, -2), (-1, -1), (2, 0.5)]:
        th, d = _evaluate(k["a"], {"x": x, "y": y}), _evaluate(k["b"], {"x": x, "y": y})
        assert np.allclose([d * math.cos(th), d * math.sin(th)], [x, y])


def test_chapter_1_keys(bank):
    assert bank.key("ex-1.9") == {"a": False, "b": pytest.approx(np.array([5.0, 83.0])), "c": -4.0}
    assert bank.key("ex-1.6") == {"a": 7}
    assert bank.key("ex-1.2") == {"a": True, "b": False}
    assert bank.key("ex-1.3") == {"a": False, "b": True}
    # the highest point of the back: on the plane 3 cm away the hand needs √(3² + y²) ≥ 5
    assert math.hypot(3, bank.key("ex-1.9")["c"]) == pytest.approx(5.0)


def test_every_key_grades_correct_against_itself(bank):
    """Each key, written as a student's answer, grades correct (the engine's `robocalc key`)."""
    pytest.importorskip("robocalc.checker.grading")
    from robocalc.checker.grading import grade_exercise
    from robocalc.checker.kinds import key_to_raw

    for eid, ex in bank.items():
        if not ex.parts:
            continue
        key = bank.key(eid)
        answers = {p.id: key_to_raw(p.kind, key[p.id], p) for p in ex.parts}
        for r in grade_exercise(ex, answers, bank):
            assert r.verdict.status == "correct", (eid, r.part, r.verdict.message)


# ---------------------------------------------------------------- the book's printed answers = errata

KEY_LINE = re.compile(r"^- \*\*Key\*\*:\s*(.*)$", re.M)
KEY_REF = re.compile(r"((?:ex|example)-\d+\.\d+)\s*/\s*([A-Za-z0-9_]+)")

def errata_keys() -> set[tuple[str, str]]:
    text = (ROOT / "docs" / "errata.md").read_text(encoding="utf-8")
    return {ref for line in KEY_LINE.findall(text) for ref in KEY_REF.findall(line)}


def book_not_correct(bank) -> set[tuple[str, str]]:
    from robocalc.checker.answers import read_answer_file
    from robocalc.checker.grading import grade_submission

    sub = read_answer_file(str(ROOT / "answers" / "book.toml"), bank)
    res = grade_submission(sub, bank, answered_only=True)
    answered = {(eid, pid) for eid, parts in sub.answers.items() for pid in parts}
    return {(p.exercise, p.part) for p in res.parts
            if (p.exercise, p.part) in answered and p.verdict.status != "correct"}


def test_book_answers_reproduce_the_errata(bank):
    graded = book_not_correct(bank)
    listed = errata_keys()
    # the book's errors this bank encodes, whatever the errata files say
    assert {("example-2.3", "a"), ("example-2.15", "a"), ("example-2.17", "b"), ("example-2.18", "a"),
            ("example-2.19", "b"), ("example-2.20", "d"), ("example-2.25", "a"), ("example-2.27", "a"),
            ("example-2.28", "b"), ("example-2.29", "a"), ("example-2.29", "b"), ("example-4.11", "a"),
            # chapter 4 (route A): 4.2's missing Coriolis/centrifugal terms, 4.8's element-wise "bounds"
            ("example-4.2", "a"), ("example-4.2", "b"), ("example-4.8", "a"), ("example-4.8", "b"),
            # chapter 5: table 5.2's angle columns (a joint-space cubic across two elbow branches)
            ("example-5.7", "b"),
            # chapter 5: (5.123)'s q̇₃ = 10(5 − t) of example 5.6
            ("example-5.6", "k"),
            # chapter 5: example 5.3's a3 = −2.2 and q̇ = −6.6t² (−20/9, −20/3)
            ("example-5.3", "a"), ("example-5.3", "b")} == graded
    diff = graded ^ listed
    assert not diff, f"graded not-correct but not in the errata: {sorted(graded - listed)}; " \
                     f"in the errata but graded correct: {sorted(listed - graded)}"


def test_every_reason_for_hand_grading_is_in_english_and_macedonian():
    """`exercise show --lang mk` of an exercise graded by hand says why in Macedonian too."""
    import tomllib

    missing = []
    for p in sorted((ROOT / "exercises").glob("*.toml")):
        data = tomllib.loads(p.read_text(encoding="utf-8"))
        reason = data.get("reason")
        if reason is not None and not (isinstance(reason, dict) and reason.get("en") and reason.get("mk")):
            missing.append(p.name)
    assert missing == []


def test_exercise_1_9_accepts_the_3d_reading_and_names_it(cli, tmp_path):
    """ch5-review item 4: "4 cm below the shoulder" holds for an arm in its own plane; an arm free
    in 3-D reaches the top edge (+2 cm) with a sideways offset ≥ 2√3 cm: accepted, reading named."""
    f = tmp_path / "a.toml"
    for value, status in (("-4", "correct"), ("2", "correct"), ("0", "incorrect")):
        f.write_text(f'[student]\nid = "s1"\n\n[answers."ex-1.9"]\nc = "{value}"\n', encoding="utf-8")
        r = cli(f"check {f} --json")
        part = next(x for x in r.json["value"] if x["exercise"] == "ex-1.9" and x["part"] == "c")
        assert part["status"] == status, (value, part)
        if value == "2":
            assert "3-D" in json.dumps(part, ensure_ascii=False)
