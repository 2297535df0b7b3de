"""A user's own LTI system in numpy: its problem, reachability library, samples and a plan.

A planar double integrator (state [px, py, vx, vy], acceleration u in the unit disc, an
ellipsoidal control set) must cross a wall with a gap. The problem is given as values
(tie.Problem takes the keys of a problem file), checked like a file; the library gives Alg. 1
samples and Alg. 2 decisions as numpy arrays; tie.plan runs the batch-aware SST with TIE.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/custom_system.py [--iterations N]
"""

import argparse

import numpy as np

import tie

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--iterations", type=int, default=30000)
args = parser.parse_args()

# x' = A x + B u: positions integrate velocities, velocities integrate the acceleration u.
A = np.block([[np.zeros((2, 2)), np.eye(2)], [np.zeros((2, 4))]])
B = np.vstack([np.zeros((2, 2)), np.eye(2)])
problem = tie.Problem(
    name="double_integrator",
    dynamics={"A": A, "B": B},
    controls={"ellipsoid": {"center": np.zeros(2), "shape": np.eye(2)}},  # |u| <= 1
    state_bounds={"lower": [-5, -5, -2, -2], "upper": [5, 5, 2, 2]},
    start=[-4, 0, 0, 0],
    goal={"center": [4, 0, 0, 0], "radius": 0.5},
    # A wall at px in [-0.5, 0.5] except for the gap py in [1, 2], for every velocity.
    obstacles={"state_boxes": [{"lower": [-0.5, -5, -2, -2], "upper": [0.5, 1, 2, 2]},
                               {"lower": [-0.5, 2, -2, -2], "upper": [0.5, 5, 2, 2]}]},
    planner={"step": 0.05, "max_steps": 20, "selection_radius": 0.3, "pruning_radius": 0.15},
    tie={"delta": 0.1, "horizon": 15},
)
print(problem, "start", problem.start)

# A typo is caught like in a file, with the reader's message.
try:
    tie.Problem(**{**problem.to_dict(), "tie": {"horizn": 15}})
except ValueError as error:
    print("rejected:", error)

library = tie.ReachLibrary.build(problem)
center, shape = library.forward(20)[0]  # F(2 s): the trace-weighted member
print(f"library: {library.size} grid points of {library.delta} s; F(2 s) centre {center}, "
      f"widest semi-axis {np.sqrt(np.linalg.eigvalsh(shape).max()):.3f}")

# Alg. 1 at a cost of 8 s: every sample that is not a fallback passes Alg. 2 at its own time.
samples = library.sample(8.0, 20000, seed=1)
informed = ~samples["fallback"]
keep = library.inside(8.0, samples["t"][informed], samples["x"][informed])
print(f"samples: {informed.mean():.1%} informed, {keep.mean():.1%} of those kept by Alg. 2")
assert keep.all()

results = {}
for strategy in ("uniform", "tie"):
    plan = tie.plan(problem, strategy, iterations=args.iterations, seed=1, batch=8)
    results[strategy] = plan
    states = plan.states
    if plan.solved:
        # The path starts at the start and ends in the goal ball, inside the state bounds.
        assert np.array_equal(states[0], problem.start)
        assert np.linalg.norm(states[-1] - [4, 0, 0, 0]) <= 0.5
        assert np.all(np.abs(states[:, :2]) <= 5)
        steps = plan.steps.sum()
        assert len(states) == steps + 1 and np.isclose(plan.cost, steps * plan.step)
    print(f"{strategy:8s} cost {plan.cost}, {plan.stats.vertices} vertices, "
          f"{plan.stats.rejected_by_inclusion} candidates rejected by Alg. 2")
assert results["tie"].solved
