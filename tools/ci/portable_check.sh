#!/usr/bin/env bash
# tools/ci/portable_check.sh [--with-tests] [PORTABLE_BUILD_DIR [NATIVE_BUILD_DIR]]: the
# portable build (-DTIE_NATIVE=OFF: baseline x86-64, no -march=native) runs correctly on CPUs
# without AVX-512 and without AVX, and gives the native build's bits (issue 12, item 7).
#
# Builds `tie` for baseline x86-64 in PORTABLE_BUILD_DIR (default build-portable), and `tie` in
# NATIVE_BUILD_DIR (default build, configured with TIE_NATIVE=ON). Checks that no AVX instruction
# made it into the portable binary (a VEX / EVEX encoded instruction in the disassembly), then
# runs it on the host and under qemu-user emulating a Haswell (AVX2, no AVX-512) and a Nehalem
# (no AVX at all: such an instruction is a SIGILL there): `tie plan problems/quadrotor.yaml
# --strategy tie --iterations 3000` and `tie sample problems/quadrotor.yaml --cost 6 --count 2000`
# for every sampler and proposal (200 samples for the uniform sampler with member proposals). On
# the host its plan must be the native build's (apart from the wall-clock progress times) and its
# samples the native build's up to rounding (close_outputs below); under qemu, the same against
# its own output on the host.
# --with-tests also builds the kernels' oracle tests (test_kernels_sampler, _membership,
# _inclusion) portably and runs a subset small enough for emulation (CI leaves them out for
# time). Exit status 0 iff every check passed.
#
# Why no runtime dispatch to AVX2 / AVX-512 kernels in the portable build: a safe dispatch needs
# every inline function and template the vector sources instantiate (std::, Eigen, our headers)
# kept out of the baseline path; the kernels' own code is isolated per ISA (inline namespaces,
# kernels/src/simd.hpp), but std:: and Eigen instantiations cannot be renamed, so a second ISA in
# one binary would rest on the linker's choice of COMDAT copies again. The portable build is for
# correctness anywhere (CI, redistribution); speed is measured on native builds.
set -euo pipefail

with_tests=0
if [[ "${1:-}" == --with-tests ]]; then
  with_tests=1
  shift
fi
if [[ $# -gt 2 ]]; then
  echo "usage: $0 [--with-tests] [PORTABLE_BUILD_DIR [NATIVE_BUILD_DIR]]" >&2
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

cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DTIE_NATIVE=OFF -DTIE_WERROR=ON \
  -DTIE_BUILD_BENCH=OFF -DTIE_BUILD_EXAMPLES=OFF -DTIE_BUILD_PYTHON=OFF -DCMAKE_UNITY_BUILD=ON \
  >"$log.cmake.log" 2>&1 ||
  { cat "$log.cmake.log" >&2; exit 1; }
tests=()
((with_tests)) && tests=(test_kernels_sampler test_kernels_membership test_kernels_inclusion)
cmake --build "$build" -j2 --target tie "${tests[@]}" >"$log.build.log" 2>&1 ||
  { tail -40 "$log.build.log" >&2; exit 1; }
if ! grep -q '^TIE_NATIVE:BOOL=ON' "$native/CMakeCache.txt" 2>/dev/null; then
  echo "portable_check: $native is not a native build (configure it with -DTIE_NATIVE=ON)" >&2
  exit 1
fi
cmake --build "$native" -j2 --target tie >"$log.native.log" 2>&1 ||
  { tail -40 "$log.native.log" >&2; exit 1; }
echo "portable_check: built in $((SECONDS - start)) s"

tie="$build/apps/tie/tie"
# The oracle tests under emulation: toy2d and quadrotor (n = 2 and 6: the lane path and the
# compile-time sizes), the odd dimensions (the dynamic path).
filters=('*KernelSampler.*/0:*KernelSampler.*/3:KernelSampler.IdenticalInOddAndOtherDimensions'
  '*/0:*/3' '*/0:*/3')
failed=0
fail() {
  echo "portable_check: FAIL: $*" >&2
  failed=1
}

# 1. No VEX (c4/c5) or EVEX (62) encoded instruction: objdump names them with a leading 'v'
# (vaddpd, vmovsd, ...), and the AVX registers %ymm / %zmm and mask registers %k0-%k7.
for bin in "$tie" "${tests[@]/#/$build/tests/}"; do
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

samplers=("paper member" "paper fused" "uniform member" "uniform fused")

# Two outputs that must agree (portable vs native, qemu vs host): the plan byte for byte; the
# samples with the same t, the same fallbacks and states within 1e-6. Not bit for bit: the native
# and the portable library differ in the last bits (Eigen's products and reductions round
# differently with AVX-512 packets than with SSE2 ones: ~1e-13 in the sets, up to ~3e-7 in the
# fused proposals, whose 1-D search stops at a tolerance of 1e-7), and the same portable binary
# as Nehalem (no FMA) samples differently in the last bits from the host, while as Haswell it
# prints the same bytes (most likely glibc's libm, which picks FMA or non-FMA versions of exp /
# log / pow by the CPU; not verified further). No accept / reject decision changes. Within one
# build on one CPU, kernels and scalar reference stay bit-identical: the oracle tests check that.
close_outputs() {  # $1 the reference output (native, or the host run), $2 the one to check
  /usr/bin/python3 - "$1" "$2" <<'PY'
import json, sys
a, b = (open(f).read() for f in sys.argv[1:3])
if sys.argv[1].rsplit("/", 1)[-1].startswith("plan."):
    sys.exit(0 if a == b else 1)
a, b = json.loads(a), json.loads(b)
ok = a.keys() == b.keys() and all(a[k] == b[k] for k in a if k != "samples")
for s, t in zip(a["samples"], b["samples"]):
    ok = ok and s["t"] == t["t"] and s["fallback"] == t["fallback"] and all(
        abs(x - y) <= 1e-6 * (1 + abs(x)) for x, y in zip(s["x"], t["x"]))
sys.exit(0 if ok and len(a["samples"]) == len(b["samples"]) else 1)
PY
}

outputs() {  # $1: the tie binary, $2: label, then the command prefix (empty: the host)
  local bin=$1 label=$2
  shift 2
  "$@" "$bin" plan "$src/problems/quadrotor.yaml" --strategy tie --iterations 3000 \
    2>"$work/plan.$label.err" | strip_times >"$work/plan.$label" || fail "$label: tie plan"
  local count
  for sampler in "${samplers[@]}"; do
    read -r s p <<<"$sampler"
    # 200 samples of the uniform sampler with member proposals: most of them draw up to its guard
    # of 100 000 candidates (9 CPU seconds for 2000 on the host, over two minutes under qemu).
    count=2000
    [[ $sampler == "uniform member" ]] && count=200
    "$@" "$bin" sample "$src/problems/quadrotor.yaml" --cost 6 --count "$count" --sampler "$s" \
      --proposal "$p" >"$work/sample_${s}_$p.$label" 2>"$work/sample_${s}_$p.$label.err" ||
      fail "$label: tie sample $sampler"  # (qemu warns on stderr about CPU features)
  done
}

check_cpu() {  # check_cpu LABEL: the portable binary on the host (host) or under qemu as LABEL
  local label=$1 t0=$SECONDS prefix=() f name i
  [[ $label != host ]] && prefix=(qemu-x86_64 -cpu "$label")
  outputs "$tie" "$label" "${prefix[@]}"
  for f in "$work"/plan.native "$work"/sample_*.native; do
    name=$(basename "${f%.native}")
    if [[ $label == host ]]; then
      close_outputs "$f" "${f%.native}.host" || fail "host: $name: not the native build's"
    else  # the same binary on another CPU
      close_outputs "${f%.native}.host" "${f%.native}.$label" ||
        fail "$label: $name: not the portable build's output on the host"
    fi
  done
  for i in "${!tests[@]}"; do
    "${prefix[@]}" "$build/tests/${tests[$i]}" --gtest_filter="${filters[$i]}" \
      >"$work/${tests[$i]}.$label" 2>&1 ||
      { tail -20 "$work/${tests[$i]}.$label" >&2; fail "$label: ${tests[$i]}"; }
  done
  echo "portable_check: $label done in $((SECONDS - t0)) s"
}

outputs "$native/apps/tie/tie" native
for label in host Haswell Nehalem; do
  check_cpu "$label"
done

echo "portable_check: $((SECONDS - start)) s in all"
if ((failed)); then exit 1; fi
echo "portable_check: passed (host, qemu Haswell, qemu Nehalem: outputs as on the host; the native build's plan, its samples within 1e-6)"
