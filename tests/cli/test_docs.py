"""Every `robocalc ...` command shown in the README and the docs runs as written, and each README
example gives the right value (checked here independently of the recorded snapshot)."""

from __future__ import annotations

import csv
import json
import math
import re
import shlex
import tomllib
from pathlib import Path

import numpy as np
import pytest
from reference import Rx, Ry, Rz, key_differences, robot_rows, rotx, rotz, trans

ROOT = Path(__file__).resolve().parents[2]
DOCS = ["README.md", "docs/errata.md", *sorted(str(p.relative_to(ROOT)) for p in (ROOT / "docs/commands").glob("*.md"))]

# commands whose documented purpose is a non-zero exit (a result, not a failure)
EXPECTED = {
    "check": (0, 1),   # a sample with wrong answers exits 1
    "grade": (0, 1),
}


def _commands(doc: str) -> list[str]:
    text = (ROOT / doc).read_text(encoding="utf-8")
    found = re.findall(r"`(robocalc [^`]*)`", text)
    for block in re.findall(r"^```[a-z]*\n(.*?)^```", text, re.M | re.S):
        found += re.findall(r"^(?:\$ )?((?:printf [^|]*\| )?robocalc .*)$", block, re.M)
    out = []
    for c in found:
        c = c.strip()
        if len(c.split()) < 3 and c != "robocalc robots":
            continue  # a name in prose (`robocalc check`), not an example
        if "..." in c or "…" in c or re.search(r"\b[A-Z]{2,}\b(?![\w'])", c.split("--")[0].replace("L2", "")):
            continue  # a synopsis (robocalc fk ROBOT q1,...), not an example
        if c not in out:
            out.append(c)
    return out   # in document order: a later example may read what an earlier one wrote


CASES = [(doc, c) for doc in DOCS for c in _commands(doc)]


def _run_pipeline(cli, line: str, tmp_path):
    """Run `printf ... | robocalc A | robocalc B && robocalc C` in-process."""
    code = 0
    for seg in line.split(" && "):
        stdin = ""
        stages = [s.strip() for s in seg.split(" | ")]
        if stages[0].startswith("printf "):
            fmt = shlex.split(stages.pop(0))[1]
            stdin = fmt.encode().decode("unicode_escape")
        for stage in stages:
            assert stage.startswith("robocalc "), stage
            r = cli(stage[len("robocalc "):].replace("/tmp/", f"{tmp_path}/"), stdin=stdin)
            stdin = r.out
            code = r.code
            if code not in EXPECTED.get(stage.split()[1], (0,)):
                return r
    return r


@pytest.fixture(scope="module")
def shared_tmp(tmp_path_factory):
    return tmp_path_factory.mktemp("docs")


@pytest.mark.parametrize("doc,line", CASES, ids=[f"{d}:{c[9:40]}" for d, c in CASES])
def test_documented_command_runs(cli, shared_tmp, doc, line):
    r = _run_pipeline(cli, line, shared_tmp)
    name = line.split(" && ")[-1].split(" | ")[-1].split()[1]
    allowed = EXPECTED.get(name, (0,))
    if doc == "docs/errata.md":
        # an erratum may show the book's data failing: a left-handed frame (exit 3), a
        # non-rotation (3), lengths that cannot reach the printed point (4)
        allowed = (*allowed, 3, 4)
    assert r.code in allowed, (line, r.err)
    assert "Traceback" not in r.err


def test_readme_lists_every_command():
    from robocalc.cli import COMMAND_INDEX

    text = (ROOT / "README.md").read_text(encoding="utf-8")
    missing = [c for c in COMMAND_INDEX if f"`{c}" not in text]
    assert not missing, missing


# ---------------------------------------------------------------- one value of each README example
#
# test_docs_snapshot.py compares every example's whole output with a recording; the checks below
# are independent of it: each tests one value of a README example against a computation of its
# own (tests/reference.py, numpy) or a fact stated in the document, numbers with a tolerance.

D = math.radians
ROBOTS = ROOT / "robocalc" / "data" / "robots"
SAMPLES = ROOT / "answers" / "samples"


def _with_json(line: str) -> str:
    """The example with --json on its last stage (commands that only write files keep theirs)."""
    *head, last = line.split(" | ")
    if "--json" not in last and " --out " not in last:
        last += " --json"
    return " | ".join([*head, last])


def _parsed(text: str):
    """One JSON document, JSON lines, or the text itself."""
    try:
        return json.loads(text)
    except ValueError:
        try:
            return [json.loads(x) for x in text.splitlines() if x.strip()]
        except ValueError:
            return text


def _fk(robot: str, q) -> np.ndarray:
    """0T_n of a shipped robot straight from its TOML file (2.189); q in degrees / lengths."""
    T = np.eye(4)
    for (kind, th, d, a, al), qi in zip(robot_rows(ROBOTS / f"{robot}.toml"), q):
        th, d = (th + D(qi), d) if kind == "R" else (th, d + qi)
        T = T @ rotz(th) @ trans(0, 0, d) @ trans(a, 0, 0) @ rotx(al)
    return T


def _dh(rows, q) -> np.ndarray:
    """0T_n of revolute rows (d, a, α°) with joint angles q in degrees (2.189)."""
    T = np.eye(4)
    for (d, a, al), qi in zip(rows, q):
        T = T @ rotz(D(qi)) @ trans(0, 0, d) @ trans(a, 0, 0) @ rotx(D(al))
    return T


def _close(a, b, tol=1e-9) -> bool:
    return np.allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float), atol=tol, rtol=0)


def _same_angles(a, b, tol=1e-6) -> bool:
    return all(abs(math.remainder(x - y, 360.0)) <= tol for x, y in zip(a, b))


def _joints(solution) -> list[float]:
    """Joint values of one `ik --json` branch (angles, or a record of angles and lengths)."""
    v = solution["value"]
    return [float(x) for x in v] if isinstance(v, list) else [float(x["value"]) for x in v.values()]


def _matrix(text: str) -> np.ndarray:
    """A matrix as the README prints it: '[a b c; d e f; ...]' of plain numbers."""
    return np.array([[float(x) for x in row.split()] for row in text.strip("[]").split(";")])


def _h(R) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = R
    return T


def _quat_of_rz(deg) -> list[float]:
    return [math.cos(D(deg) / 2), 0.0, 0.0, math.sin(D(deg) / 2)]


def _expectations(path: Path) -> dict[str, str]:
    """The `# expect: example-2.2.a = incorrect (...)` lines of an answers/samples file."""
    lines = re.findall(r"^# expect: (\S+) = (\w+)", path.read_text(encoding="utf-8"), re.M)
    return dict(lines)


def _check_puma_round_trip(out, tmp):
    # the README's point: ik recovers the configuration fk was given
    assert any(_same_angles(_joints(s), [10, 20, 30, 40, 50, 60], 1e-6) for s in out["value"])


def _check_gimbal_to_quat(out, tmp):
    # R(z, 90°): q = cos 45° + k sin 45° (2.182), up to the sign of q
    q = np.asarray(out["value"])
    assert _close(q, _quat_of_rz(90)) or _close(-q, _quat_of_rz(90))


def _check_point_w(out, tmp):
    assert _close(out["value"], [12, 18, 21, 3])           # (2.6): (w·p, w)


def _check_trans(out, tmp):
    assert _close(np.asarray(out["value"])[:, 3], [5, 7, 4, 1])
    assert _close(out["value"], trans(5, 7, 4))


def _check_delta_apply(out, tmp):
    # Examples 3.7-3.8: dT = Δ·T with Δ of (3.56) written out here, T_new = T + dT
    T = trans(6, 4, 8)
    D = np.array([[0, 0, 0, 0], [0, 0, -0.02, 0.08], [0, 0.02, 0, 0.04], [0, 0, 0, 0]])
    assert _close(out["value"]["dT"]["value"], D @ T)
    assert _close(out["value"]["T_new"]["value"], T + D @ T)


def _check_rot_111(out, tmp):
    # the book's cyclic permutation: 120° about (1, 1, 1) takes x to y, y to z, z to x
    R = np.asarray(out["value"])
    assert _close(R @ [1, 0, 0], [0, 1, 0], 1e-12) and _close(R @ [0, 1, 0], [0, 0, 1], 1e-12)


def _check_chain_apply(out, tmp):
    T = trans(4, -3, 7) @ _h(Ry(D(90))) @ _h(Rz(D(90)))     # fixed-frame steps pre-multiply
    assert _close(out["value"], (T @ [7, 3, 2, 1])[:3], 1e-12)


def _check_apply(out, tmp):
    assert _close(out["value"], Ry(D(90)) @ [3, 1, 5], 1e-12)           # (5, 1, −3)


def _check_inverse(out, tmp):
    T = _matrix("[1 0 0 4; 0 0.707 -0.707 5; 0 0.707 0.707 7; 0 0 0 1]")
    R, p = T[:3, :3], T[:3, 3]
    want = np.eye(4)
    want[:3, :3], want[:3, 3] = R.T, -R.T @ p                          # [Rᵀ, −Rᵀp] of the book
    assert _close(out["value"], want, 1e-12)


def _check_axis_angle(out, tmp):
    R = _matrix("[0.36 0.48 -0.8; -0.8 0.6 0; 0.48 0.64 0.6]")
    first = out["value"][0]["value"]
    assert math.isclose(math.cos(D(first["angle"])), (np.trace(R) - 1) / 2, abs_tol=1e-12)   # 7/25
    k = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    assert _close(first["axis"], k / np.linalg.norm(k), 1e-12)         # (1/3, −2/3, −2/3)


def _check_frame_check(out, tmp):
    R = _matrix("[0 0 -1 5; 1 0 0 3; 0 -1 0 6; 0 0 0 1]")[:3, :3]
    assert out["meta"]["valid"] is True
    assert math.isclose(out["value"]["det"]["value"], np.linalg.det(R), abs_tol=1e-12)


def _check_frame_complete(out, tmp):
    assert len(out["value"]) == 2
    for s in out["value"]:
        T = np.asarray(s["value"])
        R = T[:3, :3]
        assert _close(R.T @ R, np.eye(3), 1e-12) and math.isclose(np.linalg.det(R), 1, abs_tol=1e-12)
        assert _close(T[:3, 3], [7, 4, 9]) and T[0, 1] == 0 and T[1, 0] == 0.5 and T[2, 1] == 1


def _check_coords_cartesian(out, tmp):
    assert _close(out["value"], trans(4, 8, 5))                         # (2.97)


def _check_cylindrical_inverse(out, tmp):
    v = out["value"][0]["value"]
    assert math.isclose(v["r"]["value"], math.hypot(4, 8), rel_tol=1e-12)
    assert math.isclose(v["alpha"]["value"], math.degrees(math.atan2(8, 4)), rel_tol=1e-12)
    assert math.isclose(v["l"]["value"], 5)


def _check_spherical_inverse(out, tmp):
    v = out["value"][0]["value"]
    assert math.isclose(v["r"]["value"], math.sqrt(16 + 64 + 25), rel_tol=1e-12)
    assert math.isclose(v["beta"]["value"], math.degrees(math.atan2(math.hypot(4, 8), 5)), rel_tol=1e-12)
    assert math.isclose(v["gamma"]["value"], math.degrees(math.atan2(8, 4)), rel_tol=1e-12)


def _check_anthropomorphic(out, tmp):
    # the D-H rows of the example's title: (θ1, d1, 0, 90°), (θ2, 0, a2, 0), (θ3, 0, a3, 0)
    assert _close(out["value"], _dh([(0, 0, 90), (0, 2, 0), (0, 1.5, 0)], [30, 45, -60]), 1e-12)


def _check_pose_decompose(out, tmp):
    v = out["value"][0]["value"]
    assert math.isclose(v["r"]["value"], math.hypot(4.24, 2.65), rel_tol=1e-12)
    assert math.isclose(v["alpha"]["value"], math.degrees(math.atan2(2.65, 4.24)), rel_tol=1e-12)
    assert math.isclose(v["l"]["value"], 6)


def _reproduces(out, text, product, tol):
    R = _matrix(text)[:3, :3]
    assert len(out["value"]) == 2
    for s in out["value"]:
        assert _close(product(*(D(x) for x in s["value"])), R, tol), s


def _check_euler(out, tmp):
    _reproduces(out, "[-0.1268 -0.78 0.6124; 0.9268 0.1268 0.3535; -0.3535 0.6124 0.7071]",
                lambda f, t, p: Rz(f) @ Ry(t) @ Rz(p), 1e-3)           # printed to 4 decimals


def _check_rpy(out, tmp):
    _reproduces(out, "[-0.1268 -0.78 0.6124 4; 0.9268 0.1268 0.3535 8; -0.3535 0.6124 0.7071 5; 0 0 0 1]",
                lambda f, t, e: Rz(f) @ Ry(t) @ Rx(e), 1e-3)


def _check_angles_zxy(out, tmp):
    _reproduces(out, "[0.233 0.255 0.939; 0.113 0.951 -0.287; -0.966 0.173 0.192]",
                lambda a, b, c: Rz(a) @ Rx(b) @ Ry(c), 2e-3)           # printed to 3 decimals


def _check_convert_euler(out, tmp):
    assert _close(out["value"], Rz(D(30)) @ Ry(D(45)) @ Rz(D(60)), 1e-12)


def _check_quat_mul(out, tmp):
    assert _close(out["value"], [0, 0, 0, 1])                          # i·j = k


def _check_quat_inv(out, tmp):
    assert _close(out["value"], [0.5, -0.5, 0, 0], 1e-12)             # q*/‖q‖² (2.149)


def _check_quat_rotate(out, tmp):
    assert _close(out["value"], Rz(D(90)) @ [1, 0, 0], 1e-7)          # q of R(z, 90°) to 8 digits


def _check_quat_from_matrix(out, tmp):
    assert _close(out["value"], _quat_of_rz(90), 1e-12)                # w ≥ 0 chosen


def _check_quat_from_axis_angle(out, tmp):
    assert _close(out["value"], _quat_of_rz(90), 1e-12)


def _check_quat_to_euler(out, tmp):
    # 0.9239 + 0.3827j is R(y, θ) with θ = 2·atan2(0.3827, 0.9239) ≈ 45°
    th = math.degrees(2 * math.atan2(0.3827, 0.9239))
    assert _same_angles(out["value"][0]["value"], [0, th, 0], 1e-9)


def _check_robots_stanford(out, tmp):
    rows = robot_rows(ROBOTS / "stanford.toml")
    assert [r["type"] for r in out["value"]] == [r[0] for r in rows] == list("RRPRRR")
    assert _close([r["alpha"] for r in out["value"]], [math.degrees(r[4]) for r in rows])


def _check_dh_symbolic(out, tmp):
    # (2.189) with d = 0, α = −90°: Cα = 0, Sα = −1
    assert out["value"][0] == ["C2", "0", "-S2", "L2C2"] and out["value"][2] == ["0", "-1", "0", "0"]


def _check_fk_rrr(out, tmp):
    assert _close(out["value"], _fk("rrr", [30, 45, 60]), 1e-12)


def _check_fk_stanford_symbolic(out, tmp):
    # A1 of (2.189) with d = a = 0, α = −90°
    assert out["value"]["A1"]["value"] == [["C1", "0", "-S1", "0"], ["S1", "0", "C1", "0"],
                                           ["0", "-1", "0", "0"], ["0", "0", "0", "1"]]


def _check_fk_inline_dh(out, tmp):
    assert _close(out["value"], _dh([(0, 0, -90), (0, 1, -90), (0, 0, 0)], [30, 45, 60]), 1e-12)


def _check_fk_batch(out, tmp):
    with (ROOT / "tests/data/stanford-configs.csv").open(encoding="utf-8") as fh:
        configs = [[float(x) for x in row] for row in list(csv.reader(fh))[1:] if row]     # after the header
    assert len(out) == len(configs) > 0
    for line, q in zip(out, configs):
        assert _close(line["q"], q) and _close(line["T"], _fk("stanford", q), 1e-12)


def _check_ik_stanford(out, tmp):
    target = _matrix("[0 0 1 0.5; 0 -1 0 0.4; 1 0 0 0.3; 0 0 0 1]")
    assert out["value"]
    for s in out["value"]:
        assert _close(_fk("stanford", _joints(s)), target, 1e-9), s["title"]


def _check_ik_planar_2r(out, tmp):
    assert len(out["value"]) == 2
    for s in out["value"]:
        assert _close(_fk("planar-2r", _joints(s))[:2, 3], [1.2, 0.5], 1e-9)


def _check_ik_rrr_numeric(out, tmp):
    target = _matrix("[0.5 -0.866 0 0.6; 0.866 0.5 0 0.8; 0 0 1 0; 0 0 0 1]")
    for s in out["value"]:
        assert _close(_fk("rrr", _joints(s)), target, 1e-3)           # the target's entries are rounded


def _check_ik_inline_dh(out, tmp):
    assert len(out["value"]) == 2
    for s in out["value"]:
        assert _close(_dh([(0, 1, 0), (0, 1, 0)], _joints(s))[:2, 3], [1.2, 0.5], 1e-9)


def _check_exercise_list(out, tmp):
    ids = [e["id"] for e in out["value"]]
    assert "ex-2.4" in ids and all(re.fullmatch(r"(ex|example)-2\.\d+", i) for i in ids), ids


def _check_exercise_show_mk(out, tmp):
    assert out["value"]["statement"].startswith("Задача 2.4")
    given = out["value"]["given"]["value"]["T"]
    assert _close(_matrix(given)[:, 3], [4, 6, 9, 1])                  # the position of exercise 2.4


def _check_exercise_template(out, tmp):
    answers = tomllib.loads(out["value"])["answers"]
    assert set(answers) == {"ex-2.4", "example-2.17"} and set(answers["ex-2.4"]) == {"a", "b"}


def _check_sample(out, tmp):
    got = {f"{p['exercise']}.{p['part']}": p["status"] for p in out["value"]}
    want = _expectations(SAMPLES / "02-transposed-and-units.toml")
    assert want and {k: got.get(k) for k in want} == want


def _check_grade(out, tmp):
    files = sorted(p for p in SAMPLES.iterdir() if p.suffix in (".toml", ".json"))
    rows = list(csv.DictReader((tmp / "gradebook.csv").open(encoding="utf-8")))
    assert len(rows) == len(files) and len(list((tmp / "reports").iterdir())) == len(files)
    by_file = {Path(r["file"]).name: r for r in rows}
    for f in files:                       # each sample's own `# expect:` lines, as scores
        for part, status in _expectations(f).items():
            if status in ("correct", "incorrect", "invalid", "missing") and part in by_file[f.name]:
                assert by_file[f.name][part] == ("1" if status == "correct" else "0"), (f.name, part)


def _check_key(out, tmp):
    written = (tmp / "key.toml").read_text(encoding="utf-8")
    assert not key_differences(written, (ROOT / "answers" / "key.toml").read_text(encoding="utf-8"))


def _check_jacobian_tool(out, tmp):
    # Paul's ᵀ⁶J = blockdiag(Rᵀ, Rᵀ)·J0 (3.111); its first column on the digest's 6R test (ch3.md §7)
    assert _close(np.asarray(out["value"])[:, 0], [0.606578, -1.050624, -1.445783, 0.91938, 0.377203, 0.111619], 1e-6)
    assert abs(out["meta"]["det"] + 0.743465) < 1e-6


def _check_jacobian_symbolic(out, tmp):
    # Example 3.14 / 3.17: J_v of the planar 2R, det = l1 l2 S2
    assert out["value"] == [["-l1S1 - l2S12", "-l2S12"], ["l1C1 + l2C12", "l2C12"]]
    assert out["meta"]["det"] == "l1l2S2"


def _check_jacobian_of(out, tmp):
    # Example 3.1 (3.10): the same J by differentiating the typed mapping
    assert out["value"] == [["-l1S1 - l2S12", "-l2S12"], ["l1C1 + l2C12", "l2C12"]]


def _check_velocity_spherical(out, tmp):
    # example 3.13: p = r·(SβCγ, SβSγ, Cβ), differentiated by hand, at r = 0.25, β = 45°, γ = 60°
    r, b, g, rd, bd, gd = 0.25, D(45), D(60), 0.05, 0.02, 0.06
    v = [rd * math.sin(b) * math.cos(g) + r * math.cos(b) * math.cos(g) * bd - r * math.sin(b) * math.sin(g) * gd,
         rd * math.sin(b) * math.sin(g) + r * math.cos(b) * math.sin(g) * bd + r * math.sin(b) * math.cos(g) * gd,
         rd * math.cos(b) - r * math.sin(b) * bd]
    assert _close(out["value"][:3], v, 1e-12)


def _check_joint_rates_2r(out, tmp):
    # exercise 3.6: the rates 1 rad/s and 3 rad/s give v = (−0.332732, 0.692329); back again
    assert _close(out["value"], [1, 3], 1e-5)


def _check_diff_motion(out, tmp):
    # Example 3.15 (3.118): D = J·D_q straight into Δ (3.56), T_new = T + Δ·T, written out here
    T = trans(2, 4, 5) @ rotz(math.pi / 2)
    D = np.array([[0, 0, -0.08, 0.24], [0, 0, -0.11, -0.1], [0.08, 0.11, 0, -0.16], [0, 0, 0, 0]])
    assert _close(out["value"]["T_new"]["value"], T + D @ T)
    assert _close(np.asarray(out["value"]["T_new"]["value"])[:3, 3], [1.84, 3.35, 5.44])


def _check_singularities_stanford(out, tmp):
    # the Stanford arm: det J = S2·S5·d3² (block triangular), every family of rank 5
    assert out["meta"]["det"] == "S2S5d3²" and out["meta"]["block_triangular"]
    assert {r["factor"]: r["values"] for r in out["value"]} == {"S2": [0, 180], "S5": [0, 180], "d3²": [0]}
    assert {r["rank"] for r in out["value"]} == {5}


def _check_statics_411(out, tmp):
    # Example 4.11: τ_i = 10·J_3i + 20·J_6i (rows 3 and 6 of the printed J), not the book's J·F
    assert _close(out["value"], [10 * a + 20 * b for a, b in zip([0, -25, 0, 0, 0, 0], [1, 0, 0, 0, -1, 0])])
    assert out["labels"][2] == "F3"


def _check_statics_inverse_48(out, tmp):
    # exercise 4.8 backwards: the rounded torques hold (10, −2) to their rounding
    assert _close(out["value"], [10, -2], 1e-3) and out["meta"]["method"] == "least_squares"


def _check_wrench_49b(out, tmp):
    # the second Example 4.9: n = (0,1,0), o = (1,0,0), a = (0,0,1), p = (2,4,7); f = (15,0,0), m = (0,140,0)
    f, p, m = np.array([15, 0, 0]), np.array([2, 4, 7]), np.array([0, 140, 0])
    R = np.array([[0, 1, 0], [1, 0, 0], [0, 0, 1]])
    assert _close(out["value"], list(R.T @ f) + list(R.T @ (np.cross(f, p) + m)))
    assert _close(out["steps"][1]["value"], [0, 35, 60])


def _tau_2r(q, dq, ddq, m1=1.0, m2=1.0, l1=1.0, l2=1.0, g=9.81):
    """Example 4.4 (4.59)/(4.60): uniform rods, written out by hand (route A)."""
    c1, c2, c12, s2 = math.cos(q[0]), math.cos(q[1]), math.cos(q[0] + q[1]), math.sin(q[1])
    M = np.array([[m1 * l1**2 / 3 + m2 * (l1**2 + l2**2 / 3 + l1 * l2 * c2), m2 * (l2**2 / 3 + l1 * l2 * c2 / 2)],
                  [m2 * (l2**2 / 3 + l1 * l2 * c2 / 2), m2 * l2**2 / 3]])
    h = m2 * l1 * l2 * s2
    V = np.array([-h * dq[0] * dq[1] - h / 2 * dq[1] ** 2, h / 2 * dq[0] ** 2])
    G = np.array([(m1 / 2 + m2) * g * l1 * c1 + m2 * g * l2 * c12 / 2, m2 * g * l2 * c12 / 2])
    return M, V, G


def _check_dynamics_symbolic(out, tmp):
    # example 4.7 at l1 = l2 = l is example 4.4: D11 = (m1/3 + 4m2/3 + m2C2)l² once l1 = l2
    import sympy

    rows = {r["term"]: r["sympy"] for r in out["value"]}
    l, m1, m2, q2 = sympy.symbols("l m1 m2 θ2")
    D11 = sympy.sympify(rows["D11"]).subs({"l1": l, "l2": l})
    assert sympy.simplify(D11 - (m1 * l**2 / 3 + 4 * m2 * l**2 / 3 + m2 * l**2 * sympy.cos(q2))) == 0
    assert rows["D111"] == "0" and rows["D222"] == "0"


def _check_dynamics_at(out, tmp):
    q, dq, ddq = [D(30), D(45)], [D(10), 0.0], [0.0, 0.0]
    M, V, G = _tau_2r(q, dq, ddq)
    assert _close(out["value"], M @ ddq + V + G, 1e-12)
    assert _close(out["meta"]["M"], M, 1e-12) and _close(out["meta"]["G"], G, 1e-12)


def _check_dynamics_forward(out, tmp):
    M, V, G = _tau_2r([D(30), D(45)], [0.0, 0.0], [0.0, 0.0])
    assert _close(out["meta"]["ddq_si"], np.linalg.solve(M, -G), 1e-10)


def _check_dynamics_check(out, tmp):
    assert all(out["meta"]["passed"].values()) and out["meta"]["route_difference"] < 1e-9


def _check_simulate(out, tmp):
    # the free 2R arm from rest at q = 0: it falls (θ1 goes negative) and keeps its energy
    assert out["meta"]["relative_drift"] < 1e-5
    assert out["value"][0]["E"] == 0 and out["value"][-1]["q1"] < 0


def _check_delta_relative(out, tmp):
    # Example 3.9: ᵀΔ = T⁻¹·Δ·T with Δ of (3.56) written out here and numpy's inverse
    T = trans(6, 4, 8)
    D = np.array([[0, 0, 0, 0], [0, 0, -0.02, 0.08], [0, 0.02, 0, 0.04], [0, 0, 0, 0]])
    assert _close(out["value"]["T_Delta"]["value"], np.linalg.inv(T) @ D @ T)
    assert _close(out["value"]["T_d"]["value"], [0, -0.08, 0.12])
    assert _close(out["value"]["T_delta"]["value"], [0.02, 0, 0])


def _check_delta_from_misprint(out, tmp):
    # exercise 3.2: the printed dn_z = −0.00515 makes Δ = dT·T⁻¹ non-skew; d, δ are Example 3.6's
    assert _close(out["value"]["d"]["value"], [0.02, 0.06, 0.04], 1e-4)
    assert _close(out["value"]["delta"]["value"], [0.01, 0.05, 0.03], 1e-4)
    assert out["value"]["skew_residual"]["value"] > 5e-3
    assert any("dn_z" in n and "0.00515" in n for n in out["notes"])


def _check_jacobian_analytic(out, tmp):
    # J_A (3.37): the derivative of (p, ZYZ angles of FK) by central differences, angles from the
    # matrix by atan2 as (2.112) on the θ > 0 branch the command reports
    from robocalc.robots import load_robot

    robot = load_robot("stanford")
    q0 = np.array([D(30), D(30), 0.5, D(10), D(60), D(20)])

    def pose(q):
        T = robot.fk(q)
        n, o, a = T[:3, 0], T[:3, 1], T[:3, 2]
        ang = [math.atan2(a[1], a[0]), math.atan2(math.hypot(a[0], a[1]), a[2]), math.atan2(o[2], -n[2])]
        return np.r_[T[:3, 3], ang]

    h = 1e-6
    fd = np.column_stack([(pose(q0 + h * e) - pose(q0 - h * e)) / (2 * h) for e in np.eye(6)])
    assert _close(out["value"], fd, 1e-6)
    assert _close(out["meta"]["analytic"]["angles"], np.degrees(pose(q0)[3:]), 1e-9)
def _check_lagrange_bounds(out, tmp):
    # Example 4.8 done right: μ = (tr0 ∓ √(tr0² − 4det0))/2 of M(θ2 = 0), evaluated here at m = l = 1
    # (3 ∓ 2√2, not the book's 1 and 5); k_c1 = 4m2l1l2 (4.156)
    from reference import equivalent

    b = out["meta"]["bounds"]
    tr0, det0 = "m1*l1^2 + m2*(l1 + l2)^2 + m2*l2^2", "m1*m2*l1^2*l2^2"
    assert equivalent(b["mu1"], f"({tr0} - sqrt(({tr0})^2 - 4*{det0}))/2")
    assert equivalent(b["mu2"], f"({tr0} + sqrt(({tr0})^2 - 4*{det0}))/2")
    assert b["at_min"] == {"theta2": 0.0} and equivalent(b["kc1"], "4*m2*l1*l2")



def _check_lagrange_robot(out, tmp):
    # K of the file's uniform rods through the frames is example 4.4's: M11 = m1l1²/3 + m2(l1² + l2²/3
    # + l1l2C2), M12 = m2(l2²/3 + l1l2C2/2), M22 = m2l2²/3; G2 = m2gl2C12/2
    from reference import equivalent

    m = out["meta"]
    M = [["m1*l1^2/3 + m2*(l1^2 + l2^2/3 + l1*l2*cos(q2))", "m2*(l2^2/3 + l1*l2*cos(q2)/2)"],
         ["m2*(l2^2/3 + l1*l2*cos(q2)/2)", "m2*l2^2/3"]]
    assert all(equivalent(m["M"][i][j], M[i][j]) for i in range(2) for j in range(2))
    assert equivalent(m["G"][1], "m2*g*l2*cos(q1 + q2)/2")
    assert equivalent(m["K"], f"(({M[0][0]})*dq1^2 + 2*({M[0][1]})*dq1*dq2 + ({M[1][1]})*dq2^2)/2")

def _check_traj_linear(out, tmp):
    # example 5.1: q = 3t + 15, so q(2), q(4), q(6), q(8) = 21, 27, 33, 39 and q̇ = 3
    s = out["value"]["samples"]
    assert s["t"] == [2, 4, 6, 8]
    assert np.allclose(s["q"]["q"], [15 + 3 * t for t in s["t"]]) and np.allclose(s["q"]["dq"], 3)


def _check_workspace_annulus(out, tmp):
    # §1.12: a 2-link arm without limits reaches exactly |l1 − l2| ≤ r ≤ l1 + l2 (here [2, 4]); the
    # grid of 21 values a joint holds θ2 = 0 and ±180°, so the sampled figures meet the bounds
    v = out["value"]
    assert v["annulus"] == [2, 4] and v["planar"]
    assert np.allclose(v["reach"]["axis"], [2, 4], atol=1e-12) and v["reach"]["z"] == [0, 0]


def _check_workspace_puma_plot(out, tmp):
    # the tip (wrist centre) of the Puma stays within d3 ≤ r and |tip − shoulder| ≤ √(d3² + (a2 + √(a3² + d4²))²)
    import struct

    d1, a2, d3, a3, d4 = 0.67183, 0.4318, 0.15005, 0.0203, 0.4318
    reach = math.hypot(d3, a2 + math.hypot(a3, d4))
    v = out["value"]
    assert v["reach"]["axis"][0] >= d3 - 1e-9 and v["reach"]["axis"][1] <= reach + 1e-9
    assert v["reach"]["z"][1] <= d1 + reach + 1e-9 and v["samples"] == 20000
    data = (tmp / "ws.png").read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and struct.unpack(">II", data[16:24]) == (1300, 460)
def _check_traj_line(out, tmp):
    # example 5.7, table 5.2 corrected: both elbow branches, θ at x = 0 (row 6) and FK on the line
    first, second = out["value"]
    cols = first["value"]["columns"]
    row6 = [b["value"]["rows"][5] for b in (first, second)]
    assert np.allclose([r[cols.index("θ1")] for r in row6], [43.08, 136.92], atol=0.011)
    assert np.allclose([r[cols.index("θ2")] for r in row6], [93.84, -93.84], atol=0.011)
    assert max(first["value"]["max_deviation"], second["value"]["max_deviation"]) < 1e-12


def _check_traj_taylor(out, tmp):
    # ch5.md §3.8: ε = 0.01 m needs 16 segments; first level 0.566 m, second 0.220 m
    v = out["value"]
    assert v["segments"] == 16 and not v["depth_limit_reached"]
    assert np.allclose(v["levels"][:2], [0.5658, 0.2201], atol=6e-4)
def _check_traj_lspb(out, tmp):
    # example 5.6: t_b = (q_i − q_f + ωt_f)/ω = (10 − 60 + 60)/10 = 1, a = ω/t_b, q_A = q_i + ωt_b/2,
    # q_B = q_f − ωt_b/2; the right blend's q̇ = (ω/t_b)(t_f − t) (not the printed 10(5 − t))
    m = out["meta"]["lspb"]
    assert m["tb"] == [1] and m["acc"] == [10] and m["qA"] == [15] and m["qB"] == [55]
    right = out["steps"][-1]["value"]
    assert right["q̇"].startswith("10(6 - t)")
    s = out["value"]["samples"]
    assert np.isclose(s["q"]["q"][-1], 60) and np.allclose([s["q"]["dq"][0], s["q"]["dq"][-1]], 0)


def _check_traj_lspb_via(out, tmp):
    # Craig §7.3: the first blend t_1 = t_d − √(t_d² − 2Δ/θ̈) from rest, θ̇_12 = Δ/(t_d − t_1/2)
    m = out["meta"]["lspb_via"]
    t1 = 2 - math.sqrt(4 - 2 * 25 / 80)
    assert np.isclose(m["blend_times"][0], t1) and np.isclose(m["velocities"][0], 25 / (2 - t1 / 2))
    assert np.isclose(m["velocities"][1], (25 - 35) / 2)              # an inner segment: Δ/t_d


def _check_traj_sync(out, tmp):
    # §5.4: |Δα| = 20, |Δβ| = 50 at 10°/s: 2 s and 5 s; normalised T = 5, α at 20/5 = 4, β at 10
    m = out["meta"]["sync"]
    assert m["unnormalised"]["durations"] == [2, 5] and m["normalised"] == {"T": 5, "speeds": [4, 10]}
def _check_traj_poly(out, tmp):
    # exercise 5.1: five conditions, degree 4, q = 4t³ − 3t⁴; the rank test fails up to degree 3
    seg = out["value"]["joints"][0]["segments"][0]
    assert seg["degree"] == 4 and np.allclose(seg["coeffs"], [0, 0, 0, 4, -3])
    assert [t["consistent"] for t in out["meta"]["tries"]] == [False] * 4 + [True]


def _check_traj_poly_degree(out, tmp):
    # exercise 5.2: a quadratic cannot meet the four conditions (rank 3, augmented 4); the cubic can
    m = out["meta"]
    assert m["possible"] is False and (m["rank"], m["rank_aug"]) == (3, 4) and m["minimum"] == 3
    assert np.allclose(m["minimum_coeffs"], [1, 1, -3, 4 / 3])


def _check_traj_cubic_58(out, tmp):
    # exercise 5.8: the ends are met (q, q̇ at t = 2 and 3), and the global form is the digest's
    seg = out["value"]["joints"][0]["segments"][0]
    assert np.allclose(seg["coeffs_global"], [1530, -1940, 810, -110])
    c = seg["coeffs_global"]
    q = lambda t: sum(a * t ** i for i, a in enumerate(c))
    dq = lambda t: sum(i * a * t ** (i - 1) for i, a in enumerate(c) if i)
    assert np.allclose([q(2), q(3), dq(2), dq(3)], [10, 30, -20, -50])


def _check_traj_cubic_max_acc(out, tmp):
    # exercise 5.6: t_f = √(6·90/100); at that duration max |q̈| = 6Δ/t_f² is the bound itself
    assert np.isclose(out["meta"]["duration"], math.sqrt(5.4))
    assert np.isclose(abs(out["value"]["joints"][0]["extremes"]["ddq"][0][1]), 100)


def _check_traj_quintic_55(out, tmp):
    # exercise 5.5: (5.26) exactly, and the end conditions hold in the samples
    seg = out["value"]["joints"][0]["segments"][0]
    assert seg["exact"] == ["0", "0", "5", "190/9", "-100/9", "40/27"]
    s = out["value"]["samples"]["q"]
    assert np.allclose([s["q"][0], s["q"][-1], s["ddq"][0], s["ddq"][-1]], [0, 75, 10, -10])


def _check_traj_via(out, tmp):
    # example 5.3: the second leg is 75 + 10τ² − (20/9)τ³ (the book's −2.2 is rounded), q̈ jumps −10.8 → 20
    j = out["value"]["joints"][0]
    assert j["segments"][1]["exact"] == ["75", "0", "10", "-20/9"]
    (t, a, b), = j["jumps"]["ddq"]
    assert t == 5 and np.isclose(a, -10.8) and np.isclose(b, 20)


def _check_traj_323(out, tmp):
    # (5.49) with row 7 b0 + b1·τ2f + b2·τ2f² − c0 = 0: the solution meets q(4) = 10, q̇(4) = 0 and is C²
    j = out["value"]["joints"][0]
    assert out["meta"]["rank"] == 11 and out["meta"]["square"]
    last = j["segments"][2]["coeffs"]
    assert np.isclose(sum(last), 10) and np.isclose(last[1] + 2 * last[2] + 3 * last[3], 0)
    assert j["jumps"]["dq"] == [] and j["jumps"]["ddq"] == []


def _check_traj_42_symbolic(out, tmp):
    # example 5.5: b2 = −6·q2/D, D = t1² + 6t1T + 6T² with T = t2 − t1 (our digest), at t1 = 1, t2 = 2, q2 = 1: −6/13
    from robocalc import parsing

    b2 = out["value"]["b2"].replace("·", "*").replace("^", "**")
    assert np.isclose(parsing.evaluate(parsing.parse_expression(b2), {"t1": 1.0, "t2": 2.0, "q2": 1.0}), -6 / 13)


def _check_traj_min(out, tmp):
    # example 5.5: two cubics reach the least maximum degree 3; the book's 4+2 has 8 coefficients too
    assert out["meta"]["min_max_degree"] == 3 and out["meta"]["least_max_degree"] == [[3, 3]]
    assert next(r for r in out["value"] if r["split"] == "4+2")["coefficients"] == 8


README_CHECKS = {
    "robocalc workspace planar-2r --param l1=3,l2=1 --grid --samples 441": _check_workspace_annulus,
    "robocalc workspace puma560 --samples 20000 --plot /tmp/ws.png": _check_workspace_puma_plot,
    "robocalc traj via 0,5,8 30,75,105 --exact": _check_traj_via,
    "robocalc traj piecewise 3-2-3 --durations 1,2,1 --start 0,0,0 --end 10,0 --steps": _check_traj_323,
    "robocalc traj piecewise 4-2 --durations t1,t2-t1 --start 0,0,0 --end q2,0": _check_traj_42_symbolic,
    "robocalc traj piecewise min --durations t1,t2-t1 --start 0,0,0 --end q2,0": _check_traj_min,
    "robocalc traj linear 15 45 --tf 10 --at 2,4,6,8": _check_traj_linear,
    "robocalc traj line planar-2r 1.366,1.366 -1.366,1.366 --segments 10 --branch all": _check_traj_line,
    "robocalc traj taylor planar-2r 1.366,1.366 -1.366,1.366 --eps 0.01": _check_traj_taylor,
    "robocalc traj lspb 10 60 --tf 6 --omega 10 --steps": _check_traj_lspb,
    "robocalc traj lspb 10 60 --via 35,25 --durations 2,2,2 --acc 80": _check_traj_lspb_via,
    "robocalc traj sync 40,-30 60,20 --vmax 10 --names α,β": _check_traj_sync,
    "robocalc traj poly 'q(0)=0' 'q(1)=1' 'dq(0)=0' 'dq(1)=0' 'ddq(0)=0' --steps": _check_traj_poly,
    "robocalc traj poly 'q(0)=1' 'dq(0)=1' 'dq(1)=-1' 'ddq(1)=2' --degree 2": _check_traj_poly_degree,
    "robocalc traj cubic 10 30 --t0 2 --tf 3 --v0 -20 --vf -50 --time global": _check_traj_cubic_58,
    "robocalc traj cubic 0 90 --max-acc 100": _check_traj_cubic_max_acc,
    "robocalc traj quintic 0 75 --tf 3 --a0 10 --af -10 --exact": _check_traj_quintic_55,
    "robocalc lagrange --links 'R l=l1 m=m1; R l=l2 m=m2' --bounds --range q2=-90:90": _check_lagrange_bounds,
    "robocalc lagrange --robot planar-2r --steps": _check_lagrange_robot,
    "robocalc diff-motion --jacobian '[3 0 0 0 0; -2 0 1 0 0; 0 4 0 0 0; 0 1 0 1 0; -1 0 0 0 1]' "
    "--T '[0 -1 0 2; 1 0 0 4; 0 0 1 5; 0 0 0 1]' 0.08,-0.04,0.06,0.15,0 --rows dx,dy,dz,δx,δy": _check_diff_motion,
    "robocalc singularities stanford": _check_singularities_stanford,
    "robocalc statics --jacobian '[-10 0 1 0 0 0; 25 0 0 0 0 0; 0 -25 0 0 0 0; 0 0 0 1 0 1; 0 1 0 0 0 -1; "
    "1 0 0 0 -1 0]' 0,0,10,0,0,20 --types RRPRRR": _check_statics_411,
    "robocalc statics planar-3r 135,45,225 --param l1=10,l2=7,l3=4 --rows dx,dy --inverse -76.51,-19.941,-33.941":
        _check_statics_inverse_48,
    "robocalc wrench 15,0,0,0,140,0 --to '[0 1 0 2; 1 0 0 4; 0 0 1 7; 0 0 0 1]' --steps": _check_wrench_49b,
    "robocalc dynamics planar-2r": _check_dynamics_symbolic,
    "robocalc dynamics planar-2r --at '30,45;10,0;0,0'": _check_dynamics_at,
    "robocalc dynamics planar-2r --at '30,45;0,0' --forward 0,0": _check_dynamics_forward,
    "robocalc dynamics puma560 --check": _check_dynamics_check,
    "robocalc simulate planar-2r --duration 1 --samples 6": _check_simulate,
    "robocalc jacobian simple-6r 20,35,-50,25,40,60 --frame tool": _check_jacobian_tool,
    "robocalc jacobian planar-2r --symbolic --rows dx,dy": _check_jacobian_symbolic,
    "robocalc jacobian --of 'l1*cos(q1) + l2*cos(q1+q2); l1*sin(q1) + l2*sin(q1+q2)' --wrt q1,q2": _check_jacobian_of,
    "robocalc fk puma560 10,20,30,40,50,60 --json | robocalc ik puma560 -": _check_puma_round_trip,
    "robocalc euler '[0 -1 0; 1 0 0; 0 0 1]' --json | robocalc convert euler quat -#1": _check_gimbal_to_quat,
    "robocalc point 4,6,7 --w 3": _check_point_w,
    "robocalc trans 5 7 4": _check_trans,
    "robocalc rot 1,1,1 120 --3x3": _check_rot_111,
    "robocalc chain 'rot(z,90)' 'rot(y,90)' 'trans(4,-3,7)' --apply 7,3,2 --steps": _check_chain_apply,
    "robocalc apply 'rot(y,90)' 3,1,5": _check_apply,
    "robocalc inverse '[1 0 0 4; 0 0.707 -0.707 5; 0 0.707 0.707 7; 0 0 0 1]' --steps": _check_inverse,
    "robocalc axis-angle '[0.36 0.48 -0.8; -0.8 0.6 0; 0.48 0.64 0.6]'": _check_axis_angle,
    "robocalc frame check '[0 0 -1 5; 1 0 0 3; 0 -1 0 6; 0 0 0 1]'": _check_frame_check,
    "robocalc frame complete '[? 0 ? 7; 1/2 ? ? 4; ? 1 0 9; 0 0 0 1]'": _check_frame_complete,
    "robocalc coords cartesian 4 8 5": _check_coords_cartesian,
    "robocalc coords cylindrical --inverse 4,8,5 --steps": _check_cylindrical_inverse,
    "robocalc coords spherical --inverse 4,8,5": _check_spherical_inverse,
    "robocalc coords anthropomorphic 30 45 -60 --a2 2 --a3 1.5": _check_anthropomorphic,
    "robocalc pose cylindrical --decompose '[0.233 0.255 0.939 4.24; 0.113 0.951 -0.287 2.65; "
    "-0.966 0.173 0.192 6; 0 0 0 1]' --seq zxy": _check_pose_decompose,
    "robocalc euler '[-0.1268 -0.78 0.6124; 0.9268 0.1268 0.3535; -0.3535 0.6124 0.7071]' --steps": _check_euler,
    "robocalc rpy '[-0.1268 -0.78 0.6124 4; 0.9268 0.1268 0.3535 8; -0.3535 0.6124 0.7071 5; 0 0 0 1]'":
        _check_rpy,
    "robocalc angles '[0.233 0.255 0.939; 0.113 0.951 -0.287; -0.966 0.173 0.192]' --seq zxy": _check_angles_zxy,
    "robocalc convert euler matrix 30,45,60": _check_convert_euler,
    "robocalc quat mul 0,1,0,0 0,0,1,0": _check_quat_mul,
    "robocalc quat inv 1,1,0,0": _check_quat_inv,
    "robocalc quat rotate 0.70710678,0,0,0.70710678 1,0,0": _check_quat_rotate,
    "robocalc quat from-matrix '[0 -1 0; 1 0 0; 0 0 1]'": _check_quat_from_matrix,
    "robocalc quat from-axis-angle z 90": _check_quat_from_axis_angle,
    "robocalc quat to-euler 0.9239,0,0.3827,0 --seq zyx": _check_quat_to_euler,
    "robocalc robots stanford": _check_robots_stanford,
    "robocalc dh θ2 0 L2 -90": _check_dh_symbolic,
    "robocalc fk rrr 30,45,60 --steps": _check_fk_rrr,
    "robocalc fk stanford --symbolic": _check_fk_stanford_symbolic,
    "robocalc fk --dh 'θ1* 0 0 -90; θ2* 0 L2 -90; θ3* 0 0 0' 30,45,60 --param L2=1": _check_fk_inline_dh,
    "robocalc fk stanford --batch @tests/data/stanford-configs.csv": _check_fk_batch,
    "robocalc ik stanford '[0 0 1 0.5; 0 -1 0 0.4; 1 0 0 0.3; 0 0 0 1]'": _check_ik_stanford,
    "robocalc ik planar-2r --xy 1.2,0.5": _check_ik_planar_2r,
    "robocalc ik rrr '[0.5 -0.866 0 0.6; 0.866 0.5 0 0.8; 0 0 1 0; 0 0 0 1]' --method numeric":
        _check_ik_rrr_numeric,
    "robocalc ik --dh 'θ1* 0 1 0; θ2* 0 1 0' --xy 1.2,0.5": _check_ik_inline_dh,
    "robocalc delta 0,0.08,0.04 0.02,0,0 --apply '[1 0 0 6; 0 1 0 4; 0 0 1 8; 0 0 0 1]'": _check_delta_apply,
    "robocalc delta 0,0.08,0.04 0.02,0,0 --relative-to '[1 0 0 6; 0 1 0 4; 0 0 1 8; 0 0 0 1]'": _check_delta_relative,
    "robocalc delta --from '[0 -1 0 0; 0.515 0 0.857 5; -0.857 0 0.515 3; 0 0 0 1]' --dT '[-0.0583 0 0.00004 0.02; "
    "0.00857 -0.03 -0.00515 0.03; -0.00515 0.05 0.00857 0.09; 0 0 0 0]'": _check_delta_from_misprint,
    "robocalc jacobian stanford 30,30,0.5,10,60,20 --analytic zyz": _check_jacobian_analytic,
    "robocalc velocity spherical 60,45,0.25 0.06rad,0.02rad,0.05": _check_velocity_spherical,
    "robocalc joint-rates planar-2r 167.028deg,-156.44deg -0.332732,0.692329 --param l1=0.5,l2=0.3 --rad":
        _check_joint_rates_2r,
    "robocalc exercise list --chapter 2": _check_exercise_list,
    "robocalc exercise show 2.4 --lang mk": _check_exercise_show_mk,
    "robocalc exercise template 2.4 example-2.17": _check_exercise_template,
    "robocalc check answers/samples/02-transposed-and-units.toml": _check_sample,
    "robocalc grade answers/samples --out /tmp/gradebook.csv --reports /tmp/reports": _check_grade,
    "robocalc key --out /tmp/key.toml": _check_key,
}

# README examples whose value is checked by the snapshot only, each with the reason
SNAPSHOT_ONLY: dict[str, str] = {}

README = [c for d, c in CASES if d == "README.md"]


@pytest.mark.parametrize("line", list(README_CHECKS), ids=[c[9:40] for c in README_CHECKS])
def test_readme_example_has_the_right_value(cli, tmp_path, line):
    r = _run_pipeline(cli, _with_json(line), tmp_path)
    assert r.code in EXPECTED.get(line.split(" | ")[-1].split()[1], (0,)), (line, r.err)
    README_CHECKS[line](_parsed(r.out), tmp_path)


def test_every_readme_example_has_a_value_check_or_a_reason():
    unchecked = [c for c in README if c not in README_CHECKS and c not in SNAPSHOT_ONLY]
    assert not unchecked, f"add a check to README_CHECKS or a reason to SNAPSHOT_ONLY: {unchecked}"
    stale = [c for c in [*README_CHECKS, *SNAPSHOT_ONLY] if c not in README]
    assert not stale, f"no longer in README.md: {stale}"
    assert not set(README_CHECKS) & set(SNAPSHOT_ONLY)
    assert all(reason.strip() for reason in SNAPSHOT_ONLY.values())
