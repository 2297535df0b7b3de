#!/usr/bin/env bash
# tools/ci/portable_check.sh [--with-tests] [--native-only] [PORTABLE_BUILD_DIR [NATIVE_BUILD_DIR]]:
# one binary, the same bits on every CPU and with every vector ISA of its kernels.
#
# Builds `tie` portably (-DTIE_NATIVE=OFF) in PORTABLE_BUILD_DIR (default build-portable) and
# natively (TIE_NATIVE=ON: tuned for the host) in NATIVE_BUILD_DIR (default build). Both carry the
# kernels' hot loops for AVX-512, AVX2 and the baseline and pick one at run time; everything else
# is baseline x86-64. Checks:
#   1. tools/ci/isa_check.py on both binaries: the kernel sources keep their ISA regions apart, and
#      no function outside an avx2 / avx512 namespace holds an AVX instruction (so no baseline
#      caller can reach one, whichever copy of an inline function the linker kept);
#   2. `tie plan problems/quadrotor.yaml --strategy tie --iterations 3000` and `tie sample
#      problems/quadrotor.yaml --cost 6 --count 2000` for the paper sampler with either proposal
#      and the uniform sampler with its default, fused (from member proposals it reaches its guard
#      here, which is an error) give the native build's bytes (the plan without its wall-clock
#      times) from the portable binary on the host with each ISA the host supports (TIE_ISA), and
#      under qemu-user as a Haswell (AVX2) and, where qemu implements AVX-512 (7.2 does not: it
#      is then checked on the host only), a Skylake-Server;
#   3. the same under qemu as a Nehalem (no AVX, no FMA: the baseline kernels), against the host's
#      run with glibc's libm held to the same code: glibc picks its exp / log / pow / sin / cos
#      by the CPU (FMA or not), and those differ in the last bit on about one sample in a
#      thousand, before any code of ours sees them. GLIBC_TUNABLES=glibc.cpu.hwcaps=-FMA makes the
#      host pick what a Nehalem picks; how many samples the libm choice changes is printed.
# --native-only (CI): no second build; the native build's binary is the one checked on the host
# and under qemu (TIE_NATIVE=ON only tunes the scheduling: its binary runs on every x86-64).
# --with-tests also builds the kernels' oracle tests portably and runs a subset small enough for
# emulation under each qemu CPU (CI leaves them out for time). Exit status 0 iff every check
# passed.
set -euo pipefail

with_tests=0
native_only=0
while [[ "${1:-}" == --* ]]; do
  case "$1" in
    --with-tests) with_tests=1 ;;
    --native-only) native_only=1 ;;
    *)
      echo "usage: $0 [--with-tests] [--native-only] [PORTABLE_BUILD_DIR [NATIVE_BUILD_DIR]]" >&2
      exit 2
      ;;
  esac
  shift
done
if [[ $# -gt 2 ]]; then
  echo "usage: $0 [--with-tests] [--native-only] [PORTABLE_BUILD_DIR [NATIVE_BUILD_DIR]]" >&2
  exit 2
fi
src=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-$src/build-portable}
native=${2:-$src/build}
if [[ -z "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ]] && command -v ccache >/dev/null; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache  # where there is one (not on CI's fresh machine)
fi
start=$SECONDS
mkdir -p "$build"
log=$build/portable_check

tests=()
((with_tests)) && tests=(test_kernels_sampler test_kernels_membership test_kernels_inclusion)
if ((native_only)); then
  # --native-only (CI's job): the native build's own binary is the one checked on every CPU.
  # TIE_NATIVE=ON adds -mtune=native alone (CMakeLists.txt: instruction scheduling, no ISA), so
  # that binary runs on any x86-64 and is the one most users build; the -DTIE_NATIVE=OFF build
  # differs from it in scheduling only, and the full check (no option) builds it and compares
  # the two as well.
  build=$native
  ((with_tests)) && cmake --build "$native" -j2 --target "${tests[@]}" >"$log.build.log" 2>&1
else
  cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DTIE_NATIVE=OFF -DTIE_WERROR=ON \
    -DTIE_BUILD_BENCH=OFF -DTIE_BUILD_EXAMPLES=OFF -DTIE_BUILD_PYTHON=OFF -DCMAKE_UNITY_BUILD=ON \
    >"$log.cmake.log" 2>&1 ||
    { cat "$log.cmake.log" >&2; exit 1; }
  cmake --build "$build" -j2 --target tie "${tests[@]}" >"$log.build.log" 2>&1 ||
    { tail -40 "$log.build.log" >&2; exit 1; }
fi
if ! grep -q '^TIE_NATIVE:BOOL=ON' "$native/CMakeCache.txt" 2>/dev/null; then
  echo "portable_check: $native is not a native build (configure it with -DTIE_NATIVE=ON)" >&2
  exit 1
fi
cmake --build "$native" -j2 --target tie >"$log.native.log" 2>&1 ||
  { tail -40 "$log.native.log" >&2; exit 1; }
echo "portable_check: built in $((SECONDS - start)) s"

tie="$build/apps/tie/tie"
# The oracle tests under emulation: toy2d and quadrotor (n = 2 and 6: the lane path and the
# compile-time sizes), the odd dimensions (the dynamic path); every ISA the emulated CPU has.
filters=('*/KernelSampler.*/toy2d_*:*/KernelSampler.*/quadrotor_*:*IdenticalInOddAndOtherDimensions*'
  '*/toy2d_*:*/quadrotor_*' '*/toy2d_*:*/quadrotor_*')
failed=0
fail() {
  echo "portable_check: FAIL: $*" >&2
  failed=1
}

# 1. The ISAs kept apart.
/usr/bin/python3 "$src/tools/ci/isa_check.py" "$tie" "$native/apps/tie/tie" \
  "${tests[@]/#/$build/tests/}" || fail "isa_check"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The plan without its wall-clock times (progress rows keep the costs).
strip_times() {
  /usr/bin/python3 -c '
import json, sys
d = json.load(sys.stdin)
d["progress"] = [row[1] for row in d.get("progress", [])]
d.pop("setup_seconds", None)  # the wall-clock time of the library build
print(json.dumps(d, sort_keys=True))'
}

samplers=("paper member" "paper fused" "uniform fused")
names=(plan "sample_paper_member" "sample_paper_fused" "sample_uniform_fused")

outputs() {  # $1: the tie binary, $2: label, then the command prefix (env, qemu; may be empty)
  local bin=$1 label=$2
  shift 2
  "$@" "$bin" plan "$src/problems/quadrotor.yaml" --strategy tie --iterations 3000 \
    2>"$work/plan.$label.err" | strip_times >"$work/plan.$label" || fail "$label: tie plan"
  for sampler in "${samplers[@]}"; do
    read -r s p <<<"$sampler"
    "$@" "$bin" sample "$src/problems/quadrotor.yaml" --cost 6 --count 2000 --sampler "$s" \
      --proposal "$p" >"$work/sample_${s}_$p.$label" 2>"$work/sample_${s}_$p.$label.err" ||
      fail "$label: tie sample $sampler"  # (qemu warns on stderr about CPU features)
  done
}

same_bytes() {  # same_bytes REFERENCE LABEL: every output of LABEL is REFERENCE's, byte for byte
  local ref=$1 label=$2 name
  for name in "${names[@]}"; do
    cmp -s "$work/$name.$ref" "$work/$name.$label" ||
      fail "$label: $name differs from $ref's (tools/ci/portable_check.sh keeps both in $work)"
  done
}

run_tests() {  # run_tests LABEL PREFIX...: the oracle subsets (--with-tests)
  local label=$1 i
  shift
  for i in "${!tests[@]}"; do
    "$@" "$build/tests/${tests[$i]}" --gtest_filter="${filters[$i]}" \
      >"$work/${tests[$i]}.$label" 2>&1 ||
      { tail -20 "$work/${tests[$i]}.$label" >&2; fail "$label: ${tests[$i]}"; }
  done
}

# 2. The native build's bytes, from the portable binary with every ISA, on the host and emulated.
outputs "$native/apps/tie/tie" native
t0=$SECONDS
outputs "$tie" host
same_bytes native host
host_isas=""  # those TIE_ISA accepts here
for isa in avx512 avx2 baseline; do
  if TIE_ISA=$isa "$tie" sample "$src/problems/toy2d.yaml" --cost 30 --count 1 >/dev/null 2>&1; then
    host_isas+="${host_isas:+ }$isa"
    outputs "$tie" "host_$isa" env TIE_ISA="$isa"
    same_bytes native "host_$isa"
  fi
done
((with_tests)) && run_tests host
echo "portable_check: host ($host_isas) done in $((SECONDS - t0)) s"

for cpu in Haswell Skylake-Server; do
  t0=$SECONDS
  if [[ $cpu == Skylake-Server ]] &&
    ! TIE_ISA=avx512 qemu-x86_64 -cpu "$cpu" "$tie" sample "$src/problems/toy2d.yaml" --cost 30 \
      --count 1 >/dev/null 2>&1; then
    echo "portable_check: qemu $(qemu-x86_64 --version | head -1 | awk '{print $3}') as $cpu" \
      "offers no AVX-512 (TCG does not implement it): the AVX-512 kernels are checked on the host"
    continue
  fi
  outputs "$tie" "$cpu" qemu-x86_64 -cpu "$cpu"
  same_bytes native "$cpu"
  ((with_tests)) && run_tests "$cpu" qemu-x86_64 -cpu "$cpu"
  echo "portable_check: $cpu done in $((SECONDS - t0)) s"
done

# 3. A Nehalem, against the host with glibc's non-FMA libm.
t0=$SECONDS
outputs "$tie" host_libm_sse2 env GLIBC_TUNABLES=glibc.cpu.hwcaps=-FMA
outputs "$tie" Nehalem qemu-x86_64 -cpu Nehalem
same_bytes host_libm_sse2 Nehalem
((with_tests)) && run_tests Nehalem qemu-x86_64 -cpu Nehalem
changed=$(/usr/bin/python3 - "$work" <<'PY'
import json, sys
total = changed = 0
for s in ("paper_member", "paper_fused", "uniform_fused"):
    a, b = (json.load(open(f"{sys.argv[1]}/sample_{s}.{label}"))["samples"]
            for label in ("host", "host_libm_sse2"))
    total += len(a)
    changed += sum(x != y for x, y in zip(a, b))
print(f"{changed} of {total}")
PY
)
echo "portable_check: Nehalem done in $((SECONDS - t0)) s (glibc's FMA and non-FMA libm give" \
  "different samples for $changed)"

echo "portable_check: $((SECONDS - start)) s in all"
if ((failed)); then exit 1; fi
checked="the portable binary"
((native_only)) && checked="the native binary itself"
echo "portable_check: passed (the native build's bytes from $checked with TIE_ISA =" \
  "$host_isas on the host and under qemu as a Haswell; a Nehalem's bytes as the host's with" \
  "the same libm)"
