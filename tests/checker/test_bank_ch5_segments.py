"""The chapter-5 multi-segment bank entries (example-5.3, example-5.5, ex-5.4, ex-5.10) and the
``piecewise`` answer kind: correct = the exercise's conditions met within the degrees asked (checked
at seeded sample points of the symbols), so another split is recognised and told whether it is
minimal; a condition not met is named; the book's printed answer of example 5.3 is its erratum."""

from __future__ import annotations

import inspect

import pytest

from answer_check import _check
from robocalc.checker import kinds
from robocalc.checker.bank import load_bank
from robocalc.checker.compare import grade_value

BOOK_4_2 = [["0", "0", "0", "4*q2*(t1 + 3*(t2 - t1))/(t1^2*D)", "-3*q2*(t1 + 2*(t2 - t1))/(t1^3*D)"],
            ["q2*t1*(t1 + 6*(t2 - t1))/D", "12*q2*(t2 - t1)/D", "-6*q2/D"]]
CUBIC_CUBIC = [["0", "0", "0", "q2/(t1*t2^2)"],
               ["q2*t1^2/t2^2", "3*q2*t1/t2^2", "3*q2/t2^2", "q2*(t1 - 2*t2)/(t2^2*(t1 - t2)^2)"]]


def _d(rows):
    D = "(t1^2 + 6*t1*(t2 - t1) + 6*(t2 - t1)^2)"
    return [[x.replace("D", D) for x in r] for r in rows]


@pytest.fixture(scope="module")
def bank():
    return load_bank()


def _grade(bank, eid, pid, raw):
    ex = bank[eid]
    part = ex.part(pid)
    return grade_value(part.kind, raw, bank.key(eid)[pid], kinds.Ctx(part, raw))


def test_example_5_5_the_books_split_is_correct_but_not_minimal(bank):
    v = _grade(bank, "example-5.5", "a", _d(BOOK_4_2))
    assert v.status == "correct", v
    assert "4+2" in v.message and "least possible is 3" in v.message and v.details["minimal"] is False


def test_example_5_5_cubic_cubic_is_correct_and_minimal(bank):
    v = _grade(bank, "example-5.5", "a", CUBIC_CUBIC)
    assert v.status == "correct", v
    assert "3+3" in v.message and v.details["minimal"] is True


def test_example_5_5_a_wrong_coefficient_names_the_condition(bank):
    wrong = _d(BOOK_4_2)
    wrong[1][2] = "-5*q2/D".replace("D", "(t1^2 + 6*t1*(t2 - t1) + 6*(t2 - t1)^2)")
    v = _grade(bank, "example-5.5", "a", wrong)
    assert v.status == "incorrect" and v.code == "pw.condition"
    assert "q̈1(τ1f) = q̈2(0)" in v.details["conditions"]          # the acceleration at the join
    assert "q2(τ2f) = q2" in v.details["conditions"]


def test_example_5_5_more_coefficients_than_conditions_is_not_the_answer(bank):
    # q1 + t³(t − t1)³ keeps every condition (zero q, q̇, q̈ at 0 and at t1): degree 6, 10 coefficients
    q1 = _d(BOOK_4_2)[0]
    extra = ["0", "0", "0", f"({q1[3]}) - t1^3", f"({q1[4]}) + 3*t1^2", "-3*t1", "1"]
    v = _grade(bank, "example-5.5", "a", [extra, _d(BOOK_4_2)[1]])
    assert v.status == "incorrect" and v.code == "pw.total", v


def test_example_5_5_global_time_is_accepted_when_declared(bank):
    # q2 of the cubic+cubic in global t: shift by t1 with the binomial theorem, done by the parser here
    b = CUBIC_CUBIC[1]
    glob = [f"({b[0]}) - ({b[1]})*t1 + ({b[2]})*t1^2 - ({b[3]})*t1^3",
            f"({b[1]}) - 2*({b[2]})*t1 + 3*({b[3]})*t1^2", f"({b[2]}) - 3*({b[3]})*t1", b[3]]
    v = _grade(bank, "example-5.5", "a", {"time": "global", "segments": [CUBIC_CUBIC[0], glob]})
    assert v.status == "correct", v
    v = _grade(bank, "example-5.5", "a", [CUBIC_CUBIC[0], glob])       # the same written as local: wrong
    assert v.status == "incorrect"


def test_ex_5_10_both_splits_are_accepted(bank):
    quad_cubic = [["q0", "0", "3*(q2 - q0)/(t1*(4*T + 3*t1))"],
                  ["q0 + 3*t1*(q2 - q0)/(4*T + 3*t1)", "6*(q2 - q0)/(4*T + 3*t1)", "0", "-2*(q2 - q0)/(T^2*(4*T + 3*t1))"]]
    cubic_const = [["q0", "0", "3*(q2 - q0)/t1^2", "-2*(q2 - q0)/t1^3"], ["q2"]]
    for ans in (quad_cubic, cubic_const):
        v = _grade(bank, "ex-5.10", "a", ans)
        assert v.status == "correct" and v.details["minimal"], v
    # two quadratics cannot: the rest-to-rest quadratic with q̈2(t1) = 0 misses a condition
    v = _grade(bank, "ex-5.10", "a", [["q0", "0", "(q2 - q0)/t1^2"], ["q2", "0", "0"]])
    assert v.status == "incorrect" and v.code == "pw.condition"


def test_ex_5_10_bounds(bank):
    assert _grade(bank, "ex-5.10", "b", "ddqmax*t1*(4*T + 3*t1)/6").status == "correct"
    assert _grade(bank, "ex-5.10", "c", "ddqmax*T*(4*T + 3*t1)/12").status == "correct"
    assert _grade(bank, "ex-5.10", "c", "ddqmax*T*(4*T + 3*t1)/6").status == "incorrect"


def test_ex_5_4_local_and_global(bank):
    assert _grade(bank, "ex-5.4", "a", [[-45, 0, 270, -180]]).status == "correct"
    assert _grade(bank, "ex-5.4", "a", {"time": "global", "segments": [[405, -1080, 810, -180]]}).status == "correct"
    v = _grade(bank, "ex-5.4", "a", [[-45, 0, 270, -170]])
    assert v.status == "incorrect" and "q1(τ1f) = 45" in v.message


def test_example_5_3_rounded_is_right_and_the_books_minus_2_2_is_its_erratum(bank):
    assert _grade(bank, "example-5.3", "a", [[75, 0, 10, -2.2222]]).status == "correct"
    assert _grade(bank, "example-5.3", "a", [[75, 0, 10, -2.22]]).status == "correct"
    v = _grade(bank, "example-5.3", "a", [[75, 0, 10, -2.2]])
    assert v.status == "incorrect" and v.code == "book.printed" and "docs/errata.md#example-53" in v.hint
    v = _grade(bank, "example-5.3", "b", "[-6.6, 20, 0]")
    assert v.code == "book.printed"
    assert _grade(bank, "example-5.3", "c", "[-13.3, 20]").status == "correct"
    assert _grade(bank, "example-5.3", "d", "[-10.8, 20]").status == "correct"
    assert _grade(bank, "example-5.5", "b", 3).status == "correct"


@pytest.mark.parametrize("raw", [
    "[[1, 2]", "1, 2", [["__import__('os')"]], "[[__import__('os')]]", {"segments": [[1]], "extra": 1}, [[1]] * 13, [[]],
    {"time": "sideways", "segments": [[1, 2, 3, 4]]}, [["x"]], True,
])
def test_hostile_or_malformed_answers_are_invalid(bank, raw):
    v = _grade(bank, "ex-5.4", "a", raw)
    assert v.status == "invalid", (raw, v)


def test_an_answer_written_as_text_reads_like_the_list(bank):
    assert _grade(bank, "ex-5.4", "a", "[-45, 0, 270, -180]").status == "correct"
    assert _grade(bank, "ex-5.10", "a", "[[q0, 0, 3*(q2-q0)/t1^2, -2*(q2-q0)/t1^3], [q2]]").status == "correct"


def test_wrong_number_of_segments_is_said(bank):
    v = _grade(bank, "example-5.5", "a", [CUBIC_CUBIC[0]])
    assert v.status == "invalid" and v.code == "pw.segments"


def test_the_kind_never_sympifies():
    from robocalc.checker.kinds import piecewise

    src = inspect.getsource(piecewise)
    assert "sympify" not in src and "eval(" not in src.replace("evaluate(", "")


def test_key_is_graded_correct_through_the_cli(cli, tmp_path, bank):
    answers = {eid: {pid: kinds.key_to_raw(bank[eid].part(pid).kind, v, bank[eid].part(pid))
                     for pid, v in bank.key(eid).items()}
               for eid in ("example-5.3", "example-5.5", "ex-5.4", "ex-5.10")}
    r, parts = _check(cli, tmp_path, answers)
    assert all(p["status"] == "correct" for p in parts.values()), parts


def test_a_student_sees_which_condition_in_macedonian(cli, tmp_path):
    r, parts = _check(cli, tmp_path, {"ex-5.4": {"a": [[-45, 0, 270, -170]]}}, "--lang mk")
    assert "не се исполнети" in parts[("ex-5.4", "a")]["message"]
