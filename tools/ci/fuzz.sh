#!/usr/bin/env bash
# The fuzzing job of CI (.ci/run): tie's input readers under libFuzzer with AddressSanitizer and
# UBSan, each for a bounded time, starting from the seed corpus in fuzz/corpus/<target>/:
#
#   problem_file_fuzzer   problem files (YAML parse + validation, engine/src/problem_file.cpp)
#   points_file_fuzzer    the points CSV of `tie inside` (apps/tie/points_file.cpp)
#   study_files_fuzzer    a study folder's records, header, task list entries, planner configs
#
#   bash tools/ci/fuzz.sh [SECONDS]     (wall time, the targets at the same time; default 60)
#
# Any crash, sanitizer report, uncaught exception other than the reader's documented error,
# timeout (> 10 s for one input) or memory use over 2 GiB fails the job; libFuzzer writes the
# input that did it to build-asan/fuzz-run/findings/<target>/, to become a regression test under
# tests/data/fuzz/. The fuzzers run over a copy of the corpus, so the repository's seeds stay
# as they are.
#
# It builds the fuzz targets in CI's AddressSanitizer + UBSan build (build-asan, configured by
# tools/ci/asan_build.sh: clang 14, every file compiled with fuzzer-no-link so the libraries are
# instrumented for coverage and errors too); after `sanitizers.sh asan` they are already built.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
# shellcheck source=tools/ci/asan_build.sh
source tools/ci/asan_build.sh

seconds="${1:-60}"
targets=(problem_file_fuzzer points_file_fuzzer study_files_fuzzer)

asan_configure > /dev/null
cmake --build build-asan -j"$(nproc)" --target "${targets[@]}"

# The targets run at the same time (each for SECONDS of wall time; on CI's 2 cores each gets about
# two thirds of one), so the job takes SECONDS, not three times that.
fuzz_one() {  # fuzz_one TARGET: exit status 0 iff libFuzzer found nothing
  local target=$1
  local corpus="build-asan/fuzz-run/corpus/$target" findings="build-asan/fuzz-run/findings/$target"
  rm -rf "$corpus" && mkdir -p "$corpus" "$findings"
  cp fuzz/corpus/"$target"/* "$corpus"/
  if ! "build-asan/fuzz/$target" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
    -max_len=16384 -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" \
    > "build-asan/fuzz-run/$target.log" 2>&1; then
    tail -n 60 "build-asan/fuzz-run/$target.log"
    echo "fuzz: $target FAILED; the input is in $findings/" >&2
    return 1
  fi
  echo "fuzz: $target: $(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' \
    "build-asan/fuzz-run/$target.log" | grep -o '[0-9]*$') inputs, no findings"
}

echo "fuzz: ${targets[*]} for ${seconds}s"
pids=()
for target in "${targets[@]}"; do
  fuzz_one "$target" &
  pids+=($!)
done
status=0
for pid in "${pids[@]}"; do
  wait "$pid" || status=1
done
[ "$status" = 0 ] && echo "fuzz: no findings"
exit "$status"
