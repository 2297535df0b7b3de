"""Fallback ratio of Algorithm 1 against n_s on toy2d and quadrotor_free (docs/results.md (c)).

For each problem: plan with TIE to get a realistic best cost T, then draw samples at T for
several n_s and count how many fall back to a uniform sample of the state bounds.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/fallback_study.py --out fallback.png
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import tie  # noqa: E402

PROBLEMS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "problems")
N_S = [1, 2, 5, 10, 20, 50]

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", default="fallback_study.png")
parser.add_argument("--count", type=int, default=100000, help="samples per point")
parser.add_argument("--iterations", type=int, default=50000, help="planning budget")
args = parser.parse_args()

fig, ax = plt.subplots(figsize=(5, 3.5))
for name in ("toy2d", "quadrotor_free"):
    problem = tie.load_problem(os.path.join(PROBLEMS, name + ".yaml"))
    plan = tie.plan(problem, "tie", iterations=args.iterations, seed=1)
    assert plan.solved, name
    library = tie.ReachLibrary.build(problem)
    ratios = [library.sample(plan.cost, args.count, n_s=k, threads=2)["fallback"].mean()
              for k in N_S]
    # More attempts can only turn fallbacks into hits: sample i's first attempts are the same.
    assert all(a >= b for a, b in zip(ratios, ratios[1:])), ratios
    print(f"{name}: T = {plan.cost:.2f}, fallback ratio", " ".join(f"{r:.4f}" for r in ratios))
    ax.plot(N_S, ratios, "o-", label=f"{name} (T = {plan.cost:.2f})")
ax.set_xscale("log")
ax.set_xlabel("n_s (attempts before the uniform fallback)")
ax.set_ylabel("fallback ratio")
ax.legend()
fig.tight_layout()
fig.savefig(args.out, dpi=120)
print("figure:", args.out)
