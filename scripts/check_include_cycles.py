#!/usr/bin/env python3
"""Include cycles in sim/ and includes of render/ or app/ from it.

    scripts/check_include_cycles.py [ROOT]     (ROOT: the repository, default .)

Builds the graph of every `#include "sim/..."` in sim/**/*.h and *.cpp, twice: file by file, and
module by module (foo.cpp merged into foo.h where that exists, so that "a.h includes b.h whose
b.cpp includes a.h" counts as the cycle a <-> b; the files of a folder sim/X/ beside sim/X.h are
one module with it). Prints each graph's cycles (depth-first search)
and exits 1 when there is one, or when sim/ includes render/ or app/.
"""
import os
import re
import sys

root = sys.argv[1] if len(sys.argv) > 1 else "."
include = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
files = []
for d, _, names in os.walk(os.path.join(root, "sim")):
    files += [os.path.relpath(os.path.join(d, n), root) for n in names if n.endswith((".h", ".cpp"))]


def node(path, merge):
    if not merge:
        return path
    # A folder sim/X/ beside a header sim/X.h is that module's implementation (sim/case/,
    # sim/analysis/): its files are one module with the header.
    folder = os.path.dirname(path)
    if folder != "sim" and os.path.exists(os.path.join(root, folder + ".h")):
        return folder + ".h"
    header = path[:-4] + ".h"
    if path.endswith(".cpp") and os.path.exists(os.path.join(root, header)):
        return header
    return path


failed = False
upward = set()
for merge in (False, True):
    graph = {}
    for f in files:
        n = node(f, merge)
        graph.setdefault(n, set())
        for line in open(os.path.join(root, f)):
            m = include.match(line)
            if not m:
                continue
            target = m.group(1)
            if target.startswith(("render/", "app/")):
                upward.add((f, target))
            if target.startswith("sim/") and node(target, merge) != n:
                graph[n].add(node(target, merge))
    state, cycles = {}, []

    def visit(u, stack):
        state[u] = 1
        stack.append(u)
        for v in sorted(graph.get(u, ())):
            if state.get(v) == 1:
                cycles.append(stack[stack.index(v):] + [v])
            elif not state.get(v):
                visit(v, stack)
        stack.pop()
        state[u] = 2

    for u in sorted(graph):
        if not state.get(u):
            visit(u, [])
    edges = sum(len(s) for s in graph.values())
    print(f"{'module' if merge else 'file'} graph: {len(graph)} nodes, {edges} edges; cycles: "
          + ("none" if not cycles else "; ".join(" -> ".join(c) for c in cycles)))
    failed = failed or bool(cycles)
print("sim/ includes of render/ or app/: "
      + ("none" if not upward else ", ".join(f"{f} -> {t}" for f, t in sorted(upward))))
sys.exit(1 if failed or upward else 0)
