"""The GIL is released while tie works, and Ctrl-C interrupts a plan. CTest runs this file alone
(RUN_SERIAL), since it measures time."""

import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import tie
from conftest import problem_path


def longest_pause_of_python_while(call):
    """Runs call() in a thread; meanwhile this thread runs Python. Returns the longest time this
    thread could not run, and call()'s result. Were the GIL held during call(), that would be
    about call()'s whole duration."""
    result = {}
    worker = threading.Thread(target=lambda: result.update(value=call()))
    worker.start()
    last = time.monotonic()
    longest = 0.0
    while worker.is_alive():
        now = time.monotonic()
        longest = max(longest, now - last)
        last = now
        time.sleep(0.001)
    worker.join()
    return longest, result["value"]


def test_python_runs_while_a_plan_plans():
    problem = tie.load_problem(problem_path("quadrotor"))
    start = time.monotonic()
    pause, plan = longest_pause_of_python_while(lambda: tie.plan(problem, "tie", time=1.5))
    assert time.monotonic() - start >= 1.5
    assert plan.stats.iterations > 0
    assert pause < 0.3, f"Python stood still for {pause:.3f} s of a 1.5 s plan"


def test_python_runs_while_a_library_is_built_and_sampled():
    problem = tie.load_problem(problem_path("quadrotor"))
    start = time.monotonic()
    pause, library = longest_pause_of_python_while(
        lambda: tie.ReachLibrary.build(problem, substeps=200))
    built = time.monotonic() - start
    assert pause < max(0.3, built / 3), (pause, built)
    start = time.monotonic()
    pause, samples = longest_pause_of_python_while(lambda: library.sample(6, 3 * 10**6))
    sampled = time.monotonic() - start
    assert samples["x"].shape == (3 * 10**6, 6)
    assert pause < max(0.3, sampled / 3), (pause, sampled)


def test_two_plans_in_two_threads_run_at_the_same_time():
    """Each plan reports its improvements (the callback takes the GIL each time); the two
    threads' reports interleave. Were the GIL held for a whole plan, the second would start only
    after the first ended. Holds however busy the machine is."""
    problem = tie.load_problem(problem_path("toy2d"))
    reports = [[], []]

    def run(i):
        tie.plan(problem, "uniform", iterations=150000, seed=i + 1,
                 progress=lambda seconds, cost: reports[i].append(time.monotonic()))

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(len(r) >= 3 for r in reports), [len(r) for r in reports]
    assert min(reports[0][-1], reports[1][-1]) > max(reports[0][0], reports[1][0])


def test_two_plans_in_two_threads_are_the_same_plan():
    """Concurrent plans share nothing mutable: for a fixed seed and iteration budget both equal the
    plan made alone. (How long two take against one is measured by tie_bench_python's
    BM_PyTwoPlans, docs/python.md; a unit test does not time.)"""
    problem = tie.load_problem(problem_path("quadrotor"))
    alone = tie.plan(problem, "tie", iterations=20000, seed=4)
    plans = []
    threads = [threading.Thread(target=lambda: plans.append(
        tie.plan(problem, "tie", iterations=20000, seed=4))) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(plans) == 2
    for plan in plans:
        assert plan.stats.to_dict() == alone.stats.to_dict()
        assert np.array_equal(plan.states, alone.states)


CHILD = textwrap.dedent("""
    import sys, time
    import tie
    problem = tie.load_problem(sys.argv[1])
    library = tie.ReachLibrary.build(problem)
    print("ready", flush=True)
    try:
        tie.plan(problem, "tie", time=60, batch=int(sys.argv[2]))
        print("not interrupted", flush=True)
    except KeyboardInterrupt:
        print("interrupted", time.monotonic(), flush=True)
    plan = tie.plan(problem, "uniform", iterations=200)  # the interpreter is still usable
    print("usable", plan.stats.iterations, flush=True)
""")


@pytest.mark.parametrize("batch", [1, 64])
def test_ctrl_c_interrupts_a_plan_within_half_a_second(batch):
    child = subprocess.Popen(
        [sys.executable, "-c", CHILD, problem_path("quadrotor"), str(batch)],
        stdout=subprocess.PIPE, text=True, env=os.environ.copy())
    try:
        assert child.stdout.readline().strip() == "ready"
        time.sleep(1.0)  # the plan has set up (the library is built again) and runs
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        out, _ = child.communicate(timeout=30)
    finally:
        child.kill()
    lines = out.split("\n")
    assert lines[0].startswith("interrupted"), out
    latency = float(lines[0].split()[1]) - sent
    print(f"batch {batch}: KeyboardInterrupt {1000 * latency:.1f} ms after SIGINT")
    assert latency < 0.5, f"KeyboardInterrupt {latency:.3f} s after SIGINT"
    assert lines[1] == "usable 200"
    assert child.returncode == 0
