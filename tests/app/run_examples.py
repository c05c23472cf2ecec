#!/usr/bin/python3
"""Every example configuration of data/configs/ runs through `haff run` at a tiny size (a couple
of seconds in all), and its output reads back with h5py in the documented layout.
Usage: run_examples.py HAFF CONFIG_DIR WORKDIR DOCS/OUTPUT.MD

Overrides: 100 particles, 2 realisations, a short equilibration. A heated configuration is first
run as it stands; while the white-noise thermostats are not in this build it must fail with exit
status 2 naming thermostat.kind, and is then run elastic (thermostat.kind = "none", r = 1) so that
its sampling, output and snapshot settings are still exercised."""
import glob
import json
import math
import os
import shutil
import subprocess
import sys
import tomllib

import h5py
import numpy as np

haff, config_dir, work, docs = sys.argv[1:5]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []
TINY = ["--set", "system.N=100", "--set", "ensemble.realisations=2", "--set", "equilibration.tau=10"]
JSON_KEYS = ("collisions", "events", "tau", "time", "T", "wall_s", "collisions_per_s", "peak_rss_bytes")


def check(condition, what):
    if not condition:
        failures.append(what)


def run(args):
    return subprocess.run([haff, "run", *args], capture_output=True, text=True, timeout=60)


configs = sorted(glob.glob(os.path.join(config_dir, "*.toml")))
check(len(configs) >= 4, f"only {len(configs)} example configurations")
for cfg in configs:
    name = os.path.splitext(os.path.basename(cfg))[0]
    out = os.path.join(work, name + ".h5")
    p = run([cfg, *TINY, "-o", out, "--quiet", "--json"])
    with open(cfg, "rb") as f:
        heated = tomllib.load(f).get("thermostat", {}).get("kind", "none") != "none"
    if heated and p.returncode == 2:
        check("thermostat.kind" in p.stderr and "not in this build" in p.stderr,
              f"{name}: exit 2 without naming the missing thermostat: {p.stderr}")
        check(not os.path.exists(out), f"{name}: a refused run left {out}")
        p = run([cfg, *TINY, "--set", "thermostat.kind=none", "--set", "production.r=1", "-o", out, "--quiet",
                 "--json"])
    if p.returncode != 0:
        failures.append(f"{name}: exit {p.returncode}: {p.stderr}")
        continue
    summary = json.loads(p.stdout.strip().splitlines()[-1])
    for k in JSON_KEYS:
        check(k in summary, f"{name}: JSON summary lacks {k}")
    check(summary["collisions"] > 0 and summary["peak_rss_bytes"] > 0, f"{name}: empty summary {summary}")
    with h5py.File(out, "r") as f:
        check(list(f["h5md"].attrs["version"]) == [1, 1], f"{name}: /h5md version")
        stored = tomllib.loads(f["parameters/config_toml"][()].decode())
        check(stored["system"]["N"] == 100, f"{name}: the stored configuration lacks the override")
        for obs in stored.get("sampling", {}).get("observables", ["time", "temperature", "kinetic_energy",
                                                                  "collision_rate", "velocity_moments"]):
            check(f"observables/{obs}/value" in f, f"{name}: no observables/{obs}")
        if "observables/temperature" in f:
            T = f["observables/temperature"]
            check(T.attrs["clock"] == b"tau", f"{name}: temperature clock")
            check(list(T["count"][:1]) == [2], f"{name}: two realisations at tau = 0")
            T0 = stored.get("initial", {}).get("T0", 1.0)
            # The elastic equilibration conserves energy: production starts at T0.
            check(math.isclose(T["value"][0], T0, rel_tol=1e-10), f"{name}: T(0) = {T['value'][0]}, not {T0}")
            check(np.all(np.diff(T["step"][:]) >= 0), f"{name}: steps not increasing")
        if stored.get("sampling", {}).get("tau_w", [0.0]):
            C = f["dynamics/all/velocity_autocorrelation_normalised"]
            lag = C["lag_time"][:]
            if lag[0] == 0.0:
                check(np.allclose(C["value"][:, 0], 1.0), f"{name}: Cbar(w, w) != 1")
        for tau in stored.get("sampling", {}).get("histogram", {}).get("tau", []):
            h = f["observables/velocity_histogram/component"]
            edges = h["bin_edges"][:]
            check(len(edges) == h["value"].shape[1] + 1, f"{name}: histogram edges")
        if stored.get("output", {}).get("snapshots"):
            pos = f["particles/all/position/value"]
            check(pos.shape[1:] == (100, stored["system"].get("d", 3)), f"{name}: snapshot shape {pos.shape}")

# The h5py example of docs/output.md runs as written on a real run's output.
with open(docs) as f:
    example = f.read().split("```python\n", 1)[1].split("```", 1)[0]
cwd = os.getcwd()
os.chdir(work)
shutil.copy("free_cooling_quick.h5", "haff.h5")
try:
    exec(compile(example, "docs/output.md", "exec"), {})
except Exception as e:  # noqa: BLE001 - any failure of the example is a failure of the docs
    failures.append(f"the h5py example of docs/output.md fails on a real run: {e!r}")
os.chdir(cwd)

if failures:
    print("\n".join(failures))
    sys.exit(1)
print(f"{len(configs)} example configurations ran and read back")
