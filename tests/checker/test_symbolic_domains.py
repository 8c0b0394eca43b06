"""Symbolic parts whose symbols are not independent (issue 8 item 4): ex. 2.6's n = (C12, S12) is a
unit vector, so answers equal on the unit circle are right, and the sampler draws points there."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robocalc.checker import kinds
from robocalc.checker.bank import Part, exercise_from_dict, load_bank, validate_exercise
from robocalc.checker.compare import grade_value
from robocalc.checker.kinds import symbolic
from answer_check import _check

SYMBOLIC = ("symbolic", "symbolic_matrix")

#: the audit: why the symbols of each symbolic part of the bank are (or are not) independent.
#: A new symbolic part must be added here, with its domain declared if its symbols are related.
AUDIT = {
    ("ex-5.10", "b"): "q̈max, t1 and T = t2 − t1 of the bound of segment 1: independent (all positive)",
    ("ex-5.10", "c"): "q̈max, t1 and T of the bound of segment 2: independent (all positive)",
    ("ex-2.6", "a"): "n = (C12, S12) is a unit vector: parametrised on the unit circle",
    ("ex-2.7", "b"): "joint angles and link lengths of the D-H table: independent",
    ("ex-2.7", "c"): "joint angles and link lengths: independent",
    ("example-2.18", "a"): "three Euler angles: independent",
    ("example-2.22", "a"): "θ1: one variable",
    ("example-2.22", "b"): "θ2 and L2: independent",
    ("example-2.22", "c"): "θ3: one variable",
    ("example-2.22", "d"): "joint angles and L2: independent",
    ("example-2.23", "a"): "joint angles and link lengths: independent",
    ("example-2.24", "a"): "joint angles and link lengths: independent",
    ("example-2.25", "a"): "joint angles, d2 and the prismatic d3: independent",
    ("example-2.26", "a"): "the tip (x, y) is any point of the plane (d > 0, any θ): independent",
    ("example-2.26", "b"): "the tip (x, y) is any point of the plane: independent",
    ("example-2.28", "b"): "θ4, θ6: independent",
    ("example-2.29", "a"): "joint angles and link lengths: independent",
    ("example-3.1", "a"): "joint angles and link lengths: independent",
    ("example-3.2", "a"): "joint angles, d2 and the prismatic d3: independent",
    ("example-3.4", "a"): "φ and θ (θ away from sin θ = 0, where E_R does not exist): independent",
    ("example-3.11", "a"): "cylindrical coordinates r, α, l: independent",
    ("example-3.12", "a"): "spherical coordinates r, β, γ: independent",
    ("example-3.14", "a"): "joint angles and link lengths: independent",
    ("example-3.14", "b"): "joint angles and link lengths: independent",
    ("example-3.14", "c"): "joint angles and link lengths: independent",
    ("ex-3.6", "a"): "joint angles and link lengths: independent",
    ("ex-3.6", "b"): "joint angles and link lengths (θ2 away from sin θ2 = 0, where J_v⁻¹ does not exist): independent",
    ("example-3.17", "a"): "θ1, θ2 and the lengths l1, l2 of det J_v: independent",
    ("ex-3.7a", "a"): "the wrist angles θ4, θ5, θ6 of det J: independent",
    ("example-4.5", "a"): "SCARA joint values θ1, θ2, d3, θ4 and lengths d1, a1, a2, d4 of U43: independent",
    ("example-4.5", "b"): "SCARA joint values and lengths of U44: independent",
    ("example-4.6", "a"): "SCARA joint values and lengths (U434 is identically zero): independent",
    ("example-4.7", "a"): "θ1, θ2, l and the masses m1, m2 of [D_ij]: independent",
    ("example-4.7", "b"): "θ1, θ2, l, m1, m2 of [D_1jk]: independent",
    ("example-4.7", "c"): "θ1, θ2, l, m1, m2 of [D_2jk]: independent",
    ("example-4.7", "d"): "θ1, θ2, l, m1, m2 and g of [D1; D2]: independent",
    ("example-4.7", "e"): "q, q̇, q̈ of a state, l, m1, m2, g of τ1: independent (a state is any q, q̇, q̈)",
    ("example-4.7", "f"): "q, q̇, q̈, l, m1, m2, g of τ2: independent",
    ("example-4.1", "a"): "θ1, θ̇1, θ̈1 at one instant, the locked angle α, masses, lengths, g: independent",
    ("example-4.2", "a"): "q, q̇, q̈ at one instant, masses, lengths, g: independent",
    ("example-4.2", "b"): "q, q̇, q̈ at one instant, masses, lengths, g: independent",
    ("example-4.2", "c"): "joint angles, masses, lengths, g: independent",
    ("example-4.2", "d"): "joint angles, masses, lengths, g: independent",
    ("example-4.3", "a"): "q, q̇, q̈ at one instant, masses, lengths, g: independent",
    ("example-4.3", "b"): "q, q̇, q̈ at one instant, masses, lengths, g: independent",
    ("example-4.3", "c"): "joint angles, masses, lengths, g: independent",
    ("example-4.3", "d"): "joint angles, masses, lengths, g: independent",
    ("example-4.4", "a"): "q, q̇, q̈ at one instant, masses, lengths, g: independent",
    ("example-4.4", "b"): "q, q̇, q̈ at one instant, masses, lengths, g: independent",
    ("example-4.4", "c"): "joint angles, masses, lengths, g: independent",
    ("example-4.4", "d"): "joint angles, masses, lengths, g: independent",
    ("example-4.8", "a"): "masses and lengths (positive): independent",
    ("example-4.8", "b"): "masses and lengths (positive): independent",
    ("example-4.9", "a"): "the three masses (positive): independent",
    ("example-4.9", "b"): "the three masses (positive): independent",
    ("example-4.9", "c"): "the three masses (positive): independent",
    ("example-4.10", "a"): "θ2, m2, l1, lc2: independent",
    ("example-4.10", "b"): "θ2, m2, l1, lc2: independent",
    ("example-4.10", "c"): "m2, l1, lc2: independent",
    ("ex-4.1", "a"): "x, ẋ, ẍ at one instant, m, k: independent",
    ("ex-4.2", "a"): "x, θ and their rates at one instant, masses, l, k, g: independent",
    ("ex-4.2", "b"): "x, θ and their rates at one instant, masses, l, k, g: independent",
    ("ex-4.2", "c"): "x, θ and their rates at one instant, masses, l, k, g: independent",
    ("ex-4.2", "d"): "x, θ and their rates at one instant, masses, l, k, g: independent",
    ("ex-4.3", "a"): "q, q̇, q̈ at one instant, masses, lengths, g: independent",
    ("ex-4.3", "b"): "q, q̇, q̈ at one instant, masses, lengths, g: independent",
    ("ex-4.3", "c"): "joint angles, masses, lengths, g: independent",
    ("ex-4.3", "d"): "joint angles, masses, lengths, g: independent",
    ("ex-4.4", "a"): "q, q̇, q̈ at one instant, masses, lengths, g: independent",
    ("ex-4.5", "a"): "x0, θ and their rates at one instant, m, l, g: independent",
    ("ex-4.5", "b"): "x0, θ and their rates at one instant, m, l, g: independent",
    ("ex-4.5", "c"): "x0, θ and their rates at one instant, m, l, g: independent",
    ("ex-4.5", "d"): "x0, θ and their rates at one instant, m, l, g: independent",
    ("ex-4.5", "e"): "x0, θ and their rates at one instant, m, l, g: independent",
    ("ex-4.10", "a"): "joint angles, link and motor masses, lengths, CoM offsets, inertias, g: independent",
    ("ex-4.10", "b"): "joint angles, link and motor masses, lengths, CoM offsets, inertias, g: independent",
    ("ex-5.6", "a"): "θ0, θf and the bound θ̈max > 0: independent",
    ("ex-5.8", "a"): "q_i, q_f, q̇_i, q̇_f and t_i < t_f (disjoint ranges): independent",
    ("ex-5.8", "b"): "q_i, q_f, q̇_i, q̇_f and t_i < t_f (disjoint ranges): independent",
    **{("example-5.6", p): "t: one variable (an LSPB segment's polynomial in global time)" for p in "defghijkl"},
    ("ex-5.9", "a"): "d = θ_f − θ_0: one variable",
    ("ex-5.9", "b"): "d = θ_f − θ_0: one variable",
}

#: answers that agree with the key only on the declared domain (right), and ones that do not (wrong)
ON_DOMAIN = {
    ("ex-2.6", "a"): {
        "right": ["2*atan(ny/(1 + nx))", "sign(ny)*acos(nx)", "atan2(ny, nx) + nx^2 + ny^2 - 1",
                  "atan2(ny/(nx^2 + ny^2), nx)", "2*atan2(ny, 1 + nx)"],
        "wrong": ["atan(ny/nx)", "acos(nx)", "asin(ny)", "atan2(nx, ny)", "2*atan(ny/(1 - nx))"],
    },
}


def _bank():
    return load_bank()


def _symbolic_parts():
    bank = _bank()
    for eid in bank:
        ex = bank[eid]
        for p in ex.parts:
            if p.kind in SYMBOLIC:
                yield ex, p


def _grade(part, raw, key):
    return grade_value(part.kind, raw, key, kinds.Ctx(part, raw))


def _cli_a(cli, tmp_path, answer):
    _, parts = _check(cli, tmp_path, {"ex-2.6": {"a": answer}})
    return parts[("ex-2.6", "a")]


# ---------------------------------------------------------------- ex. 2.6 through the CLI

@pytest.mark.parametrize("answer", ["2*atan(ny/(1 + nx))", "sign(ny)*acos(nx)", "atan2(ny, nx)"])
def test_ex_2_6_answers_right_on_the_unit_circle_are_correct(cli, tmp_path, answer):
    """Were graded incorrect with the hint "use atan2": nx, ny were drawn independently in [−1, 1]."""
    a = _cli_a(cli, tmp_path, answer)
    assert a["status"] == "correct", a


def test_ex_2_6_atan_of_the_ratio_is_still_wrong_with_the_atan2_hint(cli, tmp_path):
    a = _cli_a(cli, tmp_path, "atan(ny/nx)")
    assert a["status"] == "incorrect" and a["code"] == "angle.atan" and "atan2" in a["hint"], a
    pt = a["details"]["counterexample"]
    assert set(pt) == {"nx", "ny"} and pt["nx"] < 0
    assert math.hypot(pt["nx"], pt["ny"]) == pytest.approx(1, abs=1e-5)   # a point of the domain


def test_ex_2_6_arccos_without_the_sign_is_wrong(cli, tmp_path):
    a = _cli_a(cli, tmp_path, "acos(nx)")
    assert a["status"] == "incorrect" and a["details"]["counterexample"]["ny"] < 0, a


def test_ex_2_6_points_lie_on_the_unit_circle_in_every_quadrant_and_are_seeded():
    ex = _bank()["ex-2.6"]
    part = ex.part("a")
    ctx = kinds.Ctx(part, None)
    derived, params = symbolic._plan(ctx)
    env = symbolic._sample(["nx", "ny"], symbolic._sym_domains(ctx), derived, params, 12,
                           symbolic._seed(ctx), 0)
    again = symbolic._sample(["nx", "ny"], symbolic._sym_domains(ctx), derived, params, 12,
                             symbolic._seed(ctx), 0)
    assert np.array_equal(env["nx"], again["nx"]) and np.array_equal(env["ny"], again["ny"])
    assert np.allclose(env["nx"] ** 2 + env["ny"] ** 2, 1, atol=1e-15)
    quadrants = {(bool(x > 0), bool(y > 0)) for x, y in zip(env["nx"], env["ny"]) if abs(x) > 1e-9 and abs(y) > 1e-9}
    assert len(quadrants) == 4


# ---------------------------------------------------------------- the whole bank

def test_every_symbolic_part_of_the_bank_is_audited():
    found = {(ex.id, p.id) for ex, p in _symbolic_parts()}
    assert found == set(AUDIT), found ^ set(AUDIT)
    parametrised = {(ex.id, p.id) for ex, p in _symbolic_parts() if p.options.get("parametrise")}
    assert parametrised == set(ON_DOMAIN)


def _wrap(entry: str, var: str) -> str:
    return f"({entry})*(cos({var})^2 + sin({var})^2)"


@pytest.mark.parametrize("eid,pid", sorted(AUDIT))
def test_each_symbolic_part_grades_its_key_and_an_equivalent_form_correct(eid, pid):
    bank = _bank()
    ex = bank[eid]
    part = ex.part(pid)
    key = bank.key(eid)[pid]
    assert not validate_exercise(ex, check_ops=False)
    v = _grade(part, key, key)
    assert v.status == "correct", v
    var = sorted(part.options["variables"])[0]
    if part.kind == "symbolic":
        alt = _wrap(key, var)
    else:
        alt = [[_wrap(x, var) for x in row] for row in key]
    v = _grade(part, alt, key)
    assert v.status == "correct", v
    for right in ON_DOMAIN.get((eid, pid), {}).get("right", []):
        v = _grade(part, right, key)
        assert v.status == "correct", (right, v)
    for wrong in ON_DOMAIN.get((eid, pid), {}).get("wrong", []):
        v = _grade(part, wrong, key)
        assert v.status == "incorrect", (wrong, v)


def test_a_parametrised_domain_reaches_the_sympy_proof():
    part = Part(id="a", kind="symbolic", prompt={}, key_spec={"value": "nx^2"},
                options={"variables": {"nx": [-1, 1], "ny": [-1, 1]},
                         "parametrise": {"nx": "cos(u)", "ny": "sin(u)"}, "parameters": {"u": "angle"},
                         "prove": True})
    v = _grade(part, "1 - ny^2", "nx^2")
    assert v.status == "correct" and v.message == "equivalent (proved)", v


def test_independent_symbols_are_unchanged_by_the_new_option():
    """Without parametrise the points are those of before: 1 − ny² is not nx² there."""
    part = Part(id="a", kind="symbolic", prompt={}, key_spec={"value": "nx^2"},
                options={"variables": {"nx": [-1, 1], "ny": [-1, 1]}})
    assert _grade(part, "1 - ny^2", "nx^2").status == "incorrect"


# ---------------------------------------------------------------- validation of the option

def _problems(**opts) -> list[str]:
    part = {"id": "a", "kind": "symbolic", "prompt": {"en": "x", "mk": "x"}, "key": {"value": "atan2(ny, nx)"},
            "variables": {"nx": [-1, 1], "ny": [-1, 1]}, **opts}
    ex = exercise_from_dict({"id": "ex-9.9", "number": "9.9", "type": "exercise", "chapter": 9,
                             "title": {"en": "t", "mk": "t"}, "statement": {"en": "s", "mk": "s"},
                             "parts": [part]})
    return validate_exercise(ex, check_ops=False)


UNIT = {"nx": "cos(u)", "ny": "sin(u)"}


@pytest.mark.parametrize("opts,needle", [
    ({"parametrise": {"nz": "cos(u)"}, "parameters": {"u": "angle"}}, "'nz', which is not in variables"),
    ({"parametrise": {"nx": "cos(v)", "ny": "sin(u)"}, "parameters": {"u": "angle"}}, "parametrise.nx = 'cos(v)'"),
    ({"parametrise": {"nx": "cos(u", "ny": "sin(u)"}, "parameters": {"u": "angle"}}, "parametrise.nx = 'cos(u'"),
    ({"parametrise": {"nx": "__import__('os')", "ny": "sin(u)"}, "parameters": {"u": "angle"}}, "parametrise.nx"),
    ({"parametrise": {"nx": 1, "ny": "sin(u)"}, "parameters": {"u": "angle"}}, "must be an expression"),
    ({"parametrise": UNIT}, "needs parameters"),
    ({"parametrise": UNIT, "parameters": {"u": "angle", "w": "angle"}}, "'w' is used by no parametrise"),
    ({"parametrise": UNIT, "parameters": {"u": "angel"}}, "domain of 'u'"),
    ({"parametrise": UNIT, "parameters": {"u": [1, 0]}}, "domain of 'u'"),
    ({"parametrise": UNIT, "parameters": {"nx": "angle", "u": "angle"}}, "'nx' is also a variable"),
    ({"parametrise": {"nx": "2*cos(u)", "ny": "sin(u)"}, "parameters": {"u": "angle"}}, "leaves its declared domain"),
    ({"parametrise": {"nx": "sqrt(u)", "ny": "sin(u)"}, "parameters": {"u": "angle"}}, "undefined at some drawn points"),
    ({"parametrize": UNIT, "parameters": {"u": "angle"}}, "did you mean 'parametrise'"),
    ({"parametrise": "cos(u)", "parameters": {"u": "angle"}}, "must be a table"),
])
def test_bank_validation_names_a_bad_parametrisation(opts, needle):
    problems = _problems(**opts)
    assert any(needle in p for p in problems), problems


def test_bank_validation_accepts_a_good_parametrisation_and_the_shipped_bank():
    assert _problems(parametrise=UNIT, parameters={"u": "angle"}) == []
    bank = _bank()
    for eid in bank:
        assert validate_exercise(bank[eid], check_ops=False) == [], eid


@pytest.mark.parametrize("exercise, part, written, status", [
    ("ex-2.6", "a", "atan2(ny, nx) + 2*pi", "correct"),
    ("ex-2.6", "a", "atan2(ny, nx) - 4*pi", "correct"),
    ("ex-2.6", "a", "atan2(ny, nx) + pi", "incorrect"),
    ("example-2.26", "a", "atan2(y, x) + 2*pi", "correct"),
    ("example-2.26", "a", "atan(y/x)", "incorrect"),
    ("example-2.26", "b", "sqrt(x^2 + y^2) + 2*pi", "incorrect"),   # a length is not periodic
])
def test_an_angle_part_is_equal_modulo_two_pi(cli, tmp_path, exercise, part, written, status):
    # an angle off by 2π was graded wrong (left open by the issue-7 session)
    f = tmp_path / "a.toml"
    f.write_text(f'[answers."{exercise}"]\n{part} = "{written}"\n', encoding="utf-8")
    r = cli(f"check {f} --json")
    got = {p["part"]: p for p in r.json["value"]}[part]
    assert got["status"] == status, got
    if written.startswith("atan(") or written.endswith("+ pi"):
        assert got["code"] == "angle.atan"
