"""Grading one submission: per-part verdicts, totals, ECF, bank alternatives, accepted readings,
warnings for unknown keys, and the check/key commands through the CLI."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from robocalc.checker.answers import build_submission, dump_answer_file
from robocalc.checker.bank import load_bank
from robocalc.checker.grading import grade_submission

from answer_check import _check
from reference import key_differences

BANK = Path(__file__).parents[1] / "data" / "checker" / "bank"
T_KEY = "[0 -1 0 5; -1 0 0 0; 0 0 -1 -5; 0 0 0 1]"
D_KEY = ["[-26.568, 52.236, 99.230]", "[153.432, -52.236, -80.770]"]


@pytest.fixture
def bank(monkeypatch):
    monkeypatch.setenv("ROBOCALC_EXERCISES", str(BANK))
    return load_bank(BANK)


def grade(bank, answers, **kw):
    sub = build_submission({"student": {"id": "s1"}, "answers": answers}, "s1.toml", bank)
    res = grade_submission(sub, bank, answered_only=True, **kw)
    return {p.column: p.verdict for p in res.parts}, res


def test_all_right_scores_full(bank):
    v, res = grade(bank, {"ex-9.1": {"a": T_KEY, "b": "[0, 3, 0]", "c": "30", "d": D_KEY}})
    assert all(x.ok for x in v.values()), v
    assert res.score == res.max_score == 4 and res.status == "correct"


def test_missing_part_is_missing_not_wrong(bank):
    v, res = grade(bank, {"ex-9.1": {"a": T_KEY}})
    assert v["ex-9.1.b"].status == "missing" and v["ex-9.1.c"].status == "missing"
    assert res.score == 1 and res.max_score == 4


def test_error_carried_forward(bank):
    wrong_T = "[1 0 0 1; 0 1 0 2; 0 0 1 3; 0 0 0 1]"
    # b consistent with the student's own (wrong) a: P + (1, 2, 3)
    v, _ = grade(bank, {"ex-9.1": {"a": wrong_T, "b": "[-2, 7, -2]"}})
    assert v["ex-9.1.a"].status == "incorrect"
    assert v["ex-9.1.b"].ok and v["ex-9.1.b"].code == "ecf" and "consistent with your (a)" in v["ex-9.1.b"].message
    # inconsistent b gets nothing
    v, _ = grade(bank, {"ex-9.1": {"a": wrong_T, "b": "[9, 9, 9]"}})
    assert v["ex-9.1.b"].status == "incorrect"
    # a invalid: b graded against the key only
    v, _ = grade(bank, {"ex-9.1": {"a": "[1 2", "b": "[-2, 7, -2]"}})
    assert v["ex-9.1.a"].status == "invalid" and v["ex-9.1.b"].status == "incorrect"


def test_bank_alternative_named_with_message_and_credit(bank):
    key = bank.key("ex-9.1")
    from robocalc.checker.bank import compute_alternatives

    alt = compute_alternatives(bank["ex-9.1"], bank["ex-9.1"].part("a"))["rules swapped"]
    text = "[" + "; ".join(" ".join(repr(float(x)) for x in row) for row in alt) + "]"
    assert not np.allclose(alt, key["a"])
    v, _ = grade(bank, {"ex-9.1": {"a": text}})
    a = v["ex-9.1.a"]
    assert a.code == "alt.rules_swapped" and a.hint.startswith("fixed steps pre-multiply")
    assert a.status == "partial" and a.score == 0.25


def test_accepted_reading_and_part_hint(bank):
    v, _ = grade(bank, {"ex-9.2": {"a": "3", "b": "да"}})
    assert v["ex-9.2.a"].ok and "the other reading" in v["ex-9.2.a"].message
    assert v["ex-9.2.b"].ok
    v, _ = grade(bank, {"ex-9.1": {"c": "35"}})
    assert v["ex-9.1.c"].hint == "Think of the right triangle."


def test_missing_branch_named_by_label(bank):
    v, _ = grade(bank, {"ex-9.1": {"d": D_KEY[:1]}})
    d = v["ex-9.1.d"]
    assert d.status == "partial" and d.score == 0.5 and "θ < 0" in d.hint


def test_unknown_keys_warned_with_closest(bank):
    sub = build_submission({"answers": {"ex-9.11": {"a": "1"}, "ex-9.2": {"aa": "1", "b": "yes"}}}, "x.toml", bank)
    text = " ".join(sub.warnings)
    assert "'ex-9.11'" in text and "Did you mean 'ex-9.1'?" in text
    assert "no part 'aa'" in text and "Did you mean 'a'?" in text


def test_exercise_spelling_resolved(bank):
    sub = build_submission({"answers": {"9.2": {"a": "2"}}}, "x.toml", bank)
    assert "ex-9.2" in sub.answers and not sub.warnings


def test_not_gradable_exercise_is_skipped_with_note(bank):
    sub = build_submission({"answers": {"ex-9.3": {"a": "1"}}}, "x.toml", bank)
    res = grade_submission(sub, bank, answered_only=True)
    assert res.parts == [] and "a drawing" in res.warnings[0]


def test_time_bound_on_an_answer():
    import time

    from robocalc.checker.answers import deadline
    from robocalc.errors import LimitError

    t0 = time.monotonic()
    with pytest.raises(LimitError):
        with deadline(0.2):
            while True:
                pass
    assert time.monotonic() - t0 < 2


def test_time_bound_counts_cpu_time_not_waiting():
    """A loaded machine must not change a verdict: the bound is the answer's CPU time."""
    import time

    from robocalc.checker.answers import deadline

    with deadline(0.2):
        time.sleep(0.4)          # waiting (as under load) is not work: no LimitError


# ---------------------------------------------------------------- through the CLI

def write(tmp_path, answers, name="a.toml", student=None):
    p = tmp_path / name
    p.write_text(dump_answer_file(answers, student or {"id": name}), encoding="utf-8")
    return str(p)


def test_check_table_json_and_exit_codes(cli, bank, tmp_path):
    good = write(tmp_path, {"ex-9.1": {"a": T_KEY, "b": "[0, 3, 0]", "c": "30", "d": D_KEY}})
    r = cli(f"check {good}")
    assert r.code == 0, r.err
    assert "correct" in r.out and "total: 4 / 4" in r.out
    bad = write(tmp_path, {"ex-9.1": {"a": T_KEY, "c": "0.5236"}}, "b.toml")
    r = cli(f"check {bad} --json")
    assert r.code == 1
    rows = {x["part"]: x for x in r.json["value"]}
    assert rows["c"]["status"] == "incorrect" and "looks like radians" in rows["c"]["hint"]
    assert {"metric", "error", "threshold", "near_miss"} <= set(rows["c"]["details"])
    assert rows["b"]["status"] == "missing"           # every part of an answered exercise
    assert r.json["meta"]["score"] == 1 and r.json["meta"]["max"] == 4
    r = cli(f"check {good} --exercise ex-9.2")
    assert r.code == 1 and "missing" in r.out
    r = cli(f"check {tmp_path / 'nope.toml'}")
    assert r.code == 2 and r.err.count("\n") == 1


def test_check_stdin_and_macedonian(cli, bank):
    text = dump_answer_file({"ex-9.1": {"c": "29"}})
    r = cli("check - --lang mk", stdin=text)
    assert r.code == 1 and "неточно" in r.out


def test_key_then_check_is_all_correct_on_the_test_bank(cli, bank, tmp_path):
    out = tmp_path / "key.toml"
    r = cli(f"key --out {out}")
    assert r.code == 0, r.err
    r2 = cli(f"check {out}")
    assert r2.code == 0, r2.out + r2.err
    assert "ex-9.3" not in out.read_text()
    again = tmp_path / "key2.toml"
    cli(f"key --out {again}")
    assert out.read_bytes() == again.read_bytes()


def test_the_real_bank_key_grades_100_percent(cli, tmp_path):
    out = tmp_path / "key.toml"
    r = cli(f"key --out {out}")
    assert r.code == 0, r.err
    r = cli(f"check {out} --json")
    bad = [x for x in r.json["value"] if x["status"] != "correct"]
    assert r.code == 0 and not bad, bad


def test_repo_key_file_is_current(cli):
    # compared by value: the key's last digits may differ on another CPU (numpy's trigonometry)
    repo = Path(__file__).resolve().parents[2] / "answers" / "key.toml"
    r = cli("key")
    assert r.code == 0
    assert repo.exists(), "run: robocalc key --out answers/key.toml"
    diff = key_differences(repo.read_text(encoding="utf-8"), r.out)
    assert not diff, "answers/key.toml is stale (robocalc key --out answers/key.toml): " + "; ".join(diff[:5])


def test_key_freshness_check_sees_one_edited_value(cli):
    repo = (Path(__file__).resolve().parents[2] / "answers" / "key.toml").read_text(encoding="utf-8")
    fresh = cli("key").out
    # last-bit noise is tolerated ...
    noisy = re.sub(r"4\.29289321881\b", "4.29289321882", repo, count=1)
    assert noisy != repo and not key_differences(noisy, fresh, rel=1e-9)
    # ... a changed answer is not
    stale = repo.replace("4.29289321881", "4.29389321881", 1)
    assert stale != repo
    diff = key_differences(stale, fresh)
    assert len(diff) == 1 and "ex-2.1" in diff[0]
    # nor a changed text, a dropped part, or a dropped branch
    assert key_differences(repo.replace('f = "infinite"', 'f = "finite"', 1), fresh)
    assert key_differences(repo.replace('b = "no"\n', "", 1), fresh)


def test_key_is_written_to_twelve_significant_digits(cli):
    import tomllib

    nums = re.findall(r"[-+]?\d+\.\d+(?:e[-+]?\d+)?", cli("key").out)
    assert nums and max(len(re.sub(r"[-+.]|e.*", "", n).lstrip("0")) for n in nums) <= 12
    a = tomllib.loads(cli("key").out)["answers"]["ex-2.2"]["a"]   # |p| = √29 (exercise 2.2)
    assert len(a) <= 13 and math.isclose(float(a), math.sqrt(29), rel_tol=1e-11)


def test_ik_tuple_verified_by_forward_kinematics(bank):
    # the key lists two branches; a third real branch reaches the same tip and fills a slot
    v, _ = grade(bank, {"ex-9.4": {"a": ["[30, 20, 50]", "[-150, 160, -50]"]}})
    assert v["ex-9.4.a"].ok, v["ex-9.4.a"]
    v, _ = grade(bank, {"ex-9.4": {"a": ["[30, 20, 50]", "[-150, 150, -50]"]}})
    assert v["ex-9.4.a"].status == "partial" and "elbow up" in v["ex-9.4.a"].hint


# ---------------------------------------------------------------- regressions from grading realistic submissions

def test_check_of_a_file_with_nothing_to_grade_says_so(cli, tmp_path):
    """An empty file said "0 of 0 parts not correct"; an answer to an exercise graded by hand
    (1.7) was silently dropped."""
    f = tmp_path / "empty.toml"
    f.write_text("", encoding="utf-8")
    r = cli(f"check {f}")
    assert r.code == 1 and "no answers to exercises of the bank" in r.err and "0 of 0" not in r.err
    g = tmp_path / "sketch.toml"
    g.write_text('[answers."1.7"]\na = "a circle"\n[answers."2.4"]\na = "[4, 6, 9]"\n', encoding="utf-8")
    r = cli(f"check {g}")
    assert r.code == 1 and "ex-1.7 is not graded automatically" in r.err and "1 of 2 parts" in r.err
    r = cli(f"check {g} --exercise 1.7 --lang mk")
    assert r.code == 1 and "не се оценува автоматски" in r.err and "нема одговори" in r.err



def test_part_names_and_choices_as_students_write_them(cli, tmp_path):
    """The Macedonian statement numbers parts (а), (б): a Cyrillic "а" or "(б)" was an unknown
    part (answer ignored, no suggestion); a choice written as its text ("6", "бесконечно многу")
    was invalid."""
    f = tmp_path / "a.toml"
    f.write_text('[answers."1.3"]\n"а" = "не"\n"(б)" = "да"\n[answers."1.1"]\nf = "бесконечно многу"\n'
                 '[answers."1.4"]\nA = "yes"\nb = "infinitely many (redundant arm)"\n', encoding="utf-8")
    r = cli(f"check {f} --json")
    parts = {(p["exercise"], p["part"]): p for p in r.json["value"]}
    assert r.code == 0 and "warning" not in r.err, r.err
    assert {k: p["status"] for k, p in parts.items()} == {
        ("ex-1.1", "f"): "correct", ("ex-1.3", "a"): "correct", ("ex-1.3", "b"): "correct",
        ("ex-1.4", "a"): "correct", ("ex-1.4", "b"): "correct"}
    _, parts = _check(cli, tmp_path, {"1.1": {"f": "6"}})
    assert parts[("ex-1.1", "f")]["status"] == "incorrect"



def test_cyrillic_part_letters_follow_the_macedonian_alphabet():
    from robocalc.checker.answers import part_alias
    assert [part_alias(x) for x in ("а", "б", "в", "г", "д", "ѓ", "(Б)", "е", "с")] == \
        ["a", "b", "c", "d", "e", "f", "b", "e", "c"]



def test_named_mistakes_cut_by_a_time_bound_are_not_cached(monkeypatch):
    """The bank's typical mistakes are computed lazily inside an answer's time bound; a timeout
    was cached as "no named mistakes" for every later student of that process."""
    from robocalc.checker import bank as bank_mod
    from robocalc.checker import grading
    from robocalc.errors import LimitError

    bank = bank_mod.load_bank()
    ex = bank["example-2.7"]
    part = ex.parts[0]
    grading._NAMED.clear()
    real = bank_mod.compute_alternatives
    monkeypatch.setattr(bank_mod, "compute_alternatives", lambda e, p: (_ for _ in ()).throw(LimitError("time")))
    assert grading._alternatives(bank_mod, ex, part) == {}
    monkeypatch.setattr(bank_mod, "compute_alternatives", real)
    assert grading._alternatives(bank_mod, ex, part)          # computed now, not the cached {}
    grading._NAMED.clear()

