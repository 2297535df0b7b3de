#!/usr/bin/env bash
# The fuzzing job of CI (.ci/run): tie's input readers under libFuzzer with AddressSanitizer and
# UBSan, each for a bounded time, starting from the seed corpus in fuzz/corpus/<target>/:
#
#   problem_file_fuzzer   problem files (YAML parse + validation, engine/src/problem_file.cpp)
#   points_file_fuzzer    the points CSV of `tie inside` (tools/tie/points_file.cpp)
#   study_files_fuzzer    a study folder's records, header, task list entries, planner configs
#
#   bash tools/ci/fuzz.sh [SECONDS]     (per target; default 60)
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

status=0
for target in "${targets[@]}"; do
  corpus="build-asan/fuzz-run/corpus/$target" findings="build-asan/fuzz-run/findings/$target"
  rm -rf "$corpus" && mkdir -p "$corpus" "$findings"
  cp fuzz/corpus/"$target"/* "$corpus"/
  echo "fuzz: $target for ${seconds}s"
  if ! "build-asan/fuzz/$target" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
    -max_len=16384 -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" \
    > "build-asan/fuzz-run/$target.log" 2>&1; then
    tail -n 60 "build-asan/fuzz-run/$target.log"
    echo "fuzz: $target FAILED; the input is in $findings/" >&2
    status=1
  fi
done
[ "$status" = 0 ] && echo "fuzz: no findings"
exit "$status"
