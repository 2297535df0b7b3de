#!/usr/bin/python3
"""Plot a 2-D reachability library like Fig. 2 of the paper.

Reads the JSON of `tie reach PROBLEM` (a file, or stdin for "-" / no argument) and writes a
PNG with one panel per time t (default 2, 5, 8): the forward set F(t) and the backward set
B(T - t) of cost T (default 10), each as its member ellipses (light lines) with their
intersection filled, the time-informed slice F(t) ∩ B(T - t) shaded, the start, and the goal
circle. With --problem-yaml (and python3-yaml installed) the state-box obstacles are drawn too.

Run with Debian's /usr/bin/python3 (it has matplotlib and numpy).

    build/apps/tie/tie reach problems/toy2d.yaml | /usr/bin/python3 scripts/plot_reach.py \
        --out out/toy2d_reach.png --problem-yaml problems/toy2d.yaml

With --summary it also prints, for every panel time, the area of F(t) (the intersection of its
members, by grid counting) and the area of its smallest member ellipse.
"""

import argparse
import json
import math
import sys

import numpy as np

FORWARD_COLOUR = "tab:blue"
BACKWARD_COLOUR = "tab:red"
INTERSECTION_COLOUR = "tab:purple"
GRID_CELLS = 600  # membership grid per axis


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("reach_json", nargs="?", default="-",
                   help="output of `tie reach` ('-' or omitted: stdin)")
    p.add_argument("--times", default="2,5,8",
                   help="comma-separated panel times t (default 2,5,8)")
    p.add_argument("--cost", type=float, default=10.0,
                   help="cost T: B(T - t) is drawn with F(t) (default 10)")
    p.add_argument("--out", default="reach.png", help="PNG to write (default reach.png)")
    p.add_argument("--problem-yaml", default=None,
                   help="problem file: draws its state-box obstacles and uses its start and "
                        "goal (needs python3-yaml; skipped quietly without it)")
    p.add_argument("--labels", default="x,xdot",
                   help="names of the two states for the axes (default x,xdot)")
    p.add_argument("--summary", action="store_true",
                   help="also print the areas of F(t) at the panel times")
    args = p.parse_args(argv)
    try:
        args.times = [float(s) for s in args.times.split(",") if s.strip()]
    except ValueError:
        p.error("--times: expected comma-separated numbers, got %r" % args.times)
    if not args.times:
        p.error("--times: no times given")
    if not (math.isfinite(args.cost) and args.cost > 0):
        p.error("--cost: must be > 0 and finite")
    args.labels = [s.strip() for s in args.labels.split(",")]
    if len(args.labels) != 2:
        p.error("--labels: expected two comma-separated names")
    return args


def load_reach(path):
    if path == "-":
        doc = json.load(sys.stdin)
    else:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    for key in ("dimension", "delta", "forward", "backward", "goal_inflation"):
        if key not in doc:
            sys.exit("plot_reach.py: %s: not `tie reach` output (no %r)" % (path, key))
    if doc["dimension"] != 2:
        sys.exit("plot_reach.py: needs a 2-D problem, this one is %d-D" % doc["dimension"])
    return doc


def load_problem_yaml(path):
    """Start, goal and state boxes from a problem file, or None without python3-yaml."""
    try:
        import yaml  # noqa: PLC0415 (optional dependency)
    except ImportError:
        return None
    with open(path, encoding="utf-8") as f:
        return yaml.safe_load(f)


def members(entry):
    """(center, shape, inverse shape) of every member ellipse of one library set."""
    out = []
    for e in entry["ellipsoids"]:
        c = np.asarray(e["center"], dtype=float)
        q = np.asarray(e["shape"], dtype=float)
        q = 0.5 * (q + q.T)
        out.append((c, q, np.linalg.inv(q)))
    return out


def nearest(doc, key, t):
    """Index of the grid point nearest to t, clamped to the library."""
    last = len(doc[key]) - 1
    return min(max(int(round(t / doc["delta"])), 0), last)


def boundary(c, q, points=256):
    """Points of the boundary of E(c, Q) = {x : (x-c)^T Q^-1 (x-c) <= 1}."""
    w, v = np.linalg.eigh(q)
    theta = np.linspace(0.0, 2.0 * np.pi, points)
    circle = np.vstack([np.cos(theta), np.sin(theta)])
    return c[:, None] + v @ (np.sqrt(np.maximum(w, 0.0))[:, None] * circle)


def inside_all(sets, xx, yy):
    """Membership of grid points in the intersection of the given ellipses."""
    mask = np.ones(xx.shape, dtype=bool)
    for c, _, qinv in sets:
        dx, dy = xx - c[0], yy - c[1]
        d2 = qinv[0, 0] * dx * dx + 2.0 * qinv[0, 1] * dx * dy + qinv[1, 1] * dy * dy
        mask &= d2 <= 1.0 + 1e-9
    return mask


def bbox(sets):
    """Bounding box of the intersection of ellipses: the intersection of their boxes."""
    lo = np.full(2, -np.inf)
    hi = np.full(2, np.inf)
    for c, q, _ in sets:
        r = np.sqrt(np.diag(q))
        lo = np.maximum(lo, c - r)
        hi = np.minimum(hi, c + r)
    return lo, hi


def grid_over(lo, hi):
    xs = np.linspace(lo[0], hi[0], GRID_CELLS)
    ys = np.linspace(lo[1], hi[1], GRID_CELLS)
    xx, yy = np.meshgrid(xs, ys)
    cell = (xs[1] - xs[0]) * (ys[1] - ys[0])
    return xx, yy, cell


def area_of_intersection(sets):
    lo, hi = bbox(sets)
    if np.any(hi <= lo):
        return 0.0
    xx, yy, cell = grid_over(lo, hi)
    return float(inside_all(sets, xx, yy).sum() * cell)


def print_summary(doc, times):
    print("problem %s: %d grid points (delta %g, horizon %g), goal inflation %.4f"
          % (doc.get("problem", "?"), len(doc["forward"]), doc["delta"],
             (len(doc["forward"]) - 1) * doc["delta"], doc["goal_inflation"]))
    for t in times:
        k = nearest(doc, "forward", t)
        sets = members(doc["forward"][k])
        smallest = min(math.pi * math.sqrt(np.linalg.det(q)) for _, q, _ in sets)
        print("  F(t = %g): area %.4f (intersection of %d ellipse%s), smallest member %.4f"
              % (k * doc["delta"], area_of_intersection(sets), len(sets),
                 "" if len(sets) == 1 else "s", smallest))


def draw_state_boxes(ax, problem):
    import matplotlib.patches as patches  # noqa: PLC0415

    boxes = ((problem or {}).get("obstacles") or {}).get("state_boxes") or []
    for i, b in enumerate(boxes):
        lo, hi = b["lower"], b["upper"]
        ax.add_patch(patches.Rectangle((lo[0], lo[1]), hi[0] - lo[0], hi[1] - lo[1],
                                       facecolor="0.55", edgecolor="0.25", alpha=0.45,
                                       hatch="//", zorder=3, label="obstacle" if i == 0 else None))


def main(argv):
    args = parse_args(argv)
    doc = load_reach(args.reach_json)
    if args.summary:
        print_summary(doc, args.times)

    import matplotlib  # noqa: PLC0415

    matplotlib.use("Agg")
    import matplotlib.patches as patches  # noqa: PLC0415
    import matplotlib.pyplot as plt  # noqa: PLC0415

    problem = load_problem_yaml(args.problem_yaml) if args.problem_yaml else None
    start = np.asarray(doc["forward"][0]["ellipsoids"][0]["center"], dtype=float)
    goal_set = doc["backward"][0]["ellipsoids"][0]
    goal = np.asarray(goal_set["center"], dtype=float)
    # B(0) is the inflated goal ball: radius r + inflation.
    goal_radius = math.sqrt(goal_set["shape"][0][0]) - doc["goal_inflation"]
    bounds = None
    if problem:
        start = np.asarray(problem.get("start", start), dtype=float)
        g = problem.get("goal") or {}
        goal = np.asarray(g.get("center", goal), dtype=float)
        goal_radius = float(g.get("radius", goal_radius))
        sb = problem.get("state_bounds")
        if sb:
            bounds = (np.asarray(sb["lower"], dtype=float), np.asarray(sb["upper"], dtype=float))

    panels = []
    for t in args.times:
        kf = nearest(doc, "forward", t)
        kb = nearest(doc, "backward", args.cost - t)
        panels.append((t, kf, kb, members(doc["forward"][kf]), members(doc["backward"][kb])))

    # One view for all panels: the state bounds if known, else what the sets need.
    if bounds is not None:
        lo, hi = bounds
    else:
        lo = np.minimum(start, goal - goal_radius)
        hi = np.maximum(start, goal + goal_radius)
        for _, _, _, fs, bs in panels:
            for sets in (fs, bs):
                slo, shi = bbox(sets)
                lo = np.minimum(lo, slo)
                hi = np.maximum(hi, shi)
    pad = 0.05 * (hi - lo)
    lo, hi = lo - pad, hi + pad
    xx, yy, _ = grid_over(lo, hi)

    fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 4.4), squeeze=False)
    for ax, (t, kf, kb, fs, bs) in zip(axes[0], panels):
        in_f = inside_all(fs, xx, yy)
        in_b = inside_all(bs, xx, yy)
        extent = (lo[0], hi[0], lo[1], hi[1])
        for mask, colour, alpha in ((in_f, FORWARD_COLOUR, 0.22), (in_b, BACKWARD_COLOUR, 0.22),
                                    (in_f & in_b, INTERSECTION_COLOUR, 0.75)):
            rgba = np.zeros(mask.shape + (4,))
            rgba[..., :3] = matplotlib.colors.to_rgb(colour)
            rgba[..., 3] = np.where(mask, alpha, 0.0)
            ax.imshow(rgba, extent=extent, origin="lower", interpolation="nearest",
                      aspect="auto", zorder=1)
        for sets, colour in ((fs, FORWARD_COLOUR), (bs, BACKWARD_COLOUR)):
            for c, q, _ in sets:
                b = boundary(c, q)
                ax.plot(b[0], b[1], color=colour, lw=0.6, alpha=0.45, zorder=2)
        draw_state_boxes(ax, problem)
        ax.add_patch(patches.Circle(goal, goal_radius, fill=False, color="k", lw=1.5, zorder=4))
        ax.plot(*start, "ko", ms=5, zorder=5)
        ax.annotate("start", start, textcoords="offset points", xytext=(5, 5), zorder=5)
        ax.annotate("goal", goal, textcoords="offset points", xytext=(5, 5), zorder=5)
        # Proxy artists for the legend.
        ax.plot([], [], color=FORWARD_COLOUR, lw=4, alpha=0.5, label="F(%g)" % (kf * doc["delta"]))
        ax.plot([], [], color=BACKWARD_COLOUR, lw=4, alpha=0.5,
                label="B(%g)" % (kb * doc["delta"]))
        ax.plot([], [], color=INTERSECTION_COLOUR, lw=4, label="F ∩ B")
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_xlabel(args.labels[0])
        ax.set_ylabel(args.labels[1])
        ax.set_title("t = %g, T - t = %g" % (t, args.cost - t))
        ax.legend(loc="lower right", fontsize=8, framealpha=0.85)
    fig.suptitle("%s: %s library, T = %g" % (doc.get("problem", "?"), doc.get("method", "?"),
                                             args.cost))
    fig.tight_layout()
    fig.savefig(args.out, dpi=130)
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
