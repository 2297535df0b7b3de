# chain4: a point mass in 2 dimensions, one double integrator per axis (docs/problems.md,
# "Integrator chains"): chain4 ... chain12 are one family for a sweep over the dimension.
# State x = [p1, v1, p2, v2] (position and velocity per axis); inputs
# u = [a1, a2] in [-1, 1] (the accelerations). A block in (p1, p2) stands between the
# start and the goal, at every value of the other coordinates.
name: chain4
description: "4-D: a point mass in 2 dimensions (double integrators) around a block"
dynamics:
  A:
    - [0, 1, 0, 0]   # p1' = v1
    - [0, 0, 0, 0]   # v1' = a1
    - [0, 0, 0, 1]   # p2' = v2
    - [0, 0, 0, 0]   # v2' = a2
  B:
    - [0, 0]
    - [1, 0]
    - [0, 0]
    - [0, 1]
controls:
  box: {lower: [-1, -1], upper: [1, 1]}
state_bounds:            # positions in [-3, 3], velocities in [-2, 2]
  lower: [-3, -2, -3, -2]
  upper: [3, 2, 3, 2]
start: [-2, 0, 0, 0]   # at rest at p1 = -2
goal: {center: [2, 0, 0, 0], radius: 2}   # at rest at p1 = 2
obstacles:
  state_boxes:           # p1 in [-0.5, 0.5], p2 in [-1.5, 1.5], anything else
    - lower: [-0.5, -2, -1.5, -2]
      upper: [0.5, 2, 1.5, 2]
planner: {step: 0.05, min_steps: 1, max_steps: 20, selection_radius: 0.2, pruning_radius: 0.1,
          goal_bias: 0.05}
tie: {delta: 0.1, n_s: 10, horizon: 20}
