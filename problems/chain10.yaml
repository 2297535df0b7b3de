# chain10: a point in the plane driven by a 5th-order integrator per axis (docs/problems.md,
# "Integrator chains"). State x = [x, x', x'', x''', x^(4), y, y', y'', y''', y^(4)]
# (position and its first 4 derivatives per axis); inputs u = [u_x, u_y] in [-1, 1]
# (the 5-th derivatives). One family, chain4 ... chain12 (k = 2 .. 6 per axis), for a
# sweep over the dimension.
name: chain10
description: "10-D: two 5th-order integrators (x and y), around a block in the plane"
dynamics:
  A:
    - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0]   # d/dt x = x'
    - [0, 0, 1, 0, 0, 0, 0, 0, 0, 0]   # d/dt x' = x''
    - [0, 0, 0, 1, 0, 0, 0, 0, 0, 0]   # d/dt x'' = x'''
    - [0, 0, 0, 0, 1, 0, 0, 0, 0, 0]   # d/dt x''' = x^(4)
    - [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]   # d/dt x^(4) = u_x
    - [0, 0, 0, 0, 0, 0, 1, 0, 0, 0]   # d/dt y = y'
    - [0, 0, 0, 0, 0, 0, 0, 1, 0, 0]   # d/dt y' = y''
    - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0]   # d/dt y'' = y'''
    - [0, 0, 0, 0, 0, 0, 0, 0, 0, 1]   # d/dt y''' = y^(4)
    - [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]   # d/dt y^(4) = u_y
  B:
    - [0, 0]
    - [0, 0]
    - [0, 0]
    - [0, 0]
    - [1, 0]
    - [0, 0]
    - [0, 0]
    - [0, 0]
    - [0, 0]
    - [0, 1]
controls:
  box: {lower: [-1, -1], upper: [1, 1]}
state_bounds:            # positions in [-3, 3], every derivative in [-2, 2]
  lower: [-3, -2, -2, -2, -2, -3, -2, -2, -2, -2]
  upper: [3, 2, 2, 2, 2, 3, 2, 2, 2, 2]
start: [-2, 0, 0, 0, 0, 0, 0, 0, 0, 0]   # at rest at (-2, 0)
goal: {center: [2, 0, 0, 0, 0, 0, 0, 0, 0, 0], radius: 1}   # at rest at (2, 0)
obstacles:
  state_boxes:           # the block x in [-0.5, 0.5], y in [-1.5, 1.5], at any derivatives
    - lower: [-0.5, -2, -2, -2, -2, -1.5, -2, -2, -2, -2]
      upper: [0.5, 2, 2, 2, 2, 1.5, 2, 2, 2, 2]
planner: {step: 0.05, min_steps: 1, max_steps: 20, selection_radius: 0.2, pruning_radius: 0.1,
          goal_bias: 0.05}
tie: {delta: 0.1, n_s: 10, horizon: 20}
