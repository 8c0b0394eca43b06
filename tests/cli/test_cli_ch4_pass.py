"""Chapter 4's fresh-user pass (issue 11, Done when): input the chapter-4 commands took silently and
answered wrongly or meaninglessly is now a one-line error with exit 2, in en and mk, never a traceback."""

from __future__ import annotations

import pytest


def _error(cli, line, lang="en"):
    r = cli(line + ("" if lang == "en" else f" --lang {lang}"))
    assert r.code == 2, (line, r.code, r.out[:200])
    assert "Traceback" not in r.err and len(r.err.strip().splitlines()) == 1, r.err
    return r.err


def test_lagrange_rejects_a_coordinate_named_twice(cli):
    # before: --q q1,q1 gave two identical equations "τ1: 4θ̈1 + 4θ̈1 + 1" and exit 0
    err = _error(cli, "lagrange --K 'dq1^2' --P q1 --q q1,q1")
    assert "twice" in err and "θ1" in err
    assert "двапати" in _error(cli, "lagrange --K 'dq1^2' --P q1 --q q1,q1", "mk")


@pytest.mark.parametrize("line, word", [
    ("lagrange --K 'dq1^2' --P 'm*dq1' --q q1", "θ̇1"),                 # P(q̇): G = ∂P/∂q lost it silently
    ("lagrange --K 'dq1^2' --P 'q1 + ddq1' --q q1", "θ̈1"),
])
def test_lagrange_rejects_a_potential_with_rates(cli, line, word):
    err = _error(cli, line)
    assert "P(q)" in err and word in err
    assert "P(q)" in _error(cli, line, "mk")


def test_lagrange_rejects_accelerations_in_k(cli):
    # before: K = q̈1·q̇1 gave τ1 = 1 (its q̈ taken as a constant) and exit 0
    err = _error(cli, "lagrange --K 'ddq1*dq1' --P q1 --q q1")
    assert "θ̈1" in err and "K(q, q̇)" in err
    assert "забрзувања" in _error(cli, "lagrange --K 'ddq1*dq1' --P q1 --q q1", "mk")


@pytest.mark.parametrize("rng", ["q9=0:1", "l1=0:1"])
def test_lagrange_range_of_something_that_is_not_a_joint(cli, rng):
    # before: the range was ignored and the bounds were those over ±180° (or symbolic in l1)
    err = _error(cli, f"lagrange --links 'R l=l1 m=m1' --bounds --range {rng}")
    assert rng.split("=")[0] in err and "θ1" in err
    r = cli("lagrange --links 'R l=l1 m=m1; R l=l2 m=m2' --bounds --range q2=-90:90 --json")
    assert r.code == 0 and r.json["meta"]["bounds"]["at_min"]

