"""Reading `tie study` results (DIR/results.csv) for the figure and report scripts.

A study's CSV has one row per trial per recorded time point; this module groups them into runs:
run.times, run.best (NaN before the first solution) and the counters, as numpy arrays.
Run with Debian's /usr/bin/python3 (numpy).
"""
import csv
import math
import os
from collections import OrderedDict

import numpy as np

COUNTERS = ["iterations", "vertices", "candidates", "rejected_by_inclusion", "sampler_calls",
            "fallbacks"]


class Run:
    def __init__(self, problem, strategy, trial, seed):
        self.problem, self.strategy, self.trial, self.seed = problem, strategy, trial, seed
        self.rows = []

    def finish(self):
        self.rows.sort(key=lambda r: float(r["time"]))
        self.times = np.array([float(r["time"]) for r in self.rows])
        self.best = np.array([float(r["best_cost"]) if r["best_cost"] else math.nan
                              for r in self.rows])
        for c in COUNTERS:
            setattr(self, c, np.array([float(r[c]) if r[c] else math.nan for r in self.rows]))

    def best_at(self, t):
        """Best cost at time t (the last recorded point <= t); NaN if unsolved then."""
        i = np.searchsorted(self.times, t + 1e-9) - 1
        return self.best[i] if i >= 0 else math.nan

    def fallback_ratio(self):
        calls, fb = self.sampler_calls[-1], self.fallbacks[-1]
        return fb / calls if calls and not math.isnan(calls) else math.nan


def load(study_dir):
    """{problem: {strategy: [Run, ...]}} in file order (problems, then strategies, sorted)."""
    path = os.path.join(study_dir, "results.csv")
    runs = OrderedDict()
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            key = (r["problem"], r["strategy"], int(r["trial"]))
            if key not in runs:
                runs[key] = Run(r["problem"], r["strategy"], int(r["trial"]), int(r["seed"]))
            runs[key].rows.append(r)
    out = OrderedDict()
    for (p, s, _), run in sorted(runs.items()):
        run.finish()
        out.setdefault(p, OrderedDict()).setdefault(s, []).append(run)
    return out


def strategy_order(names):
    """Our planners in the paper's order first, then the OMPL ones, then variants by name."""
    base = ["uniform", "ip", "tie", "ompl-sst", "ompl-sst+tie-sampler"]

    def key(n):
        head = n.split(" ")[0]
        rest = n[len(head):]
        nums = [int(t) for t in rest.replace("=", " ").split() if t.isdigit()]
        return (base.index(head) if head in base else len(base), nums, rest)
    return sorted(names, key=key)


def quantiles(values):
    """(median, q25, q75) of the finite values, NaNs when none."""
    v = np.asarray([x for x in values if not math.isnan(x)])
    if len(v) == 0:
        return math.nan, math.nan, math.nan
    return float(np.median(v)), float(np.percentile(v, 25)), float(np.percentile(v, 75))
