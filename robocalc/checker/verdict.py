"""The verdict of one graded part: status, score, a one-line explanation, a hint, details.

Statuses: ``correct | partial | incorrect | invalid | missing | undecided``.
``invalid`` = the answer could not be read (fix the format); ``undecided`` = the checker could
not decide (never counted as wrong by the student-side ``check``; scores 0 in a gradebook).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from robocalc import i18n

STATUSES = ("correct", "partial", "incorrect", "invalid", "missing", "undecided")


@dataclass
class Verdict:
    status: str
    score: float
    message: str = ""
    hint: str = ""
    details: dict[str, Any] = field(default_factory=dict)
    code: str = ""          # stable answer note for item analysis, e.g. "R.transposed"

    def __post_init__(self) -> None:
        if self.status not in STATUSES:
            raise ValueError(f"unknown verdict status {self.status!r}")
        self.score = float(min(1.0, max(0.0, self.score)))

    @property
    def ok(self) -> bool:
        return self.status == "correct"

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {"status": self.status, "score": round(self.score, 6),
                             "message": self.message}
        if self.hint:
            d["hint"] = self.hint
        if self.code:
            d["code"] = self.code
        if self.details:
            d["details"] = _plain(self.details)
        return d


def _plain(v: Any) -> Any:
    if isinstance(v, dict):
        return {str(k): _plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    if isinstance(v, bool) or v is None or isinstance(v, str):
        return v
    if isinstance(v, int):
        return v
    try:
        f = float(v)
    except (TypeError, ValueError):
        return str(v)
    if math.isnan(f) or math.isinf(f):
        return None
    return float(f"{f:.6g}")


def num(x: float) -> str:
    """A metric value for a message: ``3.2e-3``, ``0.35``, ``12.5``."""
    x = float(x)
    if x == 0:
        return "0"
    if math.isinf(x) or math.isnan(x):
        return "∞" if x > 0 else str(x)
    if 1e-2 <= abs(x) < 1e4:
        return f"{x:.3g}"
    m, e = f"{x:.1e}".split("e")
    return f"{m}e{int(e)}"


def deg(x_rad: float) -> str:
    return num(math.degrees(x_rad)) + "°"


def compare_line(metric: str, error: str, threshold: str, ok: bool) -> str:
    return f"{metric} = {error} {'≤' if ok else '>'} {threshold}"


def numeric(ok: bool, metric: str, error: float, threshold: float, *, fmt=num,
            extra: dict[str, Any] | None = None) -> Verdict:
    """A pass/fail verdict of a metric against a threshold, with the standard details."""
    details = {"metric": metric, "error": float(error), "threshold": float(threshold),
               "near_miss": (not ok) and error <= 10 * threshold}
    if extra:
        details.update(extra)
    line = compare_line(metric, fmt(error), fmt(threshold), ok)
    return Verdict("correct" if ok else "incorrect", 1.0 if ok else 0.0, line, details=details)


def invalid(reason: str, hint: str = "", code: str = "invalid") -> Verdict:
    return Verdict("invalid", 0.0, reason, hint=hint, code=code)


def missing() -> Verdict:
    return Verdict("missing", 0.0, i18n.t("chk.missing"), code="missing")


i18n.register({
    "chk.missing": {"en": "no answer given", "mk": "нема одговор"},
    "chk.status.correct": {"en": "correct", "mk": "точно"},
    "chk.status.partial": {"en": "partial", "mk": "делумно"},
    "chk.status.incorrect": {"en": "incorrect", "mk": "неточно"},
    "chk.status.invalid": {"en": "invalid", "mk": "неважечки"},
    "chk.status.missing": {"en": "missing", "mk": "недостасува"},
    "chk.status.undecided": {"en": "undecided", "mk": "неодлучено"},
})


def status_label(status: str) -> str:
    return i18n.t(f"chk.status.{status}")
