"""Issue 8, items 8 and 9: feedback that names the book's printed wrong answers (with their errata
entry) and the mistakes it used to miss (a reversed triple, a near miss, joint tuples in radians or
180° off, the angles of Rᵀ, θ1′ for θ1, a valid solution the exercise excludes)."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import pytest

from answer_check import _check

ROOT = Path(__file__).resolve().parents[2]
KEY_2_28 = ["[30, 60, 0.8, 40, 50, 20]", "[30, 60, 0.8, -140, -50, -160]",
            "[-117.7958, -60, 0.8, 176.8084, 40.8179, 57.3299]", "[-117.7958, -60, 0.8, -3.1916, -40.8179, -122.6701]"]


def _book() -> dict:
    return tomllib.loads((ROOT / "answers" / "book.toml").read_text(encoding="utf-8"))["answers"]


def _anchors() -> set[str]:
    """GitHub's anchors of the headings of docs/errata.md (lower case, punctuation dropped,
    spaces to hyphens; letters and digits of any script kept)."""
    out = set()
    for line in (ROOT / "docs" / "errata.md").read_text(encoding="utf-8").splitlines():
        m = re.match(r"^#{1,6} (.*)$", line)
        if m:
            out.add("".join(c for c in m.group(1).strip().lower() if c.isalnum() or c in " -_").replace(" ", "-"))
    return out


# ---------------------------------------------------------------- item 8: the book's printed answers

def test_the_books_printed_answers_are_named_with_their_errata_entry(cli):
    """Every part where the book's printed answer is wrong said something generic ("missing: …",
    "the a column has the wrong sign", a hint): now it says it is the book's answer, and why."""
    r = cli(f"check {ROOT / 'answers' / 'book.toml'} --json")
    wrong = [p for p in r.json["value"] if p["status"] not in ("correct", "missing")]
    assert len(wrong) == 20          # chapter 5: example-5.7 / b (table 5.2), example-5.6 / k (5.123), example-5.3 / a, b
    for p in wrong:
        assert p["code"] == "book.printed", p
        assert p["hint"].startswith("this is the book's printed answer, which is wrong: see docs/errata.md#"), p
    parts = {(p["exercise"], p["part"]): p for p in wrong}
    assert "θ = −45°, not 225°" in parts[("example-2.17", "b")]["hint"]
    assert "#example-217--second-zyz-branch" in parts[("example-2.17", "b")]["hint"]
    assert parts[("example-2.17", "b")]["score"] == 0.5          # the right branch keeps its credit
    assert "missing: θ ∈ (−180°, 0°)" in parts[("example-2.17", "b")]["hint"]
    assert "det = −1" in parts[("example-2.3", "a")]["hint"]      # won over the left-handed-frame rule
    assert "√(4² + 8²) = 8.944" in parts[("example-2.15", "a")]["hint"]
    assert "the book multiplied J·F" in parts[("example-4.11", "a")]["hint"]     # not the J·F mistake rule


def test_printed_answer_in_macedonian_and_one_printed_triple_among_right_ones(cli, tmp_path):
    _, parts = _check(cli, tmp_path, {"example-2.15": {"a": "8.93"}}, "--lang mk")
    assert parts[("example-2.15", "a")]["hint"].startswith(
        "ова е одговорот отпечатен во книгата, кој е погрешен: видете docs/errata.md#example-215")
    # the right first RPY triple and the book's second: the second is named, the first counted
    _, parts = _check(cli, tmp_path, {"example-2.19": {"b": ["[97.79, 20.70, 40.90]", "[143.8, 151.4, 240]"]}})
    b = parts[("example-2.19", "b")]
    assert b["status"] == "partial" and b["code"] == "book.printed"
    assert "solution 2: this is the book's printed answer, which is wrong" in b["hint"]
    assert "−82.2°" in b["hint"]


def test_an_answer_from_the_books_misprinted_data_is_named(cli, tmp_path):
    """Example 2.7 computed with the column (2.70) prints, [7 3 2 1]ᵀ, instead of P = (4, 2, 6)."""
    _, parts = _check(cli, tmp_path, {"example-2.7": {"b": "[-2, -1, -3]"}, "example-2.9": {"b": "[-4, 0, -2]"}})
    for eid in ("example-2.7", "example-2.9"):
        p = parts[(eid, "b")]
        assert p["status"] == "incorrect" and p["code"] == "book.misprint", p
        assert p["hint"].startswith("this is what the book's misprinted data give: see docs/errata.md#"), p
        assert "P = (4, 2, 6)" in p["hint"]


def test_printed_fields_agree_with_answers_book_toml(bank):
    """A part has `printed` exactly where the book's printed answer (answers/book.toml) is not
    correct, and it holds that very answer; `why` in en and mk; `misprint` never where the
    book's own answer is wrong."""
    from robocalc.checker.answers import read_answer_file
    from robocalc.checker.grading import grade_submission

    sub = read_answer_file(str(ROOT / "answers" / "book.toml"), bank)
    res = grade_submission(sub, bank, answered_only=True)
    wrong = {(p.exercise, p.part) for p in res.parts if p.verdict.status not in ("correct", "missing")}
    book = _book()
    printed = {}
    for eid, ex in bank.items():
        for part in ex.parts:
            for field in ("printed", "misprint"):
                spec = part.options.get(field)
                if spec is not None:
                    assert set(spec) == {"answer", "errata", "why"}, (eid, part.id, field)
                    assert set(spec["why"]) == {"en", "mk"} and all(spec["why"].values()), (eid, part.id)
                    if field == "printed":
                        printed[(eid, part.id)] = spec["answer"]
    assert set(printed) == wrong
    for (eid, pid), answer in printed.items():
        assert answer == book[eid][pid], (eid, pid)
    misprinted = {(e, p.id) for e, ex in bank.items() for p in ex.parts if "misprint" in p.options}
    assert misprinted == {("example-2.7", "b"), ("example-2.9", "b")} and not misprinted & wrong


def test_a_misprint_answer_is_not_the_key(bank):
    from robocalc.checker.grading import grade_exercise

    parts = [(eid, ex, part) for eid, ex in bank.items() for part in ex.parts if "misprint" in part.options]
    assert len(parts) == 2
    for eid, ex, part in parts:
        [r] = [r for r in grade_exercise(ex, {part.id: part.options["misprint"]["answer"]}, bank) if r.part == part.id]
        assert r.verdict.status == "incorrect" and r.verdict.code == "book.misprint", (eid, r.verdict)


def test_errata_anchors_of_the_bank_exist(bank):
    anchors = _anchors()
    assert "example-217--second-zyz-branch-θ-printed-225-correct-45" in anchors
    used = {(eid, p.id): p.options[f]["errata"] for eid, ex in bank.items() for p in ex.parts
            for f in ("printed", "misprint") if f in p.options}
    assert len(used) == 22          # chapter 5: example-5.7 / b, example-5.6 / k, example-5.3 / a, b
    missing = {k: a for k, a in used.items() if a not in anchors}
    assert not missing, missing


# ---------------------------------------------------------------- item 9: named mistakes it missed

def test_a_reversed_angle_triple_is_called_reversed_not_another_convention(cli, tmp_path):
    _, parts = _check(cli, tmp_path, {"2.4": {"b": ["[0, 49.99, 35]", "[180, 130.01, -145]"]}})
    b = parts[("ex-2.4", "b")]
    assert "solution 1: the angles are in the reverse order" in b["hint"], b
    assert "fixed axes" not in b["hint"]


def test_a_near_miss_says_how_near_and_the_usual_cause(cli, tmp_path):
    _, parts = _check(cli, tmp_path, {"example-2.20": {"a": "5.03"},
                                      "example-2.17": {"b": ["[30.1, 45, 60]", "[-150, -45, -120]"]}})
    a = parts[("example-2.20", "a")]
    assert a["details"]["near_miss"] is True and a["code"] == "near_miss"
    assert "1.2× the tolerance" in a["hint"] and "4 or more significant digits" in a["hint"]
    b = parts[("example-2.17", "b")]
    assert "solution 1: a near miss" in b["hint"] and "rounded too early" in b["hint"], b
    # a transform with the right rotation: which part is near stays said
    _, parts = _check(cli, tmp_path, {"example-2.4": {"a": "[0 0 -1 10.3; 1 0 0 10; 0 -1 0 10; 0 0 0 1]"}})
    a = parts[("example-2.4", "a")]
    # (the rotation is the given F's, so it earns nothing: issue 8 item 5)
    assert a["status"] == "incorrect" and a["hint"].startswith("the rotation is right")
    assert "rotation of the given F" in a["hint"] and "3.46× the tolerance" in a["hint"]
    _, parts = _check(cli, tmp_path, {"example-2.20": {"a": "5.03"}}, "--lang mk")
    assert "значајни цифри" in parts[("example-2.20", "a")]["hint"]


def test_joint_tuples_get_the_radians_and_180_degree_checks_revolute_entries_only(cli, tmp_path):
    """IK answers of R and P joints (the Stanford arm): radians for degrees and one angle 180°
    off were "matches no branch"; d3, a length, is never converted."""
    rad = "[0.5236, 1.0472, 0.8, 0.6981, 0.8727, 0.3491]"          # branch 1 in radians, d3 = 0.8
    off = "[30, 60, 0.8, 220, 50, 20]"                               # θ4 + 180°
    _, parts = _check(cli, tmp_path, {"example-2.28": {"a": [rad] + KEY_2_28[1:]}})
    a = parts[("example-2.28", "a")]
    assert "solution 1: radians given where degrees were meant" in a["hint"], a
    _, parts = _check(cli, tmp_path, {"example-2.28": {"a": [off] + KEY_2_28[1:]}})
    assert "solution 1: angle 4 is off by 180°" in parts[("example-2.28", "a")]["hint"]
    # a prismatic entry is no angle: 0.8 + 180 or 0.8 read in radians is not a quadrant/unit slip
    _, parts = _check(cli, tmp_path, {"example-2.28": {"a": ["[30, 60, 180.8, 40, 50, 20]"] + KEY_2_28[1:]}})
    assert "180°" not in parts[("example-2.28", "a")]["hint"]


def test_the_angles_of_r_transposed_are_named(cli, tmp_path):
    _, parts = _check(cli, tmp_path, {"example-2.17": {"b": ["[-60, -45, -30]", "[120, 45, 150]"]}})
    assert "the angles of Rᵀ (the inverse rotation)" in parts[("example-2.17", "b")]["hint"]


def test_theta1_prime_given_for_theta1_is_named(cli, tmp_path):
    """Example 2.20: θ1′ = atan2(−r12, r22) is the angle of the whole rotation; θ1 = θ1′ − α."""
    _, parts = _check(cli, tmp_path, {"example-2.20": {"d": ["[-47.0155, 9.9625, 78.7585]",
                                                             "[165, 170.0375, -101.2415]"]}})
    d = parts[("example-2.20", "d")]
    assert d["status"] == "partial" and "solution 2: this is θ1′" in d["hint"] and "θ1 = θ1′ − α" in d["hint"], d


def test_a_valid_solution_the_exercise_excludes_is_named_with_the_reason(cli, tmp_path):
    """The Stanford arm with the slide reversed (d3 < 0) reaches the pose, but the exercise asks
    for d3 ≥ 0: that was "1 given solution matches no branch"."""
    _, parts = _check(cli, tmp_path, {"example-2.28": {"a": KEY_2_28 + ["[30, -120, -0.8, 140, 130, -160]"]}})
    a = parts[("example-2.28", "a")]
    assert a["status"] == "partial" and a["code"] == "set.excluded" and a["details"]["excluded"] == [5], a
    assert "solution 5 is a valid solution, but the exercise excludes it: the exercise asks for d3 ≥ 0" in a["hint"]
    assert "matches no branch" not in a["hint"]
    # a tuple that reaches nothing is still "matches no branch"
    _, parts = _check(cli, tmp_path, {"example-2.28": {"a": KEY_2_28 + ["[30, -120, -0.8, 10, 20, 30]"]}})
    assert "1 given solution matches no branch" in parts[("example-2.28", "a")]["hint"]
    _, parts = _check(cli, tmp_path, {"example-2.28": {"a": KEY_2_28 + ["[30, -120, -0.8, 140, 130, -160]"]}},
                      "--lang mk")
    assert "е валидно решение, но задачата го исклучува: задачата бара d3 ≥ 0" in parts[("example-2.28", "a")]["hint"]


@pytest.fixture
def bank():
    from robocalc.checker.bank import load_bank

    return load_bank()
