"""The chapter-4 sample submission (answers/samples/09) through `robocalc check`, as a user runs it:
beyond the verdicts (test_samples.py reads its `# expect:` lines), the feedback names the
chapter's typical mistakes by their codes, in English and in Macedonian (issue 11): J·F for JᵀF
(4.11), the book's τ1 without its Coriolis term (4.2) and element-wise bounds (4.8) — the book's own
printed errors, named with their errata entry —, a wrong sign of gravity, the pivot inertia of a
rod about its centre, p × f for f × p. 01-all-right answers the same exercises right."""

from __future__ import annotations

from pathlib import Path

import pytest

SAMPLES = Path(__file__).resolve().parents[2] / "answers" / "samples"
DYNAMICS = SAMPLES / "09-ch4-dynamics.toml"
RIGHT = SAMPLES / "01-all-right.toml"

# part -> (code, the words of the feedback in en, in mk)
MISTAKES = {
    ("example-4.11", "a"): ("book.printed", "the book multiplied J·F", "книгата пресметала J·F"),
    ("example-4.2", "a"): ("book.printed", "a missing Coriolis/centrifugal term", "недостасува Кориолисов/центрифугален член"),
    ("example-4.8", "a"): ("book.printed", "bound the eigenvalues of M", "ги ограничуваат сопствените вредности на M"),
    ("ex-4.3", "b"): ("alt.the_sign_of_gravity", "the gravity term has the wrong sign", "гравитацискиот член има погрешен знак"),
    ("example-4.4", "b"): ("alt.the_pivot_inertia_m2l2²_3_used_about_link_2_s_centre",
                           "inertia about its centre is m2l2²/12", "инерцијата на сегментот 2 околу тежиштето е m2l2²/12"),
    ("ex-4.6", "a"): ("alt.p_f_instead_of_f_p", "(4.180) uses f × p", "(4.180) користи f × p"),
}
ERRATA = {("example-4.11", "a"): "example-411--", ("example-4.2", "a"): "example-42--missing-coriolis",
          ("example-4.8", "a"): "example-48--element-wise"}


def _parts(cli, path, lang="en", code=1):
    r = cli(f"check {path} --json --lang {lang}")
    assert r.code == code, r.err
    return {(x["exercise"], x["part"]): x for x in r.json["value"]}


@pytest.mark.parametrize("lang", ["en", "mk"])
def test_the_typical_mistakes_of_chapter_4_are_named(cli, lang):
    p = _parts(cli, DYNAMICS, lang)
    for part, (code, en, mk) in MISTAKES.items():
        x = p[part]
        assert x["status"] == "incorrect" and x["code"] == code and x["details"]["mistake"] == code, part
        assert (en if lang == "en" else mk) in x["message"] + x.get("hint", ""), (part, x.get("hint"))
    for part, anchor in ERRATA.items():
        assert "docs/errata.md#" + anchor in p[part]["hint"], part
    if lang == "mk":       # no English left in the Macedonian feedback of these parts
        for part in MISTAKES:
            assert "the book" not in p[part].get("hint", "") and "wrong sign" not in p[part].get("hint", ""), part


def test_the_rest_of_09_is_right_and_01_answers_the_same_exercises_right(cli):
    p = _parts(cli, DYNAMICS)
    right = {k for k, x in p.items() if x["status"] == "correct"}
    assert right == set(p) - set(MISTAKES) and len(right) == 13
    # the book's notation (C2, S12, dq1, ddq1) and arrays of strings for the matrices
    assert {("example-4.2", "c"), ("example-4.4", "d"), ("ex-4.3", "c"), ("ex-4.8", "a")} <= right
    q = _parts(cli, RIGHT, code=0)
    assert set(p) <= set(q) and all(q[k]["status"] == "correct" for k in p)
    assert all(q[k].get("code") in (None, "accepted") for k in MISTAKES)
