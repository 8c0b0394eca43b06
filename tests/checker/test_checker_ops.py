"""The checker's table of operations (robocalc.checker.ops): one table joined from the topic
modules, every name kept, and the core's rounded-rotation policy applied by every operation
that reads a rotation."""

from __future__ import annotations

import math
from importlib import import_module
from types import SimpleNamespace

import numpy as np
import pytest

from robocalc.checker import ops
from robocalc.checker.ops.base import table
from robocalc.errors import NotARotationError

#: every operation name exercise files may call (a lost or renamed one breaks exercise files)
NAMES = {
    "transform.trans", "transform.rot", "transform.rot3", "transform.compose",
    "transform.compose_reversed_rule", "transform.product", "transform.inverse", "transform.transpose",
    "transform.apply", "transform.homogeneous_vector", "transform.unit_direction",
    "frame.complete", "frame.complete_all", "frame.solve_chain",
    "axis_angle.from_matrix", "axis_angle.to_matrix",
    "coords.forward", "coords.unrotated", "coords.inverse", "coords.inverse_of", "coords.forward_each",
    "pose.position", "pose.orientation_angles",
    "euler.from_matrix", "euler.to_matrix", "symbolic.euler_matrix",
    "quaternion.from_axis_angle", "quaternion.rotate", "quaternion.conjugate",
    "angle.add", "angles.add",
    "robot.fk", "robot.fk_symbolic", "robot.link_symbolic", "robot.partial_symbolic",
    "robot.dh_table_symbolic", "ik.solve",
    "workspace.reach_interval", "workspace.reaches_point", "workspace.highest_on_plane",
    "differential.operator", "differential.rk", "differential.dT", "differential.new_frame",
    "differential.exact_motion", "differential.inverse_frame", "differential.relative",
    "differential.from_change", "differential.from_frames", "differential.from_frames_moving",
    "rates.velocity", "rates.jacobian_inverse", "rates.joint_rates", "rates.jacobian_symbolic",
    "rates.differential_ik_6r",
    "jacobian.of_mapping", "jacobian.robot", "jacobian.robot_symbolic", "jacobian.rates",
    "jacobian.rates_singular", "jacobian.times", "jacobian.swap_blocks",
    "frame_motion.given",
    "singularities.det", "singularities.values", "singularities.rank",
    "statics.torques", "statics.J_times_F", "statics.robot_jacobian", "statics.robot_torques",
    "statics.held_wrench", "statics.planar_jacobian",
    "wrench.in_frame", "wrench.to_reference", "wrench.mistake", "wrench.moment_term",
    "dynamics.u", "dynamics.d_terms", "dynamics.tau",
    "lagrange.tau", "lagrange.M", "lagrange.G", "lagrange.M_of_tau", "lagrange.mu", "lagrange.mu_elementwise",
    "lagrange.Ck", "lagrange.kc1",
    "traj.linear", "traj.cubic", "traj.quintic", "traj.poly", "traj.poly_possible", "traj.poly_degree",
    "traj.peak", "traj.cubic_min_duration",
    "cartesian.line_points", "cartesian.line_joints", "cartesian.joint_cubic_deviation", "cartesian.midpoint",
    "lspb.value", "lspb.segment", "lspb.per_delta", "lspb.tb_valid", "sync.durations", "sync.T", "sync.speeds",
    "piecewise.conditions", "via.leg", "via.join",
}


def test_every_operation_name_is_kept():
    assert set(ops.OPS) == NAMES


def test_ops_is_the_union_of_the_topic_modules():
    modules = [import_module(f"robocalc.checker.ops.{m}") for m in ops.MODULES]
    seen: dict[str, str] = {}
    for mod in modules:
        for name, o in mod.OPERATIONS.items():
            assert name not in seen, (name, seen.get(name), mod.__name__)
            seen[name] = mod.__name__
            assert ops.OPS[name] is o
    assert set(seen) == set(ops.OPS)


def test_every_argument_type_has_a_parser():
    for o in ops.OPS.values():
        for t in o.params.values():
            assert t.rstrip("?") in ops.TYPES, (o.name, t)
    assert {"steps", "robot"} <= ops.TYPES          # declared by their topic modules


def test_table_rejects_a_name_twice():
    _, op = table()
    op("x.y", a="scalar")(lambda a: a)
    with pytest.raises(ValueError, match="twice"):
        op("x.y", a="scalar")(lambda a: a)


def _module(name, operations, arg_types=None):
    return SimpleNamespace(__name__=name, OPERATIONS=operations, ARG_TYPES=arg_types or {})


def test_join_rejects_duplicates_and_unknown_types():
    one, op1 = table()
    op1("a.b", x="scalar")(lambda x: x)
    two, op2 = table()
    op2("a.b", x="scalar")(lambda x: x)
    with pytest.raises(ValueError, match="'a.b' is declared twice"):
        ops.join([_module("m1", one), _module("m2", two)])
    with pytest.raises(ValueError, match="argument type 'w' is declared twice"):
        ops.join([_module("m1", {}, {"w": str}), _module("m2", {}, {"w": str})])
    odd, op3 = table()
    op3("c.d", x="colour")(lambda x: x)
    with pytest.raises(ValueError, match="unknown argument type 'colour'"):
        ops.join([_module("m3", odd)])
    joined, parsers = ops.join([_module("m3", odd, {"colour": str})])     # a module's own type
    assert joined["c.d"] is odd["c.d"] and parsers["colour"] is str


def test_a_new_topic_module_needs_only_its_name_in_modules():
    new, op = table()

    @op("chapter3.double", x="scalar")
    def _double(x):
        return 2 * x

    joined, parsers = ops.join([*(import_module(f"robocalc.checker.ops.{m}") for m in ops.MODULES),
                                _module("robocalc.checker.ops.chapter3", new)])
    assert set(joined) == NAMES | {"chapter3.double"}
    assert joined["chapter3.double"].func(parsers["scalar"]("3")) == 6


def _scaled_rotation(err: float) -> np.ndarray:
    """Rot(z, 30°)·s with ‖RᵀR − I‖_F = err (a rotation written with rounded entries)."""
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    return R * math.sqrt(1 + err / math.sqrt(3))


@pytest.mark.parametrize("call", [
    lambda R, f: ops.call("transform.inverse", {"T": np.pad(R, ((0, 1), (0, 1))) + np.diag([0, 0, 0, 1.0]),
                                                 "force": f}),
    lambda R, f: ops.call("axis_angle.from_matrix", {"R": R, "force": f}),
    lambda R, f: ops.call("euler.from_matrix", {"R": R, "seq": "zyz", "force": f}),
], ids=["transform.inverse", "axis_angle.from_matrix", "euler.from_matrix"])
def test_rotations_are_read_with_the_cores_rounded_rotation_limit(call):
    from robocalc.core.transforms import ROUNDED_ROTATION_TOL, rotation_error

    within = _scaled_rotation(0.6 * ROUNDED_ROTATION_TOL)     # 3e-3: the book's 3-decimal rounding
    beyond = _scaled_rotation(2 * ROUNDED_ROTATION_TOL)
    assert rotation_error(within)[0] == pytest.approx(0.6 * ROUNDED_ROTATION_TOL)
    call(within, False)
    with pytest.raises(NotARotationError):
        call(beyond, False)
    call(beyond, True)                                        # force: the nearest rotation
