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
    # A counter the strategy cannot report (uniform: no time-informed sampler) is left out of
    # `stats`, and so out of the line.
    parts = [f"{len(d['progress'])} improvements", f"{s['vertices']} vertices",
             f"{s['candidates']} candidates", f"{s['rejected_by_inclusion']} rejected by Alg. 2"]
    if "fallbacks" in s and "sampler_calls" in s:
        parts.append(f"{s['fallbacks']}/{s['sampler_calls']} sampler fallbacks")
    return f"{d['strategy']:<8} best time {d['cost']:.2f} s  ({', '.join(parts)})"


if __name__ == "__main__":
    for p in sys.argv[1:]:
        print("  " + summary(p))
