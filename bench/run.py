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


# issue 9 item 2: roboticstoolbox's figures on the same kind of poses of the 6R arm, as quoted
# in the issue (measured by its author, not here): one solution a pose from its random restarts
RTB_IK_LM_CPP_MS = 0.08
RTB_IKINE_LM_MS, RTB_IKINE_LM_SUCCESS = 4.2, 0.985


# where numeric IK's time goes (issue 9 item 2), profiled on 64 poses of simple-6r, CPU time,
# 2026-12-17. A pose alone runs ~35 Levenberg–Marquardt steps on its 64 starts (~1,200
# start-steps), each step ~200 numpy calls on arrays of <= 64 rows: per-call overhead, not
# arithmetic, sets the time (~550 us a step), and the step count is set by the starts stuck in
# local minima, stopped at step 40 (every earlier stopping rule tried — progress ratios over 3-8
# steps, cutoffs at 20-25 — lost closed-form branches on 200 poses). In a batch the calls are
# shared by 64 poses and the ~1,200 start-steps a pose cost ~3.5 us each in arithmetic: 0.5 ms a
# pose would need ~8x fewer start-steps (fewer starts or steps), which loses branches too.
NUMERIC_IK_PROFILE = [
    ("a pose alone", "FK + Jacobian + error 42 %, 6x6 solve 18 %, accept/stop rules 17 %, "
                     "normal equations 10 %, retiring rows 8 %"),
    ("in a batch  ", "normal equations 32 %, FK + Jacobian + error 24 %, accept/stop rules 18 %, "
                     "6x6 solve 11 %, retiring rows 6 %"),
]


def _cpu(f, runs: int):
    """Best-of-``runs`` CPU time (process_time: other jobs on the machine do not count) and f's value."""
    best, out = float("inf"), None
    for _ in range(runs):
        t0 = time.process_time()
        out = f()
        best = min(best, time.process_time() - t0)
    return best, out


def numeric_ik(n: int = 200, seed: int = 1) -> None:
    """Numeric IK of the 6R arm (simple-6r) on ``n`` seeded reachable poses: median CPU ms a pose
    alone (`ik --method numeric`, best of 3), CPU ms a pose in a batch (`ik --batch`, best of 2),
    success at 1e-10, and how many of the closed form's branches the 64 starts find, beside
    roboticstoolbox's; then where the time goes."""
    import numpy as np

    from robocalc.core.ik import solve_ik_batch, solve_ik_report, solve_ik_reports
    from robocalc.robots import load_robot

    robot = load_robot("simple-6r")
    Q = np.random.default_rng(seed).uniform(-np.pi, np.pi, (n, robot.n))
    T = robot.fk(Q)
    solve_ik_report(robot, T[0], method="numeric")              # warm-up
    alone, reps = [], []
    for Ti in T:
        t, rep = _cpu(lambda: solve_ik_report(robot, Ti, method="numeric"), 3)
        alone.append(t)
        reps.append(rep)
    t, together = _cpu(lambda: solve_ik_reports(robot, list(T), method="numeric"), 2)
    per_batch = t / n
    same = all(not isinstance(b, Exception) and [s.values.tolist() for s in a.solutions]
               == [s.values.tolist() for s in b.solutions] for a, b in zip(reps, together))

    def ok(rep) -> bool:
        return bool(rep.solutions) and all(s.meta["residual_position"] <= 1e-10
                                           and s.meta["residual_orientation"] <= 1e-10 for s in rep.solutions)

    success = sum(ok(r) for r in reps) / n
    b = solve_ik_batch(robot, T)
    rev = np.array([j.revolute for j in robot.joints])
    want = found = 0
    for k, rep in enumerate(reps):
        for q in b.q[k][b.valid[k]]:
            want += 1
            found += any(np.max(np.abs(np.where(rev, (s.values - q + np.pi) % (2 * np.pi) - np.pi,
                                                s.values - q))) < 1e-6 for s in rep.solutions)
    analytic = statistics.median(_cpu(lambda: solve_ik_report(robot, Ti, method="analytic"), 3)[0] for Ti in T[:50])
    single = statistics.median(alone) * 1e3
    print(f"numeric IK, simple-6r, {n} seeded reachable poses, 64 starts, residual <= 1e-10 (CPU time)")
    print(f"  robocalc, a pose alone (ik --method numeric)  median {single:7.2f} ms/pose   "
          f"(goal <= 2: {'met' if single <= 2 else 'NOT met'}; a closed-form report of the same "
          f"pose: {analytic * 1e3:.2f} ms)")
    print(f"  robocalc, poses together (ik --batch)          {per_batch * 1e3:7.2f} ms/pose   "
          f"(goal <= 0.5: {'met' if per_batch * 1e3 <= 0.5 else 'NOT met'}; same solutions as alone: {same})")
    print(f"  success {success:.1%}; {found}/{want} closed-form branches found "
          f"({sum(len(r.solutions) for r in reps) / n:.2f} solutions/pose)")
    print(f"  roboticstoolbox, quoted in issue 9 (not measured here), one solution a pose:")
    print(f"    C++ ik_LM      {RTB_IK_LM_CPP_MS:7.2f} ms/pose   ratio robocalc/rtb: alone {single / RTB_IK_LM_CPP_MS:.0f}x,"
          f" batch {per_batch * 1e3 / RTB_IK_LM_CPP_MS:.0f}x")
    print(f"    Python ikine_LM {RTB_IKINE_LM_MS:6.2f} ms/pose at {RTB_IKINE_LM_SUCCESS:.1%} success   ratio: alone "
          f"{single / RTB_IKINE_LM_MS:.2f}x, batch {per_batch * 1e3 / RTB_IKINE_LM_MS:.2f}x")
    print("  where the time goes (profiled 2026-12-17, see the comment at NUMERIC_IK_PROFILE in bench/run.py):")
    print("    ~35 steps a pose (starts stuck in local minima run to step 40), ~1,200 start-steps, ~200 numpy")
    print("    calls a step: alone per-call overhead sets the time, in a batch ~3.5 us of arithmetic a start-step")
    for where, split in NUMERIC_IK_PROFILE:
        print(f"    {where}: {split}")

def _cpu_command(argv: list[str], runs: int) -> tuple[float, float]:
    """Best-of-``runs`` wall time and CPU time (user + system) of a fresh interpreter running
    ``argv``: the CPU time is what a loaded machine (CI, shared cores) does not inflate."""
    import resource

    walls, cpus = [], []
    for _ in range(runs):
        r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=dict(os.environ))
        walls.append(time.perf_counter() - t0)
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpus.append(r1.ru_utime - r0.ru_utime + r1.ru_stime - r0.ru_stime)
    return min(walls), min(cpus)


def startup_check_and_help(runs: int = 15) -> None:
    """Start-up of `robocalc check FILE` and `robocalc --help` beside the same baseline and a
    calculator command, as ratios of one run (issue 9 item 3: goal <= 1.5 for check and --help,
    <= 1.3 for the calculator command)."""
    py = sys.executable
    sample = str(HERE.parent / "answers" / "samples" / "01-all-right.toml")
    # measured as an installed robocalc starts, with its bytecode cached: without .pyc files
    # (PYTHONDONTWRITEBYTECODE in a fresh checkout) every run would compile robocalc's modules
    no_pyc = os.environ.pop("PYTHONDONTWRITEBYTECODE", None)
    try:
        for argv in (["rpy", RPY_MATRIX], ["check", sample], ["--help"]):
            subprocess.run([py, "-m", "robocalc", *argv], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        _startup_ratios(py, sample, runs)
    finally:
        if no_pyc is not None:
            os.environ["PYTHONDONTWRITEBYTECODE"] = no_pyc


def _startup_ratios(py: str, sample: str, runs: int) -> None:
    base_wall, base_cpu = _cpu_command([py, "-c", "import numpy, typer, rich"], runs)
    print("start-up of check and --help (best of %d runs; wall and CPU time, ratio to the baseline)" % runs)
    print(f"  {'python -c import numpy, typer, rich':<38} {base_wall * 1e3:7.1f} ms  cpu {base_cpu * 1e3:7.1f} ms")
    for label, argv, goal in (("robocalc rpy MATRIX", ["rpy", RPY_MATRIX], 1.3),
                              ("robocalc check SAMPLE", ["check", sample], 1.5),
                              ("robocalc --help", ["--help"], 1.5)):
        wall, cpu = _cpu_command([py, "-m", "robocalc", *argv], runs)
        r_wall, r_cpu = wall / base_wall, cpu / base_cpu
        print(f"  {label:<38} {wall * 1e3:7.1f} ms  cpu {cpu * 1e3:7.1f} ms  ratio {r_wall:.2f} (cpu {r_cpu:.2f})"
              f"  goal <= {goal:.2f}: {'met' if max(r_wall, r_cpu) <= goal else 'NOT met'}")


PARTS = ["rotations", "fk", "batch", "ik", "checker", "lagrange"]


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
             ("singularities stanford", ["singularities", "stanford"])]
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
