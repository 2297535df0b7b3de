#!/usr/bin/python3
"""CTest example_ompl_quadrotor: run examples/ompl_quadrotor short, convert its benchmark log with
OMPL's ompl_benchmark_statistics and check the database: every planner (TimeInformedSST with
uniform and tie exploration, OMPL's SST) has all its runs, TimeInformedSST's declared parameters
are in its configuration, and its progress properties were sampled.

    ompl_quadrotor_check.py EXAMPLE WORKDIR [--plan-time S] [--time S] [--runs N]
"""
import argparse
import pathlib
import sqlite3
import subprocess
import sys

# Debian ompl-demos ships the converter for the system Python.
STATISTICS = ["/usr/bin/python3", "/usr/bin/ompl_benchmark_statistics"]
PARAMETERS = ["selection_radius", "pruning_radius", "goal_bias", "strategy", "n_s", "delta",
              "directions", "batch", "threads"]
PLANNERS = {"control_TimeInformedSST_uniform": "uniform", "control_TimeInformedSST_tie": "tie",
            "control_SST": None}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("example")
    parser.add_argument("workdir")
    parser.add_argument("--plan-time", default="3")
    parser.add_argument("--time", default="1")
    parser.add_argument("--runs", type=int, default=2)
    args = parser.parse_args()
    work = pathlib.Path(args.workdir)
    work.mkdir(parents=True, exist_ok=True)
    log, db = work / "ompl_quadrotor.log", work / "ompl_quadrotor.db"
    for stale in (log, db):
        stale.unlink(missing_ok=True)

    example = str(pathlib.Path(args.example).resolve())
    subprocess.run([example, "--plan-time", args.plan_time, "--time", args.time,
                    "--runs", str(args.runs), "--log", str(log), "--seed", "1"],
                   check=True, cwd=work)
    subprocess.run(STATISTICS + [str(log), "-d", str(db)], check=True, cwd=work,
                   stdout=subprocess.DEVNULL)

    problems = []
    with sqlite3.connect(db) as conn:
        rows = conn.execute("""SELECT plannerConfigs.name, plannerConfigs.settings, COUNT(runs.id)
                               FROM plannerConfigs JOIN runs ON runs.plannerid = plannerConfigs.id
                               GROUP BY plannerConfigs.id""").fetchall()
        found = {name: (settings, count) for name, settings, count in rows}
        for name, strategy in PLANNERS.items():
            if name not in found:
                problems.append(f"no runs of {name} (found {sorted(found)})")
                continue
            settings, count = found[name]
            if count != args.runs:
                problems.append(f"{name}: {count} runs, expected {args.runs}")
            if strategy is None:
                continue
            for param in PARAMETERS:
                if f"{param} = " not in settings:
                    problems.append(f"{name}: parameter {param} missing from its settings")
            if f"strategy = {strategy}" not in settings:
                problems.append(f"{name}: settings do not say strategy = {strategy}")
            progress = conn.execute("""SELECT COUNT(*), COUNT(progress.vertices),
                                              COUNT(progress.fallback_ratio)
                                       FROM progress JOIN runs ON progress.runid = runs.id
                                       JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id
                                       WHERE plannerConfigs.name = ?""", (name,)).fetchone()
            if progress[0] == 0 or progress[1] != progress[0] or progress[2] != progress[0]:
                problems.append(f"{name}: progress properties not sampled ({progress})")
        solved = conn.execute("""SELECT plannerConfigs.name, SUM(runs.solved)
                                 FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id
                                 GROUP BY plannerConfigs.id""").fetchall()
        for name, count in solved:
            print(f"{name}: {count} of {args.runs} runs solved")
    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
