#!/usr/bin/env python3
"""Writes docs/parameters.md: every validated parameter, read from the validation calls in include/
and examples/ (check::positive/non_negative/finite/in_range and input_error("field", value,
"allowed")). Run after changing a validation: python3 scripts/list-parameters.py"""
import pathlib
import re

root = pathlib.Path(__file__).resolve().parent.parent
rules = {"positive": "finite and > 0", "non_negative": "finite and >= 0", "finite": "a finite number"}
call = re.compile(r'check::(positive|non_negative|finite|in_range)\(\s*"([^"]+)"(.*?)\);', re.S)
error = re.compile(r'input_error\(\s*"([^"]+)"\s*,(.*?)\);', re.S)
literal = re.compile(r'"((?:[^"\\]|\\.)*)"')
# examples: an option read as a whole number in a range, and the shared readers of examples/common/cli.hpp
whole = re.compile(r'"(--[\w-]+)"\)[^;]*?args\.whole\([^;"]*"([^"]+)"\)', re.S)
reader = re.compile(r'(\w+)\(\)\s*\{[^}]*?whole\([^;"]*"([^"]+)"\)', re.S)
readers = {"--" + name.replace("_", "-"): rule for name, rule in reader.findall((root / "examples/common/cli.hpp").read_text())}
uses = re.compile(r'args\.(\w+)\(\)')


def entries(path):
    text = path.read_text()
    out = []
    for m in call.finditer(text):
        kind, field, rest = m.groups()
        rule = rules.get(kind) or (literal.findall(rest)[-1] if literal.findall(rest) else "in range")
        out.append((field, rule))
    for m in error.finditer(text):
        field, rest = m.groups()
        args = rest.split(",", 1)
        allowed = literal.findall(args[1]) if len(args) > 1 else []
        if allowed:
            # a message built from pieces: the computed parts shown as "..."
            joiner = "..." if re.search(r'"\s*\+|\+\s*"', args[1]) else ""
            rule = re.sub(r"\s+", " ", joiner.join(allowed))
        elif "str()" in args[-1]:
            rule = "<= the stable limit, computed at set-up (the message gives it)"
        else:
            rule = re.sub(r"\s+", " ", args[-1]).strip()
        out.append((field, rule))
    out += whole.findall(text)
    if path.name == "cli.hpp":
        out += list(readers.items())
    else:
        out += [("--" + name.replace("_", "-"), readers["--" + name.replace("_", "-")]) for name in uses.findall(text)
                if "--" + name.replace("_", "-") in readers]
    seen, unique = set(), []
    for e in out:
        if e not in seen:
            seen.add(e)
            unique.append(e)
    return unique


lines = ["# Parameters and their allowed ranges", "",
         "Every parameter below is checked before the first step; a value outside its range raises",
         "`pipedem::input_error` with the message `<field> = <value> is invalid; allowed: <range>`.",
         "NaN fails every check. Units are SI (the field name or its doc says which). Generated from the",
         "validation calls by `python3 scripts/list-parameters.py`; the header or example named above each",
         "table is where the check lives (and where the parameter is documented).", "",
         "Every example also reads its options from a parameter file, `--parameters FILE`, one `name value`",
         "pair per line with the option's name without its leading `--` (`#` starts a comment; a name given",
         "twice is refused; include/pipedem/io/parameter_file.hpp). Each line counts as `--name value` at",
         "the place of `--parameters`, so options after it override the file. The file's own errors name",
         "the file and the line.", ""]
for section, pattern in (("Library", "include/pipedem/**/*.hpp"), ("Examples (command-line options and parameter files)", "examples/**/*.cpp"),
                         ("Examples, shared", "examples/common/*.hpp")):
    lines += [f"## {section}", ""]
    for path in sorted(root.glob(pattern)):
        found = entries(path)
        if not found:
            continue
        lines += [f"### {path.relative_to(root)}", "", "| field | allowed |", "|---|---|"]
        for field, rule in found:
            label = "the option's name" if field == "option" else f"`{field}`"
            lines.append(f"| {label} | {rule.replace('|', '/')} |")
        lines.append("")
(root / "docs" / "parameters.md").write_text("\n".join(lines))
print(f"wrote docs/parameters.md")
