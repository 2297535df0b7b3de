#!/usr/bin/python3
"""Keep docs/architecture.md true to the code (CTest docs_architecture).

    check_architecture_doc.py [DOC.md]     exit 1 and list every name that no longer exists

Every `backticked` name of the page is checked when it looks like one of:
  * a path (contains "/" and ends in a source or document suffix): the file must exist;
  * a C++ name, `A::B::c` or `name` or `name()` (identifier characters only): each part must occur
    as a whole word in one source file of the repository (a qualified name: all its parts in the
    same file, so `BatchSST::Impl::extend` needs a file naming all three).
Expressions with spaces or operators (`out.t = rng.uniform(0.0, T)`), option values and numbers
are not names and are skipped.
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
SOURCE_DIRS = ("engine", "kernels", "planners", "adapters", "frontend", "study", "apps", "python",
               "bench", "examples", "fuzz", "tests")
SUFFIXES = (".cpp", ".hpp", ".h", ".py", ".md", ".sh", ".txt", ".yaml")
PATH = re.compile(r"^[\w./-]+/[\w.-]+$")
NAME = re.compile(r"^[A-Za-z_]\w*(::[A-Za-z_]\w*)*(\(\))?$")
# Words of the page that are values or keys, not code names (short lower-case words, flags).
MIN_NAME = 4


def backticked(text):
    return re.findall(r"`([^`\n]+)`", text)


def sources():
    files = []
    for d in SOURCE_DIRS:
        for p in (ROOT / d).rglob("*"):
            if p.is_file() and (p.suffix in (".cpp", ".hpp", ".py") or p.name == "CMakeLists.txt"):
                files.append(p.read_text(errors="replace"))
    files.append((ROOT / "CMakeLists.txt").read_text())
    return files


def main():
    doc = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "docs" / "architecture.md"
    texts = sources()
    missing = []
    names = 0
    for token in dict.fromkeys(backticked(doc.read_text())):
        if PATH.match(token) and token.endswith(SUFFIXES):
            names += 1
            if not (ROOT / token).exists():
                missing.append(f"{token}: no such file")
        elif NAME.match(token):
            parts = token.removesuffix("()").split("::")
            if len(parts) == 1 and (len(parts[0]) < MIN_NAME or parts[0].islower() and "_" not in parts[0]
                                    and not token.endswith("()")):
                continue  # a short word or a plain lower-case word: a value, not a code name
            names += 1
            words = [re.compile(r"\b" + re.escape(p) + r"\b") for p in parts]
            if not any(all(w.search(t) for w in words) for t in texts):
                missing.append(f"{token}: named nowhere in the sources")
    for m in missing:
        print(f"{doc.name}: {m}", file=sys.stderr)
    if missing:
        return 1
    print(f"{doc.name}: {names} names, all in the code")
    return 0


if __name__ == "__main__":
    sys.exit(main())
