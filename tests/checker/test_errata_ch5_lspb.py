"""Chapter 5, LSPB (§5.5.5) in docs/errata.md: (5.123)'s 10(5 − t), the signs of (5.106)/(5.107),
(5.114)'s intermediate step and θ notation, and the incomplete validity condition. Each entry has
the house fields, and its `Show it` command shows what the entry claims."""

from __future__ import annotations

import re
import shlex

import pytest
from errata_check import chapter, entry, show_it

CH5 = chapter(5)

ITEMS = {
    "(5.106)/(5.107) signs": r"^### \(5\.106\), \(5\.107\) — the right blend's velocity and acceleration have the wrong sign",
    "(5.114) step and θ": r"^### \(5\.114\) — the intermediate step writes \(ω/2\)t_b², and the result switches to θ_i, θ_f",
    "validity": r"^### §5\.5\.5 — the validity condition of LSPB is incomplete",
    "(5.123)": r"^### Example 5\.6 — \(5\.123\) prints the right blend's velocity 10\(5 − t\); it is 10\(6 − t\)",
}


def _entry(pattern: str) -> str:
    return entry(pattern, CH5)


def _show(e: str) -> str:
    return show_it(e)


@pytest.mark.parametrize("item", list(ITEMS))
def test_every_entry_has_the_house_fields(item):
    e = _entry(ITEMS[item])
    for field in ("**Book**", "**Correct**", "**Evidence**", "**Show it**", "**Key**"):
        assert f"- {field}" in e, (item, field)
    assert re.search(r"^- \*\*Book\*\* \(seed lines? \d+", e, re.M), item


def _run(cli, line):
    return cli(" ".join(shlex.quote(a) for a in shlex.split(line)))


def test_5_123_the_right_blend_velocity_is_10_6_minus_t(cli):
    e = _entry(ITEMS["(5.123)"])
    assert "example-5.6 / k" in e
    r = _run(cli, _show(e))
    assert r.code == 0, r.err
    assert "10(6 - t) = -10t + 60" in r.out and "10(5 - t)" not in r.out
    js = _run(cli, _show(e) + " --json --at 5,6").json["value"]["samples"]["q"]["dq"]
    assert js == [10, 0]                                         # continuous at t = 5, at rest at t_f


def test_5_106_5_107_signs(cli):
    r = _run(cli, _show(_entry(ITEMS["(5.106)/(5.107) signs"])) + " --json --at 5.5")
    s = r.json["value"]["samples"]["q"]
    assert s["dq"] == [5] and s["ddq"] == [-10]                  # +(ω/t_b)(t_f − t) = 5, −ω/t_b = −10
    assert "q̈ = −ω/t_b" in _run(cli, _show(_entry(ITEMS["(5.106)/(5.107) signs"]))).out


def test_5_114_result_is_right_in_q_notation(cli):
    r = _run(cli, _show(_entry(ITEMS["(5.114) step and θ"])))
    assert "t_b = (q_i − q_f + ωt_f)/ω (5.114): 1" in r.out and "θ_i" not in r.out


def test_validity_the_sign_and_the_lower_bound(cli):
    e = _entry(ITEMS["validity"])
    r = _run(cli, _show(e))
    assert r.code == 3 and "sign of q_f − q_i" in r.err
    r = cli("traj lspb 10 60 --tf 6 --omega 8")                  # t_b = −0.25 passes t_b ≤ t_f/2
    assert r.code == 3 and "8.33333 < |ω| ≤ 16.6667" in r.err
    assert cli("traj lspb 60 10 --tf 6 --omega -10 --json").json["meta"]["lspb"]["tb"] == [1]
