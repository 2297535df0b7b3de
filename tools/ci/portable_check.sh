#!/usr/bin/env bash
# tools/ci/portable_check.sh BUILD_DIR: the portable build (-DTIE_NATIVE=OFF) runs correctly on
# CPUs without AVX-512 and without AVX (issue 12, item 7).
#
# Builds `tie` and the kernels' oracle tests for baseline x86-64 in BUILD_DIR, checks that no
# AVX instruction made it into them (a VEX / EVEX encoded instruction in the disassembly), then
# runs, on the host and under qemu-user emulating a Haswell (AVX2, no AVX-512) and a Nehalem (no
# AVX at all; such an instruction is a SIGILL there): a TIE plan with --iterations, a sample with
# --count for each sampler, and the kernels' oracle tests on a subset small enough for emulation.
# The emulated plans and samples must equal the host's run of the same binary, byte for byte
# (apart from the plan's wall-clock progress times). A few minutes on 2 cores (most of it the
# build; ccache helps). Exit status 0 iff every check passed.
#
# Why no runtime dispatch to AVX2 / AVX-512 kernels in the portable build: a safe dispatch needs
# every inline function and template the vector sources instantiate (std::, Eigen, our headers)
# kept out of the baseline path; the kernels' own code is isolated per ISA (inline namespaces,
# kernels/src/simd.hpp), but std:: and Eigen instantiations cannot be renamed, so a second ISA in
# one binary would rest on the linker's choice of COMDAT copies again. The portable build is for
# correctness anywhere (CI, redistribution); speed is measured on native builds.
set -euo pipefail

if [[ $# -ne 1 ]]; then
  echo "usage: $0 BUILD_DIR" >&2
  exit 2
fi
build=$1
src=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
export CMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER:-ccache}

cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DTIE_NATIVE=OFF -DTIE_WERROR=ON \
  -DTIE_BUILD_BENCH=OFF -DTIE_BUILD_EXAMPLES=OFF >"$build.cmake.log" 2>&1 ||
  { cat "$build.cmake.log" >&2; exit 1; }
cmake --build "$build" -j2 --target tie test_kernels_sampler test_kernels_sampler_options \
  >"$build.build.log" 2>&1 || { tail -40 "$build.build.log" >&2; exit 1; }

tie="$build/tools/tie/tie"
tests=("$build/tests/test_kernels_sampler" "$build/tests/test_kernels_sampler_options")
failed=0
fail() {
  echo "portable_check: FAIL: $*" >&2
  failed=1
}

# 1. No VEX (c4/c5) or EVEX (62) encoded instruction: objdump names them with a leading 'v'
# (vaddpd, vmovsd, ...) and the AVX-512 mask registers %k0-%k7.
for bin in "$tie" "${tests[@]}"; do
  count=$(objdump -d --no-show-raw-insn "$bin" | grep -cE $'\tv[a-z]|%[yz]mm|%k[0-7]' || true)
  if [[ "$count" != 0 ]]; then
    fail "$(basename "$bin") has $count AVX instructions"
  fi
done

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The plan without its wall-clock times (progress rows keep the costs).
strip_times() {
  /usr/bin/python3 -c '
import json, sys
d = json.load(sys.stdin)
d["progress"] = [row[1] for row in d.get("progress", [])]
print(json.dumps(d, sort_keys=True))'
}

run_checks() {  # $1: label, then the command prefix (empty: the host)
  local label=$1
  shift
  "$@" "$tie" plan "$src/problems/toy2d.yaml" --strategy tie --iterations 4000 --seed 3 \
    --batch 16 --threads 2 2>/dev/null | strip_times >"$work/plan.$label" ||
    fail "$label: tie plan"
  local samplers=("")
  if "$tie" sample --help 2>/dev/null | grep -q -- --sampler; then
    samplers=("--sampler paper --proposal member" "--sampler paper --proposal fused"
      "--sampler uniform --proposal fused")
  fi
  for sampler in "${samplers[@]}"; do
    local name=${sampler// /_}
    # shellcheck disable=SC2086
    "$@" "$tie" sample "$src/problems/quadrotor.yaml" --cost 4 --count 1500 --seed 5 $sampler \
      >"$work/sample$name.$label" 2>/dev/null || fail "$label: tie sample $sampler"
  done
  # The oracle tests: the odd dimensions (the dynamic path), toy2d and quadrotor (n = 2 and 6,
  # the lane path), every sampler option.
  "$@" "${tests[0]}" --gtest_filter='KernelSampler.IdenticalInOddAndOtherDimensions:*KernelSampler.IdenticalToTimeInformedSampler/0' \
    >"$work/oracle.$label" 2>&1 || { tail -20 "$work/oracle.$label" >&2; fail "$label: oracle tests (paper)"; }
  "$@" "${tests[1]}" --gtest_filter='*KernelSamplerOptions.*/0:KernelSamplerOptions.IdenticalInOddAndOtherDimensions' \
    >"$work/options.$label" 2>&1 || { tail -20 "$work/options.$label" >&2; fail "$label: oracle tests (options)"; }
  echo "portable_check: $label done"
}

run_checks host
for cpu in Haswell Nehalem; do
  run_checks "$cpu" qemu-x86_64 -cpu "$cpu"
  for f in "$work"/plan.host "$work"/sample*.host; do
    other=${f%.host}.$cpu
    cmp -s "$f" "$other" || fail "$cpu: $(basename "${f%.host}") differs from the host's"
  done
done

if ((failed)); then exit 1; fi
echo "portable_check: passed (host, qemu Haswell, qemu Nehalem)"
