"""robocalc.core.workspace: sampled reach of an arm (§1.12), against FK one configuration at a time
and the closed-form annulus of a planar arm."""

import math

import numpy as np
import pytest
from hypothesis import given, strategies as st

from robocalc.core import workspace as W
from robocalc.core.robot import Joint, Robot
from robocalc.errors import InputError, LimitError
from robocalc.robots import load_robot


def _planar(*links, limits=None):
    return Robot("p", [Joint("R", a=a, limits=limits) for a in links])


def test_tips_are_fk_of_each_configuration_tool_and_base_included():
    base = np.eye(4)
    base[:3, 3] = [0.1, -0.2, 0.3]
    tool = np.eye(4)
    tool[:3, 3] = [0.05, 0.02, 0.1]
    r = load_robot("puma560")
    r = Robot("puma-tool", r.joints, base=base, tool=tool, params=r.params)
    q = np.random.default_rng(1).uniform(-2, 2, (6, 7))
    got = W.tips(r, q)
    for k in range(7):
        assert np.allclose(got[:, k], r.fk(q[:, k])[:3, 3], atol=1e-12)


def test_two_link_reach_is_the_annulus_of_section_1_12():
    ws = W.workspace(_planar(3.0, 1.0), samples=4000, method="grid")
    assert ws.planar and ws.annulus == (2.0, 4.0)
    lo, hi = ws.figures()["axis"]
    # the grid includes θ2 = ±180° and 0°: the folded and the stretched arm, so both ends exactly
    assert lo == pytest.approx(2.0, abs=1e-12) and hi == pytest.approx(4.0, abs=1e-12)


def test_annulus_of_three_links_and_where_it_does_not_apply():
    assert W.planar_annulus(_planar(1.0, 0.5, 0.3), W.joint_ranges(_planar(1.0, 0.5, 0.3))) == \
        pytest.approx((0.2, 1.8))
    assert W.planar_annulus(_planar(1.0, 1.0), W.joint_ranges(_planar(1.0, 1.0))) == (0.0, 2.0)
    limited = _planar(1.0, 1.0, limits=(-1.0, 1.0))
    assert W.planar_annulus(limited, W.joint_ranges(limited)) is None
    assert W.workspace(load_robot("puma560"), samples=100).annulus is None      # not planar


@given(st.floats(0.1, 5), st.floats(0.1, 5))
def test_every_sampled_tip_of_a_two_link_arm_lies_in_its_annulus(l1, l2):
    ws = W.workspace(_planar(l1, l2), samples=300, seed=2)
    d = ws.from_axis()
    assert np.all(d >= abs(l1 - l2) - 1e-9) and np.all(d <= l1 + l2 + 1e-9)


def test_puma_wrist_does_not_move_the_tip_and_reach_is_bounded_by_the_arm():
    r = load_robot("puma560")
    ws = W.workspace(r, samples=5000, seed=4)
    assert [j.moves_tip for j in ws.ranges] == [True, True, True, False, False, False]
    p = r.params
    shoulder = np.array([0, 0, p["d1"]])
    reach = math.hypot(p["d3"], p["a2"] + math.hypot(p["a3"], p["d4"]))
    d = np.linalg.norm(ws.points - shoulder[:, None], axis=0)
    assert d.max() <= reach + 1e-12 and d.max() > 0.97 * reach
    # the distance from the axis of θ1 is never below the shoulder offset d3 (the tip sits d3 to the side)
    assert ws.figures()["axis"][0] >= p["d3"] - 1e-12
    assert any(n.code == "workspace.still" for n in ws.notes)


def test_ranges_limits_full_turn_default_and_given():
    r = load_robot("cylindrical")
    rng = W.joint_ranges(r)
    assert [x.source for x in rng] == ["full_turn", "default", "default"]
    assert (rng[0].lo, rng[0].hi) == (-math.pi, math.pi) and (rng[1].lo, rng[1].hi) == W.PRISMATIC_DEFAULT
    name = r.joint_names[1]
    rng = W.joint_ranges(r, {name: (0.0, 0.5)})
    assert rng[1].source == "given" and rng[1].hi == 0.5
    assert [x.source for x in W.joint_ranges(load_robot("puma560"))] == ["limits"] * 6
    with pytest.raises(InputError):
        W.joint_ranges(r, {"nope": (0, 1)})
    with pytest.raises(InputError):
        W.joint_ranges(r, {name: (1.0, 0.0)})
    notes = [n.code for n in W.workspace(r, samples=10).notes]
    assert "workspace.full_turn" in notes and notes.count("workspace.prismatic_default") == 2


def test_seeded_sampling_repeats_and_the_grid_has_its_ends():
    r = load_robot("planar-2r")
    a = W.workspace(r, samples=500, seed=7).points
    assert np.array_equal(a, W.workspace(r, samples=500, seed=7).points)
    assert not np.array_equal(a, W.workspace(r, samples=500, seed=8).points)
    rng = W.joint_ranges(r)
    q = W.sample_configurations(rng, 100, "grid")
    assert q.shape == (2, 100) and set(np.round(q[0], 12)) == set(np.round(np.linspace(-math.pi, math.pi, 10), 12))
    q = W.sample_configurations(rng, 100, "grid", moving=[True, False])
    assert q.shape == (2, 100) and np.all(q[1] == 0.0)


def test_bad_sample_counts_and_methods():
    rng = W.joint_ranges(load_robot("planar-2r"))
    with pytest.raises(InputError):
        W.sample_configurations(rng, 0)
    with pytest.raises(LimitError):
        W.sample_configurations(rng, W.MAX_SAMPLES + 1)
    with pytest.raises(InputError):
        W.sample_configurations(rng, 10, "sobol")


def test_a_tip_that_never_moves_is_reported():
    r = Robot("still", [Joint("R", a=0.0, d=1.0)])
    ws = W.workspace(r, samples=20)
    assert "workspace.no_motion" in [n.code for n in ws.notes] and ws.annulus is None
    assert ws.figures()["origin"] == pytest.approx((1.0, 1.0))


def test_modified_convention_axis_is_z1():
    # modified D-H: joint 1 turns about z1 = Rot(x, α0)·Trans(a0, 0, 0) of the base frame
    r = Robot("m", [Joint("R", a=0.5, alpha=math.pi / 2), Joint("R", a=1.0)], convention="modified")
    ws = W.workspace(r, samples=50)
    assert np.allclose(ws.axis, [0, -1, 0]) and np.allclose(ws.axis_point, [0.5, 0, 0])
    # every tip at the same distance from that axis as FK says
    rel = ws.points - ws.axis_point[:, None]
    d = np.linalg.norm(rel - np.outer(ws.axis, ws.axis @ rel), axis=0)
    assert np.allclose(d, ws.from_axis())
