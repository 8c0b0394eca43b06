"""Issue 8, items 10–13: the calculator's messages (reflections, misprinted entries, mixed chains,
misleading parser hints), each through the CLI as a user meets it."""

from __future__ import annotations

import json

import numpy as np
import pytest

from robocalc.core import transforms as tf
from robocalc.errors import NotARotationError

REFLECTION = "'[1 0 0; 0 1 0; 0 0 -1]'"


# ---- item 12: a reflection is not a rotation, even with --force

@pytest.mark.parametrize("cmd", ["rpy", "euler", "axis-angle", "quat from-matrix"])
def test_reflection_refused_even_with_force(cli, cmd):
    for extra in ("", " --force"):
        res = cli(f"{cmd} {REFLECTION}{extra}")
        assert res.code == 3, (cmd, extra, res.out)
        assert "a reflection, not a rotation" in res.err and "nearest rotation" not in res.err
    res = cli(f"{cmd} {REFLECTION} --force --lang mk")
    assert res.code == 3 and "рефлексија, а не ротација" in res.err


def test_reflection_in_a_transform_refused_with_force(cli):
    res = cli("inverse '[1 0 0 1; 0 1 0 0; 0 0 -1 0; 0 0 0 1]' --force")
    assert res.code == 3 and "a reflection, not a rotation" in res.err


def test_core_refuses_a_rounded_reflection_with_force():
    R = np.round(np.diag([1.0, 1.0, -1.0]) @ tf.rot3("z", 0.5), 3)
    with pytest.raises(NotARotationError) as e:
        tf.check_rotation(R, tol=tf.ROUNDED_ROTATION_TOL, force=True)
    assert e.value.note.code == "calc.reflection" and e.value.det == pytest.approx(-1, abs=1e-2)


# ---- item 10: one entry explains the failure (exercise 2.4 typed from the book, o_y = 0.189)

EX_2_4 = "[0.527 -0.574 0.628; 0.369 0.189 0.439; -0.766 0 0.643]"
EX_2_4_T = "[0.527 -0.574 0.628 4; 0.369 0.189 0.439 6; -0.766 0 0.643 9; 0 0 0 1]"


@pytest.mark.parametrize("cmd, arg", [("rpy", EX_2_4), ("euler", EX_2_4), ("axis-angle", EX_2_4),
                                      ("quat from-matrix", EX_2_4), ("angles --seq zyx", EX_2_4),
                                      ("inverse", EX_2_4_T), ("ik puma560", EX_2_4_T)])
def test_misprinted_entry_named(cli, cmd, arg):
    res = cli(f"{cmd} '{arg}'")
    assert res.code == 3, (cmd, res.out)
    assert "o_y = 0.189 — a rotation needs 0.8199 there; a misprint?" in res.err, res.err
    assert "o_y = 0.189 — за ротација таму треба 0.8199" in cli(f"{cmd} '{arg}' --lang mk").err


def test_force_says_how_far_the_used_rotation_is(cli):
    res = cli(f"rpy '{EX_2_4}' --force --json")
    assert res.code == 0
    notes = res.json["notes"]
    assert any("o_y = 0.189 — a rotation needs 0.8199" in n for n in notes), notes
    assert any("the rotation used differs from the matrix given by up to 0.471 in an entry (o_y: 0.189 → 0.6603)"
               in n for n in notes), notes
    # a matrix with no single culprit: no misprint hint, still the distance
    res = cli("rpy '[0.71 -0.71 0; 0.71 0.71 0; 0 0 1]' --force --json")
    assert res.code == 0 and not any("misprint" in n for n in res.json["notes"])
    assert any("differs from the matrix given" in n for n in res.json["notes"])


def test_misprinted_entry_core():
    assert tf.misprinted_entry(np.round(tf.rot3("x", np.pi / 4), 2)) is None       # rounding, not one entry
    assert tf.misprinted_entry(tf.rot3("z", 0.3)) is None                           # already a rotation
    R = tf.rot3("z", 0.3) @ tf.rot3("y", 0.7)
    for i in range(3):
        for j in range(3):
            bad = R.copy()
            bad[i, j] += 0.4
            found = tf.misprinted_entry(bad)
            assert found is not None and found[:2] == (i, j) and found[2] == pytest.approx(R[i, j])


# ---- item 11: chain mixing moving-frame rotations with an unprefixed (fixed-frame) trans

EX_2_9 = "'rot(o,90)' 'rot(n,180)' 'trans(-4,-2,0)' --apply 4,2,6"


def test_chain_warns_when_an_unprefixed_trans_is_read_fixed_among_noa_steps(cli):
    res = cli(f"chain {EX_2_9} --json")
    assert res.code == 0 and np.allclose(res.json["value"], [-10, -4, -4])      # today's reading, kept
    assert any("Trans(-4,-2,0) has no prefix and is read in the reference frame" in n
               and "--frame moving" in n for n in res.json["notes"]), res.json["notes"]
    assert "нема префикс и се чита во референтниот систем" in cli(f"chain {EX_2_9} --lang mk").out


def test_chain_frame_moving_reads_example_2_9_as_the_book(cli):
    res = cli(f"chain {EX_2_9} --frame moving --json")
    assert res.code == 0 and np.allclose(res.json["value"], [-6, 0, 0], atol=1e-12) and not res.json["notes"]
    # the whole chain: x/y/z rotations without a prefix are about the moving axes too
    res = cli("chain 'rot(y,90)' 'rot(x,180)' 'trans(-4,-2,0)' --apply 4,2,6 --frame moving --json")
    assert np.allclose(res.json["value"], [-6, 0, 0], atol=1e-12)
    res = cli(f"chain {EX_2_9} --frame fixed --json")
    assert np.allclose(res.json["value"], [-10, -4, -4]) and not res.json["notes"]
    assert cli(f"chain {EX_2_9} --frame sideways").code == 2


def test_chain_that_names_a_fixed_axis_gets_no_warning(cli):
    # Example 2.10 mixes on purpose: rot(y) is about the reference frame, trans(5,0,0) too
    res = cli("chain 'rot(y,pi)' 'rot(a,-pi/2)' 'trans(5,0,0)' 'moving:trans(0,0,5)' --apply -3,5,-5 --json")
    assert res.code == 0 and not res.json["notes"]
    res = cli("chain 'rot(o,90)' 'rot(n,180)' 'moving:trans(-4,-2,0)' --json")
    assert not res.json["notes"]


# ---- item 13: messages that misled

@pytest.mark.parametrize("line, en, mk", [
    ("rot z 30grad", "unknown unit 'grad' after 30: the units are deg, °, rad", "непозната единица 'grad'"),
    ("trans 30grad 0 0", "unknown unit 'grad' after 30", "непозната единица 'grad'"),
    ("trans '-4 cm' 0 0", "lengths take no unit: write 4 (in the unit of the exercise), not 4 cm",
     "должините немаат единица"),
    ("apply I '[0.7071k, 0, 0]'", "'k' is not a name here: write a vector by its components, e.g. [0, 0, 0.7071]",
     "'k' не е име овде"),
    ("rpy '[0,5 0 0; 0 1 0; 0 0 1]'", "row 2 has 3 entries, expected 4 (use a decimal point: 0.5)",
     "користете децимална точка: 0.5"),
    ("rot q 30", "(an axis is x, y, z, n, o, a or a vector such as [1,1,0])", "(оската е x, y, z, n, o, a или"),
    ("convert axis-angle matrix q 90", "(an axis is x, y, z, n, o, a or a vector", "(оската е x, y, z"),
    ("check answers/samples", "answers/samples is a folder: 'check' reads one answer file; grade a folder with "
                              "'robocalc grade answers/samples'", "е папка"),
])
def test_misleading_messages_now_say_what_is_wrong(cli, line, en, mk):
    res = cli(line)
    assert res.code == 2 and en in res.err, res.err
    assert "implicit multiplication" not in res.err
    assert mk in cli(f"{line} --lang mk").err


def test_known_names_keep_the_implicit_product_hint(cli):
    assert "write 2*pi" in cli("trans 2pi 0 0").err
    # a ragged matrix of comma-separated entries is not a decimal-comma matrix
    res = cli("rpy '[1,0,0; 0,1; 0,0,1]'")
    assert res.code == 2 and "decimal point" not in res.err


def test_a_misspelt_option_is_named_with_the_one_meant(cli):
    # issue 8 item 13: "--seqq" was "unexpected extra argument"; the commands read negative
    # numbers as values, so an unknown option reached the extra-argument error
    r = cli("angles '[0 -1 0; 1 0 0; 0 0 1]' --seqq zxy")
    assert r.code == 2 and "unknown option --seqq (did you mean --seq?)" in r.err
    assert r.err.count("\n") == 1
    r = cli("fk rrr 30,45,60 --stepz --lang mk")         # a shared option is meant
    assert r.code == 2 and "непозната опција --stepz" in r.err and "--steps" in r.err
    r = cli("fk rrr 30,45,60 --stepz --json")
    assert r.code == 2 and json.loads(r.err)["code"] == "cli.unknown_option_suggest"
    assert cli("trans -4 -3 5").code == 0                 # negative numbers are still values


@pytest.mark.parametrize("written", ["infinitely many", "Infinitely many.", "infinitely  many",
                                     "бесконечно многу.", "(infinite)"])
def test_a_choice_answered_by_its_text_as_students_write_it(cli, tmp_path, written):
    # issue 8 item 13: the docs promise a choice may be written as its text; a closing full stop or
    # a doubled space made it 'not a choice'
    f = tmp_path / "a.toml"
    f.write_text(f'[answers."ex-1.1"]\nf = "{written}"\n', encoding="utf-8")
    r = cli(f"check {f} --json")
    assert r.code == 0 and r.json["value"][0]["status"] == "correct"


def test_a_wrong_choice_by_its_text_is_still_wrong(cli, tmp_path):
    f = tmp_path / "a.toml"
    f.write_text('[answers."ex-1.1"]\nf = "Six."\n', encoding="utf-8")
    r = cli(f"check {f} --json")
    assert r.code == 1 and r.json["value"][0]["status"] == "incorrect"


def test_matlab_degree_functions_in_a_matrix_and_in_an_answer(cli, tmp_path):
    # issue 8 item 7: MATLAB users write cosd(30); it was refused with "did you mean 'cos'?"
    r = cli("rpy '[cosd(30) -sind(30) 0; sind(30) cosd(30) 0; 0 0 1]' --json")
    branch = r.json["value"][0]
    assert r.code == 0 and branch["unit"] == "deg" and np.allclose(branch["value"], [30, 0, 0], atol=1e-9)
    # example 2.2 (a): Rot(z, 30°) then Trans(6, 8, 4), written the MATLAB way
    f = tmp_path / "a.toml"
    f.write_text('[answers."example-2.2"]\n'
                 'a = "[cosd(30) -sind(30) 0 6; sind(30) cosd(30) 0 8; 0 0 1 4; 0 0 0 1]"\n', encoding="utf-8")
    r = cli(f"check {f} --json")
    assert r.code == 0 and r.json["value"][0]["status"] == "correct"


def test_a_word_that_is_no_axis_inside_a_chain_step_lists_the_axes(cli):
    # issue 8 item 13: 'rot(q,90)' said "unknown name 'q' at column 1", the column of q alone
    r = cli("chain 'rot(x,90); rot(q,90)'")
    assert r.code == 2
    assert "unknown axis 'q' in 'rot(q,90)': an axis is x, y, z, n, o, a or a vector" in r.err
    assert "непозната оска 'q'" in cli("chain 'rot(q,90)' --lang mk").err
    assert cli("chain 'rot([1,1,0],90)'").code == 0          # a vector axis is still read


@pytest.mark.parametrize("written, status", [
    ("[1 0 0 0; 0 0 0 0; 0 0 0 0; 0 0 0 1]", "incorrect"),    # 4×4 but not the key's rotation
    ("[0 0 1 0; 0 1 0 0; -1 0 0 0; 0 0 0 1]", "correct"),     # R(y,90°) written homogeneous
    ("[0 0 1; 0 1 0; -1 0 0]", "correct"),
])
def test_a_rotation_written_as_a_4x4_with_nothing_else_is_its_rotation(cli, tmp_path, written, status):
    # issue 8 item 13: the book writes Rot(y, 90°) as a 4×4 (2.44)–(2.46); it was 'invalid (shape)'
    f = tmp_path / "a.toml"
    f.write_text(f'[answers."example-2.5"]\na = "{written}"\n', encoding="utf-8")
    r = cli(f"check {f} --json")
    assert r.json["value"][0]["status"] == status, r.out


def test_a_4x4_with_a_translation_is_no_rotation_answer(cli, tmp_path):
    f = tmp_path / "a.toml"
    f.write_text('[answers."example-2.5"]\na = "[0 0 1 5; 0 1 0 0; -1 0 0 0; 0 0 0 1]"\n', encoding="utf-8")
    r = cli(f"check {f} --json")
    assert r.json["value"][0]["status"] == "invalid" and "3×3" in r.json["value"][0]["message"]


def test_ik_force_names_the_entry_and_the_distance_too(cli):
    # issue 8 item 10: every command that reads rotations; ik --force said only "nearest rotation"
    res = cli("ik puma560 '[0.527 -0.574 0.628 0.4; 0.369 0.189 0.439 0.2; -0.766 0 0.643 0.3; 0 0 0 1]' "
              "--force --json")
    assert res.code == 0
    text = " ".join(res.json["notes"])
    assert "o_y = 0.189 — a rotation needs 0.8199 there" in text
    assert "differs from the matrix given by up to 0.471 in an entry (o_y: 0.189 → 0.6603)" in text


def test_a_homogeneous_point_where_three_coordinates_are_asked_says_drop_w(cli):
    # issue 8 item 13: '[x, y, z, 1]' for a point said only "needs 3 values, got 4"
    r = cli("coords cartesian '[1,2,3,1]'")
    assert r.code == 2 and "drop the last 1 and give the 3 coordinates" in r.err
    assert "испуштете го последното 1" in cli("coords cartesian 1,2,3,1 --lang mk").err
    assert "drop the last" not in cli("coords cartesian 1,2,3,4").err
