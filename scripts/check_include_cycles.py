#!/usr/bin/env python3
"""Include cycles and upward includes in sim/, render/ and app/ (docs/architecture.md).

    scripts/check_include_cycles.py [ROOT]     (ROOT: the repository, default .)

Builds the graph of every `#include "sim/...", "render/..." or "app/..."` in the three trees'
*.h and *.cpp three times: file by file; module by module (foo.cpp merged into foo.h where that
exists, so that "a.h includes b.h whose b.cpp includes a.h" counts as the cycle a <-> b; the
files of a folder sim/X/ beside sim/X.h are one module with it); and folder by folder (every
folder below sim/, render/ and app/ one node, each module at a tree's top its own). Prints each
graph's cycles (depth-first search) and the includes that break the layers:
  sim knows nothing of render or app; render nothing of app;
  inside app: cli -> {ui, studies, run}, ui -> run, studies -> run, run -> none of them.
Exits 1 when there is a cycle or such an include.
"""
import os
import re
import sys

root = sys.argv[1] if len(sys.argv) > 1 else "."
include = re.compile(r'^\s*#\s*include\s+"((?:sim|render|app)/[^"]+)"')
trees = ("sim", "render", "app")
files = []
for tree in trees:
    for d, _, names in os.walk(os.path.join(root, tree)):
        files += [os.path.relpath(os.path.join(d, n), root) for n in names
                  if n.endswith((".h", ".cpp"))]

# What each layer may include: a tree, or a room of app/ (app/X/...).
allowed = {
    "sim": {"sim"},
    "render": {"sim", "render"},
    "app/run": {"sim", "render", "app/run"},
    "app/studies": {"sim", "render", "app/run", "app/studies"},
    "app/ui": {"sim", "render", "app/run", "app/ui"},
    "app/cli": {"sim", "render", "app/run", "app/studies", "app/ui", "app/cli"},
}


def layer(path):
    parts = path.split("/")
    return "/".join(parts[:2]) if parts[0] == "app" else parts[0]


def module(path):
    # A folder sim/X/ beside a header sim/X.h is that module's implementation (sim/case/,
    # sim/analysis/): its files are one module with the header.
    folder = os.path.dirname(path)
    if folder not in trees and os.path.exists(os.path.join(root, folder + ".h")):
        return folder + ".h"
    header = path[:-4] + ".h"
    if path.endswith(".cpp") and os.path.exists(os.path.join(root, header)):
        return header
    return path


def folder(path):
    m = module(path)
    d = os.path.dirname(m)
    return m if d in trees else d


failed = False
breaks = set()
for name, node in (("file", lambda p: p), ("module", module), ("folder", folder)):
    graph = {}
    for f in files:
        n = node(f)
        graph.setdefault(n, set())
        for line in open(os.path.join(root, f), encoding="utf-8"):
            m = include.match(line)
            if not m:
                continue
            target = m.group(1)
            if layer(target) not in allowed.get(layer(f), set()):
                breaks.add((f, target))
            if os.path.exists(os.path.join(root, target)) and node(target) != n:
                graph[n].add(node(target))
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
    print(f"{name} graph: {len(graph)} nodes, {edges} edges; cycles: "
          + ("none" if not cycles else "; ".join(" -> ".join(c) for c in cycles)))
    failed = failed or bool(cycles)
print("includes across the layers: "
      + ("none" if not breaks else ", ".join(f"{f} -> {t}" for f, t in sorted(breaks))))
sys.exit(1 if failed or breaks else 0)
