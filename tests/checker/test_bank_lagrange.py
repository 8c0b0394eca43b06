"""The chapter-4 route-A exercises of the bank graded as a student meets them (issue 11): the
book's wrong answers named (example 4.2's missing Coriolis/centrifugal terms, example 4.8's
element-wise bounds), the named mistakes (gravity sign, pivot vs centroidal rod inertia), and the
other readings a figure-less statement allows (ex. 4.3 variant B, ex. 4.4, ex. 4.5, ex. 4.10)."""

from __future__ import annotations

import pytest

from answer_check import _check

T43_1 = ("((m1 + m2)*l1^2 + m2*l2^2 + 2*m2*l1*l2*C2)*ddq1 + (m2*l2^2 + m2*l1*l2*C2)*ddq2 "
         "- 2*m2*l1*l2*S2*dq1*dq2 - m2*l1*l2*S2*dq2^2 + (m1 + m2)*g*l1*C1 + m2*g*l2*C12")
T44_1 = ("(m1*l1^2/3 + m2*l2^2/3 + m2*l1^2 + m2*l1*l2*C2)*ddq1 + (m2*l2^2/3 + m2*l1*l2*C2/2)*ddq2 "
         "- m2*l1*l2*S2*dq1*dq2 - m2*l1*l2*S2*dq2^2/2 + (m1/2 + m2)*g*l1*C1 + m2*g*l2*C12/2")


def one(cli, tmp_path, eid, pid, answer, *extra):
    r, parts = _check(cli, tmp_path, {eid: {pid: answer}}, *extra)
    return parts[(eid, pid)]


def test_example_4_3_right_in_the_books_notation(cli, tmp_path):
    assert one(cli, tmp_path, "example-4.3", "a", T43_1)["status"] == "correct"


def test_example_4_2_the_books_tau_is_named_as_a_missing_coriolis_term(cli, tmp_path):
    p = one(cli, tmp_path, "example-4.2", "a", "m2*l2^2*cos(q2)^2*ddq1")
    assert p["status"] == "incorrect" and p["code"] == "book.printed", p
    assert "errata.md#example-42--missing-coriolis-and-centrifugal-terms" in p["hint"]
    assert "a missing Coriolis/centrifugal term" in p["hint"]
    right = "m2*l2^2*C2^2*ddq1 - 2*m2*l2^2*S2*C2*dq1*dq2"
    assert one(cli, tmp_path, "example-4.2", "a", right)["status"] == "correct"
    p = one(cli, tmp_path, "example-4.2", "b", "m2*l2^2*ddq2 + m2*g*l2*C2", "--lang mk")
    assert p["code"] == "book.printed" and "Кориолисов" in p["hint"]


def test_a_missing_coriolis_term_and_the_sign_of_gravity_are_named(cli, tmp_path):
    no_v = T43_1.replace(" - 2*m2*l1*l2*S2*dq1*dq2 - m2*l1*l2*S2*dq2^2", "")
    p = one(cli, tmp_path, "example-4.3", "a", no_v)
    assert p["status"] == "incorrect" and "Coriolis" in p["hint"], p
    minus_g = T43_1.replace("+ (m1 + m2)*g*l1*C1 + m2*g*l2*C12", "- (m1 + m2)*g*l1*C1 - m2*g*l2*C12")
    p = one(cli, tmp_path, "ex-4.3", "a", minus_g)
    assert p["status"] == "incorrect" and "wrong sign" in p["hint"], p


def test_example_4_4_rod_inertia_pivot_vs_centroid(cli, tmp_path):
    assert one(cli, tmp_path, "example-4.4", "a", T44_1)["status"] == "correct"
    # link 2 with m2l2²/3 about its centre (a pivot inertia taken as centroidal)
    piv = ("(m1*l1^2/3 + 7*m2*l2^2/12 + m2*l1^2 + m2*l1*l2*C2)*ddq1 + (7*m2*l2^2/12 + m2*l1*l2*C2/2)*ddq2 "
           "- m2*l1*l2*S2*dq1*dq2 - m2*l1*l2*S2*dq2^2/2 + (m1/2 + m2)*g*l1*C1 + m2*g*l2*C12/2")
    p = one(cli, tmp_path, "example-4.4", "a", piv)
    assert p["status"] == "incorrect" and "m2l2²/12" in p["hint"], p
    # link 1 with m1l1²/12 about the joint
    cen = T44_1.replace("m1*l1^2/3", "m1*l1^2/12")
    p = one(cli, tmp_path, "example-4.4", "a", cen)
    assert p["status"] == "incorrect" and "m1l1²/3" in p["hint"], p


def test_example_4_8_element_wise_bounds_are_the_books_printed_answer(cli, tmp_path):
    p = one(cli, tmp_path, "example-4.8", "a", "m2*l2^2")
    assert p["code"] == "book.printed" and "eigenvalues" in p["hint"], p
    tr, det = "m1*l1^2 + m2*(l1 + l2)^2 + m2*l2^2", "m1*m2*l1^2*l2^2"
    assert one(cli, tmp_path, "example-4.8", "b", f"({tr} + sqrt(({tr})^2 - 4*{det}))/2")["status"] == "correct"


@pytest.mark.parametrize("eid,pid,answer,reading", [
    ("ex-4.3", "a", "l1*((m1 + m2)*l1*ddq1 + m2*l2*cos(q1 - q2)*ddq2 + m2*l2*sin(q1 - q2)*dq2^2 + (m1 + m2)*g*sin(q1))",
     "variant B"),
    ("ex-4.4", "a", "m*l^2*ddq1 + m*g*l*sin(q1)", "downward vertical"),
    ("ex-4.4", "a", "m*l^2*ddq1", "horizontal plane"),
    ("ex-4.5", "b", "m*l^2*ddq2 - m*l*sin(q2)*ddx0", "horizontal plane"),
    ("ex-4.10", "a", [["I_l1 + I_l2 + J_m1 + J_m2 + l1^2*m_m2 + lc1^2*m_l1 + m_l2*(l1^2 + 2*l1*lc2*C2 + lc2^2)",
                       "I_l2 + J_m2 + lc2*m_l2*(l1*C2 + lc2)"],
                      ["I_l2 + J_m2 + lc2*m_l2*(l1*C2 + lc2)", "I_l2 + J_m2 + lc2^2*m_l2"]], "exact rotor model"),
])
def test_other_readings_of_figure_less_statements_are_accepted_and_named(cli, tmp_path, eid, pid, answer, reading):
    p = one(cli, tmp_path, eid, pid, answer)
    assert p["status"] == "correct" and reading in p["message"], p


def test_exercise_4_5_dh_parts_and_4_10_book_model(cli, tmp_path):
    dh = "m*l*(l*ddq2 - ddx0*cos(q2) - g*sin(q2))"
    assert one(cli, tmp_path, "ex-4.5", "e", dh)["status"] == "correct"
    assert one(cli, tmp_path, "ex-4.5", "b", dh)["status"] == "incorrect"        # the direct θ is not q2_DH
    book = [["I_l1 + I_l2 + J_m1 + l1^2*m_m2 + lc1^2*m_l1 + m_l2*(l1^2 + 2*l1*lc2*C2 + lc2^2)",
             "I_l2 + lc2*m_l2*(l1*C2 + lc2)"], ["I_l2 + lc2*m_l2*(l1*C2 + lc2)", "I_l2 + J_m2 + lc2^2*m_l2"]]
    p = one(cli, tmp_path, "ex-4.10", "a", book)
    assert p["status"] == "correct" and "exact" not in p["message"], p


def test_exercise_4_7_is_graded_by_hand_and_there_is_no_4_9(cli):
    r = cli("exercise list --chapter 4 --json")
    rows = {row["id"]: row for row in r.json["value"]}
    assert "ex-4.9" not in rows and rows["ex-4.7"]["auto"] is False
    r = cli("exercise show ex-4.10")
    assert "no exercise 4.9" in r.out
