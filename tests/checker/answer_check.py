"""Grade an answer file through the CLI as a student runs `robocalc check` (shared by the checker tests)."""

from __future__ import annotations

from robocalc.checker.answers import dump_answer_file


def _check(cli, tmp_path, answers, *extra):
    f = tmp_path / "answers.toml"
    f.write_text(dump_answer_file(answers, {"id": "s1"}), encoding="utf-8")
    r = cli(f"check {f} --json " + " ".join(extra))
    return r, {(p["exercise"], p["part"]): p for p in r.json["value"]}
