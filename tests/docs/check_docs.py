#!/usr/bin/env python3
"""Checks that the documentation stands on its own.

  python3 tests/docs/check_docs.py [REPOSITORY_ROOT]

(a) Every relative link in README.md and docs/**/*.md, `[text](path)`, `![alt](path)` and
    `<img src="path">`, resolves to an existing file or directory (http(s) and mailto links are not
    checked). A link `file.md#anchor` (or `#anchor` within the page) must name a heading of that file,
    by GitHub's rule for heading anchors.
(b) No file of the repository (git ls-files: tracked, and untracked ones that are not ignored) cites a
    document outside it: none contains the path fragments that pointed at the project's private notes.

Prints one line per problem and exits 1, or prints "docs: N links checked, M tracked files scanned" and
exits 0. Standard library only. The root defaults to the directory two levels above this script.
"""
import os
import re
import subprocess
import sys
import unicodedata
from urllib.parse import unquote

# Built from pieces so that this script does not contain the strings it looks for.
_OUTSIDE = "shared"
FORBIDDEN = (_OUTSIDE + "/" + "notes", _OUTSIDE + "/" + "seed", ".." + "/" + _OUTSIDE)

FENCE = re.compile(r"^\s*(```|~~~)")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")
# [text](target) and ![alt](target); the text may hold one level of brackets (e.g. `[[zone]]`).
LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\[\]]*\])*\]\(\s*(<[^>]*>|[^()\s]*(?:\([^()\s]*\)[^()\s]*)*)(?:\s+(?:\"[^\"]*\"|'[^']*'))?\s*\)")
IMG_SRC = re.compile(r"<img\b[^>]*?\bsrc\s*=\s*[\"']([^\"']+)[\"']", re.IGNORECASE)
INLINE_CODE = re.compile(r"(`+)(?:(?!\1).)+?\1")


def github_slug(text):
    """The anchor GitHub gives a heading: its rendered text, lower-cased, with punctuation dropped and
    spaces turned into hyphens."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", text)  # links: their text
    text = text.replace("`", "")
    text = re.sub(r"<[^>]+>", "", text)  # inline HTML tags
    text = re.sub(r"(\*\*|__|\*)", "", text)  # emphasis markers (GitHub keeps "_" inside words)
    text = text.strip().lower()
    kept = []
    for ch in text:
        category = unicodedata.category(ch)
        if ch in " -_" or category[0] in "LN" or category == "Mn":
            kept.append(ch)
    return "".join(kept).replace(" ", "-")


def markdown_lines(path):
    """(line number, text) of the lines outside fenced code blocks, inline code blanked out."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    in_fence = None
    for number, line in enumerate(lines, 1):
        fence = FENCE.match(line)
        if fence:
            if in_fence is None:
                in_fence = fence.group(1)
            elif fence.group(1) == in_fence:
                in_fence = None
            continue
        if in_fence is None:
            yield number, line


def anchors_of(path, cache):
    if path not in cache:
        seen = {}
        anchors = set()
        for _, line in markdown_lines(path):
            match = HEADING.match(line)
            if not match:
                continue
            slug = github_slug(match.group(2))
            count = seen.get(slug, 0)
            seen[slug] = count + 1
            anchors.add(slug if count == 0 else f"{slug}-{count}")
        # Explicit anchors: <a name="x"> or id="x".
        with open(path, encoding="utf-8") as f:
            for found in re.finditer(r"<a\s+(?:name|id)\s*=\s*[\"']([^\"']+)[\"']", f.read()):
                anchors.add(found.group(1))
        cache[path] = anchors
    return cache[path]


def markdown_files(root):
    files = []
    readme = os.path.join(root, "README.md")
    if os.path.isfile(readme):
        files.append(readme)
    for directory, subdirs, names in os.walk(os.path.join(root, "docs")):
        subdirs.sort()
        for name in sorted(names):
            if name.endswith(".md"):
                files.append(os.path.join(directory, name))
    return files


def check_links(root, problems):
    checked = 0
    anchor_cache = {}
    for source in markdown_files(root):
        shown = os.path.relpath(source, root)
        for number, line in markdown_lines(source):
            text = INLINE_CODE.sub(lambda m: " " * len(m.group(0)), line)
            targets = [m.group(1) for m in LINK.finditer(text)] + [m.group(1) for m in IMG_SRC.finditer(text)]
            for target in targets:
                target = target.strip()
                if target.startswith("<") and target.endswith(">"):
                    target = target[1:-1].strip()
                if not target or re.match(r"^[a-zA-Z][a-zA-Z0-9+.-]*:", target):
                    continue  # http:, https:, mailto: and other schemes are not checked
                checked += 1
                path_part, _, anchor = target.partition("#")
                path_part = unquote(path_part)
                if path_part.startswith("/"):
                    resolved = os.path.normpath(os.path.join(root, path_part.lstrip("/")))
                else:
                    resolved = os.path.normpath(os.path.join(os.path.dirname(source), path_part))
                if path_part and not os.path.exists(resolved):
                    problems.append(f"{shown}:{number}: broken link '{target}': no such file")
                    continue
                if not os.path.realpath(resolved).startswith(os.path.realpath(root) + os.sep) and path_part:
                    problems.append(f"{shown}:{number}: link '{target}' points outside the repository")
                    continue
                if anchor and (not path_part or resolved.endswith(".md")) and os.path.isfile(resolved):
                    if unquote(anchor).lower() not in anchors_of(resolved, anchor_cache):
                        problems.append(f"{shown}:{number}: broken link '{target}': no heading with the anchor "
                                        f"'#{anchor}' in {os.path.relpath(resolved, root)}")
    return checked


def repository_files(root):
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                             capture_output=True, check=True).stdout
        names = sorted(set(n for n in out.decode("utf-8", "surrogateescape").split("\0") if n))
    except (OSError, subprocess.CalledProcessError):
        # Not a git checkout (an unpacked archive): every file but build outputs.
        names = []
        for directory, subdirs, files in os.walk(root):
            subdirs[:] = sorted(d for d in subdirs if d not in (".git", "runs") and not d.startswith("build"))
            names += [os.path.relpath(os.path.join(directory, f), root) for f in sorted(files)]
    return names


def check_outside_references(root, problems):
    scanned = 0
    for name in repository_files(root):
        path = os.path.join(root, name)
        if not os.path.isfile(path) or os.path.islink(path):
            continue  # deleted in the working tree, or a link
        with open(path, "rb") as f:
            data = f.read()
        if b"\0" in data[:8192]:
            continue  # binary
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError:
            continue  # not text
        scanned += 1
        for number, line in enumerate(text.split("\n"), 1):
            for fragment in FORBIDDEN:
                if fragment in line:
                    problems.append(f"{name}:{number}: cites a document outside the repository ('{fragment}')")
    return scanned


def main(argv):
    root = os.path.abspath(argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
    if not os.path.isfile(os.path.join(root, "README.md")):
        print(f"docs: {root} has no README.md: give the repository root", file=sys.stderr)
        return 2
    problems = []
    links = check_links(root, problems)
    scanned = check_outside_references(root, problems)
    for problem in problems:
        print(problem)
    if problems:
        return 1
    print(f"docs: {links} links checked, {scanned} tracked files scanned")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
