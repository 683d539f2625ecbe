#!/usr/bin/env python3
"""Fails when an #include in src/ runs against the layering of the data flow.

The layers, from the ground floor up (docs/architecture.md):
    common -> case -> geometry -> sph -> physics -> boundary -> output | checkpoint -> solvers -> app
A file may include its own directory and any directory below it, never one above; output/ and
checkpoint/ stand side by side and include neither each other. cad/ is a program of its own (lcmsph-cad,
the CAD reader that lcmsph runs), beside app/. Prints one line per include that
breaks the rule and exits 1; prints a count and exits 0 when there is none.
Usage: check_layering.py [REPOSITORY_ROOT]   (default: two directories above this script)
"""
import pathlib
import re
import sys

LEVEL = {"common": 0, "case": 1, "geometry": 2, "sph": 3, "physics": 4, "boundary": 5,
         "output": 6, "checkpoint": 6, "solvers": 7, "app": 8, "cad": 8}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/[^"]+"', re.MULTILINE)


def violations(src: pathlib.Path):
    for path in sorted(src.rglob("*")):
        if path.suffix not in (".hpp", ".cpp", ".h") or not path.is_file():
            continue
        layer = path.relative_to(src).parts[0]
        if layer not in LEVEL:
            yield f"{path.relative_to(src.parent)}: in a directory that is not a layer ({layer}/)"
            continue
        text = path.read_text(encoding="utf-8")
        for match in INCLUDE.finditer(text):
            target = match.group(1)
            line = text.count("\n", 0, match.start()) + 1
            where = f"{path.relative_to(src.parent)}:{line}"
            if target not in LEVEL:
                yield f"{where}: includes \"{target}/...\", which is not a layer"
            elif target != layer and LEVEL[target] >= LEVEL[layer]:
                yield f"{where}: {layer}/ includes \"{match.group(1)}/...\", a layer above or beside it"


def main() -> int:
    root = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2]
    src = root / "src"
    problems = list(violations(src))
    for p in problems:
        print(p)
    if problems:
        print(f"layering: {len(problems)} include(s) against the layering", file=sys.stderr)
        return 1
    files = sum(1 for p in src.rglob("*") if p.suffix in (".hpp", ".cpp", ".h"))
    print(f"layering: {files} files, no include against the layering")
    return 0


if __name__ == "__main__":
    sys.exit(main())
