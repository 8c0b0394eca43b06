"""What every chapter's errata test needs of docs/errata.md and answers/book.toml: the chapter's
section, an entry by its heading, the entry's fields and its `Show it` command, and the book's
printed answers graded (imported by its plain name, like answer_check)."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
ERRATA = (ROOT / "docs" / "errata.md").read_text(encoding="utf-8")

#: the fields of an entry (docs/architecture.md, "Errata entry format")
FIELDS = ("**Book**", "**Correct**", "**Evidence**", "**Show it**", "**Key**")


def chapter(n: int) -> str:
    """The section ``## Chapter n`` of docs/errata.md, up to the next chapter's heading."""
    start = ERRATA.index(f"\n## Chapter {n}\n")
    end = ERRATA.find("\n## ", start + 1)
    return ERRATA[start: end if end > 0 else None]


def entry(pattern: str, text: str = ERRATA) -> str:
    """The entry whose heading matches ``pattern`` (a regex anchored with ^), to the next heading."""
    m = re.search(pattern, text, re.M)
    assert m, pattern
    end = text.find("\n##", m.end())
    return text[m.start(): end if end > 0 else None]


def show_it(e: str) -> str:
    """The entry's command, without the leading ``robocalc``."""
    m = re.search(r"^- \*\*Show it\*\*: `robocalc ([^`]+)`", e, re.M)
    assert m, e[:80]
    return m.group(1)


def assert_complete(e: str, item: str) -> None:
    """The entry has every field and a runnable command."""
    for field in FIELDS:
        assert f"- {field}" in e, (item, field)
    assert show_it(e), item


def headings(text: str) -> list[str]:
    return re.findall(r"^### .*$", text, re.M)


def first_seed_line(e: str) -> int | None:
    """The first seed line the entry's Book field cites."""
    m = re.search(r"^- \*\*Book\*\* \(seed lines? (\d+)", e, re.M)
    return int(m.group(1)) if m else None


def book_parts(cli, chapter_no: int) -> list[dict]:
    """The graded parts of answers/book.toml of one chapter."""
    r = cli("check answers/book.toml --json")
    return [x for x in r.json["value"] if re.match(rf"(ex|example)-{chapter_no}\.", x["exercise"])]
