"""The floor for ``robocalc ik puma560 --batch FILE``: robocalc's own solver called from a plain script.

Read the poses (a CSV as ``fk --batch`` writes it) with ``np.loadtxt``, call
``robocalc.core.ik.solve_ik_report`` pose by pose, and write the same JSON lines as the command
with ``json.dumps``: no typer, no options, no checks of the input. What is left between the two is
the command's own cost (start-up, reading, writing), not the solver's.

    python bench/plain_ik_batch.py FILE > OUT
"""

import json
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from robocalc.core.ik import solve_ik_report  # noqa: E402
from robocalc.messages import render  # noqa: E402
from robocalc.robots import load_robot  # noqa: E402

COLUMNS = [f"{c}{ax}" for c in "noap" for ax in "xyz"]


def main(path: str) -> None:
    robot = load_robot("puma560")
    with open(path, encoding="utf-8") as fh:
        head = fh.readline().strip().split(",")
    V = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2, usecols=[head.index(c) for c in COLUMNS])
    M = np.zeros((len(V), 4, 4))
    M[:, :3, :] = V.reshape(-1, 4, 3).transpose(0, 2, 1)
    M[:, 3, 3] = 1.0
    scale = 180 / math.pi
    w = sys.stdout
    for T in M:
        rep = solve_ik_report(robot, T, method="auto", seeds=64, rng_seed=0, force=False)
        sols = []
        for s in rep.solutions:
            e = {"branch": render(s.label), "q": [float(v) * scale for v in s.values],
                 "residual": s.meta.get("residual")}
            if s.family:
                e.update({"family": render(s.family, "en"), "free": [robot.joint_names[i] for i in s.free]})
            sols.append(e)
        line = {"T": T.tolist(), "joints": robot.joint_names, "unit": "deg", "solutions": sols,
                "notes": [render(n) for n in rep.notes]}
        w.write(json.dumps(line, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main(sys.argv[1])
