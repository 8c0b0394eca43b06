"""Chapter 3 in docs/errata.md and answers/book.toml (issue 10, Done when: "answers/book.toml
reproduces the chapter-3 errata"): every item of the digest's list (ch3.md §6) has an entry with
the book's text, the correction, the evidence and a command; each command, run as a user types it,
shows what the entry claims; and the book's printed chapter-3 answers grade correct (the chapter's
errors are in formulas and prose, not in printed numbers)."""

from __future__ import annotations

import pytest
from errata_check import assert_complete, book_parts, entry, show_it

# ch3.md §6 (and ch3-review.md) item -> a pattern of its errata heading
ITEMS = {
    "(3.108) sign": r"^### \(3\.108\)",
    "(3.135) pseudo-inverse": r"^### \(3\.135\)",
    "§3.9 convention": r"^### §3\.9, Example 3\.15 — D = J·D_q",
    "§3.9 / 3.15 equation references": r"^### Example 3\.15 and §3\.9 — equation references",
    "exercise 3.2 dn_z": r"^### Exercise 3\.2 — dn_z",
    "exercise 3.5 seven-row J and p_y": r"^### Exercise 3\.5 — J printed with seven rows.*p_y",
    "the second 3.7": r"^### Exercises 3\.7 — two exercises",
    "3.7a frames": r"^### Exercise 3\.7 \(the first of the two\) — the frames are Craig's modified D-H",
    "3.16 label": r"^### Example 3\.16 — \"\(3\.127\) gives dθ4\"",
    "3.17 prose: the deleted row": r"^### Example 3\.17 — the z row is deleted",
    "3.17 prose: (3.141)": r"^### \(3\.141\), Example 3\.17",
    "3.8 column sums": r"^### Example 3\.8 — ",
    "(3.54) Λ": r"^### \(3\.54\) — dT = Λ·T",
    "3.4 singular E_R": r"^### Example 3\.4 — E_R",
}


@pytest.mark.parametrize("item", list(ITEMS))
def test_every_digest_item_has_an_entry_with_evidence_and_a_command(item):
    assert_complete(entry(ITEMS[item]), item)


# what each command shows, in its JSON (a number or a named note), as the entry says
CLAIMS = {
    "(3.108) sign": lambda o: "(3.108) sign corrected" in o["title"],
    "(3.135) pseudo-inverse": lambda o: any("Jᵀ(JJᵀ)⁻¹" in n and "not (3.135)" in n for n in o["notes"]),
    "§3.9 convention": lambda o: any("recipe 'exact'" in n for n in o["notes"])
    and o["value"]["fk_error"]["value"][1] < o["value"]["fk_error"]["value"][0] / 100,
    "exercise 3.2 dn_z": lambda o: o["meta"]["misprint"] is not None
    and any("dn_z" in n and "0.00515" in n for n in o["notes"]),
    "exercise 3.5 seven-row J and p_y": lambda o: abs(o["value"]["T_new"]["value"][1][3] - 15.043301) < 1e-5,
    "the second 3.7": lambda o: any("not auto-gradable" in n for n in o["notes"]),
    "3.7a frames": lambda o: o["meta"]["det"] == "-S5",
    "3.16 label": lambda o: any("(3.128)" in n and "gives θ̇2" in n for n in o["notes"]),
    "3.17 prose: the deleted row": lambda o: not [r for r in o["value"] if r["kind"] in ("joint", "surface")]
    and any("--rows dx,dy" in n for n in o["notes"]),
    "3.17 prose: (3.141)": lambda o: o["meta"]["rank"] == 1 and abs(o["value"][0][0]) > 0.1,
    "3.4 singular E_R": lambda o: any("sin θ = 0" in n for n in o["notes"]),
}


@pytest.mark.parametrize("item", list(CLAIMS))
def test_the_command_of_each_entry_shows_it(cli, item):
    line = show_it(entry(ITEMS[item]))
    r = cli(line + " --json")
    assert r.code == 0, (line, r.err)
    assert CLAIMS[item](r.json), line


def test_the_books_printed_chapter_3_answers_grade_correct(cli):
    parts = book_parts(cli, 3)
    answered = {x["exercise"] for x in parts if x["status"] != "missing"}
    # every worked example that prints an answer (3.16 prints formulas only)
    assert answered == {f"example-3.{i}" for i in range(1, 18) if i != 16}
    wrong = [(x["exercise"], x["part"], x["status"]) for x in parts if x["status"] not in ("correct", "missing")]
    assert not wrong
