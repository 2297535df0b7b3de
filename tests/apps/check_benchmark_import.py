#!/usr/bin/python3
"""The shipped benchmark problems (problems/benchmarks/) and their importer.

    check_benchmark_import.py reproduce --source DIR   the importer, run into a temporary folder
        on the published data in DIR, writes exactly the shipped files, byte for byte, and no
        others; exit 77 (CTest's SKIP_RETURN_CODE) when DIR does not hold the data (a clone
        without ../shared/benchmarks)
    check_benchmark_import.py files --tie TIE          every shipped file carries its provenance
        and the full MIT licence of its source, and `tie bound` reads it (exit 0, a finite
        lower bound no greater than the upper one)
"""
import argparse
import json
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
SHIPPED = ROOT / "problems" / "benchmarks"
IMPORTER = ROOT / "scripts" / "import_benchmarks.py"
SKIP = 77
# The MIT licence's fixed text, as each file must quote it (after its copyright line).
MIT_LINES = [
    "Permission is hereby granted, free of charge, to any person obtaining a copy",
    "The above copyright notice and this permission notice shall be included in all",
    'THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR',
    "SOFTWARE.",
]
SOURCES = {"kinopax_": ("Source: Kino-PAX, https://github.com/aria-systems-group/Kino-PAX",
                        "Copyright (c) 2024 ARIA Systems Group"),
           "dynobench_": ("Source: Dynobench, https://github.com/quimortiz/dynobench",
                          "Copyright (c) 2023 Joaquim Ortiz de Haro and Wolfgang Honig.")}


def shipped_files():
    return sorted(SHIPPED.glob("*.yaml"))


def reproduce(source):
    if not (source / "kinopax").is_dir() or not (source / "dynobench").is_dir():
        print(f"SKIP: {source} does not hold the published benchmark data (kinopax/, "
              "dynobench/); pass --source or configure with -DTIE_BENCHMARK_SOURCE=DIR")
        return SKIP
    errors = []
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp) / "benchmarks"
        run = subprocess.run([sys.executable, str(IMPORTER), "--source", str(source),
                              "--out", str(out)], capture_output=True, text=True)
        if run.returncode != 0:
            print(run.stdout + run.stderr)
            print(f"FAIL: the importer exited with {run.returncode}")
            return 1
        made = {p.name: p.read_bytes() for p in sorted(out.glob("*.yaml"))}
        have = {p.name: p.read_bytes() for p in shipped_files()}
        for name in sorted(set(made) - set(have)):
            errors.append(f"{name}: written by the importer but not shipped")
        for name in sorted(set(have) - set(made)):
            errors.append(f"{name}: shipped but not written by the importer")
        for name in sorted(set(made) & set(have)):
            if made[name] != have[name]:
                a, b = have[name].decode().splitlines(), made[name].decode().splitlines()
                line = next((i for i, (x, y) in enumerate(zip(a, b), 1) if x != y),
                            min(len(a), len(b)) + 1)
                errors.append(f"{name}: differs from the importer's output from line {line}")
    for e in errors:
        print("FAIL: " + e)
    if not errors:
        print(f"ok: the importer reproduces the {len(made)} shipped files byte for byte")
    return 1 if errors else 0


def check_files(tie):
    errors = []
    files = shipped_files()
    if not files:
        errors.append(f"{SHIPPED}: no problem files")
    for path in files:
        text = path.read_text()
        lines = text.splitlines()
        if len(lines) >= 600:
            errors.append(f"{path.name}: {len(lines)} lines (keep files under 600)")
        prefix = next((p for p in SOURCES if path.name.startswith(p)), None)
        if prefix is None:
            errors.append(f"{path.name}: not named after a known source (kinopax_, dynobench_)")
            continue
        source_line, copyright_line = SOURCES[prefix]
        comments = [line[1:].strip() for line in lines if line.startswith("#")]
        for needed in [source_line, "MIT License", copyright_line] + MIT_LINES:
            if not any(needed in c for c in comments):
                errors.append(f"{path.name}: the opening comment lacks '{needed}'")
        run = subprocess.run([tie, "bound", str(path)], capture_output=True, text=True)
        if run.returncode != 0:
            errors.append(f"{path.name}: tie bound exited with {run.returncode}: {run.stderr}")
            continue
        bound = json.loads(run.stdout)
        if not (0 < bound["lower"] <= bound["upper"] < float("inf")):
            errors.append(f"{path.name}: tie bound gave lower {bound['lower']}, "
                          f"upper {bound['upper']}")
    for e in errors:
        print("FAIL: " + e)
    if not errors:
        print(f"ok: {len(files)} benchmark files carry their licence and pass tie bound")
    return 1 if errors else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("check", choices=["reproduce", "files"])
    ap.add_argument("--source", type=pathlib.Path, default=ROOT.parent / "shared" / "benchmarks")
    ap.add_argument("--tie", help="the tie executable (for 'files')")
    args = ap.parse_args()
    if args.check == "reproduce":
        return reproduce(args.source)
    if not args.tie:
        ap.error("'files' needs --tie")
    return check_files(args.tie)


if __name__ == "__main__":
    sys.exit(main())
