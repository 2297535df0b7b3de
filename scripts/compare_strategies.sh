#!/usr/bin/env bash
# Median best cost of each strategy over several seeds at a fixed planning time, with `tie plan`
# (two runs at a time on the two cores): the quick check behind the convergence figures in
# docs/planner.md. The full, resumable version with OMPL logs is `tie study` (docs/results.md).
#
#   bash scripts/compare_strategies.sh [SECONDS] [SEEDS] [PROBLEM ...]
#   bash scripts/compare_strategies.sh 8 5 toy2d quadrotor
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
seconds=${1:-8}
seeds=${2:-5}
shift 2 || true
problems=("${@:-toy2d}")
TIE=${TIE:-build/apps/tie/tie}
out=out/compare
mkdir -p "$out"
for p in "${problems[@]}"; do
  for s in uniform ip tie; do
    for seed in $(seq 1 "$seeds"); do echo "$p $s $seed"; done
  done
done | xargs -P 2 -n 3 sh -c \
  "\"$TIE\" plan problems/\$0.yaml --strategy \$1 --time $seconds --seed \$2 > $out/\$0_\$1_\$2.json 2>/dev/null"
/usr/bin/python3 - "$out" "$seconds" "$seeds" "${problems[@]}" <<'PY'
import json, statistics, sys
out, seconds, seeds, problems = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4:]
print(f"median best cost after {seconds} s over {seeds} seeds (1 thread, batch 1)")
for p in problems:
    row = []
    for s in ["uniform", "ip", "tie"]:
        costs = []
        for seed in range(1, seeds + 1):
            d = json.load(open(f"{out}/{p}_{s}_{seed}.json"))
            costs.append(d["cost"] if d["solved"] else float("inf"))
        row.append(f"{s} {statistics.median(costs):.2f}")
    print(f"  {p:<12} " + "   ".join(row))
PY
