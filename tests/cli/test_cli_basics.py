"""The command-line frame itself: help, version, usage errors, global flags anywhere."""

import pytest

from robocalc.cli.options import hoist_global_flags


def test_version(cli):
    r = cli("--version")
    assert r.code == 0 and r.out.startswith("robocalc ")


def test_help_lists_global_options(cli):
    r = cli("--help")
    assert r.code == 0
    for flag in ("--json", "--precision", "--exact", "--steps", "--lang", "--rad"):
        assert flag in r.out


def test_unknown_command_is_one_line_usage_error(cli):
    r = cli("no-such-command")
    assert r.code == 2
    assert r.err.count("\n") == 1 and "Traceback" not in r.err


def test_flags_are_hoisted_from_anywhere():
    assert hoist_global_flags(["rpy", "M", "--json", "--precision", "3"]) == [
        "--json", "--precision", "3", "rpy", "M"]
    assert hoist_global_flags(["rpy", "--lang=mk", "M"]) == ["--lang=mk", "rpy", "M"]
    assert hoist_global_flags(["x", "--", "--json"]) == ["x", "--", "--json"]


def test_bad_language_is_usage_error(cli):
    r = cli("trans 1 2 3 --lang fr")
    assert r.code == 2 and r.err == "robocalc: error: unknown language 'fr': choose one of en, mk\n"


def test_errors_in_macedonian(cli):
    r = cli("--lang mk rpy '[1 0 0; 0 1 0; 0 0 1'")
    assert r.code == 2 and r.err == "robocalc: грешка: незатворена заграда '[' во колона 1\n"
    r = cli("trans 1 2 3x --lang mk")
    assert "имплицитно множење: напишете 3*x во колона 2" in r.err
    r = cli("nosuch --lang mk")
    assert r.code == 2 and "нема команда 'nosuch'" in r.err
    # a plain English message (no code) stays English rather than being mangled; a code renders
    # in the language asked for (no translation by pattern: robocalc.i18n.translate_message is gone)
    from robocalc import i18n, messages
    from robocalc.errors import ParseError
    from robocalc.core.notes import note
    assert messages.render("something new", "mk") == "something new"
    e = ParseError(note("parse.unexpected", token=")"), column=7)
    assert messages.render(e.note, "en") == str(e) == "unexpected ')' at column 7"
    assert messages.render(e.note, "mk") == "неочекувано ')' во колона 7"
    assert not hasattr(i18n, "translate_message")


def test_errors_in_macedonian_from_the_environment(cli, monkeypatch):
    monkeypatch.setenv("ROBOCALC_LANG", "mk")
    r = cli("rpy '[1 0; 0 1 0]'")
    assert "редот 2 има 3 елементи, а се очекуваат 2" in r.err


def test_a_branch_of_a_solution_set_pipes_on(cli):
    """`-#N` picks the N-th branch of a piped solutions JSON (and says how when it is missing)."""
    import numpy as np

    M = "[-0.1268 -0.78 0.6124; 0.9268 0.1268 0.3535; -0.3535 0.6124 0.7071]"
    sols = cli(f"euler '{M}' --json")
    assert sols.code == 0 and sols.json["kind"] == "solutions" and len(sols.json["value"]) == 2
    for n in (1, 2):
        r = cli("convert euler matrix -#%d --json" % n, stdin=sols.out)
        assert r.code == 0
        # both branches are the same rotation: each rebuilds the (rounded) matrix
        assert np.allclose(r.json["value"], eval_matrix(M), atol=2e-3)
    r = cli("convert euler matrix -", stdin=sols.out)
    assert r.code == 2 and "-#N" in r.err
    r = cli("convert euler matrix -#3", stdin=sols.out)
    assert r.code == 2 and "2 solution(s)" in r.err
    r = cli("inverse -#1", stdin=cli("trans 1 2 3 --json").out)
    assert r.code == 2 and "not one" in r.err


def test_ik_branch_pipes_back_into_fk(cli):
    import numpy as np

    T = cli("fk puma560 10,20,30,40,50,60 --json")
    branches = cli("ik puma560 - --json", stdin=T.out)
    assert branches.code == 0
    for n in range(1, len(branches.json["value"]) + 1):
        again = cli(f"fk puma560 -#{n} --json", stdin=branches.out)
        assert again.code == 0 and np.allclose(again.json["value"], T.json["value"], atol=1e-9)


def eval_matrix(text):
    from robocalc.parsing import parse_matrix

    return parse_matrix(text)


# ---- issue 8 item 14: with --json an error is one JSON object on stderr

def _json_error(r):
    import json

    assert r.out == "" and r.err.count("\n") == 1, r.err
    return json.loads(r.err)


def test_json_parse_error_is_an_object_with_its_column(cli):
    r = cli("rpy '1+)' --json")
    assert r.code == 2
    assert _json_error(r) == {"error": "unexpected ')' at column 3", "code": "parse.unexpected",
                              "exit": 2, "column": 3}


def test_json_usage_error_is_an_object(cli):
    r = cli("--json no-such-command")
    obj = _json_error(r)
    assert r.code == 2 and obj["exit"] == 2 and obj["code"] == "cli.no_such_command"
    assert "no-such-command" in obj["error"] and "column" not in obj


def test_json_no_solution_error_is_in_the_current_language(cli):
    r = cli("ik planar-2r --xy 5,5 --json --lang mk")
    obj = _json_error(r)
    assert r.code == 4 and obj["exit"] == 4 and obj["code"] == "ik.reach_beyond"
    assert obj["error"].startswith("целта е надвор од дофатот")


def test_text_errors_stay_text_without_json(cli):
    r = cli("rpy '1+)'")
    assert r.err == "robocalc: error: unexpected ')' at column 3\n"


# ---- issue 8 item 18: shell completion is offered

def test_shell_completion_is_offered(cli):
    r = cli("--help")
    assert "--install-completion" in r.out and "--show-completion" in r.out
    r = cli("--show-completion bash")
    assert r.code == 0 and "_ROBOCALC_COMPLETE" in r.out and "complete " in r.out


@pytest.mark.parametrize("shell,marker", [("bash", "complete "), ("zsh", "#compdef robocalc"),
                                          ("fish", "complete --command robocalc")])
def test_a_named_shell_is_used_where_none_can_be_detected(cli, monkeypatch, shell, marker):
    """Typer's --show-completion detects the parent shell and ignored the name typed: where no
    shell is a parent (a CI runner, `cmd &` detached) it printed "Shell  not supported"."""
    import typer._completion_shared as shared

    monkeypatch.setattr(shared, "_get_shell_name", lambda: None)
    r = cli(f"--show-completion {shell}")
    assert r.code == 0 and "_ROBOCALC_COMPLETE" in r.out and marker in r.out, (r.out[:200], r.err)


def test_shell_completion_completes_commands(cli, monkeypatch):
    monkeypatch.setenv("_ROBOCALC_COMPLETE", "complete_bash")
    monkeypatch.setenv("COMP_WORDS", "robocalc rp")
    monkeypatch.setenv("COMP_CWORD", "1")
    r = cli([])
    assert r.code == 0 and "rpy" in r.out.split()
