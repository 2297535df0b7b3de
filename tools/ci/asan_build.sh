# Sourced by tools/ci/sanitizers.sh (asan) and tools/ci/fuzz.sh: the one AddressSanitizer + UBSan
# build both jobs use (build-asan), so CI compiles the project with instrumentation once.
#
# Debian's clang 14, because libFuzzer needs it; every file compiled with
# -fsanitize=address,undefined, the fuzzers' input readers also with libFuzzer's coverage
# instrumentation (fuzz/CMakeLists.txt), so one instrumented build serves both; asserts on (no
# NDEBUG), -O1 with line tables only (stack traces name file and line; full debug info would
# double the compile time). The Python module is left out: an instrumented extension needs
# libasan preloaded into an uninstrumented interpreter; the Release job runs the Python tests.
# Benchmarks are left out: they measure, they test nothing. A unity build, as every CI build
# (docs/building.md, "Options": CMAKE_UNITY_BUILD).
asan_configure() {  # asan_configure [extra cmake args...]
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DCMAKE_CXX_COMPILER=clang++-14 \
    -DTIE_WERROR=ON -DTIE_SANITIZE=address,undefined -DTIE_BUILD_FUZZERS=ON \
    -DTIE_BUILD_BENCH=OFF -DTIE_BUILD_PYTHON=OFF -DCMAKE_UNITY_BUILD=ON "$@"
}
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$PWD/tools/ci/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
