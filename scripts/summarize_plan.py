#!/usr/bin/python3
"""One line per `tie plan` JSON result: strategy, best time and the run's counters."""
import json
import sys


def summary(path):
    with open(path) as f:
        d = json.load(f)
    s = d["stats"]
    if not d["solved"]:
        return f"{d['strategy']:<8} unsolved after {s['iterations']} iterations"
    return (f"{d['strategy']:<8} best time {d['cost']:.2f} s  ({len(d['progress'])} improvements, "
            f"{s['vertices']} vertices, {s['candidates']} candidates, "
            f"{s['rejected_by_inclusion']} rejected by Alg. 2, "
            f"{s['fallbacks']}/{s['sampler_calls']} sampler fallbacks)")


if __name__ == "__main__":
    for p in sys.argv[1:]:
        print("  " + summary(p))
