"""Chapter 4 (issue 11 "Speed"): numeric inverse dynamics of 10,000 Puma 560 states by recursive
Newton–Euler against 10,000 Puma Jacobians in the same run (goal <= 5x), the symbolic Uicker–Paul
model of the planar 2R (goal <= 1 s) and of a spatial 3R (goal <= 5 s) after the sympy import,
and the Stanford arm's symbolic M(q) as a fresh command (<= 30 s, or the exit-6 bound)."""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

N = 10_000

_RODS = [{"mass": f"m{i}", "com": [f"-l{i}/2", 0, 0], "inertia": [0, f"m{i}*l{i}^2/12", f"m{i}*l{i}^2/12", 0, 0, 0]}
         for i in (1, 2, 3)]


def _best(f, runs: int = 5) -> float:
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


def _spatial_3r():
    from robocalc.robots import robot_from_dict

    # an elbow arm: a vertical waist then two parallel links, symbolic rods and g
    return robot_from_dict({"name": "spatial-3r-rods", "gravity": [0, 0, "-g"], "links": _RODS,
                            "joints": [{"type": "R", "d": "l1", "a": 0, "alpha": 90},
                                       {"type": "R", "a": "l2"}, {"type": "R", "a": "l3"}]})


STANFORD_LINKS = "\n".join(
    f'[[links]]\nmass = "m{i}"\ncom = [0, 0, "c{i}"]\ninertia = ["Ix{i}", "Iy{i}", "Iz{i}", 0, 0, 0]\n' for i in range(1, 7))


def bench() -> None:
    from robocalc.core.jacobian import fk_jacobian, fk_jacobian_batch
    from robocalc.core.newton_euler import mass_matrix, rne
    from robocalc.robots import DATA_DIR, load_robot

    puma = load_robot("puma560")
    rng = np.random.default_rng(7)
    Q, DQ, DDQ = rng.uniform(-np.pi, np.pi, (3, N, 6))
    QT = np.ascontiguousarray(Q.T)
    t_id = _best(lambda: rne(puma, Q, DQ, DDQ))
    t_jb = _best(lambda: fk_jacobian_batch(puma, QT))
    t_j = _best(lambda: fk_jacobian(puma, Q))
    t_m = _best(lambda: mass_matrix(puma, Q[:1000]), 3)
    print(f"chapter 4: inverse dynamics of {N} Puma 560 states (best of 5)")
    print(f"  Jacobians, fk_jacobian_batch (n, S)            {t_jb * 1e3:7.1f} ms")
    print(f"  Jacobians, fk_jacobian (S, n)                  {t_j * 1e3:7.1f} ms")
    print(f"  τ by Newton–Euler, rne (S, n)                  {t_id * 1e3:7.1f} ms   ({t_id / N * 1e6:.2f} µs a state)")
    print(f"  M(q) of 1,000 states (n unit accelerations)    {t_m * 1e3:7.1f} ms")
    for label, ref in (("fk_jacobian_batch", t_jb), ("fk_jacobian", t_j)):
        ratio = t_id / ref
        print(f"  ratio to {label:<18} {ratio:5.2f}  (goal <= 5: {'met' if ratio <= 5 else 'NOT met'})")
    import sympy  # noqa: F401  (the goals are after the import)

    from robocalc.core.dynamics import symbolic_dynamics

    for label, robot, goal in (("planar 2R, uniform rods", load_robot("planar-2r"), 1.0),
                               ("spatial 3R (elbow), uniform rods", _spatial_3r(), 5.0)):
        t = _best(lambda: symbolic_dynamics(robot), 1)
        print(f"  symbolic D-terms, M, V, G, τ: {label:<34} {t:6.2f} s  (goal <= {goal:g} s: "
              f"{'met' if t <= goal else 'NOT met'})")
    text = (DATA_DIR / "stanford.toml").read_text(encoding="utf-8")
    text = text.replace("[params]", "[params]\n", 1) + "\n" + STANFORD_LINKS
    with tempfile.TemporaryDirectory() as tmp:
        f = Path(tmp) / "stanford-links.toml"
        f.write_text(text, encoding="utf-8")
        env = dict(os.environ)          # the default bound (robocalc.cli.EXACT_SECONDS)
        t0 = time.perf_counter()
        r = subprocess.run([sys.executable, "-m", "robocalc", "dynamics", str(f), "--symbolic"],
                           capture_output=True, text=True, env=env)
        dt = time.perf_counter() - t0
    what = "done" if r.returncode == 0 else f"exit {r.returncode}: {r.stderr.strip()[:90]}"
    print(f"  Stanford arm symbolic (fresh process, the default CPU bound)  {dt:6.2f} s  ({what})")


if __name__ == "__main__":
    bench()
