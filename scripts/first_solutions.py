#!/usr/bin/python3
"""Time to a first solution per problem and planner, from a study's trial records.

    /usr/bin/python3 scripts/first_solutions.py STUDY_DIR [--csv OUT.csv] > table.md
    /usr/bin/python3 scripts/first_solutions.py first_solution.csv > table.md

STUDY_DIR: any folder holding trial records (`**/trial-*.json`, e.g. a `tie study --out` folder);
their `first_solution` and `library_seconds` fields are read, and --csv writes them as
problem,planner,trial,first_solution,library_seconds (seconds; first_solution empty when the
trial found none), which is what docs/results/data/*/first_solution.csv hold. The table has, per
problem and planner, the median and range of the first solution in CPU milliseconds (the
library build not included), and the trials they are over; a trial without a solution counts as
infinity.
"""
import argparse
import csv
import glob
import json
import math
import os
import statistics
import sys


def rows_from_records(folder):
    rows = []
    for path in sorted(glob.glob(os.path.join(folder, "**", "trial-*.json"), recursive=True)):
        with open(path) as f:
            r = json.load(f)
        first = r.get("first_solution")
        rows.append({"problem": r["problem"], "planner": r["label"], "trial": r["trial"],
                     "first_solution": "" if first is None else repr(first),
                     "library_seconds": repr(r.get("library_seconds") or 0.0)})
    return rows


def rows_from_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def milliseconds(value):
    return math.inf if value == "" else 1000.0 * float(value)


def text(ms):
    return "∞" if math.isinf(ms) else f"{ms:.0f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("source")
    ap.add_argument("--csv")
    args = ap.parse_args()
    rows = rows_from_csv(args.source) if os.path.isfile(args.source) else rows_from_records(args.source)
    if not rows:
        sys.exit(f"first_solutions: no trial records in {args.source}")
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=["problem", "planner", "trial", "first_solution",
                                              "library_seconds"])
            w.writeheader()
            w.writerows(rows)
    planners = sorted({r["planner"] for r in rows})
    cells = {}
    for r in rows:
        cells.setdefault((r["problem"], r["planner"]), []).append(milliseconds(r["first_solution"]))
    print("| problem | " + " | ".join(planners) + " |")
    print("|---|" + "---|" * len(planners))
    for problem in sorted({r["problem"] for r in rows}):
        out = []
        for p in planners:
            v = sorted(cells.get((problem, p), []))
            out.append(f"{text(statistics.median(v))} ({text(v[0])}-{text(v[-1])}, {len(v)})"
                       if v else "")
        print(f"| {problem} | " + " | ".join(out) + " |")
    library = sorted(1000.0 * float(r["library_seconds"]) for r in rows)
    print(f"\nLibrary build (not included): {library[0]:.0f}-{library[-1]:.0f} ms, median "
          f"{statistics.median(library):.0f} ms, over {len(library)} trials.")


if __name__ == "__main__":
    main()
