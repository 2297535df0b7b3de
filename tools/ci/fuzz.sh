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
# input that did it to build-fuzz/findings/<target>/, to become a regression test under
# tests/data/fuzz/. The fuzzers run over a copy of the corpus, so the repository's seeds stay
# as they are.
#
# Its own build (build-fuzz) with Debian's clang 14: only the fuzz targets and the libraries they
# link, every file compiled with -fsanitize=address,undefined,fuzzer-no-link (so the libraries
# are instrumented for coverage and errors too). -Werror stays on: the code is clean under clang.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."

seconds="${1:-60}"
targets=(problem_file_fuzzer points_file_fuzzer study_files_fuzzer)

cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DCMAKE_CXX_COMPILER=clang++-14 -DTIE_WERROR=ON -DTIE_SANITIZE=address,undefined,fuzzer-no-link \
  -DTIE_BUILD_FUZZERS=ON -DTIE_BUILD_TESTS=OFF -DTIE_BUILD_BENCH=OFF -DTIE_BUILD_EXAMPLES=OFF \
  -DTIE_BUILD_PYTHON=OFF
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]}"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
for target in "${targets[@]}"; do
  corpus="build-fuzz/corpus/$target" findings="build-fuzz/findings/$target"
  rm -rf "$corpus" && mkdir -p "$corpus" "$findings"
  cp fuzz/corpus/"$target"/* "$corpus"/
  echo "fuzz: $target for ${seconds}s"
  if ! "build-fuzz/fuzz/$target" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
    -max_len=16384 -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" \
    > "build-fuzz/$target.log" 2>&1; then
    tail -n 60 "build-fuzz/$target.log"
    echo "fuzz: $target FAILED; the input is in $findings/" >&2
    status=1
  fi
done
[ "$status" = 0 ] && echo "fuzz: no findings"
exit "$status"
