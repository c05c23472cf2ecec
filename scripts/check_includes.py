#!/usr/bin/python3
"""Checks the include structure of md/: the graph of its subfolders (an edge a -> b when a file in
md/a includes "md/b/...") has no cycle, and the solver core (every folder but config, io and run)
includes neither the upper layers nor a TOML, JSON or HDF5 header, so that haff_md_core builds
without them (md/CMakeLists.txt). Of theory/, md/ includes only the header-only closed forms
(theory/closed_form/), and those include nothing but the standard library and each other. Prints the offending includes and exits 1 on a violation.
Usage: check_includes.py [REPOSITORY_ROOT]"""
import os
import re
import sys

root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
md = os.path.join(root, "md")
UPPER = {"config", "io", "run"}
FOREIGN = re.compile(r"^(toml\+\+|nlohmann|H5|hdf5)")
include = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')

edges = {}  # (from, to) -> first file:line that makes the edge
problems = []
folders = set()
for dirpath, _, files in os.walk(md):
    rel = os.path.relpath(dirpath, md)
    if rel == ".":
        loose = [f for f in files if f.endswith((".hpp", ".cpp"))]
        if loose:
            problems.append(f"md/ has loose sources {loose}: every source belongs to a subfolder")
        continue
    folder = rel.split(os.sep)[0]
    folders.add(folder)
    for name in files:
        if not name.endswith((".hpp", ".cpp")):
            continue
        path = os.path.join(dirpath, name)
        with open(path, encoding="utf-8") as f:
            for number, line in enumerate(f, 1):
                m = include.match(line)
                if not m:
                    continue
                target = m.group(1)
                where = f"{os.path.relpath(path, root)}:{number}"
                if folder not in UPPER and FOREIGN.match(target):
                    problems.append(f"{where}: the solver core includes <{target}>")
                parts = target.split("/")
                if parts[0] == "theory" and parts[1:2] != ["closed_form"]:
                    problems.append(f"{where}: md/ includes {target}; only theory/closed_form/ is header-only")
                if parts[0] != "md" or len(parts) < 3:
                    continue
                to = parts[1]
                if folder not in UPPER and to in UPPER:
                    problems.append(f"{where}: md/{folder} (solver core) includes md/{to}/ (upper layer)")
                if to != folder:
                    edges.setdefault((folder, to), where)

closed_form = os.path.join(root, "theory", "closed_form")
for name in sorted(os.listdir(closed_form)):
    with open(os.path.join(closed_form, name), encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            m = include.match(line)
            if m and "/" in m.group(1) and not m.group(1).startswith("theory/closed_form/"):
                problems.append(f"theory/closed_form/{name}:{number}: includes {m.group(1)} (standard library only)")

graph = {f: sorted({b for (a, b) in edges if a == f}) for f in folders}
state = {}


def visit(node, stack):
    state[node] = "open"
    for nxt in graph.get(node, []):
        if state.get(nxt) == "open":
            cycle = stack[stack.index(nxt):] + [nxt] if nxt in stack else [node, nxt]
            steps = [f"md/{a} -> md/{b} ({edges[(a, b)]})" for a, b in zip(cycle, cycle[1:])]
            problems.append("include cycle: " + "; ".join(steps))
        elif nxt not in state:
            visit(nxt, stack + [nxt])
    state[node] = "done"


for f in sorted(folders):
    if f not in state:
        visit(f, [f])

for p in problems:
    print(p)
if problems:
    sys.exit(1)
print(f"md/: {len(folders)} folders, {len(edges)} folder dependencies, no cycle, core free of config/io/run")
