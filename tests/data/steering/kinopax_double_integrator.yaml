# The 6-D double integrator of the Kino-PAX benchmarks (a test fixture for ZohSteering and
# `tie bound`, not a shipped problem): x = [x, y, z, vx, vy, vz], u = [ax, ay, az] in
# [-0.2, 0.2]^3, positions in [0, 1]^3, velocities in [-0.3, 0.3]^3, a full-state goal of
# radius 0.05 and steps of 0.1 s. Its ZOH minimum time at that step is about 4.2 s.
name: kinopax_double_integrator
description: "6-D double integrator (Kino-PAX), obstacle-free, full-state goal"
dynamics:
  A:
    - [0, 0, 0, 1, 0, 0]
    - [0, 0, 0, 0, 1, 0]
    - [0, 0, 0, 0, 0, 1]
    - [0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0]
  B:
    - [0, 0, 0]
    - [0, 0, 0]
    - [0, 0, 0]
    - [1, 0, 0]
    - [0, 1, 0]
    - [0, 0, 1]
controls:
  box: {lower: [-0.2, -0.2, -0.2], upper: [0.2, 0.2, 0.2]}
state_bounds:
  lower: [0, 0, 0, -0.3, -0.3, -0.3]
  upper: [1, 1, 1, 0.3, 0.3, 0.3]
start: [0.1, 0.08, 0.05, 0, 0, 0]
goal: {center: [0.8, 0.95, 0.9, 0, 0, 0], radius: 0.05}
planner:
  step: 0.1
  min_steps: 1
  max_steps: 20
  selection_radius: 0.2
  pruning_radius: 0.1
  goal_bias: 0.05
tie:
  delta: 0.1
  n_s: 10
  horizon: 20
