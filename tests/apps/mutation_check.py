#!/usr/bin/python3
"""Mutated problem and points files through `tie reach/plan/sample/inside`: exit 0 or 2 only,
never a crash, a hang or a memory blow-up.

Every run must end with exit status 0 (and one JSON document on stdout) or 2 (a message on stderr
and nothing on stdout): no crash, no other status, no run over --timeout seconds, none above
--memory-gib of address space (RLIMIT_AS, set in the child before exec; with --asan, for a tie
built with AddressSanitizer, which reserves terabytes of address space for its shadow memory,
--memory-gib of resident memory instead: ASan's hard_rss_limit_mb). The mutations start
from the shipped problems/*.yaml and from a points CSV of toy2d: numbers replaced by huge, tiny,
NaN, infinite, negative or zero values, lines (keys) deleted, duplicated or renamed, truncation,
binary garbage, deep nesting, alias bombs, long lines. The same --seed gives the same mutations.

    /usr/bin/python3 tests/apps/mutation_check.py --tie build/apps/tie/tie --count 1500

prints one line per failure (with the saved input under --keep) and a summary; exit 0 iff every
run passed.
"""
import argparse
import concurrent.futures
import json
import os
import pathlib
import random
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
NUMBER = re.compile(rb"(?<![A-Za-z_])-?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?")
KEY = re.compile(rb"^(\s*-?\s*)([A-Za-z_]+)(\s*:)", re.M)
REPLACEMENTS = [b"1e308", b"-1e308", b"1e300", b"1e200", b"1e30", b"1e16", b"1e9", b"-1e9",
                b"1e6", b"100000", b"99999999999999999999", b"2147483648", b"-2147483649",
                b"4294967297", b"-1", b"-0.5", b"0", b"-0", b"1e-300", b"5e-324", b".nan",
                b".inf", b"-.inf", b"nan", b"inf", b"0x10", b"1_000", b"+3", b"~", b"''",
                b"[1, 2]", b"{a: 1}", b"true"]
KEYS = [b"name", b"dynamics", b"A", b"B", b"c", b"controls", b"box", b"ellipsoid", b"lower",
        b"upper", b"center", b"shape", b"state_bounds", b"start", b"goal", b"radius",
        b"obstacles", b"state_boxes", b"workspace", b"planner", b"step", b"min_steps",
        b"max_steps", b"tie", b"delta", b"horizon", b"n_s", b"directions", b"bogus"]


def points_text():
    rows = [b"# t,x,xdot"]
    rng = random.Random(7)
    for _ in range(30):
        rows.append(b"%g,%g,%g" % (rng.uniform(0, 10), rng.uniform(-5, 5), rng.uniform(-3, 3)))
    return b"\n".join(rows) + b"\n"


def replace_number(rng, text, value=None):
    matches = list(NUMBER.finditer(text))
    if not matches:
        return text
    m = rng.choice(matches)
    return text[:m.start()] + (value or rng.choice(REPLACEMENTS)) + text[m.end():]


def lines_op(rng, text, op):
    lines = text.split(b"\n")
    i = rng.randrange(len(lines))
    if op == "delete":
        del lines[i]
    elif op == "duplicate":
        lines.insert(i, lines[i])
    elif op == "swap":
        j = rng.randrange(len(lines))
        lines[i], lines[j] = lines[j], lines[i]
    elif op == "long":
        lines[i] += b"," + b"1," * rng.choice([100, 100000])
    return b"\n".join(lines)


def rename_key(rng, text):
    matches = list(KEY.finditer(text))
    if not matches:
        return text
    m = rng.choice(matches)
    return text[:m.start(2)] + rng.choice(KEYS) + text[m.end(2):]


def nest(rng, text):
    depth = rng.choice([50, 1000, 100000])
    value = rng.choice([b"[" * depth + b"1" + b"]" * depth, b"{a: " * depth + b"1" + b"}" * depth])
    matches = list(NUMBER.finditer(text))
    if not matches:
        return text + value
    m = rng.choice(matches)
    return text[:m.start()] + value + text[m.end():]


def alias_bomb(rng, text):
    bomb = b"bomb: &a0 [1, 1]\n" + b"".join(
        b"b%d: &a%d [*a%d, *a%d, *a%d, *a%d]\n" % (k, k, k - 1, k - 1, k - 1, k - 1)
        for k in range(1, rng.choice([5, 12, 20])))
    return bomb + text


def garbage(rng, text):
    i = rng.randrange(len(text) + 1)
    junk = bytes(rng.randrange(256) for _ in range(rng.choice([1, 16, 512])))
    return text[:i] + junk + text[i:]


def mutate(rng, text):
    """One to three mutations of `text`."""
    for _ in range(rng.choice([1, 1, 1, 2, 3])):
        kind = rng.choice(["number"] * 8 + ["delete", "duplicate", "swap", "rename", "truncate",
                                            "garbage", "nest", "alias", "long"])
        if kind == "number":
            text = replace_number(rng, text)
        elif kind in ("delete", "duplicate", "swap", "long"):
            text = lines_op(rng, text, kind)
        elif kind == "rename":
            text = rename_key(rng, text)
        elif kind == "truncate":
            text = text[:rng.randrange(len(text) + 1)]
        elif kind == "garbage":
            text = garbage(rng, text)
        elif kind == "nest":
            text = nest(rng, text)
        else:
            text = alias_bomb(rng, text)
    return text


def commands(rng, problem, points, shipped_points):
    """The runs of one mutated problem file (or, with `points`, of a mutated points file)."""
    if points is not None:
        return [["inside", problem, "--cost", "10", "--points", points]]
    sub = rng.choice(["reach", "plan", "sample", "inside"])
    if sub == "reach":
        return [["reach", problem] + rng.choice([[], ["--method", "sphere"], ["--directions", "2"]])]
    if sub == "plan":
        return [["plan", problem, "--strategy", rng.choice(["uniform", "ip", "tie"]),
                 "--iterations", "300", "--batch", rng.choice(["1", "8"])]]
    if sub == "sample":
        return [["sample", problem, "--cost", rng.choice(["1", "10", "1e300"]), "--count", "20"]]
    return [["inside", problem, "--cost", rng.choice(["5", "1e300"]), "--points", shipped_points]]


def limit_memory(gib):
    def apply():
        limit = int(gib * (1 << 30))
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    return apply


def run_one(tie, args, timeout, gib, asan):
    """(exit status, None) if the run passed, else (status, why it failed)."""
    env, limit = None, limit_memory(gib)
    if asan:
        env = dict(os.environ)
        env["ASAN_OPTIONS"] = env.get("ASAN_OPTIONS", "") + f":hard_rss_limit_mb={int(gib * 1024)}"
        limit = None
    try:
        r = subprocess.run([tie] + args, stdin=subprocess.DEVNULL, capture_output=True,
                           timeout=timeout, preexec_fn=limit, env=env)
    except subprocess.TimeoutExpired:
        return "hang", f"hang: no exit within {timeout} s"
    err = r.stderr.decode(errors="replace").strip()
    if r.returncode == 2:
        if r.stdout:
            return 2, "exit 2 with output on stdout"
        if not err:
            return 2, "exit 2 without a message on stderr"
        return 2, None
    if r.returncode == 0:
        try:
            json.loads(r.stdout)
        except ValueError:
            return 0, "exit 0 but stdout is not one JSON document"
        return 0, None
    what = f"signal {-r.returncode}" if r.returncode < 0 else f"exit {r.returncode}"
    return r.returncode, f"{what}: {err[-300:]}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--tie", required=True, help="the tie binary")
    ap.add_argument("--count", type=int, default=1500, help="mutated files (default 1500)")
    ap.add_argument("--seed", type=int, default=12)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=60.0, help="seconds per run (default 60)")
    ap.add_argument("--memory-gib", type=float, default=4.0, help="RLIMIT_AS (default 4 GiB)")
    ap.add_argument("--asan", action="store_true",
                    help="tie is built with AddressSanitizer: limit its resident memory instead")
    ap.add_argument("--keep", help="folder for the inputs of failed runs (default: a temp dir)")
    args = ap.parse_args()

    problems = sorted((ROOT / "problems").glob("*.yaml"))
    base_points = points_text()
    work = pathlib.Path(tempfile.mkdtemp(prefix="tie-mutation-"))
    keep = pathlib.Path(args.keep) if args.keep else work / "failed"
    shipped_points = work / "points.csv"
    shipped_points.write_bytes(base_points)
    toy2d = str(ROOT / "problems" / "toy2d.yaml")

    rng = random.Random(args.seed)
    jobs = []  # (index, input file, command)
    for i in range(args.count):
        if rng.random() < 0.2:  # a points file against toy2d
            path = work / f"m{i}.csv"
            path.write_bytes(mutate(rng, base_points))
            cmds = commands(rng, toy2d, str(path), None)
        else:
            path = work / f"m{i}.yaml"
            path.write_bytes(mutate(rng, rng.choice(problems).read_bytes()))
            cmds = commands(rng, str(path), None, str(shipped_points))
        jobs.extend((i, path, c) for c in cmds)

    start = time.monotonic()
    failures = 0
    statuses = {}
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        futures = {pool.submit(run_one, args.tie, c, args.timeout, args.memory_gib, args.asan): (i, p, c)
                   for i, p, c in jobs}
        for future in concurrent.futures.as_completed(futures):
            i, path, cmd = futures[future]
            status, why = future.result()
            statuses[f"exit {status}"] = statuses.get(f"exit {status}", 0) + 1
            if why is None:
                continue
            failures += 1
            keep.mkdir(parents=True, exist_ok=True)
            kept = keep / path.name
            kept.write_bytes(path.read_bytes())
            print(f"FAIL mutation {i}: {why}\n  tie {' '.join(cmd)}\n  input kept: {kept}",
                  flush=True)
    seconds = time.monotonic() - start
    print(json.dumps({"mutations": args.count, "runs": len(jobs), "failed": failures,
                      "statuses": dict(sorted(statuses.items())), "seconds": round(seconds, 1),
                      "seed": args.seed}))
    if failures == 0:
        shutil.rmtree(work)
    return 0 if failures == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
