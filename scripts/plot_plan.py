#!/usr/bin/python3
"""Draw SST trees and paths over the obstacles, like the paper's Fig. 1.

Input: one or more plot documents written by `tie plan --plot` / `--save-tree` (the plan JSON
plus "tree" and "problem_geometry"). Several documents are drawn side by side (e.g. uniform vs
tie). Run with Debian's /usr/bin/python3 (matplotlib).
"""
import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.patches import Circle, Rectangle  # noqa: E402


def draw(ax, doc):
    geo = doc["problem_geometry"]
    lo, hi = geo["state_bounds"]
    active = [e["points"] for e in doc["tree"] if e["active"]]
    inactive = [e["points"] for e in doc["tree"] if not e["active"]]
    ax.add_collection(LineCollection(inactive, colors="0.8", linewidths=0.4))
    ax.add_collection(LineCollection(active, colors="tab:green", linewidths=0.6))
    for b_lo, b_hi in geo["state_boxes"]:
        ax.add_patch(Rectangle((b_lo[0], b_lo[1]), b_hi[0] - b_lo[0], b_hi[1] - b_lo[1],
                               facecolor="0.35", edgecolor="black", zorder=3))
    goal = geo["goal"]
    # The goal ball in the plotted plane (coordinates 0 and 1); a goal on other coordinates
    # (its "indices") has no circle there.
    if goal.get("indices", [0, 1])[:2] == [0, 1]:
        ax.add_patch(Circle(goal["center"][:2], goal["radius"], facecolor="none",
                            edgecolor="tab:blue", linewidth=1.5, zorder=4))
    ax.plot(*geo["start"][:2], "o", color="black", zorder=5)
    if doc["solved"]:
        xs = [s[0] for s in doc["states"]]
        ys = [s[1] for s in doc["states"]]
        ax.plot(xs, ys, color="tab:red", linewidth=2.0, zorder=6)
    cost = f"{doc['cost']:.2f} s" if doc["solved"] else "unsolved"
    stats = doc["stats"]
    ax.set_title(f"{doc['problem']} — {doc['strategy']}: cost {cost}\n"
                 f"{stats['iterations']} iterations, {stats['vertices']} vertices")
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_xlabel("x")
    ax.set_ylabel("xdot")


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("documents", nargs="+", help="plot documents (JSON)")
    parser.add_argument("--out", required=True, help="PNG to write")
    args = parser.parse_args()
    docs = []
    for path in args.documents:
        with open(path) as f:
            docs.append(json.load(f))
    fig, axes = plt.subplots(1, len(docs), figsize=(6 * len(docs), 4.5), squeeze=False)
    for ax, doc in zip(axes[0], docs):
        draw(ax, doc)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
