"""Chapter 4's fresh-user pass (issue 11, Done when): input the chapter-4 commands took silently and
answered wrongly or meaninglessly is now a one-line error with exit 2, in en and mk, never a traceback."""

from __future__ import annotations

import pytest


def _error(cli, line, lang="en"):
    r = cli(line + ("" if lang == "en" else f" --lang {lang}"))
    assert r.code == 2, (line, r.code, r.out[:200])
    assert "Traceback" not in r.err and len(r.err.strip().splitlines()) == 1, r.err
    return r.err


def test_lagrange_rejects_a_coordinate_named_twice(cli):
    # before: --q q1,q1 gave two identical equations "τ1: 4θ̈1 + 4θ̈1 + 1" and exit 0
    err = _error(cli, "lagrange --K 'dq1^2' --P q1 --q q1,q1")
    assert "twice" in err and "θ1" in err
    assert "двапати" in _error(cli, "lagrange --K 'dq1^2' --P q1 --q q1,q1", "mk")


@pytest.mark.parametrize("line, word", [
    ("lagrange --K 'dq1^2' --P 'm*dq1' --q q1", "θ̇1"),                 # P(q̇): G = ∂P/∂q lost it silently
    ("lagrange --K 'dq1^2' --P 'q1 + ddq1' --q q1", "θ̈1"),
])
def test_lagrange_rejects_a_potential_with_rates(cli, line, word):
    err = _error(cli, line)
    assert "P(q)" in err and word in err
    assert "P(q)" in _error(cli, line, "mk")


def test_lagrange_rejects_accelerations_in_k(cli):
    # before: K = q̈1·q̇1 gave τ1 = 1 (its q̈ taken as a constant) and exit 0
    err = _error(cli, "lagrange --K 'ddq1*dq1' --P q1 --q q1")
    assert "θ̈1" in err and "K(q, q̇)" in err
    assert "забрзувања" in _error(cli, "lagrange --K 'ddq1*dq1' --P q1 --q q1", "mk")


@pytest.mark.parametrize("rng", ["q9=0:1", "l1=0:1"])
def test_lagrange_range_of_something_that_is_not_a_joint(cli, rng):
    # before: the range was ignored and the bounds were those over ±180° (or symbolic in l1)
    err = _error(cli, f"lagrange --links 'R l=l1 m=m1' --bounds --range {rng}")
    assert rng.split("=")[0] in err and "θ1" in err
    r = cli("lagrange --links 'R l=l1 m=m1; R l=l2 m=m2' --bounds --range q2=-90:90 --json")
    assert r.code == 0 and r.json["meta"]["bounds"]["at_min"]



# ---------------------------------------------------------------- dynamics and simulate: options that did nothing

@pytest.mark.parametrize("line, what", [
    ("simulate planar-2r --duration 0.1 --exact", "simulate"),
    ("dynamics planar-2r --at '30,45;10,0;0,0' --exact", "--at"),
    ("dynamics planar-2r --at '30,45;0,0' --forward 0,0 --exact", "--forward"),
])
def test_exact_on_a_numeric_dynamics_command_is_refused(cli, line, what):
    # before: --exact was ignored and the floats printed as if they were exact (exit 0)
    err = _error(cli, line)
    assert "--exact" in err and what in err and "--symbolic" in err
    assert "не е достапно" in _error(cli, line, "mk")
    assert cli("dynamics planar-2r --exact --json").code == 0        # the symbolic D-terms are exact


@pytest.mark.parametrize("n", [0, 1, -3])
def test_simulate_needs_two_samples(cli, n):
    # before: --samples 0 (or -3) printed two rows anyway
    assert "--samples" in _error(cli, f"simulate planar-2r --duration 0.1 --samples {n}")
    r = cli("simulate planar-2r --duration 0.1 --samples 2 --json")
    assert r.code == 0 and [row["t"] for row in r.json["value"]] == pytest.approx([0.0, 0.1])


# ---------------------------------------------------------------- the bank's chapter 4 as a user lists and reads it

def test_the_readme_row_and_the_list_of_chapter_4_agree(cli):
    from pathlib import Path

    readme = (Path(__file__).resolve().parents[2] / "README.md").read_text(encoding="utf-8")
    row = next(line for line in readme.splitlines() if line.startswith("| `exercise list`"))
    assert "4.1–4.6, 4.7 (listed, graded by hand), 4.8, 4.10 (the book has no exercise 4.9)" in row
    assert "4.1–4.11 and the second 4.9 (4.9b)" in row
    listed = cli("exercise list --chapter 4 --json").json["value"]
    ids = [x["id"] for x in listed]
    assert [i for i in ids if i.startswith("ex-")] == [f"ex-4.{n}" for n in (1, 2, 3, 4, 5, 6, 7, 8, 10)]
    assert [i for i in ids if i.startswith("example-")] == [f"example-4.{n}" for n in
                                                            ("1", "2", "3", "4", "5", "6", "7", "8", "9", "9b", "10", "11")]
    assert [x["id"] for x in listed if not x["auto"]] == ["ex-4.7"]      # "listed, graded by hand"


def test_every_chapter_4_exercise_shows_in_en_and_mk(cli):
    ids = [x["id"] for x in cli("exercise list --chapter 4 --json").json["value"]]
    for eid in ids:
        for lang in ("en", "mk"):
            r = cli(f"exercise show {eid} --key --lang {lang}")
            assert r.code == 0 and "Traceback" not in r.err, (eid, lang, r.err)
    # ex-4.7's reason (not auto-gradable) was printed in English inside the Macedonian text
    r = cli("exercise show ex-4.7 --lang mk")
    assert "сликата 4.12" in r.out and "graded by hand" not in r.out
    assert "graded by hand" in cli("exercise show ex-4.7").out
