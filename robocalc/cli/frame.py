"""``robocalc frame check|complete|solve``: frame validity (2.20), completion (Ex. 2.3), chains (Ex. 2.13)."""

from __future__ import annotations

import re
from typing import List

import numpy as np
import typer

from robocalc import i18n
from robocalc.cli import options
from robocalc.cli.output import Result, emit, fmt_sig
from robocalc.cli.read import CTX, ROUNDED_TOL, exact_of, parsing, read, read_matrix, read_transform, split_top
from robocalc.core.notes import note
from robocalc.errors import InputError, InvalidValueError
from robocalc.messages import render

t = i18n.t

i18n.register({
    "fr.check": {"en": "frame check (2.20) and a = n × o", "mk": "проверка на координатен систем (2.20) и a = n × o"},
    "fr.valid": {"en": "a valid frame", "mk": "исправен координатен систем"},
    "fr.invalid": {"en": "not a valid frame", "mk": "не е исправен координатен систем"},
    "fr.norms": {"en": "|n|, |o|, |a|", "mk": "|n|, |o|, |a|"},
    "fr.dots": {"en": "n·o, n·a, o·a", "mk": "n·o, n·a, o·a (скаларен производ)"},
    "fr.cross": {"en": "‖n × o − a‖", "mk": "‖n × o − a‖"},
    "fr.det": {"en": "det R", "mk": "детерминанта det R"},
    "fr.verdict": {"en": "verdict", "mk": "заклучок"},
    "fr.left": {"en": "left-handed (det = −1): a = −(n × o); not a frame", "mk": "левоориентиран (det = −1): a = −(n × o); не е координатен систем"},
    "fr.not_unit": {"en": "the columns are not unit vectors", "mk": "колоните не се единични вектори"},
    "fr.not_orth": {"en": "the columns are not orthogonal", "mk": "колоните не се ортогонални"},
    "fr.rounded": {"en": "holds only to {e} (rounded entries)", "mk": "важи само до {e} (заокружени елементи)"},
    "fr.bad_row": {"en": "the last row is not [0 0 0 1]", "mk": "последниот ред не е [0 0 0 1]"},
    "fr.complete": {"en": "completions of the frame", "mk": "дополнувања на матрицата"},
    "fr.rh": {"en": "right-handed (det = +1)", "mk": "десноориентиран (det = +1)"},
    "fr.lh": {"en": "left-handed (det = −1): satisfies (2.20) but is not a frame",
              "mk": "левоориентиран (det = −1): ги задоволува (2.20) но не е координатен систем"},
    "fr.hidden": {"en": "{n} left-handed completion(s) (det −1) left out; --left-handed lists them",
                  "mk": "{n} левоориентирани дополнувања (det −1) се изоставени; --left-handed ги прикажува"},
    "fr.complete_rounded": {"en": "the given entries are rounded: the frame conditions (2.20) hold only to "
                                  "the rounding ({e}), an unknown within it of 0 is 0",
                            "mk": "дадените елементи се заокружени: условите (2.20) важат само до "
                                  "заокружувањето ({e}), непознат елемент толку близу до 0 е 0"},
    "fr.solve": {"en": "{x} = {formula}", "mk": "{x} = {formula}"},
    "fr.residual": {"en": "check: the equation holds to {e}", "mk": "проверка: равенката важи до {e}"},
})

frame_app = typer.Typer(help="Frames: check (2.20), complete (Ex. 2.3), solve a chain (Ex. 2.13).",
                        no_args_is_help=True)


# ---------------------------------------------------------------- check

@frame_app.command("check", context_settings=CTX)
def cmd_check(T: str = typer.Argument(..., help="The frame matrix (4x4 or 3x3), JSON, or steps.")) -> None:
    """Is T a frame? |n| = |o| = |a| = 1, n·o = n·a = o·a = 0 (2.20), a = n × o, last row.

    Exit 3 when it is not.   robocalc frame check '[0 0 -1 5; 1 0 0 3; 0 -1 0 6; 0 0 0 1]'
    """
    from robocalc.core.frames import check_frame

    M = read_matrix(T)
    rep = check_frame(M, tol=ROUNDED_TOL)   # the book's entries are rounded (0.866)
    problems = []
    if not rep.unit:
        problems.append(t("fr.not_unit"))
    if not rep.orthogonal:
        problems.append(t("fr.not_orth"))
    if rep.unit and rep.orthogonal and not rep.right_handed:
        problems.append(t("fr.left"))
    if not rep.last_row_ok:
        problems.append(t("fr.bad_row"))
    worst = max([abs(x - 1) for x in rep.norms] + [abs(x) for x in rep.dots] + [rep.cross_error])
    if rep.valid and worst > 1e-9:
        problems.append(t("fr.rounded", e=fmt_sig(worst)))
    verdict = t("fr.valid") if rep.valid else t("fr.invalid")
    r = Result("record", {
        "verdict": Result("text", verdict, title=t("fr.verdict")),
        "norms": Result("vector", np.array(rep.norms), title=t("fr.norms")),
        "dots": Result("vector", np.array(rep.dots), title=t("fr.dots")),
        "cross_error": Result("scalar", rep.cross_error, title=t("fr.cross")),
        "det": Result("scalar", rep.det, title=t("fr.det")),
    }, title=t("fr.check"), notes=problems, meta={"valid": rep.valid, "right_handed": rep.right_handed,
                                                   "last_row_ok": rep.last_row_ok})
    emit(r)
    if not rep.valid:
        # typer.Exit(3) would be swallowed by main (click returns it in non-standalone mode)
        raise InvalidValueError(t("fr.invalid") + ": " + "; ".join(problems))


# ---------------------------------------------------------------- complete

def parse_partial_matrix(text: str) -> np.ndarray:
    """A matrix whose unknown entries are ``?`` -> NaN there (each entry read with parse_scalar)."""
    s = read(text).strip()
    if "?" not in s:
        return np.asarray(parsing().parse_matrix(s), float)
    if s.startswith("[[") or s.startswith("{"):
        # JSON-style nested rows: [[?, 0, ?], [...]]
        inner = s[1:-1] if s.startswith("[") and s.endswith("]") else s
        rows = [r.strip()[1:-1] for r in split_top(inner, ",") if r.strip().startswith("[")]
    else:
        if s.startswith("[") and s.endswith("]"):
            s = s[1:-1]
        rows = [r for r in re.split(r"[;\n]", s) if r.strip()]
    out = []
    for row in rows:
        entries = split_top(row, ", \t")
        vals = []
        for e in entries:
            if len(e) >= 2 and e[0] == e[-1] and e[0] in "\"'":
                e = e[1:-1].strip()          # JSON strings: ["?", "1/2", 0]
            vals.append(np.nan if e == "?" else float(parsing().parse_scalar(e)))
        out.append(vals)
    if not out or len({len(r) for r in out}) != 1:
        raise InputError(note("frame.rows_differ"))
    return np.array(out, dtype=float)


@frame_app.command("complete", context_settings=CTX)
def cmd_complete(
    T: str = typer.Argument(..., help="The matrix with '?' for each unknown entry."),
    left_handed: bool = typer.Option(False, "--left-handed", help="Also list left-handed (det −1) "
                                                                 "completions, which (2.20) alone allows."),
) -> None:
    """Fill in the '?' entries so that T is a frame (2.20) + a = n × o; all solutions (Ex. 2.3).

    robocalc frame complete '[? 0 ? 7; 1/2 ? ? 4; ? 1 0 9; 0 0 0 1]'
    """
    from robocalc.core.frames import complete_frame

    from robocalc.errors import NoSolutionError

    M = parse_partial_matrix(T)
    unknown = np.isnan(M)
    notes: list[str] = []
    try:
        sols = complete_frame(M, include_left_handed=True)
    except NoSolutionError:
        # the book's rounded entries (0.866, 0.707) satisfy (2.20) only to the rounding
        sols = complete_frame(M, tol=ROUNDED_TOL, include_left_handed=True, rounded=True)
        notes.append(t("fr.complete_rounded", e=fmt_sig(ROUNDED_TOL, 6)))
    shown = [c for c in sols if c.right_handed or left_handed]
    hidden = len(sols) - len(shown)
    out = Result("solutions", [], title=t("fr.complete"), notes=notes,
                 meta={"unknowns": [[int(i), int(j)] for i, j in zip(*np.nonzero(unknown))]})
    if not shown:
        raise NoSolutionError(note("frame.only_left_handed"))
    for c in shown:
        sub = Result("transform" if c.matrix.shape == (4, 4) else "rotation", c.matrix,
                     title=t("fr.rh") if c.right_handed else t("fr.lh"),
                     meta={"det": c.det, "right_handed": c.right_handed})
        if options.current.exact:
            sub.exact = exact_of(c.matrix)
        out.value.append(sub)
    if hidden:
        out.notes.append(t("fr.hidden", n=hidden))
    emit(out)


# ---------------------------------------------------------------- solve

_NAME = re.compile(r"[A-Za-z0-9_]+$")


def _factors(side: str) -> list[tuple[str, bool]]:
    """``A * inv(B) · C`` -> [(A, False), (B, True), (C, False)]."""
    out = []
    for tok in split_top(side.replace("·", " ").replace("*", " "), " \t"):
        inv = False
        m = re.fullmatch(r"inv\((.+)\)", tok)
        if m:
            tok, inv = m.group(1).strip(), True
        elif tok.endswith("^-1"):
            tok, inv = tok[:-3], True
        if not _NAME.match(tok):
            raise InputError(note("frame.equation_factor", token=tok))
        out.append((tok, inv))
    if not out:
        raise InputError(note("frame.empty_side"))
    return out


@frame_app.command("solve", context_settings=CTX)
def cmd_solve(
    equation: str = typer.Argument(..., help="A chain equation, e.g. 'T0H * THK = T0P * TPK'; "
                                               "inv(X) or X^-1 is an inverse."),
    let: List[str] = typer.Option([], "--let", help="NAME=MATRIX for every known matrix (matrix, JSON "
                                                    "or steps such as 'rot(z,-90)'); repeat."),
) -> None:
    """Solve a transform chain for its one unknown (2.76)–(2.79), (2.94); Example 2.13.

    robocalc frame solve 'T0H*THK = T0P*TPK' --let THK='rot(z,-90)'
      --let T0P='[0 1 0 5; -1 0 0 1; 0 0 1 0; 0 0 0 1]' --let TPK='[0 1 0 -4; -1 0 0 0; 0 0 1 0; 0 0 0 1]'
    """
    from robocalc.core.frames import solve_chain
    from robocalc.core.transforms import inverse_transform

    if equation.count("=") != 1:
        raise InputError(note("frame.one_equals"))
    lhs_t, rhs_t = equation.split("=")
    lhs, rhs = _factors(lhs_t), _factors(rhs_t)
    known: dict[str, np.ndarray] = {}
    notes: list[str] = []
    for item in let:
        name, sep, val = item.partition("=")
        name = name.strip()
        if not sep or not _NAME.match(name):
            raise InputError(note("frame.let", item=item))
        known[name] = read_transform(val, notes)
    names = {n for n, _ in lhs + rhs}
    unknown = sorted(names - set(known))
    if len(unknown) != 1:
        raise InputError(note("frame.unknowns", names=", ".join(unknown)) if unknown else note("frame.no_unknowns"))
    x = unknown[0]
    if sum(n == x for n, _ in lhs + rhs) != 1:
        raise InputError(note("frame.unknown_once", name=x))
    if any(n == x for n, _ in rhs):
        lhs, rhs = rhs, lhs
    x_inv = next(inv for n, inv in lhs if n == x)

    def mat(n, inv):
        return np.linalg.inv(known[n]) if inv else known[n]

    L = [None if n == x else mat(n, inv) for n, inv in lhs]
    R = [mat(n, inv) for n, inv in rhs]
    X = solve_chain(L, R)
    if x_inv:
        X = np.linalg.inv(X)
    i = next(k for k, (n, _) in enumerate(lhs) if n == x)

    def name(n, inv, flip=False):
        return f"{n}⁻¹" if inv != flip else n

    before = [name(n, inv, True) for n, inv in reversed(lhs[:i])]
    after = [name(n, inv, True) for n, inv in reversed(lhs[i + 1:])]
    formula = "·".join(before + [name(n, inv) for n, inv in rhs] + after)
    if x_inv:
        formula = f"({formula})⁻¹"
    Xu = np.linalg.inv(X) if x_inv else X
    lhs_val = np.eye(4)
    for n, inv in lhs:
        lhs_val = lhs_val @ (Xu if n == x else mat(n, inv))
    rhs_val = np.eye(4)
    for m in R:
        rhs_val = rhs_val @ m
    res = float(np.max(np.abs(lhs_val - rhs_val)))
    r = Result("transform", X, title=t("fr.solve", x=x, formula=formula), notes=notes,
               meta={"unknown": x, "formula": formula, "residual": res})
    for n in sorted(known):
        r.step(n, "transform", known[n])
    if res > 1e-9:
        r.notes.append(t("fr.residual", e=fmt_sig(res)))
    try:
        inverse_transform(X, tol=1e-3)
    except Exception as e:   # an inconsistent chain still gets an answer, flagged
        r.notes.append(render(getattr(e, "note", None) or str(e)))
    if options.current.exact:
        r.exact = exact_of(X)
    emit(r)


def register(app: typer.Typer) -> None:
    app.add_typer(frame_app, name="frame")
