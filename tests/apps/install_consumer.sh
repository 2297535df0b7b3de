#!/usr/bin/env bash
# CTest install_consumer: the installed package works on its own, away from the source and build
# trees.
#
#   bash tests/apps/install_consumer.sh BUILD_DIR
#
# 1. `cmake --install BUILD_DIR` into a fresh temporary prefix; the documented layout is there.
# 2. examples/consumer is configured against that prefix alone (CMAKE_PREFIX_PATH, fresh build
#    directory, no package registry), with none of tie's flags: no -march=native, so it also
#    proves that a baseline-ISA consumer links and runs against the native-ISA static libraries.
#    Its compile commands must carry tie::engine's Eigen alignment definitions (they fix object
#    layouts and the heap allocator across the library boundary: without them a baseline-ISA
#    program frees the AVX library's Eigen blocks wrongly). Both programs are built with -Wall -Wextra -Werror and
#    run; they check their results against the scalar engine.
# 3. The installed `tie`: --help, `reach` on the installed toy2d.yaml (the JSON is checked), and
#    `plan --plot` with the installed plotting script: a real PNG, and from a moved copy of the
#    prefix a stub script put in place of the installed one must be what runs (so the executable
#    finds its scripts relative to itself, before the build tree's).
# 4. The installed Python package, when built (TIE_BUILD_PYTHON): `import tie` from
#    <prefix>/lib/python3.X/dist-packages alone, samples equal to the installed `tie sample`.
set -euo pipefail

[[ $# -eq 1 ]] || { echo "usage: bash tests/apps/install_consumer.sh BUILD_DIR" >&2; exit 2; }
build_dir=$(cd "$1" && pwd)
source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
python=/usr/bin/python3
work=$(mktemp -d "${TMPDIR:-/tmp}/tie-consumer.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
fail() { echo "test_consumer: FAILED: $*" >&2; exit 1; }
step() { echo "== $*"; }

step "install $build_dir into $prefix"
cmake --install "$build_dir" --prefix "$prefix" > "$work/install.log"
config=$(find "$prefix" -path '*/cmake/tie/tieConfig.cmake')
[[ -n $config ]] || fail "no tieConfig.cmake under $prefix"
libdir=$(dirname "$(dirname "$(dirname "$config")")")
for f in "$libdir/cmake/tie/tieConfigVersion.cmake" "$libdir/cmake/tie/tieTargets.cmake" \
         "$libdir"/libtie_{engine,kernels,planners,ompl}.a \
         "$prefix"/include/tie/{engine/reach_library.hpp,kernels/batched_sampler.hpp} \
         "$prefix"/include/tie/{planners/exploration_strategy.hpp,ompl/ompl_problem.hpp} \
         "$prefix/bin/tie" "$prefix/share/tie/problems/toy2d.yaml" \
         "$prefix/share/tie/scripts/plot_plan.py"; do
  [[ -e $f ]] || fail "not installed: ${f#"$prefix"/}"
done
shipped=$(ls "$source_dir"/problems/*.yaml | wc -l)
installed=$(ls "$prefix"/share/tie/problems/*.yaml | wc -l)
[[ $shipped -eq $installed ]] || fail "$installed of $shipped problems installed"
echo "layout ok: $(find "$prefix" -type f | wc -l) files"

step "configure examples/consumer against $prefix"
consumer=$work/consumer-build
cmake -S "$source_dir/examples/consumer" -B "$consumer" \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
  -DCMAKE_CXX_FLAGS="-Wall -Wextra -Werror" > "$work/configure.log" ||
  { cat "$work/configure.log"; fail "configure"; }
found=$(sed -n 's/^tie_DIR:PATH=//p' "$consumer/CMakeCache.txt")
[[ $found == "$prefix"/* ]] || fail "tie found at '$found', not in the fresh prefix"
commands=$consumer/compile_commands.json
grep -q -- '-DEIGEN_MAX_ALIGN_BYTES=16' "$commands" || fail "consumer lacks EIGEN_MAX_ALIGN_BYTES=16"
grep -q -- '-DEIGEN_MAX_STATIC_ALIGN_BYTES=16' "$commands" ||
  fail "consumer lacks EIGEN_MAX_STATIC_ALIGN_BYTES=16"
grep -q -- '-DEIGEN_MALLOC_ALREADY_ALIGNED=1' "$commands" ||
  fail "consumer lacks EIGEN_MALLOC_ALREADY_ALIGNED=1"
! grep -q -- '-march' "$commands" || fail "tie's -march leaked into the consumer's flags"
echo "tie from $found; consumer flags: Eigen alignment definitions, no -march"

step "build and run the consumer"
cmake --build "$consumer" -j2 > "$work/build.log" || { cat "$work/build.log"; fail "build"; }
"$consumer/tie_consumer" || fail "tie_consumer"
"$consumer/tie_consumer_planner" || fail "tie_consumer_planner"

step "the installed tie"
# The build tree's settings must not help: no TIE_SCRIPTS_DIR, run from an unrelated directory.
unset TIE_SCRIPTS_DIR TIE_PROBLEMS_DIR
cd "$work"
"$prefix/bin/tie" --help > help.txt
grep -q 'reach' help.txt || fail "tie --help does not list reach"
"$prefix/bin/tie" reach "$prefix/share/tie/problems/toy2d.yaml" > reach.json
"$python" - reach.json <<'EOF' || fail "tie reach on the installed toy2d.yaml"
import json, sys
doc = json.load(open(sys.argv[1]))
# toy2d: delta 0.1, horizon 30 -> 301 grid points, 1 + 8 ellipsoids per set (docs/problems.md).
assert doc["problem"] == "toy2d" and doc["dimension"] == 2, doc["problem"]
assert len(doc["forward"]) == 301 and len(doc["backward"]) == 301
assert all(len(e["ellipsoids"]) == 9 for e in doc["forward"] + doc["backward"])
print(f"tie reach: {len(doc['forward'])} forward and {len(doc['backward'])} backward sets")
EOF

# `tie study` finds the installed problems by name.
"$prefix/bin/tie" study --problems toy2d --strategies uniform --trials 1 --time 0.5 \
  --out "$work/study" > study.json 2> study.err || { cat study.err; fail "installed tie study"; }
grep -q '^toy2d,uniform,1,1,0.5,' "$work/study/results.csv" || fail "tie study wrote no toy2d row"
echo "tie study: $(($(wc -l < "$work/study/results.csv") - 1)) rows from the installed toy2d"

plan=(plan "$prefix/share/tie/problems/toy2d.yaml" --strategy uniform --iterations 3000)
"$prefix/bin/tie" "${plan[@]}" --plot "$work/plan.png" > plan.json
[[ $(head -c 8 plan.png | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] ||
  fail "tie plan --plot wrote no PNG"
echo "tie plan --plot: $(stat -c %s plan.png)-byte PNG"

moved=$work/moved-prefix
cp -a "$prefix" "$moved"
cat > "$moved/share/tie/scripts/plot_plan.py" <<'EOF'
import sys
open(sys.argv[sys.argv.index("--out") + 1], "w").write("installed plot_plan.py\n")
EOF
"$moved/bin/tie" "${plan[@]}" --plot "$work/stub.png" > /dev/null
[[ $(cat stub.png) == "installed plot_plan.py" ]] ||
  fail "the moved tie did not run the plot_plan.py of its own prefix"
echo "a moved prefix's tie runs its own share/tie/scripts/plot_plan.py"

# The installed Python package (when the build has it): imported from the prefix alone, its
# samples equal the installed tie's.
if grep -q '^TIE_BUILD_PYTHON:BOOL=ON' "$build_dir/CMakeCache.txt"; then
  step "the installed Python package"
  pydir=$(sed -n 's/^TIE_PYTHON_INSTALL_DIR:STRING=//p' "$build_dir/CMakeCache.txt")
  [[ -f $prefix/$pydir/tie/__init__.py ]] || fail "not installed: $pydir/tie/__init__.py"
  "$prefix/bin/tie" sample "$prefix/share/tie/problems/toy2d.yaml" --cost 18 --count 500 \
    --seed 2 > samples.json
  PYTHONPATH="$prefix/$pydir" "$python" - "$prefix" samples.json <<'EOF' ||
import json, os, sys
import numpy as np
import tie
prefix, samples = sys.argv[1], json.load(open(sys.argv[2]))["samples"]
assert tie.__file__.startswith(prefix + "/"), tie.__file__
problem = tie.load_problem(os.path.join(prefix, "share/tie/problems/toy2d.yaml"))
library = tie.ReachLibrary.build(problem)
s = library.sample(18, 500, seed=2)
assert np.array_equal(s["x"], [r["x"] for r in samples]), "samples differ from tie sample"
plan = tie.plan(problem, "tie", iterations=3000)
print(f"tie from {os.path.dirname(tie.__file__)}: 500 samples equal tie sample's; "
      f"plan solved={plan.solved}")
EOF
    fail "the installed Python package"
fi
echo "test_consumer: all checks passed"
