"""``robocalc traj line|taylor``: Cartesian paths (§5.6), example 5.7 (table 5.2) and Taylor's algorithm.

``traj line ROBOT FROM TO``: the straight line (or, with ``--via P``, the circular arc through P) in N
equal segments or at Δt with s(t), IK at every point (the branch continuous), a table like the book's
table 5.2 with the FK check (the tip's distance from the line), notes for points out of reach and joint
jumps. ``--compare-joint-space Q0;QF``: the rest-to-rest joint-space cubic between two joint vectors
(what table 5.2 prints) against the line. ``traj taylor ROBOT FROM TO --eps E``: the knots of Taylor's
bounded-deviation algorithm. FROM/TO: points x,y (planar arms) or x,y,z, or 4×4 poses.
"""

from __future__ import annotations

import math
from typing import List, Optional

import numpy as np
import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import RENDERERS, Result, angle_value, emit, fmt, table_renderables, text_of
from robocalc.errors import InputError

CTX = {"ignore_unknown_options": True}   # FROM/TO such as -1.366,1.366 are values, not options

i18n.register({
    "tc.line": {"en": "Cartesian straight line of {robot}: {n} segments, IK at every point (§5.6, example 5.7)",
                "mk": "Праволиниска траекторија на {robot}: {n} сегменти, инверзна кинематика во секоја точка "
                      "(§5.6, пример 5.7)"},
    "tc.line_diff": {"en": "Cartesian straight line of {robot}: {n} segments, differential motions D_q = J⁻¹D (5.126)",
                     "mk": "Праволиниска траекторија на {robot}: {n} сегменти, диференцијални движења D_q = J⁻¹D (5.126)"},
    "tc.arc": {"en": "Circular arc of {robot} through three points: {n} segments, IK at every point (beyond the book)",
               "mk": "Кружен лак на {robot} низ три точки: {n} сегменти, инверзна кинематика во секоја точка "
                     "(надвор од книгата)"},
    "tc.branch": {"en": "branch {k}: {label}", "mk": "гранка {k}: {label}"},
    "tc.deviation": {"en": "FK check", "mk": "FK проверка"},
    "tc.error": {"en": "from point", "mk": "од точката"},
    "tc.dev_line": {"en": "FK check: distance of FK(q) from the line; largest {d}",
                    "mk": "FK проверка: оддалеченост на FK(q) од правата; најголема {d}"},
    "tc.dev_arc": {"en": "FK check: distance of FK(q) from the planned point; largest {d}",
                   "mk": "FK проверка: оддалеченост на FK(q) од планираната точка; најголема {d}"},
    "tc.drift": {"en": "drift of the differential method: FK(q) is {d} from the line at most, {e} from its planned point",
                 "mk": "отстапување на диференцијалниот метод: FK(q) е најмногу {d} од правата, {e} од планираната точка"},
    "tc.unit": {"en": "joint angles in {unit}", "mk": "аглите на зглобовите во {unit}"},
    "tc.point_bad": {"en": "{what} must be a point x,y or x,y,z or a 4x4 pose, not shape {shape}",
                     "mk": "{what} мора да е точка x,y или x,y,z или положба 4x4, а не облик {shape}"},
    "tc.bad_branch": {"en": "--branch is a number (1, 2, … as `robocalc ik` lists them) or all, not {got!r}",
                      "mk": "--branch е број (1, 2, … како што ги наведува `robocalc ik`) или all, а не {got!r}"},
    "tc.segments_twice": {"en": "give the number of points either as --segments N or as --samples N+1, not both",
                          "mk": "дадете го бројот точки или како --segments N или како --samples N+1, не двете"},
    "tc.dt_tf": {"en": "--dt and --tf go together", "mk": "--dt и --tf одат заедно"},
    "tc.via_alone": {"en": "--via (a circular arc) takes equal segments and IK at every point: not --dt or "
                           "--method differential",
                     "mk": "--via (кружен лак) оди со еднакви сегменти и инверзна кинематика во секоја точка: не "
                           "со --dt или --method differential"},
    "tc.compare_bad": {"en": "--compare-joint-space takes Q0;QF (two joint vectors), e.g. '30,30;150,-30'",
                       "mk": "--compare-joint-space прима Q0;QF (два вектори на зглобови), на пр. '30,30;150,-30'"},
    "tc.compare_label": {"en": "FK of the joint-space cubic", "mk": "FK на кубниот полином во просторот на зглобовите"},
    "tc.compare_title": {"en": "joint-space cubic θ(s) = θ0 + (θf − θ0)(3s² − 2s³) (5.16) against the line",
                         "mk": "кубна траекторија во просторот на зглобовите θ(s) = θ0 + (θf − θ0)(3s² − 2s³) (5.16) "
                               "наспроти правата"},
    "tc.compare_note": {"en": "FK of the joint-space values leaves the line: largest distance from the listed point {p}, "
                              "from the line {l} (|Δ| across it)",
                        "mk": "FK на вредностите од просторот на зглобовите ја напушта правата: најголема оддалеченост "
                              "од наведената точка {p}, од правата {l} (|Δ| нанапреку)"},
    "tc.to_point": {"en": "to point", "mk": "до точката"},
    "tc.to_line": {"en": "to line", "mk": "до правата"},
    "tc.loop": {"en": "the loop of §5.6: 1 conditions; 2 t = t + Δt; 3 the pose T(t) on the line; 4 IK → q(t); "
                      "5 q(t) to the controller; 6 repeat until the end",
                "mk": "јамката од §5.6: 1 услови; 2 t = t + Δt; 3 положбата T(t) на правата; 4 инверзна "
                      "кинематика → q(t); 5 q(t) до управувачот; 6 повтори до крајот"},
    "tc.conditions": {"en": "1 conditions: start, end, segments", "mk": "1 услови: почеток, крај, сегменти"},
    "tc.H": {"en": "H = T_i⁻¹·T_f (5.125)", "mk": "H = T_i⁻¹·T_f (5.125)"},
    "tc.k_theta": {"en": "H as one translation and one rotation about k (option 3)",
                   "mk": "H како една транслација и една ротација околу k (начин 3)"},
    "tc.step": {"en": "2–3 the step along the line Δp = (P_f − P_0)/N", "mk": "2–3 чекорот по правата Δp = (P_f − P_0)/N"},
    "tc.first_ik": {"en": "4 IK at point 1: every branch (--branch K takes the K-th)",
                    "mk": "4 инверзна кинематика во точката 1: сите гранки (--branch K ја зема K-тата)"},
    "tc.first_D": {"en": "D of one step and D_q = J⁻¹D at point 1 (5.126)",
                   "mk": "D на еден чекор и D_q = J⁻¹D во точката 1 (5.126)"},
    "tc.taylor": {"en": "Taylor's algorithm on the line of {robot}: ε = {eps}, {n} segments (lines 5314–5322)",
                  "mk": "Тајлоров алгоритам на правата на {robot}: ε = {eps}, {n} сегменти (редови 5314–5322)"},
    "tc.knots": {"en": "knots", "mk": "јазли"},
    "tc.segments": {"en": "segments", "mk": "сегменти"},
    "tc.levels": {"en": "largest deviation tested at depth {levels}", "mk": "најголемо отстапување на длабочина {levels}"},
    "tc.within": {"en": "≤ ε", "mk": "≤ ε"},
    "tc.yes": {"en": "yes", "mk": "да"},
    "tc.no": {"en": "no (depth limit)", "mk": "не (граница на длабочината)"},
    "tc.trace": {"en": "each test: joint midpoint q_m = (q_a + q_b)/2, FK(q_m) against the Cartesian midpoint",
                 "mk": "секоја проверка: средна точка на зглобовите q_m = (q_a + q_b)/2, FK(q_m) наспроти Декартовата "
                       "средна точка"},
    "tc.split": {"en": "split", "mk": "поделен"},
    "tc.depth": {"en": "depth", "mk": "длабочина"},
    "tc.from": {"en": "from", "mk": "од"},
    "tc.to": {"en": "to", "mk": "до"},
})

t = i18n.t


# ---------------------------------------------------------------- reading

def _point(text: str, what: str) -> np.ndarray:
    """A point x,y / x,y,z, or a 4×4 pose (any matrix syntax, - or @file), checked rigid."""
    from robocalc import parsing as P
    from robocalc.cli.read import require_transform

    s = P.read_input(text)
    M = np.asarray(P.parse_matrix(s), float)
    if M.ndim == 2 and 1 in M.shape and M.size in (2, 3):
        return M.ravel()
    if M.shape == (3, 4):
        M = np.vstack([M, [0, 0, 0, 1]])
    if M.shape != (4, 4):
        raise InputError(t("tc.point_bad", what=what, shape="x".join(map(str, M.shape))))
    return require_transform(M, [])


def _branches(text: str) -> list | None:
    """--branch K (1-based as `ik` lists them) -> [K−1]; all -> None (every branch of the start)."""
    s = text.strip().lower()
    if s == "all":
        return None
    try:
        k = int(s)
    except ValueError:
        raise InputError(t("tc.bad_branch", got=text)) from None
    if k < 1:
        raise InputError(t("tc.bad_branch", got=text))
    return [k - 1]


def _segments(segments: Optional[int], samples: Optional[int]) -> int:
    if segments is not None and samples is not None:
        raise InputError(t("tc.segments_twice"))
    if samples is not None:
        from robocalc.cli.trajectory import check_samples

        return check_samples(samples) - 1
    return 10 if segments is None else segments


def _unit() -> str:
    return "rad" if options.current.rad else "deg"


def _jv(robot, q) -> list:
    """Joint values as shown (degrees or radians for R, lengths for P); None where out of reach."""
    out = []
    for v, j in zip(q, robot.joints):
        if not math.isfinite(v):
            out.append(None)
        else:
            out.append(angle_value(float(v)) if j.revolute else float(v))
    return out


# ---------------------------------------------------------------- rendering

def _render(r: Result) -> list:
    v = r.value
    out: list = []
    if r.title:
        out.append((text_of(r.title), "bold"))
    rows = [["—" if x is None else x for x in row] for row in v["rows"]]
    heads = r.meta.get("_headers", {})
    cols = list(v["columns"])
    if len(cols) > 9 and "s" not in cols:
        # six joints and x, y, z do not fit 80 columns: the planned position stays in --json
        keep = [i for i, c in enumerate(cols) if c not in ("x", "y", "z")]
        cols = [cols[i] for i in keep]
        rows = [[row[i] for i in keep] for row in rows]
    out.extend(table_renderables("", [heads.get(c, c) for c in cols], rows))
    # the notes follow (output._renderables), then the tables of --compare-joint-space / taylor
    for sub in r.meta.get("_tables", []):
        out.append((text_of(sub["title"]), "bold"))
        out.extend(table_renderables("", [heads.get(c, c) for c in sub["columns"]],
                                     [["—" if x is None else x for x in row] for row in sub["rows"]]))
    return out


RENDERERS["cartesian_path"] = _render


def _headers(robot) -> dict:
    h = {"deviation": t("tc.deviation"), "error": t("tc.error"), "to_point": t("tc.to_point"),
         "to_line": t("tc.to_line"), "depth": t("tc.depth"), "within": t("tc.within"), "from": t("tc.from"),
         "to": t("tc.to"), "split": t("tc.split")}
    unit = "" if options.current.rad else "°"
    for j in robot.joints:
        if j.revolute and unit:
            h[j.name] = f"{j.name} ({unit})"
    return h


def _path_result(robot, path, k_shown: int | None, title, with_time: bool, sols_labels) -> Result:
    from robocalc.messages import render

    k = path.reached.shape[1]
    axes = ["x", "y", "z"][:k]
    cols = ["#"] + (["t"] if with_time else []) + axes + robot.joint_names + ["deviation"]
    if path.method == "differential":
        cols.append("error")
    rows = []
    for i in range(len(path.s)):
        row = [i + 1] + ([float(path.t[i])] if with_time else [])
        row += [float(x) for x in path.planned[i]]
        row += _jv(robot, path.q[i])
        d = path.deviation[i]
        row.append(float(d) if math.isfinite(d) else None)
        if path.method == "differential":
            e = path.error[i]
            row.append(float(e) if math.isfinite(e) else None)
        rows.append(row)
    notes: list = []
    if path.line is not None:
        notes.append(t("tc.dev_line", d=fmt(path.max_deviation)))
    else:
        notes.append(t("tc.dev_arc", d=fmt(path.max_deviation)))
    if path.method == "differential":
        e = path.error[np.isfinite(path.error)]
        notes.append(t("tc.drift", d=fmt(path.max_deviation), e=fmt(float(e.max()) if e.size else math.nan)))
    notes.extend(path.notes)
    value = {"columns": cols, "rows": rows, "unit": _unit(),
             "branch": render(path.branch) if path.branch is not None else None,
             "max_deviation": path.max_deviation,
             "unreachable": [i + 1 for i in path.unreachable],
             "jumps": [{"point": i + 1, "joint": robot.joint_names[j], "step": angle_value(st)
                        if robot.joints[j].revolute else st} for i, j, st in path.jumps],
             "condition": [None if not math.isfinite(c) else float(c) for c in path.condition],
             "manipulability": [None if not math.isfinite(w) else float(w) for w in path.manipulability]}
    label = render(path.branch) if path.branch is not None else ""
    ttl = t("tc.branch", k=k_shown, label=label) if k_shown is not None else title
    return Result("cartesian_path", value, title=ttl, notes=notes,
                  meta={"_headers": _headers(robot), "method": path.method, "solver": path.solver,
                        "mode": path.mode})


def _steps(robot, start, end, n, path, sols, method) -> list[Result]:
    from robocalc.core.cartesian_path import _as_pose
    from robocalc.core.transforms import homogeneous_inverse
    from robocalc.messages import render

    steps = [Result("text", t("tc.loop"))]
    Ti, mode = _as_pose(start)
    Tf, _ = _as_pose(end)
    k = {"xy": 2, "xyz": 3, "pose": 3}[mode]
    steps.append(Result("record", {"P0": Result("point", Ti[:k, 3]), "Pf": Result("point", Tf[:k, 3]),
                                   "N": Result("scalar", float(n))}, title=t("tc.conditions")))
    if mode == "pose":
        from robocalc.core.axis_angle import rotation_vector

        H = homogeneous_inverse(Ti) @ Tf
        steps.append(Result("transform", H, title=t("tc.H")))
        kt = rotation_vector(H[:3, :3])
        th = float(np.linalg.norm(kt))
        steps.append(Result("axis_angle", (kt / th if th > 0 else np.array([0.0, 0.0, 1.0]), th),
                            title=t("tc.k_theta")))
    steps.append(Result("vector", (Tf[:k, 3] - Ti[:k, 3]) / max(n, 1), title=t("tc.step")))
    if sols:
        steps.append(Result("table", [{"#": str(i + 1), "branch": render(s.label),
                                       **{j.name: fmt(angle_value(v) if j.revolute else v)
                                          for v, j in zip(s.values, robot.joints)}}
                                      for i, s in enumerate(sols)],
                            title=t("tc.first_ik"), meta={"columns": ["#", "branch", *robot.joint_names]}))
    if method == "differential" and len(path.s) > 1 and np.all(np.isfinite(path.q[1])):
        from robocalc.core.cartesian_path import joint_step

        D = np.zeros(6)
        D[:k] = path.poses[1, :k, 3] - path.poses[0, :k, 3]
        steps.append(Result("record", {"D": Result("vector", D),
                                       "D_q": Result("vector", [angle_value(x) if j.revolute else x for x, j in
                                                               zip(joint_step(robot, path.q[0], path.q[1]),
                                                                   robot.joints)])},
                            title=t("tc.first_D")))
    return steps


def _compare(robot, text: str, path) -> dict:
    from robocalc.cli.read import joint_values
    from robocalc.core.cartesian_path import compare_joint_space, joint_cubic

    parts = [p for p in text.split(";")]
    if len(parts) != 2:
        raise InputError(t("tc.compare_bad"))
    q0, qf = joint_values(parts[0], robot), joint_values(parts[1], robot)
    q = joint_cubic(q0, qf, path.s)
    a, b = path.line if path.line is not None else (path.planned[0], path.planned[-1])
    c = compare_joint_space(robot, q, path.planned, a, b)
    k = path.planned.shape[1]
    axes = ["x", "y", "z"][:k]
    cols = ["#"] + robot.joint_names + [f"FK {a_}" for a_ in axes] + ["to_point", "to_line"]
    rows = [[i + 1] + _jv(robot, q[i]) + [float(x) for x in c.reached[i]] + [float(c.to_point[i]),
                                                                            float(c.to_line[i])]
            for i in range(len(q))]
    return {"title": t("tc.compare_title"), "columns": cols, "rows": rows, "reached": c.reached,
            "max_to_point": c.max_to_point, "max_to_line": c.max_to_line,
            "note": t("tc.compare_note", p=fmt(c.max_to_point), l=fmt(c.max_to_line))}


def register(traj_app: typer.Typer) -> None:
    @traj_app.command("line", context_settings=CTX)
    def line_cmd(
        robot: str = typer.Argument(..., help="Shipped robot (planar-2r, puma560, …) or a .toml file."),
        start: str = typer.Argument(..., metavar="FROM", help="Start: a point x,y (planar arm) or x,y,z, or a 4x4 pose."),
        end: str = typer.Argument(..., metavar="TO", help="End: of the same kind."),
        segments: Optional[int] = typer.Option(None, "--segments", metavar="N",
                                               help="Equal segments of the line (N + 1 points; default 10)."),
        samples: Optional[int] = typer.Option(None, "--samples", metavar="N",
                                              help="The same as --segments N−1: N points, both ends included."),
        dt: Optional[str] = typer.Option(None, "--dt", help="Time step Δt instead of equal segments (with --tf)."),
        tf: Optional[str] = typer.Option(None, "--tf", help="Duration t_f of the motion (with --dt)."),
        scaling: str = typer.Option("linear", "--scaling", metavar="linear|cubic|quintic",
                                    help="With --dt: the time scaling s(t/t_f) along the line."),
        via: Optional[str] = typer.Option(None, "--via", metavar="P",
                                          help="A circular arc through P instead of the line (beyond the book)."),
        branch: str = typer.Option("1", "--branch", metavar="K|all",
                                   help="The start's IK branch (as `robocalc ik` numbers them), or all."),
        method: str = typer.Option("ik", "--method", metavar="ik|differential",
                                   help="IK at every point, or the differential method D_q = J⁻¹D (5.126)."),
        ik_method: str = typer.Option("auto", "--ik-method", metavar="auto|analytic|numeric",
                                      help="How the IK is solved (as `robocalc ik --method`)."),
        max_step: str = typer.Option("30", "--max-step", metavar="DEG",
                                     help="A joint stepping more than this between points is reported as a jump."),
        compare: Optional[str] = typer.Option(None, "--compare-joint-space", metavar="Q0;QF",
                                              help="Also the rest-to-rest joint-space cubic from Q0 to QF (what "
                                                   "table 5.2 prints) and FK of it against the line."),
        param: List[str] = typer.Option([], "--param", help="Give a length a value: --param l1=1,l2=1."),
        seeds: int = typer.Option(64, "--seeds", min=1, max=500, help="Numeric IK: number of seeded starts."),
        plot: Optional[str] = typer.Option(None, "--plot", metavar="FILE",
                                           help="Draw the tip's path against the line into FILE.png or FILE.svg."),
    ) -> None:
        """Straight-line Cartesian path with IK at every point (§5.6, example 5.7 / table 5.2)."""
        from robocalc.cli.read import angle as read_angle, read_robot
        from robocalc.cli.trajectory import number
        from robocalc.core import cartesian_path as CP

        rb = read_robot(robot, None, None, param)
        P0, Pf = _point(start, "FROM"), _point(end, "TO")
        n = _segments(segments, samples)
        if (dt is None) != (tf is None):
            raise InputError(t("tc.dt_tf"))
        if via is not None and (dt is not None or method != "ik"):
            raise InputError(t("tc.via_alone"))
        DT = number(dt) if dt is not None else None
        TF = number(tf) if tf is not None else None
        thr = float(read_angle(max_step))
        wanted = _branches(branch)
        def run(k):
            if via is not None:
                return CP.arc(rb, P0, _point(via, "--via"), Pf, segments=n, branch=k, ik_method=ik_method,
                              seeds=seeds, threshold=thr)
            return CP.straight_line(rb, P0, Pf, segments=None if DT else n, dt=DT, tf=TF, kind=scaling,
                                    branch=k, method=method, ik_method=ik_method, seeds=seeds, threshold=thr)

        first = run(0 if wanted is None else wanted[0])
        sols = first.start_branches
        results = [(0 if wanted is None else wanted[0], first)]
        if wanted is None:
            results += [(k, run(k)) for k in range(1, len(sols))]
        npts = len(results[0][1].s) - 1
        name = rb.title or rb.name
        key = "tc.arc" if via is not None else ("tc.line_diff" if method == "differential" else "tc.line")
        title = t(key, robot=name, n=npts)
        outs = []
        for k, path in results:
            r = _path_result(rb, path, k + 1 if wanted is None else None, title, DT is not None, sols)
            if compare is not None and not outs:      # one comparison: it does not depend on the branch
                c = _compare(rb, compare, path)
                r.value["compare_joint_space"] = {kk: c[kk] for kk in ("columns", "rows", "max_to_point",
                                                                       "max_to_line")}
                r.notes.append(c["note"])
                r.meta["_tables"] = [c]
            if wanted is not None:
                from robocalc.messages import render

                r.notes.insert(0, t("tc.branch", k=k + 1, label=render(path.branch)))
            outs.append(r)
        if plot:
            from robocalc import plotting

            for k, path in results[:1]:
                others = {t("tc.compare_label"): outs[0].meta["_tables"][0]["reached"]} \
                    if compare is not None else None
                written = plotting.plot_cartesian_path(plot, path.planned, path.reached, title=text_of(title),
                                                       others=others)
                outs[0].notes.append(t("traj.plot_written", path=written))
        steps = _steps(rb, P0, Pf, npts, results[0][1], sols, method) if options.current.steps else []
        if len(outs) == 1:
            outs[0].steps = steps
            emit(outs[0])
        else:
            emit(Result("solutions", outs, title=title, steps=steps, meta={"robot": rb.name}))

    @traj_app.command("taylor", context_settings=CTX)
    def taylor_cmd(
        robot: str = typer.Argument(..., help="Shipped robot or a .toml file."),
        start: str = typer.Argument(..., metavar="FROM", help="Start point x,y[,z] or 4x4 pose."),
        end: str = typer.Argument(..., metavar="TO", help="End, of the same kind."),
        eps: str = typer.Option(..., "--eps", metavar="E", help="The largest deviation ε from the line."),
        max_depth: int = typer.Option(12, "--max-depth", help="Recursion-depth limit (reported when reached)."),
        branch: str = typer.Option("1", "--branch", metavar="K", help="The start's IK branch (as `robocalc ik`)."),
        q_end: Optional[str] = typer.Option(None, "--q-end", metavar="Q",
                                            help="Joint values at the end instead of the start's branch there."),
        ik_method: str = typer.Option("auto", "--ik-method", metavar="auto|analytic|numeric"),
        param: List[str] = typer.Option([], "--param", help="Give a length a value: --param l1=1,l2=1."),
        seeds: int = typer.Option(64, "--seeds", min=1, max=500, help="Numeric IK: number of seeded starts."),
    ) -> None:
        """Taylor's bounded-deviation algorithm (§5.6): Cartesian midpoints as knots until FK of the
        joint midpoint of every segment is within ε of the line."""
        from robocalc.cli.read import joint_values, read_robot
        from robocalc.cli.trajectory import number
        from robocalc.core import taylor as TY
        from robocalc.messages import render

        rb = read_robot(robot, None, None, param)
        P0, Pf = _point(start, "FROM"), _point(end, "TO")
        wanted = _branches(branch)
        if wanted is None:
            raise InputError(t("tc.bad_branch", got=branch))
        qe = joint_values(q_end, rb) if q_end is not None else None
        res = TY.taylor(rb, P0, Pf, number(eps), max_depth=max_depth, branch=wanted[0], q_end=qe,
                        method=ik_method, seeds=seeds)
        k = {"xy": 2, "xyz": 3, "pose": 3}[res.mode]
        axes = ["x", "y", "z"][:k]
        cols = ["#", "s"] + axes + rb.joint_names
        rows = [[i + 1, float(res.s[i])] + [float(x) for x in res.poses[i, :k, 3]] + _jv(rb, res.q[i])
                for i in range(len(res.s))]
        seg_cols = ["#", "from", "to", "depth", "deviation", "within"]
        seg_rows = [[i + 1, sg.a + 1, sg.b + 1, sg.depth, sg.deviation, t("tc.no") if sg.over else t("tc.yes")]
                    for i, sg in enumerate(res.segments)]
        notes: list = [t("tc.branch", k=wanted[0] + 1, label=render(res.branch) if res.branch else ""),
                       t("tc.levels", levels=", ".join(f"{d} → {fmt(v)}" for d, v in enumerate(res.levels)))]
        notes.extend(res.notes)
        value = {"columns": cols, "rows": rows, "unit": _unit(), "eps": res.eps, "segments": res.count,
                 "max_depth": res.max_depth, "depth_limit_reached": res.depth_reached,
                 "levels": list(res.levels),
                 "segment_table": {"columns": seg_cols,
                                   "rows": [[i + 1, sg.a + 1, sg.b + 1, sg.depth, sg.deviation, not sg.over]
                                            for i, sg in enumerate(res.segments)]}}
        title = t("tc.taylor", robot=rb.title or rb.name, eps=fmt(res.eps), n=res.count)
        steps = []
        if options.current.steps:
            steps.append(Result("text", t("tc.trace")))
            steps.append(Result("table", [{"depth": str(d), "from": fmt(a), "to": fmt(b), "deviation": fmt(dev),
                                           "split": t("tc.yes") if split else "—"}
                                          for d, a, b, dev, split in res.tests],
                                title="s", meta={"columns": ["depth", "from", "to", "deviation", "split"],
                                                 "headers": _headers(rb)}))
        heads = _headers(rb)
        heads["deviation"] = t("tc.deviation")
        emit(Result("cartesian_path", value, title=title, notes=notes, steps=steps,
                    meta={"_headers": heads, "method": "taylor",
                          "_tables": [{"title": t("tc.segments"), "columns": seg_cols, "rows": seg_rows}]}))
