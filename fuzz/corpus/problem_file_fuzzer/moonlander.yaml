# moonlander: a planar lander with three thrusters (docs/problems.md). State
# x = [x, z, xdot, zdot]; inputs u = [F_l, F_r, F_t].
name: moonlander
description: "4-D lander with left, right and vertical thrusters (asymmetric input box), descending past a rock and a ledge"
dynamics:
  A:
    - [0, 0, 1, 0]
    - [0, 0, 0, 1]
    - [0, 0, 0, 0]
    - [0, 0, 0, 0]
  B:
    - [ 0, 0, 0]
    - [ 0, 0, 0]
    - [-2, 1, 0]         # xdot' = -2 F_l + F_r
    - [ 0, 0, 1]         # zdot' = F_t
controls:
  box: {lower: [0, 0, -2], upper: [1, 1, 2]}   # F_l, F_r in [0, 1], F_t in [-2, 2]
state_bounds:            # x in [-4, 4], z in [-5, 2], xdot in [-3, 3], zdot in [-4, 4]
  lower: [-4, -5, -3, -4]
  upper: [ 4,  2,  3,  4]
start: [0, 1, 0, -2]
goal: {center: [0, -4, 0, 0], radius: 0.5}   # the paper's E(x_g, 0.25 I)
obstacles:
  workspace:
    position: [0, 1]     # the plane (x, z); no heading
    robot: {size: [0.4, 0.3]}
    boxes:
      - {center: [0, -1.5], size: [1.6, 0.8]}     # rock
      - {center: [2.0, -3.0], size: [1.0, 2.0]}   # ledge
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
