# toy2d: the paper's 2-D LTI example (section VII), with this project's obstacle and bounds
# (docs/problems.md). State x = [x, xdot], one input u.
name: toy2d
description: "2-D LTI system x' = A x + B u, u in [-0.5, 0.5], around one state-space box obstacle"
dynamics:
  A: [[0.0, 0.5], [-0.1, 0.2]]
  B: [[0.0], [1.0]]
controls:
  box: {lower: [-0.5], upper: [0.5]}
state_bounds: {lower: [-5, -3], upper: [5, 3]}    # x in [-5, 5], xdot in [-3, 3]
start: [-3, 0]
goal: {center: [3], radius: 0.5, indices: [0]}   # x within 0.5 of 3, any velocity
obstacles:
  state_boxes:
    - {lower: [-1, 0.5], upper: [1, 2.5]}         # x in [-1, 1], xdot in [0.5, 2.5]
planner:                                          # SST; L2 distance on the full state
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
