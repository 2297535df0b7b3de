# quadrotor3d: a quadrotor linearised about hover (docs/problems.md). State
# x = [x, y, z, u, v, w, phi, theta, psi, p, q, r]: position, velocity, roll / pitch / yaw and the
# body rates; inputs [f_t, tau_x, tau_y, tau_z] (thrust about hover and the three torques).
# g = 9.81, m = 1, I_x = I_y = I_z = 1 (as for the planar quadrotor).
name: quadrotor3d
description: "12-D quadrotor linearised about hover, flying through a window in a wall and around a pillar"
dynamics:
  A:
    - [0, 0, 0, 1, 0, 0, 0,     0,    0, 0, 0, 0]   # x' = u
    - [0, 0, 0, 0, 1, 0, 0,     0,    0, 0, 0, 0]   # y' = v
    - [0, 0, 0, 0, 0, 1, 0,     0,    0, 0, 0, 0]   # z' = w
    - [0, 0, 0, 0, 0, 0, 0,     9.81, 0, 0, 0, 0]   # u' = g theta
    - [0, 0, 0, 0, 0, 0, -9.81, 0,    0, 0, 0, 0]   # v' = -g phi
    - [0, 0, 0, 0, 0, 0, 0,     0,    0, 0, 0, 0]   # w' = f_t / m
    - [0, 0, 0, 0, 0, 0, 0,     0,    0, 1, 0, 0]   # phi' = p
    - [0, 0, 0, 0, 0, 0, 0,     0,    0, 0, 1, 0]   # theta' = q
    - [0, 0, 0, 0, 0, 0, 0,     0,    0, 0, 0, 1]   # psi' = r
    - [0, 0, 0, 0, 0, 0, 0,     0,    0, 0, 0, 0]   # p' = tau_x / I_x
    - [0, 0, 0, 0, 0, 0, 0,     0,    0, 0, 0, 0]   # q' = tau_y / I_y
    - [0, 0, 0, 0, 0, 0, 0,     0,    0, 0, 0, 0]   # r' = tau_z / I_z
  B:
    - [0, 0, 0, 0]
    - [0, 0, 0, 0]
    - [0, 0, 0, 0]
    - [0, 0, 0, 0]
    - [0, 0, 0, 0]
    - [1, 0, 0, 0]       # 1 / m
    - [0, 0, 0, 0]
    - [0, 0, 0, 0]
    - [0, 0, 0, 0]
    - [0, 1, 0, 0]       # 1 / I_x
    - [0, 0, 1, 0]       # 1 / I_y
    - [0, 0, 0, 1]       # 1 / I_z
controls:
  box: {lower: [-1, -1, -1, -1], upper: [1, 1, 1, 1]}
state_bounds:   # x in [-3.5, 3.5]; y, z in [-1, 1]; u, v, w in [-1.5, 1.5]; phi, theta, psi in
                # [-0.5, 0.5]; p, q, r in [-1.5, 1.5]
  lower: [-3.5, -1, -1, -1.5, -1.5, -1.5, -0.5, -0.5, -0.5, -1.5, -1.5, -1.5]
  upper: [ 3.5,  1,  1,  1.5,  1.5,  1.5,  0.5,  0.5,  0.5,  1.5,  1.5,  1.5]
start: [-1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
goal: {center: [2.5, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], radius: 2}
obstacles:
  workspace3d:
    position: [0, 1, 2]                           # (x, y, z)
    orientation: {roll: 6, pitch: 7, yaw: 8}      # the body turns with phi, theta, psi
    robot: {size: [0.5, 0.5, 0.1]}                # a flat box
    boxes:
      # A wall at x = 0 with a window y in (-0.75, 0.75), z in (-0.75, 0.75):
      - {center: [0, -1.125, 0], size: [0.4, 0.75, 3]}   # y < -0.75
      - {center: [0, 1.125, 0], size: [0.4, 0.75, 3]}    # y > 0.75
      - {center: [0, 0, 1.125], size: [0.4, 1.5, 0.75]}  # above the window
      - {center: [0, 0, -1.125], size: [0.4, 1.5, 0.75]} # below the window
      # A square pillar behind it, turned by 45 degrees about z (y in (0.32, 0.88) at x = 1.5):
      - {center: [1.5, 0.6, 0], size: [0.4, 0.4, 3], rpy: [0, 0, 0.7853981633974483]}
planner:        # SST; L2 distance on the full state
  step: 0.05
  min_steps: 1
  max_steps: 20
  selection_radius: 0.2
  pruning_radius: 0.1
  goal_bias: 0.05
tie:
  delta: 0.1
  n_s: 10
  horizon: 20
