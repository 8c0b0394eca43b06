"""Answer kinds: how a student's answer is read (through :mod:`robocalc.parsing` only) and compared.

Every comparison returns a :class:`~robocalc.checker.verdict.Verdict` whose message names the
metric, the error and the threshold. Tolerances (a part's ``tolerance`` table):

* linear values (scalar, vector, matrix entries, polynomial coefficients, translations):
  ``atol`` (default 1e-3) and ``rtol`` (default 5e-3); close iff |s − t| ≤ max(atol, rtol·|t|).
  A scalar written to d decimals with ≥ ``min_sig`` (3) significant figures is also accepted when
  |s − t| ≤ ½·10⁻ᵈ (a correctly rounded answer).
* angles: ``angle`` in degrees (default 0.1°), absolute, modulo 360°; degrees correctly rounded
  to ≥ ``min_sig`` significant figures are also accepted (in joint tuples and angle triples too).
* rotations, transforms' rotation part, angle triples, quaternions, axis-angle: ``rot`` in degrees
  (default 0.25°), the geodesic angle between the two rotations; ``ortho`` (default 0.02) bounds
  ‖RᵀR − I‖_F.
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from robocalc import i18n
from robocalc.checker import feedback
from robocalc.checker.verdict import Verdict, deg, invalid, num, numeric
from robocalc.errors import InputError

ATOL, RTOL, MIN_SIG = 1e-3, 5e-3, 3
ANGLE_TOL_DEG, ROT_TOL_DEG, ORTHO_TOL = 0.1, 0.25, 2e-2
MAX_ELEMENTS = 64          # solution-set elements
MAX_TEXT = 5000            # characters of one answer value


class AnswerError(InputError):
    """The answer cannot be read as this kind (status ``invalid``)."""


@dataclass
class Ctx:
    """What a comparison may know besides the two values."""

    part: Any = None
    raw: Any = None                          # the student's raw value (text) as written
    alternatives: Any = field(default_factory=dict)   # {name: typical wrong value} or a callable giving it
    verify: Callable[[Any], bool] | None = None        # "any solution whose FK reaches the target"

    def get_alternatives(self) -> dict[str, Any]:
        """The bank's typical wrong values, computed only when a wrong answer needs naming."""
        if callable(self.alternatives):
            self.alternatives = self.alternatives() or {}
        return self.alternatives or {}

    def opt(self, name: str, default: Any = None) -> Any:
        return opt(self.part, name, default)

    def tol(self, name: str, default: float) -> float:
        t = getattr(self.part, "tolerance", None) or {}
        if not isinstance(t, dict):
            t = dict(vars(t))
        v = t.get(name)
        try:
            return default if v is None else float(v)
        except (TypeError, ValueError):
            return default


def opt(part: Any, name: str, default: Any = None) -> Any:
    """A kind-specific option of a part: ``part.options[name]``, else ``part.<name>``."""
    o = getattr(part, "options", None)
    if isinstance(o, dict) and o.get(name) is not None:
        return o[name]
    v = getattr(part, name, None)
    return default if v is None else v


# ---------------------------------------------------------------- helpers

def _text(raw: Any) -> str:
    """Calculator-syntax text of a raw answer (TOML/JSON numbers and arrays allowed)."""
    if isinstance(raw, bool):
        raise AnswerError(i18n.t("chk.bad_type", got="boolean"))
    if isinstance(raw, (int, float)):
        if isinstance(raw, float) and not math.isfinite(raw):
            raise AnswerError(i18n.t("chk.not_finite"))
        return repr(raw)
    if isinstance(raw, (list, tuple)):
        _check_finite_nested(raw)
        return json.dumps(raw)
    if isinstance(raw, str):
        if len(raw) > MAX_TEXT:
            raise AnswerError(i18n.t("chk.too_long", n=len(raw), max=MAX_TEXT))
        return raw
    raise AnswerError(i18n.t("chk.bad_type", got=type(raw).__name__))


def _arg(raw: Any) -> Any:
    """What the parser reads: text, or a TOML/JSON array (numbers or strings) checked first."""
    if isinstance(raw, (list, tuple)):
        _check_finite_nested(raw)
        if sum(1 for _ in _leaves(raw)) > 10_000:
            raise AnswerError(i18n.t("chk.too_many", n="> 10000", max=10_000))
        if any(isinstance(x, str) and len(x) > MAX_TEXT for x in _leaves(raw)):
            raise AnswerError(i18n.t("chk.too_long", n="> 5000", max=MAX_TEXT))
        return list(raw)
    return _text(raw)


def _leaves(v: Any):
    for x in v:
        if isinstance(x, (list, tuple)):
            yield from _leaves(x)
        else:
            yield x


def _check_finite_nested(v: Any, depth: int = 0) -> None:
    if depth > 4:
        raise AnswerError(i18n.t("chk.too_deep"))
    for x in v:
        if isinstance(x, (list, tuple)):
            _check_finite_nested(x, depth + 1)
        elif isinstance(x, bool) or not isinstance(x, (int, float, str)):
            raise AnswerError(i18n.t("chk.bad_type", got=type(x).__name__))
        elif isinstance(x, float) and not math.isfinite(x):
            raise AnswerError(i18n.t("chk.not_finite"))


def _finite(a: Any) -> Any:
    arr = np.asarray(a, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise AnswerError(i18n.t("chk.not_finite"))
    return a


def _parsing():
    import robocalc.parsing as p
    return p


def _wrap(x):
    return np.mod(np.asarray(x, dtype=float) + np.pi, 2 * np.pi) - np.pi


_UNIT_RE = re.compile(r"deg|°|rad|pi|π|grad", re.IGNORECASE)
_LITERAL_RE = re.compile(r"^\s*[+\-−]?(\d*)(?:\.(\d*))?(?:[eE]([+\-−]?\d+))?\s*$")


def has_unit(raw: Any) -> bool:
    """True if the student wrote an angle unit (or π) rather than a bare number."""
    return isinstance(raw, str) and bool(_UNIT_RE.search(raw))


def precision_of(raw: Any) -> tuple[int, int] | None:
    """(decimal places, significant figures) of a plain decimal literal, else None."""
    if isinstance(raw, (int, float)) and not isinstance(raw, bool):
        raw = repr(raw)
    if not isinstance(raw, str):
        return None
    m = _LITERAL_RE.match(raw)
    if not m or not (m.group(1) or m.group(2)):
        return None
    ip, fp, ex = m.group(1) or "", m.group(2) or "", m.group(3)
    e = int(ex.replace("−", "-")) if ex else 0
    digits = (ip + fp).lstrip("0")
    return len(fp) - e, max(len(digits), 1 if digits == "" else len(digits))


def rounding_halves(raw: Any, n: int, min_sig: int = MIN_SIG) -> np.ndarray | None:
    """Half a unit in the last written decimal of each entry of a plain list of numbers
    (``"[-150, 118, 50.0]"`` or a TOML array), 0 for an entry with fewer than ``min_sig``
    significant figures (taken as exact); None if the answer is not such a list of ``n``."""
    if isinstance(raw, (list, tuple)):
        toks = list(raw)
    elif isinstance(raw, str):
        toks = [x for x in re.split(r"[,;\s]+", raw.strip().strip("[]()")) if x]
    else:
        return None
    if len(toks) != n:
        return None
    out = np.zeros(n)
    for i, tok in enumerate(toks):
        pr = precision_of(tok)
        if pr is None:
            return None
        if pr[1] >= min_sig:
            out[i] = 0.5 * 10.0 ** (-pr[0]) * (1 + 1e-9)
    return out


def _unit(ctx: Ctx) -> str:
    u = str(ctx.opt("unit", "deg")).lower()
    return "rad" if u.startswith("rad") else "deg"


def _shape(a: np.ndarray) -> str:
    return "×".join(str(n) for n in a.shape) if a.ndim else "1"


def _hints(ctx: Ctx) -> str:
    h = getattr(ctx.part, "hints", None)
    if isinstance(h, dict):
        lst = h.get(i18n.get_lang()) or h.get("en") or []
        if isinstance(lst, str):
            return lst
        return lst[0] if lst else ""
    if isinstance(h, (list, tuple)) and h:
        return str(h[0])
    return ""


# ---------------------------------------------------------------- parsing per kind

def parse(kind: str, raw: Any, ctx: Ctx) -> Any:
    """The key-shaped value of a raw answer (see docs/exercise-format.md)."""
    p = _parsing()
    if kind == "scalar":
        return float(_finite(p.parse_scalar(_text(raw))))
    if kind == "integer":
        if isinstance(raw, int) and not isinstance(raw, bool):
            return raw
        v = float(_finite(p.parse_scalar(_text(raw))))
        if abs(v - round(v)) > 1e-9 or abs(v) > 1e15:
            raise AnswerError(i18n.t("chk.not_integer", v=num(v)))
        return int(round(v))
    if kind == "angle":
        return float(_finite(p.parse_angle(_text(raw), rad=_unit(ctx) == "rad")))
    if kind in ("angles", "joints"):
        return np.asarray(_finite(p.parse_angles(_arg(raw), rad=_unit(ctx) == "rad")), dtype=float)
    if kind in ("vector", "angles", "joints") and ctx.opt("joint_types"):
        return _parse_joints(raw, ctx)
    if kind in ("vector", "polynomial", "quaternion"):
        v = np.asarray(_finite(p.parse_vector(_arg(raw))), dtype=float)
        return v.ravel()
    if kind in ("matrix", "rotation", "transform"):
        return np.asarray(_finite(p.parse_matrix(_arg(raw))), dtype=float)
    if kind == "axis_angle":
        return _parse_axis_angle(raw, ctx)
    if kind == "solution_set":
        return _parse_set(raw, ctx)
    if kind == "choice":
        if not isinstance(raw, (str, int)) or isinstance(raw, bool):
            raise AnswerError(i18n.t("chk.bad_type", got=type(raw).__name__))
        return str(raw).strip().strip("()").strip().casefold()
    if kind == "yesno":
        return _parse_yesno(raw)
    if kind == "symbolic":
        return parse_symbolic(raw, ctx)
    if kind == "symbolic_matrix":
        return parse_symbolic_matrix(raw, ctx)
    raise AnswerError(i18n.t("chk.unknown_kind", kind=kind))


_YES = {"yes", "y", "true", "да", "d", "da", "1", "точно", "tocno", "točno"}
_NO = {"no", "n", "false", "не", "ne", "0", "неточно", "netocno", "netočno"}


def _parse_yesno(raw: Any) -> bool:
    if isinstance(raw, bool):
        return raw
    if isinstance(raw, str):
        s = raw.strip().rstrip(".!").strip().casefold()
        if s in _YES:
            return True
        if s in _NO:
            return False
    raise AnswerError(i18n.t("chk.yesno"))


def joint_types(ctx: Ctx) -> str:
    return str(ctx.opt("joint_types", "") or "").upper()


def _parse_joints(raw: Any, ctx: Ctx) -> np.ndarray:
    """A joint tuple: R entries are angles (radians inside), P entries lengths."""
    p = _parsing()
    rad = _unit(ctx) == "rad"
    v = np.asarray(_finite(p.parse_angles(_arg(raw), rad=rad)),
                   dtype=float)
    for i, jt in enumerate(joint_types(ctx)[: v.size]):
        if jt == "P" and not rad:
            v[i] = math.degrees(v[i])
    return v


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


_VECTOR_LIKE = ("vector", "angles", "joints", "quaternion", "polynomial")


def split_solutions(text: str) -> list[str]:
    """``"[35, 50, 0], [215, 130, 180]"`` or ``"[[35, 50, 0], [215, 130, 180]]"`` or
    ``"[35 50 0; 215 130 180]"`` -> one text per solution (units and expressions kept as written);
    ``[text]`` when the text is not several bracketed groups or rows."""
    body = text.strip()
    if body.startswith("[") and body.endswith("]") and _depth_zero_split(body[1:-1], ",;") and \
            all(x.strip().startswith("[") for x in _depth_zero_split(body[1:-1], ",;")):
        body = body[1:-1]                                  # [[...], [...]]
    groups = _depth_zero_split(body, ",;")
    if len(groups) > 1 and all(g.strip().startswith("[") for g in groups):
        return [g.strip() for g in groups]
    if body.startswith("[") and body.endswith("]") and ";" in body:
        rows = _depth_zero_split(body[1:-1], ";")          # MATLAB rows
        if len(rows) > 1:
            return [f"[{r.strip()}]" for r in rows]
    return [text]


def _depth_zero_split(text: str, seps: str) -> list[str]:
    out, depth, cur = [], 0, []
    for ch in text:
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        if depth == 0 and ch in seps:
            out.append("".join(cur))
            cur = []
        else:
            cur.append(ch)
    out.append("".join(cur))
    return [x for x in out if x.strip()]


def _parse_set(raw: Any, ctx: Ctx) -> list:
    if isinstance(raw, str):
        el = str(ctx.opt("element", "vector"))
        try:
            return [parse(el, raw, Ctx(ctx.part, raw))]
        except InputError as e:
            pieces = split_solutions(raw) if el in _VECTOR_LIKE and len(raw) <= MAX_TEXT else [raw]
            if len(pieces) < 2:
                raise AnswerError(i18n.t("chk.element", i=1, msg=str(e))) from None
            raw = pieces                                   # all branches in one string
    if not isinstance(raw, (list, tuple)):
        raise AnswerError(i18n.t("chk.bad_type", got=type(raw).__name__))
    if len(raw) > MAX_ELEMENTS:
        raise AnswerError(i18n.t("chk.too_many", n=len(raw), max=MAX_ELEMENTS))
    el = str(ctx.opt("element", "vector"))
    out = []
    for i, r in enumerate(raw, 1):
        try:
            out.append(parse(el, r, Ctx(ctx.part, r)))
        except InputError as e:
            raise AnswerError(i18n.t("chk.element", i=i, msg=str(e))) from None
    return out


# ---------------------------------------------------------------- comparisons

def compare(kind: str, s: Any, t: Any, ctx: Ctx) -> Verdict:
    """Compare the student's parsed value ``s`` with the key ``t`` (same kind)."""
    fn = _COMPARE.get(kind)
    if fn is None:
        return invalid(i18n.t("chk.unknown_kind", kind=kind))
    v = fn(s, t, ctx)
    soft = v.details.pop("_soft_hint", False)     # a generic hint a named mistake may replace
    if v.status in ("incorrect", "partial") and (not v.hint or soft):
        f = feedback.diagnose(kind, s, t, ctx)
        if f is not None:
            v.hint, v.code = f.message, f.code
            v.details["mistake"] = f.code
        elif not v.hint:
            v.hint = _hints(ctx)
    return v


def matches(kind: str, s: Any, t: Any, ctx: Ctx) -> bool:
    """True if ``s`` is an accepted answer for key ``t`` (no feedback computed)."""
    fn = _COMPARE.get(kind)
    try:
        return fn is not None and fn(s, t, ctx).status == "correct"
    except (ValueError, TypeError, np.linalg.LinAlgError):
        return False


def close_scalar(s: float, t: float, ctx: Ctx) -> tuple[bool, float, float]:
    atol, rtol = ctx.tol("atol", ATOL), ctx.tol("rtol", RTOL)
    thr = max(atol, rtol * abs(t))
    err = abs(s - t)
    return err <= thr * (1 + 1e-12), err, thr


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


def cmp_integer(s: int, t: int, ctx: Ctx) -> Verdict:
    ok = int(s) == int(t)
    return numeric(ok, "|Δ|", abs(int(s) - int(t)), 0)


def angle_tol(ctx: Ctx) -> float:
    """Absolute angle tolerance in radians (``angle`` in degrees; else ``atol`` in the part's unit)."""
    for name in ("deg", "angle"):
        if ctx.tol(name, -1) >= 0:
            return math.radians(ctx.tol(name, ANGLE_TOL_DEG))
    a = ctx.tol("atol", -1)
    if a >= 0:
        return a if _unit(ctx) == "rad" else math.radians(a)
    return math.radians(ANGLE_TOL_DEG)


def rot_tol(ctx: Ctx) -> float:
    """Geodesic tolerance (radians): ``rot`` or ``deg`` (degrees), default 0.25°."""
    return math.radians(ctx.tol("rot", ctx.tol("deg", ROT_TOL_DEG)))


def angle_close(s: float, t: float, ctx: Ctx) -> tuple[bool, float, float]:
    err = abs(float(_wrap(float(s) - float(t))))
    thr = angle_tol(ctx)
    return err <= thr * (1 + 1e-12), err, thr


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


def _entries(s: np.ndarray, t: np.ndarray, ctx: Ctx):
    atol, rtol = ctx.tol("atol", ATOL), ctx.tol("rtol", RTOL)
    thr = np.maximum(atol, rtol * np.abs(t))
    err = np.abs(s - t)
    return err, thr, err > thr * (1 + 1e-12)


def _entry_verdict(s: np.ndarray, t: np.ndarray, ctx: Ctx, names: list[str]) -> Verdict:
    err, thr, bad = _entries(s, t, ctx)
    ratio = err / thr
    w = int(np.argmax(ratio)) if ratio.size else 0
    e_w, t_w = float(err.flat[w]) if err.size else 0.0, float(thr.flat[w]) if thr.size else ATOL
    ok = not bool(bad.any())
    wrong = [names[i] for i in np.flatnonzero(bad.ravel())]
    v = numeric(ok, "max |Δ|", e_w, t_w, extra={"entries": wrong} if wrong else None)
    if wrong:
        shown = ", ".join(wrong[:8]) + (" …" if len(wrong) > 8 else "")
        v.message += " — " + i18n.t("chk.wrong_entries", entries=shown, n=len(wrong), total=err.size)
    return v


def cmp_vector(s: np.ndarray, t: np.ndarray, ctx: Ctx) -> Verdict:
    if joint_types(ctx):
        return cmp_joints(s, t, ctx)
    s, t = np.asarray(s, float).ravel(), np.asarray(t, float).ravel()
    if s.shape != t.shape:
        return invalid(i18n.t("chk.shape", want=str(t.size), got=str(s.size)), code="shape")
    return _entry_verdict(s, t, ctx, [str(i + 1) for i in range(t.size)])


def _matrix_names(shape) -> list[str]:
    return [f"({i + 1},{j + 1})" for i in range(shape[0]) for j in range(shape[1])]


def cmp_matrix(s: np.ndarray, t: np.ndarray, ctx: Ctx) -> Verdict:
    s, t = np.atleast_2d(np.asarray(s, float)), np.atleast_2d(np.asarray(t, float))
    if s.shape != t.shape:
        return invalid(i18n.t("chk.shape", want=_shape(t), got=_shape(s)), code="shape")
    return _entry_verdict(s, t, ctx, _matrix_names(t.shape))


def geodesic(a: np.ndarray, b: np.ndarray) -> float:
    """Angle of the rotation aᵀ·b (radians), robust near 0 and π."""
    m = np.asarray(a, float).T @ np.asarray(b, float)
    c = (np.trace(m) - 1) / 2
    w = np.array([m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]]) / 2
    return float(math.atan2(float(np.linalg.norm(w)), float(np.clip(c, -1.0, 1.0))))


def _rotation_check(s: np.ndarray, t: np.ndarray, ctx: Ctx) -> Verdict:
    """Rotation part: reflection, orthonormality, geodesic angle — in that order."""
    det = float(np.linalg.det(s))
    ortho = float(np.linalg.norm(s.T @ s - np.eye(3)))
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


def cmp_rotation(s: np.ndarray, t: np.ndarray, ctx: Ctx) -> Verdict:
    s = np.asarray(s, float)
    if s.shape != (3, 3):
        return invalid(i18n.t("chk.shape", want="3×3", got=_shape(s)), code="shape")
    return _rotation_check(s, np.asarray(t, float), ctx)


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
        st = "partial" if credit > 0 else "incorrect"
        v = Verdict(st, credit, msg, details=details, code=rv.code if not rv.ok else "T.translation",
                    hint="" if rv.code else i18n.t(which))
        v.details["_soft_hint"] = True
        return v
    return Verdict("incorrect", 0.0, msg, details=details, code=rv.code)


# ---- angle triples through the rotation they produce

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
    from robocalc.core.euler import angles_to_matrix
    return np.asarray(angles_to_matrix(np.asarray(a, float), seq, axes), float)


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
        err = min(float(np.max(np.abs(_wrap(s - r)) / tol)) for r in (t, t2))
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


def cmp_joints(s: np.ndarray, t: np.ndarray, ctx: Ctx) -> Verdict:
    """Joint tuples: revolute entries modulo 360° (absolute), ``prismatic`` indices (1-based) linear."""
    s, t = np.asarray(s, float).ravel(), np.asarray(t, float).ravel()
    if s.shape != t.shape:
        return invalid(i18n.t("chk.shape", want=str(t.size), got=str(s.size)), code="shape")
    pris = {int(i) - 1 for i in (ctx.opt("prismatic", []) or [])}
    pris |= {i for i, jt in enumerate(joint_types(ctx)) if jt == "P"}
    d = _wrap(s - t)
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
        v.hint = i18n.t("chk.not_unit_q", n=num(n))
    return v


def rodrigues(k: np.ndarray, theta: float) -> np.ndarray:
    k = np.asarray(k, float)
    n = float(np.linalg.norm(k))
    if n < 1e-12:
        return np.eye(3)
    k = k / n
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(theta) * K + (1 - math.cos(theta)) * (K @ K)


def cmp_axis_angle(s, t, ctx: Ctx) -> Verdict:
    k, th = s
    k = np.asarray(k, float)
    n = float(np.linalg.norm(k))
    if n < 1e-9 and abs(float(_wrap(th))) > angle_tol(ctx):
        return invalid(i18n.t("chk.zero_axis"), code="K.zero")
    tk, tth = t
    ang, thr = geodesic(rodrigues(tk, tth), rodrigues(k, th)), rot_tol(ctx)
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
        if geodesic(rodrigues(tk, tth), rodrigues(k, alt)) <= thr:
            v.hint = i18n.t("chk.looks_rad" if _unit(ctx) == "deg" else "chk.looks_deg")
            v.code = "unit.radians" if _unit(ctx) == "deg" else "unit.degrees"
    return v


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


def cmp_choice(s: str, t: str, ctx: Ctx) -> Verdict:
    opts = ctx.opt("choices", []) or []
    choices = [str(c).strip().casefold() for c in opts]   # list or {id: text}
    if isinstance(opts, dict) and s not in choices:
        # a choice may be written as its text in either language ("6", "бесконечно многу")
        for cid, text in opts.items():
            texts = text.values() if isinstance(text, dict) else [text]
            if any(str(x).strip().strip("()").strip().casefold() == s for x in texts):
                s = str(cid).strip().casefold()
                break
    if choices and s not in choices:
        return invalid(i18n.t("chk.not_a_choice", got=s, choices=", ".join(choices)), code="choice")
    ok = s == str(t).strip().casefold()
    return Verdict("correct" if ok else "incorrect", float(ok),
                   i18n.t("chk.choice_ok" if ok else "chk.choice_no", got=s), details=_eq_details(ok))


def _eq_details(ok: bool) -> dict[str, Any]:
    return {"metric": "equal", "error": 0 if ok else 1, "threshold": 0, "near_miss": False}


def cmp_yesno(s: bool, t: bool, ctx: Ctx) -> Verdict:
    ok = bool(s) == bool(t)
    word = i18n.t("chk.yes" if s else "chk.no")
    return Verdict("correct" if ok else "incorrect", float(ok),
                   i18n.t("chk.choice_ok" if ok else "chk.choice_no", got=word), details=_eq_details(ok))


# ---- several valid solutions

def max_matching(adj: list[list[bool]]) -> list[int]:
    """Maximum bipartite matching (augmenting paths): ``match[j]`` = student index of key j, or -1."""
    n_s = len(adj)
    n_k = len(adj[0]) if adj else 0
    match = [-1] * n_k

    def augment(i: int, seen: list[bool]) -> bool:
        for j in range(n_k):
            if adj[i][j] and not seen[j]:
                seen[j] = True
                if match[j] < 0 or augment(match[j], seen):
                    match[j] = i
                    return True
        return False

    for i in range(n_s):
        augment(i, [False] * n_k)
    return match


def cmp_solution_set(s: list, t: list, ctx: Ctx) -> Verdict:
    el = str(ctx.opt("element", "vector"))
    names_in = getattr(ctx.part, "branch_names", None)
    labels = list(names_in(i18n.get_lang()) if callable(names_in) else
                  (getattr(ctx.part, "labels", None) or ctx.opt("labels", []) or []))
    raws = ctx.raw if isinstance(ctx.raw, (list, tuple)) else \
        split_solutions(ctx.raw) if isinstance(ctx.raw, str) and len(s) > 1 else [ctx.raw]
    sub = [Ctx(ctx.part, raws[i] if len(raws) == len(s) else None) for i in range(len(s))]
    if t:
        # an element of the wrong shape is a format error, not an unmatched solution
        for i, si in enumerate(s):
            fn = _COMPARE.get(el)
            probe = fn(si, t[0], sub[i]) if fn else None
            if probe is not None and probe.status == "invalid":
                return invalid(i18n.t("chk.element", i=i + 1, msg=probe.message), code=probe.code)
    dup = [False] * len(s)
    adj = [[matches(el, si, tj, sub[i]) for tj in t] for i, si in enumerate(s)]
    if el == "angles" and convention(Ctx(ctx.part, None)) is not None:
        # every branch describes the same rotation, so a triple compared through its rotation
        # matches them all: the same triple given twice (mod 360°) is one answer, not two
        # branches, and a triple that is one branch angle by angle is matched to that branch
        # (the other one is the missing one); the rotation alone decides only for a triple that
        # is no branch angle by angle (another member of a gimbal-lock family)
        for i in range(len(s)):
            # the two triples of one rotation are ~180° apart: within 1° of each other is a repeat
            dup[i] = any(not dup[k] and np.shape(s[k]) == np.shape(s[i]) and
                         float(np.max(np.abs(_wrap(np.asarray(s[i]) - np.asarray(s[k]))))) <= math.radians(1.0)
                         for k in range(i))
            same = [adj[i][j] and cmp_joints(s[i], tj, sub[i]).ok for j, tj in enumerate(t)]
            adj[i] = [False] * len(t) if dup[i] else (same if any(same) else adj[i])
    match = max_matching(adj)
    matched = {i for i in match if i >= 0}
    n_ok = len(matched)
    verified = 0
    if ctx.verify is not None:
        free = sum(1 for j in match if j < 0)
        for i in range(len(s)):
            # a tuple equal (mod 360°) to a listed or an already verified branch is a repeat
            if i not in matched and verified < free and not any(adj[i]) and not any(
                    k in matched and np.shape(s[k]) == np.shape(s[i]) and cmp_joints(s[i], s[k], sub[i]).ok
                    for k in range(i)):
                try:
                    if ctx.verify(s[i]):
                        verified += 1
                        matched.add(i)
                except Exception:  # a student value the verifier cannot use is just not verified
                    pass
    n_ok += verified
    denom = max(len(t), len(s), 1)
    score = n_ok / denom
    if str(ctx.opt("scoring", "")).lower() == "stack":
        m, w = len(t) - n_ok, len(s) - n_ok
        score = max(1 - (m + w) / (2 * max(len(t), 1)), 0.0)
    missing_j = [j for j, i in enumerate(match) if i < 0][: max(0, len(t) - n_ok)]
    if verified:
        missing_j = missing_j[verified:]
    extra = len(s) - n_ok
    names = [labels[j] if j < len(labels) and labels[j] else f"{i18n.t('branch')} {j + 1}"
             for j in missing_j]
    status = "correct" if n_ok == len(t) and extra == 0 else ("partial" if score > 0 else "incorrect")
    msg = i18n.t("chk.set_line", ok=n_ok, n=len(t), got=len(s))
    hints = []
    if names:
        hints.append(i18n.t("chk.set_missing", names=", ".join(names)))
    repeated = [i + 1 for i in range(len(s)) if i not in matched and (dup[i] or any(adj[i]))]
    if extra > len(repeated):
        n_extra = extra - len(repeated)
        hints.append(i18n.t("chk.set_extra" if n_extra > 1 else "chk.set_extra_1", n=n_extra))
    if repeated:    # equal (mod 360°) to a branch already matched: the same solution twice
        hints.append(i18n.t("chk.set_repeated" if len(repeated) == 1 else "chk.set_repeated_n",
                            items=", ".join(map(str, repeated))))
    details = {"metric": "matched / max(n_key, n_given)", "error": 1 - score, "threshold": 0.0,
               "near_miss": False, "matched": n_ok, "expected": len(t), "given": len(s),
               "missing": names, "extra": extra}
    v = Verdict(status, 1.0 if status == "correct" else score, msg, hint="; ".join(hints),
                details=details, code="set.missing_branch" if names else ("set.extra" if extra else ""))
    if extra and el in _COMPARE:
        # name the mistake of one unmatched answer if a rule recognises it
        open_keys = [t[j] for j, i in enumerate(match) if i < 0] or list(t)
        for i in range(len(s)):
            if i not in matched and not dup[i] and not any(adj[i]):
                for tj in open_keys:
                    f = feedback.diagnose(el, s[i], tj, Ctx(ctx.part, None))
                    if f is not None:
                        v.hint += f"; {i18n.t('chk.set_item', i=i + 1)}: {f.message}"
                        break
                else:
                    continue
                break
    return v


# ---- symbolic expressions: equivalence by evaluation at seeded random points

SYM_POINTS = 12
_SPECIAL = (0.0, math.pi / 2, -math.pi / 2, math.pi)


def _canon(name: str, shorthand: bool) -> str | None:
    if not shorthand:
        return name
    from robocalc.parsing.shorthand import canonical
    c = canonical(name)
    return c if isinstance(c, str) else None


_DOMAINS: dict[int, tuple[Any, dict[str, Any]]] = {}


def _sym_domains(ctx: Ctx) -> dict[str, Any]:
    """{canonical name: [lo, hi] | "angle" | "length" ...} declared by the part (cached per part)."""
    hit = _DOMAINS.get(id(ctx.part))
    if hit is not None and hit[0] is ctx.part:
        return hit[1]
    out = _sym_domains_uncached(ctx)
    _DOMAINS[id(ctx.part)] = (ctx.part, out)
    return out


def _sym_domains_uncached(ctx: Ctx) -> dict[str, Any]:
    shorthand = bool(ctx.opt("shorthand", True))
    v = ctx.opt("variables", None)
    out: dict[str, Any] = {}
    if isinstance(v, dict):
        items = v.items()
    elif isinstance(v, (list, tuple)):
        items = ((n, None) for n in v)
    else:
        return out
    for name, dom in items:
        c = _canon(str(name), shorthand)
        if c:
            out[c] = dom
    return out


def _sym_resolver(ctx: Ctx):
    doms = _sym_domains(ctx)
    return sorted(doms) if doms else None


_KEY_NODES: dict[tuple, Any] = {}


def _sym_node(text: str, ctx: Ctx, cache: bool = False):
    p = _parsing()
    names = _sym_resolver(ctx)
    shorthand = bool(ctx.opt("shorthand", True))
    if not cache:
        return p.parse_expression(text, symbols=names, shorthand=shorthand)
    k = (text, tuple(names) if names else None, shorthand)
    node = _KEY_NODES.get(k)
    if node is None:
        if len(_KEY_NODES) > 20_000:
            _KEY_NODES.clear()
        node = _KEY_NODES[k] = p.parse_expression(text, symbols=names, shorthand=shorthand)
    return node


def parse_symbolic(raw: Any, ctx: Ctx):
    if isinstance(raw, (int, float)) and not isinstance(raw, bool):
        raw = _text(raw)
    if not isinstance(raw, str):
        raise AnswerError(i18n.t("chk.bad_type", got=type(raw).__name__))
    return _sym_node(_text(raw), ctx)


def parse_symbolic_matrix(raw: Any, ctx: Ctx) -> list[list[Any]]:
    if isinstance(raw, str):
        from robocalc.parsing.expr import parse_rows, symbol_resolver
        from robocalc.parsing.nodes import ListVal

        resolve = symbol_resolver(_sym_resolver(ctx), bool(ctx.opt("shorthand", True)))
        rows = parse_rows(_text(raw), resolve)
        if len(rows) == 1 and all(isinstance(x, ListVal) for x in rows[0]):
            rows = [x.rows[0] if len(x.rows) == 1 else sum(x.rows, []) for x in rows[0]]
        if any(isinstance(x, ListVal) for r in rows for x in r):
            raise AnswerError(i18n.t("chk.sym_matrix_form"))
        grid = rows
    elif isinstance(raw, (list, tuple)):
        rows = [r if isinstance(r, (list, tuple)) else [r] for r in raw]
        grid = [[parse_symbolic(x, ctx) for x in r] for r in rows]
    else:
        raise AnswerError(i18n.t("chk.bad_type", got=type(raw).__name__))
    if not grid or len({len(r) for r in grid}) != 1:
        raise AnswerError(i18n.t("chk.ragged"))
    return [list(r) for r in grid]


def _domain(name: str, dom: Any) -> tuple[float, float, bool]:
    """(lo, hi, is_angle) of a variable."""
    if isinstance(dom, (list, tuple)) and len(dom) == 2:
        lo, hi = float(dom[0]), float(dom[1])
        return lo, hi, False
    kind = str(dom).lower() if isinstance(dom, str) else ""
    if kind == "angle" or (not kind and re.fullmatch(r"(theta|alpha|phi|psi|beta|gamma)\d*", name)):
        return -math.pi, math.pi, True
    if kind in ("length", "mass", "positive") or (not kind and re.fullmatch(r"[lLdamr]\d*|m\d*", name)):
        return 0.2, 2.0, False
    return -2.0, 2.0, False


def _points(names: list[str], doms: dict[str, Any], n: int, seed: int, round_: int) -> dict[str, np.ndarray]:
    rng = np.random.default_rng([seed, round_])
    env = {}
    for j, name in enumerate(names):
        lo, hi, is_angle = _domain(name, doms.get(name))
        if is_angle:
            # one point per quadrant per angle (stratified), then a few special angles
            q = (np.arange(n) + j) % 4
            x = -math.pi + (q + rng.random(n)) * (math.pi / 2)
            if round_ == 0 and n > 8:
                x[-len(_SPECIAL):] = np.roll(_SPECIAL, j)
        else:
            x = lo + (hi - lo) * rng.random(n)
        env[name] = x
    return env


def _seed(ctx: Ctx) -> int:
    import zlib
    pid = f"{getattr(ctx.part, 'id', '')}:{getattr(ctx.part, 'kind', '')}"
    return zlib.crc32(pid.encode())


def _eval(node, env, n):
    p = _parsing()
    v = p.evaluate(node, env, strict=False)
    return np.broadcast_to(np.asarray(v, dtype=float), (n,))


def _sym_compare_values(pairs: list[tuple[Any, Any]], ctx: Ctx):
    """Evaluate (student, key) node pairs at shared points: per pair (ok, bad_info) or None (undecided)."""
    p = _parsing()
    names = sorted(set().union(*[p.free_symbols(a) | p.free_symbols(b) for a, b in pairs]) if pairs else set())
    doms = _sym_domains(ctx)
    rtol = ctx.tol("sym", 1e-8)
    need = int(ctx.opt("samples", SYM_POINTS))
    results = []
    for a, b in pairs:
        results.append({"ok": 0, "bad": None, "mismatch": None})
    done = [False] * len(pairs)
    for rnd in range(10):
        env = _points(names, doms, need, _seed(ctx), rnd)
        for k, (a, b) in enumerate(pairs):
            if done[k]:
                continue
            sv, tv = _eval(a, env, need), _eval(b, env, need)
            valid = np.isfinite(tv)
            bad_dom = valid & ~np.isfinite(sv)
            if bad_dom.any():
                i = int(np.flatnonzero(bad_dom)[0])
                results[k]["mismatch"] = ({nm: float(env[nm][i]) for nm in names}, float(tv[i]))
                done[k] = True
                continue
            diff = np.abs(sv - tv)
            off = valid & (diff > rtol * (1 + np.abs(tv)))
            if off.any():
                i = int(np.flatnonzero(off)[0])
                pi_off = bool(np.all(np.abs(np.abs(sv[off] - tv[off]) - math.pi) < 1e-6))
                results[k]["bad"] = ({nm: float(env[nm][i]) for nm in names}, float(sv[i]), float(tv[i]),
                                     pi_off)
                done[k] = True
                continue
            results[k]["ok"] += int(valid.sum())
            if results[k]["ok"] >= need:
                done[k] = True
        if all(done):
            break
    return results, need


def _at(point: dict[str, float]) -> str:
    return ", ".join(f"{k} = {num(v)}" for k, v in point.items()) or "—"


def _sym_verdict(r: dict, need: int, ctx: Ctx) -> Verdict:
    if r["mismatch"] is not None:
        pt, tv = r["mismatch"]
        return Verdict("incorrect", 0.0, i18n.t("chk.sym_domain", at=_at(pt), want=num(tv)),
                       code="sym.domain", details={"metric": "points", "error": 1, "threshold": 0,
                                                   "near_miss": False, "counterexample": pt})
    if r["bad"] is not None:
        pt, sv, tv, pi_off = r["bad"]
        reveal = not bool(ctx.opt("hide_key", False))
        msg = i18n.t("chk.sym_counter", at=_at(pt), got=num(sv), want=num(tv) if reveal else "…")
        v = Verdict("incorrect", 0.0, msg, details={"metric": "|Δ| at a sample point", "error": abs(sv - tv),
                                                     "threshold": ctx.tol("sym", 1e-8) * (1 + abs(tv)),
                                                     "near_miss": False, "counterexample": pt})
        if pi_off:
            v.hint, v.code = i18n.t("chk.sym_atan"), "angle.atan"
        elif abs(tv) > 1e-9 and abs(sv - math.degrees(tv)) <= 1e-6 * (1 + abs(sv)):
            v.hint, v.code = i18n.t("chk.sym_degrees"), "unit.degrees"     # 90 for pi/2 (a D-H α)
        return v
    if r["ok"] < need:
        return Verdict("undecided", 0.0, i18n.t("chk.sym_points", n=r["ok"], need=need), code="sym.points")
    return Verdict("correct", 1.0, i18n.t("chk.sym_equiv", n=need),
                   details={"metric": "points", "error": 0, "threshold": 0, "near_miss": False})


def _key_node(t: Any, ctx: Ctx):
    if isinstance(t, str):
        return _sym_node(t, Ctx(ctx.part, None), cache=True)   # keys repeat across students
    return t


def _prove(a, b, seconds: float) -> bool | None:
    """Optional sympy proof of a − b = 0 within ``seconds`` (None = could not decide)."""
    from robocalc.checker.answers import deadline
    from robocalc.errors import LimitError
    try:
        with deadline(seconds):
            import sympy
            p = _parsing()
            d = sympy.simplify(sympy.trigsimp(sympy.expand_trig(p.to_sympy(a) - p.to_sympy(b))))
            return bool(d == 0) or None
    except (LimitError, RecursionError, TypeError, ValueError, InputError):
        return None


def _symbolic(s, t, ctx):
    tn = _key_node(t, ctx)
    res, need = _sym_compare_values([(s, tn)], ctx)
    v = _sym_verdict(res[0], need, ctx)
    if v.ok and ctx.opt("prove", False):
        if _prove(s, tn, float(ctx.opt("prove_seconds", 2.0))):
            v.message = i18n.t("chk.sym_proved")
    return v


def _symbolic_matrix(s, t, ctx):
    tn = [[_key_node(x, ctx) for x in row] for row in t]
    shape_t = (len(tn), len(tn[0]) if tn else 0)
    shape_s = (len(s), len(s[0]) if s else 0)
    if shape_s != shape_t:
        return invalid(i18n.t("chk.shape", want=f"{shape_t[0]}×{shape_t[1]}", got=f"{shape_s[0]}×{shape_s[1]}"),
                       code="shape")
    pairs = [(s[i][j], tn[i][j]) for i in range(shape_t[0]) for j in range(shape_t[1])]
    res, need = _sym_compare_values(pairs, ctx)
    verdicts = [_sym_verdict(r, need, ctx) for r in res]
    names = _matrix_names(shape_t)
    wrong = [names[k] for k, v in enumerate(verdicts) if v.status == "incorrect"]
    undecided = [names[k] for k, v in enumerate(verdicts) if v.status == "undecided"]
    details = {"metric": "entries", "error": len(wrong), "threshold": 0, "near_miss": False,
               "entries": wrong}
    if wrong:
        first = next(v for v in verdicts if v.status == "incorrect")
        msg = i18n.t("chk.wrong_entries", entries=", ".join(wrong[:8]), n=len(wrong), total=len(pairs))
        msg += f" — {names[[v.status for v in verdicts].index('incorrect')]}: {first.message}"
        details["counterexample"] = first.details.get("counterexample")
        return Verdict("incorrect", 0.0, msg, hint=first.hint, code=first.code or "sym.entries", details=details)
    if undecided:
        return Verdict("undecided", 0.0, i18n.t("chk.sym_points", n=0, need=need) + f" ({', '.join(undecided)})",
                       code="sym.points", details=details)
    return Verdict("correct", 1.0, i18n.t("chk.sym_matrix_equiv", k=len(pairs), n=need), details=details)


_COMPARE: dict[str, Callable[[Any, Any, Ctx], Verdict]] = {
    "scalar": cmp_scalar,
    "integer": cmp_integer,
    "angle": cmp_angle,
    "vector": cmp_vector,
    "matrix": cmp_matrix,
    "rotation": cmp_rotation,
    "transform": cmp_transform,
    "angles": cmp_angles,
    "joints": cmp_joints,
    "quaternion": cmp_quaternion,
    "axis_angle": cmp_axis_angle,
    "solution_set": cmp_solution_set,
    "polynomial": cmp_polynomial,
    "choice": cmp_choice,
    "yesno": cmp_yesno,
    "symbolic": _symbolic,
    "symbolic_matrix": _symbolic_matrix,
}

KINDS = tuple(_COMPARE)


def grade_value(kind: str, raw: Any, key: Any, ctx: Ctx) -> Verdict:
    """Parse ``raw`` as ``kind`` and compare it with ``key``; unreadable input → ``invalid``."""
    from robocalc.errors import LimitError

    try:
        s = parse(kind, raw, ctx)
    except LimitError as e:
        return invalid(i18n.t("chk.limit", msg=str(e)), code="limit")
    except InputError as e:
        return invalid(str(e), hint=i18n.t("chk.fix_format"), code="invalid")
    except RecursionError:
        return invalid(i18n.t("chk.too_deep"), code="limit")
    except (ValueError, TypeError, OverflowError) as e:
        return invalid(f"{type(e).__name__}: {e}", hint=i18n.t("chk.fix_format"), code="invalid")
    return compare(kind, s, key, ctx)


i18n.register({
    "chk.bad_type": {"en": "cannot read a {got} here", "mk": "не може да се прочита {got} овде"},
    "chk.not_finite": {"en": "not a finite number (NaN or ∞)", "mk": "не е конечен број (NaN или ∞)"},
    "chk.too_long": {"en": "answer too long ({n} characters, at most {max})",
                     "mk": "предолг одговор ({n} знаци, најмногу {max})"},
    "chk.too_deep": {"en": "input nested too deeply", "mk": "влезот е премногу вгнезден"},
    "chk.too_many": {"en": "too many entries ({n}, at most {max})", "mk": "премногу елементи ({n}, најмногу {max})"},
    "chk.not_integer": {"en": "{v} is not an integer", "mk": "{v} не е цел број"},
    "chk.yesno": {"en": "answer yes or no (да / не)", "mk": "одговорете да или не (yes / no)"},
    "chk.axis_angle_form": {"en": "write the axis and the angle: { axis = \"[0,0,1]\", angle = \"90deg\" } or \"[0,0,1], 90deg\"",
                            "mk": "напишете оска и агол: { axis = \"[0,0,1]\", angle = \"90deg\" } или \"[0,0,1], 90deg\""},
    "chk.element": {"en": "solution {i}: {msg}", "mk": "решение {i}: {msg}"},
    "chk.unknown_kind": {"en": "unknown answer kind {kind!r}", "mk": "непознат вид одговор {kind!r}"},
    "chk.rounded": {"en": "(correctly rounded to {d} decimals)", "mk": "(точно заокружено на {d} децимали)"},
    "chk.rounded_angles": {"en": "(each angle correctly rounded)", "mk": "(секој агол точно заокружен)"},
    "chk.more_digits": {"en": "rounded too coarsely: give more decimals", "mk": "премногу грубо заокружено: дајте повеќе децимали"},
    "chk.more_sig": {"en": "give at least {n} significant figures", "mk": "дајте најмалку {n} значајни цифри"},
    "chk.looks_rad": {"en": "this looks like radians: a bare number is read as degrees here (write e.g. 0.5236rad)",
                      "mk": "ова личи на радијани: број без единица овде се чита во степени (напишете на пр. 0.5236rad)"},
    "chk.looks_deg": {"en": "this looks like degrees: a bare number is read as radians here (write e.g. 30deg)",
                      "mk": "ова личи на степени: број без единица овде се чита во радијани (напишете на пр. 30deg)"},
    "chk.wrong_entries": {"en": "wrong: {entries} ({n} of {total})", "mk": "погрешни: {entries} ({n} од {total})"},
    "chk.shape": {"en": "wrong shape: expected {want}, got {got}", "mk": "погрешна димензија: се очекува {want}, дадено {got}"},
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
    "chk.only_rotation_wrong": {"en": "the position is right; the rotation part is not",
                                "mk": "позицијата е точна; ротацискиот дел не е"},
    "chk.only_translation_wrong": {"en": "the rotation is right; the position (last column) is not",
                                   "mk": "ротацијата е точна; позицијата (последната колона) не е"},
    "chk.zero_quaternion": {"en": "the zero quaternion is not a rotation", "mk": "нултиот кватернион не е ротација"},
    "chk.not_unit_q": {"en": "not a unit quaternion (|q| = {n}); compared after normalising",
                       "mk": "не е единичен кватернион (|q| = {n}); споредено по нормирање"},
    "chk.zero_axis": {"en": "the axis is the zero vector", "mk": "оската е нулти вектор"},
    "chk.not_unit_k": {"en": "the axis is not a unit vector (|k| = {n}); compared after normalising",
                       "mk": "оската не е единичен вектор (|k| = {n}); споредено по нормирање"},
    "chk.poly_len": {"en": "expected {want} coefficients, got {got}", "mk": "се очекуваат {want} коефициенти, дадени {got}"},
    "chk.not_a_choice": {"en": "{got!r} is not one of: {choices}", "mk": "{got!r} не е една од: {choices}"},
    "chk.choice_ok": {"en": "{got}: right", "mk": "{got}: точно"},
    "chk.choice_no": {"en": "{got}: not right", "mk": "{got}: не е точно"},
    "chk.yes": {"en": "yes", "mk": "да"},
    "chk.no": {"en": "no", "mk": "не"},
    "chk.set_line": {"en": "{ok} of {n} solutions matched ({got} given)",
                     "mk": "{ok} од {n} решенија се совпаѓаат (дадени {got})"},
    "chk.set_missing": {"en": "missing: {names}", "mk": "недостасува: {names}"},
    "chk.set_extra": {"en": "{n} given solutions match no branch", "mk": "{n} дадени решенија не одговараат на ниедна гранка"},
    "chk.set_extra_1": {"en": "{n} given solution matches no branch", "mk": "{n} дадено решение не одговара на ниедна гранка"},
    "chk.set_repeated": {"en": "solution {items} repeats a branch already given", "mk": "решението {items} повторува веќе дадена гранка"},
    "chk.set_repeated_n": {"en": "solutions {items} repeat branches already given",
                           "mk": "решенијата {items} повторуваат веќе дадени гранки"},
    "chk.set_item": {"en": "solution {i}", "mk": "решение {i}"},
    "chk.sym_matrix_form": {"en": "a matrix of expressions: [c1 -s1; s1 c1] or an array of rows of strings",
                            "mk": "матрица од изрази: [c1 -s1; s1 c1] или низа редици од текстови"},
    "chk.ragged": {"en": "rows of different lengths", "mk": "редици со различна должина"},
    "chk.sym_domain": {"en": "undefined at {at}, where the expected value is {want}",
                       "mk": "недефинирано во {at}, каде очекуваната вредност е {want}"},
    "chk.sym_counter": {"en": "not equivalent: at {at}: yours = {got}, expected {want}",
                        "mk": "не е еквивалентно: во {at}: вашиот = {got}, очекувано {want}"},
    "chk.sym_atan": {"en": "off by π where the angle is in another quadrant: use atan2",
                     "mk": "разлика π во друг квадрант: користете atan2"},
    "chk.sym_degrees": {"en": "this looks like degrees: a bare number is radians here (write pi/2 or 90deg)",
                        "mk": "ова личи на степени: број без единица овде е во радијани (напишете pi/2 или 90deg)"},
    "chk.sym_points": {"en": "undecided: only {n} of {need} sample points are valid",
                       "mk": "неодлучено: само {n} од {need} точки се валидни"},
    "chk.sym_equiv": {"en": "equivalent (numerically, {n} points)", "mk": "еквивалентно (нумерички, {n} точки)"},
    "chk.sym_matrix_equiv": {"en": "all {k} entries equivalent (numerically, {n} points)",
                             "mk": "сите {k} елементи се еквивалентни (нумерички, {n} точки)"},
    "chk.sym_proved": {"en": "equivalent (proved)", "mk": "еквивалентно (докажано)"},
    "chk.limit": {"en": "input beyond a safety bound: {msg}", "mk": "влезот ја надминува безбедносната граница: {msg}"},
    "chk.fix_format": {"en": "fix the format of this answer and check again",
                       "mk": "поправете го форматот на одговорот и проверете повторно"},
})


# ---------------------------------------------------------------- key values as answers

# The key is written to 12 significant digits: numpy's trigonometric kernels differ in the last
# bits from one CPU to another, so 15 digits would not be reproducible; 12 is far below any
# tolerance a part is graded with (1e-3 typical).
KEY_DIGITS = 12


def _g(x: float) -> str:
    """``KEY_DIGITS`` significant digits (5, not 5.000000000000001); noise (|x| < 1e-13) is 0."""
    x = float(x)
    if abs(x) < 1e-13:
        return "0"
    s = f"{x:.{KEY_DIGITS}g}"
    return "0" if s == "-0" else s


def _gdeg(x_rad: float) -> str:
    """Degrees to ``KEY_DIGITS`` significant digits: 30, not 30.000000000000004."""
    d = math.degrees(float(x_rad))
    s = f"{d:.{KEY_DIGITS}g}"
    return "0" if s in ("-0", "0") or abs(d) < 1e-11 else s


def _vec_text(v) -> str:
    return "[" + ", ".join(_g(x) for x in np.asarray(v, float).ravel()) + "]"


def key_to_raw(kind: str, value: Any, part: Any) -> Any:
    """A key value written as an answer (calculator syntax, ``KEY_DIGITS`` significant digits) — ``robocalc key``."""
    ctx = Ctx(part, None)
    rad = _unit(ctx) == "rad"
    ang = _g if rad else _gdeg
    if kind == "scalar":
        return _g(value)
    if kind == "integer":
        return int(value)
    if kind == "angle":
        return ang(value)
    if kind in ("angles", "joints"):
        return "[" + ", ".join(ang(x) for x in np.asarray(value, float).ravel()) + "]"
    if kind == "vector" and joint_types(ctx):
        jt = joint_types(ctx)
        vals = np.asarray(value, float).ravel()
        return "[" + ", ".join(_g(x) if i < len(jt) and jt[i] == "P" else ang(x)
                               for i, x in enumerate(vals)) + "]"
    if kind in ("vector", "polynomial", "quaternion"):
        return _vec_text(value)
    if kind in ("matrix", "rotation", "transform"):
        m = np.atleast_2d(np.asarray(value, float))
        return "[" + ", ".join(_vec_text(r) for r in m) + "]"
    if kind == "axis_angle":
        k, th = value
        return {"axis": _vec_text(k), "angle": ang(th)}
    if kind == "solution_set":
        el = str(ctx.opt("element", "vector"))
        return [key_to_raw(el, v, part) for v in value]
    if kind == "choice":
        return str(value)
    if kind == "yesno":
        return "yes" if value else "no"
    if kind == "symbolic":
        return str(value)
    if kind == "symbolic_matrix":
        return [[str(x) for x in row] for row in value]
    raise AnswerError(i18n.t("chk.unknown_kind", kind=kind))
