#!/usr/bin/python3
"""Study (f) of docs/results.md: Alg. 1's fallback ratio and the samplers' acceptance vs the state
dimension, for the paper's sampler with its member proposal (paper-member, Alg. 1 as published),
with the fused proposal (paper-fused) and the exactly uniform sampler (uniform, fused proposals).

    PYTHONPATH=build/python /usr/bin/python3 scripts/sampler_dimension.py OUT [--count N]

For every problem and every cost T = r * T_lb (T_lb = the library's lower bound on the cost of the
problem's start, r in --ratios; where that bound is 0 — the start inside the inflated goal ball,
as on quadrotor3d — the best cost tie found instead, REFERENCE_COST below) it draws --count samples with each sampler through the Python
module (the batched kernels, bit-identical to `tie sample`) and records:

  fallback ratio  samples that fell back to a uniform sample of the state bounds / samples
  acceptance      samples delivered from the time-informed set / points drawn from proposals
                  (paper: the successful attempts over all attempts of the non-fallback samples
                  plus the n_s failed attempts of every fallback; uniform: samples / candidates)

Each cell is written atomically to OUT/cells/<problem>_r<r>_<sampler>.json as it finishes, so an
interrupted run resumes where it stopped; OUT/sampler_dimension.csv and the figure
OUT/sampler_dimension.png are rederived from the cells at the end. Progress goes to stderr.
"""
import argparse
import csv
import json
import os
import sys
import time

import numpy as np

import tie

SAMPLERS = [("paper-member", "paper", "member"), ("paper-fused", "paper", "fused"),
            ("uniform", "uniform", "fused")]
DEFAULT_PROBLEMS = ["toy2d", "moonlander", "chain4", "quadrotor_free", "chain6", "eightd",
                    "chain8", "chain10", "chain12", "quadrotor3d"]
# Costs to scale by where the library's lower bound is 0: the best cost `tie plan --strategy tie
# --time 5` found (seeds 1-3, docs/problems.md).
REFERENCE_COST = {"quadrotor3d": 2.35}
MAX_COUNT = 10**6  # per cell: the arrays of one call stay well under 100 MB at n = 12


def write_atomic(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def problem_path(name):
    if os.path.exists(name):
        return name
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    return os.path.join(here, "problems", name + ".yaml")


def cell(library, problem, cost, sampler, proposal, count, seed, n_s):
    s = library.sample(cost, count, seed=seed, n_s=n_s, threads=1, sampler=sampler,
                       proposal=proposal)
    fallback = s["fallback"]
    fallbacks = int(fallback.sum())
    # a success at attempt a drew a points, a fallback n_s (its attempts entry)
    drawn = int(s["candidates" if sampler == "uniform" else "attempts"].sum())
    delivered = count - fallbacks
    return {"problem": problem.name, "dimension": library.dimension, "cost": cost,
            "sampler": sampler + "-" + proposal if sampler == "paper" else sampler,
            "count": count, "n_s": n_s, "fallbacks": fallbacks,
            "fallback_ratio": fallbacks / count, "drawn": drawn,
            "acceptance": delivered / drawn if drawn else float("nan")}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("out", help="output folder (resumes if it holds cells)")
    ap.add_argument("--problems", default=",".join(DEFAULT_PROBLEMS),
                    help="comma list of shipped problem names or files")
    ap.add_argument("--ratios", default="1.25,2", help="costs T as multiples of the lower bound")
    ap.add_argument("--count", type=int, default=20000, help=f"samples per cell, 1 .. {MAX_COUNT}")
    ap.add_argument("--n-s", type=int, default=10, help="Alg. 1 attempts before the fallback")
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    if not 1 <= a.count <= MAX_COUNT:
        ap.error(f"--count: must be 1 .. {MAX_COUNT}, got {a.count}")
    if not 1 <= a.n_s <= 10000:
        ap.error(f"--n-s: must be 1 .. 10000, got {a.n_s}")
    try:
        ratios = [float(r) for r in a.ratios.split(",")]
    except ValueError:
        ap.error(f"--ratios: expected a comma list of numbers, got '{a.ratios}'")
    if not all(np.isfinite(r) and r >= 1 for r in ratios):
        ap.error(f"--ratios: every ratio must be finite and >= 1, got '{a.ratios}'")
    names = [p for p in a.problems.split(",") if p]
    paths = [problem_path(p) for p in names]
    for name, path in zip(names, paths):
        if not os.path.exists(path):
            ap.error(f"--problems: no problem '{name}' (no file {path})")
    os.makedirs(os.path.join(a.out, "cells"), exist_ok=True)

    total = len(paths) * len(ratios) * len(SAMPLERS)
    done, start = 0, time.monotonic()
    rows = []
    for path in paths:
        problem = tie.load_problem(path)
        library = None
        for r in ratios:
            for label, sampler, proposal in SAMPLERS:
                file = os.path.join(a.out, "cells", f"{problem.name}_r{r:g}_{label}.json")
                if os.path.exists(file):
                    with open(file) as f:
                        rows.append(json.load(f))
                else:
                    if library is None:
                        library = tie.ReachLibrary.build(problem)
                        lower = library.lower_bound()
                        if lower <= 0:
                            lower = REFERENCE_COST.get(problem.name, -1.0)
                        if lower <= 0:
                            sys.exit(f"{path}: no lower bound (the start is in no backward set "
                                     "or in the goal's) and no reference cost")
                    row = cell(library, problem, r * lower, sampler, proposal, a.count, a.seed,
                               a.n_s)
                    row["ratio"] = r
                    write_atomic(file, json.dumps(row) + "\n")
                    rows.append(row)
                done += 1
                elapsed = time.monotonic() - start
                eta = elapsed / done * (total - done)
                print(f"\rsampler_dimension: {done}/{total} cells, {elapsed:.0f} s, "
                      f"ETA {eta:.0f} s   ", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)

    fields = ["problem", "dimension", "ratio", "reference", "cost", "sampler", "count", "n_s", "fallbacks",
              "fallback_ratio", "drawn", "acceptance"]
    for row in rows:  # the cost T was scaled from: the lower bound or the reference cost
        row["reference"] = row["cost"] / row["ratio"]
    rows.sort(key=lambda r: (r["dimension"], r["problem"], r["ratio"], r["sampler"]))
    csv_path = os.path.join(a.out, "sampler_dimension.csv")
    with open(csv_path + ".tmp", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    os.replace(csv_path + ".tmp", csv_path)
    figure(rows, ratios, os.path.join(a.out, "sampler_dimension.png"))
    print(f"{csv_path}\n{os.path.join(a.out, 'sampler_dimension.png')}")


def figure(rows, ratios, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(len(ratios), 2, figsize=(11, 3.6 * len(ratios)), squeeze=False)
    for i, r in enumerate(ratios):
        for j, (key, label) in enumerate([("fallback_ratio", "fallback ratio"),
                                          ("acceptance", "acceptance (delivered / drawn)")]):
            ax = axes[i][j]
            for s, _, _ in SAMPLERS:
                pts = sorted((x["dimension"], x[key], x["problem"]) for x in rows
                             if x["sampler"] == s and x["ratio"] == r)
                ax.plot([p[0] for p in pts], [max(p[1], 1e-5) for p in pts], "o-", label=s)
            ax.set_yscale("log")
            ax.set_xlabel("state dimension n")
            ax.set_ylabel(label)
            ax.set_title(f"T = {r:g} x lower bound")
            ax.grid(alpha=0.3, which="both")
            ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


if __name__ == "__main__":
    main()
