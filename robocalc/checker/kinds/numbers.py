"""Numbers: ``scalar``, ``integer``, ``angle`` (radians inside; a bare number is degrees unless
the part says ``unit = "rad"``)."""

from __future__ import annotations

import math
from typing import Any

from robocalc import i18n
from robocalc.checker import values
from robocalc.checker.kinds.base import (MIN_SIG, AnswerError, Ctx, Finding, Kind, _finite, _g, _gdeg,
                                         _parsing, _text, _unit, angle_close, angle_tol, close_scalar,
                                         fixed_text, has_unit, ok, plain, precision_of, rule)
from robocalc.checker.verdict import Verdict, deg, num, numeric


# ---------------------------------------------------------------- scalar

def parse_scalar(raw: Any, ctx: Ctx) -> float:
    return float(_finite(_parsing().parse_scalar(_text(raw))))


def cmp_scalar(s: float, t: float, ctx: Ctx) -> Verdict:
    ok, err, thr = close_scalar(float(s), float(t), ctx)
    v = numeric(ok, "|Δ|", err, thr)
    if ok:
        return v
    pr = precision_of(ctx.raw)
    if pr is not None:
        d, sig = pr
        half = 0.5 * 10.0 ** (-d) * (1 + 1e-9)
        min_sig = int(ctx.opt("min_sig", MIN_SIG))
        if err <= half:
            if sig >= min_sig:
                v = numeric(True, "|Δ|", err, half)
                v.message += " " + i18n.t("chk.rounded", d=d)
                v.details["rule"] = "rounded"
                return v
            v.hint = i18n.t("chk.more_sig", n=min_sig)
            v.code = "precision"
    return v


@rule("sign.value")
def r_scalar_sign(s, t, same, ctx):
    if abs(float(t)) > 1e-6 and same(-float(t)):
        return Finding("sign.value", i18n.t("fb.sign_value"))
    return None


@rule("decimal_point")
def r_decimal(s, t, same, ctx):
    for k in (1, -1, 2, -2, 3, -3):
        if float(t) != 0 and same(float(t) * 10.0 ** k):
            return Finding("decimal_point", i18n.t("fb.decimal", k=k))
    return None


@rule("unit.degrees", "unit.radians")
def r_scalar_units(s, t, same, ctx):
    t = float(t)
    if t != 0 and same(math.degrees(t)):
        return Finding("unit.degrees", i18n.t("fb.deg_for_rad"))
    if t != 0 and same(math.radians(t)):
        return Finding("unit.radians", i18n.t("fb.rad_for_deg"))
    return None


# ---------------------------------------------------------------- integer

def parse_integer(raw: Any, ctx: Ctx) -> int:
    if isinstance(raw, int) and not isinstance(raw, bool):
        return raw
    v = float(_finite(_parsing().parse_scalar(_text(raw))))
    if abs(v - round(v)) > 1e-9 or abs(v) > 1e15:
        raise AnswerError(i18n.t("chk.not_integer", v=num(v)))
    return int(round(v))


def cmp_integer(s: int, t: int, ctx: Ctx) -> Verdict:
    ok = int(s) == int(t)
    return numeric(ok, "|Δ|", abs(int(s) - int(t)), 0)


# ---------------------------------------------------------------- angle

def parse_angle(raw: Any, ctx: Ctx) -> float:
    return float(_finite(_parsing().parse_angle(_text(raw), rad=_unit(ctx) == "rad")))


def cmp_angle(s: float, t: float, ctx: Ctx) -> Verdict:
    ok, err, thr = angle_close(s, t, ctx)
    v = numeric(ok, "|Δθ| (mod 360°)", err, thr, fmt=deg)
    pr = precision_of(ctx.raw) if _unit(ctx) == "deg" else None
    if not ok and pr is not None and math.degrees(err) <= 0.5 * 10.0 ** (-pr[0]) * (1 + 1e-9):
        if pr[1] >= int(ctx.opt("min_sig", MIN_SIG)):
            v = numeric(True, "|Δθ| (mod 360°)", err, math.radians(0.5 * 10.0 ** (-pr[0])), fmt=deg)
            v.message += " " + i18n.t("chk.rounded", d=pr[0])
            v.details["rule"] = "rounded"
            return v
        v.hint, v.code = i18n.t("chk.more_digits"), "precision"     # right, but rounded too coarsely
        return v
    if not ok and not has_unit(ctx.raw):
        # C2: a bare number is read in the part's unit; say so if the other unit fits
        if _unit(ctx) == "deg" and angle_close(math.degrees(s), t, ctx)[0]:
            v.hint, v.code = i18n.t("chk.looks_rad"), "unit.radians"
        elif _unit(ctx) == "rad" and angle_close(math.radians(s), t, ctx)[0]:
            v.hint, v.code = i18n.t("chk.looks_deg"), "unit.degrees"
    return v


def literal_angle(value: Any, options: dict) -> float:
    if options.get("unit") == "rad" and isinstance(value, (int, float)):
        return float(value)
    return values.angle(value)


def angle_text(ctx: Ctx):
    """How a key angle is written: degrees (``KEY_DIGITS`` digits), or radians for ``unit = "rad"``."""
    return _g if _unit(ctx) == "rad" else _gdeg


@rule("unit.degrees", "unit.radians")
def r_angle_units(s, t, same, ctx):
    if ok(cmp_angle, math.radians(float(s)), t, plain(ctx)):
        return Finding("unit.degrees", i18n.t("fb.deg_for_rad"))
    if ok(cmp_angle, math.degrees(float(s)), t, plain(ctx)):
        return Finding("unit.radians", i18n.t("fb.rad_for_deg"))
    return None


@rule("angle.atan")
def r_angle_quadrant(s, t, same, ctx):
    if same(float(t) + math.pi):
        return Finding("angle.atan", i18n.t("fb.atan"))
    return None


@rule("sign.value")
def r_angle_sign(s, t, same, ctx):
    if abs(math.remainder(float(t), math.pi)) > angle_tol(ctx) and same(-float(t)):
        return Finding("sign.value", i18n.t("fb.sign_value"))
    return None


def _how_angle(part) -> str:
    return i18n.t("kind.fmt.angle_rad" if (part.options or {}).get("unit") == "rad" else "kind.fmt.angle")


@rule("trig.radians")
def r_scalar_trig(s, t, same, ctx):
    """8*cos(30) meant as 8·cos 30° (issue 8 item 7); the rule is the arrays module's."""
    from robocalc.checker.kinds.arrays import trig_degrees_finding     # arrays imports this module

    return trig_degrees_finding("scalar", t, ctx)


KINDS = (
    Kind("scalar", parse_scalar, cmp_scalar, lambda v, o: values.scalar(v), lambda v, ctx: _g(v),
         fixed_text("kind.fmt.scalar"), {"en": "number", "mk": "број"},
         ("float", "`unit` (text shown)", "`0.866`, `sqrt(3)/2`"),
         rules=(r_scalar_trig, r_scalar_sign, r_scalar_units, r_decimal)),
    Kind("integer", parse_integer, cmp_integer, lambda v, o: int(values.scalar(v)), lambda v, ctx: int(v),
         fixed_text("kind.fmt.integer"), {"en": "integer", "mk": "цел број"}, ("int", "", "`6`")),
    Kind("angle", parse_angle, cmp_angle, literal_angle, lambda v, ctx: angle_text(ctx)(v),
         _how_angle, {"en": "angle", "mk": "агол"},
         ("float, radians", "`unit = \"rad\"` makes bare numbers radians", "`30deg`, `30`, `pi/6`"),
         rules=(r_angle_units, r_angle_quadrant, r_angle_sign)),
)


i18n.register({
    "chk.not_integer": {"en": "{v} is not an integer", "mk": "{v} не е цел број"},
    "chk.more_digits": {"en": "rounded too coarsely: give more decimals", "mk": "премногу грубо заокружено: дајте повеќе децимали"},
    "chk.more_sig": {"en": "give at least {n} significant figures", "mk": "дајте најмалку {n} значајни цифри"},
    "fb.decimal": {"en": "the decimal point is misplaced (off by a factor 10^{k})",
                   "mk": "децималната точка е на погрешно место (фактор 10^{k})"},
    "fb.atan": {"en": "off by 180°: a quadrant error (atan instead of atan2?)",
                "mk": "разлика од 180°: грешка во квадрантот (atan наместо atan2?)"},
    "kind.fmt.scalar": {"en": "a number, e.g. 8.944 or sqrt(80)", "mk": "број, на пр. 8.944 или sqrt(80)"},
    "kind.fmt.integer": {"en": "a whole number, e.g. 6", "mk": "цел број, на пр. 6"},
    "kind.fmt.angle": {"en": "an angle, e.g. 63.43 (degrees) or 1.107rad", "mk": "агол, на пр. 63.43 (степени) или 1.107rad"},
    "kind.fmt.angle_rad": {"en": "an angle in radians, e.g. 1.107", "mk": "агол во радијани, на пр. 1.107"},
})
