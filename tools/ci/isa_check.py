#!/usr/bin/python3
"""The kernels' vector ISAs stay apart, in the sources and in the linked binaries.

Usage: /usr/bin/python3 tools/ci/isa_check.py [BINARY...]

One binary carries the hot loops compiled for AVX-512, AVX2 and the baseline (kernels/src/
isa_begin.hpp). That is only safe if no code compiled for a wider ISA can be reached from the
baseline code under a shared name: the linker keeps one copy of each inline function and
template instantiation, from whichever object file it likes. The rule that makes it so, and what
this script checks:

* sources: a file compiled per ISA (it includes isa_begin.hpp) includes isa_prelude.hpp first
  and then only headers of the ISA region (those that refuse to be included outside it) and
  isa_end.hpp last; a header of the region includes only headers of the region. So every
  standard, oneTBB or public header is included before the region opens and keeps the baseline.
* binaries (the functions of `objdump -d`): a function holding a VEX or EVEX instruction is in an
  avx2 or avx512 namespace of ours; one in an avx2 namespace holds no EVEX instruction (zmm,
  mask or upper-16 registers); one in a baseline namespace holds neither.

Exit status 0 iff everything holds; the offending files or functions are listed otherwise.
"""
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
SOURCE_DIRS = [ROOT / "kernels" / "src", ROOT / "bench" / "support" / "src"]
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)
REGION_GUARD = "belongs to the ISA region"

# objdump's AT&T syntax: VEX / EVEX instructions are the v-prefixed mnemonics (vaddpd, vmovsd, ...);
# EVEX alone reaches zmm, the mask registers and xmm16-31 / ymm16-31.
VEX = re.compile(r"\tv[a-z]|%[yz]mm|%k[0-7]")
EVEX = re.compile(r"%zmm|%k[0-7]|%[xy]mm(1[6-9]|2[0-9]|3[01])\b|\{1to")
LABEL = re.compile(r"^[0-9a-f]+ <(.*)>:$")


def check_sources():
    errors = []
    files = [p for d in SOURCE_DIRS for p in sorted(d.glob("*.[ch]pp"))]
    text = {p.name: p.read_text() for p in files}
    region = {name for name, t in text.items() if REGION_GUARD in t}
    for p in files:
        t = text[p.name]
        includes = INCLUDE.findall(t)
        names = [name for _, name in includes]
        if p.name in region:
            bad = [n for kind, n in includes if kind == "<" or n not in region]
            if bad:
                errors.append(f"{p.name}: a header of the ISA region includes {', '.join(bad)} "
                              "(include it in isa_prelude.hpp instead)")
        elif "isa_begin.hpp" in names:
            begin = names.index("isa_begin.hpp")
            if names[:begin] != ["isa_prelude.hpp"]:
                errors.append(f"{p.name}: includes {', '.join(names[:begin]) or 'nothing'} before "
                              "isa_begin.hpp (only isa_prelude.hpp may come first)")
            after = names[begin + 1:]
            if not after or after[-1] != "isa_end.hpp":
                errors.append(f"{p.name}: isa_end.hpp is not its last include")
            bad = [kind + n for kind, n in includes[begin + 1:-1] if kind == "<" or n not in region]
            if bad:
                errors.append(f"{p.name}: includes {', '.join(bad)} inside the ISA region")
        elif p.name == "isa_prelude.hpp":
            bad = [n for n in names if n in region]
            if bad:
                errors.append(f"isa_prelude.hpp includes headers of the ISA region: {', '.join(bad)}")
    return errors, len(files)


def check_binary(path):
    errors = []
    out = subprocess.run(["objdump", "-d", "--no-show-raw-insn", "-C", path], check=True,
                         capture_output=True, text=True).stdout
    counts = {}  # function -> (vex, evex)
    name = None
    for line in out.splitlines():
        m = LABEL.match(line)
        if m:
            name = m.group(1)
            continue
        if name is None or "\t" not in line:
            continue
        vex, evex = bool(VEX.search(line)), bool(EVEX.search(line))
        if vex or evex:
            v, e = counts.get(name, (0, 0))
            counts[name] = (v + vex, e + evex)
    per_isa = {"avx512": 0, "avx2": 0}
    for fn, (vex, evex) in sorted(counts.items()):
        if "::avx512::" in fn:
            per_isa["avx512"] += 1
        elif "::avx2::" in fn:
            per_isa["avx2"] += 1
            if evex:
                errors.append(f"{path}: {fn}: {evex} EVEX instructions in an AVX2 function")
        else:
            errors.append(f"{path}: {fn}: {vex} VEX / EVEX instructions outside the avx2 and avx512 "
                          "namespaces")
    return errors, per_isa


def main(argv):
    errors, files = check_sources()
    print(f"isa_check: {files} kernel sources and headers checked")
    for binary in argv[1:]:
        errs, per_isa = check_binary(binary)
        errors += errs
        print(f"isa_check: {binary}: {per_isa['avx512']} AVX-512 and {per_isa['avx2']} AVX2 "
              "functions, all in their namespaces" if not errs else
              f"isa_check: {binary}: {len(errs)} problems")
    for e in errors:
        print("isa_check: FAIL: " + e, file=sys.stderr)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
