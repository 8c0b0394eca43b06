"""``fk --batch`` and ``ik --batch`` read in chunks and stream their output (issue 9 item 1):
plain numbers take numpy's fast path and give what the safe parser gives, the chunking does not
change a row's result, memory does not grow with the rows, and the bounds are rows, time and line
length, not bytes."""

from __future__ import annotations

import io
import json
import math
import sys

import numpy as np
import pytest
from hypothesis import given, strategies as st

from robocalc.cli import batch
from robocalc.robots import load_robot


def _configs(n_rows: int, seed: int = 0, decimals: int | None = 4) -> np.ndarray:
    rng = np.random.default_rng(seed)
    Q = rng.uniform(-180, 180, (n_rows, 6))
    Q[::7, 1] = 90.0            # cos 90° is 6e-17: the rows D-H snaps to 0 in small arrays
    Q[::5, 4] = -90.0
    return np.round(Q, decimals) if decimals is not None else Q


def _csv(Q: np.ndarray, header: bool = True, nl: str = "\n") -> str:
    rows = [",".join(repr(float(v)) for v in row) for row in Q]
    return nl.join((["q1,q2,q3,q4,q5,q6"] if header else []) + rows) + nl


def _table(out: str) -> np.ndarray:
    lines = out.strip().splitlines()
    assert lines[0].startswith("q1,")
    return np.array([[float(x) for x in ln.split(",")] for ln in lines[1:]])


def _jsonl(out: str) -> tuple[np.ndarray, np.ndarray]:
    rows = [json.loads(x) for x in out.strip().splitlines()]
    return np.array([r["q"] for r in rows]), np.array([r["T"] for r in rows])


def _fk_table(name: str, Q: np.ndarray) -> np.ndarray:
    """What fk --batch writes, from Robot.fk row by row (q in degrees as given)."""
    robot = load_robot(name)
    T = np.array([robot.fk(np.radians(q)) for q in Q])
    return np.concatenate([Q, T[:, :3, :].transpose(0, 2, 1).reshape(len(Q), 12)], axis=1)


# ---------------------------------------------------------------- fast path = safe parser


def test_fast_path_and_safe_parser_give_the_same_poses(cli, tmp_path):
    Q = _configs(300, decimals=None)
    fast = tmp_path / "fast.csv"
    fast.write_text(_csv(Q))
    # a comment line sends the chunk through csv.reader and the safe parser, row by row
    slow = tmp_path / "slow.csv"
    slow.write_text(_csv(Q).replace("\n", "\n# the same rows, read one by one\n", 1))
    a, b = cli(f"fk puma560 --batch {fast}"), cli(f"fk puma560 --batch {slow}")
    assert a.code == b.code == 0, (a.err, b.err)
    A, B = _table(a.out), _table(b.out)
    assert A.shape == B.shape == (300, 18)
    np.testing.assert_allclose(A, B, rtol=0, atol=1e-12)
    np.testing.assert_allclose(A, _fk_table("puma560", Q), rtol=1e-11, atol=1e-12)


def test_an_expression_in_one_row_gives_what_its_number_gives(cli):
    Q = _configs(20)
    text = _csv(Q, header=False)
    first = text.split("\n", 1)[0].split(",")
    first[0] = f"{float(Q[0, 0]) * math.pi / 180!r}rad"
    exprs = ",".join(first) + "\n" + text.split("\n", 1)[1]
    a, b = cli("fk puma560 --batch -", stdin=text), cli("fk puma560 --batch -", stdin=exprs)
    assert a.code == b.code == 0, (a.err, b.err)
    np.testing.assert_allclose(_table(a.out), _table(b.out), rtol=1e-12, atol=1e-12)


def test_json_lines_fast_and_row_by_row_agree(cli):
    Q = _configs(50)
    plain = "\n".join(json.dumps({"q": row}) for row in Q.tolist())
    # a string entry through the safe parser ("30deg") in the first line: the chunk goes row by row
    rows = Q.tolist()
    rows[0][2] = f"{rows[0][2]!r}deg"
    mixed = "\n".join(json.dumps({"q": row}) for row in rows)
    a, b = cli("fk puma560 --batch -", stdin=plain), cli("fk puma560 --batch -", stdin=mixed)
    assert a.code == b.code == 0, (a.err, b.err)
    (qa, Ta), (qb, Tb) = _jsonl(a.out), _jsonl(b.out)
    np.testing.assert_allclose(qa, qb, rtol=1e-12)
    np.testing.assert_allclose(Ta, Tb, rtol=0, atol=1e-12)
    np.testing.assert_allclose(qa, Q, rtol=1e-12)


def test_windows_line_ends_and_blank_lines_read_as_before(cli):
    Q = _configs(30)
    a = cli("fk puma560 --batch -", stdin=_csv(Q))
    b = cli("fk puma560 --batch -", stdin="\n\n" + _csv(Q, nl="\r\n").replace("\r\n", "\r\n\r\n", 3))
    assert a.code == b.code == 0, b.err
    np.testing.assert_array_equal(_table(a.out), _table(b.out))


# ---------------------------------------------------------------- chunks do not change a row


@pytest.mark.parametrize("rows, chunk", [(10, 3), (64, 10), (65, 10), (200, 7), (200, 64), (130, 65)])
def test_the_chunk_size_does_not_change_the_output(cli, monkeypatch, rows, chunk):
    """D-H snaps cos 90° to 0 in arrays of up to 64 entries only: a batch of at most 64 rows is
    computed whole and a larger one in chunks of more than 64, so each row is as before."""
    Q = _configs(rows)
    for form in ("csv", "jsonl"):
        ref = cli(f"fk puma560 --batch - --format {form}", stdin=_csv(Q))
        monkeypatch.setattr(batch, "CHUNK_ROWS", chunk)
        got = cli(f"fk puma560 --batch - --format {form}", stdin=_csv(Q))
        monkeypatch.setattr(batch, "CHUNK_ROWS", 10_000)
        assert ref.code == got.code == 0, got.err
        if form == "csv":
            np.testing.assert_array_equal(_table(got.out), _table(ref.out))
        else:
            for x, y in zip(_jsonl(got.out), _jsonl(ref.out)):
                np.testing.assert_array_equal(x, y)


def test_ik_batch_in_chunks_writes_what_one_chunk_writes(cli, monkeypatch):
    poses = cli("fk stanford --batch -", stdin="".join(f"{30 + i},60,0.8,40,{50 - i},20\n" for i in range(9))).out
    ref = cli("ik stanford --batch -", stdin=poses)
    monkeypatch.setattr(batch, "CHUNK_ROWS", 2)
    got = cli("ik stanford --batch -", stdin=poses)
    assert ref.code == got.code == 0
    a = [json.loads(x) for x in ref.out.splitlines()]
    b = [json.loads(x) for x in got.out.splitlines()]
    assert len(a) == len(b) == 9
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x["T"], y["T"])
        assert [s["branch"] for s in x["solutions"]] == [s["branch"] for s in y["solutions"]]
        np.testing.assert_array_equal([s["q"] for s in x["solutions"]], [s["q"] for s in y["solutions"]])


def test_ik_csv_fast_and_row_by_row_agree(cli):
    poses = cli("fk stanford --batch -", stdin="30,60,0.8,40,50,20\n10,20,0.3,30,40,50\n").out
    head, row, rest = poses.split("\n", 2)
    cells = row.split(",")
    cells[6] = f'"{cells[6]}"'                  # a quoted cell: the chunk goes through csv.reader
    quoted = "\n".join([head, ",".join(cells), rest])
    a, b = cli("ik stanford --batch -", stdin=poses), cli("ik stanford --batch -", stdin=quoted)
    assert a.code == b.code == 0, (a.err, b.err)
    x, y = ([json.loads(line) for line in r.out.splitlines()] for r in (a, b))
    assert len(x) == len(y) == 2
    for u, v in zip(x, y):
        np.testing.assert_allclose(u["T"], v["T"], rtol=0, atol=1e-12)
        np.testing.assert_allclose([s["q"] for s in u["solutions"]], [s["q"] for s in v["solutions"]], atol=1e-9)


# ---------------------------------------------------------------- streaming and the error policy


class _Stdin(io.StringIO):
    """stdin that notes how much had been written to stdout when each block was asked for."""

    def __init__(self, text: str, out: io.StringIO):
        super().__init__(text)
        self.out, self.seen = out, []

    def read(self, n=-1):
        self.seen.append(len(self.out.getvalue()))
        return super().read(n)


def test_output_is_written_while_the_input_is_still_being_read(monkeypatch):
    from robocalc.cli import main

    monkeypatch.setattr(batch, "BLOCK_CHARS", 4096)
    monkeypatch.setattr(batch, "CHUNK_ROWS", 200)
    out, err = io.StringIO(), io.StringIO()
    stdin = _Stdin(_csv(_configs(2000)), out)
    monkeypatch.setattr(sys, "stdin", stdin)
    monkeypatch.setattr(sys, "stdout", out)
    monkeypatch.setattr(sys, "stderr", err)
    assert main(["fk", "puma560", "--batch", "-"]) == 0, err.getvalue()
    monkeypatch.undo()
    assert len(out.getvalue().splitlines()) == 2001
    # output had been written before the last blocks were read: the chunks stream
    assert stdin.seen[0] == 0 and 0 < stdin.seen[len(stdin.seen) // 2] < len(out.getvalue())


def test_a_bad_row_in_a_small_batch_writes_nothing(cli):
    text = _csv(_configs(500)) + "1,2,3,4,5,six\n"
    r = cli("fk puma560 --batch -", stdin=text)
    assert r.code == 2 and r.out == ""
    assert "batch row 501, value 6" in r.err


def test_a_bad_row_far_down_stops_after_the_chunks_before_it(cli, monkeypatch):
    monkeypatch.setattr(batch, "CHUNK_ROWS", 100)
    Q = _configs(1000)
    lines = _csv(Q).splitlines()
    lines[751] = lines[751].replace(",", ",sqrt(-1)+", 1)          # row 751 (line 752)
    r = cli("fk puma560 --batch -", stdin="\n".join(lines) + "\n")
    assert r.code == 2 and "batch row 751, value 2" in r.err
    got = _table(r.out)
    assert len(got) == 699          # lines 1-700: the header and rows 1-699, the chunks before
    np.testing.assert_allclose(got, _fk_table("puma560", Q[:699]), rtol=1e-11, atol=1e-12)


def test_json_line_errors_name_their_line_beyond_the_first_chunk(cli):
    lines = [json.dumps(row) for row in _configs(12_000).tolist()]
    lines[11_000] = '{"q": [1, 2'
    r = cli("fk puma560 --batch -", stdin="\n".join(lines))
    assert r.code == 2 and "batch line 11001: not JSON" in r.err
    assert len(r.out.splitlines()) == batch.CHUNK_ROWS


def test_a_huge_integer_is_not_a_finite_number(cli):
    r = cli("fk planar-2r --batch -", stdin="[[30, 1" + "0" * 400 + "]]")
    assert r.code == 2 and "batch row 1, value 2: not a finite number" in r.err


# ---------------------------------------------------------------- bounds: rows, time, lines; not bytes


def test_csv_and_json_lines_are_not_bounded_by_size(cli, monkeypatch):
    monkeypatch.setattr(batch, "MAX_DOC_CHARS", 2000)
    monkeypatch.setattr(batch, "BLOCK_CHARS", 256)
    Q = _configs(400)
    r = cli("fk puma560 --batch -", stdin=_csv(Q))
    assert r.code == 0 and len(_table(r.out)) == 400
    r = cli("fk puma560 --batch -", stdin="\n".join(json.dumps(x) for x in Q.tolist()))
    assert r.code == 0 and len(r.out.splitlines()) == 400
    # one JSON document is parsed whole: it is bounded
    r = cli("fk puma560 --batch -", stdin=json.dumps(Q.tolist(), indent=1))
    assert r.code == 6 and "read whole" in r.err and r.out == ""


def test_a_line_longer_than_the_bound_is_refused(cli):
    r = cli("fk planar-2r --batch -", stdin="30,40\n" + "1," * 40_000 + "1\n")
    assert r.code == 6 and "batch line 2 is longer than 65536 characters" in r.err
    r = cli("fk planar-2r --batch -", stdin="30,40\n" + "1" * 70_000)      # no line break at all
    assert r.code == 6 and "batch line 2" in r.err


def test_too_many_rows_stop_the_batch(cli, monkeypatch):
    from robocalc.cli import robot

    monkeypatch.setattr(robot, "MAX_BATCH_ROWS", 250)
    monkeypatch.setattr(batch, "CHUNK_ROWS", 100)
    r = cli("fk puma560 --batch -", stdin=_csv(_configs(300)))
    assert r.code == 6 and "at most 250 configurations" in r.err
    assert len(_table(r.out)) == 199       # the complete chunks before the bound


def test_a_batch_stops_at_its_time_bound_with_complete_lines(cli, monkeypatch):
    monkeypatch.setattr(batch, "BATCH_SECONDS", 0.0)
    monkeypatch.setattr(batch, "CHUNK_ROWS", 50)
    Q = _configs(200)
    r = cli("fk puma560 --batch -", stdin=_csv(Q))
    # lines 1-50 (49 rows) wait for more than 64 rows; lines 51-100 make 99, written; then the bound
    assert r.code == 6 and "stopped after 99 rows" in r.err
    np.testing.assert_allclose(_table(r.out), _fk_table("puma560", Q[:99]), rtol=1e-11, atol=1e-12)
    poses = cli("fk stanford --batch -", stdin="30,60,0.8,40,50,20\n10,20,0.3,30,40,50\n").out
    r = cli("ik stanford --batch -", stdin=poses)
    assert r.code == 6 and "stopped after 1 rows" in r.err
    assert len(r.out.splitlines()) == 1 and json.loads(r.out)["solutions"]


def test_the_bounds_are_said_in_macedonian(cli, monkeypatch):
    monkeypatch.setattr(batch, "BATCH_SECONDS", 0.0)
    monkeypatch.setattr(batch, "CHUNK_ROWS", 50)
    r = cli("fk puma560 --batch - --lang mk", stdin=_csv(_configs(200)))
    assert r.code == 6 and "запре по 99 редови" in r.err
    r = cli("fk planar-2r --batch - --lang mk", stdin="1" * 70_000)
    assert r.code == 6 and "е подолг од 65536 знаци" in r.err


# ---------------------------------------------------------------- the angles written back


@given(st.floats(allow_nan=False, allow_infinity=False, width=64))
def test_round12_is_twelve_significant_digits_exactly(x):
    got = batch.round12(np.array([x, x * (math.pi / 180) * (180 / math.pi), -x]))
    want = [float(f"{v:.12g}") for v in (x, x * (math.pi / 180) * (180 / math.pi), -x)]
    assert got.tolist() == want and [math.copysign(1, g) for g in got] == [math.copysign(1, w) for w in want]


def test_round12_at_decades_and_halves():
    rng = np.random.default_rng(3)
    dec = np.array([10.0 ** k for k in range(-14, 36)])
    halves = (rng.integers(10 ** 11, 10 ** 12, 2000) + 0.5) / 10.0 ** rng.integers(0, 16, 2000)
    v = np.concatenate([dec, np.nextafter(dec, 0), np.nextafter(dec, np.inf), halves, -halves,
                        [0.0, -0.0, 5e-324, 1e-310, 1.7976931348623157e308]])
    assert batch.round12(v).tolist() == [float(f"{x:.12g}") for x in v.tolist()]


def test_too_many_poses_stop_the_ik_batch_after_the_chunks_before(cli, monkeypatch):
    from robocalc.cli import ik

    poses = cli("fk stanford --batch -", stdin="".join(f"{30 + i},60,0.8,40,50,20\n" for i in range(7))).out
    monkeypatch.setattr(ik, "MAX_BATCH_POSES", 4)
    monkeypatch.setattr(batch, "CHUNK_ROWS", 3)
    r = cli("ik stanford --batch -", stdin=poses)
    # lines 1-3: the header and poses 1-2, solved; lines 4-6, poses 3-5, pass the bound
    assert r.code == 6 and "at most 4 poses" in r.err
    assert len(r.out.splitlines()) == 2


def test_very_long_lines_make_smaller_chunks(cli, monkeypatch):
    monkeypatch.setattr(batch, "CHUNK_CHARS", 3000)
    monkeypatch.setattr(batch, "BLOCK_CHARS", 1000)
    pad = " " * 500
    lines = [json.dumps({"q": [30 + i, 40], "note": pad}) for i in range(100)]
    lines[90] = "{bad"
    r = cli("fk planar-2r --batch -", stdin="\n".join(lines))
    assert r.code == 2 and "batch line 91: not JSON" in r.err
    # the chunks of about 6 lines before line 91 were written (the first 64 rows wait for a 65th)
    got = [json.loads(x)["q"] for x in r.out.splitlines()]
    assert 65 <= len(got) < 90 and got == [[30.0 + i, 40.0] for i in range(len(got))]
