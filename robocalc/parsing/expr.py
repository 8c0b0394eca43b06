"""Pratt parser for expressions and bracketed lists (vectors, matrices). Never evaluates code."""

from __future__ import annotations

from typing import Callable, Iterable

from robocalc.core.notes import Note, note
from robocalc.errors import LimitError, ParseError, at
from robocalc.parsing import shorthand as _sh
from robocalc.parsing.lexer import Token, perr, tokenize
from robocalc.parsing.limits import LIMITS
from robocalc.parsing.nodes import Add, Call, Const, ListVal, Mul, Neg, Node, Num, Pow, Sym, Unit

FUNCTIONS = {  # canonical name -> number of arguments
    "sin": 1, "cos": 1, "tan": 1, "asin": 1, "acos": 1, "atan": 1, "atan2": 2,
    "sqrt": 1, "exp": 1, "log": 1, "abs": 1, "sign": 1,
    "sinh": 1, "cosh": 1, "tanh": 1, "cot": 1, "sec": 1, "csc": 1,
    # MATLAB's degree functions (the course's figures come from the MATLAB toolbox): sind takes
    # degrees, asind returns degrees
    "sind": 1, "cosd": 1, "tand": 1, "asind": 1, "acosd": 1, "atand": 1, "atan2d": 2,
}
FUNCTION_ALIASES = {
    "tg": "tan", "ln": "log", "ctg": "cot", "cotg": "cot", "cosec": "csc",
    "arcsin": "asin", "arccos": "acos", "arctan": "atan", "arctg": "atan",
}
CONSTANTS = {"pi": "pi", "π": "pi", "e": "e", "E": "e"}
UNITS = {"deg": "deg", "degree": "deg", "degrees": "deg",
         "rad": "rad", "radian": "rad", "radians": "rad"}

#: lengths carry no unit in robocalc (a number in the exercise's unit); these get that hint
LENGTH_UNITS = frozenset({"m", "cm", "mm", "dm", "km", "in", "inch", "inches", "ft"})

_ADD, _MUL, _UNARY, _POW = 10, 20, 25, 30
_CLOSERS = (")", "]", ",", ";")
_CLOSE = {"[": "]", "(": ")"}

# A name resolver turns an identifier token into a node (or raises ParseError).
Resolver = Callable[[Token], Node]


def _func_name(text: str) -> str | None:
    low = text.lower()
    if low in FUNCTIONS:
        return low
    return FUNCTION_ALIASES.get(low)


def _const_name(text: str) -> str | None:
    if text in ("e", "E"):     # "E" as sympy prints it in robocalc's --exact output
        return "e"
    return "pi" if text.lower() == "pi" or text == "π" else None


def _known_words() -> list[str]:
    return [*FUNCTIONS, *FUNCTION_ALIASES, "pi", "e", *UNITS]


def suggest(word: str, candidates: Iterable[str]) -> Note | None:
    """``did you mean 'x'?`` (a Note) for a close match, else None."""
    import difflib   # only on the error path

    m = difflib.get_close_matches(word, list(candidates), n=1, cutoff=0.6)
    if not m and word.lower() != word:
        m = difflib.get_close_matches(word.lower(), list(candidates), n=1, cutoff=0.6)
    return note("parse.did_you_mean", word=m[0]) if m else None


def numeric_resolver(tok: Token) -> Node:
    raise perr(note("parse.unknown_name", name=tok.text), tok.line, tok.col, suggest(tok.text, _known_words()))


def symbol_resolver(symbols=None, shorthand: bool = False) -> Resolver:
    """Resolver for symbolic expressions.

    ``symbols``: None (any name), a collection of canonical names, or a callable
    ``raw name -> canonical name | None``.
    """
    allowed = None if symbols is None or callable(symbols) else set(symbols)
    if allowed is not None and shorthand:
        # the exercise may list "θ1" or "L1": compare canonical names
        allowed |= {c for c in map(_sh.canonical, allowed) if isinstance(c, str)}

    def check(name: str, tok: Token) -> None:
        if allowed is not None and name not in allowed:
            raise perr(note("parse.not_a_variable", name=tok.text), tok.line, tok.col,
                       suggest(name, sorted(allowed)) or suggest(tok.text, sorted(allowed)))

    def resolve(tok: Token) -> Node:
        raw = tok.text
        if callable(symbols):
            name = symbols(raw)
            if name is None:
                raise perr(note("parse.not_a_variable", name=raw), tok.line, tok.col)
        else:
            name = _sh.canonical(raw) if shorthand else raw
        if isinstance(name, tuple):
            func, thetas = name
            for th in thetas:
                if allowed is not None and th not in allowed:
                    raise perr(note("parse.uses_not_a_variable", name=raw, symbol=th),
                               tok.line, tok.col)
            syms = [Sym(th, raw, tok.line, tok.col) for th in thetas]
            arg = syms[0] if len(syms) == 1 else Add(syms, [1] * len(syms), tok.line, tok.col)
            return Call(func, [arg], tok.line, tok.col)
        check(name, tok)
        return Sym(name, raw, tok.line, tok.col)

    return resolve


def _starts_operand(t: Token) -> bool:
    if t.kind == "num":
        return True
    if t.kind == "name":
        return t.text.lower() not in UNITS
    return t.kind == "op" and t.text in ("(", "[", "√")


def _ends_operand(t: Token) -> bool:
    return t.kind in ("num", "name") or (t.kind == "op" and t.text in (")", "]", "°"))


class Parser:
    def __init__(self, text: str, resolve: Resolver = numeric_resolver, *, angle: bool = False):
        self.toks = tokenize(text)
        self.i = 0
        self.depth = 0
        self.entries = 0
        self.in_list = False
        self.units_in_group = False
        self.resolve = resolve
        self.angle = angle     # "180^0" means 180 degrees (the book's notation)

    # ------------------------------------------------------------ helpers
    @property
    def cur(self) -> Token:
        return self.toks[self.i]

    def advance(self) -> Token:
        t = self.toks[self.i]
        if t.kind != "end":
            self.i += 1
        return t

    def unexpected(self, t: Token) -> ParseError:
        if t.kind == "end":
            return perr(note("parse.end"), t.line, t.col)
        hint = None
        before = self.toks[self.i - 2] if self.i > 1 else None
        if t.text == "," and self.i > 0 and self.toks[self.i - 1].kind == "num" and not t.sp \
                and self.toks[self.i + 1].kind == "num" and not self.toks[self.i + 1].sp \
                and not (before is not None and before.text in ("(", "[", ",")):
            hint = note("parse.hint_decimal_point", whole=self.toks[self.i - 1].text,
                        fraction=self.toks[self.i + 1].text)
        return perr(note("parse.unexpected", token=t.text), t.line, t.col, hint)

    def expect_end(self) -> None:
        if self.cur.kind != "end":
            raise self.unexpected(self.cur)

    def _enter(self, t: Token) -> None:
        self.depth += 1
        if self.depth > LIMITS.max_depth:
            raise LimitError(at(note("limit.depth", n=LIMITS.max_depth), t.line, t.col))

    def splits(self, j: int) -> bool:
        """Inside a list, does token ``j`` start a new entry (space/newline-separated)?"""
        t = self.toks[j]
        if not self.in_list or not t.sp or j == 0 or not _ends_operand(self.toks[j - 1]):
            return False
        if _starts_operand(t):
            return True
        if t.kind == "op" and t.text in "+-":
            # MATLAB's rule: "[1 -2]" is two entries, "[1 - 2]" one.
            nxt = self.toks[j + 1]
            return t.nl or (not nxt.sp and _starts_operand(nxt))
        return False

    def _ends_group(self, j: int) -> bool:
        t = self.toks[j]
        return t.kind == "end" or (t.kind == "op" and t.text in _CLOSERS) or self.splits(j) \
            or (self.in_list and t.nl)

    def _unit_at(self, j: int) -> tuple[str, int] | None:
        t = self.toks[j]
        if t.kind == "op" and t.text == "°":
            return "deg", 1
        if t.kind == "name" and t.text.lower() in UNITS:
            return UNITS[t.text.lower()], 1
        if self.angle and t.kind == "op" and t.text == "^":
            n = self.toks[j + 1]
            if n.kind == "num" and n.text == "0":
                return "deg", 2
        return None

    def _number_name(self, prev: Token, t: Token) -> Note | None:
        """What a number followed by a name that means nothing here is (30grad, 4 cm, 0.7071k):
        a unit robocalc does not know, a length unit, a unit vector; None when the name is known
        (2pi, 2x in a symbolic answer): then it is an implicit product."""
        if prev.kind != "num" or t.kind != "name":
            return None
        word = t.text
        if word in CONSTANTS or _func_name(word) or _const_name(word):
            return None
        try:
            self.resolve(t)
            return None
        except ParseError:
            pass
        low = word.lower()
        if low in LENGTH_UNITS:
            return note("calc.length_unit", number=prev.text, unit=word)
        if len(word) == 1 and low not in "ijk":
            return None            # 2x: a product with an unknown name, said as before
        if low in ("i", "j", "k"):
            parts = ["0", "0", "0"]
            parts["ijk".index(low)] = prev.text
            return note("calc.unit_vector", number=prev.text, name=word, vector="[" + ", ".join(parts) + "]")
        return note("calc.unknown_unit", number=prev.text, unit=word, units="deg, °, rad")

    # ------------------------------------------------------------ expressions
    def expr(self, min_bp: int = 0) -> Node:
        self._enter(self.cur)
        try:
            return self._expr(min_bp)
        finally:
            self.depth -= 1

    def _expr(self, min_bp: int) -> Node:
        left = self.prefix()
        add: Add | None = None
        mul: Mul | None = None
        while True:
            t = self.cur
            if t.kind == "end" or (self.in_list and self.splits(self.i)):
                break
            u = self._unit_at(self.i)
            if u is not None:
                unit, ntok = u
                # A unit closing an entry applies to all of it: "1/2 rad", "-45°".
                if min_bp > 0 and not self.units_in_group and self._ends_group(self.i + ntok):
                    break
                for _ in range(ntok):
                    self.advance()
                left = Unit(left, unit, t.line, t.col)
                self.units_in_group = True
                add = mul = None
                continue
            if t.kind == "op" and t.text in "+-":
                if _ADD <= min_bp:
                    break
                self.advance()
                right = self.expr(_ADD)
                if add is None:
                    add = Add([left], [1], t.line, t.col)
                    left = add
                add.terms.append(right)
                add.signs.append(1 if t.text == "+" else -1)
                mul = None
            elif t.kind == "op" and t.text in "*/":
                if _MUL <= min_bp:
                    break
                self.advance()
                right = self.expr(_MUL)
                if mul is None:
                    mul = Mul([left], ["*"], [(t.line, t.col)], t.line, t.col)
                    left = mul
                mul.factors.append(right)
                mul.ops.append(t.text)
                mul.locs.append((t.line, t.col))
                add = None
            elif t.kind == "op" and t.text == "^":
                if _POW <= min_bp:
                    break
                self.advance()
                right = self.expr(_POW - 1)
                left = Pow(left, right, t.line, t.col)
                add = mul = None
            elif _starts_operand(t):
                prev = self.toks[self.i - 1]
                if self._unit_at(self.i - 1) is not None:
                    raise self.unexpected(t)
                hint = self._number_name(prev, t)
                if hint is not None:
                    raise perr(hint, t.line, t.col)
                raise perr(note("parse.implicit_product", left=prev.text, right=t.text), t.line, t.col)
            else:
                break
        return left

    def prefix(self) -> Node:
        t = self.cur
        if t.kind == "num":
            self.advance()
            return Num(t.text, t.value, t.line, t.col)
        if t.kind == "name":
            return self.name()
        if t.kind == "op":
            if t.text == "(":
                return self.group()
            if t.text in "+-":
                self.advance()
                operand = self.expr(_UNARY)
                return Neg(operand, t.line, t.col) if t.text == "-" else operand
            if t.text == "√":
                self.advance()
                return Call("sqrt", [self.expr(_POW)], t.line, t.col)
            if t.text == "[":
                raise perr(note("parse.list_not_allowed"), t.line, t.col)
        raise self.unexpected(t)

    def _sub(self):
        saved = self.in_list, self.units_in_group
        self.in_list = self.units_in_group = False
        return saved

    def group(self) -> Node:
        open_ = self.advance()
        saved = self._sub()
        inner = self.expr(0)
        self.in_list, self.units_in_group = saved
        t = self.cur
        if t.kind == "op" and t.text == ")":
            self.advance()
            return inner
        if t.kind == "end":
            raise perr(note("parse.unclosed", bracket="("), open_.line, open_.col)
        raise self.unexpected(t)

    def name(self) -> Node:
        t = self.advance()
        func = _func_name(t.text)
        if func is not None:
            nxt = self.cur
            if not (nxt.kind == "op" and nxt.text == "("):
                raise perr(note("parse.function_without_call", name=t.text), t.line, t.col)
            return self.call(t, func)
        const = _const_name(t.text)
        if const is not None:
            return Const(const, t.line, t.col)
        if t.text.lower() in UNITS:
            raise perr(note("parse.unit_without_number", unit=t.text), t.line, t.col)
        nxt = self.cur
        if nxt.kind == "op" and nxt.text == "(" and not nxt.sp:
            raise perr(note("parse.unknown_function", name=t.text), t.line, t.col,
                       suggest(t.text, [*FUNCTIONS, *FUNCTION_ALIASES]))
        return self.resolve(t)

    def call(self, name_tok: Token, func: str) -> Node:
        open_ = self.advance()
        saved = self._sub()
        args: list[Node] = []
        if self.cur.kind == "op" and self.cur.text == ")":
            self.advance()
        else:
            while True:
                args.append(self.expr(0))
                t = self.cur
                if t.kind == "op" and t.text == ",":
                    self.advance()
                    continue
                if t.kind == "op" and t.text == ")":
                    self.advance()
                    break
                if t.kind == "end":
                    raise perr(note("parse.unclosed", bracket="("), open_.line, open_.col)
                raise self.unexpected(t)
        self.in_list, self.units_in_group = saved
        n = FUNCTIONS[func]
        if len(args) != n:
            msg = (note("parse.arguments_1", name=name_tok.text, got=len(args)) if n == 1 else
                   note("parse.arguments", name=name_tok.text, n=n, got=len(args)))
            raise perr(msg, name_tok.line, name_tok.col)
        return Call(func, args, name_tok.line, name_tok.col)

    # ------------------------------------------------------------ lists
    def list_body(self, open_: Token | None) -> list[list]:
        """Rows of items up to the matching ']' (or the end when ``open_`` is None)."""
        saved = self.in_list, self.units_in_group
        self.in_list = True
        rows: list[list] = [[]]
        after_comma = False
        while True:
            t = self.cur
            if t.kind == "end":
                if open_ is not None:
                    raise perr(note("parse.unclosed", bracket=open_.text), open_.line, open_.col)
                if after_comma:
                    raise self.unexpected(t)
                break
            if t.kind == "op" and t.text in ("]", ")"):
                if open_ is None or after_comma or t.text != _CLOSE[open_.text]:
                    raise self.unexpected(t)
                self.advance()
                break
            if t.kind == "op" and t.text == ",":
                if after_comma or not rows[-1]:
                    raise self.unexpected(t)
                after_comma = True
                self.advance()
                continue
            if t.kind == "op" and t.text == ";":
                if after_comma:
                    raise self.unexpected(t)
                if rows[-1]:
                    rows.append([])
                self.advance()
                continue
            if rows[-1] and not after_comma:
                if t.nl and _ends_operand(self.toks[self.i - 1]):
                    rows.append([])
                elif not self.splits(self.i):
                    raise self.unexpected(t)
            after_comma = False
            self.units_in_group = False
            item = self.item()
            rows[-1].append(item)
            self.entries += not isinstance(item, ListVal)
            if self.entries > LIMITS.max_entries:
                raise LimitError(note("limit.entries", n=LIMITS.max_entries))
        self.in_list, self.units_in_group = saved
        return [r for r in rows if r]

    def _is_tuple(self, j: int) -> bool:
        """Is the '(' at ``j`` a tuple like ``(5, 7, 4)`` (a comma at its own level)?"""
        depth = 0
        for t in self.toks[j:]:
            if t.kind == "op":
                if t.text in "([":
                    depth += 1
                elif t.text in ")]":
                    depth -= 1
                    if depth == 0:
                        return False
                elif t.text == "," and depth == 1:
                    return True
            elif t.kind == "end":
                return False
        return False

    def item(self):
        t = self.cur
        if t.kind == "op" and (t.text == "[" or (t.text == "(" and self._is_tuple(self.i))):
            self._enter(t)
            self.advance()
            try:
                return ListVal(self.list_body(t), t.line, t.col)
            finally:
                self.depth -= 1
        return self.expr(0)


def parse_node(text: str, resolve: Resolver = numeric_resolver, *, angle: bool = False) -> Node:
    """One expression filling all of ``text``."""
    p = Parser(text, resolve, angle=angle)
    if p.cur.kind == "end":
        raise perr(note("parse.empty"), p.cur.line, p.cur.col)
    try:
        node = p.expr(0)
    except RecursionError:   # only if LIMITS.max_depth was raised too far
        raise LimitError(note("limit.nesting")) from None
    p.expect_end()
    return node


def parse_rows(text: str, resolve: Resolver = numeric_resolver, *, angle: bool = False) -> list[list]:
    """Top-level list (``1,2,3``, ``[1 2; 3 4]``, ``[[1,2],[3,4]]``, multi-line rows)."""
    p = Parser(text, resolve, angle=angle)
    if p.cur.kind == "end":
        raise perr(note("parse.empty"), p.cur.line, p.cur.col)
    try:
        rows = p.list_body(None)
    except RecursionError:
        raise LimitError(note("limit.nesting")) from None
    if len(rows) == 1 and len(rows[0]) == 1 and isinstance(rows[0][0], ListVal):
        rows = rows[0][0].rows
    return rows
