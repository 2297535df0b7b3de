#!/usr/bin/python3
"""Turn `tie_bench --benchmark_format=json` output into the Markdown tables of docs/performance.md.

Usage: /usr/bin/python3 scripts/perf_table.py out/bench.json

Reads BM_Inclusion/{scalar,batched,parallel}/<p>, BM_Sample/{scalar,batched,parallel}/<p>,
BM_Membership/<p> and BM_PeakFma (standard library only). With repetitions, the median aggregate
is used when present, else the mean of the iterations. Prints the tables and the ratios
batched/scalar, parallel/batched and membership/peak, each checked against the issue's targets.
"""
import json
import statistics
import sys

PROBLEMS = ["toy2d", "eightd", "moonlander", "quadrotor"]


def load(path):
    with open(path) as f:
        data = json.load(f)
    runs = {}
    for b in data.get("benchmarks", []):
        name = b.get("run_name") or b["name"]
        for suffix in ("/real_time",):
            if name.endswith(suffix):
                name = name[: -len(suffix)]
        kind = b.get("run_type", "iteration")
        agg = b.get("aggregate_name", "")
        entry = runs.setdefault(name, {"iterations": [], "median": None})
        if kind == "aggregate":
            if agg == "median":
                entry["median"] = b
        else:
            entry["iterations"].append(b)
    return data.get("context", {}), runs


def value(runs, name, key):
    entry = runs.get(name)
    if not entry:
        return None
    if entry["median"] is not None and key in entry["median"]:
        return float(entry["median"][key])
    vals = [float(b[key]) for b in entry["iterations"] if key in b]
    return statistics.mean(vals) if vals else None


def fmt_rate(v):
    if v is None:
        return "n/a"
    for unit, scale in (("G", 1e9), ("M", 1e6), ("k", 1e3)):
        if abs(v) >= scale:
            return f"{v / scale:.3g} {unit}/s"
    return f"{v:.3g} /s"


def fmt_ratio(v, target=None):
    if v is None:
        return "n/a"
    s = f"{v:.2f}x"
    if target is not None:
        s += " (ok)" if v >= target else f" (**below {target:g}x**)"
    return s


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    context, runs = load(argv[1])
    out = []
    if context:
        out.append(
            f"Run: {context.get('date', '?')}, {context.get('num_cpus', '?')} CPUs at "
            f"{context.get('mhz_per_cpu', '?')} MHz, load average "
            f"{', '.join(f'{x:.2f}' for x in context.get('load_avg', []))}, "
            f"library build type {context.get('library_build_type', '?')}, kernels "
            f"{context.get('tie_isa', '?')}, CPUs allowed {context.get('cpus_allowed', '?')}."
        )
        allowed = context.get("cpus_allowed")
        if allowed is not None and not str(allowed).startswith("1 "):
            out.append("")
            out.append("Not pinned to one CPU: the batched / scalar ratios below may be inflated "
                       "(docs/performance.md, \"Pin when you measure\").")
        out.append("")

    out.append("### Alg. 2, vertex inclusion (vertices decided per second)")
    out.append("")
    out.append("| problem | scalar | batched | parallel (2 thr.) | batched / scalar | parallel / batched | kept |")
    out.append("|---|---|---|---|---|---|---|")
    for p in PROBLEMS:
        s = value(runs, f"BM_Inclusion/scalar/{p}", "items_per_second")
        b = value(runs, f"BM_Inclusion/batched/{p}", "items_per_second")
        q = value(runs, f"BM_Inclusion/parallel/{p}", "items_per_second")
        inside = value(runs, f"BM_Inclusion/batched/{p}", "inside")
        strict = p in ("eightd", "quadrotor")
        out.append(
            f"| {p} | {fmt_rate(s)} | {fmt_rate(b)} | {fmt_rate(q)} | "
            f"{fmt_ratio(b / s if s and b else None, 10 if strict else None)} | "
            f"{fmt_ratio(q / b if q and b else None, 1.7 if strict else None)} | "
            f"{'n/a' if inside is None else f'{100 * inside:.0f}%'} |"
        )
    out.append("")

    out.append("### Alg. 1, time-informed sampling (samples returned per second)")
    out.append("")
    out.append("| problem | scalar | batched | parallel (2 thr.) | batched / scalar | parallel / batched | fallback ratio (scalar / batched) |")
    out.append("|---|---|---|---|---|---|---|")
    for p in PROBLEMS:
        s = value(runs, f"BM_Sample/scalar/{p}", "items_per_second")
        b = value(runs, f"BM_Sample/batched/{p}", "items_per_second")
        q = value(runs, f"BM_Sample/parallel/{p}", "items_per_second")
        fs = value(runs, f"BM_Sample/scalar/{p}", "fallback_ratio")
        fb = value(runs, f"BM_Sample/batched/{p}", "fallback_ratio")
        fr = "n/a" if fs is None or fb is None else f"{fs:.3f} / {fb:.3f}"
        out.append(
            f"| {p} | {fmt_rate(s)} | {fmt_rate(b)} | {fmt_rate(q)} | "
            f"{fmt_ratio(b / s if s and b else None, 5)} | "
            f"{fmt_ratio(q / b if q and b else None)} | {fr} |"
        )
    out.append("")

    peak = value(runs, "BM_PeakFma", "flops")
    out.append("### Membership kernel against the FMA peak (FP64)")
    out.append("")
    out.append("| benchmark | tests per second | flops | fraction of BM_PeakFma |")
    out.append("|---|---|---|---|")
    for p in PROBLEMS:
        t = value(runs, f"BM_Membership/{p}", "items_per_second")
        f = value(runs, f"BM_Membership/{p}", "flops")
        frac = "n/a"
        if f and peak:
            frac = f"{100 * f / peak:.0f}%"
            if p == "eightd":
                frac += " (ok)" if f / peak >= 0.25 else " (**below 25%**)"
        out.append(f"| BM_Membership/{p} | {fmt_rate(t)} | {fmt_rate(f)} | {frac} |")
    out.append(f"| BM_PeakFma | | {fmt_rate(peak)} | 100% |")
    print("\n".join(out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
