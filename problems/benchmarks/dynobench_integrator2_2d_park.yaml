# dynobench_integrator2_2d_park: the Dynobench problem envs/integrator2_2d_v0/park.yaml
# (docs/benchmarks.md).
# Written by scripts/import_benchmarks.py; do not edit. Regenerate with
#   /usr/bin/python3 scripts/import_benchmarks.py --source <benchmarks folder>
#
# Source: Dynobench, https://github.com/quimortiz/dynobench
#   envs/integrator2_2d_v0/park.yaml
#   models/integrator2_2d_v0.yaml, with the defaults of include/dynobench/integrator2_2d.hpp
#
# Translation (docs/benchmarks.md): Dynobench's integrator2_2d, x = [x, y, vx, vy], u in [-2,
# 2]^2 (max_acc), velocities in [-0.5, 0.5]^2 (max_vel); positions in the environment's bounds
# [min, max]; the body is a sphere of radius 0.1, and each box is inflated by the radius 0.1 on
# every side (tie has no round body: the inflated box holds the sphere's Minkowski sum with the
# box, so it is conservative at the corners; sums rounded to 9 decimals). Start and goal as
# given; the goal is the full-state ball of radius 0.05 about the given goal (5 times the goal
# tolerance 0.01 of Dynobench's trajectory checks). Planner: step 0.1 s (the model's dt); a
# control held 1 to 20 steps, SST radii and the tie section of the fixture of `tie bound`.
#
# The source is MIT-licensed; its licence, which this derived file carries:
#
#   MIT License
#
#   Copyright (c) 2023 Joaquim Ortiz de Haro and Wolfgang Honig. LIS TU BERLIN and IMRC TU BERLIN.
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
name: dynobench_integrator2_2d_park
description: "Dynobench envs/integrator2_2d_v0/park: double integrator in 2-D among 2 boxes"
dynamics:
  A:
    - [0, 0, 1, 0]
    - [0, 0, 0, 1]
    - [0, 0, 0, 0]
    - [0, 0, 0, 0]
  B:
    - [0, 0]
    - [0, 0]
    - [1, 0]
    - [0, 1]
controls:
  box: {lower: [-2, -2], upper: [2, 2]}
state_bounds:
  lower: [0, -0.5, -0.5, -0.5]
  upper: [3.5, 2.5, 0.5, 0.5]
start: [0.7, 0.6, 0, 0]
goal: {center: [1.9, 0.2, 0, 0], radius: 0.05}
obstacles:
  state_boxes:
    - {lower: [0.35, -0.025, -0.5, -0.5], upper: [1.05, 0.425, 0.5, 0.5]}
    - {lower: [2.35, -0.025, -0.5, -0.5], upper: [3.05, 0.425, 0.5, 0.5]}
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
