"""`ik --batch` solved numerically (issue 9 item 2): the poses' starts iterate together, and
each pose's line holds what `ik` gives for that pose alone."""

from __future__ import annotations

import json

import numpy as np

from robocalc.robots import load_robot


def test_batch_numeric_is_ik_pose_by_pose(cli, tmp_path):
    r = load_robot("rrr")
    rng = np.random.default_rng(2)
    poses = [r.fk(rng.uniform(-3, 3, 3)) for _ in range(3)]
    far = np.eye(4)
    far[:3, 3] = [9.0, 0, 0]
    poses.insert(1, far)
    f = tmp_path / "poses.jsonl"
    f.write_text("".join(json.dumps({"T": T.tolist()}) + "\n" for T in poses), encoding="utf-8")
    res = cli(f"ik rrr --batch {f} --method numeric --rad --seeds 24")
    assert res.code == 4                         # the unreachable pose, as alone
    lines = [json.loads(x) for x in res.out.splitlines()]
    assert len(lines) == 4 and lines[1]["solutions"] == [] and lines[1]["code"] == 4
    for T, line in zip(poses, lines):
        if T is far:
            continue
        alone = cli("ik rrr '" + json.dumps(T.tolist()) + "' --method numeric --rad --seeds 24 --json")
        assert alone.code == 0
        qs = [b["value"] for b in json.loads(alone.out)["value"]]
        assert len(line["solutions"]) == len(qs) > 0
        for s, q in zip(line["solutions"], qs):
            np.testing.assert_allclose(s["q"], q, rtol=0, atol=1e-12)
            np.testing.assert_allclose(r.fk(np.array(s["q"])), T, atol=1e-9)
