#!/usr/bin/python3
"""The layers of docs/architecture.md, checked (CTest `layers`).

    check_layers.py            exit 1 and list every include that crosses a layer the wrong way

A file's folder says what it may include of ours (the `tie/<layer>/` headers) and which external
headers its public headers may pull in:

    engine/            nothing of ours
    kernels/           engine
    planners/          engine; kernels in sources only (src/), never in public headers
    adapters/ompl/     engine, planners
    everything else    anything (tools/, bench/, tests/, examples/, python/, fuzz/)

and no public header of engine/ or planners/ includes oneTBB (targets link it privately; the
kernels take a tbb::task_arena, so kernels' public headers may), and no public header at all
includes COIN-OR CLP (the engine links it privately, behind ZohSteering's implementation).
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^">]+)[">]')
# folder -> (layers its sources may include, layers its public headers may include)
RULES = {
    "engine": ({"engine"}, {"engine"}),
    "kernels": ({"engine", "kernels"}, {"engine", "kernels"}),
    "planners": ({"engine", "kernels", "planners"}, {"engine", "planners"}),
    "adapters/ompl": ({"engine", "planners", "ompl"}, {"engine", "planners", "ompl"}),
}
NO_TBB_IN_PUBLIC = {"engine", "planners"}
# COIN-OR headers: Clp*.hpp, Coin*.hpp (Debian puts them in include/coin, on the include path).
CLP_HEADER = re.compile(r"^(coin/)?(Clp|Coin|Osi)")


def main():
    errors, files = [], 0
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
    for e in errors:
        print(e, file=sys.stderr)
    if not errors:
        print(f"check_layers: {files} files, every include within its layer")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
