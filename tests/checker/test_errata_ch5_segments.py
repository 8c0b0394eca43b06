"""Chapter 5 in docs/errata.md, multi-segment trajectories (issue 12): example 5.3's −2.2 / −6.6t²,
the 3-2-3 system (5.48)–(5.49), example 5.5's (5.57) and its non-unique minimum degree, exercise
5.10's two readings; each entry has the house fields and its command shows what it claims."""

from __future__ import annotations

import re
from fractions import Fraction

import numpy as np
import pytest
from errata_check import chapter, entry, show_it

CH5 = chapter(5)

ITEMS = {
    "example 5.3": r"^### Example 5\.3 — a3 = −20/9, not −2\.2",
    "3-2-3": r"^### \(5\.48\)–\(5\.49\) — 3-2-3: row 7",
    "example 5.5": r"^### Example 5\.5 — \(5\.57\)",
    "exercise 5.10": r"^### Exercise 5\.10 — ",
}


def _entry(pattern: str) -> str:
    return entry(pattern, CH5)


def _show(entry: str) -> str:
    return show_it(entry)


@pytest.mark.parametrize("item", list(ITEMS))
def test_every_entry_has_the_house_fields(item):
    e = _entry(ITEMS[item])
    for field in ("**Book**", "**Correct**", "**Evidence**", "**Show it**", "**Key**"):
        assert f"- {field}" in e, (item, field)


def test_example_5_3_printed_coefficients_miss_the_end_conditions(cli):
    a = [75, 0, 10, -2.2]
    q3 = sum(c * 3 ** i for i, c in enumerate(a))
    dq3 = sum(i * c * 3 ** (i - 1) for i, c in enumerate(a) if i)
    assert q3 == pytest.approx(105.6) and dq3 == pytest.approx(0.6)
    r = cli(_show(_entry(ITEMS["example 5.3"])) + " --json")
    assert r.code == 0, r.err
    seg = r.json["value"]["joints"][0]["segments"][1]
    assert seg["exact"] == ["75", "0", "10", "-20/9"]
    assert Fraction(seg["exact"][3]) * 3 == Fraction(-20, 3)            # q̇'s τ² coefficient
    steps = cli(_show(_entry(ITEMS["example 5.3"]))).out
    assert "│ 1  3  9  27 │" in steps                                     # (5.20)'s row, corrected


def test_3_2_3_row_7_and_the_unimposed_vias(cli):
    line = _show(_entry(ITEMS["3-2-3"]))
    r = cli(line)
    assert r.code == 4 and "13 equations, 11 unknowns, rank 11 < rank [M | b] = 12" in r.err
    ok = cli(line.replace(" --via 3,7", "") + " --steps --samples 2")
    assert ok.code == 0 and "│ 0  0  0  0   1   2   4  -1   0   0  0 │" in ok.out    # τ2f = 2: 2, 4 (not τ1f² = 1)
    assert "they are outputs" in ok.out


def test_example_5_5_cubic_cubic_reaches_the_least_maximum_degree(cli):
    r = cli(_show(_entry(ITEMS["example 5.5"])) + " --json")
    assert r.code == 0, r.err
    assert r.json["meta"]["least_max_degree"] == [[3, 3]]
    splits = {row["split"]: row for row in r.json["value"]}
    assert splits["4+2"]["coefficients"] == 8 and splits["3+3"]["coefficients"] == 8


def test_example_5_5_system_5_69_is_always_solvable():
    sympy = pytest.importorskip("sympy")
    t1, t2, q2 = sympy.symbols("t1 t2 q2")
    T = t2 - t1
    M = sympy.Matrix([[t1 ** 3, t1 ** 4, -1, 0, 0], [3 * t1 ** 2, 4 * t1 ** 3, 0, -1, 0], [3 * t1, 6 * t1 ** 2, 0, 0, -1],
                      [0, 0, 1, T, T ** 2], [0, 0, 0, 1, 2 * T]])
    assert sympy.simplify(M.det() + t1 ** 4 * (t1 ** 2 + 6 * t1 * T + 6 * T ** 2)) == 0


def test_exercise_5_10_both_splits(cli):
    r = cli(_show(_entry(ITEMS["exercise 5.10"])) + " --json")
    assert r.code == 0, r.err
    best = r.json["meta"]["least_max_degree"]
    assert [2, 3] in best and [3, 0] in best


def test_the_books_wrong_chapter_5_answers_are_5_3_a_and_b(cli):
    r = cli("check answers/book.toml --json")
    parts = [x for x in r.json["value"] if re.match(r"(ex|example)-5\.(3|4|5|10)$", x["exercise"])]
    wrong = {(x["exercise"], x["part"]) for x in parts if x["status"] not in ("correct", "missing")}
    assert wrong == {("example-5.3", "a"), ("example-5.3", "b")}
    hints = {(x["exercise"], x["part"]): x.get("hint") or "" for x in parts}
    assert all("docs/errata.md#example-53" in hints[k] for k in wrong), hints
    assert np.isclose(-2.2 * 6, -13.2)        # the printed q̈ slope −13.3 is not 6·(−2.2)
