#!/usr/bin/python3
"""The tables of docs/results.md, computed from the studies of scripts/paper_studies.sh.

    /usr/bin/python3 scripts/study_report.py OUT > tables.md

Medians and interquartile ranges over trials; a trial without a solution at a time counts as
+infinity there (so a median is infinite when fewer than half the trials are solved).
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study_data  # noqa: E402

INF = math.inf


def med_iqr(values):
    v = np.array([INF if math.isnan(x) else x for x in values])
    # percentiles interpolate, and inf - inf is nan: a quantile reaching an unsolved trial is ∞
    med, q1, q3 = (INF if math.isnan(q) else q
                   for q in (np.median(v), np.percentile(v, 25), np.percentile(v, 75)))
    fmt = lambda x: "∞" if math.isinf(x) else f"{x:.2f}"  # noqa: E731
    return med, f"{fmt(med)} [{fmt(q1)}, {fmt(q3)}]"


def rank_sum_p(a, b):
    """Two-sided p-value of the Mann-Whitney U test (normal approximation with tie correction);
    unsolved trials count as +infinity, the worst rank."""
    a = [INF if math.isnan(x) else x for x in a]
    b = [INF if math.isnan(x) else x for x in b]
    values = sorted(a + b)
    ranks = {}
    i = 0
    while i < len(values):
        j = i
        while j + 1 < len(values) and values[j + 1] == values[i]:
            j += 1
        ranks[values[i]] = (i + j) / 2 + 1
        i = j + 1
    n1, n2 = len(a), len(b)
    u = sum(ranks[x] for x in a) - n1 * (n1 + 1) / 2
    n = n1 + n2
    ties = sum(c ** 3 - c for c in (values.count(v) for v in set(values)))
    var = n1 * n2 / 12 * ((n + 1) - ties / (n * (n - 1)))
    if var <= 0:
        return 1.0
    z = (abs(u - n1 * n2 / 2) - 0.5) / math.sqrt(var)
    return max(0.0, min(1.0, math.erfc(max(z, 0) / math.sqrt(2))))


def time_within(run, target):
    hit = np.where(run.best <= target)[0]
    return run.times[hit[0]] if len(hit) else INF


def convergence(path, out):
    data = study_data.load(path)
    verdicts = []
    for p, by in data.items():
        end = max(r.times[-1] for runs in by.values() for r in runs)
        times = [t for t in (2, 5, 10, 20, 40) if t <= end + 1e-9]
        best_any = min(np.nanmin(r.best) for runs in by.values() for r in runs
                       if not np.all(np.isnan(r.best)))
        out.append(f"\n### {p}\n")
        out.append(f"Best cost any trial found: {best_any:.2f} s. Cells: median [25%, 75%] of the best "
                   "cost (s) over trials; ∞ = unsolved.\n")
        out.append("| strategy | " + " | ".join(f"best cost at {t} s" for t in times) +
                   " | solved | median time to within 5% of the best | vertices, iterations at the end |")
        out.append("|---" * (len(times) + 4) + "|")
        at10, samples10 = {}, {}
        for s in study_data.strategy_order(by):
            runs = by[s]
            cells = []
            for t in times:
                m, text = med_iqr([r.best_at(t) for r in runs])
                cells.append(text)
                if t == 10:
                    at10[s] = m
                    samples10[s] = [r.best_at(t) for r in runs]
            solved = sum(1 for r in runs if not math.isnan(r.best[-1]))
            within = [time_within(r, 1.05 * best_any) for r in runs]
            w = float(np.median(within))
            vertices = np.median([r.vertices[-1] for r in runs])
            iterations = np.median([r.iterations[-1] for r in runs])
            out.append(f"| {s} | " + " | ".join(cells) + f" | {solved}/{len(runs)} | " +
                       (f"> {end:g} s" if math.isinf(w) else f"{w:.1f} s") +
                       f" | {vertices:.0f}, {iterations:.0f} |")
        if all(k in at10 for k in ("tie", "ip", "uniform")):
            ok = at10["tie"] < at10["ip"] < at10["uniform"]
            verdicts.append((p, at10["tie"], at10["ip"], at10["uniform"], ok,
                             rank_sum_p(samples10["tie"], samples10["ip"]),
                             rank_sum_p(samples10["ip"], samples10["uniform"])))
    if verdicts:
        out.append("\nMedian best cost at 10 s, the paper's order tie < ip < uniform:\n")
        out.append("p: two-sided Mann-Whitney U test of the two strategies' best costs at 10 s.\n")
        out.append("| problem | tie | ip | uniform | tie < ip < uniform | p (tie vs ip) | p (ip vs uniform) |")
        out.append("|---|---|---|---|---|---|---|")
        for p, t, i, u, ok, p1, p2 in verdicts:
            out.append(f"| {p} | {t:.2f} | {i:.2f} | {u:.2f} | {'yes' if ok else 'no'} | {p1:.3f} | {p2:.3f} |")


def candidates(path, out):
    data = study_data.load(path)
    for p, by in data.items():
        out.append(f"\n### candidate vertices, {p}\n")
        out.append("| strategy | generated at the end | kept (after Alg. 2) | iterations | "
                   "generated per iteration | best cost at the end |")
        out.append("|---|---|---|---|---|---|")
        for s in study_data.strategy_order(by):
            runs = by[s]
            gen = [r.candidates[-1] for r in runs]
            kept = [r.candidates[-1] - r.rejected_by_inclusion[-1] for r in runs]
            it = [r.iterations[-1] for r in runs]
            per = [g / i for g, i in zip(gen, it)]
            out.append(f"| {s} | {np.median(gen):.0f} | {np.median(kept):.0f} | {np.median(it):.0f} | "
                       f"{np.median(per):.3f} | {med_iqr([r.best[-1] for r in runs])[1]} |")


def fallback(path, out):
    data = study_data.load(path)
    out.append("\n### fallback ratio vs n_s\n")
    out.append("Median [25%, 75%] over trials of fallbacks / sampler calls for the whole run.\n")
    names = []
    for by in data.values():
        names += [s for s in by if s not in names]
    names = study_data.strategy_order(names)
    out.append("| problem | " + " | ".join(n.replace("tie ", "") for n in names) + " |")
    out.append("|---" * (len(names) + 1) + "|")
    for p, by in data.items():
        cells = []
        for s in names:
            q = study_data.quantiles([r.fallback_ratio() for r in by.get(s, [])])
            cells.append(f"{q[0]:.4f} [{q[1]:.4f}, {q[2]:.4f}]")
        out.append(f"| {p} | " + " | ".join(cells) + " |")
    out.append("\nBest cost at the end (median [IQR]):\n")
    out.append("| problem | " + " | ".join(n.replace("tie ", "") for n in names) + " |")
    out.append("|---" * (len(names) + 1) + "|")
    for p, by in data.items():
        out.append(f"| {p} | " + " | ".join(med_iqr([r.best[-1] for r in by.get(s, [])])[1]
                                            for s in names) + " |")


def variants(path, out, title):
    data = study_data.load(path)
    out.append(f"\n### {title}\n")
    out.append("| problem | variant | best cost at 2 s | at 5 s | at the end | iterations |")
    out.append("|---|---|---|---|---|---|")
    for p, by in data.items():
        for s in study_data.strategy_order(by):
            runs = by[s]
            out.append(f"| {p} | {s} | {med_iqr([r.best_at(2) for r in runs])[1]} | "
                       f"{med_iqr([r.best_at(5) for r in runs])[1]} | "
                       f"{med_iqr([r.best[-1] for r in runs])[1]} | "
                       f"{np.median([r.iterations[-1] for r in runs]):.0f} |")


def parallel(path, out):
    data = study_data.load(path)
    out.append("\n### batch size x threads (wall clock)\n")
    out.append("| problem | variant | iterations / s | vs threads=1 | best cost at 5 s | at the end |")
    out.append("|---|---|---|---|---|---|")
    for p, by in data.items():
        rate = {s: float(np.median([r.iterations[-1] / r.times[-1] for r in runs]))
                for s, runs in by.items()}
        for s in study_data.strategy_order(by):
            runs = by[s]
            base = s.replace("threads=2", "threads=1")
            ratio = f"{rate[s] / rate[base]:.2f}x" if base in rate and base != s else ""
            out.append(f"| {p} | {s} | {rate[s]:.0f} | {ratio} | "
                       f"{med_iqr([r.best_at(5) for r in runs])[1]} | "
                       f"{med_iqr([r.best[-1] for r in runs])[1]} |")


def samplers(path, out):
    """Study (g): tie with each sampler next to uniform and ip; the rank test of every variant
    against the paper's sampler (tie sampler=paper proposal=member) at the end of the budget."""
    data = study_data.load(path)
    ref = "tie sampler=paper proposal=member"
    for p, by in data.items():
        end = max(r.times[-1] for runs in by.values() for r in runs)
        times = [t for t in (1, 2, 5, 10, 20, 40) if t < end - 1e-9]
        out.append(f"\n### {p}\n")
        out.append("Cells: median [25%, 75%] of the best cost (s) over trials; ∞ = unsolved. "
                   f"p: two-sided Mann-Whitney U test against `{ref}` at the end ({end:g} s).\n")
        out.append("| planner | " + " | ".join(f"at {t:g} s" for t in times) +
                   " | at the end | solved | p vs paper sampler | fallbacks / sampler calls |")
        out.append("|---" * (len(times) + 5) + "|")
        final = {s: [r.best[-1] for r in runs] for s, runs in by.items()}
        for s in study_data.strategy_order(by):
            runs = by[s]
            cells = [med_iqr([r.best_at(t) for r in runs])[1] for t in times]
            solved = sum(1 for r in runs if not math.isnan(r.best[-1]))
            pval = (f"{rank_sum_p(final[s], final[ref]):.3f}" if ref in final and s != ref
                    else "")
            fb = study_data.quantiles([r.fallback_ratio() for r in runs])[0]
            out.append(f"| {s} | " + " | ".join(cells) + f" | {med_iqr(final[s])[1]} | "
                       f"{solved}/{len(runs)} | {pval} | " +
                       ("" if math.isnan(fb) else f"{fb:.4f}") + " |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("studies")
    a = ap.parse_args()
    out = []
    sections = [("convergence", "## (a) Convergence", convergence),
                ("candidates", "## (b) Candidate vertices", candidates),
                ("fallback", "## (c) Fallback ratio", fallback),
                ("directions", "## (d) Tightness: extra direction-tight ellipsoids",
                 lambda p, o: variants(p, o, "directions")),
                ("taugrid", "## (d) Alg. 2: the paper's tau grid vs the sound grid",
                 lambda p, o: variants(p, o, "tau grid")),
                ("parallel", "## (d) Batch size and threads", parallel),
                ("recheck", "## (e) TIE's tree recheck after an improvement",
                 lambda p, o: variants(p, o, "tree recheck")),
                ("samplers", "## (g) Convergence with each time-informed sampler", samplers)]
    for name, heading, fn in sections:
        path = os.path.join(a.studies, name)
        if os.path.exists(os.path.join(path, "results.csv")):
            out.append(heading)
            fn(path, out)
            out.append("")
    print("\n".join(out))


if __name__ == "__main__":
    main()
