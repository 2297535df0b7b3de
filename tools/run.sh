#!/usr/bin/env bash
# The one entry point of the README's Quick start.
#
#   bash tools/run.sh demo    install what is missing, build only the `tie` executable, plan toy2d
#                             with TIE and with uniform exploration, print both costs, write
#                             out/toy2d_plans.png (Fig. 1) and out/toy2d_reach.png (Fig. 2)
#   bash tools/run.sh test    install what is missing, build everything, run the whole test suite
#   bash tools/run.sh build   install what is missing, build everything (tests, benchmarks, Python)
#
# The demo needs nothing but `tie` (its plots are scripts/*.py under /usr/bin/python3 with
# matplotlib and numpy, not the Python package), so it skips the tests, benchmarks and bindings.
#
# Debian packages are installed only if one of them is missing (dpkg-query first, so a ready
# machine never touches apt); sudo is used only when not running as root.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."

PACKAGES=(
  build-essential cmake libeigen3-dev libtbb-dev libompl-dev libboost-serialization-dev
  libboost-filesystem-dev libboost-system-dev libfcl-dev libbenchmark-dev libgtest-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev librandom123-dev python3-matplotlib ompl-demos
  clang-format libnanoflann-dev pybind11-dev python3-dev python3-numpy python3-pytest libssl-dev
  coinor-libclp-dev libglpk-dev python3-yaml
)
BUILD_DIR="${TIE_BUILD_DIR:-build}"  # override only to keep several build trees apart
TIE="$BUILD_DIR/apps/tie/tie"
PYTHON=/usr/bin/python3  # Debian's python, the one with matplotlib

usage() {
  echo "usage: bash tools/run.sh {demo|test|build}" >&2
  exit 2
}

install_packages() {
  local missing=() pkg
  for pkg in "${PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$pkg")
    fi
  done
  if ((${#missing[@]} == 0)); then return 0; fi
  echo "run.sh: installing missing packages: ${missing[*]}" >&2
  local sudo=()
  if [[ $(id -u) -ne 0 ]]; then sudo=(sudo); fi
  "${sudo[@]}" apt-get update
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y "${PACKAGES[@]}"
}

build() {  # [TARGET]: everything, or only TARGET
  # A unity build, for a fresh tree's build time (docs/building.md, "Options": CMAKE_UNITY_BUILD).
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DTIE_WERROR=ON -DCMAKE_UNITY_BUILD=ON
  cmake --build "$BUILD_DIR" -j"$(nproc)" ${1:+--target "$1"}
}

demo() {
  mkdir -p out
  # The main job: SST with TIE against SST with uniform exploration on toy2d, same seed and the
  # same iteration budget, then the two trees side by side (the paper's Fig. 1).
  local strategy
  echo
  echo "toy2d, batch-aware SST, seed 1, 150000 iterations each:"
  for strategy in uniform tie; do  # each run's line as soon as it ends
    "$TIE" plan problems/toy2d.yaml --strategy "$strategy" --iterations 150000 --seed 1 \
      --save-tree "out/toy2d_$strategy.json" > "out/toy2d_${strategy}_plan.json"
    "$PYTHON" scripts/summarize_plan.py "out/toy2d_${strategy}_plan.json"
  done
  "$PYTHON" scripts/plot_plan.py out/toy2d_uniform.json out/toy2d_tie.json --out out/toy2d_plans.png
  echo "Trees and paths (uniform | tie): out/toy2d_plans.png"
  # The reachability library behind TIE: F(t), B(T - t) and their intersection (Fig. 2).
  "$TIE" reach problems/toy2d.yaml > out/toy2d_reach.json
  echo
  echo "Reachability library of problems/toy2d.yaml (out/toy2d_reach.json):"
  "$PYTHON" scripts/plot_reach.py out/toy2d_reach.json --times 2,5,8 --cost 20 \
    --problem-yaml problems/toy2d.yaml --out out/toy2d_reach.png --summary
  echo "Plot of F(t), B(20 - t) and their intersection at t = 2, 5, 8: out/toy2d_reach.png"
}

[[ $# -eq 1 ]] || usage
case "$1" in
  demo)
    install_packages
    build tie
    demo
    ;;
  test)
    install_packages
    build
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j2
    ;;
  build)
    install_packages
    build
    ;;
  *) usage ;;
esac
