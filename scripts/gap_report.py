#!/usr/bin/python3
"""The gap to the optimum of a `tie study`: best cost / minimum time, per planner and time.

    /usr/bin/python3 scripts/gap_report.py STUDY_DIR [--tie build/apps/tie/tie] [--times 1,2,5,10]
                                           [--plot gap.png] [--against 10] > gap.md

For every problem of the study (its file as study.json names it) the bound is `tie bound`'s: the
minimum time to the goal with obstacles ignored, an LP over zero-order-hold controls at the
planner's step (docs/steering.md). No valid plan is faster, so cost / bound >= 1 and 1 is the
optimum where the obstacles do not bind (quadrotor_free, Kino-PAX's empty set). The table gives,
per planner, the median best cost and its ratio to the bound at each time, the solved count at the
last time, the median time to the first solution, the median iterations run by the last time,
and the two-sided Mann-Whitney p-value of the last column against the first planner of the
problem (unsolved trials count as +infinity). With --against T, also each planner's median at T
over the best median by the last time, and the same rank test at T of every tie variant against
every planner that is not one (uniform, OMPL's SST).

STUDY_DIR may also be a copy of a study's results.csv alone (docs/results/data/gap/): a problem
whose file study.json does not name (or that no longer exists there) is looked up by name under
the repository's problems/.
"""
import argparse
import glob
import json
import math
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study_data  # noqa: E402
from study_report import rank_sum_p  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def bound(tie, problem_file):
    out = subprocess.run([tie, "bound", problem_file], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"gap_report: tie bound {problem_file}: {out.stderr.strip()}")
    doc = json.loads(out.stdout)
    return doc["lower"], doc["upper"]


def problem_file(study, name):
    """The problem's file: the one study.json names if it exists, else problems/**/NAME.yaml."""
    header = os.path.join(study, "study.json")
    if os.path.exists(header):
        path = json.load(open(header))["problems"].get(name, {}).get("file")
        if path and os.path.exists(path):
            return path
    for found in glob.glob(os.path.join(ROOT, "problems", "**", name + ".yaml"), recursive=True):
        return found
    sys.exit(f"gap_report: no problem file for {name} (neither in study.json nor under problems/)")


def median_inf(values):
    v = np.array([math.inf if math.isnan(x) else x for x in values])
    m = float(np.median(v))
    return math.inf if math.isnan(m) else m


def first_solution(run):
    solved = np.where(~np.isnan(run.best))[0]
    return float(run.times[solved[0]]) if len(solved) else math.inf


def fmt(x, digits=2):
    return "∞" if math.isinf(x) else f"{x:.{digits}f}"


def against(figures, t, last):
    """Per problem: the best median any planner reaches by `last`, and each planner's median at
    `t` divided by it (the reference is the study's own planners, not a proven optimum)."""
    names = []
    for _, _, _, order in figures:
        names += [n for n in order if n not in names]
    print(f"### Median best cost at {t:g} s / the best median any planner reaches by {last:g} s\n")
    print(f"| problem | best by {last:g} s (planner) | " + " | ".join(names) + " |")
    print("|---|---|" + "---|" * len(names))
    for problem, _, planners, order in figures:
        final = {n: median_inf([r.best_at(last) for r in planners[n]]) for n in order}
        best = min(order, key=lambda n: final[n])
        cells = []
        for n in names:
            if n not in planners:
                cells.append("")
                continue
            cells.append(fmt(median_inf([r.best_at(t) for r in planners[n]]) / final[best]))
        print(f"| {problem} | {fmt(final[best])} ({best}) | " + " | ".join(cells) + " |")
    print()


def p_text(p):
    return "< 0.001" if p < 0.001 else f"{p:.3f}"


def rank_tests(figures, t):
    """Per problem: each tie variant's two-sided Mann-Whitney p-value at `t` against each
    planner that is not a tie variant (uniform, OMPL's SST), with both trial counts; one column
    per such planner of the study, empty where a problem lacks it."""
    base = []
    for _, _, _, order in figures:
        base += [n for n in order if not n.startswith("tie") and n not in base]
    rows = []
    for problem, _, planners, order in figures:
        at = {n: [r.best_at(t) for r in planners[n]] for n in order}
        for n in (n for n in order if n.startswith("tie")):
            cells = ["" if b not in at else
                     f"{p_text(rank_sum_p(at[b], at[n]))} ({len(at[n])} vs {len(at[b])})"
                     for b in base]
            rows.append(f"| {problem} | {n} | " + " | ".join(cells) + " |")
    if not base or not rows:
        return
    print(f"### Rank tests at {t:g} s: two-sided Mann-Whitney p of each tie variant against "
          "each other planner (trials)\n")
    print("| problem | planner | " + " | ".join(f"p vs {b}" for b in base) + " |")
    print("|---|---|" + "---|" * len(base))
    print("\n".join(rows) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("study")
    ap.add_argument("--tie", default=os.path.join(ROOT, "build", "apps", "tie", "tie"))
    ap.add_argument("--times", default="1,2,5,10")
    ap.add_argument("--plot")
    ap.add_argument("--against", type=float,
                    help="also two tables: each planner's median best cost at this time divided "
                         "by the best median any planner of the study reaches by the last time, "
                         "and the rank tests at this time of each tie variant against the others")
    args = ap.parse_args()
    times = [float(t) for t in args.times.split(",")]
    runs = study_data.load(args.study)
    figures = []
    for problem, planners in runs.items():
        lower, upper = bound(args.tie, problem_file(args.study, problem))
        print(f"### {problem}: minimum time {fmt(lower)} s"
              + ("" if lower == upper else f" (≤ {fmt(upper)} s)") + ", obstacles ignored\n")
        print("| planner | " + " | ".join(f"{t:g} s: cost (/ bound)" for t in times)
              + " | solved | first solution, s | iterations | p vs first |")
        print("|---|" + "---|" * (len(times) + 4))
        names = study_data.strategy_order(list(planners))
        last = {}
        for name in names:
            cells = []
            for t in times:
                m = median_inf([r.best_at(t) for r in planners[name]])
                cells.append(f"{fmt(m)} ({fmt(m / lower)})")
            last[name] = [r.best_at(times[-1]) for r in planners[name]]
            solved = sum(not math.isnan(x) for x in last[name])
            first = median_inf([first_solution(r) for r in planners[name]])
            its = float(np.median([r.iterations[np.searchsorted(r.times, times[-1] + 1e-9) - 1]
                                   for r in planners[name]]))
            p = "" if name == names[0] else p_text(rank_sum_p(last[names[0]], last[name]))
            print(f"| {name} | " + " | ".join(cells)
                  + f" | {solved}/{len(planners[name])} | {fmt(first)} | {its / 1e3:.0f}k | {p} |")
        print()
        figures.append((problem, lower, planners, names))
    if args.against is not None:
        against(figures, args.against, times[-1])
        rank_tests(figures, args.against)
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        cols = min(4, len(figures))
        rows = (len(figures) + cols - 1) // cols
        fig, axes = plt.subplots(rows, cols, figsize=(5 * cols, 3.8 * rows), squeeze=False)
        for ax in axes.flat[len(figures):]:
            ax.set_visible(False)
        for ax, (problem, lower, planners, names) in zip(axes.flat, figures):
            grid = np.linspace(0, max(times), 200)
            for name in names:
                med = [median_inf([r.best_at(t) for r in planners[name]]) / lower for t in grid]
                ax.plot(grid, med, label=name)
            ax.axhline(1.0, color="k", lw=0.8, ls=":")
            ax.set_title(problem)
            ax.set_xlabel("time, s")
            ax.set_ylabel("median best cost / minimum time")
            ax.set_ylim(0.95, None)
        axes[0][0].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
