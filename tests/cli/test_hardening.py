"""Hostile names, faults and odd inputs, as a user meets them (issue 9)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SAMPLE = ROOT / "answers" / "samples" / "01-all-right.toml"


def _answer(sid: str, name: str = "Ana") -> bytes:
    text = SAMPLE.read_text(encoding="utf-8")
    return text.replace('id = "201001"', f'id = "{sid}"').replace('name = "Ana Petrovska"', f'name = "{name}"').encode()


# ---- item 5: a file name that is not UTF-8 does not lose the gradebook

def test_a_file_name_that_is_not_utf8_is_written_escaped(cli, tmp_path):
    d = tmp_path / "class"
    d.mkdir()
    (d / "good.toml").write_bytes(_answer("1"))
    with open(os.path.join(os.fsencode(d), b"bad\xff.toml"), "wb") as f:
        f.write(_answer("2"))
    out, jl, rep = tmp_path / "g.csv", tmp_path / "g.jsonl", tmp_path / "rep"
    r = cli(f"grade {d} --out {out} --jsonl {jl} --reports {rep}")
    assert r.code == 0, r.err
    rows = out.read_text(encoding="utf-8").splitlines()
    assert len(rows) == 3
    assert any("bad\\xff.toml" in row for row in rows)
    files = [json.loads(line)["file"] for line in jl.read_text(encoding="utf-8").splitlines()]
    assert sorted(Path(f).name for f in files) == ["bad\\xff.toml", "good.toml"]
    assert len(list(rep.iterdir())) == 2


# ---- item 9: bad input gets a clear error, not exit 70

LONG = "a" * 300


@pytest.mark.parametrize("line", [f"robots {LONG}", f"fk {LONG} 1,2", f"ik {LONG} --xy 1,2"],
                         ids=["robots", "fk", "ik"])
def test_a_robot_name_over_255_bytes_is_an_unknown_robot(cli, line):
    r = cli(line)
    assert r.code == 2, r.err
    assert "unknown robot" in r.err and "robocalc/data" not in r.err and LONG not in r.err


@pytest.mark.parametrize("line", [
    """dh q '{"value": Infinity}' a1 α1""",
    """dh 30 '{"value": Infinity}' 1 1""",
    """fk rrr '{"value": [NaN, 1, 2]}'""",
    """fk rrr '{"value": [1, -Infinity, 2]}' --json""",
])
def test_json_input_with_infinity_or_nan_is_refused(cli, line):
    r = cli(line)
    assert r.code == 2, (r.code, r.out, r.err)
    assert "not a finite number" in r.err and r.out == ""


def test_json_input_not_finite_in_macedonian(cli):
    r = cli("""fk rrr '{"value": [NaN, 1, 2]}' --lang mk""")
    assert r.code == 2 and "не е конечен број" in r.err


def test_an_integer_of_thousands_of_digits_in_an_answer_file(cli, tmp_path):
    f5, f4 = tmp_path / "d5000.toml", tmp_path / "d4000.toml"
    f5.write_text('[answers."ex-1.5"]\na = ' + "7" * 5000 + "\n")
    f4.write_text('[answers."ex-1.5"]\na = ' + "7" * 4000 + "\n")
    r = cli(f"check {f5}")
    assert r.code == 6 and "digits" in r.err and "internal" not in r.err, r.err
    r = cli(f"check {f4} --json")
    assert r.code == 1
    part = next(p for p in r.json["value"] if p["part"] == "a")
    assert part["status"] == "invalid" and "digits" in part["message"]


def _run(args, **kw):
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run([sys.executable, "-m", "robocalc", *args], env=env, capture_output=True,
                          text=True, timeout=20, **kw)


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="no /dev/full")
def test_writing_to_a_full_device_is_an_error_of_its_own():
    with open("/dev/full", "w") as full:
        env = {**os.environ, "PYTHONPATH": str(ROOT)}
        p = subprocess.run([sys.executable, "-m", "robocalc", "trans", "1", "2", "3"], env=env,
                           stdout=full, stderr=subprocess.PIPE, text=True, timeout=60)
    assert p.returncode == 2, p.stderr
    assert p.stderr.startswith("robocalc: error: cannot write the output") and p.stderr.count("\n") == 1


def test_a_closed_pipe_is_quiet():
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    p = subprocess.Popen([sys.executable, "-m", "robocalc", "trans", "1", "2", "3"], env=env,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    p.stdout.close()                     # the reader left before anything was written
    err = p.stderr.read().decode()
    assert p.wait(timeout=60) == 0 and err == "", err


def test_exercise_show_of_a_huge_id_is_a_short_error(cli):
    r = cli(["exercise", "show", "x at column 1" * 1500, "--lang", "mk"])
    assert r.code == 2 and "Traceback" not in r.err
    assert "нема задача" in r.err and len(r.err) < 300


# ---- item 10: FIFOs, links and empty files

@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs")
def test_at_fifo_is_refused_without_waiting():
    import tempfile

    with tempfile.TemporaryDirectory() as d:
        fifo = os.path.join(d, "f")
        os.mkfifo(fifo)
        p = _run(["quat", "inv", f"@{fifo}"])         # blocked forever before
    assert p.returncode == 2 and "not a regular file" in p.stderr, p.stderr


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs")
def test_links_devices_fifos_and_empty_files_in_a_graded_folder_are_reported(cli, tmp_path):
    d = tmp_path / "class"
    d.mkdir()
    (d / "good.toml").write_bytes(_answer("1"))
    os.symlink("loop1.toml", d / "loop2.toml")
    os.symlink("loop2.toml", d / "loop1.toml")
    os.symlink("nothing.toml", d / "dangling.toml")
    if os.path.exists("/dev/null"):
        os.symlink("/dev/null", d / "device.toml")
    os.mkfifo(d / "fifo.toml")
    (d / "empty.toml").write_bytes(b"")
    out = tmp_path / "g.csv"
    r = cli(f"grade {d} --out {out} --jsonl {tmp_path / 'g.jsonl'}")
    assert r.code == 1, r.err
    rows = {Path(json.loads(line)["file"]).stem: json.loads(line)
            for line in (tmp_path / "g.jsonl").read_text().splitlines()}
    assert rows["good"]["status"] == "correct"
    assert "loop" in rows["loop1"]["error"] and "loop" in rows["loop2"]["error"]
    assert "link to nothing" in rows["dangling"]["error"]
    assert "not a regular file" in rows["fifo"]["error"]
    if "device" in rows:
        assert "not a regular file" in rows["device"]["error"]
    assert rows["empty"]["status"] == "invalid" and "empty" in rows["empty"]["error"]


def test_check_of_an_empty_answer_file_says_empty(cli, tmp_path):
    f = tmp_path / "e.toml"
    f.write_text("\n  \n")
    r = cli(f"check {f}")
    assert r.code == 1 and "is empty: no answers" in r.err


# ---- item 11: --out replaces only a regular file, and is written with the user's umask

def _class(tmp_path) -> Path:
    d = tmp_path / "class"
    d.mkdir(exist_ok=True)
    (d / "a.toml").write_bytes(_answer("1"))
    return d


@pytest.mark.parametrize("target", ["symlink", "fifo", "folder"])
def test_out_that_is_not_a_regular_file_is_refused(cli, tmp_path, target):
    d = _class(tmp_path)
    real = tmp_path / "real.csv"
    real.write_text("keep me\n")
    out = tmp_path / "out.csv"
    if target == "symlink":
        os.symlink(real, out)
    elif target == "fifo":
        if not hasattr(os, "mkfifo"):
            pytest.skip("no FIFOs")
        os.mkfifo(out)
    else:
        out.mkdir()
    r = cli(f"grade {d} --out {out}")
    assert r.code == 2 and "not a regular file" in r.err and "not replaced" in r.err, r.err
    assert real.read_text() == "keep me\n"
    assert out.is_symlink() if target == "symlink" else True
    assert not any(p.name.endswith(".tmp") for p in tmp_path.iterdir())


def test_the_gradebook_is_written_with_the_users_umask(cli, tmp_path):
    d = _class(tmp_path)
    out = tmp_path / "g.csv"
    old = os.umask(0o022)
    try:
        r = cli(f"grade {d} --out {out}")
    finally:
        os.umask(old)
    assert r.code == 0, r.err
    assert out.stat().st_mode & 0o777 == 0o644
    os.chmod(out, 0o640)                  # a file replaced keeps its permissions
    r = cli(f"grade {d} --out {out}")
    assert out.stat().st_mode & 0o777 == 0o640


# ---- item 12: control characters, bidi and markup from files are escaped in every output

HOSTILE_ID = "[/]<script>alert(1)</script>\u202eabc"
HOSTILE_NAME = "\x1b[2J<b>*Ana*</b> [x](http://evil)"


def _hostile_class(tmp_path) -> Path:
    d = tmp_path / "class"
    d.mkdir()
    text = SAMPLE.read_text(encoding="utf-8").replace('id = "201001"', 'id = "[/]<script>alert(1)</script>\\u202eabc"')
    text = text.replace('name = "Ana Petrovska"', 'name = "\\u001b[2J<b>*Ana*</b> [x](http://evil)"')
    (d / "m.toml").write_text(text, encoding="utf-8")
    (d / "e\x1b[2Jv\u202eabc.toml").write_bytes(_answer("2"))
    return d


def _no_raw(text: str) -> None:
    assert "\x1b" not in text and "\u202e" not in text


def test_hostile_names_are_escaped_in_csv_jsonl_and_reports(cli, tmp_path):
    d = _hostile_class(tmp_path)
    out, jl, rep, summ = tmp_path / "g.csv", tmp_path / "g.jsonl", tmp_path / "rep", tmp_path / "s.csv"
    r = cli(f"grade {d} --out {out} --jsonl {jl} --reports {rep} --summary {summ}")
    assert r.code == 0, r.err
    for f in (out, jl, summ, *rep.iterdir()):
        _no_raw(f.read_text(encoding="utf-8"))
    _no_raw(r.err)
    csv_text = out.read_text(encoding="utf-8")
    assert "\\x1b[2Jv\\u202eabc.toml" in csv_text and "\\u202eabc" in csv_text
    reports = "".join(p.read_text(encoding="utf-8") for p in rep.iterdir())
    heading = next(line for line in reports.splitlines() if "script" in line)
    assert "<script>" not in heading and "<b>" not in heading and "[x](http" not in heading
    assert "\\<script\\>" in heading and "\\[x\\]" in heading and "\\*Ana\\*" in heading


def test_check_of_a_hostile_student_id_is_shown_escaped(cli, tmp_path):
    d = _hostile_class(tmp_path)
    r = cli(f"check {d / 'm.toml'}")                # '[/]' was a rich MarkupError: exit 70
    assert r.code == 0, r.err
    assert "[/]<script>" in r.out
    _no_raw(r.out + r.err)
    f = next(p for p in d.iterdir() if p.name.startswith("e"))
    r = cli(["check", str(f), "--json"])
    assert r.code == 0 and "\\x1b[2Jv\\u202eabc.toml" in r.json["title"]
    _no_raw(r.out)


# ---- item 8: workers die with grade; every output of a run is renamed together, last

def _children(pid: int) -> list[int]:
    out = []
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                with open(f"/proc/{d}/stat") as f:
                    stat = f.read()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                out.append(int(d))
    return out


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


@pytest.mark.skipif(not os.path.isdir("/proc/self") or not sys.platform.startswith("linux"), reason="reads /proc")
@pytest.mark.parametrize("sig", ["SIGKILL", "SIGTERM"])
def test_grade_workers_die_with_their_parent(tmp_path, sig):
    import signal
    import time

    key = (ROOT / "answers" / "key.toml").read_bytes()
    d = tmp_path / "class"
    d.mkdir()
    for i in range(40):
        (d / f"s{i}.toml").write_bytes(key.replace(b'id = "key"', f'id = "s{i}"'.encode()))
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    p = subprocess.Popen([sys.executable, "-m", "robocalc", "grade", str(d), "--out", str(tmp_path / "g.csv"),
                          "--jobs", "2"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    kids: list[int] = []
    try:
        deadline = time.monotonic() + 15
        while len(kids) < 2 and time.monotonic() < deadline and p.poll() is None:
            kids = _children(p.pid)
            time.sleep(0.05)
        assert len(kids) >= 2, "no workers started"
        time.sleep(0.3)                    # the workers are past their start
        p.send_signal(getattr(signal, sig))
        p.wait(timeout=10)
        deadline = time.monotonic() + 5
        while any(_alive(k) for k in kids) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not [k for k in kids if _alive(k)], "orphaned workers"
    finally:
        if p.poll() is None:
            p.kill()
        for k in kids:                     # never leave one behind, even when the test fails
            if _alive(k):
                with __import__("contextlib").suppress(OSError):
                    os.kill(k, signal.SIGKILL)


def test_outputs_of_a_run_are_renamed_together(cli, tmp_path):
    d = _class(tmp_path)
    out, jl = tmp_path / "g.csv", tmp_path / "g.jsonl"
    out.write_text("old\n")
    jl.write_text("old\n")
    blocker = tmp_path / "reports"
    blocker.write_text("a file where the reports folder should be\n")
    r = cli(f"grade {d} --out {out} --jsonl {jl} --summary {tmp_path / 's.csv'} --reports {blocker / 'r'}")
    assert r.code == 2, r.err
    assert out.read_text() == "old\n" and jl.read_text() == "old\n"     # the CSV was new before
    assert not (tmp_path / "s.csv").exists()
    assert not [p for p in tmp_path.rglob(".*.tmp")]


# ---- item 7: --exact and --symbolic work has a deadline (exit 6, and what to do instead)

S8 = "sin(sin(sin(sin(sin(sin(sin(sin(1))))))))"


@pytest.mark.skipif(not hasattr(__import__("signal"), "setitimer"), reason="POSIX timers")
@pytest.mark.parametrize("args,flag", [
    (["rot", "x", S8, "--exact"], "--exact"),
    (["coords", "spherical", "--inverse", f"{S8},1,1", "--exact"], "--exact"),
    (["fk", "--dh", "; ".join(f"q d{i} l{i} 30" for i in range(1, 11)), "--symbolic"], "--symbolic"),
], ids=["rot", "coords", "fk-symbolic"])
def test_exact_and_symbolic_work_stops_at_its_deadline(args, flag):
    env = {**os.environ, "PYTHONPATH": str(ROOT), "ROBOCALC_EXACT_SECONDS": "1"}
    p = subprocess.run([sys.executable, "-m", "robocalc", *args], env=env, capture_output=True,
                       text=True, timeout=30)                      # each ran past 30 s before
    assert p.returncode == 6, p.stderr
    assert "took longer than 1 s of CPU" in p.stderr and f"leave out {flag}" in p.stderr
    assert p.stderr.count("\n") == 1 and p.stdout == ""
