#!/usr/bin/python3
"""The layers of docs/architecture.md, checked (CTest `layers`).

    check_layers.py            exit 1 and list every include or import that crosses a layer the
                               wrong way

A C++ file's folder says what it may include of ours (the `tie/<layer>/` headers, and the private
headers of other folders) and which external headers its public headers may pull in:

    engine/            nothing of ours
    kernels/           engine
    planners/          engine; kernels in sources only (src/), never in public headers
    adapters/ompl/     engine, planners
    frontend/          engine, planners (the documents and run assembly every front end shares)
    study/             frontend and below (kernels and the OMPL adapter in sources only)
    apps/, python/     anything of the libraries above; never each other
    bench/, tests/, examples/, fuzz/   anything

No public header of engine/ or planners/ includes oneTBB (targets link it privately; the kernels
take a tbb::task_arena, so kernels' public headers may), no public header includes COIN-OR CLP,
and no file includes a private header of
another folder (`../` out of its own folder) except tests and benchmarks of that folder's layer.

Python files: the package (python/tie/) imports nothing of the repository's scripts; tools/ (CI
jobs and repository checks) imports neither the package nor the scripts, so that a check runs
before anything is built; scripts/ (plots, reports, studies) may import the package.
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^">]+)[">]')
IMPORT = re.compile(r"^\s*(?:import|from)\s+([A-Za-z_][\w.]*)")
# folder -> (layers its sources may include, layers its public headers may include)
RULES = {
    "engine": ({"engine"}, {"engine"}),
    "kernels": ({"engine", "kernels"}, {"engine", "kernels"}),
    "planners": ({"engine", "kernels", "planners"}, {"engine", "planners"}),
    "adapters/ompl": ({"engine", "planners", "ompl"}, {"engine", "planners", "ompl"}),
    "frontend": ({"engine", "planners", "frontend"}, {"engine", "planners", "frontend"}),
    "study": (
        {"engine", "kernels", "planners", "ompl", "frontend", "study"},
        {"engine", "planners", "frontend", "study"},
    ),
    "apps": ({"engine", "kernels", "planners", "ompl", "frontend", "study"}, set()),
    "python/src": ({"engine", "kernels", "planners", "ompl", "frontend", "study"}, set()),
}
NO_TBB_IN_PUBLIC = {"engine", "planners"}
# COIN-OR headers: Clp*.hpp, Coin*.hpp (Debian puts them in include/coin, on the include path):
# no public header includes them (the engine links CLP privately, behind ZohSteering).
CLP_HEADER = re.compile(r"^(coin/)?(Clp|Coin|Osi)")
# Python: folder -> the repository's own modules it must not import.
SCRIPT_NAMES = {p.stem for p in (ROOT / "scripts").glob("*.py")}
PYTHON_RULES = {
    "python/tie": SCRIPT_NAMES,
    "tools": SCRIPT_NAMES | {"tie"},
}


def check_cpp(errors):
    files = 0
    for folder, (sources, public) in RULES.items():
        for path in sorted((ROOT / folder).rglob("*")):
            if path.suffix not in (".hpp", ".cpp", ".h"):
                continue
            files += 1
            is_public = "include" in path.relative_to(ROOT / folder).parts
            allowed = public if is_public else sources
            for number, line in enumerate(path.read_text().splitlines(), 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                target = m.group(1)
                where = f"{path.relative_to(ROOT)}:{number}"
                if target.startswith("tie/"):
                    layer = target.split("/")[1]
                    if layer not in allowed:
                        kind = "public header" if is_public else "source"
                        errors.append(f"{where}: a {folder} {kind} includes {target}")
                elif target.startswith(("tbb/", "oneapi/")) and is_public and folder in NO_TBB_IN_PUBLIC:
                    errors.append(f"{where}: a public {folder} header includes oneTBB ({target})")
                elif CLP_HEADER.match(target) and is_public:
                    errors.append(f"{where}: a public {folder} header includes CLP ({target})")
                elif '"' in line and target.startswith("../"):
                    resolved = (path.parent / target).resolve()
                    if ROOT / folder not in resolved.parents:
                        errors.append(f"{where}: includes another folder's private header {target}")
    return files


def check_python(errors):
    files = 0
    for folder, forbidden in PYTHON_RULES.items():
        for path in sorted((ROOT / folder).rglob("*.py")):
            files += 1
            for number, line in enumerate(path.read_text().splitlines(), 1):
                m = IMPORT.match(line)
                if m and m.group(1).split(".")[0] in forbidden:
                    errors.append(f"{path.relative_to(ROOT)}:{number}: {folder} imports {m.group(1)}")
    return files


def main():
    errors = []
    cpp = check_cpp(errors)
    py = check_python(errors)
    for e in errors:
        print(e, file=sys.stderr)
    if not errors:
        print(f"check_layers: {cpp} C++ and {py} Python files, every include and import within its layer")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
