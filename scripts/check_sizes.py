#!/usr/bin/env python3
"""Source files and functions that have outgrown one purpose (docs/architecture.md).

    scripts/check_sizes.py [ROOT]     (ROOT: the repository, default .)

Reads every *.h and *.cpp of sim/, render/, app/ and tests/ and prints the files over 700 lines
and the functions over 150 lines: a function is a body whose "{" follows a parameter list at
namespace or class level (lambdas and local classes count with the function they are in). A
function whose body is one `return {...};` is a data table (a test's table of cases) and is not
counted. Comments and string literals are blanked before the braces are matched. Exits 1 when a
file or a function is over its limit.
"""
import os
import re
import sys

MAX_FILE_LINES = 700
MAX_FUNCTION_LINES = 150
root = sys.argv[1] if len(sys.argv) > 1 else "."


def blank(src):
    """The source with comments, string and character literals replaced by spaces (lines kept)."""
    out, i, n = [], 0, len(src)
    while i < n:
        if src.startswith("//", i):
            j = src.find("\n", i)
            j = n if j < 0 else j
        elif src.startswith("/*", i):
            j = src.find("*/", i) + 2
        elif src.startswith('R"', i) and (i == 0 or not (src[i - 1].isalnum() or src[i - 1] == "_")):
            m = re.match(r'R"([^(\s]*)\(', src[i:])
            j = src.find(")" + m.group(1) + '"', i) + len(m.group(1)) + 2 if m else i + 1
        elif src[i] in "\"'" and not (src[i] == "'" and i > 0 and src[i - 1].isalnum()):
            j = i + 1
            while j < n and src[j] != src[i] and src[j] != "\n":
                j += 2 if src[j] == "\\" else 1
            j += 1
        else:
            out.append(src[i])
            i += 1
            continue
        out.append(re.sub(r"[^\n]", " ", src[i:j]))
        i = j
    return "".join(out)


HEADER = re.compile(r"\)\s*(const|noexcept|override|final|mutable|->\s*[\w:<>&*, ]+|\s)*$")
CONTROL = re.compile(r"\b(if|for|while|switch|catch)\s*\([^;{}]*\)\s*$")


def functions(text):
    """(first line, lines, is a data table) of each outermost function body."""
    stack = []
    for m in re.finditer(r"[{}]", text):
        if m.group() == "{":
            before = text[max(0, m.start() - 300) : m.start()].rstrip()
            stack.append((m.start(), bool(HEADER.search(before)) and not CONTROL.search(before)))
            continue
        if not stack:
            continue
        start, is_function = stack.pop()
        if is_function and not any(f for _, f in stack):
            body = text[start + 1 : m.start()].strip()
            table = body.startswith("return {") and body.endswith("};") and body.count(";") <= 2 + body.count("\\;")
            first, last = text.count("\n", 0, start) + 1, text.count("\n", 0, m.start()) + 1
            yield first, last - first + 1, table


problems = []
for tree in ("sim", "render", "app", "tests"):
    for folder, _, files in os.walk(os.path.join(root, tree)):
        for name in sorted(files):
            if not name.endswith((".h", ".cpp")):
                continue
            path = os.path.join(folder, name)
            rel = os.path.relpath(path, root)
            with open(path, encoding="utf-8") as f:
                src = f.read()
            lines = src.count("\n")
            if lines > MAX_FILE_LINES:
                problems.append(f"{rel}: {lines} lines (at most {MAX_FILE_LINES}: split it by purpose)")
            for first, length, table in functions(blank(src)):
                if length > MAX_FUNCTION_LINES and not table:
                    problems.append(
                        f"{rel}:{first}: a function of {length} lines (at most {MAX_FUNCTION_LINES}: "
                        "name its stages as functions)")

for p in problems:
    print(p)
print(f"check_sizes: {len(problems)} over the limits (files {MAX_FILE_LINES} lines, functions "
      f"{MAX_FUNCTION_LINES})")
sys.exit(1 if problems else 0)
