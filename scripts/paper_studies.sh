#!/usr/bin/env bash
# The studies of docs/results.md (the paper's section VII, then beyond), their figures and the
# report's tables. Every study resumes: rerun the script after an interruption and only the
# missing trials run.
#
#   bash scripts/paper_studies.sh [OUT]        default sizes (about an hour on 2 cores, and gap_sets
#                                              four hours more: GAP_TRIALS=2 takes about 50 minutes)
#   TRIALS=100 TIME=40 bash scripts/paper_studies.sh out/paper100   the paper's 100 trials x 40 s
#   STUDY_ARGS="--executor slurm --wait" bash scripts/paper_studies.sh /shared/paper   on Slurm
#                                                        (docs/cluster.md)
#   STUDIES="dimension samplers" bash scripts/paper_studies.sh   only the studies named (default all:
#       convergence candidates fallback directions taugrid parallel recheck dimension samplers gap
#       gap_position gap_sets)
#
# Budgets are CPU seconds of each single-threaded trial (--clock cpu), so a busy machine
# stretches the wall time but not the work per trial; the thread-scaling study uses wall time.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

OUT="${1:-out/paper}"
TIE="${TIE:-build/apps/tie/tie}"
PYTHON=/usr/bin/python3
TRIALS="${TRIALS:-10}"   # convergence / candidates trials
TIME="${TIME:-20}"       # seconds per convergence / candidates trial
SWEEP_TRIALS="${SWEEP_TRIALS:-5}"
SWEEP_TIME="${SWEEP_TIME:-10}"
SAMPLER_TIME="${SAMPLER_TIME:-$TIME}"  # seconds per trial of study (g)
read -r -a STUDY_ARGS <<< "${STUDY_ARGS:-}"  # added to every `tie study` (words split on spaces)
# The paper's TIE, for the studies that reproduce it (a)-(g) and Fig. 1: tie's steering (goal
# connection, refinement; on by default) off. Study (h) varies them.
PAPER=(--goal-connection off --refinement off)
STUDIES=" ${STUDIES:-convergence candidates fallback directions taugrid parallel recheck dimension samplers gap gap_position gap_sets} "
mkdir -p "$OUT"

selected() { [[ "$STUDIES" == *" $1 "* ]]; }

study() {  # study NAME ARGS...: one `tie study` into $OUT/NAME, its summary in $OUT/NAME.json
  local name=$1
  shift
  selected "$name" || return 0
  echo "== $name: tie study $* ${STUDY_ARGS[*]}" >&2
  "$TIE" study --out "$OUT/$name" "$@" "${STUDY_ARGS[@]}" > "$OUT/$name.json"
}

# (a) Convergence of the best cost, all four paper problems, our SST with each strategy and
#     OMPL's control::SST with and without tie's sampler.
study convergence "${PAPER[@]}" --problems toy2d,eightd,moonlander,quadrotor \
  --strategies uniform,ip,tie,ompl-sst,ompl-sst+tie-sampler --trials "$TRIALS" --time "$TIME"
# (b) Candidate vertices generated, uniform vs tie, on the obstacle-free quadrotor.
study candidates "${PAPER[@]}" --problems quadrotor_free --strategies uniform,tie --trials "$TRIALS" --time "$TIME"
# (c) Fallback ratio of Alg. 1 vs n_s.
study fallback "${PAPER[@]}" --problems toy2d,quadrotor_free --strategies tie --n-s 1,2,5,10,20,50 \
  --trials "$SWEEP_TRIALS" --time "$SWEEP_TIME"
# (d) Beyond the paper: tightness (extra direction-tight ellipsoids), the paper's literal tau grid
#     vs our sound one, and batch size x threads (wall clock, one trial at a time).
study directions "${PAPER[@]}" --problems toy2d,quadrotor --strategies tie --directions 0,2,8,16 \
  --trials "$SWEEP_TRIALS" --time "$SWEEP_TIME"
study taugrid "${PAPER[@]}" --problems toy2d,quadrotor --strategies tie --tau-grid sound,paper \
  --trials "$SWEEP_TRIALS" --time "$SWEEP_TIME"
study parallel "${PAPER[@]}" --problems quadrotor --strategies tie --batch 1,16,64 --threads 1,2 \
  --trials "$SWEEP_TRIALS" --time "$SWEEP_TIME" --clock wall --jobs 1
# (e) TIE's tree recheck after an improvement (default) vs the paper's candidates-only TIE, next
#     to uniform and IP, at the planner issue's 8 s budget.
study recheck "${PAPER[@]}" --problems toy2d,quadrotor --strategies uniform,ip,tie --tree-recheck on,off \
  --trials "$TRIALS" --time 8
# (f) Alg. 1's fallback ratio and the samplers' acceptance vs the state dimension (2 to 12):
#     paper-member, paper-fused and uniform, through the Python module (the batched kernels).
if selected dimension; then
  echo "== dimension: scripts/sampler_dimension.py" >&2
  PYTHONPATH="${TIE_PYTHONPATH:-build/python}" "$PYTHON" scripts/sampler_dimension.py "$OUT/dimension"
fi
# (g) Convergence of tie with each sampler and proposal, next to uniform and IP, on the
#     problems where sampling is hard (6- to 12-D).
study samplers "${PAPER[@]}" --problems quadrotor,eightd,moonlander,chain8,quadrotor3d \
  --strategies uniform,ip,tie --sampler paper,uniform --proposal member,fused \
  --trials "$TRIALS" --time "$SAMPLER_TIME"
# (h) The gap to the optimum: best cost / the LP's minimum time (obstacles ignored, `tie bound`)
#     for uniform, OMPL's SST and tie with goal connection and refinement on and off, on the
#     obstacle-free quadrotor and two Kino-PAX sets (arrive at rest; docs/benchmarks.md).
study gap --problems quadrotor_free,problems/benchmarks/kinopax_empty_rest.yaml,problems/benchmarks/kinopax_trees_rest.yaml \
  --strategies uniform,tie,ompl-sst --goal-connection off,on --refinement off,on \
  --trials "$SWEEP_TRIALS" --time "$SWEEP_TIME"

# (h') The same on Kino-PAX's own goal (the position within 0.05, any velocity: goal.indices) in
#      three of its sets: the minimum time with obstacles ignored is 3.6 s.
study gap_position --problems problems/benchmarks/kinopax_empty.yaml,problems/benchmarks/kinopax_trees.yaml,problems/benchmarks/kinopax_house.yaml \
  --strategies uniform,tie,ompl-sst --goal-connection off,on --refinement off,on \
  --trials "$SWEEP_TRIALS" --time "$SWEEP_TIME"

# (h'') Every Kino-PAX set on its own goal, trials of GAP_TIME (60) s: the best cost at 10 s (a
#       record point of the same trials) against the best any planner finds in 60 s. Three runs
#       into one folder (a study grows by planners): uniform and OMPL's SST; tie's defaults (goal
#       connection and refinement); the paper's TIE and refinement alone (the best on trees and
#       house in (h')).
GAP_TIME="${GAP_TIME:-60}"
GAP_TRIALS="${GAP_TRIALS:-$TRIALS}"
KINOPAX_SETS=$(printf 'problems/benchmarks/kinopax_%s.yaml,' empty trees narrowPassage house clutter slot office)
KINOPAX_SETS=${KINOPAX_SETS%,}
study gap_sets --problems "$KINOPAX_SETS" --strategies uniform,ompl-sst --trials "$GAP_TRIALS" --time "$GAP_TIME"
study gap_sets --problems "$KINOPAX_SETS" --strategies tie --goal-connection on --refinement on \
  --trials "$GAP_TRIALS" --time "$GAP_TIME"
study gap_sets --problems "$KINOPAX_SETS" --strategies tie --goal-connection off --refinement off,on \
  --trials "$GAP_TRIALS" --time "$GAP_TIME"

# Figures and the report's tables.
mkdir -p "$OUT/figures"
"$PYTHON" scripts/plot_study.py "$OUT" --out "$OUT/figures"
# Fig. 2: F(t), B(T - t) and their intersection on toy2d at three times (T = 20 s).
"$TIE" reach problems/toy2d.yaml > "$OUT/toy2d_reach.json"
"$PYTHON" scripts/plot_reach.py "$OUT/toy2d_reach.json" --times 2,5,8 --cost 20 \
  --problem-yaml problems/toy2d.yaml --out "$OUT/figures/reach_toy2d.png"
# Fig. 1: the trees of uniform and tie exploration on toy2d (same seed and iteration budget).
for strategy in uniform tie; do
  paper=()
  [[ $strategy == tie ]] && paper=("${PAPER[@]}")
  "$TIE" plan problems/toy2d.yaml --strategy "$strategy" --iterations 150000 --seed 1 "${paper[@]}" \
    --save-tree "$OUT/tree_$strategy.json" > /dev/null
done
"$PYTHON" scripts/plot_plan.py "$OUT/tree_uniform.json" "$OUT/tree_tie.json" --out "$OUT/figures/tree_toy2d.png"
"$PYTHON" scripts/study_report.py "$OUT" > "$OUT/tables.md"
if selected gap; then
  "$PYTHON" scripts/gap_report.py "$OUT/gap" --tie "$TIE" --plot "$OUT/figures/gap.png" > "$OUT/gap.md"
fi
echo "figures: $OUT/figures, tables: $OUT/tables.md" >&2
