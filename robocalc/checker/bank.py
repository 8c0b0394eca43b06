"""The exercise bank: exercise definitions (``robocalc/data/exercises/*.toml``, data only) and their keys.

Format: ``docs/exercise-format.md``. Keys are computed by calling named operations
(:mod:`robocalc.checker.ops`), which call the core; nothing in an exercise file is
evaluated except through the safe parser (``robocalc.parsing``).

API used by the grading engine::

    bank = load_bank()                     # ROBOCALC_EXERCISES or <checkout>/exercises
    ex = bank["ex-2.4"]; ex = bank.get_exercise("2.4")
    bank.key("ex-2.4")                     # {part_id: value}, cached
    compute_part_key(ex, part, overrides={"a": student_value})     # error carried forward
    compute_alternatives(ex, part)         # {mistake name: value}   (typical mistakes)
    compute_accepted(ex, part)             # {reading name: value}   (also correct)
"""

from __future__ import annotations

import os
import re
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator

from robocalc.errors import InputError

TYPES = ("exercise", "example")
LANGS = ("en", "mk")

#: fields of a [[parts]] table that are not kind options
_PART_FIELDS = {"id", "kind", "prompt", "key", "tolerance", "hints", "labels", "ecf", "points"}
_EXERCISE_FIELDS = {"id", "number", "type", "chapter", "section", "source", "auto_gradable",
                    "reason", "title", "statement", "given", "notes", "parts"}
#: ex-3.7a, ex-3.7b: the book numbers two exercises 3.7, told apart by a letter
_ID_RE = re.compile(r"^(ex|example)-(\d+)\.(\d+)([a-z]?)$")


@dataclass(frozen=True)
class Part:
    """One gradable part of an exercise."""

    id: str
    kind: str
    prompt: dict[str, str]
    key_spec: dict[str, Any]              # {"op": name, "args": {...}} or {"value": literal}
    tolerance: dict[str, float] = field(default_factory=dict)
    hints: dict[str, list[str]] = field(default_factory=dict)
    labels: list[str] = field(default_factory=list)
    ecf: str | None = None
    points: float = 1.0
    #: kind-specific: element, convention, axes, unit, choices, variables, shorthand, order,
    #: alternatives {name: {op, args, message?, credit?}}, accept_any_of {name: {op, args}} ...
    options: dict[str, Any] = field(default_factory=dict)

    def text(self, lang: str = "en") -> str:
        return self.prompt.get(lang) or self.prompt.get("en", "")

    def branch_names(self, lang: str = "en") -> list[str]:
        """The branch labels in ``lang``: ``labels_<lang>`` (same length) if given, else ``labels``
        (which follow the core's own labels)."""
        other = self.options.get(f"labels_{lang}")
        if lang != "en" and isinstance(other, list) and len(other) == len(self.labels):
            return [str(x) for x in other]
        return list(self.labels)

    @property
    def element(self) -> str | None:
        return self.options.get("element")


@dataclass(frozen=True)
class Exercise:
    """One end-of-chapter exercise ("ex-2.4") or worked example ("example-2.17")."""

    id: str
    number: str
    type: str
    chapter: int
    section: str
    title: dict[str, str]
    statement: dict[str, str]
    given: dict[str, Any]
    parts: tuple[Part, ...]
    auto_gradable: bool = True
    reason: str = ""
    notes: dict[str, str] = field(default_factory=dict)
    reasons: dict[str, str] = field(default_factory=dict)   # reason by language (reason: its en text)
    source: str = ""
    path: str = ""

    def part(self, part_id: str) -> Part:
        for p in self.parts:
            if p.id == part_id:
                return p
        raise InputError(f"{self.id} has no part {part_id!r} (parts: {', '.join(self.part_ids)})")

    @property
    def part_ids(self) -> list[str]:
        return [p.id for p in self.parts]

    def text(self, what: str, lang: str = "en") -> str:
        d = getattr(self, what)
        return d.get(lang) or d.get("en", "")


# ---------------------------------------------------------------- loading

def default_root() -> Path:
    """``$ROBOCALC_EXERCISES`` if set, else the bank shipped as package data (robocalc/data/exercises;
    ``exercises/`` in a checkout points there)."""
    env = os.environ.get("ROBOCALC_EXERCISES")
    if env:
        return Path(env)
    return Path(__file__).resolve().parents[1] / "data" / "exercises"


def _lang_dict(v: Any, what: str, path: str, required: bool = True) -> dict[str, str]:
    if v is None and not required:
        return {}
    if isinstance(v, str):
        return {"en": v}
    if not isinstance(v, dict) or not all(isinstance(x, str) for x in v.values()):
        raise InputError(f"{path}: {what} must be a table of texts by language (en, mk)")
    return dict(v)


def _hints(v: Any, path: str) -> dict[str, list[str]]:
    if v is None:
        return {}
    if not isinstance(v, dict):
        raise InputError(f"{path}: hints must be a table {{en = [...], mk = [...]}}")
    return {k: ([x] if isinstance(x, str) else list(x)) for k, x in v.items()}


def _part_from_dict(d: dict, path: str) -> Part:
    if not isinstance(d, dict):
        raise InputError(f"{path}: each [[parts]] entry must be a table")
    for req in ("id", "kind", "key"):
        if req not in d:
            raise InputError(f"{path}: a part lacks {req!r}")
    key = d["key"]
    if not isinstance(key, dict) or not ("op" in key or "value" in key):
        raise InputError(f"{path}: part {d['id']!r}: key must be {{op = ..., args = ...}} or {{value = ...}}")
    return Part(
        id=str(d["id"]),
        kind=str(d["kind"]),
        prompt=_lang_dict(d.get("prompt", {}), "prompt", path),
        key_spec=dict(key),
        tolerance=dict(d.get("tolerance", {})),
        hints=_hints(d.get("hints"), path),
        labels=[str(x) for x in d.get("labels", [])],
        ecf=d.get("ecf"),
        points=float(d.get("points", 1.0)),
        options={k: v for k, v in d.items() if k not in _PART_FIELDS},
    )


def exercise_from_dict(data: dict, path: str = "") -> Exercise:
    """Build an :class:`Exercise` from a parsed TOML table (structure checked, not the keys)."""
    where = path or str(data.get("id", "?"))
    for req in ("id", "number", "type", "chapter", "title", "statement"):
        if req not in data:
            raise InputError(f"{where}: missing {req!r}")
    parts = data.get("parts", [])
    if not isinstance(parts, list):
        raise InputError(f"{where}: parts must be an array of tables ([[parts]])")
    return Exercise(
        id=str(data["id"]),
        number=str(data["number"]),
        type=str(data["type"]),
        chapter=int(data["chapter"]),
        section=str(data.get("section", "")),
        title=_lang_dict(data["title"], "title", where),
        statement=_lang_dict(data["statement"], "statement", where),
        given=dict(data.get("given", {})),
        parts=tuple(_part_from_dict(p, where) for p in parts),
        auto_gradable=bool(data.get("auto_gradable", True)),
        reason=_lang_dict(data.get("reason"), "reason", where, required=False).get("en", ""),
        reasons=_lang_dict(data.get("reason"), "reason", where, required=False),
        notes=_lang_dict(data.get("notes"), "notes", where, required=False),
        source=str(data.get("source", "")),
        path=path,
    )


def load_exercise(path: str | Path) -> Exercise:
    path = Path(path)
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except tomllib.TOMLDecodeError as e:
        raise InputError(f"{path.name}: not valid TOML: {e}") from None
    return exercise_from_dict(data, path.name)


def _sort_key(eid: str) -> tuple:
    m = _ID_RE.match(eid)
    if not m:
        return (9, 0, 0, eid)
    return (0 if m.group(1) == "ex" else 1, int(m.group(2)), int(m.group(3)), m.group(4), eid)


def canonical_id(text: str) -> str | list[str]:
    """Spellings of an id: "ex-2.4", "example-2.17", "e2.17", "2.4" (see :meth:`Bank.resolve`)."""
    t = text.strip().lower().replace(" ", "").replace("_", "-")
    for prefix, kind in (("example-", "example"), ("example", "example"), ("ex-", "ex"),
                         ("exercise-", "ex"), ("exercise", "ex"), ("ex", "ex"),
                         ("пример", "example"), ("задача", "ex")):
        if t.startswith(prefix) and re.fullmatch(r"\d+\.\d+[a-z]?", t[len(prefix):].lstrip("-")):
            return f"{kind}-{t[len(prefix):].lstrip('-')}"
    if re.fullmatch(r"\d+\.\d+[a-z]?", t):
        return [f"ex-{t}", f"example-{t}"]
    return t


class Bank(Mapping):
    """Mapping id -> :class:`Exercise`, in book order (exercises, then worked examples).

    ``files`` {id: path} are exercises read on first use: the ids come from the file names
    (cheap), an exercise's TOML is parsed and checked only when it is looked up, so that
    ``check FILE`` reads the exercises the file answers and not the whole bank (issue 9 item 3).
    """

    def __init__(self, exercises: dict[str, Exercise], root: Path | None = None,
                 files: dict[str, Path] | None = None):
        self._ex = dict(exercises)
        self._files = {k: v for k, v in (files or {}).items() if k not in self._ex}
        self._ids = sorted(set(self._ex) | set(self._files), key=_sort_key)
        self._known = frozenset(self._ids)
        self.root = root
        self._keys: dict[str, dict[str, Any]] = {}

    def __getitem__(self, eid: str) -> Exercise:
        ex = self._ex.get(eid)
        if ex is None:
            path = self._files.get(eid)
            if path is None:
                raise KeyError(eid)
            ex = load_exercise(path)
            if ex.id != eid:     # the file name is the id: a lazy bank cannot see duplicates otherwise
                raise InputError(f"{path.name}: exercise id {ex.id!r} does not match the file name "
                                 f"(name the file {ex.id}.toml)")
            self._ex[eid] = ex
        return ex

    def __contains__(self, eid: object) -> bool:
        return eid in self._known

    def __iter__(self) -> Iterator[str]:
        return iter(self._ids)

    def __len__(self) -> int:
        return len(self._ids)

    @property
    def loaded(self) -> list[str]:
        """The ids whose files have been read so far, in book order."""
        return [e for e in self._ids if e in self._ex]

    def load_all(self) -> "Bank":
        """Read (and check) every exercise now: a broken file stops a whole-bank command first."""
        for eid in self._ids:
            self[eid]
        return self

    def resolve(self, text: str) -> str:
        """The id meant by ``text``: "ex-2.4", "example-2.17", "e2.17", "exercise 2.4", "2.4".

        A bare number means the end-of-chapter exercise (задача) if there is one, else the
        worked example of that number.
        """
        c = canonical_id(text)
        cands = c if isinstance(c, list) else [c]
        for cand in cands:
            if cand in self._known:
                return cand
        raise InputError(f"no exercise {text!r} (try `robocalc exercise list`)")

    def get_exercise(self, text: str) -> Exercise:
        return self[self.resolve(text)]

    def key(self, eid: str) -> dict[str, Any]:
        """{part_id: key value} of an exercise (cached; values as in docs/exercise-format.md)."""
        eid = self.resolve(eid)
        if eid not in self._keys:
            self._keys[eid] = compute_key(self[eid])
        return self._keys[eid]

    def branch_labels(self, eid: str, part_id: str) -> list[str] | None:
        """The core's own labels of a solution-set part's branches (None when the key's
        operation does not return labelled branches)."""
        from robocalc.checker import ops

        ex = self[self.resolve(eid)]
        spec = ex.part(part_id).key_spec
        if "op" not in spec:
            return None
        args = _resolve_ref(spec.get("args", {}), ex, None, {}, (part_id,))
        return ops.branch_labels(spec["op"], args)

    def filter(self, chapter: int | None = None, type: str | None = None) -> list[Exercise]:
        return [e for e in self.values()
                if (chapter is None or e.chapter == chapter) and (type is None or e.type == type)]


_cache: dict[Path, Bank] = {}


def load_bank(root: str | Path | None = None) -> Bank:
    """The ``*.toml`` under ``root`` (default :func:`default_root`); cached per directory.

    When every file is named as an id (``ex-2.4.toml``) the bank is lazy: each file is read on
    first use. Otherwise every file is read now and keyed by the id it declares."""
    root = Path(root) if root is not None else default_root()
    root = root.resolve()
    if root in _cache:
        return _cache[root]
    if not root.is_dir():
        raise InputError(f"exercise directory not found: {root} (set ROBOCALC_EXERCISES)")
    paths = sorted(root.glob("*.toml"))
    if all(_ID_RE.match(p.stem) for p in paths):
        bank = Bank({}, root, files={p.stem: p for p in paths})
    else:
        exercises: dict[str, Exercise] = {}
        for path in paths:
            ex = load_exercise(path)
            if ex.id in exercises:
                raise InputError(f"{path.name}: duplicate exercise id {ex.id!r}")
            exercises[ex.id] = ex
        bank = Bank(exercises, root)
    _cache[root] = bank
    return bank


# ---------------------------------------------------------------- keys

def _resolve_ref(value: Any, exercise: Exercise, overrides: dict[str, Any] | None,
                 done: dict[str, Any] | None, stack: tuple[str, ...]) -> Any:
    """Replace "$name" by the given value and "$parts.x" by part x's key (or its override)."""
    from robocalc.checker.values import Computed

    if isinstance(value, str) and value.startswith("$"):
        ref = value[1:]
        if ref.startswith("$"):           # "$$text" is the literal "$text"
            return ref
        if ref.startswith("parts."):
            pid = ref[len("parts."):]
            if overrides and pid in overrides:
                return Computed(overrides[pid])
            if done is not None and pid in done:
                return Computed(done[pid])
            if pid in stack:
                raise InputError(f"{exercise.id}: parts refer to each other in a cycle ({pid})")
            value = _part_value(exercise, exercise.part(pid), overrides, done, stack + (pid,))
            if done is not None:
                done[pid] = value
            return Computed(value)
        if ref not in exercise.given:
            raise InputError(f"{exercise.id}: {value!r} names no given value")
        g = exercise.given[ref]
        if isinstance(g, dict) and "op" in g:      # a derived given value: computed data
            return _resolve_ref(g, exercise, None, None, ())
        return g
    if isinstance(value, list):
        return [_resolve_ref(v, exercise, overrides, done, stack) for v in value]
    if isinstance(value, dict):
        if "op" in value:                 # a nested call: its value is the argument
            from robocalc.checker import ops

            args = _resolve_ref(value.get("args", {}), exercise, overrides, done, stack)
            return Computed(ops.call(value["op"], args))
        return {k: _resolve_ref(v, exercise, overrides, done, stack) for k, v in value.items()}
    return value


def evaluate_spec(exercise: Exercise, spec: dict[str, Any], overrides: dict[str, Any] | None = None,
                  _done: dict[str, Any] | None = None, _stack: tuple[str, ...] = ()) -> Any:
    """Value of ``{op, args}`` (an operation call) or ``{value}`` (a literal, read by the
    kind's ``literal``, robocalc.checker.kinds) in the context of ``exercise``."""
    from robocalc.checker import ops

    if "op" in spec:
        args = _resolve_ref(spec.get("args", {}), exercise, overrides, _done, _stack)
        return ops.call(spec["op"], args)
    return _resolve_ref(spec["value"], exercise, overrides, _done, _stack)


def _part_value(exercise: Exercise, part: Part, overrides, done, stack) -> Any:
    from robocalc.checker import kinds

    spec = part.key_spec
    if "op" in spec:
        return evaluate_spec(exercise, spec, overrides, done, stack)
    return kinds.literal(part.kind, spec["value"], part.options)


def compute_part_key(exercise: Exercise, part: Part | str, overrides: dict[str, Any] | None = None) -> Any:
    """The key of one part; ``overrides`` {part_id: value} stand in for earlier parts' keys
    (error carried forward: pass the student's own answer to the part named by ``ecf``)."""
    if isinstance(part, str):
        part = exercise.part(part)
    return _part_value(exercise, part, overrides, {}, (part.id,))


def compute_key(exercise: Exercise) -> dict[str, Any]:
    """{part_id: value} for every part, each part computed once."""
    done: dict[str, Any] = {}
    for p in exercise.parts:
        if p.id not in done:
            done[p.id] = _part_value(exercise, p, None, done, (p.id,))
    return {p.id: done[p.id] for p in exercise.parts}


def _named_values(exercise: Exercise, part: Part, field_name: str,
                  overrides: dict[str, Any] | None) -> dict[str, Any]:
    from robocalc.checker import kinds

    out: dict[str, Any] = {}
    for name, spec in (part.options.get(field_name) or {}).items():
        if "op" in spec:
            out[name] = evaluate_spec(exercise, spec, overrides, {}, ())   # may use "$parts.<own id>"
        else:
            out[name] = kinds.literal(part.kind, _resolve_ref(spec["value"], exercise, overrides, {}, ()),
                                      part.options)
    return out


def compute_alternatives(exercise: Exercise, part: Part | str,
                         overrides: dict[str, Any] | None = None) -> dict[str, Any]:
    """{mistake name: value} of the part's declared typical mistakes (``alternatives``).

    ``part.options["alternatives"][name]`` may also carry ``message`` {en, mk} and ``credit``.
    """
    if isinstance(part, str):
        part = exercise.part(part)
    return _named_values(exercise, part, "alternatives", overrides)


def compute_accepted(exercise: Exercise, part: Part | str,
                     overrides: dict[str, Any] | None = None) -> dict[str, Any]:
    """{reading name: value} of other answers graded correct (``accept_any_of``), e.g. the
    second reading of an ambiguous statement (ex. 2.1). The key itself is always accepted."""
    if isinstance(part, str):
        part = exercise.part(part)
    return _named_values(exercise, part, "accept_any_of", overrides)


# ---------------------------------------------------------------- validation

def validate_exercise(ex: Exercise, *, check_ops: bool = True) -> list[str]:
    """Problems with an exercise definition (empty list = valid). Does not compute keys."""
    from robocalc.checker import kinds

    problems: list[str] = []
    m = _ID_RE.match(ex.id)
    if not m:
        problems.append(f"id {ex.id!r} is not ex-<n> or example-<n>")
    else:
        if (m.group(1) == "ex") != (ex.type == "exercise"):
            problems.append(f"id {ex.id!r} does not match type {ex.type!r}")
        if f"{m.group(2)}.{m.group(3)}{m.group(4)}" != ex.number:
            problems.append(f"id {ex.id!r} does not match number {ex.number!r}")
        if int(m.group(2)) != ex.chapter:
            problems.append(f"chapter {ex.chapter} does not match id {ex.id!r}")
    if ex.type not in TYPES:
        problems.append(f"type {ex.type!r} is not one of {TYPES}")
    if ex.path and ex.path != f"{ex.id}.toml":
        problems.append(f"file {ex.path} should be named {ex.id}.toml")
    for what in ("title", "statement"):
        for lang in LANGS:
            if not getattr(ex, what).get(lang, "").strip():
                problems.append(f"{what} lacks {lang}")
    if not ex.auto_gradable and not ex.reason.strip():
        problems.append("auto_gradable = false needs a reason")
    if ex.auto_gradable and not ex.parts:
        problems.append("an auto-gradable exercise needs parts")
    seen: set[str] = set()
    if check_ops:
        from robocalc.checker import ops

        for name, g in ex.given.items():
            for call in _nested_calls(g):
                problems.extend(f"given {name}: {msg}"
                                for msg in ops.check_call(call["op"], call.get("args", {})))
            _check_refs(ex, g, f"given {name}", "value", problems)
    for p in ex.parts:
        where = f"part {p.id}"
        if p.id in seen:
            problems.append(f"{where}: duplicate part id")
        seen.add(p.id)
        kind = kinds.REGISTRY.get(p.kind)      # the registry decides what the bank accepts
        if kind is None:
            problems.append(f"{where}: unknown kind {p.kind!r}")
        for lang in LANGS:
            if not p.prompt.get(lang, "").strip():
                problems.append(f"{where}: prompt lacks {lang}")
        if kind is not None and kind.validate is not None:
            problems.extend(f"{where}: {msg}" for msg in kind.validate(p))
        if p.ecf is not None and p.ecf not in seen:
            problems.append(f"{where}: ecf names {p.ecf!r}, which is not an earlier part")
        specs = [("key", p.key_spec)]
        for fld in ("alternatives", "accept_any_of"):
            for name, spec in (p.options.get(fld) or {}).items():
                specs.append((f"{fld}.{name}", spec))
        for label, spec in specs:
            if not isinstance(spec, dict) or not ("op" in spec or "value" in spec):
                problems.append(f"{where}: {label} must be {{op, args}} or {{value}}")
                continue
            if check_ops:
                for call in _nested_calls(spec):
                    problems.extend(f"{where}: {label}: {msg}"
                                    for msg in ops.check_call(call["op"], call.get("args", {})))
            _check_refs(ex, spec, where, label, problems)
    return problems


def _check_refs(ex: Exercise, spec: Any, where: str, label: str, problems: list[str]) -> None:
    if isinstance(spec, str) and spec.startswith("$") and not spec.startswith("$$"):
        ref = spec[1:]
        if ref.startswith("parts."):
            if ref[6:] not in ex.part_ids:
                problems.append(f"{where}: {label}: {spec} names no part")
        elif ref not in ex.given:
            problems.append(f"{where}: {label}: {spec} names no given value")
    elif isinstance(spec, dict):
        for v in spec.values():
            _check_refs(ex, v, where, label, problems)
    elif isinstance(spec, list):
        for v in spec:
            _check_refs(ex, v, where, label, problems)


def _nested_calls(spec: Any) -> list[dict]:
    """Every {op, args} table inside ``spec`` (itself included)."""
    out: list[dict] = []
    if isinstance(spec, dict):
        if "op" in spec:
            out.append(spec)
        for v in spec.values():
            out.extend(_nested_calls(v))
    elif isinstance(spec, list):
        for v in spec:
            out.extend(_nested_calls(v))
    return out
