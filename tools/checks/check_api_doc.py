#!/usr/bin/python3
"""Keep a document's code blocks equal to the compiled sources they quote (CTest docs_api_snippets).

    check_api_doc.py DOC.md            exit 1 and show a diff if a block differs from its source
    check_api_doc.py DOC.md --update   rewrite the blocks from their sources

Every fenced code block of DOC.md must directly follow a marker line

    <!-- snippet: PATH NAME -->

PATH is relative to the repository root. The block's text is the region NAME of PATH: the lines
between a "doc:begin NAME" and the next "doc:end NAME" comment line (// or #), all such regions of
the file in order, concatenated, with their common indentation removed. PATH must be built (or,
for a CMakeLists.txt, used) in CI: its path relative to the directory of a CMakeLists.txt at or
above it must appear in that CMakeLists.txt, so that no quoted snippet escapes compilation.
"""
import difflib
import pathlib
import re
import sys
import textwrap

ROOT = pathlib.Path(__file__).resolve().parents[2]
MARKER = re.compile(r"^<!-- snippet: (\S+) (\S+) -->$")
FENCE = re.compile(r"^```")
REGION = re.compile(r"^\s*(?://|#) doc:(begin|end) (\S+)\s*$")


def region(path, name):
    """The text of region `name` of `path` (see the module docstring); raises ValueError."""
    lines, inside, found = [], False, False
    for number, line in enumerate(path.read_text().splitlines(), 1):
        m = REGION.match(line)
        if m and m.group(2) == name:
            if (m.group(1) == "begin") == inside:
                raise ValueError(f"{path}:{number}: unbalanced doc:{m.group(1)} {name}")
            inside, found = m.group(1) == "begin", True
        elif inside:
            lines.append(line)
    if inside:
        raise ValueError(f"{path}: doc:begin {name} without doc:end")
    if not found:
        raise ValueError(f"{path}: no region '{name}'")
    return textwrap.dedent("\n".join(lines) + "\n")


def built_in_ci(path):
    if path.name == "CMakeLists.txt":
        return True
    for directory in path.parents:
        cmake = directory / "CMakeLists.txt"
        if cmake.is_file() and path.relative_to(directory).as_posix() in cmake.read_text():
            return True
        if directory == ROOT:
            break
    return False


def main(argv):
    if len(argv) not in (2, 3) or (len(argv) == 3 and argv[2] != "--update"):
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    doc_path, update = pathlib.Path(argv[1]), len(argv) == 3
    doc = doc_path.read_text().splitlines()
    out, errors, blocks, i = [], [], 0, 0
    while i < len(doc):
        line = doc[i]
        if not FENCE.match(line):
            out.append(line)
            i += 1
            continue
        end = next((j for j in range(i + 1, len(doc)) if FENCE.match(doc[j])), None)
        if end is None:
            errors.append(f"{doc_path}:{i + 1}: unterminated code block")
            break
        blocks += 1
        body = "\n".join(doc[i + 1:end]) + "\n"
        m = MARKER.match(doc[i - 1]) if i > 0 else None
        if not m:
            errors.append(f"{doc_path}:{i + 1}: code block without a '<!-- snippet: PATH NAME -->' "
                          "line before it")
            out.extend(doc[i:end + 1])
        else:
            source = ROOT / m.group(1)
            try:
                if not source.is_file():
                    raise ValueError(f"{m.group(1)}: no such file")
                if not built_in_ci(source):
                    raise ValueError(f"{m.group(1)}: not named in a CMakeLists.txt, so not built")
                expected = region(source, m.group(2))
            except ValueError as e:
                errors.append(f"{doc_path}:{i}: {e}")
                expected = body
            if body != expected and not update:
                diff = difflib.unified_diff(body.splitlines(), expected.splitlines(),
                                            f"{doc_path}:{i + 2}", f"{m.group(1)} {m.group(2)}",
                                            lineterm="")
                errors.append(f"{doc_path}:{i + 1}: block differs from {m.group(1)} "
                              f"{m.group(2)}:\n" + "\n".join(diff))
            out.append(line)
            out.extend(expected.splitlines())
            out.append(doc[end])
        i = end + 1
    if blocks == 0:
        errors.append(f"{doc_path}: no code blocks")
    if update and not errors:
        doc_path.write_text("\n".join(out) + "\n")
    for e in errors:
        print(e, file=sys.stderr)
    if not errors:
        print(f"{doc_path}: {blocks} code blocks, all equal to their sources"
              + (" (updated)" if update else ""))
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
