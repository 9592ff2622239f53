#!/usr/bin/python3
"""Links of the user's documentation resolve (the ctest docs.links).

Every relative Markdown link of README.md, docs/*.md and examples/README.md
(`[text](path)`, `[text](path#anchor)`, `![alt](image)`, `[text](#anchor)`) must name a
file of the source tree, and an anchor into a Markdown file must be one of its headings
(GitHub's slug: lower case, punctuation dropped, spaces as '-') or an `<a id="...">`.
README.md must stay a user's document: at most 250 lines (the development record lives
in docs/). Links to web addresses are not followed. PENDING names pages that are
being written: a link to one of them that does not exist yet is reported, not failed.

Usage: doc_links.py SOURCE_DIR
Run by the Debian /usr/bin/python3, standard library only.
"""
import re
import sys
from pathlib import Path

README_MAX_LINES = 250
PENDING = set()  # pages linked before they exist (none now)
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")


def slug(heading: str) -> str:
    s = heading.strip().lower()
    s = re.sub(r"[^\w\- ]", "", s)  # GitHub drops punctuation, keeps letters, digits, _ and -
    return s.replace(" ", "-")


def anchors(md: Path):
    text = md.read_text()
    text_no_code = re.sub(r"^```.*?^```", "", text, flags=re.S | re.M)
    found = set(re.findall(r'<a id="([^"]+)"></a>', text))
    seen = {}
    for h in re.findall(r"^#{1,6}\s+(.*?)\s*#*\s*$", text_no_code, re.M):
        s = slug(h)
        n = seen.get(s, 0)
        found.add(s if n == 0 else f"{s}-{n}")
        seen[s] = n + 1
    return found


def main():
    root = Path(sys.argv[1]).resolve()
    pages = [root / "README.md", root / "examples" / "README.md", *sorted((root / "docs").glob("*.md"))]
    errors, pending, checked = [], [], 0
    for page in pages:
        text = page.read_text()
        text_no_code = re.sub(r"^```.*?^```", "", text, flags=re.S | re.M)
        text_no_code = re.sub(r"`[^`\n]*`", "", text_no_code)
        for target in LINK.findall(text_no_code):
            if re.match(r"^[a-z]+:", target):
                continue  # http:, https:, mailto:
            checked += 1
            path, _, anchor = target.partition("#")
            dest = (page.parent / path).resolve() if path else page
            rel = page.relative_to(root)
            try:
                dest_rel = dest.relative_to(root).as_posix()
            except ValueError:
                errors.append(f"{rel}: {target} leaves the source tree")
                continue
            if not dest.exists():
                (pending if dest_rel in PENDING else errors).append(f"{rel}: {target}: no file {dest_rel}")
                continue
            if anchor and dest.suffix == ".md" and anchor not in anchors(dest):
                errors.append(f"{rel}: {target}: no heading or <a id> '{anchor}' in {dest_rel}")
    n = len((root / "README.md").read_text().splitlines())
    if n > README_MAX_LINES:
        errors.append(f"README.md: {n} lines, more than {README_MAX_LINES}: move reference material to docs/")
    for p in pending:
        print(f"pending (being written, not failed): {p}")
    if errors:
        print("\n".join(errors))
        return 1
    print(f"{checked} links in {len(pages)} pages resolve; README.md {n} lines")
    return 0


if __name__ == "__main__":
    sys.exit(main())
