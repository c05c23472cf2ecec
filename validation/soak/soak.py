#!/usr/bin/python3
"""Long-run integrity (standard and full validation tiers): the paper's protocol
(paper/protocol.toml: elastic equilibration, then constant restitution r = 0.9 under the white-noise
thermostat) at N = 10^4 for 5x10^7 production collisions (tau = 10^4), one realisation. At the end
the particle snapshot taken at the last sample must show
  - no overlaps: no two spheres closer than sigma (1 - 1e-8), with periodic images (KD-tree);
  - zero total momentum: |sum_i m v_i| below 1e-9 m sqrt(N T / m); the thermostat removes the
    centre-of-mass velocity after every kick and collisions conserve momentum, so only round-off
    remains (about sqrt(collisions) x 1e-16 x |v|, far below the bound);
  - consistent energy bookkeeping: the recorded kinetic energy and temperature at the last sample
    equal those computed from the snapshot's velocities to 1e-12 relative, and the temperature is
    finite and positive (the steady state of the heated gas was kept, not lost to collapse or
    round-off);
  - at least 5x10^7 production collisions.
Writes soak.json with the figures next to the run's output.
Usage: soak.py HAFF PROTOCOL_TOML OUTDIR"""
import json
import os
import subprocess
import sys
import time
import tomllib

import h5py
import numpy as np
from scipy.spatial import cKDTree

haff, protocol_path, outdir = sys.argv[1:4]
os.makedirs(outdir, exist_ok=True)
with open(protocol_path, "rb") as f:
    protocol = tomllib.load(f)

N, tau_max, r = 10_000, 10_000.0, 0.9
run = protocol["run"]


def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    return repr(v)


lines = []
for section, table in run.items():
    lines.append(f"[{section}]")
    for k, v in table.items():
        if section == "output" and k == "snapshots":
            continue
        lines.append(f"{k} = {toml_value(v)}")
text = "\n".join(lines) + "\n"
config = os.path.join(outdir, "soak.toml")
with open(config, "w") as f:
    f.write(text)
output = os.path.join(outdir, "soak.h5")
args = [haff, "run", config, "-o", output, "--force", "--quiet", "--json",
        "--set", f"system.N={N}", "--set", f"production.r={r}", "--set", f"production.tau_max={tau_max}",
        "--set", "sampling.observables=[\"time\", \"temperature\", \"kinetic_energy\"]",
        "--set", "sampling.two_time=[]",
        "--set", f"sampling.tau={{spacing = \"list\", values = [0.0, {tau_max}]}}",
        "--set", f"output.snapshots=[{tau_max}]", "--set", "ensemble.realisations=1",
        "--set", "checkpoint.interval=0"]
start = time.monotonic()
p = subprocess.run(args, capture_output=True, text=True)
wall = time.monotonic() - start
failures = []
if p.returncode != 0:
    print(p.stderr)
    sys.exit(1)
summary = json.loads(p.stdout.strip().splitlines()[-1])

with h5py.File(output, "r") as f:
    x = f["particles/all/position/value"][-1]
    v = f["particles/all/velocity/value"][-1]
    edges = f["particles/all/box/edges/value"][-1]
    ke_recorded = f["observables/kinetic_energy/value"][-1]
    T_recorded = f["observables/temperature/value"][-1]
    cfg = tomllib.loads(f["parameters/config_toml"][()].decode())
sigma, mass, d = cfg["system"]["sigma"], cfg["system"]["mass"], cfg["system"]["d"]

tree = cKDTree(np.mod(x, edges), boxsize=edges)
pairs = tree.query_pairs(sigma * (1.0 - 1e-8))
dists = tree.query(np.mod(x, edges), k=2)[0][:, 1]
momentum = mass * v.sum(axis=0)
c = v - v.mean(axis=0)
T = mass * (c * c).sum() / (N * d)
ke = 0.5 * mass * (v * v).sum()
bound = 1e-9 * mass * np.sqrt(N * T / mass)
figures = {
    "N": N, "r": r, "tau_max": tau_max, "production_collisions": summary["production_collisions"],
    "collisions": summary["collisions"], "wall_s": wall, "overlapping_pairs": len(pairs),
    "min_distance_over_sigma": float(dists.min() / sigma), "momentum": momentum.tolist(),
    "momentum_bound": bound, "T_snapshot": T, "T_recorded": T_recorded, "kinetic_energy_snapshot": ke,
    "kinetic_energy_recorded": ke_recorded,
}
if summary["production_collisions"] < 5e7:
    failures.append(f"only {summary['production_collisions']} production collisions")
if pairs:
    failures.append(f"{len(pairs)} overlapping pairs, closest {dists.min()}")
if not np.all(np.abs(momentum) < bound):
    failures.append(f"total momentum {momentum} beyond {bound}")
if not (T > 0 and np.isfinite(T)):
    failures.append(f"temperature {T}")
if abs(T - T_recorded) > 1e-12 * T or abs(ke - ke_recorded) > 1e-12 * ke:
    failures.append(f"bookkeeping: T {T} vs recorded {T_recorded}, KE {ke} vs recorded {ke_recorded}")
figures["failures"] = failures
with open(os.path.join(outdir, "soak.json"), "w") as f:
    json.dump(figures, f, indent=2)
print(json.dumps(figures, indent=2))
sys.exit(1 if failures else 0)
