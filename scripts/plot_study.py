#!/usr/bin/python3
"""Figures of the studies run by scripts/paper_studies.sh (like the paper's Fig. 4).

    /usr/bin/python3 scripts/plot_study.py OUT [--out OUT/figures]

OUT holds one `tie study` folder per study (convergence, candidates, fallback, directions,
taugrid, parallel, recheck, samplers); figures are drawn for the studies present. Curves are the
mean +- one
standard deviation over the trials that have a solution at that time (as the paper's), drawn
where at least half the trials have one; the share of solved trials is in docs/results.md.
"""
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study_data  # noqa: E402

COLORS = {"uniform": "tab:purple", "ip": "tab:blue", "tie": "tab:red", "ompl-sst": "tab:gray",
          "ompl-sst+tie-sampler": "tab:orange"}


def color(strategy, i):
    return COLORS.get(strategy, plt.cm.viridis(0.15 + 0.7 * i / 6))


def mean_std_curve(runs, field="best"):
    times = runs[0].times
    values = np.array([getattr(r, field) for r in runs])
    solved = ~np.isnan(values)
    n = solved.sum(axis=0)
    with np.errstate(invalid="ignore"):
        mean = np.where(n > 0, np.nansum(values, axis=0) / np.maximum(n, 1), np.nan)
        sq = np.nansum((values - mean) ** 2, axis=0)
        std = np.sqrt(np.where(n > 1, sq / np.maximum(n - 1, 1), 0.0))
    mask = n >= max(1, math.ceil(len(runs) / 2))
    return times, np.where(mask, mean, np.nan), np.where(mask, std, np.nan)


def convergence_axes(ax, by_strategy, title, colored_by_variant=False):
    for i, s in enumerate(study_data.strategy_order(by_strategy)):
        runs = by_strategy[s]
        t, m, sd = mean_std_curve(runs)
        c = plt.cm.viridis(0.1 + 0.8 * i / max(1, len(by_strategy) - 1)) if colored_by_variant \
            else color(s, i)
        ax.plot(t, m, color=c, label=s, linewidth=1.6)
        ax.fill_between(t, m - sd, m + sd, color=c, alpha=0.15, linewidth=0)
    ax.set_title(title)
    ax.set_xlabel("planning time [s]")
    ax.set_ylabel("best cost (time to goal) [s]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)


def save(fig, out, name):
    path = os.path.join(out, name)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    print(path)


def convergence(study, out):
    data = study_data.load(study)
    problems = list(data)
    cols = 2
    rows = math.ceil(len(problems) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(11, 4.2 * rows), squeeze=False)
    for ax, p in zip(axes.flat, problems):
        convergence_axes(ax, data[p], p)
    for ax in list(axes.flat)[len(problems):]:
        ax.axis("off")
    save(fig, out, "convergence.png")


def candidates(study, out):
    data = study_data.load(study)
    for p, by in data.items():
        fig, axes = plt.subplots(1, 2, figsize=(11, 4))
        for i, s in enumerate(study_data.strategy_order(by)):
            runs = by[s]
            t = runs[0].times
            cand = np.array([r.candidates for r in runs])
            kept = np.array([r.candidates - r.rejected_by_inclusion for r in runs])
            for ax, v, what in ((axes[0], cand, "generated"), (axes[1], kept, "kept")):
                m, sd = v.mean(axis=0), v.std(axis=0, ddof=1) if len(runs) > 1 else 0 * v[0]
                ax.plot(t, m, color=color(s, i), label=s)
                ax.fill_between(t, m - sd, m + sd, color=color(s, i), alpha=0.15, linewidth=0)
                ax.set_title(f"{p}: candidate vertices {what}")
        for ax in axes:
            ax.set_xlabel("planning time [s]")
            ax.set_ylabel("candidate vertices (cumulative)")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
        save(fig, out, f"candidates_{p}.png")


def fallback(study, out):
    data = study_data.load(study)
    fig, ax = plt.subplots(figsize=(6, 4))
    for i, (p, by) in enumerate(data.items()):
        xs, med, lo, hi = [], [], [], []
        for s in study_data.strategy_order(by):
            n_s = int(s.split("n_s=")[1].split()[0])
            q = study_data.quantiles([r.fallback_ratio() for r in by[s]])
            xs.append(n_s), med.append(q[0]), lo.append(q[0] - q[1]), hi.append(q[2] - q[0])
        ax.errorbar(xs, med, yerr=[lo, hi], marker="o", capsize=3, label=p)
    ax.set_xscale("log")
    ax.set_yscale("symlog", linthresh=1e-4)
    ax.set_ylim(0, 1.5)  # ratios live in [0, 1]; symlog shows 0 and the decades above 1e-4
    ax.set_xlabel("n_s (Alg. 1 attempts before the uniform fallback)")
    ax.set_ylabel("fallback ratio (median, IQR)")
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    save(fig, out, "fallback_ratio.png")


def variants(study, out, name, title):
    data = study_data.load(study)
    fig, axes = plt.subplots(1, len(data), figsize=(5.5 * len(data), 4), squeeze=False)
    for ax, (p, by) in zip(axes.flat, data.items()):
        convergence_axes(ax, by, f"{p}: {title}", colored_by_variant=True)
    save(fig, out, name)


def parallel(study, out):
    data = study_data.load(study)
    for p, by in data.items():
        names = study_data.strategy_order(by)
        fig, axes = plt.subplots(1, 2, figsize=(11, 4))
        rates = [[r.iterations[-1] / r.times[-1] for r in by[s]] for s in names]
        axes[0].boxplot(rates, labels=[s.replace("tie ", "") for s in names], vert=True)
        axes[0].set_ylabel("iterations per second")
        axes[0].set_title(f"{p}: throughput (wall clock)")
        axes[0].tick_params(axis="x", rotation=30, labelsize=7)
        convergence_axes(axes[1], by, f"{p}: convergence", colored_by_variant=True)
        save(fig, out, f"parallel_{p}.png")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("studies", help="folder holding the study folders")
    ap.add_argument("--out", help="figure folder (default STUDIES/figures)")
    a = ap.parse_args()
    out = a.out or os.path.join(a.studies, "figures")
    os.makedirs(out, exist_ok=True)
    have = lambda n: os.path.exists(os.path.join(a.studies, n, "results.csv"))  # noqa: E731
    if have("convergence"):
        convergence(os.path.join(a.studies, "convergence"), out)
    if have("candidates"):
        candidates(os.path.join(a.studies, "candidates"), out)
    if have("fallback"):
        fallback(os.path.join(a.studies, "fallback"), out)
    if have("directions"):
        variants(os.path.join(a.studies, "directions"), out, "directions.png",
                 "extra direction-tight ellipsoids")
    if have("taugrid"):
        variants(os.path.join(a.studies, "taugrid"), out, "taugrid.png", "Alg. 2 tau grid")
    if have("parallel"):
        parallel(os.path.join(a.studies, "parallel"), out)
    if have("recheck"):
        variants(os.path.join(a.studies, "recheck"), out, "recheck.png",
                 "TIE's tree recheck vs uniform and IP")
    if have("samplers"):
        variants(os.path.join(a.studies, "samplers"), out, "samplers.png",
                 "tie's samplers vs uniform and IP")


if __name__ == "__main__":
    main()
