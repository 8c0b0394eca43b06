"""Statics (§4.5–4.6, issue 11 "Speed"): ``robocalc statics`` and ``robocalc wrench`` stay numeric
commands (no sympy; start-up ratio against ``import numpy, typer, rich`` ≤ 1.3, as rpy's), and τ = JᵀF
of 10,000 Puma 560 configurations costs little beyond their Jacobians."""

from __future__ import annotations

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



def bench(runs: int = 15, n: int = 10_000) -> None:
    from startup_lines import report

    report("statics and wrench", LINES, runs, GOAL_RATIO)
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
