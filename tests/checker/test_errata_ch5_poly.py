"""Chapter 5 (one polynomial per joint) in docs/errata.md: the (5.17) and (5.28) matrix rows, the
missing t_f of example 5.4, the °/s of exercise 5.5 and the unitless t_i of exercise 5.8 — each entry
has the house fields, and its `Show it` command shows what the entry claims."""

from __future__ import annotations

import re
import shlex

import numpy as np
import pytest
from errata_check import chapter, entry, show_it

CH5 = chapter(5)

ITEMS = {
    "(5.17)": r"^### Example 5\.2, \(5\.17\) — matrix row 3",
    "(5.28)": r"^### Example 5\.4, \(5\.28\) — t_f missing",
    "ex 5.5": r"^### Exercise 5\.5 — accelerations printed in °/s",
    "ex 5.8": r"^### Exercise 5\.8 — t_i = 2 printed without a unit",
}


def _entry(pattern: str) -> str:
    return entry(pattern, CH5)


def _show(item: str) -> str:
    return show_it(_entry(ITEMS[item]))


@pytest.mark.parametrize("item", list(ITEMS))
def test_every_entry_has_the_house_fields(item):
    e = _entry(ITEMS[item])
    for field in ("**Book**", "**Correct**", "**Evidence**", "**Show it**", "**Key**"):
        assert f"- {field}" in e, (item, field)


def _json(cli, item):
    r = cli(_show(item) + " --json")
    assert r.code == 0, r.err
    return r.json


def test_5_17_row_3_is_1_5_25_125(cli):
    j = _json(cli, "(5.17)")
    assert j["meta"]["system"]["A"][2] == [1, 5, 25, 125]
    assert j["value"]["joints"][0]["segments"][0]["exact"] == ["30", "0", "27/5", "-18/25"]


def test_5_28_rows_4_to_6_with_t_f_1(cli):
    j = _json(cli, "(5.28)")
    A = j["meta"]["system"]["A"]
    assert A[3:] == [[1, 1, 1, 1, 1, 1], [0, 1, 2, 3, 4, 5], [0, 0, 2, 6, 12, 20]]
    assert np.allclose(j["value"]["joints"][0]["segments"][0]["coeffs"], [5, 0, 0, -100, 150, -60])


def test_exercise_5_5_with_degrees_per_second_squared(cli):
    seg = _json(cli, "ex 5.5")["value"]["joints"][0]["segments"][0]
    assert seg["exact"] == ["0", "0", "5", "190/9", "-100/9", "40/27"]


def test_exercise_5_8_in_seconds_local_and_global(cli):
    seg = _json(cli, "ex 5.8")["value"]["joints"][0]["segments"][0]
    assert np.allclose(seg["coeffs"], [10, -20, 150, -110])
    assert np.allclose(seg["coeffs_global"], [1530, -1940, 810, -110])
    assert "q(t) = -110t³ + 810t² - 1940t + 1530" in cli(_show("ex 5.8")).out


def test_show_it_commands_parse_as_a_shell_line():
    for item in ITEMS:
        assert shlex.split(_show(item))[0] == "traj"


def test_the_chapter_5_entries_go_in_the_order_of_the_book():
    """By the first seed line each entry's Book field cites (the entries came from four areas)."""
    from errata_check import assert_complete, first_seed_line, headings

    firsts = []
    for h in headings(CH5):
        e = entry("^" + re.escape(h) + "$", CH5)
        assert_complete(e, h)
        firsts.append(first_seed_line(e))
    assert None not in firsts and firsts == sorted(firsts), firsts
