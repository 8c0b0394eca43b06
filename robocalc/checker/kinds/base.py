"""What every answer kind shares: the grading context, reading raw answers, tolerances, the
:class:`Kind` record a family module declares, and the :class:`Finding` a feedback rule returns.

Tolerances (a part's ``tolerance`` table):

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
from robocalc.checker.verdict import Verdict, numeric
from robocalc.core.solutions import wrap_angle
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
    excluded: Callable[[Any], bool] | None = None      # FK reaches it, but the part's `excluded` rules it out
    given: Any = None      # the exercise's given data {name: value}, or a callable giving it

    def get_alternatives(self) -> dict[str, Any]:
        """The bank's typical wrong values, computed only when a wrong answer needs naming."""
        if callable(self.alternatives):
            self.alternatives = self.alternatives() or {}
        return self.alternatives or {}

    def get_given(self) -> dict[str, Any]:
        """The exercise's given values, computed only when partial credit asks (copying them
        earns nothing, issue 8 item 5)."""
        if callable(self.given):
            self.given = self.given() or {}
        return self.given or {}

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


# ---------------------------------------------------------------- a kind and its feedback rules

@dataclass(frozen=True)
class Finding:
    """A named typical mistake (``code``) and the sentence that tells the student."""

    code: str
    message: str


def rule(*codes: str):
    """Mark ``func(s, t, same, ctx) -> Finding | None`` as a feedback rule naming ``codes``.

    ``same(candidate, as_kind=None)`` is True when the student's value matches ``candidate`` as
    this kind (or as ``as_kind``); a rule builds a typical wrong variant of the key and asks."""
    def deco(func):
        func.codes = tuple(codes)
        return func
    return deco


@dataclass(frozen=True)
class Kind:
    """One answer kind, declared by its family module (``robocalc/checker/kinds/<family>.py``).

    ``parse(raw, ctx)``: a student's raw answer (text, TOML number/array/table) → the key's shape;
    ``compare(s, t, ctx) -> Verdict``; ``literal(value, options)``: a key written in an exercise
    file (``key = { value = ... }``); ``to_raw(value, ctx)``: a key value written as an answer
    (``robocalc key``); ``rules``: feedback rules (:func:`rule`), tried in order on a wrong
    answer; ``how_to_write(part) -> str``: one line for the student in the current language
    (``exercise show``/``template``); ``title``: {en, mk} name for people; ``doc``: the
    docs/exercise-format.md table row (key value, options, student writes); ``element``: may be a
    solution set's element; ``validate(part) -> [problem]``: the bank's check of the options."""

    name: str
    parse: Callable[[Any, Ctx], Any]
    compare: Callable[[Any, Any, Ctx], Verdict]
    literal: Callable[[Any, dict], Any]
    to_raw: Callable[[Any, Ctx], Any]
    how_to_write: Callable[[Any], str]
    title: dict[str, str]
    doc: tuple[str, str, str]
    rules: tuple[Callable[..., Finding | None], ...] = ()
    element: bool = True
    validate: Callable[[Any], list[str]] | None = None
    vector_like: bool = False            # several may share one string: "[35, 50, 0], [215, 130, 180]"


def fixed_text(key: str) -> Callable[[Any], str]:
    """``how_to_write`` that is one catalogue text whatever the part's options."""
    return lambda part: i18n.t(key)


# ---------------------------------------------------------------- reading raw answers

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


def joint_types(ctx: Ctx) -> str:
    """The part's ``joint_types`` ("RRPRRR"): P entries of a joint tuple are lengths."""
    return str(ctx.opt("joint_types", "") or "").upper()


# ---------------------------------------------------------------- tolerances and metrics

def close_scalar(s: float, t: float, ctx: Ctx) -> tuple[bool, float, float]:
    atol, rtol = ctx.tol("atol", ATOL), ctx.tol("rtol", RTOL)
    thr = max(atol, rtol * abs(t))
    err = abs(s - t)
    return err <= thr * (1 + 1e-12), err, thr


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
    err = abs(wrap_angle(float(s) - float(t)))
    thr = angle_tol(ctx)
    return err <= thr * (1 + 1e-12), err, thr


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


def _matrix_names(shape) -> list[str]:
    return [f"({i + 1},{j + 1})" for i in range(shape[0]) for j in range(shape[1])]


def geodesic(a: np.ndarray, b: np.ndarray) -> float:
    """Angle of the rotation aᵀ·b (radians), robust near 0 and π (2.60)–(2.61)."""
    from robocalc.core.axis_angle import angle_from_trace

    return angle_from_trace(np.asarray(a, float).T @ np.asarray(b, float))


def _eq_details(ok: bool) -> dict[str, Any]:
    return {"metric": "equal", "error": 0 if ok else 1, "threshold": 0, "near_miss": False}


def ok(compare: Callable[[Any, Any, Ctx], Verdict], s: Any, t: Any, ctx: Ctx) -> bool:
    """True if ``compare`` grades ``s`` correct against ``t`` (a malformed value is just not)."""
    try:
        return compare(s, t, ctx).status == "correct"
    except (ValueError, TypeError, np.linalg.LinAlgError):
        return False


def plain(ctx: Ctx) -> Ctx:
    """The context without the bank's alternatives and verifier (for a rule's own probes)."""
    return Ctx(ctx.part, ctx.raw)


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


i18n.register({
    "chk.bad_type": {"en": "cannot read a {got} here", "mk": "не може да се прочита {got} овде"},
    "chk.not_finite": {"en": "not a finite number (NaN or ∞)", "mk": "не е конечен број (NaN или ∞)"},
    "chk.too_long": {"en": "answer too long ({n} characters, at most {max})",
                     "mk": "предолг одговор ({n} знаци, најмногу {max})"},
    "chk.too_deep": {"en": "input nested too deeply", "mk": "влезот е премногу вгнезден"},
    "chk.too_many": {"en": "too many entries ({n}, at most {max})", "mk": "премногу елементи ({n}, најмногу {max})"},
    "chk.unknown_kind": {"en": "unknown answer kind {kind!r}", "mk": "непознат вид одговор {kind!r}"},
    "chk.rounded": {"en": "(correctly rounded to {d} decimals)", "mk": "(точно заокружено на {d} децимали)"},
    "chk.wrong_entries": {"en": "wrong: {entries} ({n} of {total})", "mk": "погрешни: {entries} ({n} од {total})"},
    "chk.shape": {"en": "wrong shape: expected {want}, got {got}", "mk": "погрешна димензија: се очекува {want}, дадено {got}"},
    "chk.looks_rad": {"en": "this looks like radians: a bare number is read as degrees here (write e.g. 0.5236rad)",
                      "mk": "ова личи на радијани: број без единица овде се чита во степени (напишете на пр. 0.5236rad)"},
    "chk.looks_deg": {"en": "this looks like degrees: a bare number is read as radians here (write e.g. 30deg)",
                      "mk": "ова личи на степени: број без единица овде се чита во радијани (напишете на пр. 30deg)"},
    "chk.limit": {"en": "input beyond a safety bound: {msg}", "mk": "влезот ја надминува безбедносната граница: {msg}"},
    "chk.fix_format": {"en": "fix the format of this answer and check again",
                       "mk": "поправете го форматот на одговорот и проверете повторно"},
    "fb.sign_value": {"en": "the sign is wrong", "mk": "знакот е погрешен"},
    "fb.deg_for_rad": {"en": "degrees given where radians were meant (off by a factor 180/π)",
                       "mk": "дадени се степени наместо радијани (фактор 180/π)"},
    "fb.rad_for_deg": {"en": "radians given where degrees were meant (off by a factor π/180)",
                       "mk": "дадени се радијани наместо степени (фактор π/180)"},
})
