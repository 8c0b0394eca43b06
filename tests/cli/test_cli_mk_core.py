"""The core's labels, families, notes and errors as notes, rendered in en and mk (issue 7 item 2).

tests/data/cli_mk_core.json holds, for a sample of command lines covering every label family of
core/euler, axis_angle, quaternion, coordinates, pose and frames (and the CLI messages of
rotation, quaternion, coords, frame, transform, read, output, exercise), the output main printed
before the change: English (which must stay byte-identical), Macedonian as main printed it, and
where main left English under --lang mk, the Macedonian printed now.
"""

from __future__ import annotations

import ast
import json
import math
import re
import shlex
from pathlib import Path

import numpy as np
import pytest

from reference import same_output

from robocalc import messages
from robocalc.core.notes import Note

DATA = json.loads((Path(__file__).resolve().parents[1] / "data" / "cli_mk_core.json").read_text(encoding="utf-8"))
ROWS = DATA["rows"]
PKG = Path(__file__).resolve().parents[2] / "robocalc"


def _cyrillic(text: str) -> list[str]:
    return re.findall(r"[\u0400-\u04ff]+", text)


@pytest.mark.parametrize("row", ROWS, ids=[r["line"][:50] for r in ROWS])
def test_outputs_in_both_languages(cli, row):
    argv = shlex.split(row["line"])
    # numbers by value: full-precision JSON (6.123233995736766e-17) differs in the last bits by CPU
    r = cli(argv + ["--lang", "en"])
    assert r.code == row["code"]
    assert all(same_output(g, w) for g, w in zip([r.out, r.err], row["en"])), "English changed"
    r = cli(argv + ["--lang", "mk"])
    assert r.code == row["code"]
    assert all(same_output(g, w) for g, w in zip([r.out, r.err], row.get("mk_now", row["mk_main"])))
    lost = [w for w in _cyrillic("".join(row["mk_main"])) if w not in _cyrillic(r.out + r.err)]
    assert not lost, lost                                                # nothing Macedonian went back


def test_what_changed_was_english_under_mk():
    """Each Macedonian change replaces English that main printed under --lang mk."""
    for row in ROWS:
        if "mk_now" not in row:
            continue
        old = "".join(row["mk_main"]).splitlines()
        new = "".join(row["mk_now"]).splitlines()
        assert len(old) == len(new), row["line"]
        changed = [(a, b) for a, b in zip(old, new) if a != b]
        assert changed, row["line"]
        for a, b in changed:
            a_en = re.findall(r"\b[a-z]{2,}\b", a)
            b_en = re.findall(r"\b[a-z]{2,}\b", b)
            assert len(b_en) < len(a_en) and len(_cyrillic(b)) > len(_cyrillic(a)), (row["line"], a, b)


def test_the_samples_cover_every_label_family():
    mk = " ".join("".join(r.get("mk_now", r["mk_main"])) for r in ROWS)
    en = " ".join("".join(r["en"]) for r in ROWS)
    for piece in [
        # euler.py: branches and gimbal lock, proper and Tait-Bryan, moving and fixed
        "θ ∈ (0°, 180°)", "θ ∈ (−180°, 0°)", "θ2 ∈ (−90°, 90°)", "|θ2| > 90°", "|ϑ| > 90°",
        "θ = 0° (сингуларитет на координатите)", "θ = 180° (сингуларитет на координатите)",
        "ϑ = 90° (сингуларитет на координатите)", "θ2 = 90° (сингуларитет на координатите)",
        "определен е само збирот", "определен е само разликата", "ψ + φ = 0°", "η + φ = 0°",
        # axis_angle.py, quaternion.py
        "k, θ = 180°", "−k, θ = 180°", "k, θ:", "−k, −θ:", "θ = 0: единична матрица, секоја оска k ја дава",
        "θ = 0 (единична ротација): секоја оска k ја дава; прикажана е k = z",
        # coordinates.py, pose.py
        "r ≥ 0", "r < 0 (α + 180°)", "r = 0 (точка на z-оската): α е произволен", "β > 0", "β < 0, γ + 180°",
        "на z-оската", "точка на z-оската: γ е произволен", "r = 0 (координатниот почеток): β и γ се произволни",
        "напред, лактот горе", "напред, лактот долу", "назад, лактот горе", "назад, лактот долу",
        "напред, лактот испружен", "назад, лактот испружен", "во рамото, лактот свиткан",
        "точката е во рамото: θ1 и θ2 се произволни, θ3 = 180°", "точка на z-оската: θ1 е произволен",
        "p_x, p_y, p_z; θ = 0° (сингуларитет на координатите)", "точката е надвор од дофатот",
        # frames.py and frame complete's branches
        "десноориентиран (det = +1)", "левоориентиран (det = −1)", "премалку познати елементи",
        "не постои ортонормирано дополнување", "--force: не е ротациона матрица",
        "--force: последниот ред е заменет со [0 0 0 1]", "(толеранција 0.001; --force продолжува",
    ]:
        assert piece in mk, piece
    assert "elbow folded" in en and "gimbal lock" in en


# ---------------------------------------------------------------- the core speaks in notes

def _core_solutions():
    from robocalc.core import axis_angle, coordinates, euler, pose, quaternion, transforms

    yield from euler.angles_from_matrix(np.eye(3), "zyz")
    yield from euler.angles_from_matrix(transforms.rot3("x", 0.3), "zxy", "fixed")
    yield from euler.rpy_from_matrix(transforms.rot3("y", math.pi / 2))
    yield from axis_angle.axis_angle_from_matrix(np.eye(3))
    yield from axis_angle.axis_angle_from_matrix(transforms.rot3("x", math.pi))
    yield from axis_angle.axis_angle_from_matrix(transforms.rot3("x", 0.5))
    yield from quaternion.axis_angle_from_quaternion([1, 0, 0, 0])
    yield from quaternion.axis_angle_from_quaternion([0.8, 0.6, 0, 0])
    for p in ([4, 8, 5], [0, 0, 5], [0, 0, 0]):
        yield from coordinates.cylindrical_inverse(p, allow_negative_r=True)
        yield from coordinates.spherical_inverse(p)
        yield from coordinates.cartesian_inverse(p)
    for p in ([1, 0, 1], [2, 0, 0], [0, 0, 0], [0, 0, 1.5]):
        yield from coordinates.anthropomorphic_inverse(p)
    yield from pose.decompose_pose(np.eye(4), "spherical")


def test_labels_and_families_are_notes_in_both_languages():
    n = 0
    for s in _core_solutions():
        for item in (s.label, s.family):
            if item is None:
                continue
            assert isinstance(item, Note), item
            en, mk = messages.render(item, "en"), messages.render(item, "mk")
            assert en == str(item) and en and mk and item.code not in (en, mk)
            n += 1
    assert n >= 30


def test_rotation_warnings_are_notes():
    from robocalc.core import transforms

    R, w = transforms.check_rotation(np.diag([1.0, 1.0, 2.0]), force=True)
    # the warning names the entry that explains it and how far the repair went (issue 8 item 10)
    assert isinstance(w, Note) and "using the nearest rotation (SVD); a_z = 2" in str(w)
    assert str(w).endswith("differs from the matrix given by up to 1 in an entry (a_z: 2 → 1)")
    assert "се користи најблиската ротација (SVD)" in messages.render(w, "mk")
    _, w = transforms.check_rotation(np.diag([1.0, 1.0, -2.0]), force=True)
    assert "det < 0 (a reflection)" in str(w) and "(рефлексија)" in messages.render(w, "mk")
    T = np.eye(4)
    T[3, 0] = 1.0
    _, w = transforms.check_transform(T, force=True)
    assert str(w) == "last row replaced by [0 0 0 1]"
    T[0, 0] = 2.0
    _, w = transforms.check_transform(T, force=True)
    assert str(w).endswith("(n_x: 2 → 1); last row replaced by [0 0 0 1]")
    assert messages.render(w, "mk").endswith("; последниот ред е заменет со [0 0 0 1]")


def test_no_sentence_and_no_degree_formatting_left_in_the_core():
    """The converted core modules raise with notes, label with notes, and format no degrees."""
    names = ["euler", "axis_angle", "quaternion", "coordinates", "frames", "pose", "transforms", "solutions"]
    for name in names:
        src = (PKG / "core" / f"{name}.py").read_text(encoding="utf-8")
        assert "_fmt_deg" not in src and "math.degrees" not in src, name
        tree = ast.parse(src)
        for n in ast.walk(tree):
            if isinstance(n, ast.Raise) and isinstance(n.exc, ast.Call) and n.exc.args:
                first = n.exc.args[0]
                assert not (isinstance(first, ast.JoinedStr) or isinstance(first, ast.Constant)), \
                    f"{name}.py:{n.lineno} raises with text"
            if isinstance(n, ast.keyword) and n.arg in ("label", "family") and isinstance(n.value, ast.Constant):
                assert not n.value.value, f"{name}.py:{n.value.lineno} labels with text"


def test_the_catalogue_has_no_code_twice():
    """A code written twice in the dict literal would silently keep the last one (and hide a merge)."""
    tree = ast.parse((PKG / "messages.py").read_text(encoding="utf-8"))
    for n in ast.walk(tree):
        if isinstance(n, ast.AnnAssign) and getattr(n.target, "id", "") == "CATALOGUE":
            keys = [k.value for k in n.value.keys]
            assert len(keys) == len(set(keys)), sorted(k for k in keys if keys.count(k) > 1)
            break
    else:
        raise AssertionError("CATALOGUE not found")


def test_no_label_table_remains_in_the_cli():
    from robocalc.cli import output

    assert not hasattr(output, "tl") and not hasattr(output, "_LABELS_MK")
    from robocalc import i18n

    assert not [k for k in i18n._catalog if k.startswith("label:")]


# ---------------------------------------------------------------- one primitive, one place (issue 7 item 3)

@pytest.mark.parametrize("axis", list("xyznoa"))
def test_the_symbolic_elementary_rotation_is_the_twin_of_rot3(axis):
    import sympy

    from robocalc.core import symbolic, transforms

    t = sympy.Symbol("t", real=True)
    M = symbolic.rot3_symbolic(axis, t)
    for v in (0.3, -2.1):
        num = np.array(M.subs(t, v).evalf(), dtype=float)
        np.testing.assert_allclose(num, transforms.rot3(axis, v), atol=1e-15)
    T = symbolic._rotx(t)
    assert T.shape == (4, 4) and T[:3, :3] == symbolic.rot3_symbolic("x", t) and T[3, 3] == 1


def test_the_checker_uses_the_public_primitives():
    src = (PKG / "checker" / "ops" / "orientation.py").read_text(encoding="utf-8")
    assert "_check_seq" not in src and "rot3_symbolic" in src and "sympy.eye" not in src
    from robocalc.checker import ops

    rows = ops.call("symbolic.euler_matrix", {"seq": "zyz", "names": ["φ", "θ", "ψ"]})
    assert rows[2] == ["-sin(θ)*cos(ψ)", "sin(θ)*sin(ψ)", "cos(θ)"]
    assert rows[0][2] == "sin(θ)*cos(φ)"


def test_the_sequence_check_is_public():
    from robocalc.core import euler
    from robocalc.errors import InputError

    assert euler.check_sequence(" ZXY ", "fixed") == "zxy" and not hasattr(euler, "_check_seq")
    with pytest.raises(InputError) as e:
        euler.check_sequence("abc")
    assert e.value.note.code == "euler.unknown_sequence"
    with pytest.raises(InputError) as e:
        euler.check_sequence("zyz", "sideways")
    assert messages.render(e.value.note, "mk").startswith("оските се 'moving'")


def test_the_chain_inverse_is_a_general_inverse():
    """frames._inv stays a general inverse: with the book's rounded entries X satisfies the
    chain as written (the transpose of a rounded rotation would not)."""
    from robocalc.core import frames, transforms

    A = np.array([[0.868, -0.5, 0, 1], [0.5, 0.868, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1.0]])
    B = transforms.trans(1, 0, 0)
    X = frames.solve_chain([A, None], [B])
    np.testing.assert_allclose(A @ X, B, atol=1e-12)
    assert not np.allclose(transforms.homogeneous_inverse(A) @ B, X, atol=1e-4)
