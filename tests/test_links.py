"""Every relative link and anchor in README.md and docs/ resolves: the file exists, and a #fragment names one of
its headings (GitHub's anchors: lower case, punctuation dropped, spaces as hyphens) or an HTML anchor
``<a id="...">`` (the glossary's entries)."""

from __future__ import annotations

import re
from functools import cache
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LINK = re.compile(r"(?<!!)\[[^\]]*\]\(([^)\s]+)\)|!\[[^\]]*\]\(([^)\s]+)\)")


def pages() -> list[Path]:
    return [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]


def slug(heading: str) -> str:
    text = re.sub(r"[`*_]", "", heading.strip().lower())
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


@cache
def anchors(path: Path) -> set[str]:
    text = re.sub(r"```.*?```", "", path.read_text(), flags=re.S)
    found: set[str] = set()
    for heading in re.findall(r"^#+ (.+)$", text, flags=re.M):
        base, n = slug(heading), 0
        while (name := base if n == 0 else f"{base}-{n}") in found:
            n += 1
        found.add(name)
    return found | set(re.findall(r'<a id="([^"]+)"></a>', text))


def broken_links(page: Path) -> list[str]:
    text = re.sub(r"```.*?```", "", page.read_text(), flags=re.S)
    text = re.sub(r"`[^`\n]*`", "", text)
    bad = []
    for groups in LINK.findall(text):
        target = groups[0] or groups[1]
        if re.match(r"^[a-z]+:", target):  # http:, https:, mailto:
            continue
        file, _, fragment = target.partition("#")
        path = page if not file else (page.parent / file).resolve()
        if not path.exists():
            bad.append(f"{target} (no such file)")
        elif fragment and path.suffix == ".md" and fragment not in anchors(path):
            bad.append(f"{target} (no such heading)")
    return bad


def test_every_relative_link_and_anchor_resolves():
    broken = {str(p.relative_to(ROOT)): b for p in pages() if (b := broken_links(p))}
    assert broken == {}, broken


def prose_words(markdown: str) -> int:
    """Words of a Markdown section's prose: tables, markers and link targets left out (a link counts as its text)."""
    lines = [line for line in markdown.splitlines() if not line.startswith(("|", "<!--"))]
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", "\n".join(lines))
    return len(text.split())


def test_the_readme_findings_read_in_300_words():
    """The README's answer on one screen: its findings' prose (the tables aside) is 300 words at most."""
    text = (ROOT / "README.md").read_text()
    section = text[text.index("## Findings") : text.index("<!-- end: findings -->")]
    assert prose_words("[a b](x.md) c\n| t | u |\n") == 3
    words = prose_words(section)
    assert words <= 300, f"the README's findings are {words} words of prose; the front page allows 300"
