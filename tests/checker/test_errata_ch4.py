"""Chapter 4 in docs/errata.md and answers/book.toml (issue 11, Done when: "answers/book.toml
reproduces the chapter-4 errata"): every item of the digest's list (ch4.md §6) has an entry with the
book's text, the correction, the evidence and a command; the entries go in the order of the book;
(4.117), covered by two entries, is told once and referred to; the book's wrong printed answers are
exactly 4.2, 4.8 and 4.11."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
ERRATA = (ROOT / "docs" / "errata.md").read_text(encoding="utf-8")
_START = ERRATA.index("\n## Chapter 4\n")
_END = ERRATA.find("\n## ", _START + 1)          # the next chapter's heading (chapter 5), if any
CH4 = ERRATA[_START: _END if _END > 0 else None]

# ch4.md §6 item -> a pattern of its errata heading
ITEMS = {
    "1 example 4.2 Coriolis": r"^### Example 4\.2 — missing Coriolis",
    "2 example 4.8 bounds": r"^### Example 4\.8 — element-wise",
    "3 example 4.11 J·F": r"^### Example 4\.11 — τ = JᵀF",
    "4 example 4.9b": r"^### The second Example 4\.9 \(4\.9b\)",
    "5 (4.117)": r"^### \(4\.117\) — D_ijk",
    "6 (4.114)": r"^### \(4\.67\), \(4\.114\), \(4\.118\) — typos",
    "7 (4.118), (4.67)": r"^### \(4\.67\), \(4\.114\), \(4\.118\) — typos",
    "8 example 4.6 zero": r"^### Example 4\.6 — U434",
    "9 example 4.5 spherical": r"^### Example 4\.5 — the SCARA",
    "10 example 4.3 m₁": r"^### Example 4\.3 — \"the equations of motion of link m₁\"",
    "10 example 4.4 V_D": r"^### Example 4\.4 — \"V_D\"",
    "11 Coriolis split": r"^### \(4\.51\), \(4\.61\), \(4\.126\)",
    "12 (4.137), (4.153)": r"^### \(4\.137\), \(4\.153\), §4\.5\.1",
    "13 §4.5.1": r"^### \(4\.137\), \(4\.153\), §4\.5\.1",
    "14 numbering": r"^### Chapter 4 numbering",
    "15 notation drift": r"^### \(4\.80\)–\(4\.128\) — notation drift: \"Trag\", J_imotor and I_\(act\), T₁/T₂",
}


def _entry(pattern: str) -> str:
    m = re.search(pattern, CH4, re.M)
    assert m, pattern
    end = CH4.find("\n###", m.end())
    return CH4[m.start(): end if end > 0 else None]


@pytest.mark.parametrize("item", list(ITEMS))
def test_every_digest_item_has_an_entry_with_evidence_and_a_command(item):
    e = _entry(ITEMS[item])
    for field in ("**Book**", "**Correct**", "**Evidence**", "**Show it**", "**Key**"):
        assert f"- {field}" in e, (item, field)
    assert re.search(r"^- \*\*Show it\*\*: `robocalc [^`]+`", e, re.M), item


def test_the_entries_go_in_the_order_of_the_book():
    """By the first seed line each entry's Book field cites; the numbering, chapter-wide, is last."""
    heads = re.findall(r"^### .*$", CH4, re.M)
    firsts = []
    for h in heads[:-1]:
        book = re.search(r"^- \*\*Book\*\* \(seed lines? (\d+)", _entry(re.escape(h)), re.M)
        assert book, h
        firsts.append(int(book.group(1)))
    assert firsts == sorted(firsts), list(zip(firsts, heads))
    assert heads[-1].startswith("### Chapter 4 numbering")


def _anchor(heading: str) -> str:
    return "".join(c for c in heading.strip().lower() if c.isalnum() or c in " -_").replace(" ", "-")


def test_4_117_is_told_once_and_the_other_entry_refers_to_it():
    anchors = {_anchor(h[4:]) for h in re.findall(r"^### .*$", CH4, re.M)}
    typos, d_ijk = _entry(ITEMS["6 (4.114)"]), _entry(ITEMS["5 (4.117)"])
    links = re.findall(r"\]\(#([^)]+)\)", typos + d_ijk)
    assert len(links) == 2 and set(links) <= anchors, links
    assert "U_pjk" not in typos.split("**Correct**")[1].split("**Evidence**")[0]   # the correction once


def test_the_books_wrong_chapter_4_answers_are_4_2_4_8_4_11(cli):
    r = cli("check answers/book.toml --json")
    parts = [x for x in r.json["value"] if re.match(r"(ex|example)-4\.", x["exercise"])]
    wrong = {(x["exercise"], x["part"]) for x in parts if x["status"] not in ("correct", "missing")}
    assert wrong == {("example-4.2", "a"), ("example-4.2", "b"), ("example-4.8", "a"), ("example-4.8", "b"),
                     ("example-4.11", "a")}
    hints = {(x["exercise"], x["part"]): x.get("hint") or "" for x in parts}
    assert all("docs/errata.md#" in hints[k] for k in wrong), hints
