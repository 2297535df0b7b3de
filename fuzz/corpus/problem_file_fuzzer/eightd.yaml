# eightd: four copies of toy2d (docs/problems.md). State
# x = [x1, x1dot, x2, x2dot, x3, x3dot, x4, x4dot], four inputs u_i in [-1, 1].
name: eightd
description: "8-D LTI system: A = blkdiag(A2, A2, A2, A2), B = blkdiag(B2, B2, B2, B2) with toy2d's A2, B2"
dynamics:
  A:
    - [ 0.0, 0.5,  0.0, 0.0,  0.0, 0.0,  0.0, 0.0]
    - [-0.1, 0.2,  0.0, 0.0,  0.0, 0.0,  0.0, 0.0]
    - [ 0.0, 0.0,  0.0, 0.5,  0.0, 0.0,  0.0, 0.0]
    - [ 0.0, 0.0, -0.1, 0.2,  0.0, 0.0,  0.0, 0.0]
    - [ 0.0, 0.0,  0.0, 0.0,  0.0, 0.5,  0.0, 0.0]
    - [ 0.0, 0.0,  0.0, 0.0, -0.1, 0.2,  0.0, 0.0]
    - [ 0.0, 0.0,  0.0, 0.0,  0.0, 0.0,  0.0, 0.5]
    - [ 0.0, 0.0,  0.0, 0.0,  0.0, 0.0, -0.1, 0.2]
  B:
    - [0.0, 0.0, 0.0, 0.0]
    - [1.0, 0.0, 0.0, 0.0]
    - [0.0, 0.0, 0.0, 0.0]
    - [0.0, 1.0, 0.0, 0.0]
    - [0.0, 0.0, 0.0, 0.0]
    - [0.0, 0.0, 1.0, 0.0]
    - [0.0, 0.0, 0.0, 0.0]
    - [0.0, 0.0, 0.0, 1.0]
controls:
  box: {lower: [-1, -1, -1, -1], upper: [1, 1, 1, 1]}
state_bounds:            # x_i in [-5, 5], x_idot in [-3, 3]
  lower: [-5, -3, -5, -3, -5, -3, -5, -3]
  upper: [ 5,  3,  5,  3,  5,  3,  5,  3]
start: [-2, 0, 0, 0, 0, 0, 0, 0]
goal: {center: [2, 0, 0, 0, 0, 0, 0, 0], radius: 1}   # the paper's E(x_g, I)
obstacles:
  state_boxes:           # toy2d's box in (x1, x1dot), [-1, 1] in the six other dimensions
    - lower: [-1, 0.5, -1, -1, -1, -1, -1, -1]
      upper: [ 1, 2.5,  1,  1,  1,  1,  1,  1]
planner:                 # SST; L2 distance on the full state
  step: 0.05             # propagation step [s]
  min_steps: 1           # steps per control, at least
  max_steps: 20          # steps per control, at most
  selection_radius: 0.2
  pruning_radius: 0.1
  goal_bias: 0.05
tie:
  delta: 0.1             # reachability grid spacing [s]
  n_s: 10                # samples per time-informed draw
  horizon: 30            # library horizon [s]
