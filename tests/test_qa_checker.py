"""QA of the exercise bank and the checker: regressions of bugs found by grading realistic
student answers and instructor batches (one test per bug, through the CLI where natural)."""

from __future__ import annotations

import json

from robocalc.checker.answers import dump_answer_file


def _check(cli, tmp_path, answers, *extra):
    f = tmp_path / "answers.toml"
    f.write_text(dump_answer_file(answers, {"id": "s1"}), encoding="utf-8")
    r = cli(f"check {f} --json " + " ".join(extra))
    return r, {(p["exercise"], p["part"]): p for p in r.json["value"]}


_ROUNDED = {          # every number to 3 significant figures, as a student rounds
    ("ex-2.2", "b"): ["[42.0, 33.7]", "[-42.0, 214]"],
    ("example-2.16", "b"): ["[60.8, 63.4]", "[-60.8, 243]"],
    ("example-2.19", "b"): ["[97.8, 20.7, 40.9]", "[-82.2, 159, -139]"],
    ("example-2.26", "c"): ["[127, 5.00]"],
    ("example-2.27", "a"): ["[30.0, 20.0, 50.0]", "[30.0, 62.4, -50.0]", "[-150, 160, -50.0]", "[-150, 118, 50.0]"],
    ("example-2.28", "a"): ["[30.0, 60.0, 0.800, 40.0, 50.0, 20.0]", "[30.0, 60.0, 0.800, -140, -50.0, -160]",
                            "[-118, -60.0, 0.800, 177, 40.8, 57.3]", "[-118, -60.0, 0.800, -3.19, -40.8, -123]"],
    ("example-2.6", "a"): "[0.333, -0.667, -0.667], 73.7deg",
}


def test_answers_correctly_rounded_to_three_significant_figures_are_right(cli, tmp_path):
    """213.69° written 214 (3 s.f.) is correctly rounded: in an angle triple compared through its
    rotation, a joint tuple, an IK solution set; the axis-angle of example 2.6 to 3 s.f. too."""
    answers: dict = {}
    for (eid, pid), v in _ROUNDED.items():
        answers.setdefault(eid, {})[pid] = v
    _, parts = _check(cli, tmp_path, answers)
    for k in _ROUNDED:
        assert parts[k]["status"] == "correct", parts[k]


def test_angles_rounded_too_coarsely_or_clearly_wrong_still_fail(cli, tmp_path):
    # two significant figures are not enough; one degree off is wrong, however it is written
    _, parts = _check(cli, tmp_path, {"example-2.15": {"b": "63"}, "example-2.16": {"b": ["[61, 63]", "[-61, 243]"]},
                                      "example-2.26": {"c": ["[128, 5]"]}})
    assert parts[("example-2.15", "b")]["status"] == "incorrect"
    assert parts[("example-2.15", "b")]["code"] == "precision"
    assert parts[("example-2.16", "b")]["status"] != "correct"
    assert parts[("example-2.26", "c")]["status"] == "incorrect"
    _, parts = _check(cli, tmp_path, {"example-2.15": {"b": "243"}})
    assert parts[("example-2.15", "b")]["status"] == "incorrect"
