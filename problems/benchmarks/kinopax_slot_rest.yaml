# kinopax_slot_rest: the Kino-PAX benchmark 'slot', arriving at rest (docs/benchmarks.md).
# Written by scripts/import_benchmarks.py; do not edit. Regenerate with
#   /usr/bin/python3 scripts/import_benchmarks.py --source <benchmarks folder>
#
# Source: Kino-PAX, https://github.com/aria-systems-group/Kino-PAX
#   include/config/obstacles/slot/obstacles.csv (4 boxes)
#   the model, start and goal: include/config/config.h, examples/gpu/benchMain.cu
#
# Translation (docs/benchmarks.md): the 6-D double integrator of Kino-PAX, x = [x, y, z, vx, vy,
# vz], u = [ax, ay, az] in [-0.2, 0.2]^3, positions in the workspace [0, 1]^3, velocities in
# [-0.3, 0.3]^3; start (0.1, 0.08, 0.05) at rest. Kino-PAX's goal is the position within 0.05 of
# (0.8, 0.95, 0.9), velocity free; this is the "arrive at rest" variant: the full-state ball of
# radius 0.05 about (0.8, 0.95, 0.9, 0, 0, 0). The robot is a point: each CSV row (min x y z,
# max x y z) is a state box over that position box and the whole velocity range. Kino-PAX checks
# the bounding box of each motion segment (open boxes); tie checks the state after every step of
# 0.1 s (closed boxes). Planner: step 0.1 s and a control held 1 to 10 steps as in Kino-PAX; SST
# radii and the tie section of the fixture of `tie bound`.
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
name: kinopax_slot_rest
description: "Kino-PAX slot: 6-D double integrator among 4 boxes, arriving at rest"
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
obstacles:
  state_boxes:
    - {lower: [0.3, 0, 0, -0.3, -0.3, -0.3], upper: [0.35, 0.47, 1, 0.3, 0.3, 0.3]}
    - {lower: [0.3, 0.53, 0, -0.3, -0.3, -0.3], upper: [0.35, 1, 1, 0.3, 0.3, 0.3]}
    - {lower: [0.3, 0, 0, -0.3, -0.3, -0.3], upper: [0.35, 1, 0.3, 0.3, 0.3, 0.3]}
    - {lower: [0.3, 0, 0.6, -0.3, -0.3, -0.3], upper: [0.35, 1, 1, 0.3, 0.3, 0.3]}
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
