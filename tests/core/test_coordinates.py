"""Position kinematics (§2.7.1): forward formulas, and forward → inverse over every branch."""

import numpy as np
import pytest
from hypothesis import given, strategies as st

from robocalc.core import coordinates as C
from robocalc.core import transforms as tf
from robocalc.core.pose import decompose_pose, pose, pose_from
from robocalc.errors import NoSolutionError

lengths = st.floats(0.1, 50)
angles = st.floats(-np.pi + 1e-3, np.pi - 1e-3)
coord = st.floats(-20, 20)


def test_cylindrical_is_2_99_and_unrotation_2_100():
    r, a, l = 3.0, 0.4, 2.0
    c, s = np.cos(a), np.sin(a)
    assert np.allclose(C.cylindrical(r, a, l), [[c, -s, 0, r * c], [s, c, 0, r * s], [0, 0, 1, l], [0, 0, 0, 1]])
    assert np.allclose(C.cylindrical(r, a, l), tf.rot("z", a) @ tf.trans(r, 0, l))
    assert np.allclose(C.cylindrical_unrotated(r, a, l), tf.trans(r * c, r * s, l))


def test_spherical_is_2_103_and_unrotation_order_2_104():
    r, b, g = 2.0, 0.5, 1.1
    cb, sb, cg, sg = np.cos(b), np.sin(b), np.cos(g), np.sin(g)
    assert np.allclose(C.spherical(r, b, g), [[cb * cg, -sg, sb * cg, r * sb * cg], [cb * sg, cg, sb * sg, r * sb * sg],
                                             [-sb, 0, cb, r * cb], [0, 0, 0, 1]])
    assert np.allclose(C.spherical_unrotated(r, b, g)[:3, :3], np.eye(3))
    # the other order does not restore the orientation
    other = C.spherical(r, b, g) @ tf.rot("a", -g) @ tf.rot("o", -b)
    assert not np.allclose(other[:3, :3], np.eye(3))


def test_example_2_14_cartesian():
    assert np.allclose(C.cartesian(4, 8, 5), tf.trans(4, 8, 5))
    (s,) = C.cartesian_inverse([4, 8, 5])
    assert np.allclose(s.values, [4, 8, 5])


def test_example_2_15_cylindrical_r_is_sqrt80():
    (s,) = C.cylindrical_inverse([4, 8, 5])
    r, a, l = s.values
    assert r == pytest.approx(np.sqrt(80)) and round(r, 2) == 8.94     # the book prints 8.93
    assert np.degrees(a) == pytest.approx(np.degrees(np.arctan2(8, 4))) and l == 5
    rej = s.meta["rejected"]
    assert rej[0] < 0 and np.degrees(rej[1]) == pytest.approx(243.4349, abs=1e-3)
    both = C.cylindrical_inverse([4, 8, 5], allow_negative_r=True)
    for b in both:
        assert np.allclose(C.cylindrical(*b.values)[:3, 3], [4, 8, 5])


def test_example_2_16_spherical_two_branches():
    s1, s2 = C.spherical_inverse([4, 8, 5])
    assert np.allclose(np.r_[s1.values[0], np.degrees(s1.values[1:])], [np.sqrt(105), 60.7941, 63.4349], atol=1e-4)
    assert np.allclose(np.r_[s2.values[0], np.degrees(s2.values[1:])], [np.sqrt(105), -60.7941, 243.4349], atol=1e-4)
    T1, T2 = C.spherical(*s1.values), C.spherical(*s2.values)
    assert np.allclose(T1[:3, 3], [4, 8, 5]) and np.allclose(T2[:3, 3], [4, 8, 5])
    assert np.allclose(T1[:3, 2], T2[:3, 2]) and np.allclose(T1[:3, :2], -T2[:3, :2])


@given(lengths, angles, coord)
def test_cylindrical_round_trip(r, a, l):
    p = C.cylindrical(r, a, l)[:3, 3]
    sols = C.cylindrical_inverse(p)
    assert any(np.allclose(s.values, [r, a, l], atol=1e-7) for s in sols)
    assert all(np.allclose(C.cylindrical(*s.values)[:3, 3], p, atol=1e-9) for s in sols)


@given(lengths, st.floats(1e-3, np.pi - 1e-3), angles)
def test_spherical_round_trip(r, b, g):
    p = C.spherical(r, b, g)[:3, 3]
    sols = C.spherical_inverse(p)
    assert len(sols) == 2
    assert any(np.allclose(s.values, [r, b, g], atol=1e-6) for s in sols)
    assert all(np.allclose(C.spherical(*s.values)[:3, 3], p, atol=1e-9) for s in sols)


@given(angles, angles, st.floats(-np.pi + 0.05, np.pi - 0.05).filter(lambda t: abs(t) > 0.05),
       st.floats(0.5, 3), st.floats(0.5, 3), st.floats(-1, 1))
def test_anthropomorphic_round_trip(t1, t2, t3, a2, a3, d1):
    kw = dict(a2=a2, a3=a3, d1=d1)
    p = C.anthropomorphic(t1, t2, t3, **kw)[:3, 3]
    if np.hypot(p[0], p[1]) < 1e-6:
        return
    sols = C.anthropomorphic_inverse(p, **kw)
    assert len(sols) == 4
    for s in sols:
        assert np.allclose(C.anthropomorphic(*s.values, **kw)[:3, 3], p, atol=1e-8)
    d = lambda u, v: np.abs((np.asarray(u) - v + np.pi) % (2 * np.pi) - np.pi).max()
    assert min(d(s.values, [t1, t2, t3]) for s in sols) < 1e-6


def test_degenerate_families_and_reach():
    (s,) = C.cylindrical_inverse([0, 0, 3])
    assert s.degenerate and s.free == (1,)
    (s,) = C.spherical_inverse([0, 0, 3])
    assert s.degenerate and s.values[1] == 0
    (s,) = C.spherical_inverse([0, 0, 0])
    assert s.free == (1, 2)
    with pytest.raises(NoSolutionError):
        C.anthropomorphic_inverse([5, 0, 0], a2=1, a3=1)
    sols = C.anthropomorphic_inverse([0, 0, 1.5], a2=1, a3=1)
    assert sols and all(s.degenerate for s in sols)


@given(st.sampled_from(["cartesian", "cylindrical", "spherical"]), lengths, angles, st.floats(0.1, 3),
       st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1)).filter(lambda v: np.linalg.norm(v) > .1),
       angles)
def test_pose_decomposition_reproduces_pose(system, x, y, z, k, th):
    params = {"cartesian": (x, y, z), "cylindrical": (x, y, z), "spherical": (x, z, y)}[system]
    R = tf.matrix_from_axis_angle(k, th)
    T = pose_from(system, params, R)
    sols = decompose_pose(T, system)
    assert sols
    for s in sols:
        Ro = s.meta["orientation"]
        assert np.allclose(pose(C.forward(system, s.values), Ro), T, atol=1e-8)
