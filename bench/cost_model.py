#!/usr/bin/python3
"""Cost model of the engine at n = 0.02: time per collision against cell edge, fitted.

Runs `haff bench engine` (free cooling, r = 0.9) over a range of cell edges, keeps the fastest of
`--rounds` runs of each edge (the machine is shared; the minimum is the least disturbed), and fits

    CPU time per collision = a * (events per collision) + b * (occupants scanned per collision)

by least squares. Occupants scanned per collision are the expected number of particles in the
cells a collision's events scan: 9 cells per crossing (the newly adjacent layer), 27 per
prediction after a collision (two per collision) or after an invalid candidate, n E^3 particles per
cell. `a` is then the cost of an event apart from its pair checks (calendar, cell lists, crossing
time, dispatch), `b` the cost of one scanned occupant. docs/engine.md uses the fit to say what the
throughput targets would demand of a and b.

Usage: bench/cost_model.py [--haff build/bin/haff] [--N 100000] [--tau 10] [--rounds 3] [--json]
"""

import argparse
import json
import subprocess

EDGES = [1.5, 1.8, 2.2, 2.48, 2.8, 3.2, 3.8, 4.5]
DENSITY = 0.02


def run(haff, n_particles, tau, edge):
    cmd = [haff, "bench", "engine", "--d", "3", "--N", str(n_particles), "--n", str(DENSITY), "--r", "0.9",
           "--tau", str(tau), "--seed", "1", "--scheme", "cells", "--cell-edge", str(edge), "--json"]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def fit(rows):
    """Least squares y = a x1 + b x2 without an intercept (normal equations)."""
    s11 = sum(r["events"] ** 2 for r in rows)
    s12 = sum(r["events"] * r["occupants"] for r in rows)
    s22 = sum(r["occupants"] ** 2 for r in rows)
    s1y = sum(r["events"] * r["ns"] for r in rows)
    s2y = sum(r["occupants"] * r["ns"] for r in rows)
    det = s11 * s22 - s12 * s12
    return (s1y * s22 - s2y * s12) / det, (s2y * s11 - s1y * s12) / det


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--haff", default="build/bin/haff")
    p.add_argument("--N", type=int, default=100000)
    p.add_argument("--tau", type=float, default=10.0)
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--json", action="store_true", help="print the fit and the rows as one JSON object")
    args = p.parse_args()

    fastest = {}
    for _ in range(args.rounds):
        for edge in EDGES:
            d = run(args.haff, args.N, args.tau, edge)
            if edge not in fastest or d["cpu_s"] < fastest[edge]["cpu_s"]:
                fastest[edge] = d
    rows = []
    for edge in EDGES:
        d = fastest[edge]
        c = d["collisions"]
        crossings = d["crossings"] / c
        predictions = 2.0 + d["invalid_collisions"] / c
        rows.append({
            "edge": d["cell_edge"],
            "events": d["events"] / c,
            "crossings": crossings,
            "occupants": DENSITY * d["cell_edge"] ** 3 * (9.0 * crossings + 27.0 * predictions),
            "ns": d["cpu_s"] / c * 1e9,
            "collisions_per_s": c / d["cpu_s"],
        })
    a, b = fit(rows)
    if args.json:
        print(json.dumps({"N": args.N, "a_ns_per_event": a, "b_ns_per_occupant": b, "rows": rows}))
        return
    print(f"N = {args.N}: a = {a:.1f} ns per event, b = {b:.1f} ns per scanned occupant")
    print("edge  events/coll  crossings/coll  occupants/coll  ns/coll  model  collisions/s")
    for r in rows:
        model = a * r["events"] + b * r["occupants"]
        print(f"{r['edge']:4.2f}  {r['events']:11.2f}  {r['crossings']:14.2f}  {r['occupants']:14.1f}  "
              f"{r['ns']:7.0f}  {model:5.0f}  {r['collisions_per_s']:12.0f}")


if __name__ == "__main__":
    main()
