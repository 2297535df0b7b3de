#!/usr/bin/python3
"""Write the public Kino-PAX and Dynobench benchmarks as tie problem files.

    /usr/bin/python3 scripts/import_benchmarks.py [--source DIR] [--out DIR]

--source is the folder of the published data, as it was published (kinopax/<set>/obstacles.csv,
dynobench/models, dynobench/envs, each with its LICENSE); default ../shared/benchmarks relative to
the repository root. --out is where the problem files go; default problems/benchmarks. The output
depends on the source files only (no dates, no paths of this machine), so a rerun reproduces the
shipped files byte for byte (tests/apps/check_benchmark_import.py). docs/benchmarks.md describes
the translation; every file repeats it in its opening comment, with the source's MIT licence.
"""
import argparse
import csv
import io
import pathlib
import sys
import textwrap

import yaml  # Debian's python3-yaml (tools/run.sh installs it)

ROOT = pathlib.Path(__file__).resolve().parent.parent
DEFAULT_SOURCE = ROOT.parent / "shared" / "benchmarks"
DEFAULT_OUT = ROOT / "problems" / "benchmarks"
REGENERATE = "/usr/bin/python3 scripts/import_benchmarks.py --source <benchmarks folder>"

# The suggested configuration of every file: that of the Kino-PAX fixture of `tie bound`
# (tests/data/steering/kinopax_double_integrator.yaml), with the benchmark's own step.
TIE_SECTION = {"delta": 0.1, "n_s": 10, "horizon": 20}

KINOPAX_REPO = "https://github.com/aria-systems-group/Kino-PAX"
KINOPAX_START = (0.1, 0.08, 0.05)
KINOPAX_GOAL = (0.8, 0.95, 0.9)
KINOPAX_ACC = 0.2      # |a_i| <= 0.2
KINOPAX_VEL = 0.3      # |v_i| <= 0.3
KINOPAX_STEP = 0.1     # propagation step [s]
KINOPAX_HOLD = 10      # a control is held for 1 to 10 steps
KINOPAX_GOAL_RADIUS = 0.05
# A box without thickness along an axis is thickened to the largest distance covered in one
# step at the velocity bound, so that a state-by-state check cannot step across it.
KINOPAX_THICKNESS = KINOPAX_VEL * KINOPAX_STEP

DYNOBENCH_REPO = "https://github.com/quimortiz/dynobench"
# The parameters a Dynobench model file leaves to the defaults of its C++ model
# (include/dynobench/<model>.hpp): time step, bounds, body.
DYNOBENCH_DEFAULTS = {
    "integrator1_2d": {"dt": 0.1, "max_vel": 0.5, "shape": "sphere", "radius": 0.1},
    "integrator2_2d": {"dt": 0.1, "max_vel": 0.5, "max_acc": 2.0},  # its shape has no default
    "integrator2_3d": {"dt": 0.1, "max_vel": 0.5, "max_acc": 2.0, "shape": "box",
                       "size": [0.5, 0.25]},
}
# Full-state goal ball radius: 5 times Dynobench's goal tolerance goal_tol = 0.01 of its
# trajectory checks, the radius of the Kino-PAX files (see docs/benchmarks.md).
DYNOBENCH_GOAL_RADIUS = 0.05


def num(x):
    """A number as the shortest text that reads back as the same double (integers plain)."""
    x = float(x)
    if x == int(x) and abs(x) < 1e15:
        return str(int(x))
    return repr(x)


def vec(values):
    return "[" + ", ".join(num(v) for v in values) + "]"


def licence_comment(path):
    lines = ["#   " + line if line.strip() else "#" for line in path.read_text().splitlines()]
    return "\n".join(line.rstrip() for line in lines)


def comment(text):
    """Comment lines: each paragraph wrapped at 96 columns; lines indented by two spaces kept."""
    out = []
    for para in text.strip("\n").split("\n\n"):
        if out:
            out.append("#")
        words = []
        for line in para.splitlines():
            if line.startswith("  "):
                if words:
                    out += ["# " + w for w in textwrap.wrap(" ".join(words), 94)]
                    words = []
                out.append("# " + line.rstrip())
            else:
                words.append(line.strip())
        if words:
            out += ["# " + w for w in textwrap.wrap(" ".join(words), 94)]
    return "\n".join(out)


def file_header(title, provenance, notes, licence):
    return "\n".join([
        comment(title),
        comment(f"Written by scripts/import_benchmarks.py; do not edit. Regenerate with\n"
                f"  {REGENERATE}"),
        "#", comment(provenance), "#", comment(notes), "#",
        comment("The source is MIT-licensed; its licence, which this derived file carries:"),
        "#", licence_comment(licence),
    ])


def integrator_model(dims, order):
    """A, B of `dims` single (order 1) or double (order 2) integrators, positions first."""
    n = dims * order
    a = [[0] * n for _ in range(n)]
    b = [[0] * dims for _ in range(n)]
    for i in range(dims):
        if order == 2:
            a[i][dims + i] = 1
        b[(order - 1) * dims + i][i] = 1
    return a, b


def matrix(name, rows):
    return f"  {name}:\n" + "".join(f"    - {vec(r)}\n" for r in rows)


def problem_text(header, name, description, dims, order, u_max, lower, upper, start, goal,
                 radius, boxes, planner, goal_indices=None):
    a, b = integrator_model(dims, order)
    out = io.StringIO()
    out.write(header + "\n")
    out.write(f"name: {name}\n")
    out.write(f'description: "{description}"\n')
    out.write("dynamics:\n" + matrix("A", a) + matrix("B", b))
    out.write(f"controls:\n  box: {{lower: {vec([-u_max] * dims)}, upper: {vec([u_max] * dims)}}}\n")
    out.write(f"state_bounds:\n  lower: {vec(lower)}\n  upper: {vec(upper)}\n")
    out.write(f"start: {vec(start)}\n")
    indices = f", indices: {vec(goal_indices)}" if goal_indices else ""
    out.write(f"goal: {{center: {vec(goal)}, radius: {num(radius)}{indices}}}\n")
    if boxes:
        out.write("obstacles:\n  state_boxes:\n")
        for lo, hi in boxes:
            out.write(f"    - {{lower: {vec(lo)}, upper: {vec(hi)}}}\n")
    out.write("planner:\n")
    for key, value in planner.items():
        out.write(f"  {key}: {num(value)}\n")
    out.write("tie:\n")
    for key, value in TIE_SECTION.items():
        out.write(f"  {key}: {num(value)}\n")
    return out.getvalue()


def planner_section(step, max_steps):
    return {"step": step, "min_steps": 1, "max_steps": max_steps, "selection_radius": 0.2,
            "pruning_radius": 0.1, "goal_bias": 0.05}


def inside(point, lo, hi):
    """Closed box membership, tie's convention (touching is a collision)."""
    return all(l <= p <= h for p, l, h in zip(point, lo, hi))


# ---------------------------------------------------------------------------------------------
# Kino-PAX

def read_kinopax_boxes(path):
    boxes = []
    with open(path, newline="") as f:
        for row in csv.reader(f):
            if not any(cell.strip() for cell in row):
                continue
            if len(row) != 6:
                raise ValueError(f"{path}: expected 6 numbers per row, got {row}")
            boxes.append([float(cell) for cell in row])
    return boxes


def fix_kinopax_box(values, row, fixes):
    """The box of a CSV row as (lower, upper) with lower < upper; notes every change."""
    lo, hi = list(values[:3]), list(values[3:])
    for d, axis in enumerate("xyz"):
        if lo[d] > hi[d]:
            fixes.append(f"row {row}: {axis} interval [{num(lo[d])}, {num(hi[d])}] reversed, "
                         f"read as [{num(hi[d])}, {num(lo[d])}]")
            lo[d], hi[d] = hi[d], lo[d]
        elif lo[d] == hi[d]:
            c = lo[d]
            lo[d] = round(c - KINOPAX_THICKNESS / 2, 9)  # 9 decimals: no rounding noise in the file
            hi[d] = round(c + KINOPAX_THICKNESS / 2, 9)
            fixes.append(f"row {row}: {axis} interval [{num(c)}, {num(c)}] has no thickness, "
                         f"read as [{num(lo[d])}, {num(hi[d])}]")
    return lo, hi


KINOPAX_TRANSLATION = """\
Translation (docs/benchmarks.md): the 6-D double integrator of Kino-PAX, x = [x, y, z, vx, vy,
vz], u = [ax, ay, az] in [-0.2, 0.2]^3, positions in the workspace [0, 1]^3, velocities in
[-0.3, 0.3]^3; start (0.1, 0.08, 0.05) at rest. {goal} The robot is a point:
each CSV row (min x y z, max x y z) is a state box over that position box and the whole velocity
range. Kino-PAX checks the bounding box of each motion segment (open boxes); tie checks the state
after every step of 0.1 s (closed boxes). Planner: step 0.1 s and a control held 1 to 10 steps as
in Kino-PAX; SST radii and the tie section of the fixture of `tie bound`."""

# The two goals of each obstacle set: Kino-PAX's own, and the full-state ball.
KINOPAX_GOALS = {
    "": ("Kino-PAX's goal, as its benchmark has it: the position\nwithin 0.05 of (0.8, 0.95, 0.9), "
         "velocity free (goal indices [0, 1, 2]).", "with Kino-PAX's position goal"),
    "_rest": ("Kino-PAX's goal is the position within 0.05 of\n(0.8, 0.95, 0.9), velocity free; this "
              "is the \"arrive at rest\" variant: the full-state ball of\nradius 0.05 about "
              "(0.8, 0.95, 0.9, 0, 0, 0).", "arriving at rest"),
}


def kinopax_problems(source, name_set):
    """[(name, text)] for both goals of one obstacle set, or ([], why) when it cannot be posed."""
    csv_path = source / "kinopax" / name_set / "obstacles.csv"
    rows = read_kinopax_boxes(csv_path)
    fixes, boxes = [], []
    for k, values in enumerate(rows, 1):
        lo, hi = fix_kinopax_box(values, k, fixes)
        boxes.append((lo, hi))
    start_in = [k for k, (lo, hi) in enumerate(boxes, 1) if inside(KINOPAX_START, lo, hi)]
    goal_in = [k for k, (lo, hi) in enumerate(boxes, 1) if inside(KINOPAX_GOAL, lo, hi)]
    if start_in or goal_in:
        why = []
        if start_in:
            why.append(f"the start lies in the box of row {', '.join(map(str, start_in))}")
        if goal_in:
            why.append(f"the goal position lies in the box of row {', '.join(map(str, goal_in))}")
        return [], "; ".join(why)
    lower = [0, 0, 0] + [-KINOPAX_VEL] * 3
    upper = [1, 1, 1] + [KINOPAX_VEL] * 3
    state_boxes = [(lo + [-KINOPAX_VEL] * 3, hi + [KINOPAX_VEL] * 3) for lo, hi in boxes]
    made = []
    for suffix, (goal_text, goal_words) in KINOPAX_GOALS.items():
        name = f"kinopax_{name_set}{suffix}"
        notes = KINOPAX_TRANSLATION.format(goal=goal_text)
        if fixes:
            notes += ("\n\nBoxes that are not proper boxes in the CSV (a reversed interval is read "
                      "as its swap,\nan interval without thickness is thickened to 0.03 = 0.3 m/s "
                      "x 0.1 s, centred):\n" + "\n".join("  " + f for f in fixes))
        header = file_header(
            f"{name}: the Kino-PAX benchmark '{name_set}', {goal_words} (docs/benchmarks.md).",
            f"Source: Kino-PAX, {KINOPAX_REPO}\n"
            f"  include/config/obstacles/{name_set}/obstacles.csv ({len(rows)} boxes)\n"
            "  the model, start and goal: include/config/config.h, examples/gpu/benchMain.cu",
            notes, source / "kinopax" / "LICENSE")
        position_goal = suffix == ""
        goal = list(KINOPAX_GOAL) + ([] if position_goal else [0, 0, 0])
        text = problem_text(
            header, name, f"Kino-PAX {name_set}: 6-D double integrator among {len(boxes)} boxes, "
            f"{goal_words}", 3, 2, KINOPAX_ACC, lower, upper, list(KINOPAX_START) + [0, 0, 0],
            goal, KINOPAX_GOAL_RADIUS, state_boxes, planner_section(KINOPAX_STEP, KINOPAX_HOLD),
            goal_indices=[0, 1, 2] if position_goal else None)
        made.append((name, text))
    return made, None


# ---------------------------------------------------------------------------------------------
# Dynobench

def dynobench_model(source, robot_type):
    path = source / "dynobench" / "models" / f"{robot_type}.yaml"
    given = yaml.safe_load(path.read_text()) or {}
    dynamics = given.get("dynamics")
    if dynamics not in DYNOBENCH_DEFAULTS:
        raise ValueError(f"{path}: dynamics {dynamics!r} is not an integrator this script knows")
    params = dict(DYNOBENCH_DEFAULTS[dynamics])
    params.update({k: v for k, v in given.items() if k != "dynamics"})
    return dynamics, params, path


def dynobench_problem(source, env_path):
    rel = env_path.relative_to(source / "dynobench")
    env = yaml.safe_load(env_path.read_text())
    robots = env.get("robots") if isinstance(env, dict) else None
    if not robots:
        return None, "no robots (a constraint file of a multi-robot solution, not a problem)"
    if len(robots) != 1:
        return None, f"{len(robots)} robots: a multi-robot problem"
    robot = robots[0]
    dynamics, p, model_path = dynobench_model(source, robot["type"])
    dims = int(dynamics[-2])            # integrator<order>_<dims>d
    order = int(dynamics[len("integrator")])
    e_min, e_max = env["environment"]["min"], env["environment"]["max"]
    start, goal = robot["start"], robot["goal"]
    u_max = p["max_vel"] if order == 1 else p["max_acc"]
    lower, upper = list(e_min), list(e_max)
    if order == 2:
        lower += [-p["max_vel"]] * dims
        upper += [p["max_vel"]] * dims
    if p.get("shape") not in ("sphere", "box"):
        raise ValueError(f"{model_path}: shape {p.get('shape')!r} is neither a sphere nor a box")
    if p["shape"] == "sphere":
        half = [p["radius"]] * dims
        body = f"a sphere of radius {num(p['radius'])}"
        inflation = (f"each box is inflated by the radius {num(p['radius'])} on every side (tie "
                     "has no round body: the\ninflated box holds the sphere's Minkowski sum "
                     "with the box, so it is conservative at\nthe corners; sums rounded to 9 "
                     "decimals)")
    else:
        size = list(p["size"]) + [1.0] * (dims - 2)   # fcl::Boxd(size0, size1, 1)
        half = [s / 2 for s in size[:dims]]
        body = "an axis-aligned box of " + " x ".join(num(s) for s in size[:dims])
        inflation = ("each box is grown by half the body on every side (exact for a box body; "
                     "sums rounded to 9 decimals)")
    boxes = []
    for ob in env["environment"].get("obstacles") or []:
        if ob.get("type") != "box":
            raise ValueError(f"{env_path}: obstacle type {ob.get('type')!r} is not a box")
        # 9 decimals: no rounding noise of the sums in the file
        lo = [round(c - s / 2 - h, 9) for c, s, h in zip(ob["center"], ob["size"], half)]
        hi = [round(c + s / 2 + h, 9) for c, s, h in zip(ob["center"], ob["size"], half)]
        boxes.append((lo + lower[dims:], hi + upper[dims:]))
    for what, point in (("start", start), ("goal", goal)):
        hit = [k for k, (lo, hi) in enumerate(boxes, 1) if inside(point, lo, hi)]
        if hit:
            return None, f"the {what} lies in the inflated obstacle {hit[0]}"
    stem = str(rel.with_suffix("")).split("/")
    variant = stem[-1].split("_")[0]  # empty, park, swap1
    name = f"dynobench_{dynamics}_{variant}"
    state = "x, y" if dims == 2 else "x, y, z"
    vel = "vx, vy" if dims == 2 else "vx, vy, vz"
    if order == 1:
        model = (f"x = [{state}], u = [{vel}] in [-{num(u_max)}, {num(u_max)}]^{dims} "
                 "(max_vel)")
    else:
        model = (f"x = [{state}, {vel}], u in [-{num(u_max)}, {num(u_max)}]^{dims} (max_acc), "
                 f"velocities in\n[-{num(p['max_vel'])}, {num(p['max_vel'])}]^{dims} (max_vel)")
    notes = (f"Translation (docs/benchmarks.md): Dynobench's {dynamics}, {model};\npositions in "
             f"the environment's bounds [min, max]; the body is {body},\n"
             + (f"and {inflation}.\n" if boxes else "irrelevant here (no obstacles).\n")
             + f"Start and goal as given; the goal is the full-state ball of radius "
             f"{num(DYNOBENCH_GOAL_RADIUS)} about the\ngiven goal (5 times the goal tolerance "
             "0.01 of Dynobench's trajectory checks). Planner: step\n"
             f"{num(p['dt'])} s (the model's dt); a control held 1 to 20 steps, SST radii and "
             "the tie section of the\nfixture of `tie bound`.")
    header = file_header(
        f"{name}: the Dynobench problem {rel} (docs/benchmarks.md).",
        f"Source: Dynobench, {DYNOBENCH_REPO}\n  {rel}\n"
        f"  {model_path.relative_to(source / 'dynobench')}, with the defaults of "
        f"include/dynobench/{dynamics}.hpp",
        notes, source / "dynobench" / "LICENSE")
    desc = (f"Dynobench {rel.with_suffix('')}: {'single' if order == 1 else 'double'} "
            f"integrator in {dims}-D" + (f" among {len(boxes)} boxes" if boxes else ", no obstacles"))
    text = problem_text(header, name, desc, dims, order, u_max, lower, upper, start, goal,
                        DYNOBENCH_GOAL_RADIUS, boxes, planner_section(p["dt"], 20))
    return (name, text), None


# ---------------------------------------------------------------------------------------------

def generate(source):
    """(files, skipped): {file name: text} and [(source file, reason)]."""
    files, skipped = {}, []
    for set_dir in sorted((source / "kinopax").iterdir()):
        if not (set_dir / "obstacles.csv").is_file():
            continue
        made, why = kinopax_problems(source, set_dir.name)
        for name, text in made:
            files[name + ".yaml"] = text
        if not made:
            skipped.append((f"kinopax/{set_dir.name}/obstacles.csv", why))
    for env_path in sorted((source / "dynobench" / "envs").rglob("*.yaml")):
        made, why = dynobench_problem(source, env_path)
        if made:
            if made[0] + ".yaml" in files:
                raise ValueError(f"{env_path}: a second problem named {made[0]}")
            files[made[0] + ".yaml"] = made[1]
        else:
            skipped.append((str(env_path.relative_to(source)), why))
    return files, skipped


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--source", type=pathlib.Path, default=DEFAULT_SOURCE,
                    help="the published benchmark data (default: ../shared/benchmarks)")
    ap.add_argument("--out", type=pathlib.Path, default=DEFAULT_OUT,
                    help="where the problem files go (default: problems/benchmarks)")
    args = ap.parse_args()
    if not (args.source / "kinopax").is_dir() or not (args.source / "dynobench").is_dir():
        print(f"import_benchmarks: {args.source} holds no kinopax/ and dynobench/ folders",
              file=sys.stderr)
        return 2
    files, skipped = generate(args.source)
    args.out.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        (args.out / name).write_text(text)
        print(f"wrote {args.out / name}")
    for path, why in skipped:
        print(f"skipped {path}: {why}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
