#!/usr/bin/env bash
# The sanitizer jobs of CI (.ci/run), each a build of its own next to the Release one:
#
#   bash tools/ci/sanitizers.sh asan    AddressSanitizer + UBSan, asserts on (-O1, no NDEBUG),
#                                       the whole CTest suite
#   bash tools/ci/sanitizers.sh tsan    ThreadSanitizer: the planner, kernel, adapter and
#                                       determinism tests and `tie plan --threads 2 --batch 64`
#
# Every finding fails the job (no UBSan recovery, TSan exit code 66). What is excluded is listed
# here with the reason; suppressions live in tools/ci/lsan.supp, each with its justification.
# The TSan build needs no annotations of ours: tie's parallel regions run on an instrumented
# std::thread pool whenever the code is compiled with -fsanitize=thread
# (engine/include/tie/engine/instrumented_threads.hpp), because Debian's oneTBB is not instrumented.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."

job="${1:-}"
jobs="$(nproc)"

configure() {  # configure DIR SANITIZERS [extra cmake args...]
  local dir="$1" sanitizers="$2"
  shift 2
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DTIE_WERROR=ON -DTIE_SANITIZE="$sanitizers" -DTIE_BUILD_BENCH=OFF "$@"
}

case "$job" in
  asan)
    # The Python module is left out: an instrumented extension needs libasan preloaded into an
    # uninstrumented interpreter; the Release job runs the Python tests.
    configure build-asan address,undefined -DTIE_BUILD_PYTHON=OFF
    cmake --build build-asan -j"$jobs"
    export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1"
    export LSAN_OPTIONS="suppressions=$PWD/tools/ci/lsan.supp:print_suppressions=0"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
    ctest --test-dir build-asan --output-on-failure -j"$jobs"
    ;;
  tsan)
    configure build-tsan thread -DTIE_BUILD_PYTHON=OFF -DTIE_BUILD_EXAMPLES=OFF
    cmake --build build-tsan -j"$jobs" --target tie test_planner test_plan_setup test_point_index \
      test_kernels_sampler test_kernels_inclusion test_kernels_membership test_kernels_determinism \
      test_ompl_adapters
    export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
    ctest --test-dir build-tsan --output-on-failure -j1 \
      -R '^(BatchSST|All/ShippedPlans|PlanSetup|StrategyRegistry|PointIndex|Kernel|TimeInformedSST|TimeInformedStateSampler|OmplProblem)'
    build-tsan/tools/tie/tie plan problems/quadrotor.yaml --strategy tie --threads 2 --batch 64 \
      --iterations 20000 > /dev/null
    build-tsan/tools/tie/tie plan problems/toy2d.yaml --strategy tie --sampler uniform \
      --proposal fused --threads 2 --batch 64 --iterations 4000 > /dev/null
    echo "tsan: no reports"
    ;;
  *)
    echo "usage: bash tools/ci/sanitizers.sh {asan|tsan}" >&2
    exit 2
    ;;
esac
