"""AST of the safe parser. Sums and products are n-ary, so a long ``1+1+...`` stays shallow."""

from __future__ import annotations

# Plain classes with __slots__, not dataclasses: twelve @dataclass(slots=True) classes cost
# more start-up than the rest of the parser (each generates and execs its methods; issue 9
# item 3). Equality and repr are those a dataclass would give.

class Node:
    """Base class of expression nodes; ``line`` and ``col`` are 1-based."""

    __slots__ = ()
    __hash__ = None     # mutable, compared by value (as a dataclass with eq)

    def __eq__(self, other):
        if other.__class__ is not self.__class__:
            return NotImplemented
        return all(getattr(self, f) == getattr(other, f) for f in self.__slots__)

    def __repr__(self) -> str:
        args = ", ".join(f"{f}={getattr(self, f)!r}" for f in self.__slots__)
        return f"{type(self).__name__}({args})"


class Num(Node):
    __slots__ = ("text", "value", "line", "col")

    def __init__(self, text: str, value: float, line: int = 1, col: int = 1):
        self.text = text        # the literal as written, used for exact values ("0.5" -> 1/2)
        self.value = value
        self.line = line
        self.col = col


class Const(Node):
    __slots__ = ("name", "line", "col")

    def __init__(self, name: str, line: int = 1, col: int = 1):
        self.name = name        # "pi" or "e"
        self.line = line
        self.col = col


class Sym(Node):
    __slots__ = ("name", "raw", "line", "col")

    def __init__(self, name: str, raw: str = "", line: int = 1, col: int = 1):
        self.name = name        # canonical name, e.g. "theta1"
        self.raw = raw          # as written, e.g. "θ1" or "q1"
        self.line = line
        self.col = col


class Neg(Node):
    __slots__ = ("operand", "line", "col")

    def __init__(self, operand: Node, line: int = 1, col: int = 1):
        self.operand = operand
        self.line = line
        self.col = col


class Add(Node):
    __slots__ = ("terms", "signs", "line", "col")

    def __init__(self, terms: list[Node] | None = None, signs: list[int] | None = None,
                 line: int = 1, col: int = 1):
        self.terms = [] if terms is None else terms
        self.signs = [] if signs is None else signs      # +1 / -1 for each term
        self.line = line
        self.col = col


class Mul(Node):
    __slots__ = ("factors", "ops", "locs", "line", "col")

    def __init__(self, factors: list[Node] | None = None, ops: list[str] | None = None,
                 locs: list[tuple[int, int]] | None = None, line: int = 1, col: int = 1):
        self.factors = [] if factors is None else factors
        self.ops = [] if ops is None else ops            # "*" or "/" for each factor
        self.locs = [] if locs is None else locs         # (line, col) of each operator
        self.line = line
        self.col = col


class Pow(Node):
    __slots__ = ("base", "exp", "line", "col")

    def __init__(self, base: Node, exp: Node, line: int = 1, col: int = 1):
        self.base = base
        self.exp = exp
        self.line = line
        self.col = col


class Call(Node):
    __slots__ = ("name", "args", "line", "col")

    def __init__(self, name: str, args: list[Node] | None = None, line: int = 1, col: int = 1):
        self.name = name        # canonical function name ("tan" for "tg")
        self.args = [] if args is None else args
        self.line = line
        self.col = col


class Unit(Node):
    __slots__ = ("operand", "unit", "line", "col")

    def __init__(self, operand: Node, unit: str, line: int = 1, col: int = 1):
        self.operand = operand
        self.unit = unit        # "deg" or "rad"
        self.line = line
        self.col = col


class ListVal:
    """A bracketed list ``[...]``: rows of items (nodes or nested lists). Not an expression."""

    __slots__ = ("rows", "line", "col")
    __hash__ = None
    __eq__ = Node.__eq__
    __repr__ = Node.__repr__

    def __init__(self, rows: list[list], line: int = 1, col: int = 1):
        self.rows = rows
        self.line = line
        self.col = col


def where(line: int, col: int) -> str:
    return f"at column {col}" if line == 1 else f"at line {line}, column {col}"
