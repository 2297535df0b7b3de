# quadrotor_free: quadrotor.yaml without obstacles (docs/problems.md), the set-up of the
# fallback-ratio and candidate-vertex studies. A planar quadrotor linearised about hover. State
# x = [x, z, u, w, q, theta] (position, body velocities, pitch rate, pitch); inputs
# [f_t, tau_y]. g = 9.81, m = 1, I_y = 1 (the paper does not state m and I_y).
name: quadrotor_free
description: "6-D planar quadrotor linearised about hover, no obstacles"
dynamics:
  A:
    - [0, 0, 1, 0, 0,  0]      # x' = u
    - [0, 0, 0, 1, 0,  0]      # z' = w
    - [0, 0, 0, 0, 0, -9.81]   # u' = -g theta
    - [0, 0, 0, 0, 0,  0]      # w' = f_t / m
    - [0, 0, 0, 0, 0,  0]      # q' = tau_y / I_y
    - [0, 0, 0, 0, 1,  0]      # theta' = q
  B:
    - [0, 0]
    - [0, 0]
    - [0, 0]
    - [1, 0]             # 1 / m
    - [0, 1]             # 1 / I_y
    - [0, 0]
controls:
  box: {lower: [-1, -1], upper: [1, 1]}   # f_t, tau_y in [-1, 1]
state_bounds:            # x in [-4, 4], z, u, w in [-3, 3], q in [-2, 2], theta in [-0.6, 0.6]
  lower: [-4, -3, -3, -3, -2, -0.6]
  upper: [ 4,  3,  3,  3,  2,  0.6]
start: [-2.5, 0, 0, 0, 0, 0]
goal: {center: [2.5, 0, 0, 0, 0, 0], radius: 1}   # the paper's E(x_g, I)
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
  horizon: 20            # library horizon [s]
