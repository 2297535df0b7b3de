#!/usr/bin/python3
"""One table of limits (CTest `limits_table`): no front end writes a limit of its own.

    check_limits.py            exit 1 and list every literal limit found in a front end

Every limit lives in engine/include/tie/engine/limits.hpp; the front ends (the CLI in apps/, the
Python module in python/src/, the OMPL adapter, the study runner and the front-end library)
translate their input and check it against those rows. This check fails on what would be a second
copy of a limit in a front end:

  * a constant named kMax... defined there other than from the table (`constexpr ... kMaxThreads =
    256`; `kMaxPoints = limits::kPoints.max` is the table's row under a local name);
  * a range check or parser called with a number literal as a bound
    (parseInt("--batch", text, 1, 65536), intArgument(x, "threads", 1, 256));
  * an IntegerLimit{...} / RealLimit{...} written with number literals;
  * an OMPL range suggestion written with numbers ("1:1:65536").
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
FRONT_ENDS = ["apps", "python/src", "adapters/ompl", "study", "frontend"]
CHECKERS = r"(?:parseInt|parseInts|parseUnsigned|parseSeconds|intArgument|checkRange)"
NUMBER = r"(?:\d[\d']*(?:\.\d+)?(?:e[+-]?\d+)?|1\s*<<\s*\d+)"
RULES = [
    (re.compile(r"constexpr[^;=]*\bkMax\w*\s*=(?![^;]*limits::)"), "a limit constant of its own"),
    (re.compile(CHECKERS + r"\([^;]*?,\s*" + NUMBER + r"\s*,\s*" + NUMBER + r"\s*\)"),
     "a range check with literal bounds"),
    (re.compile(r"(?:IntegerLimit|RealLimit)\s*\{\s*-?" + NUMBER), "a limit written out"),
    (re.compile(r'"\d[\d.]*:\d[\d.]*:\d[\d.]*"'), "an OMPL range with literal bounds"),
]


def main():
    errors, files = [], 0
    for folder in FRONT_ENDS:
        for path in sorted((ROOT / folder).rglob("*")):
            if path.suffix not in (".hpp", ".cpp"):
                continue
            files += 1
            text = path.read_text()
            # Calls may span lines: test statement by statement.
            for rule, what in RULES:
                for m in rule.finditer(text):
                    line = text.count("\n", 0, m.start()) + 1
                    errors.append(f"{path.relative_to(ROOT)}:{line}: {what}: "
                                  f"{' '.join(m.group(0).split())[:80]}")
    for e in errors:
        print(e, file=sys.stderr)
    if not errors:
        print(f"check_limits: {files} front-end files, every limit from limits.hpp")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
