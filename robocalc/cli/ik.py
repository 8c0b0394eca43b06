"""``robocalc ik ROBOT TARGET``: every inverse-kinematics branch (§2.9, Examples 2.26–2.29)."""

from __future__ import annotations

import math
from typing import List, Optional

import numpy as np
import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import Result, emit, fmt_joint, fmt_sig
from robocalc.cli.read import read_robot
from robocalc.core.notes import note
from robocalc.errors import InputError
from robocalc.messages import render

t = i18n.t

CTX = {"ignore_unknown_options": True}   # negative numbers in a target are values, not options

i18n.register({
    "ik.title": {"en": "Inverse kinematics of {robot} ({method})",
                 "mk": "Инверзна кинематика на {robot} ({method})"},
    "ik.analytic": {"en": "closed form", "mk": "аналитички"},
    "ik.numeric": {"en": "numeric", "mk": "нумерички"},
    "ik.branch": {"en": "branch", "mk": "гранка"},
    "ik.residual": {"en": "FK residual", "mk": "FK грешка"},
    "ik.target": {"en": "target", "mk": "цел"},
    "ik.no_target": {"en": "give a target: a 4x4 pose (or - for stdin, @file), or --xy / --xyz",
                     "mk": "дадете цел: 4x4 положба (или - за stdin, @датотека), или --xy / --xyz"},
    "ik.two_targets": {"en": "give either a 4x4 target or --xy/--xyz, not both",
                       "mk": "дадете или 4x4 цел или --xy/--xyz, не двете"},
})

def _parsing():
    from robocalc import parsing

    return parsing


def _target(text: str | None, xy: str | None, xyz: str | None):
    P = _parsing()
    given = [x for x in (text, xy, xyz) if x is not None]
    if not given:
        raise InputError(t("ik.no_target"))
    if len(given) > 1:
        raise InputError(t("ik.two_targets"))
    if xy is not None:
        return P.parse_vector(P.read_input(xy), n=2)
    if xyz is not None:
        return P.parse_vector(P.read_input(xyz), n=3)
    s = P.read_input(text)
    if s.lstrip().startswith("{") and '"T"' in s:
        # a line of `fk --batch --format jsonl`: {"q": [...], "T": 4x4}
        import json

        try:
            obj = json.loads(s)
        except ValueError:
            obj = None
        if isinstance(obj, dict) and "T" in obj and "kind" not in obj:
            s = json.dumps(obj["T"])
    M = np.asarray(P.parse_matrix(s), dtype=float)
    if M.ndim == 2 and M.shape[0] == 1 and M.shape[1] in (2, 3):
        return M[0]
    if M.ndim == 2 and M.shape[1] == 1 and M.shape[0] in (2, 3):
        return M[:, 0]
    if M.shape not in ((4, 4), (3, 4)):
        raise InputError(note("ik.cli.target_shape", rows=M.shape[0], cols=M.shape[1]))
    return M


#: poses in one ik batch (memory does not grow with them; the time is bounded too, cli/batch.py)
MAX_BATCH_POSES = 100_000
#: poses solved together (their numeric starts in one array): bounds memory and the time past the bound
IK_GROUP = 256


def _batch(rb, source: str, method: str, seeds: int, seed: int) -> int:
    """`ik ROBOT --batch FILE`: every pose's branches as JSON lines, each written when solved; a pose
    that fails is an error line, and the exit code is that of the first such pose (4: no solution).
    The poses are read in chunks (robocalc.cli.batch), so a bad pose stops the batch at its chunk."""
    import sys

    from robocalc.cli import batch
    from robocalc.core.ik import solve_ik_reports

    poses = batch.Poses(batch.Batch(source), MAX_BATCH_POSES)
    opts = options.current
    digits = opts.precision if opts.precision_given else None
    scale = [1.0 if (opts.rad or not j.revolute) else 180 / math.pi for j in rb.joints]
    clock = batch.Clock()
    failed, first, done = 0, 0, 0
    w = sys.stdout
    for chunk in poses:
        chunk = list(chunk)
        for g in range(0, len(chunk), IK_GROUP):
            group = chunk[g:g + IK_GROUP]
            # the poses solved numerically have their starts iterated together (issue 9 item 2)
            reports = solve_ik_reports(rb, group, method=method, seeds=seeds, rng_seed=seed, force=opts.force)
            done, failed, first = _write_poses(w, rb, group, reports, clock, done, failed, first, scale, digits)
    if not done:
        raise InputError(note("ik.cli.batch_no_poses"))
    if failed:
        # the exit code of the first pose that failed: 4 (no solution), 3 (not rigid), 2 (bad entries)
        sys.stderr.write(f"robocalc: {render(note('ik.cli.batch_failed', failed=failed, n=done))}\n")
        return first
    return 0


def _write_poses(w, rb, group, reports, clock, done, failed, first, scale, digits):
    """One JSON line a pose (its branches, or its error); the time bound is checked before each
    line after the first, so a stopped batch ends with complete lines."""
    import json

    from robocalc.errors import RobocalcError

    opts = options.current
    for M, rep in zip(group, reports):
        if done:
            clock.check(done)
        line: dict = {"T": M.tolist(), "joints": rb.joint_names, "unit": "rad" if opts.rad else "deg"}
        if isinstance(rep, RobocalcError):
            failed += 1
            first = first or rep.exit_code
            line.update({"solutions": [], "error": render(rep.note or str(rep)), "code": rep.exit_code})
        else:
            sols = []
            for sol in rep.solutions:
                q = [float(v) * k for v, k in zip(sol.values, scale)]
                e = {"branch": render(sol.label), "q": [round(v, digits) if digits is not None else v for v in q],
                     "residual": sol.meta.get("residual")}
                if sol.family:
                    # scripts read the family in English, whatever --lang (as the `ik --json` meta)
                    e.update({"family": render(sol.family, "en"), "free": [rb.joint_names[i] for i in sol.free]})
                sols.append(e)
            line.update({"solutions": sols, "notes": [render(n) for n in rep.notes]})
        w.write(json.dumps(line, ensure_ascii=False) + "\n")
        done += 1
    return done, failed, first



def _entry(robot, sol) -> Result:
    notes = [render(sol.family)] if sol.family else []
    meta = {"residual": sol.meta.get("residual"), "method": sol.meta.get("method")}
    if sol.family:
        meta["family"] = render(sol.family, "en")      # stable for scripts; people read the note
        meta["free"] = [robot.joint_names[i] for i in sol.free]
    label = render(sol.label)
    if all(j.revolute for j in robot.joints):
        return Result("angles", np.asarray(sol.values), title=label, labels=robot.joint_names,
                      notes=notes, meta=meta)
    value = {j.name: Result("angle" if j.revolute else "scalar", float(v), title=j.name)
             for v, j in zip(sol.values, robot.joints)}
    return Result("record", value, title=label, notes=notes, meta=meta)


def _step(item) -> Result:
    """One trace entry of the core (title, kind, value[, labels]): a title or label is a Note or a
    formula string; both are rendered here, in text and in JSON alike."""
    title, kind, value = item[:3]
    title = render(title)
    labels = [render(x) for x in item[3]] if len(item) > 3 and item[3] is not None else None
    if kind == "angle":
        kind, value, labels = "angles", np.array([value]), labels or [""]
        return Result("angles", value, title=title, labels=None if labels == [""] else labels)
    return Result(kind, value, title=title, labels=labels)


def cmd_ik(
    robot: Optional[str] = typer.Argument(None, help="Shipped robot (puma560, stanford, simple-6r, spatial-3r, "
                                                     "planar-2r, ...; see `robocalc robots`) or a .toml file."),
    target: Optional[str] = typer.Argument(None, help="4x4 target pose (any matrix syntax, robocalc "
                                                      "--json output of fk), '-' = stdin, @file."),
    method: str = typer.Option("auto", "--method", help="auto (closed form if the robot has one), "
                                                        "analytic or numeric."),
    param: List[str] = typer.Option([], "--param", help="Give a length a value: --param d2=0.3 (repeatable, "
                                                        "or l1=1,l2=0.5)."),
    dh: Optional[str] = typer.Option(None, "--dh", help="Inline D-H table 'θ d a α; ...' as in fk (q or θ1* marks "
                                     "the joint variable); solved numerically."),
    convention: Optional[str] = typer.Option(None, "--convention", help="For --dh: standard (default) or modified (Craig)."),
    seeds: int = typer.Option(64, "--seeds", min=1, max=500, help="Numeric: number of seeded starts."),
    seed: int = typer.Option(0, "--seed", min=0, max=2**63 - 1,
                             help="Numeric: random seed of the starts (deterministic, ≥ 0)."),
    xy: Optional[str] = typer.Option(None, "--xy", help="Planar point target x,y (planar arms)."),
    xyz: Optional[str] = typer.Option(None, "--xyz", help="Point target x,y,z (positional arms)."),
    phi: Optional[str] = typer.Option(None, "--phi", help="With --xy: the heading φ = θ1 + θ2 (+ θ3)."),
    batch: Optional[str] = typer.Option(None, "--batch", help="Many poses (fk --batch output: CSV or JSON "
                                        "lines, or JSON lines of 4x4 lists), a file or - (stdin); JSON lines out."),
) -> None:
    """Inverse kinematics (§2.9): every branch, each checked by forward kinematics.

    Examples 2.26–2.29; e.g. `robocalc fk puma560 10,20,30,40,50,60 --json | robocalc ik puma560 -`.
    """
    from robocalc.core.ik import solve_ik_report

    opts = options.current
    if dh is not None:
        if target is not None:
            raise InputError(note("ik.cli.dh_target_only"))
        robot, target = None, robot
    rb = read_robot(robot, dh, convention, param)
    if batch is not None:
        if target is not None or xy is not None or xyz is not None or phi is not None:
            raise InputError(note("ik.cli.batch_no_target"))
        code = _batch(rb, batch, method, seeds, seed)
        if code:
            raise typer.Exit(code)
        return
    tgt = _target(target, xy, xyz)
    ph = float(_parsing().parse_angle(phi, rad=opts.rad)) if phi is not None else None
    rep = solve_ik_report(rb, tgt, method=method, phi=ph, seeds=seeds, rng_seed=seed,
                          force=opts.force, steps=opts.steps)
    title = t("ik.title", robot=rb.title or rb.name, method=t(f"ik.{rep.method}"))
    steps = [_step(it) for it in rep.trace]
    meta = {"robot": rb.name, "method": rep.method, "solver": rep.solver, "mode": rep.mode,
            "joints": rb.joint_names, "types": rb.types}
    if opts.json:
        emit(Result("solutions", [_entry(rb, s) for s in rep.solutions], title=title,
                    notes=[render(n) for n in rep.notes], meta=meta, steps=steps))
        return
    notes = [render(n) for n in rep.notes]
    if rb.n <= 3:
        cols = ["#", t("ik.branch"), *rb.joint_names, t("ik.residual")]
        rows = []
        for i, s in enumerate(rep.solutions, 1):
            row = {"#": str(i), t("ik.branch"): render(s.label)}
            row.update({j.name: fmt_joint(v, j.revolute) for v, j in zip(s.values, rb.joints)})
            row[t("ik.residual")] = fmt_sig(s.meta.get('residual', math.nan), 0, "e")
            rows.append(row)
            if s.family:
                notes.append(f"[{i}] {render(s.family)}")
        emit(Result("table", rows, title=title, notes=notes, meta={**meta, "columns": cols},
                    steps=steps))
        return
    # six joints do not fit an 80-column table: one line a branch
    lines = []
    for s in rep.solutions:
        vals = ", ".join(f"{j.name} = {fmt_joint(v, j.revolute)}" for v, j in zip(s.values, rb.joints))
        res = f"{t('ik.residual')} {fmt_sig(s.meta.get('residual', math.nan), 0, 'e')}"
        lines.append(Result("text", f"{vals}  ({res})", title=render(s.label),
                            notes=[render(s.family)] if s.family else []))
    emit(Result("solutions", lines, title=title, notes=notes, meta=meta, steps=steps))


def register(app: typer.Typer) -> None:
    app.command("ik", context_settings=CTX)(cmd_ik)
