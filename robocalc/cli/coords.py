"""``robocalc coords cartesian|cylindrical|spherical|anthropomorphic`` (§2.7.1) and ``robocalc pose`` (§2.7.3)."""

from __future__ import annotations

from typing import List, Optional

import numpy as np
import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import Result, emit, fmt, fmt_angle, fmt_vec
from robocalc.cli.read import (CTX, angle, parsing, read, read_matrix, require_rotation, require_transform, scalar,
                               values_from)
from robocalc.cli import lazy_module
from robocalc.core.notes import note
from robocalc.errors import InputError
from robocalc.messages import render

C = lazy_module("robocalc.core.coordinates")
t = i18n.t

i18n.register({
    "co.cartesian": {"en": "Cartesian coordinates", "mk": "правоаголни координати"},
    "co.cylindrical": {"en": "cylindrical coordinates", "mk": "цилиндрични координати"},
    "co.spherical": {"en": "spherical coordinates", "mk": "сферни координати"},
    "co.anthropomorphic": {"en": "anthropomorphic coordinates (3R)", "mk": "антропоморфни координати (3R)"},
    "co.fwd.cartesian": {"en": "T_pr = Trans(p_x, p_y, p_z) (2.97)", "mk": "T_pr = Trans(p_x, p_y, p_z) (2.97)"},
    "co.fwd.cylindrical": {"en": "T_cyl(r, α, l) = Trans(0,0,l)·R(z,α)·Trans(r,0,0) (2.99)",
                           "mk": "T_cyl(r, α, l) = Trans(0,0,l)·R(z,α)·Trans(r,0,0) (2.99)"},
    "co.fwd.cylindrical.u": {"en": "T_cyl(r, α, l)·R(a,−α), un-rotated (2.100)",
                             "mk": "T_cyl(r, α, l)·R(a,−α), „одротирана“ (2.100)"},
    "co.fwd.spherical": {"en": "T_sph(r, β, γ) = R(z,γ)·R(y,β)·Trans(0,0,r) (2.103)",
                         "mk": "T_sph(r, β, γ) = R(z,γ)·R(y,β)·Trans(0,0,r) (2.103)"},
    "co.fwd.spherical.u": {"en": "T_sph(r, β, γ)·R(o,−β)·R(a,−γ), un-rotated (2.104)",
                           "mk": "T_sph(r, β, γ)·R(o,−β)·R(a,−γ), „одротирана“ (2.104)"},
    "co.fwd.anthropomorphic": {"en": "3R arm A1·A2·A3, D-H rows (θ1, d1, 0, 90°), (θ2, 0, a2, 0), (θ3, 0, a3, 0)",
                               "mk": "3R рака A1·A2·A3, D-H редови (θ1, d1, 0, 90°), (θ2, 0, a2, 0), (θ3, 0, a3, 0)"},
    "co.position": {"en": "position p = [{p}]", "mk": "позиција p = [{p}]"},
    "co.inverse": {"en": "{sys}: inverse for p = [{p}]", "mk": "{sys}: инверзна задача за p = [{p}]"},
    "co.rejected": {"en": "α = {a} also solves tg α = {q} but needs r = {r} < 0: rejected (r ≥ 0)",
                    "mk": "α = {a} исто така ја решава tg α = {q} но бара r = {r} < 0: отфрлено (r ≥ 0)"},
    "co.atan": {"en": "atan2({y}, {x})", "mk": "atan2({y}, {x})"},
    "co.r": {"en": "r = √(p_x² + p_y²{z})", "mk": "r = √(p_x² + p_y²{z})"},
    "co.c3": {"en": "cos θ3 = (ρ² + z² − a2² − a3²)/(2·a2·a3)",
              "mk": "cos θ3 = (ρ² + z² − a2² − a3²)/(2·a2·a3)"},
    "co.p_from_T": {"en": "the position column p of the matrix was used", "mk": "искористена е позициската колона p од матрицата"},
    "co.same_pos": {"en": "all branches reach the same position; they differ in orientation",
                    "mk": "сите решенија ја даваат истата позиција; се разликуваат по ориентацијата"},
    "co.dh_note": {"en": "the book defers the 3R arm to D-H (§2.8); link lengths --a2 --a3 --d1",
                   "mk": "книгата ја изведува 3R раката подоцна (D-H, §2.8); должини --a2 --a3 --d1"},
    "po.pose": {"en": "pose T = T_pos·R_orient", "mk": "положба T = T_pos·R_orient"},
    "po.decomp": {"en": "pose decomposition in {sys}", "mk": "разложување на положбата во {sys}"},
    "po.family": {"en": "{combo} = {value}: only the {kind} is determined ({mid} = {locked}, gimbal lock); "
                        "{free} set to 0",
                  "mk": "{combo} = {value}: определен е само {kind} ({mid} = {locked}, сингуларитет на "
                        "координатите); избрано е {free} = 0"},
    "po.axes.moving": {"en": "moving", "mk": "подвижни оски"},
    "po.axes.fixed": {"en": "fixed", "mk": "неподвижни оски"},
    "po.sum": {"en": "sum", "mk": "збирот"},
    "po.difference": {"en": "difference", "mk": "разликата"},
    "po.col.angle": {"en": "angle", "mk": "агол"},
    "po.col.formula": {"en": "formula", "mk": "формула"},
    "po.col.value": {"en": "value", "mk": "вредност"},
    "po.orient": {"en": "orientation R_orient = R_posᵀ·R", "mk": "ориентација R_orient = R_posᵀ·R"},
})

SYMBOL = {"px": "p_x", "py": "p_y", "pz": "p_z", "r": "r", "alpha": "α", "l": "l", "beta": "β",
          "gamma": "γ", "theta1": "θ1", "theta2": "θ2", "theta3": "θ3"}

#: "cylindrical coordinates" and the others, for the messages that name a system
_SYSTEM = {"cartesian": note("coords.sys.cartesian"), "cylindrical": note("coords.sys.cylindrical"),
           "spherical": note("coords.sys.spherical"), "anthropomorphic": note("coords.sys.anthropomorphic")}

coords_app = typer.Typer(help="Position in Cartesian, cylindrical, spherical, anthropomorphic coordinates "
                              "(§2.7.1): forward, or --inverse with every branch.", no_args_is_help=True)


def _params(system: str, args: list[str]) -> tuple[list[float], list]:
    spec = C.PARAMS[system]
    parts = values_from(args, len(spec), note("coords.named", system=_SYSTEM[system],
                                              names=", ".join(SYMBOL[n] for n, _ in spec)))
    vals = [float(angle(p)) if is_angle else float(scalar(p)) for p, (_, is_angle) in zip(parts, spec)]
    ex = None
    if options.current.exact:
        ex = [angle(p, exact=True) if is_angle else scalar(p, exact=True) for p, (_, is_angle) in zip(parts, spec)]
    return vals, ex


def _target(text: str, notes: list[str]) -> np.ndarray:
    """A point, or the p column of a 4x4 (e.g. the book's un-rotated T_cyl (2.101))."""
    s = read(text).strip()
    M = read_matrix(s) if (s.startswith("[[") or ";" in s or "\n" in s or s.startswith("{")
                           or s[:1].isalpha()) else None
    if M is not None and M.ndim == 2 and M.shape in ((4, 4), (3, 4)):
        notes.append(t("co.p_from_T"))
        return M[:3, 3]
    if M is not None:
        v = M.ravel()
    else:
        v = np.asarray(parsing().parse_vector(s), float)
    if v.size == 4:
        v = v[:3] / v[3] if v[3] != 0 else v[:3]
    if v.size != 3:
        raise InputError(note("coords.position_size", n=v.size))
    return v


def branch_result(system: str, sol, title: str | None = None) -> Result:
    """One Solution as a record of named values (lengths as scalars, angles as angles)."""
    rec = {}
    for (name, is_angle), v in zip(C.PARAMS[system], sol.values):
        rec[name] = Result("angle" if is_angle else "scalar", float(v), title=SYMBOL[name],
                           labels=[SYMBOL[name]] if is_angle else None)
    r = Result("record", rec, title=title if title is not None else render(sol.label))
    if sol.family:
        r.notes.append(render(sol.family))
        r.meta.update(family=str(sol.family), free=[C.PARAMS[system][i][0] for i in sol.free])   # meta: English
    return r


def _kw(system: str, a2, a3, d1) -> dict:
    if system != "anthropomorphic":
        return {}
    return {"a2": float(scalar(a2)), "a3": float(scalar(a3)), "d1": float(scalar(d1))}


def _inverse_steps(system: str, p: np.ndarray, sols, out: Result, kw: dict) -> None:
    px, py, pz = p
    if system == "cylindrical" and sols and not sols[0].degenerate:
        out.step(t("co.atan", y=fmt(py), x=fmt(px)), "angle", sols[0].values[1], labels=["α"])
        out.step(t("co.r", z=""), "scalar", sols[0].values[0])
    elif system == "spherical" and sols and not sols[0].degenerate:
        rho = float(np.hypot(px, py))
        for s, sg in zip(sols, (1, -1)):
            out.step(t("co.atan", y=fmt(sg * py), x=fmt(sg * px)), "angle", s.values[2], labels=["γ"])
            out.step(t("co.atan", y=fmt(sg * rho), x=fmt(pz)), "angle", s.values[1], labels=["β"])
        out.step(t("co.r", z=" + p_z²"), "scalar", sols[0].values[0])
    elif system == "anthropomorphic":
        z = pz - kw["d1"]
        c3 = (px * px + py * py + z * z - kw["a2"] ** 2 - kw["a3"] ** 2) / (2 * kw["a2"] * kw["a3"])
        out.step(t("co.c3"), "scalar", c3)


def _coords(system: str, params: Optional[List[str]], inverse: Optional[str], unrotated: bool,
            negative_r: bool = False, a2="1", a3="1", d1="0") -> None:
    kw = _kw(system, a2, a3, d1)
    notes: list[str] = []
    if inverse is not None:
        if params:
            raise InputError(note("coords.not_both"))
        inverse = read(inverse)      # stdin is read once (the exact form reads the text again)
        p = _target(inverse, notes)
        extra = {"allow_negative_r": True} if (system == "cylindrical" and negative_r) else {}
        sols = C.inverse(system, p, **kw, **extra)
        out = Result("solutions", [], title=t("co.inverse", sys=t(f"co.{system}"), p=fmt_vec(p)), notes=notes,
                     meta={"system": system, "point": p, "parameters": [n for n, _ in C.PARAMS[system]]})
        for s in sols:
            b = branch_result(system, s)
            T = C.forward(system, s.values, **kw)
            b.meta["position_matrix"] = T
            out.value.append(b)
            if "rejected" in s.meta and not extra:   # with --negative-r it is listed, not rejected
                rj = s.meta["rejected"]
                out.notes.append(t("co.rejected", a=fmt_angle(rj[1]), q=fmt(p[1] / p[0]) if p[0] else "∞",
                                   r=fmt(rj[0])))
        if len(sols) > 1 and system == "spherical":
            out.notes.append(t("co.same_pos"))
        if system == "anthropomorphic":
            out.notes.append(t("co.dh_note"))
        _inverse_steps(system, p, sols, out, kw)
        if options.current.exact and system in ("cylindrical", "spherical"):
            _exact_inverse(system, inverse, out, sols)
        emit(out)
        return
    if not params:
        raise InputError(note("coords.give", system=_SYSTEM[system]))
    vals, ex = _params(system, params)
    key = f"co.fwd.{system}" + (".u" if unrotated and system in ("cylindrical", "spherical") else "")
    if unrotated and system == "cylindrical":
        T = C.cylindrical_unrotated(*vals)
    elif unrotated and system == "spherical":
        T = C.spherical_unrotated(*vals)
    else:
        T = C.forward(system, vals, **kw)
    notes.append(t("co.position", p=fmt_vec(T[:3, 3])))
    if system == "anthropomorphic":
        notes.append(t("co.dh_note"))
    r = Result("transform", T, title=t(key), notes=notes, meta={"system": system, "position": T[:3, 3]})
    if ex is not None and system != "anthropomorphic":
        r.exact = _exact_forward(system, ex, unrotated)
    emit(r)


def _exact_forward(system, ex, unrotated):
    import sympy as sp

    from robocalc.cli.read import exact_rot, exact_trans

    if system == "cartesian":
        return exact_trans(ex)
    if system == "cylindrical":
        r, a, l = ex
        T = exact_trans([0, 0, l]) * exact_rot("z", a) * exact_trans([r, 0, 0])
        if unrotated:
            T = T * exact_rot("a", -a)
    else:
        r, b, g = ex
        T = exact_rot("z", g) * exact_rot("y", b) * exact_trans([0, 0, r])
        if unrotated:
            T = T * exact_rot("o", -b) * exact_rot("a", -g)
    return sp.simplify(T)


def _exact_inverse(system, text, out, sols):
    import sympy as sp

    s = read(text).strip()
    try:
        if s.startswith("[[") or ";" in s:
            M = sp.Matrix(parsing().parse_matrix_exact(s))
            px, py, pz = M[0, 3], M[1, 3], M[2, 3]
        else:
            px, py, pz = [parsing().parse_scalar(x, exact=True) for x in values_from([s], 3, note("read.what_point"))]
    except Exception:   # exact forms are best effort; the numbers stand
        return
    deg = sp.simplify   # exact angles are radian expressions, as the parser reads them back
    rho = sp.sqrt(px ** 2 + py ** 2)
    if system == "cylindrical":
        ex = [{"r": sp.simplify(rho), "alpha": deg(sp.atan2(py, px)), "l": pz}]
    else:
        r = sp.sqrt(px ** 2 + py ** 2 + pz ** 2)
        b, g = sp.atan2(rho, pz), sp.atan2(py, px)
        ex = [{"r": sp.simplify(r), "beta": deg(b), "gamma": deg(g)},
              {"r": sp.simplify(r), "beta": deg(-b), "gamma": deg(g + sp.pi)}]
    for sub, e in zip(out.value, ex):
        for k, v in e.items():
            sub.value[k].exact = v


_INV = "Position (x,y,z) or a 4x4 matrix whose p column is the target: every branch."


@coords_app.command("cartesian", context_settings=CTX)
def cmd_cartesian(params: Optional[List[str]] = typer.Argument(None, metavar="[PX PY PZ]"),
                  inverse: Optional[str] = typer.Option(None, "--inverse", help=_INV)) -> None:
    """T_pr = Trans(p_x, p_y, p_z) (2.97); Example 2.14.   robocalc coords cartesian 4 8 5"""
    _coords("cartesian", params, inverse, False)


@coords_app.command("cylindrical", context_settings=CTX)
def cmd_cylindrical(
    params: Optional[List[str]] = typer.Argument(None, metavar="[R ALPHA L]"),
    inverse: Optional[str] = typer.Option(None, "--inverse", help=_INV),
    unrotated: bool = typer.Option(False, "--unrotated", help="Un-rotate: T_cyl·R(a,−α) (2.100)."),
    negative_r: bool = typer.Option(False, "--negative-r", help="Also list the α + 180°, r < 0 branch."),
) -> None:
    """T_cyl(r, α, l) (2.99); --inverse: l = p_z, α = atan2(p_y, p_x), r ≥ 0 (Example 2.15).

    robocalc coords cylindrical --inverse 4,8,5      robocalc coords cylindrical 8.944 63.43 5
    """
    _coords("cylindrical", params, inverse, unrotated, negative_r)


@coords_app.command("spherical", context_settings=CTX)
def cmd_spherical(
    params: Optional[List[str]] = typer.Argument(None, metavar="[R BETA GAMMA]"),
    inverse: Optional[str] = typer.Option(None, "--inverse", help=_INV),
    unrotated: bool = typer.Option(False, "--unrotated", help="Un-rotate: T_sph·R(o,−β)·R(a,−γ) (2.104)."),
) -> None:
    """T_sph(r, β, γ) (2.103); --inverse gives both branches (Example 2.16).

    robocalc coords spherical --inverse 4,8,5      robocalc coords spherical 10.247 -60.79 243.43
    """
    _coords("spherical", params, inverse, unrotated)


@coords_app.command("anthropomorphic", context_settings=CTX)
def cmd_anthropomorphic(
    params: Optional[List[str]] = typer.Argument(None, metavar="[THETA1 THETA2 THETA3]"),
    inverse: Optional[str] = typer.Option(None, "--inverse", help=_INV),
    a2: str = typer.Option("1", "--a2", help="Upper-arm length a2."),
    a3: str = typer.Option("1", "--a3", help="Forearm length a3."),
    d1: str = typer.Option("0", "--d1", help="Shoulder height d1."),
) -> None:
    """3R (elbow) arm position (§2.7.1.4); --inverse: up to 4 branches.

    robocalc coords anthropomorphic 30 45 -60 --a2 2 --a3 1.5
    """
    _coords("anthropomorphic", params, inverse, False, a2=a2, a3=a3, d1=d1)


# ---------------------------------------------------------------- pose

def cmd_pose(
    system: str = typer.Argument(..., help="cartesian, cylindrical, spherical or anthropomorphic."),
    params: Optional[List[str]] = typer.Argument(None, metavar="[PARAMS...]",
                                                 help="Position coordinates in the book's order."),
    orient: Optional[str] = typer.Option(None, "--orient", help="Orientation matrix R_orient (3x3), or "
                                                                 "steps like 'rot(a,30) rot(o,45)'."),
    decompose: Optional[str] = typer.Option(None, "--decompose", help="A 4x4 pose: give every "
                                                                       "(position, R_orient) branch."),
    seq: Optional[str] = typer.Option(None, "--seq", help="Orientation as angles: zyz (Euler), zxz, rpy, "
                                                           "zxy, ... (robocalc.core.euler sequences)."),
    angles: Optional[str] = typer.Option(None, "--angles", help="The three orientation angles for --seq."),
    axes: str = typer.Option("moving", "--axes", help="Axes of --seq: moving (the book's) or fixed."),
    a2: str = typer.Option("1", "--a2"), a3: str = typer.Option("1", "--a3"), d1: str = typer.Option("0", "--d1"),
) -> None:
    """Pose T = T_pos·R_orient (2.124), (2.130), (2.134); or --decompose T into its branches.

    robocalc pose cylindrical 5 32 6 --seq zxy --angles -47,10,78.76
    robocalc pose cartesian --decompose '[...4x4...]' --seq zyz
    """
    from robocalc.core.pose import pose

    seq_key, names = _sequence(seq) if seq else (None, None)

    system = system.strip().lower()
    if system not in C.SYSTEMS:
        raise InputError(note("coords.unknown_system", system=system, choices=", ".join(C.SYSTEMS)))
    kw = _kw(system, a2, a3, d1)
    notes: list[str] = []
    if decompose is not None:
        if params or orient:
            raise InputError(note("pose.decompose_alone"))
        M = read_matrix(decompose)
        T = require_transform(M, notes)
        out = Result("solutions", [], title=t("po.decomp", sys=t(f"co.{system}")), notes=notes)
        positions = C.inverse(system, T[:3, 3], **kw)
        _inverse_steps(system, T[:3, 3], positions, out, kw)   # step 1: the p column (Ex. 2.15–2.16)
        for s in positions:
            Rp = C.orientation_part(system, s.values, **kw)
            Ro = Rp.T @ T[:3, :3]
            if seq_key is None:
                rec = branch_result(system, s)
                rec.value["orientation"] = Result("rotation", Ro, title=t("po.orient"))
                out.value.append(rec)
                continue
            from robocalc.core.euler import angles_from_matrix

            for o in angles_from_matrix(Ro, seq_key, axes, names=names):   # T was checked above
                rec = branch_result(system, s, title=f"{render(s.label)}; {render(o.label)}" if s.label
                                    else render(o.label))
                rec.value["orientation"] = Result("rotation", Ro, title=t("po.orient"))
                fam = []
                if o.family:   # the core's sentence, in the current language (as `euler` words it)
                    c = o.meta["combination"]
                    fam = [t("po.family", combo=c["text"], value=fmt_angle(c["value"]),
                             kind=t("po.sum" if c["kind"] == "sum" else "po.difference"),
                             mid=names[1], locked=fmt_angle(c["middle"]), free=names[0])]
                rec.value["angles"] = Result("angles", o.values, title=f"{seq} ({t('po.axes.' + axes)})", labels=names,
                                             notes=fam)
                out.value.append(rec)
                if o.meta.get("atan2"):   # step 2: the angles of R_orient = R_posᵀ·R
                    scale = 1.0 if options.current.rad else 180.0 / np.pi
                    rows = [{"angle": nm, "formula": f"atan2({yt}, {xt})", "y": float(y), "x": float(x),
                             "value": float(np.arctan2(y, x)) * scale}
                            for nm, (y, x, yt, xt) in zip(names, o.meta["atan2"])]
                    out.step(f"{rec.title}: R_orient = R_posᵀ·R → {seq}", "table", rows,
                             meta={"columns": ["angle", "formula", "y", "x", "value"],
                                   "unit": "rad" if options.current.rad else "deg",
                                   "headers": {"angle": t("po.col.angle"), "formula": t("po.col.formula"),
                                               "value": t("po.col.value") + (" (rad)" if options.current.rad
                                                                               else " (°)")}})
        emit(out)
        return
    if not params:
        raise InputError(note("pose.give"))
    vals, _ = _params(system, params)
    Tpos = C.forward(system, vals, **kw)
    R = np.eye(3)
    if (seq_key is None) != (angles is None):
        raise InputError(note("pose.seq_with_angles"))
    if orient is not None and seq_key is not None:
        raise InputError(note("pose.orientation_once"))
    if seq_key is not None:
        from robocalc.core.euler import matrix_from_angles

        R = matrix_from_angles(parsing().parse_angles(read(angles), rad=options.current.rad, n=3), seq_key, axes)
    if orient is not None:
        Rm = read_matrix(orient)
        R = require_rotation(Rm[:3, :3] if Rm.shape == (4, 4) else Rm, notes)
    T = pose(Tpos, R)
    r = Result("transform", T, title=t("po.pose"), notes=notes, meta={"system": system})
    r.step(t(f"co.fwd.{system}"), "transform", Tpos)
    r.step("R_orient", "rotation", R)
    emit(r)


def _sequence(seq: str) -> tuple[str, list[str]]:
    """``rpy`` is the book's Rz(φa)·Ry(φo)·Rx(φn) (2.123); other names are euler.py sequences."""
    s = seq.strip().lower()
    if s == "rpy":
        return "zyx", ["φa", "φo", "φn"]
    if s == "euler":
        s = "zyz"
    names = ["φ", "θ", "ψ"] if len(s) == 3 and s[0] == s[2] else ["θ1", "θ2", "θ3"]
    return s, names


def register(app: typer.Typer) -> None:
    app.add_typer(coords_app, name="coords")
    app.command("pose", context_settings=CTX)(cmd_pose)
