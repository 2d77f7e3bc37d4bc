#!/usr/bin/env python3
"""Check the references into docs/equations.md (ctest docs_equation_refs).

Fails (exit 1, one line per problem) when
  - a file cites docs/equations.md#<anchor> and docs/equations.md has no such anchor
    (an explicit <a id="..."></a> / <a name="..."></a>, or a heading's GitHub slug);
  - a file still refers to the old out-of-tree equations file (the name built below as OLD);
  - a header under include/hosm or experiments/include/hosm has no `@file` comment, or its @file comment cites no section
    of docs/equations.md (write "docs/equations.md#<anchor>", or, for pure infrastructure with
    no equation, the words "no equation");
  - docs/equations.md links to an anchor of its own that does not exist, or names a header
    path (experiments/)include/hosm/... that does not exist.

Scanned: include/hosm/**, experiments/include/hosm/**, tests/**, examples/**, bench/**, README.md.

    check_equation_refs.py [--root DIR] [--equations FILE]

--equations replaces docs/equations.md (the test of this script uses it to show that a broken
anchor is caught).
"""

import argparse
import re
import sys
import unicodedata
from pathlib import Path

# Built from parts so that this script does not itself contain the name it forbids.
OLD = re.compile("paper" + r"[-_]" + "spec", re.IGNORECASE)
REF = re.compile(r"equations\.md#([A-Za-z0-9_\-]+)")
ANCHOR = re.compile(r"""<a\s+(?:id|name)\s*=\s*["']([^"']+)["']""")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")
LOCAL_LINK = re.compile(r"\]\(#([^)\s]+)\)")
HEADER_PATH = re.compile(r"(?:experiments/)?include/hosm/[A-Za-z0-9_/]+\.hpp")
SUFFIXES = {".hpp", ".cpp", ".h", ".py", ".cmake", ".txt", ".md", ".in", ".sh"}
SCANNED_DIRS = ("include/hosm", "experiments/include/hosm", "tests", "examples", "bench")


def github_slug(heading: str) -> str:
    """The anchor GitHub gives a Markdown heading: lower case, punctuation dropped
    (letters, digits, '-', '_' and spaces kept), spaces turned into '-'."""
    text = re.sub(r"`|\*\*|\*|<[^>]+>", "", heading).strip().lower()
    kept = []
    for ch in text:
        cat = unicodedata.category(ch)
        if ch in "-_ " or cat[0] in ("L", "N") or cat == "Mn":
            kept.append(ch)
    return "".join(kept).replace(" ", "-")


def anchors_of(markdown: str) -> set[str]:
    anchors = set(ANCHOR.findall(markdown))
    seen: dict[str, int] = {}
    in_code = False
    for line in markdown.splitlines():
        if line.lstrip().startswith("```"):
            in_code = not in_code
            continue
        m = None if in_code else HEADING.match(line)
        if m:
            slug = github_slug(m.group(2))
            n = seen.get(slug, 0)
            anchors.add(slug if n == 0 else f"{slug}-{n}")
            seen[slug] = n + 1
    return anchors


def scanned_files(root: Path):
    yield root / "README.md"
    for d in SCANNED_DIRS:
        base = root / d
        if not base.is_dir():
            continue
        for p in sorted(base.rglob("*")):
            if p.is_file() and (p.suffix in SUFFIXES or p.name == "CMakeLists.txt"):
                yield p


def file_comment(text: str) -> str:
    """The leading comment block of a header that holds its @file command."""
    lines = text.splitlines()
    start = next((i for i, l in enumerate(lines[:10]) if "@file" in l), None)
    if start is None:
        return ""
    block = []
    for line in lines[start:]:
        if not line.lstrip().startswith("//"):
            break
        block.append(line)
    return "\n".join(block)


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", default=Path(__file__).resolve().parents[2], type=Path)
    ap.add_argument("--equations", type=Path)
    args = ap.parse_args()
    root: Path = args.root.resolve()
    eq_path: Path = args.equations or root / "docs" / "equations.md"
    if not eq_path.is_file():
        print(f"check_equation_refs: {eq_path} does not exist")
        return 1
    eq_text = eq_path.read_text(encoding="utf-8")
    anchors = anchors_of(eq_text)

    problems = []
    for m in LOCAL_LINK.finditer(eq_text):
        if m.group(1) not in anchors:
            line = eq_text.count("\n", 0, m.start()) + 1
            problems.append(f"docs/equations.md:{line}: link to missing anchor #{m.group(1)}")
    for m in HEADER_PATH.finditer(eq_text):
        if not (root / m.group(0)).is_file():
            line = eq_text.count("\n", 0, m.start()) + 1
            problems.append(f"docs/equations.md:{line}: names {m.group(0)}, which does not exist")

    n_refs = 0
    for path in scanned_files(root):
        rel = path.relative_to(root).as_posix()
        if path.resolve() == Path(__file__).resolve():
            continue
        text = path.read_text(encoding="utf-8", errors="replace")
        for i, line in enumerate(text.splitlines(), 1):
            if OLD.search(line):
                problems.append(f"{rel}:{i}: refers to the old equations file; "
                                "cite docs/equations.md#<anchor> instead")
            for ref in REF.findall(line):
                n_refs += 1
                if ref not in anchors:
                    problems.append(f"{rel}:{i}: cites docs/equations.md#{ref}, "
                                    "which docs/equations.md does not define")
        if rel.startswith(("include/hosm/", "experiments/include/hosm/")) and path.suffix == ".hpp":
            block = file_comment(text)
            if not block:
                problems.append(f"{rel}: no @file comment in its first lines")
            elif not REF.search(block) and "no equation" not in block:
                problems.append(f"{rel}: its @file comment cites no section of "
                                "docs/equations.md (docs/equations.md#<anchor>, or 'no equation')")

    for p in problems:
        print(p)
    print(f"check_equation_refs: {len(anchors)} anchors, {n_refs} references, "
          f"{len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
