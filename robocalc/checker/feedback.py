"""Feedback rules: recognise a typical mistake by comparing the answer with known wrong variants.

Each rule builds a wrong-but-typical variant of the key (transposed, inverse, one sign flipped,
degrees for radians, another Euler convention, θ + 180° from atan instead of atan2, ...) and tests
the student's value against it with the kind's own comparison; the first match names the mistake.
The bank may add its own variants as ``alternatives`` (name -> value computed by an operation,
e.g. ``{"reversed order": M2·M1}``); those are tried first.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from robocalc import i18n


@dataclass(frozen=True)
class Finding:
    code: str
    message: str


def _ctx(ctx):
    from robocalc.checker.kinds import Ctx
    return Ctx(ctx.part, ctx.raw)


def diagnose(kind: str, s: Any, t: Any, ctx) -> Finding | None:
    """The named mistake that explains ``s`` (student) against key ``t``, or None."""
    from robocalc.checker import kinds

    plain = _ctx(ctx)

    def same(cand: Any, as_kind: str | None = None) -> bool:
        return kinds.matches(as_kind or kind, s, cand, plain)

    alts = ctx.get_alternatives() if hasattr(ctx, "get_alternatives") else {}
    for name, val in alts.items():
        try:
            if same(val):
                return Finding(f"alt.{_slug(name)}", i18n.t("fb.alternative", name=name))
        except Exception:  # a malformed alternative from the bank never breaks grading
            continue
    rules = _RULES.get(kind, ())
    for rule in rules:
        try:
            f = rule(s, t, same, ctx)
        except (ValueError, TypeError, np.linalg.LinAlgError, IndexError):
            f = None
        if f is not None:
            return f
    return None


def _slug(name: str) -> str:
    import re
    return re.sub(r"_+", "_", "".join(c if c.isalnum() else "_" for c in str(name).lower())).strip("_") or "alt"


# ---------------------------------------------------------------- matrices

def _is_sym(t: np.ndarray) -> bool:
    return t.shape[0] == t.shape[1] and np.allclose(t, t.T, atol=1e-9)


def r_transposed(s, t, same, ctx):
    t = np.asarray(t, float)
    if t.ndim == 2 and not _is_sym(t) and same(t.T):
        return Finding("M.transposed", i18n.t("fb.transposed"))
    return None


def r_rot_transposed(s, t, same, ctx):
    t = np.asarray(t, float)
    if not _is_sym(t) and same(t.T):
        return Finding("R.transposed", i18n.t("fb.rot_transposed"))
    return None


def r_inverse(s, t, same, ctx):
    t = np.asarray(t, float)
    if t.ndim != 2 or t.shape[0] != t.shape[1] or abs(np.linalg.det(t)) < 1e-12:
        return None
    inv = np.linalg.inv(t)
    if not np.allclose(inv, t, atol=1e-9) and same(inv):
        return Finding("M.inverse", i18n.t("fb.inverse"))
    return None


def homogeneous_inverse(T: np.ndarray) -> np.ndarray:
    R, p = T[:3, :3], T[:3, 3]
    out = np.eye(4)
    out[:3, :3] = R.T
    out[:3, 3] = -R.T @ p
    return out


def r_t_inverse(s, t, same, ctx):
    t = np.asarray(t, float)
    inv = homogeneous_inverse(t)
    if not np.allclose(inv, t, atol=1e-9) and same(inv):
        return Finding("T.inverse", i18n.t("fb.t_inverse"))
    return None


def r_t_rot_transposed(s, t, same, ctx):
    t = np.asarray(t, float)
    c = t.copy()
    c[:3, :3] = t[:3, :3].T
    if not _is_sym(t[:3, :3]) and same(c):
        return Finding("T.rot_transposed", i18n.t("fb.t_rot_transposed"))
    if not _is_sym(t) and same(t.T, "matrix"):
        return Finding("M.transposed", i18n.t("fb.transposed"))
    return None


def r_sign_entry(s, t, same, ctx):
    """Exactly one entry with the wrong sign (compared entry by entry)."""
    t = np.asarray(t, float)
    flat = t.ravel()
    kind = "matrix" if t.ndim == 2 else "vector"
    big = np.flatnonzero(np.abs(flat) > 1e-3)
    if len(big) > 64:
        return None
    for k in big:
        c = flat.copy()
        c[k] = -c[k]
        if same(c.reshape(t.shape), kind):
            where = f"({k // t.shape[1] + 1},{k % t.shape[1] + 1})" if t.ndim == 2 else str(k + 1)
            return Finding("sign.entry", i18n.t("fb.sign_entry", where=where))
    return None


_COLS = "noa"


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


# ---------------------------------------------------------------- vectors and scalars

def r_negated(s, t, same, ctx):
    t = np.asarray(t, float)
    if np.any(np.abs(t) > 1e-3) and same(-t):
        return Finding("sign.all", i18n.t("fb.negated"))
    return None


def r_scalar_sign(s, t, same, ctx):
    if abs(float(t)) > 1e-6 and same(-float(t)):
        return Finding("sign.value", i18n.t("fb.sign_value"))
    return None


def r_decimal(s, t, same, ctx):
    for k in (1, -1, 2, -2, 3, -3):
        if float(t) != 0 and same(float(t) * 10.0 ** k):
            return Finding("decimal_point", i18n.t("fb.decimal", k=k))
    return None


def r_scalar_units(s, t, same, ctx):
    t = float(t)
    if t != 0 and same(math.degrees(t)):
        return Finding("unit.degrees", i18n.t("fb.deg_for_rad"))
    if t != 0 and same(math.radians(t)):
        return Finding("unit.radians", i18n.t("fb.rad_for_deg"))
    return None


# ---------------------------------------------------------------- angles

def r_angle_units(s, t, same, ctx):
    from robocalc.checker import kinds

    plain = _ctx(ctx)
    if kinds.matches("angle", math.radians(float(s)), t, plain):
        return Finding("unit.degrees", i18n.t("fb.deg_for_rad"))
    if kinds.matches("angle", math.degrees(float(s)), t, plain):
        return Finding("unit.radians", i18n.t("fb.rad_for_deg"))
    return None


def r_angle_quadrant(s, t, same, ctx):
    if same(float(t) + math.pi):
        return Finding("angle.atan", i18n.t("fb.atan"))
    return None


def r_angle_sign(s, t, same, ctx):
    from robocalc.checker.kinds import angle_tol
    if abs(math.remainder(float(t), math.pi)) > angle_tol(_ctx(ctx)) and same(-float(t)):
        return Finding("sign.value", i18n.t("fb.sign_value"))
    return None


def r_angles_convention(s, t, same, ctx):
    from robocalc.checker import kinds
    from robocalc.core.euler import AXES, SEQUENCES

    plain = _ctx(ctx)
    conv = kinds.convention(plain)
    if conv is None:
        return None
    want = kinds.angles_matrix(np.asarray(t, float), *conv)
    thr = kinds.rot_tol(plain)
    s = np.asarray(s, float)
    for axes in (conv[1],) + tuple(a for a in AXES if a != conv[1]):
        for seq in SEQUENCES:
            if (seq, axes) == conv:
                continue
            if kinds.geodesic(want, kinds.angles_matrix(s, seq, axes)) <= thr:
                return Finding("angles.convention", i18n.t(
                    "fb.convention", got=f"{seq.upper()} ({i18n.t('fb.axes.' + axes)})",
                    want=f"{conv[0].upper()} ({i18n.t('fb.axes.' + conv[1])})"))
    return None


def _angles_kind(ctx) -> str:
    from robocalc.checker import kinds
    return "angles" if kinds.convention(_ctx(ctx)) is not None else "joints"


def r_angles_units(s, t, same, ctx):
    from robocalc.checker import kinds

    s = np.asarray(s, float)
    k = _angles_kind(ctx)
    if kinds.matches(k, np.radians(s), t, _ctx(ctx)):
        return Finding("unit.degrees", i18n.t("fb.deg_for_rad"))
    if kinds.matches(k, np.degrees(s), t, _ctx(ctx)):
        return Finding("unit.radians", i18n.t("fb.rad_for_deg"))
    return None


def _one_changed(s, t, ctx, change):
    from robocalc.checker import kinds

    s = np.asarray(s, float)
    k = _angles_kind(ctx)
    for i in range(s.size):
        c = s.copy()
        c[i] = change(c[i])
        if kinds.matches(k, c, t, _ctx(ctx)):
            return i + 1
    return None


def r_angles_quadrant(s, t, same, ctx):
    i = _one_changed(s, t, ctx, lambda x: x + math.pi)
    return Finding("angle.atan", i18n.t("fb.atan_i", i=i)) if i else None


def r_angles_sign(s, t, same, ctx):
    i = _one_changed(s, t, ctx, lambda x: -x)
    return Finding("sign.angle", i18n.t("fb.sign_angle", i=i)) if i else None


def r_angles_reversed(s, t, same, ctx):
    s = np.asarray(s, float)
    t = np.asarray(t, float)
    if not np.allclose(t, t[::-1]) and same(t[::-1]):
        return Finding("angles.order", i18n.t("fb.reversed_angles"))
    return None


# ---------------------------------------------------------------- quaternion, axis-angle, polynomial

def r_quat_order(s, t, same, ctx):
    t = np.asarray(t, float)
    cand = np.array([t[1], t[2], t[3], t[0]])     # the key written scalar-last
    if not np.allclose(cand, t) and same(cand):
        return Finding("Q.scalar_last", i18n.t("fb.scalar_last"))
    return None


def r_quat_conj(s, t, same, ctx):
    t = np.asarray(t, float)
    cand = np.array([t[0], -t[1], -t[2], -t[3]])
    if np.linalg.norm(t[1:]) > 1e-6 and same(cand):
        return Finding("Q.conjugate", i18n.t("fb.conjugate"))
    return None


def r_axis_angle_opposite(s, t, same, ctx):
    k, th = t
    if abs(math.sin(float(th) / 2) * math.cos(float(th) / 2)) > 1e-6 and same((np.asarray(k, float), -float(th))):
        return Finding("K.opposite", i18n.t("fb.opposite"))
    return None


def r_axis_angle_units(s, t, same, ctx):
    from robocalc.checker import kinds

    k, th = s
    if kinds.matches("axis_angle", (k, math.radians(th)), t, _ctx(ctx)):
        return Finding("unit.degrees", i18n.t("fb.deg_for_rad"))
    if kinds.matches("axis_angle", (k, math.degrees(th)), t, _ctx(ctx)):
        return Finding("unit.radians", i18n.t("fb.rad_for_deg"))
    return None


def r_poly_reversed(s, t, same, ctx):
    t = np.asarray(t, float)
    if not np.allclose(t, t[::-1]) and same(t[::-1]):
        return Finding("poly.order", i18n.t("fb.poly_order"))
    return None


_RULES = {
    "matrix": (r_transposed, r_inverse, r_sign_entry),
    "rotation": (r_rot_transposed, r_left_handed, r_sign_entry),
    "transform": (r_t_inverse, r_t_rot_transposed, r_left_handed, r_sign_entry),
    "vector": (r_negated, r_sign_entry),
    "scalar": (r_scalar_sign, r_scalar_units, r_decimal),
    "angle": (r_angle_units, r_angle_quadrant, r_angle_sign),
    "angles": (r_angles_convention, r_angles_units, r_angles_quadrant, r_angles_sign, r_angles_reversed),
    "joints": (r_angles_units, r_angles_quadrant, r_angles_sign),
    "quaternion": (r_quat_order, r_quat_conj),
    "axis_angle": (r_axis_angle_opposite, r_axis_angle_units),
    "polynomial": (r_poly_reversed, r_sign_entry),
}

RULE_CODES = sorted({"M.transposed", "R.transposed", "M.inverse", "T.inverse", "T.rot_transposed",
                     "sign.entry", "R.left_handed", "sign.all", "sign.value", "decimal_point",
                     "unit.degrees", "unit.radians", "angle.atan", "angles.convention", "sign.angle",
                     "angles.order", "Q.scalar_last", "Q.conjugate", "K.opposite", "poly.order"})


i18n.register({
    "fb.alternative": {"en": "this is the value for: {name}", "mk": "ова е вредноста за: {name}"},
    "fb.transposed": {"en": "this is the transposed matrix (rows and columns swapped)",
                      "mk": "ова е транспонираната матрица (редиците и колоните се заменети)"},
    "fb.rot_transposed": {"en": "this is the transpose = the inverse rotation (ᴮR_A instead of ᴬR_B)",
                          "mk": "ова е транспонираната = инверзната ротација (ᴮR_A наместо ᴬR_B)"},
    "fb.inverse": {"en": "this is the inverse of the matrix asked for", "mk": "ова е инверзот на бараната матрица"},
    "fb.t_inverse": {"en": "this is the inverse transform (ᴮT_A instead of ᴬT_B)",
                     "mk": "ова е инверзната трансформација (ᴮT_A наместо ᴬT_B)"},
    "fb.t_rot_transposed": {"en": "the rotation part is transposed (the position is right)",
                            "mk": "ротацискиот дел е транспониран (позицијата е точна)"},
    "fb.sign_entry": {"en": "one sign is wrong: entry {where}", "mk": "еден знак е погрешен: елемент {where}"},
    "fb.left_handed_col": {"en": "the {col} column has the wrong sign: a left-handed frame (det = −1)",
                           "mk": "колоната {col} има погрешен знак: левоориентиран систем (det = −1)"},
    "fb.left_handed_row": {"en": "row {row} has the wrong sign: a left-handed frame (det = −1)",
                           "mk": "редицата {row} има погрешен знак: левоориентиран систем (det = −1)"},
    "fb.left_handed": {"en": "a left-handed frame (det = −1): check the signs, a = n × o",
                       "mk": "левоориентиран систем (det = −1): проверете ги знаците, a = n × o"},
    "fb.negated": {"en": "every entry has the opposite sign", "mk": "сите елементи имаат спротивен знак"},
    "fb.sign_value": {"en": "the sign is wrong", "mk": "знакот е погрешен"},
    "fb.decimal": {"en": "the decimal point is misplaced (off by a factor 10^{k})",
                   "mk": "децималната точка е на погрешно место (фактор 10^{k})"},
    "fb.deg_for_rad": {"en": "degrees given where radians were meant (off by a factor 180/π)",
                       "mk": "дадени се степени наместо радијани (фактор 180/π)"},
    "fb.rad_for_deg": {"en": "radians given where degrees were meant (off by a factor π/180)",
                       "mk": "дадени се радијани наместо степени (фактор π/180)"},
    "fb.atan": {"en": "off by 180°: a quadrant error (atan instead of atan2?)",
                "mk": "разлика од 180°: грешка во квадрантот (atan наместо atan2?)"},
    "fb.atan_i": {"en": "angle {i} is off by 180°: a quadrant error (atan instead of atan2?)",
                  "mk": "аголот {i} се разликува за 180°: грешка во квадрантот (atan наместо atan2?)"},
    "fb.sign_angle": {"en": "angle {i} has the wrong sign", "mk": "аголот {i} има погрешен знак"},
    "fb.reversed_angles": {"en": "the angles are in the reverse order", "mk": "аглите се во обратен редослед"},
    "fb.convention": {"en": "these are {got} angles; the exercise asks for {want}",
                      "mk": "ова се агли {got}; задачата бара {want}"},
    "fb.axes.moving": {"en": "moving axes", "mk": "подвижни оски"},
    "fb.axes.fixed": {"en": "fixed axes", "mk": "фиксни оски"},
    "fb.scalar_last": {"en": "scalar part last: robocalc and the book write q = [w, x, y, z]",
                       "mk": "скаларниот дел е на крај: robocalc и книгата пишуваат q = [w, x, y, z]"},
    "fb.conjugate": {"en": "this is the conjugate quaternion (the inverse rotation)",
                     "mk": "ова е конјугираниот кватернион (инверзната ротација)"},
    "fb.opposite": {"en": "the opposite rotation: the sign of θ (or of k) is wrong",
                    "mk": "спротивна ротација: знакот на θ (или на k) е погрешен"},
    "fb.poly_order": {"en": "the coefficients are in the reverse order", "mk": "коефициентите се во обратен редослед"},
})
