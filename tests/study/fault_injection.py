#!/usr/bin/env python3
"""Fault injection for a study folder: `tie study` killed with SIGKILL at random points in a
loop, and the folder tampered with (a linked folder, a FIFO, a link to /dev/zero, foreign files,
a folder that is not a study). After every run that ends, and at the end, no record is lost or
doubled and results.csv holds exactly the records' rows (compared, in any order, with what
--collect rederives from the records on a copy of the folder). Tampering is refused with exit 2
before anything changes, and no reader hangs (every run has a timeout).

Read-only folders and a full disk are not injected here: the tests run as root (which ignores
permissions) and without a file system of their own to fill.

Usage: fault_injection.py --tie BIN [--loops 50] [--seed 1] [--budget 60]
"""
import argparse
import fcntl
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

FAILURES = []


def check(cond, what):
    if not cond:
        FAILURES.append(what)
        print("FAIL: " + what, file=sys.stderr)


def run(tie, args, timeout=60):
    return subprocess.run([tie] + args, capture_output=True, text=True, timeout=timeout)


def study_args(out, trials):
    return ["study", "--problems", "toy2d", "--strategies", "uniform,ip", "--trials",
            str(trials), "--iterations", "200", "--jobs", "2", "--out", out]


def records(out):
    """path relative to out -> bytes of every record file under out/trials."""
    found = {}
    for root, _dirs, files in os.walk(os.path.join(out, "trials")):
        for f in files:
            if f.endswith(".json"):
                p = os.path.join(root, f)
                with open(p, "rb") as fh:
                    found[os.path.relpath(p, out)] = fh.read()
    return found


def snapshot(path):
    """Every entry under path (links not followed): its kind, and the bytes of regular files."""
    entries = {}
    for root, dirs, files in os.walk(path):
        for name in dirs + files:
            p = os.path.join(root, name)
            rel = os.path.relpath(p, path)
            if os.path.islink(p):
                entries[rel] = "link " + os.readlink(p)
            elif os.path.isfile(p):
                with open(p, "rb") as fh:
                    entries[rel] = fh.read()
            elif not os.path.isdir(p):
                entries[rel] = "other"
    return entries


def results_match_records(tie, out, scratch, what):
    """results.csv has exactly the rows --collect derives from the records (in any order)."""
    copy = os.path.join(scratch, "copy")
    shutil.rmtree(copy, ignore_errors=True)
    shutil.copytree(out, copy, symlinks=True)
    c = run(tie, ["study", "--out", copy, "--collect"])
    check(c.returncode == 0, what + ": --collect failed: " + c.stderr)
    with open(os.path.join(out, "results.csv")) as fh:
        have = fh.read().splitlines()
    with open(os.path.join(copy, "results.csv")) as fh:
        want = fh.read().splitlines()
    check(have[:1] == want[:1], what + ": results.csv header")
    check(sorted(have[1:]) == sorted(want[1:]),
          "%s: results.csv has %d rows, the records %d (or other rows)" %
          (what, len(have) - 1, len(want) - 1))
    v = run(tie, ["study", "--verify", out])
    check(v.returncode == 0, what + ": --verify: " + v.stderr)


def wait_for_lock(out):
    """Until no process holds the study's lock (or 5 s)."""
    lock = os.path.join(out, "study.lock")
    if not os.path.exists(lock):
        return
    with open(lock, "rb") as fh:
        for _ in range(500):
            try:
                fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
                fcntl.flock(fh, fcntl.LOCK_UN)
                return
            except BlockingIOError:
                time.sleep(0.01)
    check(False, "the study's lock is still held 5 s after the kill")


def kill_loop(tie, out, scratch, loops, deadline, rng):
    seen = {}
    trials = 2
    finished_runs = 0
    for i in range(loops):
        if time.monotonic() > deadline:
            print("stopped after %d loops (time budget)" % i)
            break
        trials += 2
        p = subprocess.Popen([tie] + study_args(out, trials), stdout=subprocess.DEVNULL,
                             stderr=subprocess.PIPE, text=True, start_new_session=True)
        # One run in four ends on its own; the others are killed at a random point.
        if rng.random() < 0.25:
            p.wait(timeout=60)
        else:
            time.sleep(rng.uniform(0.0, 0.4))
        killed = p.poll() is None
        if killed:
            os.kill(p.pid, signal.SIGKILL)
        _out, err = p.communicate(timeout=60)
        # The trials die with the study (PR_SET_PDEATHSIG) and release the lock they inherited.
        wait_for_lock(out)
        if not killed:
            check(p.returncode == 0, "loop %d: exit %d: %s" % (i, p.returncode, err))
            finished_runs += 1
        now = records(out)
        for path, text in seen.items():
            check(now.get(path) == text, "loop %d: record %s lost or changed" % (i, path))
        seen.update(now)
        if not killed:
            results_match_records(tie, out, scratch, "loop %d" % i)
    # One run to the end repairs whatever the last kill left.
    r = run(tie, study_args(out, trials))
    check(r.returncode == 0, "final run: " + r.stderr)
    now = records(out)
    check(len(now) == 2 * trials, "final run: %d records, expected %d" % (len(now), 2 * trials))
    for path, text in seen.items():
        check(now.get(path) == text, "final: record %s lost or changed" % path)
    results_match_records(tie, out, scratch, "final")
    print("%d loops, %d runs ended on their own, %d records" % (i + 1, finished_runs, len(now)))
    return trials


def expect_refused(tie, args, out, what, message_part):
    before = snapshot(out)
    r = run(tie, args, timeout=30)
    check(r.returncode == 2, "%s: exit %d (expected 2): %s" % (what, r.returncode, r.stderr))
    check(message_part in r.stderr, "%s: stderr lacks %r: %s" % (what, message_part, r.stderr))
    check(snapshot(out) == before, what + ": the folder changed")


def tamper(tie, out, scratch, trials):
    args = study_args(out, trials + 2)
    uniform = os.path.join(out, "trials", "toy2d", "uniform")
    link = "a symbolic link (a study keeps its own files only"

    # A linked folder: its records are neither counted nor skipped nor written to.
    moved = os.path.join(scratch, "moved-uniform")
    os.rename(uniform, moved)
    os.symlink(moved, uniform)
    outside = snapshot(moved)
    expect_refused(tie, args, out, "linked folder", link)
    expect_refused(tie, ["study", "--verify", out], out, "linked folder --verify", link)
    check(snapshot(moved) == outside, "linked folder: written through")
    os.remove(uniform)
    os.rename(moved, uniform)

    # A FIFO and a link to /dev/zero in place of records: never opened.
    fifo = os.path.join(uniform, "trial-%d.json" % (trials + 1))
    os.mkfifo(fifo)
    expect_refused(tie, args, out, "FIFO", "a FIFO, not a regular file")
    expect_refused(tie, ["study", "--verify", out], out, "FIFO --verify", "a FIFO")
    os.remove(fifo)
    zero = os.path.join(uniform, "trial-%d.json" % (trials + 2))
    os.symlink("/dev/zero", zero)
    expect_refused(tie, args, out, "/dev/zero", link)
    expect_refused(tie, ["study", "--verify", out], out, "/dev/zero --verify", link)
    os.remove(zero)

    # A foreign file: refused, and --rebuild moves it aside.
    with open(os.path.join(uniform, "notes.txt"), "w") as fh:
        fh.write("mine\n")
    expect_refused(tie, args, out, "foreign file", "not where a trial record is kept")
    r = run(tie, args + ["--rebuild"])
    check(r.returncode == 0, "--rebuild: " + r.stderr)
    check(not os.path.exists(os.path.join(uniform, "notes.txt")), "--rebuild kept notes.txt")
    results_match_records(tie, out, scratch, "after --rebuild")

    # A folder that is not a study.
    foreign = os.path.join(scratch, "foreign")
    os.makedirs(foreign)
    with open(os.path.join(foreign, "results.csv"), "w") as fh:
        fh.write("data\n")
    expect_refused(tie, study_args(foreign, 1), foreign, "foreign --out", "not a tie study")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tie", required=True)
    ap.add_argument("--loops", type=int, default=50)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--budget", type=float, default=60.0, help="seconds for the kill loop")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    start = time.monotonic()
    scratch = tempfile.mkdtemp(prefix="tie-fault-")
    try:
        out = os.path.join(scratch, "study")
        trials = kill_loop(a.tie, out, scratch, a.loops, start + a.budget * 0.75, rng)
        tamper(a.tie, out, scratch, trials)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    print("%.1f s, %d failure(s)" % (time.monotonic() - start, len(FAILURES)))
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
