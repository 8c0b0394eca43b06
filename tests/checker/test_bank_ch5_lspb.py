"""§5.4 and §5.5.5 in the bank: example 5.6 (LSPB), exercise 5.9 (t_b given; the figure-free parts)
and the unnumbered example of §5.4 (example-5.0), keys computed by checker/ops/lspb.py against the
values of ch5.md / ch5.json, the book's wrong (5.123) named as its erratum, and the mistakes named."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from robocalc.checker.bank import load_bank
from robocalc.checker.grading import grade_exercise

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def bank():
    return load_bank(ROOT / "exercises")


def _grade(bank, eid, answers):
    return {r.part: r.verdict for r in grade_exercise(bank[eid], answers, bank)}


def test_example_5_6_keys_are_the_digests_values(bank):
    k = bank.key("example-5.6")
    assert (k["a"], k["b"], k["c"]) == (1, 15, 55)            # t_b, q_A, q_B (ch5.json 5.6)


BOOK_5_6 = {"d": "5*t^2 + 10", "e": "10*t", "f": "10", "g": "10*t + 5", "h": "10", "i": "0",
            "j": "60 - 5*(6 - t)^2", "l": "-10"}


def test_example_5_6_the_books_right_formulas_grade_correct_in_any_form(bank):
    v = _grade(bank, "example-5.6", BOOK_5_6 | {"a": "1", "b": "15", "c": "55", "k": "10*(6 - t)"})
    assert all(x.status == "correct" for x in v.values()), {p: x.message for p, x in v.items()}
    v = _grade(bank, "example-5.6", {"j": "-5*t^2 + 60*t - 120", "k": "60 - 10*t"})
    assert v["j"].status == "correct" and v["k"].status == "correct"


def test_example_5_6_printed_velocity_of_the_right_blend_is_the_named_erratum(bank):
    v = _grade(bank, "example-5.6", {"k": "10*(5 - t)"})["k"]
    assert v.status == "incorrect" and v.code == "book.printed"
    assert "example-56--5123" in v.hint and "10(6 − t)" in v.hint


def test_example_5_6_a_wrong_blend_sign_is_not_correct(bank):
    # (5.106)'s sign: −(ω/t_b)(t_f − t)
    assert _grade(bank, "example-5.6", {"k": "-10*(6 - t)"})["k"].status != "correct"


def test_exercise_5_9_is_graded_in_delta(bank):
    k = bank.key("ex-5.9")
    assert k["c"] is True
    v = _grade(bank, "ex-5.9", {"a": "d/1.5", "b": "4*d/3", "c": "yes"})
    assert all(x.status == "correct" for x in v.values()), {p: x.message for p, x in v.items()}
    v = _grade(bank, "ex-5.9", {"a": "d/2"})["a"]
    assert v.status == "incorrect" and "Δ/(t_f − t_b)" in v.hint


def test_example_5_0_is_the_narrative_of_section_5_4(bank):
    ex = bank["example-5.0"]
    assert "unnumbered" in ex.title["en"].lower() and "§5.4" in ex.title["en"]
    k = bank.key("example-5.0")
    assert np.allclose(k["a"], [2, 5]) and k["b"] == 5 and np.allclose(k["c"], [4, 10])
    v = _grade(bank, "example-5.0", {"c": "[10, 10]"})["c"]
    assert v.status == "incorrect" and "unnormalised" in v.hint


def test_the_bank_entries_grade_through_the_cli(cli):
    r = cli("exercise show example-5.0 --lang mk")
    assert r.code == 0 and "ненормализирано" in r.out.lower()
    r = cli("exercise list --chapter 5 --json")
    assert {"ex-5.9", "example-5.0", "example-5.6"} <= {row["id"] for row in r.json["value"]}
