#!/usr/bin/python3
"""Runs the instruction-set probe built at the build's level and at the portable level
(tests/regression/isa/CMakeLists.txt) and compares their dumps byte for byte; names the first
entry that differs.
Usage: compare_levels.py HOST_PROBE PORTABLE_PROBE WORKDIR"""
import os
import subprocess
import sys

host, portable, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
dumps = []
for probe, name in ((host, "host"), (portable, "portable")):
    out = os.path.join(work, f"isa_probe_{name}.txt")
    subprocess.run([probe, out], check=True)
    with open(out) as f:
        dumps.append(f.read().splitlines())
a, b = dumps
cases = sum(line.startswith("case ") for line in a)
if cases < 12:
    sys.exit(f"expected the probe's 12 cases, found {cases}")
case = None
for k, (x, y) in enumerate(zip(a, b)):
    if x.startswith("case "):
        case = x[5:]
    if x != y:
        entry = x.split(" ", 1)[0]
        xs, ys = x.split()[1:], y.split()[1:]
        first = next((i for i, (u, v) in enumerate(zip(xs, ys)) if u != v), min(len(xs), len(ys)))
        sys.exit(f"{case}: {entry} differs between the levels (line {k + 1}, value {first}: "
                 f"{xs[first] if first < len(xs) else '-'} against {ys[first] if first < len(ys) else '-'})")
if len(a) != len(b):
    sys.exit(f"the dumps differ in length: {len(a)} against {len(b)} lines")
print(f"{cases} cases, {len(a) - cases} state entries: identical at both levels")
