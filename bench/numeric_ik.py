"""Numeric IK speed (issue 9 item 2): simple-6r on 200 seeded reachable poses, CPU time, beside
roboticstoolbox's published figures, and where the floor of a numpy solver lies.

Measured in one run: a pose alone (`ik --method numeric`) and poses together (`ik --batch`),
success at residual 1e-10, the closed form's branches found; then the solver's own counts
(Levenberg–Marquardt steps a pose alone, start-steps a pose in a batch) and the cost of one
step, set against the fixed cost of a step of one start (alone: numpy's per-call overhead
bounds the time) and the arithmetic of one start-step (batch: arithmetic bounds it).
"""

from __future__ import annotations

import statistics
import time

# roboticstoolbox's figures on the same kind of poses of the 6R arm, as quoted in issue 9
# (measured by its author, not here): one solution a pose from its random restarts
RTB_IK_LM_CPP_MS = 0.08
RTB_IKINE_LM_MS, RTB_IKINE_LM_SUCCESS = 4.2, 0.985


def _cpu(f, runs: int):
    """Best-of-``runs`` CPU time (process_time: other jobs on the machine do not count) and f's value."""
    best, out = float("inf"), None
    for _ in range(runs):
        t0 = time.process_time()
        out = f()
        best = min(best, time.process_time() - t0)
    return best, out


def _counting(numeric):
    """Patch the solver to count its steps (evaluations), the rows they carry and the CPU time
    of its iterations; returns the counter and the function that undoes the patch."""
    count = {"steps": 0, "rows": 0, "cpu": 0.0}
    original, original_run = numeric._Run._eval, numeric._Run.run

    def counted(self, q, *args):
        count["steps"] += 1
        count["rows"] += q.shape[1]
        return original(self, q, *args)

    def timed(self, q):
        t0 = time.process_time()
        try:
            return original_run(self, q)
        finally:
            count["cpu"] += time.process_time() - t0

    numeric._Run._eval, numeric._Run.run = counted, timed

    def undo():
        numeric._Run._eval, numeric._Run.run = original, original_run

    return count, undo


def _floors():
    """CPU µs of the arithmetic of one start-step at the batch's 4096 rows that no numpy
    formulation avoids: JᵀJ (an einsum) and the cos and sin of 6 joints."""
    import numpy as np

    J = np.random.default_rng(1).random((6, 6, 4096))
    q = np.random.default_rng(2).random((6, 4096))
    t_jj = _cpu(lambda: np.einsum("kir,kjr->ijr", J, J), 5)[0] / 4096
    t_trig = _cpu(lambda: (np.cos(q), np.sin(q)), 5)[0] / 4096
    return t_jj * 1e6, t_trig * 1e6


def bench(n: int = 200, seed: int = 1) -> None:
    import numpy as np

    from robocalc.core.ik import numeric, solve_ik_batch, solve_ik_report, solve_ik_reports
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

    count, undo = _counting(numeric)
    try:
        steps = []
        for Ti in T:
            count["steps"] = 0
            numeric.solve_numeric(robot, Ti)
            steps.append(count["steps"])
        count["rows"] = 0
        numeric.solve_many(robot, T)
        rows = count["rows"] / n
        # the fixed cost of a step: one start, so no arithmetic to speak of, only numpy's calls
        count["steps"], count["cpu"] = 0, 0.0
        numeric.solve_many(robot, T[:50], n_seeds=1, chunk_rows=1)
        step_one_us = count["cpu"] * 1e6 / count["steps"]
    finally:
        undo()
    mean_steps = statistics.mean(steps)
    t_jj, t_trig = _floors()
    step_us = statistics.mean(alone) * 1e6 / mean_steps
    start_step_us = per_batch * 1e6 / rows

    print(f"numeric IK, simple-6r, {n} seeded reachable poses, 64 starts, residual <= 1e-10 (CPU time)")
    print(f"  robocalc, a pose alone (ik --method numeric)  median {single:7.2f} ms/pose   "
          f"(goal <= 2: {'met' if single <= 2 else 'NOT met'}; a closed-form report of the same "
          f"pose: {analytic * 1e3:.2f} ms)")
    print(f"  robocalc, poses together (ik --batch)          {per_batch * 1e3:7.2f} ms/pose   "
          f"(goal <= 0.5: {'met' if per_batch * 1e3 <= 0.5 else 'NOT met'}; same solutions as alone: {same})")
    print(f"  success {success:.1%}; {found}/{want} closed-form branches found "
          f"({sum(len(r.solutions) for r in reps) / n:.2f} solutions/pose)")
    print("  roboticstoolbox, quoted in issue 9 (not measured here), one solution a pose:")
    print(f"    C++ ik_LM      {RTB_IK_LM_CPP_MS:7.2f} ms/pose   ratio robocalc/rtb: alone {single / RTB_IK_LM_CPP_MS:.0f}x,"
          f" batch {per_batch * 1e3 / RTB_IK_LM_CPP_MS:.0f}x")
    print(f"    Python ikine_LM {RTB_IKINE_LM_MS:6.2f} ms/pose at {RTB_IKINE_LM_SUCCESS:.1%} success   ratio: alone "
          f"{single / RTB_IKINE_LM_MS:.2f}x, batch {per_batch * 1e3 / RTB_IKINE_LM_MS:.2f}x")
    print("  where the floor is (same run):")
    print(f"    alone: {mean_steps:.1f} steps a pose (median {statistics.median(steps):.0f}; the 64 starts step "
          f"together), {step_us:.0f} us a step; a step of 1 start costs {step_one_us:.0f} us (numpy's")
    print(f"      per-call cost of its 100-odd calls: pose, Jacobian, error, 6x6 solve, stopping rules), so "
          f"{mean_steps:.0f} steps cost >= {mean_steps * step_one_us / 1e3:.1f} ms whatever the arithmetic; "
          f"2 ms needs <= {2000 / mean_steps:.0f} us a step")
    print(f"    batch: {rows:.0f} start-steps a pose (ended rows carried until a quarter has ended), "
          f"{start_step_us:.2f} us each; JtJ alone costs {t_jj:.2f} us of it and cos/sin {t_trig:.2f} us;")
    print(f"      0.5 ms a pose needs {500 / rows:.2f} us a start-step, or fewer start-steps "
          f"(stopping starts sooner lost branches: LOCAL_MIN in robocalc/core/ik/numeric.py)")
