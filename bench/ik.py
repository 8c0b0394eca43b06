"""Inverse-kinematics throughput: all-branch closed forms (vectorised) and the numeric solver.

Anchor (docs research, same 2-core machine): Robotics Toolbox ``Puma560.ikine_a`` takes about
0.28 ms a pose for ONE branch; ``analytic_ik().solve`` about 0.27 ms for all 8; ``ikine_LM``
about 3.3 ms with 91 % of poses reached to 1e-3.
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))


def _random_q(robot, n: int, rng) -> np.ndarray:
    lo = np.array([j.limits[0] if j.limits else -np.pi for j in robot.joints])
    hi = np.array([j.limits[1] if j.limits else np.pi for j in robot.joints])
    return lo + (hi - lo) * rng.random((n, robot.n))


def analytic(name: str, n: int = 10_000) -> None:
    from robocalc.core.ik import solve_ik_batch
    from robocalc.robots import load_robot

    robot = load_robot(name)
    rng = np.random.default_rng(0)
    Q = _random_q(robot, n, rng)
    T = robot.fk(Q)
    solve_ik_batch(robot, T[:10])                    # warm-up
    times = []
    for _ in range(3):
        t0 = time.perf_counter()
        b = solve_ik_batch(robot, T)                 # includes the FK check of every branch
        times.append(time.perf_counter() - t0)
    t = min(times)
    d = b.q - Q[:, None, :]
    d = (d + np.pi) % (2 * np.pi) - np.pi
    recovered = np.mean(np.any(np.all(np.abs(d) < 1e-7, axis=2) & b.valid, axis=1))
    print(f"  {name:<10} {n} poses, all 8 branches + FK check: {t * 1e3:7.1f} ms "
          f"= {t / n * 1e3:.4f} ms/pose ({b.valid.sum(axis=1).mean():.2f} valid branches/pose, "
          f"original recovered {recovered:.1%}, max residual {b.residual[b.valid].max():.1e})")


def numeric(name: str = "puma560", n: int = 1000, seeds: int = 16, budget: float = 40.0) -> None:
    from robocalc.core.ik.numeric import solve_numeric
    from robocalc.robots import load_robot
    from robocalc.errors import NoSolutionError

    robot = load_robot(name)
    rng = np.random.default_rng(1)
    Q = _random_q(robot, n, rng)
    T = robot.fk(Q)
    times, ok, done = [], 0, 0
    start = time.perf_counter()
    for i in range(n):
        t0 = time.perf_counter()
        try:
            sols = solve_numeric(robot, T[i], n_seeds=seeds, rng_seed=i)
            ok += bool(sols)
        except NoSolutionError:
            pass
        times.append(time.perf_counter() - t0)
        done += 1
        if time.perf_counter() - start > budget:
            break
    print(f"  {name:<10} numeric LM, {seeds} starts, residual ≤ 1e-10: {done} random reachable poses, "
          f"success {ok / done:.1%}, median {statistics.median(times) * 1e3:.2f} ms/pose"
          + ("" if done == n else f" (stopped at the {budget:.0f} s budget)"))


def bench() -> None:
    print("[ik] inverse kinematics (RTB ikine_a ≈ 0.28 ms/pose for one branch; ikine_LM ≈ 3.3 ms)")
    analytic("puma560")
    analytic("simple-6r")
    numeric()


if __name__ == "__main__":
    bench()
