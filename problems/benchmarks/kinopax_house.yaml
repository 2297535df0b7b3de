# kinopax_house: the Kino-PAX benchmark 'house', with Kino-PAX's position goal
# (docs/benchmarks.md).
# Written by scripts/import_benchmarks.py; do not edit. Regenerate with
#   /usr/bin/python3 scripts/import_benchmarks.py --source <benchmarks folder>
#
# Source: Kino-PAX, https://github.com/aria-systems-group/Kino-PAX
#   include/config/obstacles/house/obstacles.csv (81 boxes)
#   the model, start and goal: include/config/config.h, examples/gpu/benchMain.cu
#
# Translation (docs/benchmarks.md): the 6-D double integrator of Kino-PAX, x = [x, y, z, vx, vy,
# vz], u = [ax, ay, az] in [-0.2, 0.2]^3, positions in the workspace [0, 1]^3, velocities in
# [-0.3, 0.3]^3; start (0.1, 0.08, 0.05) at rest. Kino-PAX's goal, as its benchmark has it: the
# position within 0.05 of (0.8, 0.95, 0.9), velocity free (goal indices [0, 1, 2]). The robot is
# a point: each CSV row (min x y z, max x y z) is a state box over that position box and the
# whole velocity range. Kino-PAX checks the bounding box of each motion segment (open boxes);
# tie checks the state after every step of 0.1 s (closed boxes). Planner: step 0.1 s and a
# control held 1 to 10 steps as in Kino-PAX; SST radii and the tie section of the fixture of
# `tie bound`.
#
# Boxes that are not proper boxes in the CSV (a reversed interval is read as its swap, an
# interval without thickness is thickened to 0.03 = 0.3 m/s x 0.1 s, centred):
#   row 37: y interval [0.01, 0.01] has no thickness, read as [-0.005, 0.025]
#   row 38: y interval [0.21, 0.21] has no thickness, read as [0.195, 0.225]
#   row 39: x interval [0.8, 0.7] reversed, read as [0.7, 0.8]
#   row 40: x interval [0.725, 0.7] reversed, read as [0.7, 0.725]
#   row 41: x interval [0.8, 0.7] reversed, read as [0.7, 0.8]
#   row 41: y interval [0.01, 0.01] has no thickness, read as [-0.005, 0.025]
#   row 42: x interval [0.8, 0.7] reversed, read as [0.7, 0.8]
#   row 42: y interval [0.21, 0.21] has no thickness, read as [0.195, 0.225]
#   row 45: y interval [0.6, 0.6] has no thickness, read as [0.585, 0.615]
#   row 46: y interval [0.8, 0.8] has no thickness, read as [0.785, 0.815]
#   row 47: x interval [0.98, 0.945] reversed, read as [0.945, 0.98]
#   row 48: x interval [0.98, 0.9683] reversed, read as [0.9683, 0.98]
#   row 51: x interval [0.98, 0.945] reversed, read as [0.945, 0.98]
#   row 52: x interval [0.98, 0.9683] reversed, read as [0.9683, 0.98]
#
# The source is MIT-licensed; its licence, which this derived file carries:
#
#   MIT License
#
#   Copyright (c) 2024 ARIA Systems Group
#
#   Permission is hereby granted, free of charge, to any person obtaining a copy
#   of this software and associated documentation files (the "Software"), to deal
#   in the Software without restriction, including without limitation the rights
#   to use, copy, modify, merge, publish, distribute, sublicense, and/or sell
#   copies of the Software, and to permit persons to whom the Software is
#   furnished to do so, subject to the following conditions:
#
#   The above copyright notice and this permission notice shall be included in all
#   copies or substantial portions of the Software.
#
#   THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR
#   IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,
#   FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE
#   AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER
#   LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM,
#   OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE
#   SOFTWARE.
name: kinopax_house
description: "Kino-PAX house: 6-D double integrator among 81 boxes, with Kino-PAX's position goal"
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
goal: {center: [0.8, 0.95, 0.9], radius: 0.05, indices: [0, 1, 2]}
obstacles:
  state_boxes:
    - {lower: [0, 0, 0, -0.3, -0.3, -0.3], upper: [1, 1, 0.03, 0.3, 0.3, 0.3]}
    - {lower: [0, 0, 0.3333, -0.3, -0.3, -0.3], upper: [1, 0.5, 0.3633, 0.3, 0.3, 0.3]}
    - {lower: [0, 0.5, 0.3333, -0.3, -0.3, -0.3], upper: [0.3, 1, 0.3633, 0.3, 0.3, 0.3]}
    - {lower: [0, 0, 0.6667, -0.3, -0.3, -0.3], upper: [1, 0.4, 0.6967, 0.3, 0.3, 0.3]}
    - {lower: [0.3, 0.4, 0.6667, -0.3, -0.3, -0.3], upper: [1, 1, 0.6967, 0.3, 0.3, 0.3]}
    - {lower: [0, 0.2, 0.6667, -0.3, -0.3, -0.3], upper: [0.2, 1, 0.6967, 0.3, 0.3, 0.3]}
    - {lower: [0.2, 0.4, 0.6667, -0.3, -0.3, -0.3], upper: [0.4, 0.6, 0.6967, 0.3, 0.3, 0.3]}
    - {lower: [0.8, 0.2, 0.6667, -0.3, -0.3, -0.3], upper: [1, 0.4, 0.6967, 0.3, 0.3, 0.3]}
    - {lower: [0.29, 0.5, 0.01, -0.3, -0.3, -0.3], upper: [0.3, 0.8, 0.6967, 0.3, 0.3, 0.3]}
    - {lower: [0.29, 0.8, 0.3333, -0.3, -0.3, -0.3], upper: [0.3, 1, 0.6867, 0.3, 0.3, 0.3]}
    - {lower: [0.1, 0.6, 0.6667, -0.3, -0.3, -0.3], upper: [0.3, 0.61, 0.7867000000000001, 0.3, 0.3, 0.3]}
    - {lower: [0.2, 0.63, 0.3333, -0.3, -0.3, -0.3], upper: [0.3, 0.66, 0.38670000000000004, 0.3, 0.3, 0.3]}
    - {lower: [0.2, 0.66, 0.3333, -0.3, -0.3, -0.3], upper: [0.3, 0.69, 0.42000000000000004, 0.3, 0.3, 0.3]}
    - {lower: [0.2, 0.69, 0.3333, -0.3, -0.3, -0.3], upper: [0.3, 0.72, 0.45330000000000004, 0.3, 0.3, 0.3]}
    - {lower: [0.2, 0.72, 0.3333, -0.3, -0.3, -0.3], upper: [0.3, 0.75, 0.4867, 0.3, 0.3, 0.3]}
    - {lower: [0.2, 0.75, 0.3333, -0.3, -0.3, -0.3], upper: [0.3, 0.78, 0.52, 0.3, 0.3, 0.3]}
    - {lower: [0.2, 0.78, 0.3333, -0.3, -0.3, -0.3], upper: [0.3, 0.81, 0.5533, 0.3, 0.3, 0.3]}
    - {lower: [0.2, 0.81, 0.3333, -0.3, -0.3, -0.3], upper: [0.3, 0.84, 0.5867, 0.3, 0.3, 0.3]}
    - {lower: [0.2, 0.84, 0.3333, -0.3, -0.3, -0.3], upper: [0.3, 0.87, 0.62, 0.3, 0.3, 0.3]}
    - {lower: [0.2, 0.87, 0.3333, -0.3, -0.3, -0.3], upper: [0.3, 0.9, 0.6533, 0.3, 0.3, 0.3]}
    - {lower: [0.2, 0.9, 0.3333, -0.3, -0.3, -0.3], upper: [0.3, 0.93, 0.6867, 0.3, 0.3, 0.3]}
    - {lower: [0.3, 0.77, 0, -0.3, -0.3, -0.3], upper: [0.7, 0.8, 0.05330000000000001, 0.3, 0.3, 0.3]}
    - {lower: [0.3, 0.74, 0, -0.3, -0.3, -0.3], upper: [0.7, 0.77, 0.08669999999999999, 0.3, 0.3, 0.3]}
    - {lower: [0.3, 0.71, 0, -0.3, -0.3, -0.3], upper: [0.7, 0.74, 0.12, 0.3, 0.3, 0.3]}
    - {lower: [0.3, 0.68, 0, -0.3, -0.3, -0.3], upper: [0.7, 0.71, 0.15330000000000002, 0.3, 0.3, 0.3]}
    - {lower: [0.3, 0.65, 0, -0.3, -0.3, -0.3], upper: [0.7, 0.68, 0.1867, 0.3, 0.3, 0.3]}
    - {lower: [0.3, 0.62, 0, -0.3, -0.3, -0.3], upper: [0.7, 0.65, 0.22000000000000003, 0.3, 0.3, 0.3]}
    - {lower: [0.3, 0.59, 0, -0.3, -0.3, -0.3], upper: [0.7, 0.62, 0.2533, 0.3, 0.3, 0.3]}
    - {lower: [0.3, 0.56, 0, -0.3, -0.3, -0.3], upper: [0.7, 0.59, 0.2867, 0.3, 0.3, 0.3]}
    - {lower: [0.3, 0.53, 0, -0.3, -0.3, -0.3], upper: [0.7, 0.56, 0.32, 0.3, 0.3, 0.3]}
    - {lower: [0.3, 0.5, 0, -0.3, -0.3, -0.3], upper: [0.7, 0.53, 0.3533, 0.3, 0.3, 0.3]}
    - {lower: [0.1, 0.3, 0, -0.3, -0.3, -0.3], upper: [0.11, 0.31, 0.6867, 0.3, 0.3, 0.3]}
    - {lower: [0.1, 0.5, 0, -0.3, -0.3, -0.3], upper: [0.11, 0.51, 0.6867, 0.3, 0.3, 0.3]}
    - {lower: [0.1, 0.7, 0, -0.3, -0.3, -0.3], upper: [0.11, 0.71, 0.6867, 0.3, 0.3, 0.3]}
    - {lower: [0.9, 0.01, 0.3333, -0.3, -0.3, -0.3], upper: [1, 0.21, 0.4033, 0.3, 0.3, 0.3]}
    - {lower: [0.975, 0.01, 0.3833, -0.3, -0.3, -0.3], upper: [1, 0.21, 0.5033, 0.3, 0.3, 0.3]}
    - {lower: [0.9, -0.005, 0.3333, -0.3, -0.3, -0.3], upper: [1, 0.025, 0.45330000000000004, 0.3, 0.3, 0.3]}
    - {lower: [0.9, 0.195, 0.3333, -0.3, -0.3, -0.3], upper: [1, 0.225, 0.45330000000000004, 0.3, 0.3, 0.3]}
    - {lower: [0.7, 0.01, 0.3333, -0.3, -0.3, -0.3], upper: [0.8, 0.21, 0.4033, 0.3, 0.3, 0.3]}
    - {lower: [0.7, 0.01, 0.3833, -0.3, -0.3, -0.3], upper: [0.725, 0.21, 0.5033, 0.3, 0.3, 0.3]}
    - {lower: [0.7, -0.005, 0.3333, -0.3, -0.3, -0.3], upper: [0.8, 0.025, 0.45330000000000004, 0.3, 0.3, 0.3]}
    - {lower: [0.7, 0.195, 0.3333, -0.3, -0.3, -0.3], upper: [0.8, 0.225, 0.45330000000000004, 0.3, 0.3, 0.3]}
    - {lower: [0.9, 0.6, 0.6667, -0.3, -0.3, -0.3], upper: [1, 0.8, 0.7367, 0.3, 0.3, 0.3]}
    - {lower: [0.975, 0.6, 0.7167, -0.3, -0.3, -0.3], upper: [1, 0.8, 0.8367, 0.3, 0.3, 0.3]}
    - {lower: [0.9, 0.585, 0.6667, -0.3, -0.3, -0.3], upper: [1, 0.615, 0.7867000000000001, 0.3, 0.3, 0.3]}
    - {lower: [0.9, 0.785, 0.6667, -0.3, -0.3, -0.3], upper: [1, 0.815, 0.7867000000000001, 0.3, 0.3, 0.3]}
    - {lower: [0.945, 0.15, 0, -0.3, -0.3, -0.3], upper: [0.98, 0.25, 0.09499999999999999, 0.3, 0.3, 0.3]}
    - {lower: [0.9683, 0.15, 0.075, -0.3, -0.3, -0.3], upper: [0.98, 0.25, 0.17, 0.3, 0.3, 0.3]}
    - {lower: [0.75, 0.15, 0, -0.3, -0.3, -0.3], upper: [0.785, 0.25, 0.09499999999999999, 0.3, 0.3, 0.3]}
    - {lower: [0.75, 0.15, 0.075, -0.3, -0.3, -0.3], upper: [0.7617, 0.25, 0.17, 0.3, 0.3, 0.3]}
    - {lower: [0.945, 0.3, 0, -0.3, -0.3, -0.3], upper: [0.98, 0.4, 0.09499999999999999, 0.3, 0.3, 0.3]}
    - {lower: [0.9683, 0.3, 0.075, -0.3, -0.3, -0.3], upper: [0.98, 0.4, 0.17, 0.3, 0.3, 0.3]}
    - {lower: [0.75, 0.3, 0, -0.3, -0.3, -0.3], upper: [0.785, 0.4, 0.09499999999999999, 0.3, 0.3, 0.3]}
    - {lower: [0.75, 0.3, 0.075, -0.3, -0.3, -0.3], upper: [0.7617, 0.4, 0.17, 0.3, 0.3, 0.3]}
    - {lower: [0.75, 0.7, 0.6667, -0.3, -0.3, -0.3], upper: [0.785, 0.8, 0.7617, 0.3, 0.3, 0.3]}
    - {lower: [0.75, 0.7, 0.7417, -0.3, -0.3, -0.3], upper: [0.7617, 0.8, 0.8367, 0.3, 0.3, 0.3]}
    - {lower: [0.75, 0.55, 0.6667, -0.3, -0.3, -0.3], upper: [0.785, 0.65, 0.7617, 0.3, 0.3, 0.3]}
    - {lower: [0.75, 0.55, 0.7417, -0.3, -0.3, -0.3], upper: [0.7617, 0.65, 0.8367, 0.3, 0.3, 0.3]}
    - {lower: [0.01, 0.7, 0.3333, -0.3, -0.3, -0.3], upper: [0.045, 0.8, 0.4283, 0.3, 0.3, 0.3]}
    - {lower: [0.01, 0.7, 0.4083, -0.3, -0.3, -0.3], upper: [0.0217, 0.8, 0.5033, 0.3, 0.3, 0.3]}
    - {lower: [0.01, 0.55, 0.3333, -0.3, -0.3, -0.3], upper: [0.045, 0.65, 0.4283, 0.3, 0.3, 0.3]}
    - {lower: [0.01, 0.55, 0.4083, -0.3, -0.3, -0.3], upper: [0.0217, 0.65, 0.5033, 0.3, 0.3, 0.3]}
    - {lower: [0.01, 0.4, 0.3333, -0.3, -0.3, -0.3], upper: [0.045, 0.5, 0.4283, 0.3, 0.3, 0.3]}
    - {lower: [0.01, 0.4, 0.4083, -0.3, -0.3, -0.3], upper: [0.0217, 0.5, 0.5033, 0.3, 0.3, 0.3]}
    - {lower: [0.4, 0.73, 0.6667, -0.3, -0.3, -0.3], upper: [0.6, 0.8, 0.8367, 0.3, 0.3, 0.3]}
    - {lower: [0.4, 0.8, 0.6667, -0.3, -0.3, -0.3], upper: [0.6, 0.87, 0.8367, 0.3, 0.3, 0.3]}
    - {lower: [0.8, 0.2, 0.15, -0.3, -0.3, -0.3], upper: [0.95, 0.5, 0.17500000000000002, 0.3, 0.3, 0.3]}
    - {lower: [0.9475, 0.2, 0.01, -0.3, -0.3, -0.3], upper: [0.95, 0.21, 0.17, 0.3, 0.3, 0.3]}
    - {lower: [0.8, 0.49, 0.01, -0.3, -0.3, -0.3], upper: [0.8025, 0.5, 0.17, 0.3, 0.3, 0.3]}
    - {lower: [0.9475, 0.49, 0.01, -0.3, -0.3, -0.3], upper: [0.95, 0.5, 0.17, 0.3, 0.3, 0.3]}
    - {lower: [0.8, 0.2, 0.01, -0.3, -0.3, -0.3], upper: [0.8025, 0.21, 0.17, 0.3, 0.3, 0.3]}
    - {lower: [0.825, 0.05, 0.4133, -0.3, -0.3, -0.3], upper: [0.885, 0.2, 0.4358, 0.3, 0.3, 0.3]}
    - {lower: [0.884, 0.05, 0.3433, -0.3, -0.3, -0.3], upper: [0.885, 0.055, 0.4333, 0.3, 0.3, 0.3]}
    - {lower: [0.825, 0.195, 0.3433, -0.3, -0.3, -0.3], upper: [0.826, 0.2, 0.4333, 0.3, 0.3, 0.3]}
    - {lower: [0.884, 0.195, 0.3433, -0.3, -0.3, -0.3], upper: [0.885, 0.2, 0.4333, 0.3, 0.3, 0.3]}
    - {lower: [0.825, 0.05, 0.3433, -0.3, -0.3, -0.3], upper: [0.826, 0.055, 0.4333, 0.3, 0.3, 0.3]}
    - {lower: [0.825, 0.65, 0.7467, -0.3, -0.3, -0.3], upper: [0.885, 0.8, 0.7692, 0.3, 0.3, 0.3]}
    - {lower: [0.884, 0.65, 0.6767, -0.3, -0.3, -0.3], upper: [0.885, 0.655, 0.7667, 0.3, 0.3, 0.3]}
    - {lower: [0.825, 0.795, 0.6767, -0.3, -0.3, -0.3], upper: [0.826, 0.8, 0.7667, 0.3, 0.3, 0.3]}
    - {lower: [0.884, 0.795, 0.6767, -0.3, -0.3, -0.3], upper: [0.885, 0.8, 0.7667, 0.3, 0.3, 0.3]}
    - {lower: [0.825, 0.65, 0.6767, -0.3, -0.3, -0.3], upper: [0.826, 0.655, 0.7667, 0.3, 0.3, 0.3]}
planner:
  step: 0.1
  min_steps: 1
  max_steps: 10
  selection_radius: 0.2
  pruning_radius: 0.1
  goal_bias: 0.05
tie:
  delta: 0.1
  n_s: 10
  horizon: 20
