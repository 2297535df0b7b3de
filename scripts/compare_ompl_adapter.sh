#!/usr/bin/env bash
# Does the OMPL door cost anything? The quadrotor planned at equal wall time with TIE exploration
# (a) by `tie plan problems/quadrotor.yaml --strategy tie` and (b) through OMPL, as a user's own
# SimpleSetup (their propagator and validity checker, examples/ompl_quadrotor.cpp) planned with
# tie::ompl_adapter::TimeInformedSST; same planner seed, one thread each, one run at a time (the
# two alternate, so that load changes hit both). Prints both costs per seed and the medians; exit
# status 1 if the OMPL median is more than 5% above tie plan's.
#
#   bash scripts/compare_ompl_adapter.sh [SECONDS] [SEEDS] [BUILD_DIR]
#   bash scripts/compare_ompl_adapter.sh 5 5 build
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
seconds=${1:-5}
seeds=${2:-5}
build=${3:-build}
TIE=$build/apps/tie/tie
EXAMPLE=$build/examples/ompl_quadrotor
for exe in "$TIE" "$EXAMPLE"; do
  [[ -x $exe ]] || { echo "missing $exe (build first)" >&2; exit 2; }
done
out=out/compare_ompl
mkdir -p "$out"
echo "load before: $(uptime)"
for seed in $(seq 1 "$seeds"); do
  "$TIE" plan problems/quadrotor.yaml --strategy tie --time "$seconds" --seed "$seed" \
    > "$out/tie_$seed.json" 2>/dev/null
  # The example exits 1 without an exact solution: that run counts as +infinity.
  "$EXAMPLE" --plan-time "$seconds" --plan-seed "$seed" --runs 0 \
    > "$out/ompl_$seed.txt" 2>/dev/null || true
done
echo "load after:  $(uptime)"
/usr/bin/python3 - "$out" "$seconds" "$seeds" <<'PY'
import json, re, statistics, sys
out, seconds, seeds = sys.argv[1], sys.argv[2], int(sys.argv[3])
tie, ompl, tie_samples, ompl_samples = [], [], [], []
for seed in range(1, seeds + 1):
    d = json.load(open(f"{out}/tie_{seed}.json"))
    tie.append(d["cost"] if d["solved"] else float("inf"))
    tie_samples.append(d["stats"]["iterations"])
    text = open(f"{out}/ompl_{seed}.txt").read()
    m = re.search(r"TimeInformedSST_tie: ([0-9.]+) s", text)
    ompl.append(float(m.group(1)) if m else float("inf"))
    m = re.search(r"samples ([0-9]+)", text)
    ompl_samples.append(int(m.group(1)) if m else 0)
    print(f"seed {seed}: tie plan {tie[-1]:.2f} ({tie_samples[-1]} samples)   "
          f"TimeInformedSST via OMPL {ompl[-1]:.2f} ({ompl_samples[-1]} samples)")
a, b = statistics.median(tie), statistics.median(ompl)
ratio = b / a
print(f"median after {seconds} s over {seeds} seeds: tie plan {a:.2f}, "
      f"TimeInformedSST via OMPL {b:.2f} (ratio {ratio:.3f}); median samples "
      f"{statistics.median(tie_samples):.0f} and {statistics.median(ompl_samples):.0f}")
sys.exit(0 if ratio <= 1.05 else 1)
PY
