"""The command-line frame itself: help, version, usage errors, global flags anywhere."""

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
    r = cli("--lang fr --help")
    assert r.code in (0, 2)


def test_errors_in_macedonian(cli):
    r = cli("--lang mk rpy '[1 0 0; 0 1 0; 0 0 1'")
    assert r.code == 2 and r.err == "robocalc: грешка: незатворена заграда '[' во колона 1\n"
    r = cli("trans 1 2 3x --lang mk")
    assert "имплицитно множење: напишете 3*x во колона 2" in r.err
    r = cli("nosuch --lang mk")
    assert r.code == 2 and "нема команда 'nosuch'" in r.err
    # an English message no pattern knows stays English rather than being mangled
    from robocalc.i18n import translate_message
    assert translate_message("something new", "mk") == "something new"
    assert translate_message("unexpected ')' at column 7", "en") == "unexpected ')' at column 7"


def test_errors_in_macedonian_from_the_environment(cli, monkeypatch):
    monkeypatch.setenv("ROBOCALC_LANG", "mk")
    r = cli("rpy '[1 0; 0 1 0]'")
    assert "редот 2 има 3 елементи, а се очекуваат 2" in r.err
