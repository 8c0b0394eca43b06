"""Examples 4.5–4.7 in the bank (§4.4, issue 11): the keys against independent references, the
book's notation accepted, and the typical mistakes named."""

from __future__ import annotations

import pytest
from answer_check import _check

from robocalc.checker.bank import load_bank

ZERO = [["0"] * 4 for _ in range(4)]

# example 4.7 in the book's notation (4.126)–(4.128), I_act = 0
TAU1 = ("(m1*l^2/3 + 4*m2*l^2/3 + m2*l^2*C2)*ddq1 + (m2*l^2/3 + m2*l^2*C2/2)*ddq2 - m2*l^2*S2*dq2^2/2"
        " - m2*l^2*S2*dq1*dq2 + m1*g*l*C1/2 + m2*g*l*C12/2 + m2*g*l*C1")
TAU2 = "(m2*l^2/3 + m2*l^2*C2/2)*ddq1 + m2*l^2*ddq2/3 + m2*l^2*S2*dq1^2/2 + m2*g*l*C12/2"


@pytest.fixture(scope="module")
def bank():
    return load_bank()


def test_example_4_6_key_is_the_zero_matrix_and_4_5_is_q_trans_placed(bank):
    key = bank.key("example-4.6")
    assert key["a"] == ZERO
    u43 = bank.key("example-4.5")["a"]
    # U43 = A1A2·Q_trans·A3A4: only the z of frame 2 (pointing down, α2 = 180°) in column 4
    assert u43 == [["0"] * 4, ["0"] * 4, ["0", "0", "0", "-1"], ["0"] * 4]


def test_example_4_7_book_answers_and_equivalent_forms_are_correct(cli, tmp_path):
    r, parts = _check(cli, tmp_path, {"example-4.7": {
        "a": [["l^2*(m1 + 3*m2*cos(q2) + 4*m2)/3", "l^2*m2*(3*C2 + 2)/6"], ["l^2*m2*(3*C2 + 2)/6", "l^2*m2/3"]],
        "b": [["0", "-m2*l^2*S2/2"], ["-m2*l^2*S2/2", "-m2*l^2*S2/2"]],
        "c": [["m2*l^2*S2/2", "0"], ["0", "0"]],
        "d": [["g*l*(m1*C1 + m2*(2*C1 + C12))/2"], ["m2*g*l*C12/2"]],
        "e": TAU1, "f": TAU2}})
    for pid in "abcdef":
        assert parts[("example-4.7", pid)]["status"] == "correct", parts[("example-4.7", pid)]


def test_example_4_7_typical_mistakes_are_named(cli, tmp_path):
    no_coriolis = TAU1.replace(" - m2*l^2*S2*dq2^2/2 - m2*l^2*S2*dq1*dq2", "")
    no_gravity = TAU1.split(" + m1*g*l*C1/2")[0]
    printed_4_117 = [["l^2*m1/3 + l^2*m2*C2 + 4*l^2*m2/3", "l^2*m2*C2 + 4*l^2*m2/3"],
                     ["l^2*m2*C2/2 + l^2*m2/3", "l^2*m2*C2/2 + l^2*m2/3"]]
    _, parts = _check(cli, tmp_path, {"example-4.7": {"b": printed_4_117, "e": no_coriolis,
                                                       "f": "(m2*l^2/3 + m2*l^2*C2/2)*ddq1 + m2*l^2*ddq2/3 + m2*g*l*C12/2"}})
    assert "(4.117) as printed" in parts[("example-4.7", "b")]["hint"]
    assert "Coriolis and centrifugal terms" in parts[("example-4.7", "e")]["hint"]
    assert "centrifugal term D211" in parts[("example-4.7", "f")]["hint"]
    _, parts = _check(cli, tmp_path, {"example-4.7": {"e": no_gravity}})
    assert "gravity term D1" in parts[("example-4.7", "e")]["hint"]


def test_example_4_5_q_rot_for_the_slide_is_named(cli, tmp_path, bank):
    u44 = bank.key("example-4.5")["b"]
    _, parts = _check(cli, tmp_path, {"example-4.5": {"a": u44, "b": u44}, "example-4.6": {"a": ZERO}})
    assert parts[("example-4.5", "b")]["status"] == "correct"
    assert parts[("example-4.6", "a")]["status"] == "correct"
    a = parts[("example-4.5", "a")]
    assert a["status"] == "incorrect" and "Q_rot at joint 3" in a["hint"], a
    _, parts = _check(cli, tmp_path, {"example-4.6": {"a": [["0"] * 4, ["0"] * 4, ["0", "0", "0", "-1"], ["0"] * 4]}},
                      "--lang mk")
    assert parts[("example-4.6", "a")]["status"] == "incorrect"


def test_statements_cite_the_book_in_both_languages(bank):
    for eid in ("example-4.5", "example-4.6", "example-4.7"):
        ex = bank[eid]
        assert ex.statement["en"].startswith(f"Example {eid[8:]} of the book (our paraphrase)")
        assert ex.statement["mk"].startswith(f"Пример {eid[8:]} од книгата (наше препрачување)")
