"""tie.load_problem and tie.Problem: the problem-file reader's checks and messages."""

import json
import subprocess

import numpy as np
import pytest

import tie
from conftest import cli_error, problem_path

SHIPPED = ["toy2d", "eightd", "moonlander", "quadrotor", "quadrotor_free", "chain4", "chain6", "chain8",
           "chain10", "chain12", "quadrotor3d", "benchmarks/kinopax_empty"]


def assert_same_fields(a, b, path=""):
    """Two to_dict() trees are equal, arrays bit for bit."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and list(a) == list(b), path
        for key in a:
            assert_same_fields(a[key], b[key], f"{path}.{key}")
    elif isinstance(a, (list, tuple)):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same_fields(x, y, f"{path}[{i}]")
    elif isinstance(a, np.ndarray):
        assert a.dtype == np.float64 and a.flags.c_contiguous, path
        assert a.shape == b.shape and np.array_equal(a, b), path
    else:
        assert a == b and type(a) is type(b), path


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_problem_round_trips_through_keywords(name):
    loaded = tie.load_problem(problem_path(name))
    assert loaded.name == name.split("/")[-1] and loaded.source == problem_path(name)
    fields = loaded.to_dict()
    assert fields["dynamics"]["A"].shape == (loaded.dimension, loaded.dimension)
    assert fields["dynamics"]["B"].shape == (loaded.dimension, loaded.control_dimension)
    rebuilt = tie.Problem(**fields)
    assert rebuilt.source == ""
    assert_same_fields(fields, rebuilt.to_dict())


def test_a_goal_on_some_coordinates_keeps_its_indices_and_plans_into_them():
    fields = tie.load_problem(problem_path("benchmarks/kinopax_empty")).to_dict()
    assert fields["goal"]["indices"] == [0, 1, 2] and fields["goal"]["center"].shape == (3,)
    r = tie.plan(tie.Problem(**fields), strategy="uniform", iterations=20000, seed=2)
    assert r.solved
    end = np.array(r.states[-1])
    assert np.linalg.norm(end[:3] - fields["goal"]["center"]) <= fields["goal"]["radius"]
    assert "indices" not in tie.load_problem(problem_path("toy2d")).to_dict()["goal"]


def test_load_problem_accepts_path_objects():
    import pathlib

    assert tie.load_problem(pathlib.Path(problem_path("toy2d"))).name == "toy2d"


def test_missing_file_is_file_not_found_with_the_readers_message(tmp_path, cli):
    missing = str(tmp_path / "nothing.yaml")
    with pytest.raises(FileNotFoundError) as raised:
        tie.load_problem(missing)
    assert str(raised.value) == cli_error("reach", missing)
    assert str(raised.value) == f"{missing}: cannot open: No such file or directory"


def test_bad_file_is_value_error_with_the_clis_message(tmp_path, cli):
    path = tmp_path / "bad.yaml"
    text = open(problem_path("toy2d")).read().replace("horizon: 30", "horizn: 30")
    path.write_text(text)
    with pytest.raises(ValueError) as raised:
        tie.load_problem(str(path))
    assert str(raised.value) == cli_error("reach", path)
    assert "tie: unknown key 'horizn' (did you mean 'horizon'?)" in str(raised.value)


def toy_fields():
    return tie.load_problem(problem_path("toy2d")).to_dict()


def as_json(value):
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, dict):
        return {k: as_json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [as_json(v) for v in value]
    return value


def broken(change):
    fields = toy_fields()
    change(fields)
    return fields


# Each case: the same mistake given to tie.Problem and written as a file (JSON is YAML).
CASES = {
    "B rows": lambda f: f["dynamics"].update(B=np.zeros((3, 1))),
    "ragged A": lambda f: f["dynamics"].update(A=[[0.0, 0.5], [1.0]]),
    "A not square": lambda f: f["dynamics"].update(A=np.zeros((2, 3))),
    "unknown key": lambda f: f["tie"].update(horizn=3),
    "unknown top-level key": lambda f: f.update(nmae="x"),
    "missing key": lambda f: f.pop("goal"),
    "quoted number": lambda f: f["goal"].update(radius="0.5"),
    "integer with fraction": lambda f: f["planner"].update(min_steps=1.5),
    "empty value": lambda f: f.update(start=None),
    "start outside bounds": lambda f: f.update(start=np.array([-6.0, 0.0])),
    "start in obstacle": lambda f: f.update(start=[0.0, 1.0]),
    "bounds order": lambda f: f["state_bounds"].update(lower=[5.0, -3.0]),
    "both control sets": lambda f: f["controls"].update(ellipsoid={"center": [0], "shape": [[1]]}),
    "goal outside": lambda f: f["goal"].update(center=[30.0, 0.0]),
    "goal bias": lambda f: f["planner"].update(goal_bias=1.5),
    "empty name": lambda f: f.update(name=""),
    "not a mapping": lambda f: f.update(goal=[1, 2]),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_keyword_problem_has_the_readers_message(case, tmp_path, cli):
    fields = broken(CASES[case])
    path = tmp_path / "case.yaml"
    path.write_text(json.dumps(as_json(fields)))
    file_message = cli_error("reach", path)
    with pytest.raises(ValueError) as raised:
        tie.Problem(**fields)
    message = str(raised.value)
    assert message.startswith("problem: ")
    # The file's message names the file and a line; the keywords' only the field.
    prefix = f"{path}:"
    assert file_message.startswith(prefix)
    rest = file_message[len(prefix):]
    rest = rest.split(": ", 1)[1] if rest.split(": ", 1)[0].isdigit() else rest.lstrip(" ")
    assert message == "problem: " + rest


def test_keyword_problem_messages_literal():
    with pytest.raises(ValueError) as raised:
        tie.Problem(**broken(CASES["B rows"]))
    assert str(raised.value) == (
        "problem: dynamics.B: has 3 rows, expected 2 (the state dimension, from dynamics.A)"
    )
    with pytest.raises(ValueError) as raised:
        tie.Problem(**broken(lambda f: f["dynamics"]["A"].__setitem__((0, 1), np.nan)))
    assert str(raised.value) == "problem: dynamics.A[0][1]: must be a finite number, got nan"


def test_numpy_scalars_and_integers_are_numbers():
    fields = toy_fields()
    fields["goal"]["radius"] = np.float32(0.5)
    fields["planner"]["max_steps"] = np.int64(20)
    fields["tie"]["n_s"] = 10
    p = tie.Problem(**fields)
    assert p.to_dict()["goal"]["radius"] == 0.5
    assert p.to_dict()["planner"]["max_steps"] == 20


def test_values_no_problem_file_can_hold_are_type_errors():
    with pytest.raises(TypeError) as raised:
        tie.Problem(**broken(lambda f: f["goal"].update(radius=object())))
    assert str(raised.value).startswith(
        "problem: goal.radius: a value of type 'object' cannot be given"
    )
    with pytest.raises(TypeError):
        tie.Problem(toy_fields())  # positional


def test_version_is_the_clis(cli):
    done = subprocess.run([cli, "--version"], capture_output=True, text=True, check=True)
    assert done.stdout == tie.version() + "\n"
    assert tie.version().startswith("tie " + tie.__version__ + "; SIMD: ")
