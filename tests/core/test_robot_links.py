"""Robot files with inertial data (§4.4, issue 11): [[links]] and gravity, read and validated."""

from __future__ import annotations

import numpy as np
import pytest

from robocalc.errors import InputError
from robocalc.robots import load_robot, robot_from_dict

TWO = [{"type": "R", "a": 1}, {"type": "R", "a": 1}]


def _robot(links, **extra):
    return robot_from_dict({"name": "t", "joints": TWO, "links": links, **extra})


def test_a_file_without_links_is_kinematic_as_before():
    r = load_robot("stanford")
    assert r.links is None and r.gravity is None and not r.has_dynamics


def test_shipped_arms_carry_their_inertial_data():
    p = load_robot("puma560")
    assert p.has_dynamics and len(p.links) == 6 and p.gravity == (0.0, 0.0, -9.81)
    assert p.links[1].com == (-0.3638, 0.006, 0.2275) and p.links[1].gear_ratio == 107.815
    two = load_robot("planar-2r")
    assert two.inertial_symbols() == {"m1", "m2", "l1", "l2", "g"}
    assert two.links[0].com[0].symbols == {"l1"}
    # a value for a mass goes in like a length
    assert two.with_params(m2=3.0).params["m2"] == 3.0


def test_links_accept_a_3x3_inertia_and_the_frame_convention():
    r = _robot([{"mass": 1, "inertia": [[1, 0.1, 0], [0.1, 2, 0], [0, 0, 2]]},
                {"mass": "2", "com": ["-1/2", 0, 0], "inertia": [0, "1/3", "1/3", 0, 0, 0], "about": "frame"}],
               gravity=[0, "-9.81", 0])
    assert r.links[0].inertia == (1.0, 2.0, 2.0, 0.1, 0.0, 0.0)
    assert r.links[1].mass == 2.0 and r.links[1].com == (-0.5, 0.0, 0.0) and r.links[1].about == "frame"
    assert r.gravity == (0.0, -9.81, 0.0)


@pytest.mark.parametrize("links, code", [
    ([{"mass": 1}], "robots.links_count"),
    ([{"mass": 1}, {"mas": 1}], "robots.link_unknown_keys"),
    ([{"mass": -1}, {"mass": 1}], "robots.link_negative"),
    ([{"mass": 1, "inertia": [-1, 1, 1, 0, 0, 0]}, {"mass": 1}], "robots.link_inertia_physical"),
    ([{"mass": 1, "inertia": [1, 1]}, {"mass": 1}], "robots.inertia_form"),
    ([{"mass": 1, "inertia": [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]}, {"mass": 1}], "robots.inertia_symmetric"),
    ([{"mass": 1, "com": [0, 0]}, {"mass": 1}], "robots.vector3"),
    ([{"mass": 1, "about": "cog"}, {"mass": 1}], "robots.link_about"),
    ([3, {"mass": 1}], "robots.link_form"),
])
def test_bad_links_are_named(links, code):
    with pytest.raises(InputError) as e:
        _robot(links)
    assert e.value.note.code == code


def test_link_text_goes_through_the_safe_parser_only():
    with pytest.raises(InputError):
        _robot([{"mass": "__import__('os')"}, {"mass": 1}])


def test_sub_chains_of_a_dynamic_robot_stay_kinematic():
    import dataclasses

    p = load_robot("puma560")
    sub = dataclasses.replace(p, joints=p.joints[3:])
    assert sub.links is None and sub.n == 3
    np.testing.assert_allclose(sub.fk([0.1, 0.2, 0.3]), p.link_transforms(np.r_[0, 0, 0, 0.1, 0.2, 0.3])[3]
                               @ p.link_transforms(np.r_[0, 0, 0, 0.1, 0.2, 0.3])[4]
                               @ p.link_transforms(np.r_[0, 0, 0, 0.1, 0.2, 0.3])[5])
