"""Exceptions with the exit code the command line reports for them.

Exit codes (documented in the README):

==== =====================================================================
0    success (``check``/``grade``: every answer correct)
1    ``check``/``grade``: some answer not correct (incorrect, partial, missing, invalid)
2    bad input or usage: unparsable value, wrong shape, unknown option, unreadable file
     or an output that cannot be written (a full disk; a closed pipe is exit 0, quiet)
3    a value of the wrong mathematical kind: not a rotation, not a rigid transform,
     not a valid frame (use ``--force`` to go on with the book's rounded numbers)
4    no solution: target out of reach, no inverse-kinematics solution found
5    singular configuration where a unique answer is required
6    a resource bound was hit (time or size limit; --exact/--symbolic work: 10 s of CPU, or
     ROBOCALC_EXACT_SECONDS)
70   internal error (a bug: please report it; ``ROBOCALC_DEBUG=1`` shows the traceback)
==== =====================================================================
"""

from __future__ import annotations

import contextlib

EXIT_OK = 0
EXIT_NOT_ALL_CORRECT = 1
EXIT_BAD_INPUT = 2
EXIT_INVALID_VALUE = 3
EXIT_NO_SOLUTION = 4
EXIT_SINGULAR = 5
EXIT_LIMIT = 6
EXIT_INTERNAL = 70


class RobocalcError(Exception):
    """Base class: ``str(err)`` is the one-line message shown to the user.

    Raised with a :class:`robocalc.core.notes.Note` (a code and fields), the message is rendered
    in the user's language by the CLI; ``str(err)`` is its English text."""

    exit_code = EXIT_BAD_INPUT

    @property
    def note(self):
        """The Note this error was raised with, or None (a plain English message)."""
        from robocalc.core.notes import Note

        first = self.args[0] if self.args else None
        return first if isinstance(first, Note) else None

    def __str__(self) -> str:
        n = self.note
        return str(n) if n is not None else super().__str__()


class InputError(RobocalcError, ValueError):
    """Input text that cannot be parsed or has the wrong shape (exit 2)."""

    exit_code = EXIT_BAD_INPUT


def at(what, line: int | None, column: int | None):
    """``what`` (a Note) placed at a position: "<what> at [line L, ]column C" (a Note)."""
    from robocalc.core.notes import note

    if column is None:
        return what
    if line is None or line == 1:
        return note("parse.at_column", what=what, col=column)
    return note("parse.at_line_column", what=what, line=line, col=column)


class ParseError(InputError):
    """A syntax error at a known position; the message names the column.

    Raised with a Note (``ParseError(note("parse.unexpected", token=")"), column=7)``), the
    position and the hint are notes too: "unexpected ')' at column 7" / "... во колона 7".
    ``reason`` is the English text of the error without its position."""

    def __init__(self, message, column: int | None = None, text: str | None = None, *,
                 line: int = 1, hint=None):
        from robocalc.core.notes import Note, note

        self.column = column
        self.text = text
        self.line = line
        self.reason = str(message)
        self.hint = None if hint is None else str(hint)
        if isinstance(message, Note):
            full = at(message, line, column)
            if hint is not None:
                full = note("parse.hinted", what=full, hint=hint)
            super().__init__(full)
        else:
            super().__init__(f"{message} at column {column}" if column is not None else message)


class LimitError(InputError):
    """Input beyond a safety bound (size, nesting, exponent, time) (exit 6)."""

    exit_code = EXIT_LIMIT


class InvalidValueError(RobocalcError, ValueError):
    """Well-formed input of the wrong mathematical kind (exit 3), e.g. not a rotation."""

    exit_code = EXIT_INVALID_VALUE


class NotARotationError(InvalidValueError):
    """A matrix given where a rotation is required; carries the orthonormality error and det."""

    def __init__(self, message: str, orthonormality_error: float | None = None,
                 det: float | None = None):
        self.orthonormality_error = orthonormality_error
        self.det = det
        super().__init__(message)


class NoSolutionError(RobocalcError):
    """No solution exists (out of reach) or none was found (exit 4)."""

    exit_code = EXIT_NO_SOLUTION


class SingularError(RobocalcError):
    """A singular configuration where a unique answer is needed (exit 5)."""

    exit_code = EXIT_SINGULAR


# ---------------------------------------------------------------- the one time bound

#: a time bound's signal repeats this often after the bound, until the block has stopped
RETRY_SECONDS = 0.05


class _Timeout(BaseException):
    """Raised by the timer's signal inside a :func:`time_limit` block. Not an Exception, so that no
    ``except Exception`` inside the block (sympy has some) swallows it."""


@contextlib.contextmanager
def time_limit(seconds: float | None, error, *, cpu: bool = False):
    """Raise ``error()`` (a :class:`LimitError`) if the block runs longer than ``seconds``.

    The one time bound of robocalc: the checker's per-answer bound and the deadline of the
    command line's ``--exact`` / ``--symbolic`` work. ``setitimer``, so in the main thread on
    POSIX only (elsewhere the size bounds are the only limit): wall-clock time (SIGALRM), or with
    ``cpu`` the process's CPU time (SIGPROF: a loaded machine does not shorten the bound). An
    enclosing bound that is tighter stays in force, a looser one is restored after the block.
    """
    import signal
    import threading

    usable = (seconds and seconds > 0 and hasattr(signal, "setitimer")
              and threading.current_thread() is threading.main_thread())
    if not usable:
        yield
        return
    import time

    timer, signum = ((signal.ITIMER_PROF, signal.SIGPROF) if cpu else
                     (signal.ITIMER_REAL, signal.SIGALRM))
    outer = signal.getitimer(timer)[0]
    if outer and outer <= seconds:
        # an enclosing bound is tighter: run under it
        try:
            yield
        except _Timeout:
            raise error() from None
        return

    ended = []

    def on_alarm(signum, frame):
        if not ended:
            raise _Timeout()

    clock = time.process_time if cpu else time.monotonic
    start = clock()
    old = signal.signal(signum, on_alarm)
    # the timer repeats: a signal that arrives while Python runs a __del__ or a weakref
    # callback (sympy's caches have some) raises there, where the exception is only
    # reported and dropped; the next one, RETRY_SECONDS later, stops the block
    signal.setitimer(timer, seconds, RETRY_SECONDS)
    try:
        yield
    except _Timeout:
        ended.append(True)
        raise error() from None
    finally:
        ended.append(True)
        signal.setitimer(timer, 0)
        signal.signal(signum, old)
        if outer:
            signal.setitimer(timer, max(outer - (clock() - start), 1e-3), RETRY_SECONDS)
