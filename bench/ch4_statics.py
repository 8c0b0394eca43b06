"""Statics (§4.5–4.6, issue 11 "Speed"): ``robocalc statics`` and ``robocalc wrench`` stay numeric
commands (no sympy; start-up ratio against ``import numpy, typer, rich`` ≤ 1.3, as rpy's), and τ = JᵀF
of 10,000 Puma 560 configurations costs little beyond their Jacobians."""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

GOAL_RATIO = 1.3
LINES = [
    ("rpy I (the reference numeric command)", ["rpy", "[1 0 0; 0 1 0; 0 0 1]"]),
    ("statics stanford Q F --frame tool", ["statics", "stanford", "10,20,0.5,30,40,50", "0,0,10,0,0,20", "--frame", "tool"]),
    ("wrench F --to B (ex. 4.6)", ["wrench", "10,20,15,20,40,10", "--to",
                                   "[0 -0.707 0.707 3; 1 0 0 2.5; 0 0.707 0.707 6; 0 0 0 1]"]),
]


def _time(argv: list[str], runs: int) -> tuple[float, float]:
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        subprocess.run(argv, check=True, stdout=subprocess.DEVNULL, env=dict(os.environ))
        times.append(time.perf_counter() - t0)
    return min(times), statistics.median(times)


def bench(runs: int = 15, n: int = 10_000) -> None:
    py = sys.executable
    base, base_med = _time([py, "-c", "import numpy, typer, rich"], runs)
    print(f"statics and wrench start-up (best of {runs}; median in brackets)")
    print(f"  python -c 'import numpy, typer, rich'      {base * 1e3:7.1f} ms  [{base_med * 1e3:.1f}]")
    for label, argv in LINES:
        t, med = _time([py, "-m", "robocalc", *argv], runs)
        ratio = t / base
        print(f"  robocalc {label:<36} {t * 1e3:7.1f} ms  [{med * 1e3:.1f}]  ratio {ratio:.2f} "
              f"(goal <= {GOAL_RATIO}: {'met' if ratio <= GOAL_RATIO else 'NOT met'})")
    from robocalc.core.jacobian import jacobian
    from robocalc.robots import load_robot

    robot = load_robot("puma560")
    rng = np.random.default_rng(5)
    Q, F = rng.uniform(-np.pi, np.pi, (n, robot.n)), rng.normal(size=(n, 6))
    t0 = time.perf_counter()
    J = jacobian(robot, Q)
    t_j = time.perf_counter() - t0
    t0 = time.perf_counter()
    np.einsum("sij,si->sj", J, F)          # τ = JᵀF for every configuration at once
    t_t = time.perf_counter() - t0
    print(f"  {n} Puma 560 Jacobians {t_j * 1e3:.1f} ms, then τ = JᵀF for all {t_t * 1e3:.2f} ms")
