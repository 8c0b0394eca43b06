"""`make bench`: start-up time and the throughput goals of the issues, printed side by side.

Each part is a module of this folder with a ``bench()`` function; a part that cannot run
(e.g. an optional peer library missing) says why and the others go on.
"""

from __future__ import annotations

import importlib
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
sys.path.insert(0, str(HERE))

RPY_MATRIX = "[0.354 -0.573 0.739; 0.612 0.739 0.281; -0.707 0.354 0.612]"


def _time_command(argv: list[str], runs: int) -> float:
    """Best-of-``runs`` wall time of a fresh interpreter running ``argv`` (seconds)."""
    times = []
    env = dict(os.environ)
    for _ in range(runs):
        t0 = time.perf_counter()
        subprocess.run(argv, check=True, stdout=subprocess.DEVNULL, env=env)
        times.append(time.perf_counter() - t0)
    return min(times), statistics.median(times)


def startup(runs: int = 15) -> None:
    py = sys.executable
    # numpy, typer and rich were byte-compiled by pip at install; the editable robocalc was not,
    # and PYTHONDONTWRITEBYTECODE may be set: compile it too, so both sides start alike
    import compileall

    compileall.compile_dir(str(HERE.parent / "robocalc"), quiet=1)
    base_min, base_med = _time_command([py, "-c", "import numpy, typer, rich"], runs)
    cmd = [py, "-m", "robocalc", "rpy", RPY_MATRIX]
    cli_min, cli_med = _time_command(cmd, runs)
    ratio = cli_min / base_min
    print("start-up (best of %d runs; median in brackets)" % runs)
    print(f"  python -c 'import numpy, typer, rich'   {base_min * 1e3:7.1f} ms  [{base_med * 1e3:.1f}]")
    print(f"  robocalc rpy MATRIX                      {cli_min * 1e3:7.1f} ms  [{cli_med * 1e3:.1f}]")
    print(f"  ratio {ratio:.2f}  (goal <= 1.30: {'met' if ratio <= 1.3 else 'NOT met'})")
    probe = subprocess.run(
        [py, "-c", "import sys, runpy; sys.argv=['robocalc','rpy',%r]\n"
                   "from robocalc.cli import main; main(sys.argv[1:]); "
                   "print('sympy imported' if 'sympy' in sys.modules else 'sympy not imported', file=sys.stderr)"
         % RPY_MATRIX], capture_output=True, text=True)
    print("  " + (probe.stderr.strip().splitlines() or ["?"])[-1])


def numeric_ik() -> None:
    """Numeric IK of the 6R arm beside roboticstoolbox's figures (issue 9 item 2): bench/numeric_ik.py."""
    importlib.import_module("numeric_ik").bench()


def startup_check_and_help(runs: int = 15) -> None:
    """Start-up of `robocalc check FILE`, `robocalc --help` and a calculator command beside the
    same baseline, as ratios of one interleaved run (issue 9 item 3): bench/startup.py."""
    import startup as startup_part

    startup_part.bench(runs)


PARTS = ["rotations", "fk", "batch", "ik", "checker", "ch4_statics", "dynamics", "lagrange", "trajectory", "traj_segments", "traj_lspb", "cartesian_path", "plots"]


def chapter3(n: int = 10_000, seed: int = 3) -> None:
    """Issue 10 "Speed": J0 of n Puma configurations against n FK in the same run (goal <= 3), and
    the symbolic commands of chapter 3 as fresh processes, sympy import included (goal < 3 s each)."""
    import numpy as np

    from robocalc.core.jacobian import fk_jacobian_batch
    from robocalc.robots import load_robot

    robot = load_robot("puma560")
    Q = np.random.default_rng(seed).uniform(-np.pi, np.pi, (n, robot.n))
    QT = np.ascontiguousarray(Q.T)

    def best(f, runs=5):
        times = []
        for _ in range(runs):
            t0 = time.perf_counter()
            f()
            times.append(time.perf_counter() - t0)
        return min(times)

    t_fk = best(lambda: robot.fk(Q))
    t_j = best(lambda: fk_jacobian_batch(robot, QT))
    ratio = t_j / t_fk
    print(f"chapter 3: Jacobians of {n} Puma 560 configurations (best of 5)")
    print(f"  fk (N, 6) batch                           {t_fk * 1e3:7.1f} ms")
    print(f"  J0 (fk_jacobian_batch, T and J together)  {t_j * 1e3:7.1f} ms   "
          f"({t_j / n * 1e6:.2f} µs a configuration; rtb jacob0 ~180 µs)")
    print(f"  ratio {ratio:.2f}  (goal <= 3: {'met' if ratio <= 3 else 'NOT met'})")
    py = sys.executable
    cases = [("jacobian stanford --symbolic", ["jacobian", "stanford", "--symbolic"]),
             ("jacobian simple-6r --symbolic", ["jacobian", "simple-6r", "--symbolic"]),
             ("singularities planar-2r --rows dx,dy", ["singularities", "planar-2r", "--rows", "dx,dy"]),
             ("singularities planar-3r", ["singularities", "planar-3r"]),
             ("singularities scara", ["singularities", "scara"]),
             ("singularities stanford", ["singularities", "stanford"]),
             ("singularities simple-6r", ["singularities", "simple-6r"])]
    print("  symbolic commands, fresh process with the sympy import (best of 3; median in brackets)")
    for label, argv in cases:
        t_min, t_med = _time_command([py, "-m", "robocalc", *argv], 3)
        verdict = "met" if t_min < 3 else "NOT met"
        print(f"  {label:<40} {t_min:6.2f} s  [{t_med:.2f}]  (goal < 3 s: {verdict})")


def main() -> int:
    print("robocalc benchmarks\n")
    startup()
    print()
    startup_check_and_help()
    for name in PARTS:
        print()
        try:
            mod = importlib.import_module(name)
        except ImportError as e:
            print(f"[{name}] skipped: {e}")
            continue
        try:
            mod.bench()
        except Exception as e:  # one failing part must not hide the others
            print(f"[{name}] failed: {type(e).__name__}: {e}")
    print()
    try:
        numeric_ik()
    except Exception as e:
        print(f"[numeric ik] failed: {type(e).__name__}: {e}")
    print()
    try:
        chapter3()
    except Exception as e:
        print(f"[chapter 3] failed: {type(e).__name__}: {e}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
