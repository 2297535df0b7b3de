#!/usr/bin/python3
"""docs/cli.md and `tie --help` agree: every option of every subcommand, both ways.

    /usr/bin/python3 tests/apps/check_cli_doc.py build/apps/tie/tie [docs/cli.md]

The subcommands are read from `tie --help` ("Subcommands:"), the long options of each from
`tie CMD --help` ("Options:"; every name of an option with aliases, e.g. `--strategies,--planners`).
-h/--help, accepted by every subcommand, is not required in the doc. In docs/cli.md a subcommand's
section is the `## \\`tie CMD\\`` heading up to the next `## ` heading (`## \\`tie\\`` is the
top-level one, for `tie --help`'s own options); its options are the bullets of its `### Options`
list, each starting with one or more code spans (`* \\`--opt ARG\\`, \\`--alias\\`: ...`), of which
the first word of each span is an option name. Prose elsewhere may mention any option.

Fails (exit 1) with one line per disagreement: an option of a --help missing from the doc, an
option in the doc that the --help does not have, a subcommand without a section, a section (or
an Options list) for no subcommand, an option listed twice.
"""
import pathlib
import re
import subprocess
import sys

HELP_EXEMPT = {"--help"}
OPTION_NAME = re.compile(r"--[A-Za-z0-9][A-Za-z0-9-]*")


def run_help(tie, args):
    result = subprocess.run([tie, *args, "--help"], capture_output=True, text=True, timeout=60)
    if result.returncode != 0:
        sys.exit(f"check_cli_doc: `tie {' '.join(args + ['--help'])}` exited {result.returncode}: "
                 f"{result.stderr.strip()}")
    return result.stdout


def help_blocks(text):
    """Lines of each `Name:` block of a CLI11 help (Options, Subcommands, Positionals)."""
    blocks, current = {}, None
    for line in text.splitlines():
        heading = re.fullmatch(r"([A-Z][A-Za-z ]*):\s*", line)
        if heading:
            current = blocks.setdefault(heading.group(1), [])
        elif current is not None and line.strip():
            current.append(line)
    return blocks


def help_options(text):
    """The long option names of a help text's "Options:" block."""
    names = set()
    for line in help_blocks(text).get("Options", []):
        # An option line starts (two spaces in) with its names, e.g. "  -h,--help" or
        # "  --strategies,--planners S1,...": the first field, split on commas. A continuation
        # line (the description, indented further) starts with a space after the indent.
        if not re.match(r"  \S", line):
            continue
        names.update(n for n in line.split()[0].split(",") if n.startswith("--"))
    return names - HELP_EXEMPT


def help_subcommands(text):
    names = []
    for line in help_blocks(text).get("Subcommands", []):
        if re.match(r"  \S", line):
            names.append(line.split()[0])
    return names


def doc_sections(doc_text):
    """{section name ("" for `tie` itself): (options list, heading line)}; problems as strings."""
    sections, problems = {}, []
    name = None
    in_options = False
    for number, line in enumerate(doc_text.splitlines(), start=1):
        if line.startswith("## "):
            heading = re.fullmatch(r"## `tie(?: ([a-z][a-z0-9-]*))?`\s*", line)
            in_options = False
            if heading:
                name = heading.group(1) or ""
                if name in sections:
                    problems.append(f"docs/cli.md:{number}: a second section for `tie {name}`")
                sections[name] = ([], number)
            else:
                name = None
            continue
        if line.startswith("### "):
            in_options = line.strip() == "### Options"
            if in_options and name is None:
                problems.append(f"docs/cli.md:{number}: an Options list outside a `tie ...` section")
            continue
        if not in_options or name is None:
            continue
        bullet = re.match(r"\* ((?:`[^`]+`(?:, )?)+)", line)
        if not bullet:
            continue
        for span in re.findall(r"`([^`]+)`", bullet.group(1)):
            option = OPTION_NAME.match(span)
            if option:
                sections[name][0].append((option.group(0), number))
    return sections, problems


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit("usage: check_cli_doc.py TIE [docs/cli.md]")
    tie = sys.argv[1]
    doc = pathlib.Path(sys.argv[2]) if len(sys.argv) == 3 else (
        pathlib.Path(__file__).resolve().parents[2] / "docs" / "cli.md")
    top_help = run_help(tie, [])
    subcommands = help_subcommands(top_help)
    if not subcommands:
        sys.exit("check_cli_doc: `tie --help` lists no subcommands")
    sections, problems = doc_sections(doc.read_text(encoding="utf-8"))

    checked = 0
    for sub in [""] + subcommands:
        label = f"tie {sub}".strip()
        helped = help_options(top_help if sub == "" else run_help(tie, [sub]))
        if sub not in sections:
            problems.append(f"{label}: no section `## \\`{label}\\`` in {doc}"
                            f" (its --help has {', '.join(sorted(helped)) or 'no options'})")
            continue
        listed, heading_line = sections[sub]
        seen = set()
        for option, number in listed:
            if option in seen:
                problems.append(f"docs/cli.md:{number}: {label}: {option} listed twice")
            seen.add(option)
            if option not in helped:
                problems.append(f"docs/cli.md:{number}: {label}: {option} is in the doc but not in "
                                f"`{label} --help`")
        for option in sorted(helped - seen):
            problems.append(f"docs/cli.md:{heading_line}: {label}: {option} of `{label} --help` is "
                            f"missing from the section's Options list")
        checked += len(helped)
    for sub, (_, number) in sections.items():
        if sub and sub not in subcommands:
            problems.append(f"docs/cli.md:{number}: section `tie {sub}`: no such subcommand in "
                            f"`tie --help`")

    if problems:
        print(f"check_cli_doc: docs/cli.md and --help disagree ({len(problems)}):")
        for problem in problems:
            print("  " + problem)
        return 1
    print(f"check_cli_doc: {len(subcommands)} subcommands, {checked} options: docs/cli.md "
          f"and --help agree")
    return 0


if __name__ == "__main__":
    sys.exit(main())
