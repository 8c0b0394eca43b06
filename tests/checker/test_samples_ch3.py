"""The chapter-3 sample submissions (answers/samples/07, 08) through `robocalc check`, as a user
runs it: beyond the verdicts (test_samples.py reads their `# expect:` lines), the feedback names
the reading that was accepted (3.2 ᵀd, 3.4 post-multiplied, 3.5 exact recipe) and the chapter's
named mistakes by their codes, in English and in Macedonian (issue 10 item 2)."""

from __future__ import annotations

from pathlib import Path

import pytest

SAMPLES = Path(__file__).resolve().parents[2] / "answers" / "samples"
READINGS = SAMPLES / "07-ch3-readings.toml"
JACOBIANS = SAMPLES / "08-ch3-jacobians.toml"


def _parts(cli, path, lang="en"):
    r = cli(f"check {path} --json --lang {lang}")
    assert r.code == 1, r.err
    return {(x["exercise"], x["part"]): x for x in r.json["value"]}


def test_readings_are_accepted_and_named(cli):
    p = _parts(cli, READINGS)
    for part, reading in [(("ex-3.2", "a"), "relative to T (ᵀd)"), (("ex-3.4", "a"), "relative to T1 (T2 = T1·Q')"),
                          (("ex-3.4", "d"), "relative to T1 (ᵀδ)"),
                          (("ex-3.5", "b"), "point-velocity Jacobian (exact recipe)")]:
        assert p[part]["status"] == "correct" and p[part]["code"] == "accepted", part
        assert reading in p[part]["message"], part
    # the key's own reading (d, δ in the reference frame; the book's recipe) is not flagged
    for part in [("ex-3.2", "b"), ("ex-3.5", "a"), ("ex-3.5", "c")]:
        assert p[part]["status"] == "correct" and p[part].get("code") is None, part


def test_named_mistakes_of_chapter_3(cli):
    p = _parts(cli, READINGS)
    want = {("ex-3.2", "c"): ("alt.δ_relative_to_the_reference_frame", "relative to T the operator is T⁻¹·dT"),
            ("ex-3.4", "b"): ("alt.q_instead_of_δ", "subtract the identity"),
            ("ex-3.4", "c"): ("alt.p2_p1", "motion of the origin"),
            ("ex-3.7a", "a"): ("alt.the_z_i_1_rule_on_modified_d_h_frames", "det J = −S5")}
    for part, (code, text) in want.items():
        assert p[part]["status"] == "incorrect" and p[part]["code"] == code, part
        assert p[part]["details"]["mistake"] == code and text in p[part]["message"] + p[part].get("hint", ""), part
    q = _parts(cli, JACOBIANS)
    for part, code in [(("example-3.3", "a"), "alt.rotations_first_δ_d"),
                       (("example-3.14", "c"), "alt.rows_in_the_other_order_j_ω_j_v"),
                       (("ex-3.1", "b"), "alt.only_dt"),
                       (("ex-3.6", "b"), "alt.the_transpose_instead_of_the_inverse"),
                       (("ex-3.6", "d"), "alt.θ2_measured_from_x0_absolute_angles")]:
        assert q[part]["status"] == "incorrect" and q[part]["code"] == code, part
    # the book's notation (S1, C12) and its printed 2 decimals (example 3.13) are right
    for part in [("ex-3.6", "a"), ("example-3.14", "a"), ("example-3.13", "a"), ("example-3.13", "b"),
                 ("example-3.17", "a")]:
        assert q[part]["status"] == "correct", part


@pytest.mark.parametrize("part, reading", [(("ex-3.2", "a"), "во однос на T (ᵀd)"),
                                           (("ex-3.4", "a"), "во однос на T1 (T2 = T1·Q')"),
                                           (("ex-3.5", "b"), "J читан како Јакобијанот на брзината на точка од §3.7 (точен рецепт)")])
def test_the_reading_is_named_in_macedonian(cli, part, reading):
    # the accepted reading was printed in English inside the Macedonian feedback
    p = _parts(cli, READINGS, "mk")
    assert "прифатено толкување: " + reading in p[part]["message"]
    assert "relative to" not in p[part]["message"] and "recipe" not in p[part]["message"]
