"""tie.ReachLibrary: the library equals `tie reach` (shapes to their last bits), sample()
`tie sample` and inside() `tie inside` bit for bit."""

import numpy as np
import pytest

import tie
from conftest import problem_path, run_cli

EPS = np.finfo(np.float64).eps


@pytest.fixture(scope="module")
def quadrotor():
    return tie.ReachLibrary.build(tie.load_problem(problem_path("quadrotor")))


@pytest.fixture(scope="module")
def toy2d():
    return tie.ReachLibrary.build(tie.load_problem(problem_path("toy2d")))


@pytest.mark.parametrize(
    "name, flags, keywords",
    [("toy2d", [], {}), ("quadrotor", [], {}), ("eightd", [], {}),
     ("toy2d", ["--directions", "2", "--substeps", "4"], {"directions": 2, "substeps": 4}),
     ("moonlander", ["--method", "sphere"], {"method": "sphere"})],
)
def test_sets_equal_tie_reach(name, flags, keywords, cli):
    doc = run_cli("reach", problem_path(name), *flags)
    library = tie.ReachLibrary.build(tie.load_problem(problem_path(name)), **keywords)
    assert library.size == len(doc["forward"]) == len(doc["backward"])
    assert library.delta == doc["delta"] and library.dimension == doc["dimension"]
    assert library.method == doc["method"] and library.goal_inflation == doc["goal_inflation"]
    for k in range(library.size):
        for mine, theirs in [(library.forward(k), doc["forward"][k]),
                             (library.backward(k), doc["backward"][k])]:
            assert len(mine) == len(theirs["ellipsoids"])
            for (center, shape), e in zip(mine, theirs["ellipsoids"]):
                assert center.dtype == np.float64 and shape.flags.c_contiguous
                assert np.array_equal(center, e["center"])
                # L L^T: tie reach's last bits depend on Eigen's alignment-dependent rounding.
                theirs_shape = np.array(e["shape"])
                assert np.abs(shape - theirs_shape).max() <= 4 * EPS * np.abs(theirs_shape).max()
                assert np.array_equal(shape, shape.T)


def test_sets_are_the_same_in_every_build():
    problem = tie.load_problem(problem_path("quadrotor"))
    a, b = tie.ReachLibrary.build(problem), tie.ReachLibrary.build(problem)
    for k in range(a.size):
        for (ca, sa), (cb, sb) in zip(a.forward(k) + a.backward(k), b.forward(k) + b.backward(k)):
            assert np.array_equal(ca, cb) and np.array_equal(sa, sb)


def test_build_options_change_the_grid():
    problem = tie.load_problem(problem_path("toy2d"))
    library = tie.ReachLibrary.build(problem, delta=0.5, horizon=10)
    assert library.delta == 0.5 and library.size == 21 and library.horizon == 10


def cli_samples(name, cost, count, seed=None, n_s=None):
    args = ["sample", problem_path(name), "--cost", cost, "--count", count]
    if seed is not None:
        args += ["--seed", seed]
    if n_s is not None:
        args += ["--n-s", n_s]
    return run_cli(*args)


@pytest.mark.parametrize(
    "name, cost, count, seed, n_s",
    [("quadrotor", 6, 3000, None, None), ("quadrotor", 4.5, 2000, 12345678901234, 3),
     ("toy2d", 20, 4000, 7, 1), ("eightd", 5, 1000, 2, None)],
)
def test_sample_equals_tie_sample(name, cost, count, seed, n_s, cli):
    doc = cli_samples(name, cost, count, seed, n_s)
    library = tie.ReachLibrary.build(tie.load_problem(problem_path(name)))
    keywords = {k: v for k, v in {"seed": seed, "n_s": n_s}.items() if v is not None}
    for threads in (1, 2):
        s = library.sample(cost, count, threads=threads, **keywords)
        assert s["x"].shape == (count, library.dimension) and s["x"].dtype == np.float64
        assert s["x"].flags.c_contiguous and s["t"].dtype == np.float64
        assert s["fallback"].dtype == np.bool_ and s["attempts"].dtype == np.int32
        assert np.array_equal(s["x"], [r["x"] for r in doc["samples"]])
        assert np.array_equal(s["t"], [r["t"] for r in doc["samples"]])
        assert np.array_equal(s["fallback"], [r["fallback"] for r in doc["samples"]])
        assert doc["calls"] == count and doc["fallbacks"] == int(s["fallback"].sum())
        limit = n_s if n_s is not None else library.problem.to_dict()["tie"]["n_s"]
        assert np.all(s["attempts"][s["fallback"]] == limit)
        hits = s["attempts"][~s["fallback"]]
        assert np.all((hits >= 1) & (hits <= limit))


@pytest.mark.parametrize(
    "name, cost, count, sampler, proposal",
    [("quadrotor", 6, 1500, "paper", "fused"), ("quadrotor", 6, 300, "uniform", "fused"),
     ("toy2d", 20, 1000, "uniform", "member"), ("eightd", 12, 500, "paper", "fused")],
)
def test_every_sampler_equals_tie_sample(name, cost, count, sampler, proposal, cli):
    doc = run_cli("sample", problem_path(name), "--cost", cost, "--count", count, "--seed", 5,
                  "--sampler", sampler, "--proposal", proposal)
    assert (doc["sampler"], doc["proposal"]) == (sampler, proposal)
    library = tie.ReachLibrary.build(tie.load_problem(problem_path(name)))
    for threads in (1, 2):
        s = library.sample(cost, count, seed=5, threads=threads, sampler=sampler,
                           proposal=proposal)
        assert np.array_equal(s["x"], [r["x"] for r in doc["samples"]])
        assert np.array_equal(s["t"], [r["t"] for r in doc["samples"]])
        assert np.array_equal(s["fallback"], [r["fallback"] for r in doc["samples"]])
        assert doc["fallbacks"] == int(s["fallback"].sum())
        if sampler == "uniform":
            assert s["candidates"].dtype == np.int32 and np.all(s["candidates"] >= 1)
            assert doc["candidates"] == int(s["candidates"].sum())
        else:
            assert "candidates" not in s and "candidates" not in doc


def test_lower_bound_is_the_first_backward_set_holding_the_start(toy2d):
    lower = toy2d.lower_bound()
    assert lower > 0
    # Alg. 2 keeps the start (cost-to-come 0) from that cost on, and not just below it
    start = np.array([toy2d.problem.to_dict()["start"]], dtype=np.float64)
    assert toy2d.inside(lower, np.zeros(1), start)[0]
    assert not toy2d.inside(lower - 1.5 * toy2d.delta, np.zeros(1), start)[0]
    assert toy2d.lower_bound(start[0]) == lower


def test_sample_counts_are_the_clis(toy2d):
    # the same limits as `tie sample --count` (the one limits table): none, or too many, is an error
    assert message(lambda: toy2d.sample(20, 0)) == (
        "count: must be an integer from 1 to 10000000, got 0")
    assert message(lambda: toy2d.sample(20, 10**9)) == (
        "count: must be an integer from 1 to 10000000, got 1000000000")


def write_points(path, t, x):
    with open(path, "w") as f:
        f.write("# t,x1..xn\n")
        for ti, xi in zip(t, x):
            f.write(",".join(repr(float(v)) for v in [ti, *xi]) + "\n")


@pytest.mark.parametrize("name, cost", [("quadrotor", 6), ("toy2d", 18), ("moonlander", 8)])
def test_inside_equals_tie_inside(name, cost, tmp_path, cli):
    library = tie.ReachLibrary.build(tie.load_problem(problem_path(name)))
    bounds = library.problem.to_dict()["state_bounds"]
    rng = np.random.default_rng(5)
    samples = library.sample(cost, 1500, seed=3)
    uniform = rng.uniform(bounds["lower"], bounds["upper"], size=(1500, library.dimension))
    x = np.vstack([samples["x"], uniform])
    t = np.concatenate([samples["t"], rng.uniform(0, 1.2 * cost, size=1500)])
    path = tmp_path / "points.csv"
    write_points(path, t, x)
    doc = run_cli("inside", problem_path(name), "--cost", cost, "--points", path)
    expected = np.array(doc["inside"])
    assert 0 < expected.sum() < len(expected)  # both answers occur
    for threads in (1, 2):
        keep = library.inside(cost, t, x, threads=threads)
        assert keep.dtype == np.bool_ and keep.shape == (len(t),)
        assert np.array_equal(keep, expected)
    # Inputs that are not float64 C-contiguous are converted: same answers.
    assert np.array_equal(library.inside(cost, t.tolist(), np.asfortranarray(x)), expected)


def message(call):
    with pytest.raises(ValueError) as raised:
        call()
    return str(raised.value)


def test_bad_arguments_raise_value_error_with_a_message(toy2d):
    assert message(lambda: toy2d.sample(-1, 10)) == "cost: must be > 0 and finite, got -1"
    assert message(lambda: toy2d.sample(float("inf"), 10)) == (
        "cost: must be > 0 and finite, got inf")
    assert message(lambda: toy2d.sample(5, -1)) == "count: must be an integer from 1 to 10000000, got -1"
    assert message(lambda: toy2d.sample(5, 1, seed=-1)) == (
        "seed: must be a non-negative 64-bit integer, got -1")
    assert message(lambda: toy2d.sample(5, 1, n_s=0)) == (
        "n_s: must be an integer from 1 to 100000, got 0")
    assert message(lambda: toy2d.sample(5, 1, sampler="exact")) == (
        "sampler: unknown value 'exact' (expected paper or uniform)")
    assert message(lambda: toy2d.sample(5, 1, proposal="best")) == (
        "proposal: unknown value 'best' (expected member or fused)")
    assert message(lambda: toy2d.sample(5, 1, threads=0)) == (
        "threads: must be an integer from 1 to 256, got 0")
    assert message(lambda: toy2d.inside(5, [0.0], [[0.0, 0.0, 1.0]])) == (
        "x: expected an array of shape (N, 2), got shape (1, 3)")
    assert message(lambda: toy2d.inside(5, [0.0, 1.0], [[0.0, 0.0]])) == (
        "t and x: 2 costs-to-come for 1 states")
    assert message(lambda: toy2d.inside(5, [0.0, -1.0], [[0.0, 0.0]] * 2)) == (
        "t[1]: the cost-to-come must be >= 0 and finite, got -1")
    assert message(lambda: toy2d.inside(5, [0.0], [[0.0, float("nan")]])) == (
        "x[0, 1]: must be a finite number, got nan")
    assert message(lambda: toy2d.lower_bound(np.array([float("nan"), 0.0]))) == (
        "start[0]: must be a finite number, got nan")
    assert message(lambda: toy2d.forward(toy2d.size)) == (
        f"k: must be an integer from 0 to {toy2d.size - 1}, got {toy2d.size}")
    problem = tie.load_problem(problem_path("toy2d"))
    assert message(lambda: tie.ReachLibrary.build(problem, method="box")) == (
        "method: unknown method 'box' (expected ellipsoid or sphere)")
    assert message(lambda: tie.ReachLibrary.build(problem, delta=-1)) == (
        "reach: delta: must be positive, got -1")
    assert message(lambda: tie.ReachLibrary.build(problem, horizon=float("inf"))) == (
        "horizon: must be a finite number, got inf")
    assert message(lambda: tie.ReachLibrary.build(problem, substeps=0)) == (
        "substeps: must be an integer from 1 to 10000, got 0")
    with pytest.raises(TypeError):
        toy2d.sample(5, 1.5)


def type_error(call):
    with pytest.raises(TypeError) as raised:
        call()
    return str(raised.value)


def test_wrong_types_raise_type_error_naming_the_argument(toy2d):
    # No pybind11 signature dump: each message names the argument and what it got.
    assert type_error(lambda: toy2d.sample("5", 10)) == "cost: expected a number, got str"
    assert type_error(lambda: toy2d.sample(5, "10")) == "count: expected an integer, got str"
    assert type_error(lambda: toy2d.inside(1 + 2j, [0.0], [[0.0, 0.0]])) == (
        "cost: expected a number, got complex")
    assert type_error(lambda: toy2d.inside(5, ["a"], [[0.0, 0.0]])) == (
        "t: expected an array of numbers, got an array of dtype <U1")
    assert type_error(lambda: toy2d.inside(5, None, [[0.0, 0.0]])) == (
        "t: expected an array of numbers, got NoneType")
    assert type_error(lambda: toy2d.inside(5, [0.0, 1.0], [[0.0, 0.0], [1.0]])) == (
        "x: expected an array of numbers, got a list numpy cannot read as one")
    assert type_error(lambda: toy2d.lower_bound("x")) == (
        "start: expected an array of numbers, got str")
    # Numbers of any numpy kind are numbers.
    assert toy2d.sample(np.float32(20), 3)["x"].shape == (3, 2)
    assert toy2d.inside(np.int64(20), np.zeros(1, dtype=np.float32), [[0, 0]]).shape == (1,)


def test_values_say_what_they_are_and_a_problems_start_is_read_only(toy2d):
    assert repr(toy2d) == (
        "<tie.ReachLibrary of 'toy2d': ellipsoid, 301 grid points of 0.1 s to 30 s, n=2>")
    problem = tie.load_problem(problem_path("toy2d"))
    assert repr(problem) == "<tie.Problem 'toy2d': n=2, m=1>"
    with pytest.raises(ValueError, match="read-only"):
        problem.start[0] = 5.0  # a write would change a copy, not the problem
