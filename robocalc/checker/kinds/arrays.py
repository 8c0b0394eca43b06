"""Arrays: ``vector``, ``matrix``, ``polynomial``, ``angles`` (a triple compared through its
rotation when the part names a ``convention``), ``joints`` (a joint tuple: revolute entries are
angles, prismatic ones lengths, from the part's ``joint_types``) and ``quaternion``."""

from __future__ import annotations

import bisect
import math
import re
from typing import Any

import numpy as np

from robocalc import i18n
from robocalc.checker import values
from robocalc.checker.kinds.base import (_UNIT_RE, ATOL, MIN_SIG, RTOL, Ctx, Finding, Kind, _arg,
                                         _entry_verdict, _finite, _g, _matrix_names, _parsing, _shape,
                                         _unit, _vec_text, angle_tol, fixed_text, geodesic, has_unit,
                                         joint_types, ok, plain, rot_tol, rounding_halves, rule, wrap_angle)
from robocalc.checker.kinds.numbers import angle_text
from robocalc.checker.verdict import Verdict, deg, invalid, num, numeric


def _parse_vector(raw: Any, ctx: Ctx) -> np.ndarray:
    return np.asarray(_finite(_parsing().parse_vector(_arg(raw))), dtype=float).ravel()


def _parse_matrix(raw: Any, ctx: Ctx) -> np.ndarray:
    return np.asarray(_finite(_parsing().parse_matrix(_arg(raw))), dtype=float)


def _matrix_text(value: Any, ctx: Ctx) -> str:
    m = np.atleast_2d(np.asarray(value, float))
    return "[" + ", ".join(_vec_text(r) for r in m) + "]"


# ---------------------------------------------------------------- vector

def parse_vector(raw: Any, ctx: Ctx) -> np.ndarray:
    """A vector; with ``joint_types`` a joint tuple (the part's P entries are lengths)."""
    if joint_types(ctx):
        return parse_joints(raw, ctx)
    return _parse_vector(raw, ctx)


def cmp_vector(s: np.ndarray, t: np.ndarray, ctx: Ctx) -> Verdict:
    if joint_types(ctx):
        return cmp_joints(s, t, ctx)
    s, t = np.asarray(s, float).ravel(), np.asarray(t, float).ravel()
    if s.shape != t.shape:
        return invalid(i18n.t("chk.shape", want=str(t.size), got=str(s.size)), code="shape")
    return _entry_verdict(s, t, ctx, [str(i + 1) for i in range(t.size)])


def _vector_text(value: Any, ctx: Ctx) -> str:
    return _joints_text(value, ctx) if joint_types(ctx) else _vec_text(value)


def _how_vector(part) -> str:
    return _how_joints(part) if (part.options or {}).get("joint_types") else i18n.t("kind.fmt.vector")


@rule("sign.all")
def r_negated(s, t, same, ctx):
    t = np.asarray(t, float)
    if np.any(np.abs(t) > 1e-3) and same(-t):
        return Finding("sign.all", i18n.t("fb.negated"))
    return None


@rule("sign.entry")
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


# ---------------------------------------------------------------- matrix

def cmp_matrix(s: np.ndarray, t: np.ndarray, ctx: Ctx) -> Verdict:
    s, t = np.atleast_2d(np.asarray(s, float)), np.atleast_2d(np.asarray(t, float))
    if s.shape != t.shape:
        return invalid(i18n.t("chk.shape", want=_shape(t), got=_shape(s)), code="shape")
    return _entry_verdict(s, t, ctx, _matrix_names(t.shape))


def is_symmetric(t: np.ndarray) -> bool:
    return t.shape[0] == t.shape[1] and np.allclose(t, t.T, atol=1e-9)


@rule("M.transposed")
def r_transposed(s, t, same, ctx):
    t = np.asarray(t, float)
    if t.ndim == 2 and not is_symmetric(t) and same(t.T):
        return Finding("M.transposed", i18n.t("fb.transposed"))
    return None


@rule("M.inverse")
def r_inverse(s, t, same, ctx):
    t = np.asarray(t, float)
    if t.ndim != 2 or t.shape[0] != t.shape[1] or abs(np.linalg.det(t)) < 1e-12:
        return None
    inv = np.linalg.inv(t)
    if not np.allclose(inv, t, atol=1e-9) and same(inv):
        return Finding("M.inverse", i18n.t("fb.inverse"))
    return None


# ---------------------------------------------------------------- polynomial

def cmp_polynomial(s: np.ndarray, t: np.ndarray, ctx: Ctx) -> Verdict:
    s, t = np.asarray(s, float).ravel(), np.asarray(t, float).ravel()
    asc = str(ctx.opt("order", "descending")).lower().startswith("asc")
    # a student may leave out leading zero coefficients (or write them): compare padded
    n = max(s.size, t.size)
    pad = (lambda a: np.concatenate([a, np.zeros(n - a.size)])) if asc else \
        (lambda a: np.concatenate([np.zeros(n - a.size), a]))
    sp, tp = pad(s), pad(t)
    if s.size != t.size:
        longer = s if s.size > t.size else t
        k = n - min(s.size, t.size)
        extra = longer[-k:] if asc else longer[:k]
        if np.any(np.abs(extra) > ctx.tol("atol", ATOL)):
            return invalid(i18n.t("chk.poly_len", want=t.size, got=s.size), code="shape")
    return _entry_verdict(sp, tp, ctx, [f"c{i}" for i in range(n)] if asc else
                          [f"x^{n - 1 - i}" for i in range(n)])


def _reversed_rule(code: str, text_key: str):
    """The rule "the entries are in reverse order" (coefficients, angle triples) naming ``code``."""
    @rule(code)
    def r_reversed(s, t, same, ctx):
        t = np.asarray(t, float)
        if not np.allclose(t, t[::-1]) and same(t[::-1]):
            return Finding(code, i18n.t(text_key))
        return None
    return r_reversed


r_poly_reversed = _reversed_rule("poly.order", "fb.poly_order")


# ---------------------------------------------------------------- angles

def parse_angles(raw: Any, ctx: Ctx) -> np.ndarray:
    return np.asarray(_finite(_parsing().parse_angles(_arg(raw), rad=_unit(ctx) == "rad")), dtype=float)


_CONVENTIONS = {"euler": ("zyz", "moving"), "rpy": ("zyx", "moving"),
                "zyz": ("zyz", "moving"), "zxz": ("zxz", "moving")}


def convention(ctx: Ctx) -> tuple[str, str] | None:
    c = ctx.opt("convention")
    if not c:
        return None
    c = str(c).strip().lower()
    seq, axes = _CONVENTIONS.get(c, (c, "moving"))
    return seq, str(ctx.opt("axes", axes)).lower()


def angles_matrix(a: np.ndarray, seq: str, axes: str) -> np.ndarray:
    from robocalc.core.euler import matrix_from_angles
    return np.asarray(matrix_from_angles(np.asarray(a, float), seq, axes), float)


def cmp_angles(s: np.ndarray, t: np.ndarray, ctx: Ctx) -> Verdict:
    s, t = np.asarray(s, float).ravel(), np.asarray(t, float).ravel()
    if s.shape != t.shape:
        return invalid(i18n.t("chk.shape", want=str(t.size), got=str(s.size)), code="shape")
    conv = convention(ctx)
    if conv is None or t.size != 3:
        return cmp_joints(s, t, ctx)
    seq, axes = conv
    ang, thr = geodesic(angles_matrix(t, seq, axes), angles_matrix(s, seq, axes)), rot_tol(ctx)
    v = numeric(ang <= thr * (1 + 1e-12), "∠(R(angles), R_key)", ang, thr, fmt=deg,
                extra={"convention": f"{seq} {axes}"})
    halves = rounding_halves(ctx.raw, s.size, int(ctx.opt("min_sig", MIN_SIG))) if _unit(ctx) == "deg" else None
    if not v.ok and halves is not None:
        # each angle correctly rounded (≥ 3 significant figures) from one of the two triples of
        # the key's rotation: (φ, θ, ψ) or (φ + 180°, −θ | 180° − θ, ψ + 180°)
        t2 = t + np.array([math.pi, 0.0, math.pi])
        t2[1] = -t[1] if seq[0] == seq[2] else math.pi - t[1]
        tol = np.maximum(angle_tol(ctx), np.radians(halves))
        err = min(float(np.max(np.abs(wrap_angle(s - r)) / tol)) for r in (t, t2))
        if err <= 1 + 1e-12:
            v = numeric(True, "∠(R(angles), R_key)", ang, float(np.radians(halves).sum()) or thr, fmt=deg,
                        extra={"convention": f"{seq} {axes}", "rule": "rounded"})
            v.message += " " + i18n.t("chk.rounded_angles")
            return v
    if not v.ok and not has_unit(ctx.raw):
        other = np.degrees(s) if _unit(ctx) == "deg" else np.radians(s)
        if geodesic(angles_matrix(t, seq, axes), angles_matrix(other, seq, axes)) <= thr:
            v.hint = i18n.t("chk.looks_rad" if _unit(ctx) == "deg" else "chk.looks_deg")
            v.code = "unit.radians" if _unit(ctx) == "deg" else "unit.degrees"
    return v


def _angles_text(value: Any, ctx: Ctx) -> str:
    ang = angle_text(ctx)
    return "[" + ", ".join(ang(x) for x in np.asarray(value, float).ravel()) + "]"


@rule("angles.convention")
def r_angles_convention(s, t, same, ctx):
    from robocalc.core.euler import AXES, SEQUENCES

    conv = convention(ctx)
    if conv is None:
        return None
    want = angles_matrix(np.asarray(t, float), *conv)
    thr = rot_tol(ctx)
    s = np.asarray(s, float)
    for axes in (conv[1],) + tuple(a for a in AXES if a != conv[1]):
        for seq in SEQUENCES:
            if (seq, axes) == conv:
                continue
            if geodesic(want, angles_matrix(s, seq, axes)) <= thr:
                return Finding("angles.convention", i18n.t(
                    "fb.convention", got=f"{seq.upper()} ({i18n.t('fb.axes.' + axes)})",
                    want=f"{conv[0].upper()} ({i18n.t('fb.axes.' + conv[1])})"))
    return None


def _angles_compare(ctx):
    """Angle tuples are compared through their rotation with a convention, else one by one."""
    return cmp_angles if convention(ctx) is not None else cmp_joints


@rule("unit.degrees", "unit.radians")
def r_angles_units(s, t, same, ctx):
    """Every angle (a joint tuple's revolute entries only) read in the other unit."""
    s = np.asarray(s, float)
    rev = revolute(ctx, s.size)
    if not rev.any():
        return None
    cmp = _angles_compare(ctx)
    for conv, code, key in ((np.radians, "unit.degrees", "fb.deg_for_rad"), (np.degrees, "unit.radians", "fb.rad_for_deg")):
        c = s.copy()
        c[rev] = conv(s[rev])
        if ok(cmp, c, t, plain(ctx)):
            return Finding(code, i18n.t(key))
    return None


def _one_changed(s, t, ctx, change):
    """The first angle (revolute entry of a joint tuple) whose change makes ``s`` right (1-based)."""
    s = np.asarray(s, float)
    cmp = _angles_compare(ctx)
    for i in np.flatnonzero(revolute(ctx, s.size)):
        c = s.copy()
        c[i] = change(c[i])
        if ok(cmp, c, t, plain(ctx)):
            return int(i) + 1
    return None


@rule("angle.atan")
def r_angles_quadrant(s, t, same, ctx):
    i = _one_changed(s, t, ctx, lambda x: x + math.pi)
    return Finding("angle.atan", i18n.t("fb.atan_i", i=i)) if i else None


@rule("sign.angle")
def r_angles_sign(s, t, same, ctx):
    i = _one_changed(s, t, ctx, lambda x: -x)
    return Finding("sign.angle", i18n.t("fb.sign_angle", i=i)) if i else None


r_angles_reversed = _reversed_rule("angles.order", "fb.reversed_angles")


@rule("angles.inverse")
def r_angles_inverse(s, t, same, ctx):
    """The angles of Rᵀ (read from the transposed matrix): the inverse rotation."""
    conv = convention(ctx)
    if conv is None or np.size(t) != 3 or np.size(s) != 3:
        return None
    want, thr = angles_matrix(np.asarray(t, float), *conv), rot_tol(ctx)
    if geodesic(want, want.T) > thr and geodesic(want.T, angles_matrix(np.asarray(s, float), *conv)) <= thr:
        return Finding("angles.inverse", i18n.t("fb.angles_inverse"))
    return None


def _joint_rule(r):
    """A vector kind's rule ``r`` of the joints kind: only for a part with ``joint_types``."""
    def jr(s, t, same, ctx):
        return r(s, t, same, ctx) if joint_types(ctx) else None
    jr.codes, jr.__name__ = r.codes, f"joints_{r.__name__}"
    return jr


# ---------------------------------------------------------------- joints

def prismatic(ctx: Ctx) -> set[int]:
    """0-based indices of a joint tuple's prismatic entries (``prismatic``, ``joint_types``)."""
    pris = {int(i) - 1 for i in (ctx.opt("prismatic", []) or [])}
    return pris | {i for i, jt in enumerate(joint_types(ctx)) if jt == "P"}


def revolute(ctx: Ctx, n: int) -> np.ndarray:
    """Mask of the entries of an ``n``-tuple that are angles (all but the prismatic ones)."""
    pris = prismatic(ctx)
    return np.array([i not in pris for i in range(n)], dtype=bool)


def parse_joints(raw: Any, ctx: Ctx) -> np.ndarray:
    """A joint tuple: R entries are angles (radians inside), P entries lengths (``joint_types``)."""
    p = _parsing()
    rad = _unit(ctx) == "rad"
    v = np.asarray(_finite(p.parse_angles(_arg(raw), rad=rad)), dtype=float)
    for i, jt in enumerate(joint_types(ctx)[: v.size]):
        if jt == "P" and not rad:
            v[i] = math.degrees(v[i])
    return v


def cmp_joints(s: np.ndarray, t: np.ndarray, ctx: Ctx) -> Verdict:
    """Joint tuples: revolute entries modulo 360° (absolute), ``prismatic`` indices (1-based) linear."""
    s, t = np.asarray(s, float).ravel(), np.asarray(t, float).ravel()
    if s.shape != t.shape:
        return invalid(i18n.t("chk.shape", want=str(t.size), got=str(s.size)), code="shape")
    pris = prismatic(ctx)
    d = wrap_angle(s - t)
    thr = np.full(t.shape, angle_tol(ctx))
    for i in pris:
        if 0 <= i < t.size:
            d[i] = s[i] - t[i]
            thr[i] = max(ctx.tol("atol", ATOL), ctx.tol("rtol", RTOL) * abs(t[i]))
    halves = rounding_halves(ctx.raw, t.size, int(ctx.opt("min_sig", MIN_SIG))) if _unit(ctx) == "deg" else None
    if halves is not None:
        # an entry correctly rounded to ≥ 3 significant figures is right (angles in degrees)
        rev = np.array([i not in pris for i in range(t.size)])
        thr = np.maximum(thr, np.where(rev, np.radians(halves), halves))
    err = np.abs(d)
    bad = err > thr * (1 + 1e-12)
    w = int(np.argmax(err / thr))
    wrong = [str(i + 1) for i in np.flatnonzero(bad)]
    fmt = num if w in pris else deg
    v = numeric(not bad.any(), "max |Δθᵢ| (mod 360°)", float(err[w]), float(thr[w]), fmt=fmt,
                extra={"entries": wrong} if wrong else None)
    if wrong:
        v.message += " — " + i18n.t("chk.wrong_entries", entries=", ".join(wrong), n=len(wrong), total=t.size)
    return v


def literal_joints(value: Any, options: dict) -> np.ndarray:
    """A joint tuple in an exercise file: R entries angles (bare numbers degrees), P entries lengths."""
    if isinstance(value, values.Computed):
        return np.asarray(value.value, dtype=float)
    jt = str(options.get("joint_types", "") or "").upper()
    if isinstance(value, str):
        value = [x for x in value.strip().strip("[]").replace(";", ",").split(",") if x.strip()]
    return np.array([values.scalar(v) if i < len(jt) and jt[i] == "P" else values.angle(v)
                     for i, v in enumerate(value)], dtype=float)


def _joints_text(value: Any, ctx: Ctx) -> str:
    jt, ang = joint_types(ctx), angle_text(ctx)
    vals = np.asarray(value, float).ravel()
    return "[" + ", ".join(_g(x) if i < len(jt) and jt[i] == "P" else ang(x) for i, x in enumerate(vals)) + "]"


def _how_joints(part) -> str:
    jt = str((part.options or {}).get("joint_types", "") or "")
    return i18n.t("kind.fmt.joints", jt=", ".join(jt) or "R…")


# ---------------------------------------------------------------- quaternion

def cmp_quaternion(s: np.ndarray, t: np.ndarray, ctx: Ctx) -> Verdict:
    s, t = np.asarray(s, float).ravel(), np.asarray(t, float).ravel()
    if s.shape != (4,):
        return invalid(i18n.t("chk.shape", want="4", got=str(s.size)), code="shape")
    n = float(np.linalg.norm(s))
    if n < 1e-9:
        return invalid(i18n.t("chk.zero_quaternion"), code="Q.zero")
    dot = abs(float(np.dot(s / n, t / np.linalg.norm(t))))
    ang, thr = 2 * math.acos(min(1.0, dot)), rot_tol(ctx)
    v = numeric(ang <= thr * (1 + 1e-12), "∠(q, q_key)", ang, thr, fmt=deg)
    if abs(n - 1) > 1e-2:
        if v.ok and abs(float(np.linalg.norm(t)) - 1) < 1e-6:
            # a unit quaternion is asked (the key is one): the right direction, not normalised,
            # is half the answer (issue 8 item 6); a later part computed from it is carried forward
            credit = float(ctx.opt("partial_credit", 0.5))
            v.status, v.score = ("partial" if credit > 0 else "incorrect"), credit
            v.code, v.hint = "Q.not_unit", i18n.t("chk.q_not_normalised", n=f"{n:.4g}")
            v.details["norm"] = n
        else:
            v.hint = i18n.t("chk.not_unit_q", n=num(n))
    return v


@rule("Q.scalar_last")
def r_quat_order(s, t, same, ctx):
    t = np.asarray(t, float)
    cand = np.array([t[1], t[2], t[3], t[0]])     # the key written scalar-last
    if not np.allclose(cand, t) and same(cand):
        return Finding("Q.scalar_last", i18n.t("fb.scalar_last"))
    return None


@rule("Q.conjugate")
def r_quat_conj(s, t, same, ctx):
    t = np.asarray(t, float)
    cand = np.array([t[0], -t[1], -t[2], -t[3]])
    if np.linalg.norm(t[1:]) > 1e-6 and same(cand):
        return Finding("Q.conjugate", i18n.t("fb.conjugate"))
    return None


# ---------------------------------------------------------------- trig arguments read as degrees

_TRIG_CALL = re.compile(r"(?<![\w.])(sin|cos|tan|tg)\s*\(", re.IGNORECASE)
_DEGREE_FUNCTION = {"sin": "sind", "cos": "cosd", "tan": "tand", "tg": "tand"}


def _degree_text(text: str, first: list) -> str:
    """``text`` with each sin/cos/tan whose argument has no unit and no π read as degrees
    (``cos(30)`` → ``cosd(30)``, MATLAB's functions the parser knows); ``first`` collects the
    first such call as written, its function and its argument. A text-level rename (linear in
    the text: a bounded answer may nest calls deeply): the result is read by the safe parser."""
    close, stack = {}, []
    for i, ch in enumerate(text):
        if ch == "(":
            stack.append(i)
        elif ch == ")" and stack:
            close[stack.pop()] = i
    units = [m.start() for m in _UNIT_RE.finditer(text)]
    out, pos = [], 0
    for m in _TRIG_CALL.finditer(text):
        end = close.get(m.end() - 1)
        if end is None:
            continue
        u = bisect.bisect_left(units, m.end())
        if u < len(units) and units[u] < end:          # pi, rad or deg inside: radians were meant
            continue
        if not first:
            first.append((text[m.start():end + 1], m.group(1), text[m.end():end].strip()))
        out += [text[pos:m.start()], _DEGREE_FUNCTION[m.group(1).lower()], "("]
        pos = m.end()
    return "".join(out) + text[pos:]


def degree_reading(raw: Any) -> tuple[Any, tuple[str, str, str]] | None:
    """The raw answer (text, or TOML array of texts) with trig arguments read as degrees, and
    the first call changed (as written, its function, its argument); None if nothing changes."""
    first: list = []

    def walk(v):
        if isinstance(v, str):
            return _degree_text(v, first)
        if isinstance(v, (list, tuple)):
            return [walk(x) for x in v]
        return v

    new = walk(raw) if isinstance(raw, (str, list, tuple)) else raw
    return (new, first[0]) if first else None


def trig_degrees_finding(kind: str, t: Any, ctx: Ctx) -> Finding | None:
    """``cos(30)`` in an answer is cos of 30 radians: if the answer read with its trig arguments
    in degrees is right, say so (issue 8 item 7; the value is still wrong)."""
    from robocalc.checker import kinds
    from robocalc.errors import RobocalcError

    reading = degree_reading(ctx.raw)
    if reading is None:
        return None
    raw, (call, func, arg) = reading
    probe = Ctx(ctx.part, raw)
    try:
        if not kinds.matches(kind, kinds.parse(kind, raw, probe), t, probe):
            return None
    except (RobocalcError, ValueError, TypeError, ArithmeticError):
        return None
    fixed = f"{_DEGREE_FUNCTION[func.lower()]}({arg})"
    return Finding("trig.radians", i18n.t("fb.trig_radians", call=call, arg=arg, fixed=fixed,
                                          deg=f"{func}({arg}°)"))


def trig_degrees_rule(kind: str):
    """The rule :func:`trig_degrees_finding` for ``kind`` (a matrix, vector, rotation ... answer)."""
    @rule("trig.radians")
    def r_trig_degrees(s, t, same, ctx):
        return trig_degrees_finding(kind, t, ctx)
    return r_trig_degrees


def _vector_literal(v: Any, options: dict) -> np.ndarray:
    return values.vector(v)


#: a joint tuple's rules (revolute entries only): radians for degrees, one angle off by 180°, one sign
_JOINT_RULES = (r_angles_units, r_angles_quadrant, r_angles_sign)

KINDS = (
    Kind("vector", parse_vector, cmp_vector, _vector_literal, _vector_text, _how_vector,
         {"en": "vector", "mk": "вектор"}, ("ndarray (n,)", "`joint_types` (as for joints)", "`[1, 2, 3]`"),
         rules=(trig_degrees_rule("vector"), *(_joint_rule(r) for r in _JOINT_RULES), r_negated, r_sign_entry),
         vector_like=True),
    Kind("matrix", _parse_matrix, cmp_matrix, lambda v, o: values.matrix(v), _matrix_text,
         fixed_text("kind.fmt.matrix"), {"en": "matrix", "mk": "матрица"}, ("ndarray (m,n)", "", "`[1 0; 0 1]`"),
         rules=(trig_degrees_rule("matrix"), r_transposed, r_inverse, r_sign_entry)),
    Kind("polynomial", _parse_vector, cmp_polynomial, _vector_literal, lambda v, ctx: _vec_text(v),
         fixed_text("kind.fmt.polynomial"), {"en": "polynomial", "mk": "полином"},
         ("ndarray of coefficients", "`order` (\"descending\" default, or \"ascending\")", "`[1, 0, -3]`"),
         rules=(r_poly_reversed, r_sign_entry), vector_like=True),
    Kind("angles", parse_angles, cmp_angles, lambda v, o: values.angles(v), _angles_text,
         fixed_text("kind.fmt.angles"), {"en": "angles", "mk": "агли"},
         ("ndarray (k,) radians",
          "`convention` (a sequence \"zyz\", \"zxz\", \"zyx\" (= RPY), \"zxy\" …, for 3 angles) and `axes` "
          "(\"moving\" or \"fixed\"); without a convention the angles are compared one by one (mod 360°)",
          "`[30, 45, 60]`"),
         # reversed before the convention: a reversed triple is also one of another convention
         rules=(r_angles_reversed, r_angles_inverse, r_angles_convention, r_angles_units, r_angles_quadrant,
                r_angles_sign),
         vector_like=True),
    Kind("joints", parse_joints, cmp_joints, literal_joints, _joints_text, _how_joints,
         {"en": "joint values", "mk": "вредности на зглобовите"},
         ("ndarray (n,): R entries radians, P entries lengths",
          "`joint_types` (\"RRPRRR\": P entries are lengths, not angles)", "`[30, 60, 0.8, 40, 50, 20]`"),
         rules=_JOINT_RULES, vector_like=True),
    Kind("quaternion", _parse_vector, cmp_quaternion, _vector_literal, lambda v, ctx: _vec_text(v),
         fixed_text("kind.fmt.quaternion"), {"en": "quaternion", "mk": "кватернион"},
         ("ndarray (4,) scalar first", "(q and −q are the same rotation)", "`[0.707, 0, 0, 0.707]`"),
         rules=(r_quat_order, r_quat_conj), vector_like=True),
)


i18n.register({
    "chk.poly_len": {"en": "expected {want} coefficients, got {got}", "mk": "се очекуваат {want} коефициенти, дадени {got}"},
    "chk.zero_quaternion": {"en": "the zero quaternion is not a rotation", "mk": "нултиот кватернион не е ротација"},
    "chk.q_not_normalised": {"en": "right direction, but not normalised: |q| = {n} (a rotation is a unit quaternion: divide by |q|)",
                             "mk": "правилна насока, но не е нормиран: |q| = {n} (ротацијата е единичен кватернион: поделете со |q|)"},
    "fb.trig_radians": {"en": "{call} reads {arg} as radians; write {fixed} or {deg}",
                        "mk": "во {call} бројот {arg} се чита во радијани; напишете {fixed} или {deg}"},
    "gb.m.trig.radians": {"en": "a trig argument in degrees read as radians", "mk": "аргумент на тригонометриска функција во степени прочитан како радијани"},
    "gb.m.Q.not_unit": {"en": "a quaternion not normalised", "mk": "кватернион што не е нормиран"},
    "chk.not_unit_q": {"en": "not a unit quaternion (|q| = {n}); compared after normalising",
                       "mk": "не е единичен кватернион (|q| = {n}); споредено по нормирање"},
    "chk.rounded_angles": {"en": "(each angle correctly rounded)", "mk": "(секој агол точно заокружен)"},
    "fb.negated": {"en": "every entry has the opposite sign", "mk": "сите елементи имаат спротивен знак"},
    "fb.sign_entry": {"en": "one sign is wrong: entry {where}", "mk": "еден знак е погрешен: елемент {where}"},
    "fb.transposed": {"en": "this is the transposed matrix (rows and columns swapped)",
                      "mk": "ова е транспонираната матрица (редиците и колоните се заменети)"},
    "fb.inverse": {"en": "this is the inverse of the matrix asked for", "mk": "ова е инверзот на бараната матрица"},
    "fb.poly_order": {"en": "the coefficients are in the reverse order", "mk": "коефициентите се во обратен редослед"},
    "fb.convention": {"en": "these are {got} angles; the exercise asks for {want}",
                      "mk": "ова се агли {got}; задачата бара {want}"},
    "fb.axes.moving": {"en": "moving axes", "mk": "подвижни оски"},
    "fb.axes.fixed": {"en": "fixed axes", "mk": "фиксни оски"},
    "fb.atan_i": {"en": "angle {i} is off by 180°: a quadrant error (atan instead of atan2?)",
                  "mk": "аголот {i} се разликува за 180°: грешка во квадрантот (atan наместо atan2?)"},
    "fb.sign_angle": {"en": "angle {i} has the wrong sign", "mk": "аголот {i} има погрешен знак"},
    "fb.reversed_angles": {"en": "the angles are in the reverse order", "mk": "аглите се во обратен редослед"},
    "fb.angles_inverse": {"en": "these are the angles of Rᵀ (the inverse rotation): read them from R, not its transpose",
                          "mk": "ова се аглите на Rᵀ (инверзната ротација): читајте ги од R, не од транспонираната"},
    "fb.scalar_last": {"en": "scalar part last: robocalc and the book write q = [w, x, y, z]",
                       "mk": "скаларниот дел е на крај: robocalc и книгата пишуваат q = [w, x, y, z]"},
    "fb.conjugate": {"en": "this is the conjugate quaternion (the inverse rotation)",
                     "mk": "ова е конјугираниот кватернион (инверзната ротација)"},
    "kind.fmt.vector": {"en": "a vector, e.g. [1, 2, 3]", "mk": "вектор, на пр. [1, 2, 3]"},
    "kind.fmt.matrix": {"en": "a matrix, e.g. [1 0 0; 0 1 0; 0 0 1]", "mk": "матрица, на пр. [1 0 0; 0 1 0; 0 0 1]"},
    "kind.fmt.angles": {"en": "angles in degrees, e.g. [30, 45, 60]", "mk": "агли во степени, на пр. [30, 45, 60]"},
    "kind.fmt.joints": {"en": "joint values [{jt}]: angles in degrees, lengths as numbers",
                        "mk": "вредности на зглобовите [{jt}]: аглите во степени, должините како броеви"},
    "kind.fmt.quaternion": {"en": "a quaternion, scalar first, e.g. [0.7071, 0, 0, 0.7071]",
                            "mk": "кватернион, скаларот прв, на пр. [0.7071, 0, 0, 0.7071]"},
    "kind.fmt.polynomial": {"en": "coefficients, highest power first, e.g. [1, 0, -3]",
                            "mk": "коефициенти, од највисокиот степен, на пр. [1, 0, -3]"},
})
