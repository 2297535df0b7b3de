"""tie.plan: `tie plan`'s document, equal to the CLI's for a fixed seed and iteration budget."""

import subprocess

import numpy as np
import pytest

import tie
from conftest import CLI, cli_error, problem_path, run_cli


def assert_plan_equals_cli(plan, doc):
    """Everything but the progress times (wall clock) is equal, bit for bit."""
    assert isinstance(plan, tie.Plan)
    assert list(plan.to_dict()) == list(doc)
    for key in ("problem", "strategy", "seed", "solved", "cost", "step"):
        assert getattr(plan, key) == doc[key], key
    assert plan.stats.to_dict() == doc["stats"]
    assert plan.stats.iterations == doc["stats"]["iterations"]
    assert plan.states.dtype == np.float64 and plan.states.flags.c_contiguous
    assert np.array_equal(plan.states, np.array(doc["states"]).reshape(plan.states.shape))
    assert np.array_equal(plan.controls,
                          np.array([c["u"] for c in doc["controls"]]).reshape(plan.controls.shape))
    assert plan.steps.tolist() == [c["steps"] for c in doc["controls"]]
    assert plan.progress.shape == (len(doc["progress"]), 2)
    assert plan.progress[:, 1].tolist() == [row[1] for row in doc["progress"]]
    # The document: the same values under the CLI's keys (controls as {"u", "steps"} arrays).
    d = plan.to_dict()
    assert d["cost"] == doc["cost"] and np.array_equal(d["controls"]["u"], plan.controls)


def test_a_plan_is_a_read_only_value_with_a_repr():
    plan = tie.plan(tie.load_problem(problem_path("toy2d")), "uniform", iterations=6000, seed=2)
    assert plan.solved and plan.cost == round(float(plan.steps.sum()) * plan.step, 10)
    assert plan.states.shape == (int(plan.steps.sum()) + 1, 2)
    assert plan.controls.shape == (len(plan.steps), 1)
    with pytest.raises(ValueError, match="read-only"):
        plan.states[0, 0] = 1.0
    assert repr(plan) == (f"<tie.Plan toy2d by uniform (seed 2): cost {plan.cost} s in "
                          f"{int(plan.steps.sum())} steps of 0.05 s; 6000 iterations, "
                          f"{plan.stats.vertices} vertices>")
    with pytest.raises(AttributeError, match="PlanStats has no counter 'iteration' "):
        plan.stats.iteration
    d = plan.to_dict()
    d["cost"] = -1
    assert plan.cost != -1  # to_dict gives a copy
    assert plan.stopped is None and plan.interrupted is False


# (problem, strategy, iterations, seed, keyword arguments, CLI flags, solved within the budget)
CASES = [
    # The paper's TIE (no steering) leaves this budget unsolved; TIE's defaults (goal connection,
    # refinement) solve it.
    ("quadrotor", "tie", 20000, 3, {"goal_connection": "off", "refinement": "off"},
     ["--goal-connection", "off", "--refinement", "off"], False),
    ("quadrotor", "tie", 20000, 3, {}, [], True),
    ("quadrotor", "tie", 100000, 3, {"goal_connection": "off", "refinement": "off"},
     ["--goal-connection", "off", "--refinement", "off"], True),
    ("toy2d", "uniform", 6000, 2, {"batch": 4, "threads": 2}, ["--batch", 4, "--threads", 2],
     True),
    ("toy2d", "tie", 20000, 1, {"tau_grid": "paper", "tree_recheck": "off"},
     ["--tau-grid", "paper", "--tree-recheck", "off"], True),
    ("moonlander", "ip", 4000, 9, {}, [], None),
    ("moonlander", "tie", 20000, 9, {"directions": 2}, ["--directions", 2], None),
]


@pytest.mark.parametrize("name, strategy, iterations, seed, keywords, flags, solved", CASES)
def test_plan_equals_tie_plan(name, strategy, iterations, seed, keywords, flags, solved, cli):
    doc = run_cli("plan", problem_path(name), "--strategy", strategy, "--iterations", iterations,
                  "--seed", seed, *flags)
    plan = tie.plan(tie.load_problem(problem_path(name)), strategy, iterations=iterations,
                    seed=seed, **keywords)
    assert_plan_equals_cli(plan, doc)
    if solved is not None:
        assert plan.solved == solved


def test_unsolved_plan_has_no_cost():
    plan = tie.plan(tie.load_problem(problem_path("quadrotor")), "uniform", iterations=5)
    assert not plan.solved and plan.cost is None
    assert plan.states.shape == (0, 6) and plan.controls.shape == (0, 2)
    assert plan.progress.shape == (0, 2)
    assert repr(plan) == "<tie.Plan quadrotor by uniform (seed 1): unsolved; 5 iterations, " + (
        f"{plan.stats.vertices} vertices>")


def test_progress_is_called_at_every_improvement():
    calls = []
    plan = tie.plan(tie.load_problem(problem_path("toy2d")), "tie", iterations=20000,
                    progress=lambda seconds, cost: calls.append((seconds, cost)))
    assert len(calls) >= 2 and calls == [tuple(row) for row in plan.progress.tolist()]


def test_an_exception_in_progress_ends_the_plan():
    class Stop(Exception):
        pass

    def progress(seconds, cost):
        raise Stop(cost)

    with pytest.raises(Stop):
        tie.plan(tie.load_problem(problem_path("toy2d")), "uniform", time=30, progress=progress)


def test_strategies_are_the_registrys():
    strategies = tie.strategies()
    assert list(strategies) == ["uniform", "ip", "tie"]
    assert strategies["tie"]["uses_library"] and not strategies["ip"]["uses_library"]
    assert strategies["tie"]["options"]["tau_grid"]["values"] == ["sound", "paper"]
    assert strategies["tie"]["options"]["tau_grid"]["default"] == "sound"
    assert strategies["uniform"]["options"] == {}
    help_text = subprocess.run([CLI, "plan", "--help"], capture_output=True, text=True).stdout
    flat = " ".join(help_text.split())
    for name, info in strategies.items():
        assert f"{name}: {' '.join(info['description'].split())}" in flat


def value_error(call):
    with pytest.raises(ValueError) as raised:
        call()
    return str(raised.value)


def test_bad_arguments_have_the_clis_messages(cli):
    toy = tie.load_problem(problem_path("toy2d"))
    path = problem_path("toy2d")
    assert value_error(lambda: tie.plan(toy, "rrt", iterations=10)) == (
        "unknown strategy 'rrt' (expected uniform, ip or tie)")
    assert "unknown strategy 'rrt' (expected uniform, ip or tie)" in cli_error(
        "plan", path, "--strategy", "rrt")
    mine = value_error(lambda: tie.plan(toy, "uniform", iterations=10, tau_grid="paper"))
    assert cli_error("plan", path, "--strategy", "uniform", "--tau-grid", "paper") == (
        "--tau-grid: " + mine)
    mine = value_error(lambda: tie.plan(toy, "tie", iterations=10, tau_grid="coarse"))
    assert mine == "tau_grid: unknown value 'coarse' (expected sound or paper)"
    # each names the value as its caller spells it: tau_grid here, --tau-grid on the command line
    assert cli_error("plan", path, "--strategy", "tie", "--tau-grid", "coarse") == (
        "--tau-grid: " + mine.removeprefix("tau_grid: "))
    assert value_error(lambda: tie.plan(toy, "tie", iterations=10, time=1)) == (
        "give time or iterations, not both")
    assert value_error(lambda: tie.plan(toy, "tie", iterations=0)) == (
        "iterations: must be an integer from 1 to 1000000000000, got 0")
    assert value_error(lambda: tie.plan(toy, "tie", time=-2)) == (
        "time: must be > 0 and at most 1e+06, got -2")
    assert value_error(lambda: tie.plan(toy, "tie", iterations=10, batch=0)) == (
        "batch: must be an integer from 1 to 65536, got 0")
    with pytest.raises(TypeError) as raised:
        tie.plan(toy, "tie", iterations=10, tau_grids="paper")
    assert "unexpected keyword argument 'tau_grids'" in str(raised.value)


def test_a_start_in_an_obstacle_is_refused_before_planning(tmp_path, cli):
    """The start and the goal are checked against the obstacles (the workspace's too) before
    anything is built or planned, with the CLI's message."""
    with open(problem_path("quadrotor")) as f:
        text = f.read()
    path = tmp_path / "quadrotor.yaml"
    path.write_text(text.replace("start: [-2.5, 0, 0, 0, 0, 0]", "start: [0, 0, 0, 0, 0, 0]"))
    problem = tie.load_problem(str(path))
    message = "quadrotor: start [0, 0, 0, 0, 0, 0] lies in obstacles.workspace.boxes[0]"
    for strategy in ("uniform", "tie"):
        assert value_error(lambda: tie.plan(problem, strategy, iterations=10)) == message
    assert cli_error("plan", path, "--strategy", "uniform", "--iterations", "10") == message


def test_wrong_types_raise_type_error_naming_the_argument():
    toy = tie.load_problem(problem_path("toy2d"))

    def type_error(call):
        with pytest.raises(TypeError) as raised:
            call()
        return str(raised.value)

    assert type_error(lambda: tie.plan(toy, "tie", 100)) == (
        "plan() takes the problem and the strategy as positional arguments, got 3: give the "
        "budget and the rest by keyword (iterations=, time=, seed=, threads=, batch=, ...)")
    assert type_error(lambda: tie.plan(toy, "tie", iterations=10, progress=3)) == (
        "progress: expected a callable progress(seconds, cost), got int")
    assert type_error(lambda: tie.plan(3, "tie")) == (
        "problem: expected a tie.Problem or a problem file's path, got int")
    assert type_error(lambda: tie.plan(toy, 3)) == (
        "strategy: expected a strategy's name (uniform, ip, tie), got int")
    assert type_error(lambda: tie.plan(toy, "tie", time="1")) == (
        "time: expected a number of seconds, got str")
    assert type_error(lambda: tie.plan(toy, "tie", iterations="10")) == (
        "iterations: expected an integer, got str")


def test_plan_takes_a_path_or_a_shipped_name():
    by_path = tie.plan(problem_path("toy2d"), "uniform", iterations=500, seed=3)
    by_name = tie.plan("toy2d", "uniform", iterations=500, seed=3)
    loaded = tie.plan(tie.load_problem(problem_path("toy2d")), "uniform", iterations=500, seed=3)
    assert by_path.stats.to_dict() == by_name.stats.to_dict() == loaded.stats.to_dict()
    assert np.array_equal(by_path.states, loaded.states)
