#!/usr/bin/python3
"""CTest example_tis_coverage: the coverage docs/planner.md quotes, on fewer samples.

    tis_coverage_check.py TIS_COVERAGE PROBLEMS_DIR
"""
import json
import subprocess
import sys

exe, problems = sys.argv[1], sys.argv[2]


def fraction(name, cost, samples=4000):
    out = subprocess.run([exe, f"{problems}/{name}.yaml", str(cost), "--samples", str(samples)],
                         check=True, capture_output=True, text=True).stdout
    d = json.loads(out)
    assert d["problem"] == name and d["samples"] == samples, d
    return d["fraction"]


failures = 0
for name, cost, lo, hi in [("toy2d", 17.4, 0.45, 0.65), ("quadrotor", 3.3, 0.02, 0.10)]:
    f = fraction(name, cost)
    ok = lo <= f <= hi
    failures += not ok
    print(f"{'ok' if ok else 'FAILED'}: {name} at T = {cost}: {100 * f:.1f}% of the state bounds "
          f"(expected {100 * lo:.0f}-{100 * hi:.0f}%)")
# A larger best cost can only enlarge the set (F and B grow with their horizons).
ok = fraction("quadrotor", 4.6) > fraction("quadrotor", 3.3)
failures += not ok
print(f"{'ok' if ok else 'FAILED'}: quadrotor's set grows with T")
bad = subprocess.run([exe, f"{problems}/quadrotor.yaml", "-1"], capture_output=True, text=True)
ok = bad.returncode == 2 and bad.stdout == ""
failures += not ok
print(f"{'ok' if ok else 'FAILED'}: a negative cost exits 2 with nothing on stdout")
sys.exit(1 if failures else 0)
