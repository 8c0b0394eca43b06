"""Orientation: ``rotation`` (3×3), ``transform`` (4×4 homogeneous) and ``axis_angle`` (k, θ),
each compared through the rotation it is (the geodesic angle), the translation linearly."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from robocalc import i18n
from robocalc.checker import values
from robocalc.checker.kinds.arrays import _matrix_text, _parse_matrix, is_symmetric, r_sign_entry, trig_degrees_rule
from robocalc.checker.kinds.base import (ATOL, ORTHO_TOL, RTOL, AnswerError, Ctx, Finding, Kind, _arg,
                                         _entries, _finite, _parsing, _shape, _text, _unit, _vec_text,
                                         angle_tol, fixed_text, geodesic, has_unit, ok, plain, rot_tol,
                                         rule, wrap_angle)
from robocalc.checker.kinds.numbers import angle_text
from robocalc.checker.verdict import Verdict, deg, invalid, num, numeric
from robocalc.errors import InputError


# ---------------------------------------------------------------- rotation

def _rotation_check(s: np.ndarray, t: np.ndarray, ctx: Ctx) -> Verdict:
    """Rotation part: reflection, orthonormality, geodesic angle — in that order."""
    from robocalc.core.transforms import rotation_error

    ortho, det = rotation_error(s)
    if det < 0:
        v = Verdict("incorrect", 0.0, i18n.t("chk.reflection", det=num(det)), code="R.left_handed",
                    details={"metric": "det R", "error": det, "threshold": 0.0, "near_miss": False})
        return v
    explicit_atol = ctx.tol("atol", -1)
    if explicit_atol >= 0:
        # the part states the printed precision of entries: entries that close pass (book rounding)
        err, thr, bad = _entries(s, t, ctx)
        if not bad.any():
            return numeric(True, "max |Δ|", float(err.max()), float(thr.flat[int(np.argmax(err))]))
    olim = ctx.tol("ortho", max(ORTHO_TOL, 3 * max(explicit_atol, 0.0)))
    if ortho > olim:
        return Verdict("incorrect", 0.0,
                       i18n.t("chk.not_rotation", err=num(ortho), thr=num(olim)), code="R.not_orthonormal",
                       details={"metric": "‖RᵀR − I‖", "error": ortho, "threshold": olim,
                                "near_miss": ortho <= 10 * olim})
    ang, thr = geodesic(t, s), rot_tol(ctx)
    return numeric(ang <= thr * (1 + 1e-12), "∠(R, R_key)", ang, thr, fmt=deg)


def _parse_rotation(raw: Any, ctx: Ctx) -> np.ndarray:
    """A 3×3 rotation; a 4×4 with a zero position and last row [0 0 0 1] (the book often writes a
    rotation as a homogeneous transform, (2.44)–(2.46)) is read as its rotation part."""
    m = _parse_matrix(raw, ctx)
    if m.shape == (4, 4) and np.allclose(m[3], [0, 0, 0, 1], rtol=0, atol=1e-9) \
            and np.allclose(m[:3, 3], 0, rtol=0, atol=1e-9):
        return m[:3, :3].copy()
    return m


def cmp_rotation(s: np.ndarray, t: np.ndarray, ctx: Ctx) -> Verdict:
    s = np.asarray(s, float)
    if s.shape != (3, 3):
        return invalid(i18n.t("chk.shape", want="3×3", got=_shape(s)), code="shape")
    return _rotation_check(s, np.asarray(t, float), ctx)


@rule("R.transposed")
def r_rot_transposed(s, t, same, ctx):
    t = np.asarray(t, float)
    if not is_symmetric(t) and same(t.T):
        return Finding("R.transposed", i18n.t("fb.rot_transposed"))
    return None


_COLS = "noa"


@rule("R.left_handed")
def r_left_handed(s, t, same, ctx):
    """A rotation (block) with one column or row negated: det = −1."""
    t = np.asarray(t, float)
    for j in range(3):
        c = t.copy()
        c[:3, j] = -c[:3, j]
        if same(c, "matrix"):
            return Finding("R.left_handed", i18n.t("fb.left_handed_col", col=_COLS[j]))
    for i in range(3):
        c = t.copy()
        c[i, :3] = -c[i, :3]
        if same(c, "matrix"):
            return Finding("R.left_handed", i18n.t("fb.left_handed_row", row=i + 1))
    s = np.asarray(s, float)
    if s.shape[0] >= 3 and s.shape[1] >= 3 and np.linalg.det(s[:3, :3]) < 0:
        return Finding("R.left_handed", i18n.t("fb.left_handed"))
    return None


# ---------------------------------------------------------------- transform

def cmp_transform(s: np.ndarray, t: np.ndarray, ctx: Ctx) -> Verdict:
    s, t = np.asarray(s, float), np.asarray(t, float)
    if s.shape == (3, 4):
        return invalid(i18n.t("chk.three_by_four"), code="T.3x4")
    if s.shape != (4, 4):
        return invalid(i18n.t("chk.shape", want="4×4", got=_shape(s)), code="shape")
    last = float(np.max(np.abs(s[3] - [0, 0, 0, 1])))
    if last > 1e-6:
        return Verdict("incorrect", 0.0, i18n.t("chk.last_row"), code="T.last_row",
                       details={"metric": "max |last row − [0 0 0 1]|", "error": last,
                                "threshold": 1e-6, "near_miss": False})
    rv = _rotation_check(s[:3, :3], t[:3, :3], ctx)
    dp = float(np.linalg.norm(s[:3, 3] - t[:3, 3]))
    thr = max(ctx.tol("atol", ATOL), ctx.tol("rtol", RTOL) * float(np.linalg.norm(t[:3, 3])))
    pv = numeric(dp <= thr * (1 + 1e-12), "|Δp|", dp, thr)
    msg = f"{i18n.t('chk.rotation_part')}: {rv.message}; {i18n.t('chk.translation_part')}: {pv.message}"
    details = {"metric": pv.details["metric"] if rv.ok else rv.details.get("metric"),
               "error": pv.details["error"] if rv.ok else rv.details.get("error"),
               "threshold": pv.details["threshold"] if rv.ok else rv.details.get("threshold"),
               "near_miss": bool(pv.details["near_miss"] or rv.details.get("near_miss")),
               "rotation": rv.details, "translation": pv.details}
    if rv.ok and pv.ok:
        return Verdict("correct", 1.0, msg, details=details)
    if rv.ok or pv.ok:
        credit = float(ctx.opt("partial_credit", 0.5))
        which = "chk.only_rotation_wrong" if pv.ok else "chk.only_translation_wrong"
        hint = "" if rv.code else i18n.t(which)
        copied = _copied_part(t, ctx, "rotation" if rv.ok else "position")
        if copied is not None:
            # the right part is the given data (or I, 0) the key shares: no credit for it
            credit, details["copied"] = 0.0, copied[0]
            hint = i18n.t("chk.copied_rotation" if rv.ok else "chk.copied_position", what=copied[1])
        st = "partial" if credit > 0 else "incorrect"
        code = rv.code or ("T.copied" if copied is not None else "T.translation")
        v = Verdict(st, credit, msg, details=details, code=code, hint=hint)
        v.details["_soft_hint"] = True
        return v
    return Verdict("incorrect", 0.0, msg, details=details, code=rv.code)


def _given_blocks(ctx: Ctx) -> list[tuple[str, str, bool, np.ndarray]]:
    """(name, "rotation" | "position", of a transform?, value) of every given value that is a
    rotation (3×3), a transform (4×4: both parts) or a point (3 entries); other given data
    (angles, motion steps) is left out."""
    out = []
    for name, g in ctx.get_given().items():
        try:
            a = np.asarray(g if isinstance(g, np.ndarray) else _parsing().parse_matrix(g), dtype=float)
        except (InputError, ValueError, TypeError):
            continue
        if a.shape == (4, 4):
            out += [(name, "rotation", True, a[:3, :3]), (name, "position", True, a[:3, 3])]
        elif a.shape == (3, 3):
            out.append((name, "rotation", False, a))
        elif a.size == 3 and a.ndim <= 2:
            out.append((name, "position", False, a.ravel()))
    return out


def _copied_part(t: np.ndarray, ctx: Ctx, part: str) -> tuple[str, str] | None:
    """(what, words) when the key's ``part`` (rotation or position) is the identity (zero) or a
    given value's, within the tolerance the answer is graded with: that part is free to copy, so a
    right one earns no partial credit (issue 8 item 5); None when the student had to find it."""
    if part == "rotation":
        def same(a):
            return _rotation_check(a, t[:3, :3], ctx).ok
        trivial, words = np.eye(3), "chk.the_identity"
    else:
        thr = max(ctx.tol("atol", ATOL), ctx.tol("rtol", RTOL) * float(np.linalg.norm(t[:3, 3])))

        def same(a):
            return float(np.linalg.norm(a - t[:3, 3])) <= thr * (1 + 1e-12)
        trivial, words = np.zeros(3), "chk.zero_position"
    if same(trivial):
        return "identity" if part == "rotation" else "zero", i18n.t(words)
    for name, what, whole, a in _given_blocks(ctx):
        if what == part and same(a):
            return f"given.{name}", i18n.t(f"chk.given_{part}" if whole else "chk.given_value", name=name)
    return None


@rule("T.inverse")
def r_t_inverse(s, t, same, ctx):
    from robocalc.core.transforms import inverse_transform
    from robocalc.errors import RobocalcError

    t = np.asarray(t, float)
    try:
        # the key as printed (rounded entries): no orthonormality check, just [Rᵀ −Rᵀp; 0 1]
        inv = inverse_transform(t, tol=math.inf)
    except RobocalcError:
        return None
    if not np.allclose(inv, t, atol=1e-9) and same(inv):
        return Finding("T.inverse", i18n.t("fb.t_inverse"))
    return None


@rule("T.rot_transposed", "M.transposed")
def r_t_rot_transposed(s, t, same, ctx):
    t = np.asarray(t, float)
    c = t.copy()
    c[:3, :3] = t[:3, :3].T
    if not is_symmetric(t[:3, :3]) and same(c):
        return Finding("T.rot_transposed", i18n.t("fb.t_rot_transposed"))
    if not is_symmetric(t) and same(t.T, "matrix"):
        return Finding("M.transposed", i18n.t("fb.transposed"))
    return None


# ---------------------------------------------------------------- axis and angle

def _parse_axis_angle(raw: Any, ctx: Ctx):
    p = _parsing()
    rad = _unit(ctx) == "rad"
    if isinstance(raw, (list, tuple)) and len(raw) == 2 and not isinstance(raw[1], (list, tuple)):
        raw = {"axis": raw[0], "angle": raw[1]}            # ["[1/3, -2/3, -2/3]", "73.74"]
    if isinstance(raw, dict):
        ax = next((raw[n] for n in ("axis", "k", "l") if n in raw), None)
        ang_raw = next((raw[n] for n in ("angle", "theta", "θ") if n in raw), None)
        if ax is None or ang_raw is None:
            raise AnswerError(i18n.t("chk.axis_angle_form"))
        k = p.parse_vector(_arg(ax))
    elif isinstance(raw, str):
        k, theta = p.parse_axis_angle(_text(raw), rad=rad)
        k = np.asarray(_finite(k), dtype=float).ravel()
        return k, float(_finite(theta))
    else:
        raise AnswerError(i18n.t("chk.axis_angle_form"))
    k = np.asarray(_finite(k), dtype=float).ravel()
    if k.shape != (3,):
        raise AnswerError(i18n.t("chk.shape", want="3", got=_shape(k)))
    theta = float(_finite(p.parse_angle(_text(ang_raw), rad=rad)))
    return k, theta


def rotation_of(k: Any, theta: float) -> np.ndarray:
    """R(k, θ) (2.59); the zero axis is no rotation (so θ = 0 with any axis is the identity)."""
    from robocalc.core.axis_angle import matrix_from_axis_angle

    k = np.asarray(k, float)
    if float(np.linalg.norm(k)) < 1e-12:
        return np.eye(3)
    return matrix_from_axis_angle(k, theta)


def cmp_axis_angle(s, t, ctx: Ctx) -> Verdict:
    k, th = s
    k = np.asarray(k, float)
    n = float(np.linalg.norm(k))
    if n < 1e-9 and abs(float(wrap_angle(th))) > angle_tol(ctx):
        return invalid(i18n.t("chk.zero_axis"), code="K.zero")
    tk, tth = t
    ang, thr = geodesic(rotation_of(tk, tth), rotation_of(k, th)), rot_tol(ctx)
    v = numeric(ang <= thr * (1 + 1e-12), "∠(Rot(k,θ), R_key)", ang, thr, fmt=deg)
    if n > 1e-9 and abs(n - 1) > 1e-2:
        v.hint = i18n.t("chk.not_unit_k", n=num(n))
    if isinstance(ctx.raw, dict):
        ang_raw = next((ctx.raw[n] for n in ("angle", "theta", "θ") if n in ctx.raw), None)
    elif isinstance(ctx.raw, (list, tuple)) and len(ctx.raw) == 2:
        ang_raw = ctx.raw[1]
    else:
        ang_raw = ctx.raw[ctx.raw.rfind("]") + 1:] if isinstance(ctx.raw, str) else None
    if not v.ok and ang_raw is not None and not has_unit(ang_raw):
        alt = math.degrees(th) if _unit(ctx) == "deg" else math.radians(th)
        if geodesic(rotation_of(tk, tth), rotation_of(k, alt)) <= thr:
            v.hint = i18n.t("chk.looks_rad" if _unit(ctx) == "deg" else "chk.looks_deg")
            v.code = "unit.radians" if _unit(ctx) == "deg" else "unit.degrees"
    return v


def literal_axis_angle(value: Any, options: dict):
    if isinstance(value, dict):
        return values.vector(value["axis"]), values.angle(value["angle"])
    k, th = value
    return values.vector(k), values.angle(th)


def _axis_angle_text(value: Any, ctx: Ctx) -> dict:
    k, th = value
    return {"axis": _vec_text(k), "angle": angle_text(ctx)(th)}


@rule("K.opposite")
def r_axis_angle_opposite(s, t, same, ctx):
    k, th = t
    if abs(math.sin(float(th) / 2) * math.cos(float(th) / 2)) > 1e-6 and same((np.asarray(k, float), -float(th))):
        return Finding("K.opposite", i18n.t("fb.opposite"))
    return None


@rule("unit.degrees", "unit.radians")
def r_axis_angle_units(s, t, same, ctx):
    k, th = s
    if ok(cmp_axis_angle, (k, math.radians(th)), t, plain(ctx)):
        return Finding("unit.degrees", i18n.t("fb.deg_for_rad"))
    if ok(cmp_axis_angle, (k, math.degrees(th)), t, plain(ctx)):
        return Finding("unit.radians", i18n.t("fb.rad_for_deg"))
    return None


KINDS = (
    Kind("rotation", _parse_rotation, cmp_rotation, lambda v, o: values.matrix(v), _matrix_text,
         fixed_text("kind.fmt.matrix"), {"en": "rotation matrix", "mk": "матрица на ротација"},
         ("ndarray (3,3)", "", "matrix syntax"), rules=(trig_degrees_rule("rotation"), r_rot_transposed, r_left_handed, r_sign_entry)),
    Kind("transform", _parse_matrix, cmp_transform, lambda v, o: values.matrix(v), _matrix_text,
         fixed_text("kind.fmt.matrix"), {"en": "homogeneous transform", "mk": "хомогена трансформација"},
         ("ndarray (4,4)", "", "matrix syntax"),
         rules=(trig_degrees_rule("transform"), r_t_inverse, r_t_rot_transposed, r_left_handed, r_sign_entry)),
    Kind("axis_angle", _parse_axis_angle, cmp_axis_angle, literal_axis_angle, _axis_angle_text,
         fixed_text("kind.fmt.axis_angle"), {"en": "axis and angle", "mk": "оска и агол"},
         ("(ndarray (3,), float radians)", "((k, θ) and (−k, −θ) are the same rotation)", "`\"[0,0,1], 90deg\"`"),
         rules=(r_axis_angle_opposite, r_axis_angle_units)),
)


i18n.register({
    "chk.reflection": {"en": "det R = {det}: a reflection, not a rotation (left-handed frame: check one sign)",
                       "mk": "det R = {det}: рефлексија, не ротација (левоориентиран систем: проверете еден знак)"},
    "chk.not_rotation": {"en": "not a rotation: ‖RᵀR − I‖ = {err} > {thr} (columns not orthonormal)",
                         "mk": "не е ротација: ‖RᵀR − I‖ = {err} > {thr} (колоните не се ортонормирани)"},
    "chk.three_by_four": {"en": "a 3×4 matrix: a homogeneous transform is 4×4 — add the last row [0 0 0 1]",
                          "mk": "матрица 3×4: хомогената трансформација е 4×4 — додадете го последниот ред [0 0 0 1]"},
    "chk.last_row": {"en": "the last row of a homogeneous transform must be [0 0 0 1]",
                     "mk": "последниот ред на хомогена трансформација мора да биде [0 0 0 1]"},
    "chk.rotation_part": {"en": "rotation", "mk": "ротација"},
    "chk.translation_part": {"en": "position", "mk": "позиција"},
    "chk.copied_rotation": {"en": "the rotation is right, but it is {what}: copying the given data earns no credit; "
                                  "the position (last column) is not right",
                            "mk": "ротацијата е точна, но тоа е {what}: препишувањето на дадените податоци не носи "
                                  "поени; позицијата (последната колона) не е точна"},
    "chk.copied_position": {"en": "the position is right, but it is {what}: copying the given data earns no credit; "
                                  "the rotation part is not right",
                            "mk": "позицијата е точна, но тоа е {what}: препишувањето на дадените податоци не носи "
                                  "поени; ротацискиот дел не е точен"},
    "chk.the_identity": {"en": "the identity (no rotation)", "mk": "единичната матрица (без ротација)"},
    "chk.zero_position": {"en": "zero (the origin)", "mk": "нула (почетокот)"},
    "chk.given_rotation": {"en": "the rotation of the given {name}", "mk": "ротацијата на дадената матрица {name}"},
    "chk.given_position": {"en": "the position of the given {name}", "mk": "позицијата на дадената матрица {name}"},
    "chk.given_value": {"en": "the given {name}", "mk": "дадената вредност {name}"},
    "gb.m.T.copied": {"en": "a part copied from the given data (no credit)",
                      "mk": "дел препишан од дадените податоци (без поени)"},
    "chk.only_rotation_wrong": {"en": "the position is right; the rotation part is not",
                                "mk": "позицијата е точна; ротацискиот дел не е"},
    "chk.only_translation_wrong": {"en": "the rotation is right; the position (last column) is not",
                                   "mk": "ротацијата е точна; позицијата (последната колона) не е"},
    "chk.axis_angle_form": {"en": "write the axis and the angle: { axis = \"[0,0,1]\", angle = \"90deg\" } or \"[0,0,1], 90deg\"",
                            "mk": "напишете оска и агол: { axis = \"[0,0,1]\", angle = \"90deg\" } или \"[0,0,1], 90deg\""},
    "chk.zero_axis": {"en": "the axis is the zero vector", "mk": "оската е нулти вектор"},
    "chk.not_unit_k": {"en": "the axis is not a unit vector (|k| = {n}); compared after normalising",
                       "mk": "оската не е единичен вектор (|k| = {n}); споредено по нормирање"},
    "fb.rot_transposed": {"en": "this is the transpose = the inverse rotation (ᴮR_A instead of ᴬR_B)",
                          "mk": "ова е транспонираната = инверзната ротација (ᴮR_A наместо ᴬR_B)"},
    "fb.left_handed_col": {"en": "the {col} column has the wrong sign: a left-handed frame (det = −1)",
                           "mk": "колоната {col} има погрешен знак: левоориентиран систем (det = −1)"},
    "fb.left_handed_row": {"en": "row {row} has the wrong sign: a left-handed frame (det = −1)",
                           "mk": "редицата {row} има погрешен знак: левоориентиран систем (det = −1)"},
    "fb.left_handed": {"en": "a left-handed frame (det = −1): check the signs, a = n × o",
                       "mk": "левоориентиран систем (det = −1): проверете ги знаците, a = n × o"},
    "fb.t_inverse": {"en": "this is the inverse transform (ᴮT_A instead of ᴬT_B)",
                     "mk": "ова е инверзната трансформација (ᴮT_A наместо ᴬT_B)"},
    "fb.t_rot_transposed": {"en": "the rotation part is transposed (the position is right)",
                            "mk": "ротацискиот дел е транспониран (позицијата е точна)"},
    "fb.opposite": {"en": "the opposite rotation: the sign of θ (or of k) is wrong",
                    "mk": "спротивна ротација: знакот на θ (или на k) е погрешен"},
    "kind.fmt.axis_angle": {"en": "axis and angle, e.g. \"[0, 0, 1], 90\"", "mk": "оска и агол, на пр. \"[0, 0, 1], 90\""},
})
