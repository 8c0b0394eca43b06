"""Grade one submission against the bank: a verdict per part, points, totals.

Error carried forward: a part with ``ecf = "a"`` that does not match the key is compared with
the key recomputed from the student's own answer to part a (``compute_part_key``); a match earns
``ecf_credit`` (default 1) and says "consistent with your (a)".
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from robocalc import i18n
from robocalc.checker import kinds
from robocalc.checker.compare import compare
from robocalc.checker.kinds.base import ATOL, RTOL, geodesic, rot_tol
from robocalc.checker.answers import BadValue, Submission, deadline, raw_text
from robocalc.checker.verdict import Verdict, invalid, missing
from robocalc.errors import InputError, LimitError, RobocalcError


@dataclass
class PartResult:
    exercise: str
    part: str
    kind: str
    verdict: Verdict
    points: float = 1.0
    answer: str | None = None

    @property
    def column(self) -> str:
        return f"{self.exercise}.{self.part}"

    def to_dict(self) -> dict[str, Any]:
        d = {"exercise": self.exercise, "part": self.part, "kind": self.kind, "points": self.points}
        if self.answer is not None:
            d["answer"] = self.answer
        d.update(self.verdict.to_dict())
        return d


@dataclass
class SubmissionResult:
    path: str
    student_id: str
    student_name: str = ""
    parts: list[PartResult] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    error: str | None = None

    @property
    def score(self) -> float:
        return sum(p.points * p.verdict.score for p in self.parts)

    @property
    def max_score(self) -> float:
        return sum(p.points for p in self.parts)

    @property
    def status(self) -> str:
        if self.error:
            return "invalid"
        if self.parts and all(p.verdict.ok for p in self.parts):
            return "correct"
        return "partial" if self.score > 0 else "incorrect"

    @property
    def all_correct(self) -> bool:
        return self.status == "correct"

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {"student": self.student_id, "name": self.student_name, "file": self.path,
                             "status": self.status, "score": round(self.score, 6),
                             "max": round(self.max_score, 6)}
        if self.error:
            d["error"] = self.error
        d["warnings"] = list(self.warnings)
        d["parts"] = [p.to_dict() for p in self.parts]
        return d


def _lang_text(v: Any) -> str:
    if isinstance(v, dict):
        return str(v.get(i18n.get_lang()) or v.get("en") or "")
    return str(v or "")


_NAMED: dict[tuple, dict[str, Any]] = {}     # (what, exercise, part) -> values; keys repeat across students


def _named(bank_mod, fn_name: str, option: str, ex, part) -> dict[str, Any]:
    fn = getattr(bank_mod, fn_name, None)
    if fn is None or not part.options.get(option):
        return {}
    k = (fn_name, ex.id, part.id, id(ex))
    if k not in _NAMED:
        try:
            _NAMED[k] = fn(ex, part)
        except LimitError:
            # cut by one answer's time bound: not cached, or the named mistakes would depend on
            # which student came first in this process (a gradebook differing with --jobs)
            return {}
        except (RobocalcError, ValueError, TypeError, KeyError, ArithmeticError):
            _NAMED[k] = {}
    return _NAMED[k]


def _alternatives(bank_mod, ex, part) -> dict[str, Any]:
    return _named(bank_mod, "compute_alternatives", "alternatives", ex, part)


def _accepted(bank_mod, ex, part) -> dict[str, Any]:
    return _named(bank_mod, "compute_accepted", "accept_any_of", ex, part)


def grade_exercise(ex, answers: dict[str, Any], bank, *, time_limit: float = 2.0) -> list[PartResult]:
    """Verdicts of every part of one exercise (``answers``: part id -> raw value)."""
    from robocalc.checker import bank as bank_mod

    try:
        key = bank.key(ex.id)
        key_error = None
    except (RobocalcError, ValueError, TypeError, KeyError, ArithmeticError) as e:
        key, key_error = {}, str(e)
    parsed: dict[str, Any] = {}
    status: dict[str, str] = {}
    out: list[PartResult] = []
    for part in ex.parts:
        raw = answers.get(part.id)
        points = float(getattr(part, "points", 1.0) or 1.0)
        if raw is None or (isinstance(raw, (str, list, dict)) and not (raw.strip() if isinstance(raw, str) else raw)):
            v = missing()
            raw = None
        elif isinstance(raw, BadValue):
            v = invalid(raw.reason, hint=i18n.t("chk.fix_format"), code="invalid")
        elif key_error is not None or part.id not in key:
            v = Verdict("undecided", 0.0, i18n.t("grd.no_key", msg=key_error or part.id), code="key")
        else:
            v, val = _grade_part(ex, part, raw, key[part.id], parsed, status, bank_mod, time_limit)
            if val is not None:
                parsed[part.id] = val
        status[part.id] = v.status
        out.append(PartResult(ex.id, part.id, part.kind, v, points,
                              None if raw is None else raw_text(raw)))
    return out


def _fk_verifier(bank_mod, ex, part, key):
    """``verify = "fk"`` on a solution set of joint tuples: a tuple whose forward kinematics
    reaches what the key's first branch reaches (the pose, or the position when the key's
    branches differ in orientation) counts as a solution even if it is not listed (D3)."""
    if str(part.options.get("verify", "")).lower() != "fk":
        return None
    return _fk_reaches(bank_mod, ex, part, key)


def _fk_reaches(bank_mod, ex, part, key):
    """The test "its forward kinematics reaches what the key's branches reach" (None if the part
    has no robot); with ``excluded`` (the reason the key leaves some solutions out, e.g. d3 ≥ 0)
    it names an unlisted tuple as valid but excluded (issue 8 item 9)."""
    if not key:
        return None
    from robocalc.checker import ops
    from robocalc.checker.values import Computed

    try:
        ref = part.options.get("robot") or (part.key_spec.get("args") or {}).get("robot")
        robot = bank_mod._resolve_ref(ref, ex, None, {}, ())

        def fk(q):
            return np.asarray(ops.call("robot.fk", {"robot": robot, "q": Computed(np.asarray(q, float))}))

        Ts = [fk(q) for q in key]
        pose = all(np.allclose(T[:3, :3], Ts[0][:3, :3], atol=1e-6) for T in Ts)
    except (RobocalcError, ValueError, TypeError, KeyError, AttributeError, ArithmeticError):
        return None
    ctx = kinds.Ctx(part, None)
    pos_tol = max(ctx.tol("atol", ATOL), ctx.tol("rtol", RTOL) * float(np.linalg.norm(Ts[0][:3, 3])))

    def verify(q) -> bool:
        T = fk(q)
        if float(np.linalg.norm(T[:3, 3] - Ts[0][:3, 3])) > pos_tol:
            return False
        return not pose or geodesic(Ts[0][:3, :3], T[:3, :3]) <= rot_tol(ctx)

    return verify


_REACHES: dict[tuple, Any] = {}     # (exercise, part) -> the FK test of `excluded`; keys repeat across students


def _excluded_check(bank_mod, ex, part, key):
    """The FK test naming valid solutions a part ``excluded`` (built once, on first use)."""
    k = (ex.id, part.id, id(ex))

    def check(q) -> bool:
        if k not in _REACHES:
            _REACHES[k] = (ex, _fk_reaches(bank_mod, ex, part, key))
        fn = _REACHES[k][1]
        return fn is not None and fn(q)
    return check


def _grade_part(ex, part, raw, key, parsed, status, bank_mod, time_limit):
    ctx = kinds.Ctx(part, raw, lambda: _alternatives(bank_mod, ex, part), given=lambda: _given(bank_mod, ex))
    if part.kind == "solution_set":
        ctx.verify = _fk_verifier(bank_mod, ex, part, key)
        if part.options.get("excluded"):
            ctx.excluded = ctx.verify or _excluded_check(bank_mod, ex, part, key)
    try:
        with deadline(time_limit):
            val = kinds.parse(part.kind, raw, ctx)
    except LimitError as e:
        return invalid(i18n.t("chk.limit", msg=str(e)), code="limit"), None
    except InputError as e:
        return invalid(str(e), hint=i18n.t("chk.fix_format"), code="invalid"), None
    except RecursionError:
        return invalid(i18n.t("chk.too_deep"), code="limit"), None
    except (ValueError, TypeError, OverflowError, ArithmeticError) as e:
        return invalid(f"{type(e).__name__}: {e}", hint=i18n.t("chk.fix_format")), None
    try:
        with deadline(time_limit):
            v = compare(part.kind, val, key, ctx)
            if v.status != "correct":
                v = _accepted_reading(ex, part, val, ctx, bank_mod) or v
            if v.status != "correct" and part.ecf:
                v = _ecf(ex, part, val, ctx, parsed, status, bank_mod) or v
            _apply_alternative_meta(part, v)
    except LimitError as e:
        v = Verdict("undecided", 0.0, i18n.t("chk.limit", msg=str(e)), code="limit")
    except (ValueError, TypeError, ArithmeticError, RobocalcError) as e:
        v = Verdict("undecided", 0.0, f"{type(e).__name__}: {e}", code="error")
    return v, val


def _accepted_reading(ex, part, val, ctx, bank_mod) -> Verdict | None:
    for name, alt in _accepted(bank_mod, ex, part).items():
        v = compare(part.kind, val, alt, ctx)
        if v.ok:
            # the reading in the user's language when the bank gives label = {en, mk}
            label = _lang_text(((part.options.get("accept_any_of") or {}).get(name) or {}).get("label")) or name
            v.message += " " + i18n.t("grd.accepted", name=label)
            v.code = "accepted"
            return v
    return None


def _ecf(ex, part, val, ctx, parsed, status, bank_mod) -> Verdict | None:
    src = part.ecf
    if src not in parsed or status.get(src) == "correct":
        return None
    try:
        alt_key = bank_mod.compute_part_key(ex, part, overrides={src: parsed[src]})
    except (RobocalcError, ValueError, TypeError, KeyError, ArithmeticError):
        return None
    v = compare(part.kind, val, alt_key, kinds.Ctx(part, ctx.raw, given=ctx.given))
    if not v.ok:
        return None
    credit = float(part.options.get("ecf_credit", 1.0))
    v.status = "correct" if credit >= 1 else ("partial" if credit > 0 else "incorrect")
    v.score = credit
    v.message += " " + i18n.t("grd.ecf", src=src)
    v.code = "ecf"
    v.details["ecf"] = src
    return v


def _given(bank_mod, ex) -> dict[str, Any]:
    """{name: value} of the exercise's given data (a derived value computed; one that cannot be
    computed left out): a part of an answer equal to it earns no partial credit (issue 8 item 5)."""
    from robocalc.checker.values import Computed

    k = ("given", ex.id, "", id(ex))
    if k not in _NAMED:
        out: dict[str, Any] = {}
        for name in ex.given:
            try:
                v = bank_mod._resolve_ref("$" + name, ex, None, None, ())
            except LimitError:
                return {}
            except (RobocalcError, ValueError, TypeError, KeyError, ArithmeticError):
                continue
            out[name] = v.value if isinstance(v, Computed) else v
        _NAMED[k] = out
    return _NAMED[k]


def _apply_alternative_meta(part, v: Verdict) -> None:
    """A bank-declared typical mistake carries its own message and credit (default 0), which
    replaces any generic partial credit (e.g. half a transform)."""
    if not v.code.startswith("alt.") or v.status == "correct":
        return
    from robocalc.checker.feedback import _slug

    for name, spec in (part.options.get("alternatives") or {}).items():
        if f"alt.{_slug(name)}" == v.code and isinstance(spec, dict):
            msg = _lang_text(spec.get("message"))
            if msg:
                v.hint = msg
            credit = min(max(float(spec.get("credit", 0) or 0), 0.0), 1.0)
            v.score = credit if credit < 1 else 0.0
            v.status = "partial" if 0 < credit < 1 else "incorrect"
            return


def grade_submission(sub: Submission, bank, *, exercise: str | None = None,
                     answered_only: bool = False, time_limit: float = 2.0) -> SubmissionResult:
    """Grade ``sub``; every auto-gradable exercise unless ``exercise`` (an id) or ``answered_only``."""
    res = SubmissionResult(sub.path, sub.student_id, sub.student_name, warnings=list(sub.warnings),
                           error=sub.error)
    if sub.error:
        return res
    if exercise is not None:
        ids = [bank.resolve(exercise)]
    elif answered_only:
        ids = [e for e in bank if e in sub.answers]
    else:
        ids = list(bank)
    for eid in ids:
        ex = bank[eid]
        if not ex.auto_gradable:
            if exercise is not None or (eid in sub.answers and answered_only):
                res.warnings.append(i18n.t("grd.not_gradable", eid=eid, reason=ex.text("reasons", i18n.get_lang())))
            continue
        res.parts.extend(grade_exercise(ex, sub.answers.get(eid, {}), bank, time_limit=time_limit))
    return res


def columns(bank) -> list[str]:
    """Gradebook columns ``exercise.part`` of every auto-gradable part, in book order."""
    return [f"{eid}.{p.id}" for eid in bank if bank[eid].auto_gradable for p in bank[eid].parts]


i18n.register({
    "grd.no_key": {"en": "the key of this part is unavailable ({msg})", "mk": "клучот за овој дел не е достапен ({msg})"},
    "grd.accepted": {"en": "(accepted reading: {name})", "mk": "(прифатено толкување: {name})"},
    "grd.ecf": {"en": "— consistent with your ({src})", "mk": "— во согласност со вашиот одговор ({src})"},
    "grd.not_gradable": {"en": "{eid} is not graded automatically: {reason}",
                         "mk": "{eid} не се оценува автоматски: {reason}"},
})
