# dynobench_integrator1_2d_empty: the Dynobench problem envs/integrator1_2d_v0/empty.yaml
# (docs/benchmarks.md).
# Written by scripts/import_benchmarks.py; do not edit. Regenerate with
#   /usr/bin/python3 scripts/import_benchmarks.py --source <benchmarks folder>
#
# Source: Dynobench, https://github.com/quimortiz/dynobench
#   envs/integrator1_2d_v0/empty.yaml
#   models/integrator1_2d_v0.yaml, with the defaults of include/dynobench/integrator1_2d.hpp
#
# Translation (docs/benchmarks.md): Dynobench's integrator1_2d, x = [x, y], u = [vx, vy] in
# [-0.5, 0.5]^2 (max_vel); positions in the environment's bounds [min, max]; the body is a
# sphere of radius 0.1, irrelevant here (no obstacles). Start and goal as given; the goal is the
# full-state ball of radius 0.05 about the given goal (5 times the goal tolerance 0.01 of
# Dynobench's trajectory checks). Planner: step 0.1 s (the model's dt); a control held 1 to 20
# steps, SST radii and the tie section of the fixture of `tie bound`.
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
name: dynobench_integrator1_2d_empty
description: "Dynobench envs/integrator1_2d_v0/empty: single integrator in 2-D, no obstacles"
dynamics:
  A:
    - [0, 0]
    - [0, 0]
  B:
    - [1, 0]
    - [0, 1]
controls:
  box: {lower: [-0.5, -0.5], upper: [0.5, 0.5]}
state_bounds:
  lower: [0, 0]
  upper: [1, 1]
start: [0.2, 0.2]
goal: {center: [0.3, 0.9], radius: 0.05}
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
