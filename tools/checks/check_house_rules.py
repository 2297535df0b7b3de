#!/usr/bin/python3
"""Two house rules of the sources (CTest house_rules), over every tracked C++, Python, shell and CMake
file:

  * no file longer than 600 lines (one concept per file; split it by concern);
  * no issue numbers in comments (the word and a number, or a hash and a number): a comment says why, and the
    tracker's numbers mean nothing to a reader of the code.

    check_house_rules.py     exit 1 and list the offending files and lines
"""
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
MAX_LINES = 600
SUFFIXES = (".cpp", ".hpp", ".h", ".py", ".sh")
ISSUE = re.compile(r"\bissues? #?\d+|\(#\d+\)", re.IGNORECASE)


def tracked():
    out = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True)
    if out.returncode != 0:  # not a git checkout (an unpacked archive): every file
        return [p for p in ROOT.rglob("*") if p.is_file() and "build" not in p.parts]
    return [ROOT / f for f in out.stdout.splitlines()]


def main():
    problems = []
    for path in tracked():
        if not (path.suffix in SUFFIXES or path.name in ("CMakeLists.txt", "run")):
            continue
        if not path.is_file():
            continue
        lines = path.read_text(errors="replace").splitlines()
        rel = path.relative_to(ROOT)
        if path.suffix in SUFFIXES and len(lines) > MAX_LINES:
            problems.append(f"{rel}: {len(lines)} lines (at most {MAX_LINES})")
        for i, line in enumerate(lines, 1):
            if ISSUE.search(line):
                problems.append(f"{rel}:{i}: an issue number: {line.strip()}")
    for p in problems:
        print(p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
