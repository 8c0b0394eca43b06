"""Issue 12 item 4: a 1,000-point Cartesian straight line for the Puma 560 with the closed-form IK
(vectorised over the poses: core.ik.solve_ik_batch) and the branch kept continuous; goal <= 50 ms.
The FK check of every point and the Jacobian measures are included (core.cartesian_path.straight_line)."""

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

GOAL_MS = 50.0


def bench(n: int = 1000, runs: int = 7) -> None:
    from robocalc.core.cartesian_path import straight_line
    from robocalc.robots import load_robot

    robot = load_robot("puma560")
    T0 = robot.fk(np.radians([10, 20, 30, 40, 50, 60]))
    T1 = robot.fk(np.radians([-30, 10, 40, 20, 60, -20]))
    straight_line(robot, T0, T1, segments=n - 1)           # warm-up (imports, the robot's tables)
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        path = straight_line(robot, T0, T1, segments=n - 1)
        times.append(time.perf_counter() - t0)
    best = min(times) * 1e3
    ok = not path.unreachable and path.max_deviation < 1e-9
    print(f"[cartesian path] Puma 560, {n} points on a straight line, analytic IK, branch continuous")
    print(f"  best of {runs}: {best:.1f} ms (median {sorted(times)[runs // 2] * 1e3:.1f}); "
          f"goal <= {GOAL_MS:.0f} ms: {'met' if best <= GOAL_MS else 'NOT met'}; "
          f"FK check {path.max_deviation:.1e} m, {'all reached' if ok else 'CHECK FAILED'}")


if __name__ == "__main__":
    bench()
