"""Chapter 5, §5.6 in docs/errata.md (issue 12 item 7): table 5.2's angle columns. The entry exists
in the house format, its command shows what it claims (the correct table on both branches, the
printed columns as a joint-space cubic that leaves the line by 0.634 m at row 6), and
answers/book.toml's table 5.2 grades as exactly that erratum."""

from __future__ import annotations

import re
import shlex

import numpy as np
from errata_check import chapter, entry, show_it

CH5 = chapter(5)
HEAD = r"^### Example 5\.7 — table 5\.2: the angle columns are a joint-space cubic across two elbow branches"


def _entry() -> str:
    return entry(HEAD, CH5)


def test_the_entry_has_the_house_fields():
    e = _entry()
    for field in ("**Book**", "**Correct**", "**Evidence**", "**Show it**", "**Key**"):
        assert f"- {field}" in e, field
    assert re.search(r"^- \*\*Book\*\* \(seed lines 5282–5312\)", e, re.M)
    assert "- **Key**: example-5.7 / b" in e
    # ch5-review item 2: the entry says which deviation is which
    assert "0.2261" in e and "0.064" in e and "|Δy|" in e


def _show_it() -> str:
    return show_it(_entry())


def test_the_command_shows_the_correct_table_and_the_printed_columns_deviation(cli):
    line = _show_it()
    assert "--compare-joint-space" in line and "--branch all" in line
    r = cli(" ".join(shlex.quote(a) for a in shlex.split(line)) + " --json")
    assert r.code == 0, r.err
    first, second = r.json["value"]
    def col(v, name):
        i = v["columns"].index(name)
        return np.array([row[i] for row in v["rows"]])
    # row 6 (x = 0) of each branch, to the printed inputs' 0.01°
    assert abs(col(first["value"], "θ1")[5] - 43.08) < 0.011 and abs(col(first["value"], "θ2")[5] - 93.84) < 0.011
    assert abs(col(second["value"], "θ1")[5] - 136.92) < 0.011
    c = first["value"]["compare_joint_space"]
    assert np.allclose(col(c, "θ1"), [30, 33.36, 42.48, 55.92, 72.24, 90, 107.76, 124.08, 137.52, 146.64, 150],
                       atol=0.006)
    assert abs(c["max_to_line"] - 0.634) < 5e-4 and int(np.argmax(col(c, "to_line"))) == 5
    assert col(c, "θ2")[0] > 0 > col(c, "θ2")[-1]            # two elbow branches


def test_book_toml_grades_table_5_2_as_the_erratum(cli):
    r = cli("check answers/book.toml --json")
    parts = {(x["exercise"], x["part"]): x for x in r.json["value"] if x["exercise"] in ("example-5.7", "ex-5.7")}
    assert parts[("example-5.7", "a")]["status"] == "correct"
    b = parts[("example-5.7", "b")]
    assert b["status"] == "incorrect" and "docs/errata.md#example-57--table-52" in (b.get("hint") or "")
