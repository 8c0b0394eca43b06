"""QA of the exercise bank and the checker: regressions of bugs found by grading realistic
student answers and instructor batches (one test per bug, through the CLI where natural)."""

from __future__ import annotations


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


def _write(d, name, text):
    (d / name).parent.mkdir(parents=True, exist_ok=True)
    (d / name).write_text(text, encoding="utf-8")


def test_grade_reports_never_overwrite_each_other(cli, tmp_path):
    """s00-2.toml, s00.toml and sub/s00.toml: the second s00 report was named s00-2.md, the name
    of s00-2.toml's report, so one student's feedback was lost."""
    d = tmp_path / "subs"
    for name, sid in [("s00-2.toml", "a"), ("s00.toml", "b"), ("sub/s00.toml", "c"), ("S00.json", "d")]:
        ans = '{"student": {"id": "%s"}, "answers": {"ex-2.4": {"a": "[4, 6, 9]"}}}' % sid
        _write(d, name, ans if name.endswith(".json") else dump_answer_file(
            {"ex-2.4": {"a": "[4, 6, 9]"}}, {"id": sid}))
    rep = tmp_path / "rep"
    r = cli(f"grade {d} --out {tmp_path / 'g.csv'} --reports {rep} --jobs 1")
    assert r.code == 1
    reports = sorted(p.name for p in rep.iterdir())
    assert len(reports) == 4 and len({n.lower() for n in reports}) == 4
    ids = sorted(p.read_text(encoding="utf-8").splitlines()[0].split(": ")[1] for p in rep.iterdir())
    assert ids == ["a", "b", "c", "d"]


def test_gradebook_csv_cells_cannot_be_spreadsheet_formulas(cli, tmp_path):
    d = tmp_path / "subs"
    _write(d, "evil.toml", dump_answer_file({"ex-2.4": {"a": "[4, 6, 9]"}},
                                            {"id": '=HYPERLINK("http://x")', "name": "+cmd|' /C calc'!A0"}))
    r = cli(f"grade {d} --jobs 1")
    assert r.code == 1
    row = r.out.splitlines()[1]
    assert row.startswith("\"'=HYPERLINK(") and ",'+cmd|" in row


def test_one_unusable_value_makes_its_part_invalid_not_the_whole_file(cli, tmp_path):
    """A TOML date or a JSON NaN in one answer made the whole submission invalid (score 0 for
    every answer the student got right); now only that part is invalid, with the reason."""
    f = tmp_path / "dates.toml"
    f.write_text('[answers."ex-2.4"]\na = 1979-05-27\nb = ["[35, 50, 0]", "[215, 130, 180]"]\n', encoding="utf-8")
    r = cli(f"check {f} --json")
    parts = {p["part"]: p for p in r.json["value"]}
    assert r.code == 1 and parts["a"]["status"] == "invalid" and "date" in parts["a"]["message"]
    assert parts["b"]["status"] == "correct"
    g = tmp_path / "nan.json"
    g.write_text('{"answers": {"ex-2.4": {"a": [NaN, 6, 9], "b": ["[35, 50, 0]", "[215, 130, 180]"]}}}')
    r = cli(f"grade {g} --jobs 1")
    row = list(csv_rows(r.out))[0]
    assert row["status"] == "partial" and row["ex-2.4.a"] == "0" and row["ex-2.4.b"] == "1"
    r = cli(f"check {g}")
    assert r.code == 1 and "NaN" in r.out


def csv_rows(text):
    import csv
    import io
    return csv.DictReader(io.StringIO(text))


def test_all_branches_in_one_string_are_read_as_a_solution_set(cli, tmp_path):
    """b = "[35, 50, 0], [215, 130, 180]" (every branch in one string) was invalid ("expected a
    vector, got a 2×3 matrix"); a single matrix answer is still one solution."""
    _, parts = _check(cli, tmp_path, {
        "ex-2.4": {"b": "[[35, 50, 0], [215, 130, 180]]"},
        "ex-2.5": {"b": "[35, 50, 0], [215, -50, 180]"},
        "example-2.17": {"b": "[30 45 60; 210 -45 240]"},
        "example-2.16": {"b": "[60.8deg, 63.4deg], [-60.8, 243]"},
        "example-2.3": {"a": "[0.866 0 0.5 7; 0.5 0 -0.866 4; 0 1 0 9; 0 0 0 1]"},
        "example-2.27": {"a": "[30, 20, 50], [30, 62.4, -50"},
    })
    for k in [("ex-2.4", "b"), ("ex-2.5", "b"), ("example-2.17", "b"), ("example-2.16", "b")]:
        assert parts[k]["status"] == "correct", parts[k]
    assert parts[("example-2.3", "a")]["status"] == "partial"          # one of the two frames
    assert parts[("example-2.27", "a")]["status"] == "invalid"
    assert "solution 2" in parts[("example-2.27", "a")]["message"]


def test_yes_no_in_latin_transliteration(cli, tmp_path):
    """Macedonian students type да / не in Latin letters too ("Ne" was invalid)."""
    _, parts = _check(cli, tmp_path, {"ex-1.9": {"a": "Ne"}, "ex-1.2": {"a": "da", "b": "ne."}})
    assert all(p["status"] == "correct" for p in parts.values() if p["status"] != "missing")
    assert parts[("ex-1.9", "a")]["status"] == "correct"


def test_symbolic_mistakes_named_degrees_in_a_dh_table_and_swapped_atan2(cli, tmp_path):
    """α = 90 in a D-H table that asks for radians, and atan2(x, y), got only a generic hint."""
    _, parts = _check(cli, tmp_path, {
        "ex-2.7": {"b": [["th1", "l1", "0", "90"], ["th2", "0", "l2", "0"], ["th3", "0", "l3", "0"]]},
        "example-2.26": {"a": "atan2(x, y)"}, "ex-2.6": {"a": "atan2(nx, ny)"}})
    b = parts[("ex-2.7", "b")]
    assert b["status"] == "incorrect" and b["code"] == "unit.degrees" and "(1,4)" in b["message"]
    assert "degrees" in b["hint"] and "pi/2" in b["hint"]
    for k in [("example-2.26", "a"), ("ex-2.6", "a")]:
        assert parts[k]["status"] == "incorrect" and "swapped" in parts[k]["hint"], parts[k]
    _, parts = _check(cli, tmp_path, {"ex-2.7": {"b": [["th1", "l1", "0", "90deg"], ["th2", "0", "l2", "0"],
                                                       ["th3", "0", "l3", "0"]]}})
    assert parts[("ex-2.7", "b")]["status"] == "correct"


def test_missing_branches_and_answer_kinds_named_in_macedonian(cli, tmp_path):
    """--lang mk named the missing IK branches in English ("back, elbow up") and showed the
    answer kind as its id ("вид на одговор: vector")."""
    _, parts = _check(cli, tmp_path, {"example-2.27": {"a": ["[30, 20, 50]", "[30, 62.38, -50]", "[-150, 160, -50]"]},
                                      "example-2.28": {"a": ["[30, 60, 0.8, 40, 50, 20]"]}}, "--lang mk")
    assert parts[("example-2.27", "a")]["hint"] == "недостасува: назад, лактот горе"
    assert "рамото лево (−√), S5 > 0" in parts[("example-2.28", "a")]["hint"]
    _, parts = _check(cli, tmp_path, {"example-2.27": {"a": ["[30, 20, 50]"]}})
    assert "back, elbow up" in parts[("example-2.27", "a")]["hint"]
    r = cli("exercise show 2.4 --lang mk")
    assert "вид на одговор: вектор" in r.out and "множество решенија" in r.out and "vector" not in r.out
    r = cli("exercise show 2.4 --lang mk --json")
    assert r.json["value"]["parts"]["value"]["a"]["value"]["kind"] == "vector"
    r = cli("exercise template example-2.29 --lang mk")
    assert "рамото напред, θ234 (2.230), лактот долу, θ5 > 0" in r.out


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


def test_exercise_1_9_typical_mistakes_are_named(cli, tmp_path):
    _, parts = _check(cli, tmp_path, {"1.9": {"a": "no", "b": "[0, 83]", "c": "-6"}})
    assert parts[("ex-1.9", "b")]["status"] == "incorrect" and "|44 − 39|" in parts[("ex-1.9", "b")]["hint"]
    assert parts[("ex-1.9", "c")]["status"] == "incorrect" and "top of the back" in parts[("ex-1.9", "c")]["hint"]
    _, parts = _check(cli, tmp_path, {"1.9": {"a": "no", "b": "[5, 83]", "c": "-4.0"}})
    assert all(p["status"] == "correct" for p in parts.values())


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


def test_an_output_that_cannot_be_written_is_exit_2_not_an_internal_error(cli, tmp_path):
    f = tmp_path / "a.toml"
    f.write_text('[answers."2.4"]\na = "[4, 6, 9]"\n', encoding="utf-8")
    (tmp_path / "dir").mkdir()
    for line in (f"grade {f} --out {tmp_path / 'dir'}", f"grade {f} --out {tmp_path / 'g.csv'} --reports {f}",
                 f"key --out {tmp_path / 'dir'}"):
        r = cli(line)
        assert r.code == 2 and "cannot write" in r.err and "internal error" not in r.err, (line, r.err)
    assert not [p for p in tmp_path.rglob(".*.tmp")]


def test_a_triple_given_twice_is_not_both_euler_or_rpy_branches(cli, tmp_path):
    """Both RPY (or ZYZ) branches describe one rotation, and a triple is compared through its
    rotation: [35, 50, 0] written twice (or as [35, 50, 360]) matched both branches and scored
    full marks; one triple of the second branch was told the second branch was missing."""
    _, parts = _check(cli, tmp_path, {"2.4": {"b": ["[35, 50, 0]", "[35, 50, 360]"]},
                                      "2.5": {"b": ["[35, 50, 0]", "[35, 50, 0]"]},
                                      "example-2.17": {"b": ["[210, -45, 240]"]}})
    for k in [("ex-2.4", "b"), ("ex-2.5", "b")]:
        assert parts[k]["status"] == "partial" and parts[k]["score"] == 0.5, parts[k]
        assert "solution 2 repeats a branch already given" in parts[k]["hint"]
    assert parts[("ex-2.4", "b")]["hint"].startswith("missing: |ϑ| > 90°")
    assert parts[("example-2.17", "b")]["hint"] == "missing: θ ∈ (0°, 180°)"
    _, parts = _check(cli, tmp_path, {"2.4": {"b": ["[215, 130, 180]"]},
                                      "2.5": {"b": ["[215, -50, 180]", "[35, 50, 0]"]}})
    assert parts[("ex-2.4", "b")]["hint"] == "missing: ϑ ∈ (−90°, 90°)"
    assert parts[("ex-2.5", "b")]["status"] == "correct"


def test_verified_ik_solutions_do_not_count_a_listed_branch_again():
    """With verify = "fk", a tuple that repeats a listed branch with θ + 360° reaches the target
    too, and was counted as a further, unlisted solution (full marks with one branch)."""
    import math

    import numpy as np

    from robocalc.checker import kinds
    from robocalc.checker.compare import compare
    from robocalc.checker.bank import Part

    part = Part(id="a", kind="solution_set", prompt={}, key_spec={"value": 0}, labels=["up", "down"],
                options={"element": "angles"})
    key = [np.radians([30.0, 20.0]), np.radians([30.0, -20.0])]
    reach = lambda q: any(np.allclose(np.cos(q - k), 1) for k in key)      # "FK reaches the target"
    raw = ["[30, 20]", "[390, 20]"]
    ctx = kinds.Ctx(part, raw, verify=reach)
    v = compare("solution_set", kinds.parse("solution_set", raw, ctx), key, ctx)
    assert v.status == "partial" and v.details["matched"] == 1 and "repeats" in v.hint
    assert math.isclose(v.score, 0.5)


def test_counts_of_solutions_agree_in_number(cli, tmp_path):
    """"1 дадени решенија не одговараат" / "листа од 2 решение(ија)": the counts now agree."""
    _, parts = _check(cli, tmp_path, {"2.4": {"b": ["[35, 50, 0]", "[1, 2, 3]"]}}, "--lang mk")
    assert "1 дадено решение не одговара на ниедна гранка" in parts[("ex-2.4", "b")]["hint"]
    _, parts = _check(cli, tmp_path, {"2.4": {"b": ["[35, 50, 0]", "[1, 2, 3]", "[3, 2, 1]"]}})
    assert "2 given solutions match no branch" in parts[("ex-2.4", "b")]["hint"]
    r = cli("exercise template 2.4 example-2.26 --lang mk")
    assert "листа од 2 решенија, секое" in r.out and "листа од едно решение," in r.out and "(ија)" not in r.out


def test_axis_angle_forms_and_the_format_message(cli, tmp_path):
    """The format message showed doubled braces ("{{ axis = ... }}"); k/θ names and a pair
    [axis, angle] are read too."""
    _, parts = _check(cli, tmp_path, {"example-2.6": {"a": {"x": "1"}}})
    msg = parts[("example-2.6", "a")]["message"]
    assert parts[("example-2.6", "a")]["status"] == "invalid" and "{ axis" in msg and "{{" not in msg
    for a in (["[1/3, -2/3, -2/3]", "73.74"], {"k": "[1/3, -2/3, -2/3]", "theta": "73.74"},
              {"l": [0.333, -0.667, -0.667], "angle": 73.7}):
        _, parts = _check(cli, tmp_path, {"example-2.6": {"a": a}})
        assert parts[("example-2.6", "a")]["status"] == "correct", (a, parts)
    _, parts = _check(cli, tmp_path, {"example-2.6": {"a": {"k": "[1/3, -2/3, -2/3]", "theta": "1.287"}}})
    assert parts[("example-2.6", "a")]["code"] == "unit.radians"


def test_rounding_allowance_is_per_angle_not_a_looser_rotation_tolerance(cli, tmp_path):
    """Three integer angles may each be off by 0.5°, but one angle 1° off is wrong (a tolerance
    on the rotation of the sum of the roundings accepted 216 for 215.0)."""
    _, parts = _check(cli, tmp_path, {"2.4": {"b": ["[35.0, 50.0, 0]", "[216, 130, 180]"]},
                                      "2.5": {"b": ["[35.0, 50.0, 0]", "[215, -50.0, 181]"]}})
    assert parts[("ex-2.4", "b")]["status"] == "partial"
    assert parts[("ex-2.5", "b")]["status"] == "partial"
    _, parts = _check(cli, tmp_path, {"2.4": {"b": ["[35.0, 50.0, 0]", "[215, 130, 180]"]}})
    assert parts[("ex-2.4", "b")]["status"] == "correct"


def test_example_2_1_direction_not_normalised_is_named(cli, tmp_path):
    _, parts = _check(cli, tmp_path, {"example-2.1": {"b": "[4, 6, 7, 0]"}})
    b = parts[("example-2.1", "b")]
    assert b["status"] == "incorrect" and "not yet a unit vector" in b["hint"]


def test_greek_letters_name_the_variables_spelled_out(cli, tmp_path):
    """Example 2.18's variables are phi, theta, psi: cos(φ)·cos(ψ) − … was invalid ("'φ' is not a
    variable of this exercise") although θ1 is read as theta1."""
    a = [["cos(φ)*cos(ψ) - sin(φ)*sin(ψ)*cos(θ)", "-cos(φ)*sin(ψ) - sin(φ)*cos(ψ)*cos(θ)", "sin(φ)*sin(θ)"],
         ["sin(φ)*cos(ψ) + cos(φ)*sin(ψ)*cos(θ)", "-sin(φ)*sin(ψ) + cos(φ)*cos(ψ)*cos(θ)", "-cos(φ)*sin(θ)"],
         ["sin(ψ)*sin(θ)", "cos(ψ)*sin(θ)", "cos(θ)"]]
    _, parts = _check(cli, tmp_path, {"example-2.18": {"a": a}})
    assert parts[("example-2.18", "a")]["status"] == "correct", parts[("example-2.18", "a")]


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


def test_control_characters_in_the_student_table_never_reach_the_terminal(cli, tmp_path):
    f = tmp_path / "esc.toml"
    f.write_text('[student]\nid = "\\u001b[2J\\u001b[31mRED"\nname = "A\\u0007na"\n[answers."2.4"]\na = "[4, 6, 9]"\n',
                 encoding="utf-8")
    r = cli(f"check {f}")
    assert r.code == 1 and "\x1b" not in r.out and "[31mRED" in r.out
    r = cli(f"grade {f} --jobs 1")
    assert "\x1b" not in r.out and "\x07" not in r.out and "Ana" in r.out


def test_two_slightly_different_copies_of_one_triple_are_still_one_branch():
    """Near θ = 0 a ZYZ triple may trade φ for ψ and stay within the rotation tolerance while
    each angle moves more than the angle tolerance: two such copies are one branch, not both."""
    import numpy as np

    from robocalc.checker import kinds
    from robocalc.checker.compare import compare
    from robocalc.checker.bank import Part

    part = Part(id="b", kind="solution_set", prompt={}, key_spec={"value": 0}, labels=["θ > 0", "θ < 0"],
                tolerance={"rot": 0.25, "deg": 0.1}, options={"element": "angles", "convention": "zyz"})
    key = [np.radians([30.0, 10.0, 60.0]), np.radians([210.0, -10.0, 240.0])]
    raw = ["[30.5, 10, 59.5]", "[29.5, 10, 60.5]"]
    ctx = kinds.Ctx(part, raw)
    v = compare("solution_set", kinds.parse("solution_set", raw, ctx), key, ctx)
    assert v.status == "partial" and v.details["matched"] == 1 and "repeats" in v.hint
    raw = ["[30.5, 10, 59.5]", "[209.5, -10, 240.5]"]
    ctx = kinds.Ctx(part, raw)
    assert compare("solution_set", kinds.parse("solution_set", raw, ctx), key, ctx).ok


def test_cyrillic_part_letters_follow_the_macedonian_alphabet():
    from robocalc.checker.answers import part_alias
    assert [part_alias(x) for x in ("а", "б", "в", "г", "д", "ѓ", "(Б)", "е", "с")] == \
        ["a", "b", "c", "d", "e", "f", "b", "e", "c"]
