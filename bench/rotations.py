"""Rotations: 100,000 matrices → the book's RPY (2.128), robocalc's vectorised path against references.

The floor does what robocalc does but the gimbal mask: both branches, in plain numpy (issue 9 item 4).

Goal (issue "foundation, rotations"): ≤ 10 ms on the reference machine (scipy took 45 ms there).
"""

from __future__ import annotations

import sys
import timeit
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

N = 100_000
GOAL_MS = 10.0


def _best(fn, runs: int = 7) -> float:
    """Best of ``runs`` single calls (timeit's own repeat)."""
    return min(timeit.repeat(fn, number=1, repeat=runs)) * 1e3


def _plain_numpy_rpy(R):
    """The floor: both branches of (2.128) with plain numpy, as robocalc returns them (branch 2 is
    φ ± π, ±π − ϑ, η ± π); no gimbal mask and no Newton refinement near it."""
    yaw = np.arctan2(R[:, 1, 0], R[:, 0, 0])
    pitch = np.arctan2(-R[:, 2, 0], np.hypot(R[:, 0, 0], R[:, 1, 0]))
    roll = np.arctan2(R[:, 2, 1], R[:, 2, 2])
    first = np.stack((yaw, pitch, roll), axis=-1)
    second = np.stack((np.where(yaw > 0, yaw - np.pi, yaw + np.pi),
                       np.where(pitch > 0, np.pi - pitch, -np.pi - pitch),
                       np.where(roll > 0, roll - np.pi, roll + np.pi)), axis=-1)
    return first, second


def bench(n: int = N) -> dict[str, float]:
    from robocalc.core.euler import matrix_from_angles, angles_from_matrices, rpy_from_matrices

    rng = np.random.default_rng(0)
    A = rng.uniform(-np.pi, np.pi, (n, 3))
    R = matrix_from_angles(A, "zyx", "moving")
    out = {
        "robocalc rpy_from_matrices (both branches + gimbal mask)": _best(lambda: rpy_from_matrices(R)),
        "robocalc angles_from_matrices zyz": _best(lambda: angles_from_matrices(R, "zyz")),
        "floor: plain numpy arctan2, both branches, no gimbal mask": _best(lambda: _plain_numpy_rpy(R)),
        "robocalc matrix_from_angles zyx (reverse)": _best(lambda: matrix_from_angles(A, "zyx")),
    }
    ours, floor = rpy_from_matrices(R), _plain_numpy_rpy(R)
    assert np.allclose(ours.first, floor[0]) and np.allclose(ours.second, floor[1])
    try:
        from scipy.spatial.transform import Rotation
    except ImportError:
        out["scipy"] = float("nan")
    else:
        out["scipy from_matrix(R).as_euler('ZYX')"] = _best(lambda: Rotation.from_matrix(R).as_euler("ZYX"))
    print(f"rotations: {n:,} matrices -> RPY (best of 7)")
    for name, ms in out.items():
        if ms != ms:   # NaN
            print(f"  {name:58s}  skipped (not installed)")
        else:
            print(f"  {name:58s} {ms:8.2f} ms")
    ms = out["robocalc rpy_from_matrices (both branches + gimbal mask)"]
    floor = out["floor: plain numpy arctan2, both branches, no gimbal mask"]
    print(f"  goal <= {GOAL_MS:g} ms: {'met' if ms <= GOAL_MS else 'NOT met'};  "
          f"ratio to the floor {ms / floor:.2f} (robocalc also finds the gimbal rows)")
    return out


if __name__ == "__main__":
    bench()
