"""Numeric IK speed (issue 9 item 2): simple-6r on 200 seeded reachable poses, CPU time, beside
roboticstoolbox's published figures, and where the floor of a numpy solver lies.

Measured in one run: a pose alone (`ik --method numeric`) and poses together (`ik --batch`),
success at residual 1e-10, the closed form's branches found; then the solver's own counts
(Levenberg–Marquardt steps a pose alone, start-steps a pose in a batch) and the cost of one
step, set against the cost of one numpy call on 64 numbers (alone: call overhead bounds the
time) and of the arithmetic of one start-step (batch: arithmetic bounds it).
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
    """Patch the solver to count its steps (evaluations) and the rows they carry; returns the
    counter and the function that undoes the patch."""
    count = {"steps": 0, "rows": 0}
    original = numeric._Run._eval

    def counted(self, q, *args):
        count["steps"] += 1
        count["rows"] += q.shape[1]
        return original(self, q, *args)

    numeric._Run._eval = counted
    return count, lambda: setattr(numeric._Run, "_eval", original)


def _floors():
    """CPU µs of one numpy call on 64 numbers, and of the arithmetic one start-step needs at
    the batch's 4096 rows (JᵀJ, cos and sin of 6 joints: the least of it)."""
    import numpy as np

    a, b = np.random.default_rng(0).random((2, 64))
    t_call = _cpu(lambda: [np.add(a, b) for _ in range(1000)], 5)[0] / 1000
    J = np.random.default_rng(1).random((6, 6, 4096))
    q = np.random.default_rng(2).random((6, 4096))
    t_jj = _cpu(lambda: np.einsum("kir,kjr->ijr", J, J), 5)[0] / 4096
    t_trig = _cpu(lambda: (np.cos(q), np.sin(q)), 5)[0] / 4096
    return t_call * 1e6, t_jj * 1e6, t_trig * 1e6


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
    finally:
        undo()
    mean_steps = statistics.mean(steps)
    t_call, t_jj, t_trig = _floors()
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
    print(f"    alone: {mean_steps:.1f} steps a pose (median {statistics.median(steps):.0f}; every start's "
          f"steps are iterated together), {step_us:.0f} us a step = {step_us / t_call:.0f} numpy calls "
          f"on 64 numbers ({t_call:.2f} us each);")
    print(f"      2 ms a pose would need <= {2000 / mean_steps:.0f} us a step, "
          f"{2000 / mean_steps / t_call:.0f} such calls for pose, Jacobian, error, 6x6 solve and the "
          f"stopping rules")
    print(f"    batch: {rows:.0f} start-steps a pose (rows carried, retired ones included), "
          f"{start_step_us:.2f} us each; of that the arithmetic of JtJ alone is {t_jj:.2f} us and "
          f"cos/sin of 6 joints {t_trig:.2f} us;")
    print(f"      0.5 ms a pose would need {500 / rows:.2f} us a start-step, or fewer start-steps "
          f"(starts stopped sooner lose branches: see LOCAL_MIN in robocalc/core/ik/numeric.py)")
