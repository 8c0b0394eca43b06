"""Issue 8 item 17: the demo says its failures are deliberate; pyproject uses the SPDX licence form."""

import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_demo_says_the_sample_mistakes_are_deliberate():
    text = (ROOT / "scripts" / "demo.sh").read_text(encoding="utf-8")
    grade_at = text.index('"$RC" grade answers/samples')
    assert "deliberate mistakes" in text[grade_at:]


def test_pyproject_licence_is_an_spdx_string():
    # the table form `license = { text = ... }` is deprecated: setuptools warns on every install
    data = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    assert data["project"]["license"] == "MIT"
    req = [r for r in data["build-system"]["requires"] if r.startswith("setuptools")]
    assert req == ["setuptools>=77"]   # the first setuptools that reads the SPDX form
