"""Chapter 5, one polynomial per joint, in the bank: examples 5.1, 5.2, 5.4 and exercises 5.1,
5.2, 5.3, 5.5, 5.6, 5.8; keys (checker/ops/joint_trajectory.py) against the values of ch5.md, and
the readings and typical mistakes they name."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from robocalc.checker.bank import compute_accepted, compute_alternatives, load_bank
from robocalc.checker.grading import grade_exercise

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def bank():
    return load_bank(ROOT / "exercises")


def _grade(bank, eid, answers):
    return {r.part: r.verdict for r in grade_exercise(bank[eid], answers, bank)}


def test_keys_are_the_digests_values(bank):
    k = bank.key("example-5.1")
    assert np.allclose(k["a"], [3, 15]) and np.allclose(k["b"], [21, 27, 33, 39])
    k = bank.key("example-5.2")
    assert np.allclose(k["a"], [-0.72, 5.4, 0, 30]) and np.allclose(k["b"], [34.68, 45.84, 59.16, 70.32])
    k = bank.key("example-5.4")
    assert np.allclose(k["a"], [-60, 150, -100, 0, 0, 5]) and k["b"] == pytest.approx(18.75)
    k = bank.key("ex-5.1")
    assert k["a"] == 4 and np.allclose(k["b"], [-3, 4, 0, 0, 0])
    k = bank.key("ex-5.2")
    assert k["a"] is False and k["b"] == "constant" and np.allclose(k["c"], [4 / 3, -3, 1, 1])
    k = bank.key("ex-5.3")
    assert np.allclose(k["a"], [180, -270, 0, 45]) and k["b"] == pytest.approx(135)
    assert np.allclose(bank.key("ex-5.5")["a"], [40 / 27, -100 / 9, 190 / 9, 5, 0, 0])
    assert np.allclose(bank.key("ex-5.8")["c"], [-110, 150, -20, 10])


def test_exercise_5_8_accepts_local_and_global_forms(bank):
    ex = bank["ex-5.8"]
    acc = compute_accepted(ex, ex.part("c"))
    assert np.allclose(acc["the same cubic in global time t"], [-110, 810, -1940, 1530])
    for answer in ("[-110, 150, -20, 10]", "[-110, 810, -1940, 1530]"):
        assert _grade(bank, "ex-5.8", {"c": answer})["c"].status == "correct", answer


@pytest.mark.parametrize("eid,pid,answer,mistake", [
    ("example-5.2", "a", "[0.72, 5.4, 0, 30]", "a3 with the wrong sign"),
    # a polynomial of another degree is named when written with its zero coefficients (unpadded,
    # the kind says "expected 6 coefficients": see test_another_degree_unpadded_is_a_shape_error)
    ("example-5.4", "a", "[0, 0, 20, -30, 0, 5]", "the cubic instead of the quintic"),
    ("ex-5.1", "b", "[0, -2, 3, 0, 0]", "the rest-to-rest cubic"),
    ("ex-5.3", "a", "[-180, -270, 0, 45]", "a3 with the wrong sign"),
    ("ex-5.5", "a", "[0, 0, 0, 0, 0, 0]", None),
    ("ex-5.8", "c", "[-250/27, 110/3, -20, 10]", "global t used in the local formula"),
    ("ex-5.8", "c", "[-40, 60, 0, 10]", "the rest-to-rest cubic"),
    ("ex-5.8", "a", "(3*(qf - qi) - (2*dqi + dqf)*tf)/tf^2", "T = t_f"),
    ("ex-5.8", "b", "(2*(qf - qi) - (dqi + dqf)*(tf - ti))/(tf - ti)^3", "a3 with the wrong sign"),
    ("ex-5.6", "a", "sqrt(3*abs(thf - th0)/ddthmax)", "a2 taken for the acceleration"),
])
def test_typical_mistakes_are_named_and_not_accepted(bank, eid, pid, answer, mistake):
    v = _grade(bank, eid, {pid: answer})[pid]
    assert v.status != "correct", v
    if mistake:
        # the verdict's code names the bank's mistake: alt.<its name, as a slug>
        slug = re.sub(r"[^0-9a-zа-шѓ-џ̈]+", "_", mistake.lower()).strip("_")
        assert v.code.startswith("alt.") and slug in v.code, (slug, v)


def test_exercise_5_5_unit_typo_is_named(bank):
    ex = bank["ex-5.5"]
    alts = compute_alternatives(ex, ex.part("a"))
    v = _grade(bank, "ex-5.5", {"a": "[" + ", ".join(str(x) for x in alts["the °/s values read as end velocities"]) + "]"})["a"]
    assert v.status == "incorrect" and "unit typo" in v.hint, v


def test_exercise_5_2_yes_no_and_reason(bank):
    v = _grade(bank, "ex-5.2", {"a": "no", "b": "constant", "c": "[4/3, -3, 1, 1]"})
    assert all(x.status == "correct" for x in v.values()), v
    v = _grade(bank, "ex-5.2", {"a": "yes", "b": "count", "c": "[0, -1, 1, 1]"})
    assert all(x.status == "incorrect" for x in v.values()), v


def test_exercise_5_6_accepts_equivalent_forms(bank):
    for answer in ("sqrt(6*abs(th0 - thf)/ddthmax)", "sqrt(6)*sqrt(abs(thf - th0))/sqrt(ddthmax)"):
        assert _grade(bank, "ex-5.6", {"a": answer})["a"].status == "correct", answer


def test_another_degree_unpadded_is_a_shape_error(bank):
    v = _grade(bank, "example-5.4", {"a": "[20, -30, 0, 5]"})["a"]
    assert v.status == "invalid" and "6 coefficients" in v.message


SAMPLE = ROOT / "answers" / "samples" / "10-ch5-trajectories.toml"
SAMPLE_MISTAKES = {
    ("example-5.2", "a"): ("alt.a3_with_the_wrong_sign", "is negative for a positive Δ", "е негативен за позитивно Δ"),
    ("example-5.4", "a"): ("alt.the_cubic_instead_of_the_quintic", "need the quintic", "бараат полином од петти степен"),
    ("ex-5.5", "a"): ("alt.the_s_values_read_as_end_velocities", "unit typo", "грешка во единицата"),
    ("ex-5.6", "a"): ("alt.a2_taken_for_the_acceleration_3_δ_instead_of_6_δ", "not a2", "а не a2"),
    ("ex-5.8", "c"): ("alt.global_t_used_in_the_local_formula_t_t_f_3", "τ = t − t_i", "τ = t − t_i"),
}


@pytest.mark.parametrize("lang", ["en", "mk"])
def test_sample_10_names_the_chapter_5_mistakes(cli, lang):
    r = cli(f"check {SAMPLE} --json --lang {lang}")
    assert r.code == 1, r.err
    parts = {(x["exercise"], x["part"]): x for x in r.json["value"]}
    for part, (code, en, mk) in SAMPLE_MISTAKES.items():
        x = parts[part]
        assert x["status"] == "incorrect" and x["code"] == code, (part, x["code"])
        assert (en if lang == "en" else mk) in x.get("hint", ""), (part, x.get("hint"))
    assert {k for k, x in parts.items() if x["status"] == "correct"} == set(parts) - set(SAMPLE_MISTAKES)
