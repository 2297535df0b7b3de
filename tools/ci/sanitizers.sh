#!/usr/bin/env bash
# The sanitizer jobs of CI (.ci/run), each a build of its own next to the Release one:
#
#   bash tools/ci/sanitizers.sh asan    AddressSanitizer + UBSan, asserts on (-O1, no NDEBUG,
#                                       clang 14; tools/ci/asan_build.sh), the whole CTest suite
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
# Not run under ASan, with the reason: install_consumer installs the package and builds a consumer
# against it (a packaging test, compiler-independent: the Release job runs it); layers and
# docs_api_snippets read sources only.
# StudySlurm: the Slurm executor's trials run the study code the local executor's tests (Study.*)
# run under ASan; what they add, the interplay with sbatch and squeue, is timing, which the
# Release job checks.
asan_excluded='^(install_consumer|layers|docs_api_snippets|StudySlurm\..*)$'
# The kernels' AVX2 and AVX-512 copies are one source compiled at two lane widths (4 and 8
# doubles); on a CPU with both, ASan checks the widest (tails of up to 7 lanes) and the baseline
# (2 lanes), and leaves the AVX2 instances of the oracle tests (named .../avx2, ..._avx2; CTest
# appends "  # GetParam() = ..." to a parameterised test's name) to the Release job, which runs
# every ISA.
flags=$(grep -m1 '^flags' /proc/cpuinfo)
if [[ $flags =~ \ avx512f\  && $flags =~ \ avx512dq\  && $flags =~ \ avx512bw\  &&
  $flags =~ \ avx512vl\  ]]; then
  asan_excluded="$asan_excluded|[/_]avx2( |\$)"
fi

jobs="$(nproc)"

case "$job" in
  asan)
    # shellcheck source=tools/ci/asan_build.sh
    source tools/ci/asan_build.sh
    asan_configure
    cmake --build build-asan -j"$jobs"
    ctest --test-dir build-asan --output-on-failure -j"$jobs" -E "$asan_excluded" -LE ompl_sst
    # OMPL's SST leaks (tools/ci/lsan.supp); Debian's libompl has no frame pointers, so only the
    # slow unwinder sees the OMPL frames the suppression names: for these tests alone.
    ASAN_OPTIONS="$ASAN_OPTIONS:fast_unwind_on_malloc=0" \
      ctest --test-dir build-asan --output-on-failure -j"$jobs" -E "$asan_excluded" -L ompl_sst
    ;;
  tsan)
    # GCC 12 (the compiler of the Release build), -O1 with line tables (-g1), asserts on; a unity
    # build like CI's others (docs/building.md, "Options": CMAKE_UNITY_BUILD).
    # Ninja where there is one (CI installs it): the binaries below are separate targets, which
    # the Makefile generator builds one after another, ninja side by side.
    generator=()
    command -v ninja >/dev/null && generator=(-G Ninja)
    cmake -S . -B build-tsan "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DTIE_WERROR=ON -DTIE_SANITIZE=thread \
      -DTIE_BUILD_BENCH=OFF -DTIE_BUILD_PYTHON=OFF -DTIE_BUILD_EXAMPLES=OFF -DCMAKE_UNITY_BUILD=ON
    binaries=(test_planner test_kernels_sampler_options test_ompl_adapters test_plan_setup
      test_kernels_sampler test_kernels_inclusion test_fused_proposals test_point_index
      test_kernels_membership test_kernels_determinism)
    cmake --build build-tsan -j"$jobs" --target tie "${binaries[@]}"
    export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
    # The kernels' threading does not depend on their vector ISA, so their tests run with the one
    # this CPU would pick (they sweep only the ISA TIE_ISA names: tie/bench/isa_sweep.hpp), not
    # with each: a third of the time under TSan.
    flags=$(grep -m1 '^flags' /proc/cpuinfo)
    TIE_ISA=baseline
    [[ $flags =~ \ avx2\  && $flags =~ \ fma\  ]] && TIE_ISA=avx2
    [[ $TIE_ISA == avx2 && $flags =~ \ avx512f\  && $flags =~ \ avx512dq\  &&
      $flags =~ \ avx512bw\  && $flags =~ \ avx512vl\  ]] && TIE_ISA=avx512
    export TIE_ISA
    # Every test of these binaries (listed longest first; the two longest in gtest shards; two
    # processes at a time), except the planner's correctness runs on eightd, quadrotor_free (the
    # quadrotor's model without obstacles) and the 12-D problems: they run the same parallel code
    # as the other problems' (the threading does not depend on the problem) and would double the
    # job's time under TSan's 5-15x slowdown. The planner tests' budgets are shorter in a
    # sanitizer build (tests/support/sanitizer_build.hpp, planBudget).
    runs=()
    for b in "${binaries[@]}"; do
      case "$b" in
        test_planner) shards=4 ;;
        test_kernels_sampler_options) shards=2 ;;
        *) shards=1 ;;
      esac
      for ((k = 0; k < shards; ++k)); do runs+=("$b $k $shards"); done
    done
    mkdir -p build-tsan/logs
    printf '%s\n' "${runs[@]}" | xargs -P "$jobs" -L 1 bash -c '
      log="build-tsan/logs/$0.$1.log"
      if GTEST_SHARD_INDEX=$1 GTEST_TOTAL_SHARDS=$2 "build-tsan/tests/$0" --gtest_brief=1 \
        --gtest_filter="-*ShippedPlans*eightd*:*ShippedPlans*quadrotor_free*:TwelveD/*" \
        > "$log" 2>&1; then
        echo "tsan: $0 (shard $1 of $2) clean"
      else
        tail -n 80 "$log"
        echo "tsan: $0 (shard $1 of $2) FAILED; the whole report is in $log" >&2
        exit 255
      fi'
    build-tsan/apps/tie/tie plan problems/quadrotor.yaml --strategy tie --threads 2 --batch 64 \
      --iterations 20000 > /dev/null
    build-tsan/apps/tie/tie plan problems/toy2d.yaml --strategy tie --sampler uniform \
      --proposal fused --threads 2 --batch 64 --iterations 4000 > /dev/null
    echo "tsan: no reports"
    ;;
  *)
    echo "usage: bash tools/ci/sanitizers.sh {asan|tsan}" >&2
    exit 2
    ;;
esac
