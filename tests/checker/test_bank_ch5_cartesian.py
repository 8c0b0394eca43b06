"""§5.6 in the bank: example 5.7 (table 5.2, corrected; both elbow branches accepted; the book's
printed angle columns named as the erratum) and exercise 5.7 (figure-dependent: (c) and (d) only),
keys by checker/ops/cartesian_path.py against the research digest's values (ch5.md §3.7, §4)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from robocalc.checker.bank import compute_accepted, load_bank
from robocalc.checker.grading import grade_exercise

ROOT = Path(__file__).resolve().parents[2]
Y = (1 + math.sqrt(3)) / 2
POS = [(30.00, 30.00), (22.35, 57.99), (21.84, 74.40), (25.56, 85.28), (32.84, 91.70), (43.08, 93.84),
       (55.46, 91.70), (69.16, 85.28), (83.76, 74.40), (99.67, 57.99), (120.00, 30.00)]
NEG = [(60.00, -30.00), (80.33, -57.99), (96.24, -74.40), (110.84, -85.28), (124.54, -91.70), (136.92, -93.84),
       (147.16, -91.70), (154.44, -85.28), (158.16, -74.40), (157.65, -57.99), (150.00, -30.00)]
BOOK = ("[30 30; 33.36 28.32; 42.48 23.76; 55.92 17.04; 72.24 8.88; 90 0; 107.76 -8.88; 124.08 -17.04; "
        "137.52 -23.76; 146.64 -28.32; 150 -30]")


@pytest.fixture(scope="module")
def bank():
    return load_bank(ROOT / "exercises")


def _grade(bank, eid, answers):
    return {r.part: r.verdict for r in grade_exercise(bank[eid], answers, bank)}


def _m(rows):
    return "[" + "; ".join(" ".join(f"{v:.2f}" for v in r) for r in rows) + "]"


def test_keys_are_the_digests_values(bank):
    k = bank.key("example-5.7")
    assert np.allclose(k["a"][:, 0], Y - 0.2 * Y * np.arange(11)) and np.allclose(k["a"][:, 1], Y)
    assert np.allclose(k["b"], POS, atol=0.006)
    assert abs(k["c"] - (2 - Y)) < 1e-12
    ex = bank["example-5.7"]
    assert np.allclose(compute_accepted(ex, ex.parts[1])["the θ2 < 0 branch"], NEG, atol=0.006)
    k = bank.key("ex-5.7")
    assert np.allclose(k["c"], [math.sqrt(3), -6]) and k["c2"] is False and k["d"] == "subdivide"


@pytest.mark.parametrize("rows", [POS, NEG])
def test_either_branch_to_two_decimals_is_correct(bank, rows):
    assert _grade(bank, "example-5.7", {"b": _m(rows)})["b"].status == "correct"


def test_the_printed_inputs_within_a_hundredth_of_a_degree(bank):
    # ch5-review item 6: with y = 1.366 row 1 gives θ2 = 30.01, row 3 θ1 = 21.83, row 9 θ1 = 158.17
    from robocalc.core.cartesian_path import straight_line
    from robocalc.robots import load_robot

    p = straight_line(load_robot("planar-2r"), [1.366, 1.366], [-1.366, 1.366], segments=10, branch=1)
    rows = np.degrees(p.q)
    assert _grade(bank, "example-5.7", {"b": _m(rows)})["b"].status == "correct"


def test_the_books_columns_grade_as_the_named_erratum(bank):
    v = _grade(bank, "example-5.7", {"b": BOOK})["b"]
    assert v.status == "incorrect" and v.code == "book.printed"
    assert "docs/errata.md#example-57--table-52" in v.hint


def test_a_mixed_branch_table_is_wrong(bank):
    mixed = POS[:6] + NEG[6:]
    assert _grade(bank, "example-5.7", {"b": _m(mixed)})["b"].status != "correct"


def test_part_c_and_exercise_5_7(bank):
    assert _grade(bank, "example-5.7", {"c": "0.634"})["c"].status == "correct"
    assert _grade(bank, "example-5.7", {"c": "0.2261"})["c"].status != "correct"
    g = _grade(bank, "ex-5.7", {"c": "[sqrt(3), -6]", "c2": "no", "d": "subdivide"})
    assert all(g[p].status == "correct" for p in ("c", "c2", "d")), g
    g = _grade(bank, "ex-5.7", {"c": "[1.732, -6]", "c2": "yes", "d": "ends"})
    assert g["c"].status == "correct" and g["c2"].status != "correct" and g["d"].status != "correct"


def test_exercise_5_7_says_why_a_and_b_are_not_graded(bank, cli):
    ex = bank["ex-5.7"]
    assert [p.id for p in ex.parts] == ["c", "c2", "d"]
    assert "figure" in ex.reasons["en"] and "слика" in ex.reasons["mk"]
    r = cli("exercise show ex-5.7 --lang mk")
    assert r.code == 0 and "(а) и (б)" in r.out
