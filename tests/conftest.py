"""Shared test fixtures: run the command line in-process exactly as a user types it."""

from __future__ import annotations

import io
import json
import os
import shlex
import sys
from dataclasses import dataclass

import pytest
from hypothesis import settings

# Deterministic property tests under CI (and by default); `HYPOTHESIS_PROFILE=dev` explores.
settings.register_profile("ci", derandomize=True, deadline=None, max_examples=100, print_blob=True)
settings.register_profile("dev", deadline=None, max_examples=200)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


@dataclass
class CliResult:
    code: int
    out: str
    err: str

    @property
    def json(self):
        return json.loads(self.out)


def run_cli(line: str | list[str], stdin: str = "") -> CliResult:
    """Run ``robocalc <line>`` in-process; ``line`` is split like a POSIX shell would."""
    from robocalc.cli import main

    argv = shlex.split(line) if isinstance(line, str) else list(line)
    old = sys.stdin, sys.stdout, sys.stderr
    out, err = io.StringIO(), io.StringIO()
    sys.stdin, sys.stdout, sys.stderr = io.StringIO(stdin), out, err
    try:
        code = main(argv)
    finally:
        sys.stdin, sys.stdout, sys.stderr = old
        # a real run ends with its process: its --lang and shared options must not reach the next test
        from robocalc import i18n
        from robocalc.cli import options

        i18n.set_lang(None)
        options.current = options.Options()
    return CliResult(code, out.getvalue(), err.getvalue())


@pytest.fixture
def cli():
    """``cli("rpy '[...]' --json")`` -> CliResult(code, out, err)."""
    return run_cli
