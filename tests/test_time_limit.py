"""robocalc.errors.time_limit: the one time bound (checker answers, --exact/--symbolic work)."""

import signal
import time

import pytest

from robocalc.errors import LimitError, time_limit


def _burn(seconds: float) -> None:
    t0 = time.process_time()
    while time.process_time() - t0 < seconds:
        pass


class _Slow:
    """An object whose finaliser burns CPU: a signal arriving there raises inside __del__, where
    Python only reports the exception and drops it."""

    def __del__(self):
        _burn(0.019)


@pytest.mark.filterwarnings("ignore::pytest.PytestUnraisableExceptionWarning")   # the dropped signal
def test_a_signal_swallowed_by_a_finaliser_does_not_end_the_bound():
    # 95 % of the block's time is spent in __del__: the first signal is almost surely dropped
    # there (with a one-shot timer the block then ran to its end: the CI flake of
    # test_time_limit_is_exit_6); the timer repeats, so a later signal stops the block
    t0 = time.process_time()
    with pytest.raises(LimitError):
        with time_limit(0.05, lambda: LimitError("stopped"), cpu=True):
            while time.process_time() - t0 < 10:
                _Slow()             # dropped at once: its __del__ runs here
                _burn(0.001)
    assert time.process_time() - t0 < 10


def test_no_signal_is_left_armed_after_the_block():
    with time_limit(5, lambda: LimitError("stopped"), cpu=True):
        assert signal.getitimer(signal.ITIMER_PROF)[0] > 0
    assert signal.getitimer(signal.ITIMER_PROF) == (0.0, 0.0)
    with pytest.raises(LimitError):
        with time_limit(0.02, lambda: LimitError("stopped"), cpu=True):
            _burn(1)
    assert signal.getitimer(signal.ITIMER_PROF) == (0.0, 0.0)


def test_an_enclosing_bound_is_restored_with_what_is_left_of_it():
    with time_limit(5, lambda: LimitError("outer"), cpu=True):
        with time_limit(1, lambda: LimitError("inner"), cpu=True):
            pass
        left = signal.getitimer(signal.ITIMER_PROF)[0]
        assert 0 < left <= 5.1          # the kernel rounds the timer to its tick
        # a looser inner bound runs under the outer one: it stops the block all the same
        t0 = time.process_time()
        with pytest.raises(LimitError):
            with time_limit(60, lambda: LimitError("inner"), cpu=True):
                _burn(30)
        assert time.process_time() - t0 < 6
