#!/usr/bin/python3
"""`haff run --check` and the run agree: every limit the run enforces is in the check, with its key,
so a configuration the check accepts is never refused by the run, and the run never drops what the
configuration asked for. Each case below is refused by `--check` (exit 1, naming the keys) and by
the run before any work, with the same message:
  - lattice placement where the lattice for N does not fit the box (N not a lattice number at a
    density the configuration allows; a 2D square lattice beyond pi/4);
  - a box too small for the engine's cell grid (under 3 diameters), though over 2 diameters; N of
    2^31 or more; a cell grid of more than 2^31 - 1 cells;
  - production.tau_max = 1e308 (more collisions than a run can count);
  - a linear or log grid whose points collapse in floating point;
  - sample points one ulp past the production end (snapshots, histograms, waiting times, grids),
    which would never be sampled; and past the end that production.collisions_max sets;
  - runs that can never finish (system.sigma = 1e-300, thermostat.dt = 1e-300).
When two ends are set and the first ends the run before some points, the run says which points
were not sampled. And the ends themselves stay usable: points exactly at tau_max, and the default lag grid after a
waiting time that does not add up exactly, are accepted and sampled; a lattice at a lattice number
at its best density runs.
Usage: check_agrees.py HAFF WORKDIR"""
import os
import sys

import h5py
import numpy as np

from common import Checks, fresh_dir, run

haff, work = sys.argv[1:3]
fresh_dir(work)
c = Checks("check_agrees")
cfg = os.path.join(work, "c.toml")
with open(cfg, "w") as f:
    f.write("""
[system]
N = 200
n = 0.02
seed = 1
[equilibration]
tau = 5.0
[production]
r = 0.9
tau_max = 5.0
[sampling]
observables = ["time", "temperature"]
[ensemble]
realisations = 1
""")
ULP = "5.000000000000001"  # the next double after 5


def refused(sets, words, what, keys=()):
    """--check and the run both refuse, before any work, naming the keys."""
    args = [a for s in sets for a in ("--set", s)]
    out = os.path.join(work, what.replace(" ", "_")[:60] + ".h5")
    status, _, err, _ = run(haff, "run", cfg, "--check", *args, timeout=60)
    c.check(status == 1, f"{what}: --check status {status} (want 1): {err}")
    for w in (*words, *keys):
        c.check(w in err, f"{what}: --check should say {w!r}: {err}")
    status, _, run_err, _ = run(haff, "run", cfg, "--quiet", "-o", out, *args, timeout=60)
    c.check(status == 1, f"{what}: run status {status} (want 1): {run_err}")
    c.check(err.strip().splitlines()[-1:] == run_err.strip().splitlines()[-1:],
            f"{what}: the run must refuse with the check's message:\n  check: {err}\n  run: {run_err}")
    c.check(not os.path.exists(out), f"{what}: the refused run wrote {out}")


def accepted(sets, what):
    args = [a for s in sets for a in ("--set", s)]
    out = os.path.join(work, what.replace(" ", "_")[:60] + ".h5")
    status, _, err, _ = run(haff, "run", cfg, "--check", *args, timeout=60)
    c.check(status == 0, f"{what}: --check refused it: {err}")
    status, _, err, _ = run(haff, "run", cfg, "--quiet", "-o", out, *args, timeout=120)
    c.check(status == 0, f"{what}: the run failed: {err}")
    return out if status == 0 else None


# Lattice placement.
refused(["initial.placement=\"lattice\"", "system.n=1.2"], ["lattice", "do not fit", "less than system.sigma"],
        "lattice of N = 200 at n = 1.2", keys=["initial.placement", "system.N"])
refused(["initial.placement=\"lattice\"", "system.d=2", "system.N=196", "system.n=1.0"],
        ["square lattice", "0.785"], "2D lattice at pi/4", keys=["initial.placement"])
accepted(["initial.placement=\"lattice\"", "system.N=256", "system.n=1.3"], "fcc lattice at N = 4 m^3, phi = 0.68")

# The cell grid.
refused(["system.d=2", "system.N=3", "system.n=0.4"], ["at least 3 system.sigma", "cells"], "2D box of 2.7 sigma",
        keys=["system.N", "system.n"])

# Counts the solvers cannot hold.
refused(["system.N=2147483648"], ["below 2^31"], "N = 2^31", keys=["system.N"])
refused(["system.N=700000000", "engine.scheme=\"cells\""], ["cell grid", "too large"], "cell grid over 2^31 cells",
        keys=["system.N", "engine.scheme"])

# Ends that cannot be counted, grids that collapse.
refused(["production.tau_max=1e308"], ["collisions", "2^63"], "tau_max = 1e308", keys=["production.tau_max"])
refused(["equilibration.tau=1e300"], ["collisions", "2^63"], "equilibration.tau = 1e300", keys=["equilibration.tau"])
refused(["sampling.tau.spacing=\"linear\"", "sampling.tau.start=1e16", "sampling.tau.stop=1.0000000000000002e16",
         "sampling.tau.points=101", "production.tau_max=2e16"], ["strictly increasing", "fewer points"],
        "linear grid collapsing", keys=["sampling.tau.points"])
refused(["sampling.tau.spacing=\"log\"", "sampling.tau.start=1.0", "sampling.tau.stop=1.0000000000000004",
         "sampling.tau.points=50"], ["strictly increasing"], "log grid collapsing", keys=["sampling.tau.points"])

# One ulp past the end.
refused([f"output.snapshots=[{ULP}]"], ["lies beyond", "never sampled"], "snapshot one ulp past tau_max",
        keys=["output.snapshots", "production.tau_max"])
refused([f"sampling.histogram.tau=[{ULP}]"], ["lies beyond"], "histogram one ulp past tau_max",
        keys=["sampling.histogram.tau"])
refused([f"sampling.tau_w=[{ULP}]", "sampling.two_time=[\"velocity_autocorrelation\"]"], ["lies beyond"],
        "waiting time one ulp past tau_max", keys=["sampling.tau_w"])
refused(["sampling.tau.spacing=\"list\"", f"sampling.tau.values=[1.0, {ULP}]"], ["lies beyond"],
        "tau grid one ulp past tau_max", keys=["sampling.tau.values"])
refused(["production.tau_max=1e9", "production.collisions_max=500", "output.snapshots=[5.01]"],
        ["production.collisions_max", "lies beyond"], "snapshot past collisions_max", keys=["output.snapshots"])

# Runs that can never finish.
refused(["system.sigma=1e-300"], ["can ever finish", "system.sigma"], "sigma = 1e-300")
refused(["thermostat.kind=\"white_noise\"", "thermostat.dt=1e-300"], ["can ever finish", "thermostat.dt"],
        "thermostat.dt = 1e-300")

# At the ends exactly: accepted, and sampled.
out = accepted(["output.snapshots=[5.0]", "sampling.histogram.tau=[5.0]"], "snapshot and histogram at tau_max")
if out:
    with h5py.File(out) as f:
        c.check("particles/all/position/value" in f and f["particles/all/position/value"].shape[0] == 1,
                "the snapshot at tau_max must be written")
        hist = f["observables/velocity_histogram/speed"]
        c.check(np.nansum(hist["value"][()]) > 0 and np.all(hist["count"][()] == 1),
                "the histogram at tau_max must be taken")
# 1.46 + (14.4 - 1.46) is 14.400000000000002 in floating point: the default last lag is taken just
# short of it, so that the pair lands within the run.
out = accepted(["sampling.tau_w=[1.46]", "sampling.two_time=[\"velocity_autocorrelation\"]", "production.tau_max=14.4",
                "sampling.lag.spacing=\"linear\"", "sampling.lag.start=0.0", "sampling.lag.points=5"],
               "default lags after tau_w = 1.46")
if out:
    with h5py.File(out) as f:
        g = f["dynamics/all/velocity_autocorrelation"]
        last = g["waiting_time"][0] + g["lag_time"][-1]
        c.check(last <= 14.4, f"the last default lag ends past the production end: {last!r}")
        c.check(np.ravel(g["count"][()])[-1] == 1, f"the last pair after tau_w = 1.46 must be sampled: {g['count'][()]}")

# Two ends: the first one reached ends the run, which the check cannot know; the points past it
# are said to be unsampled once the run is done.
status, _, err, _ = run(haff, "run", cfg, "--quiet", "-o", os.path.join(work, "two_ends.h5"), "--set",
                        "production.t_max=0.5", "--set", "output.snapshots=[4.0]", "--set",
                        "sampling.histogram.tau=[4.0]")
c.check(status == 0 and "warning" in err and "output.snapshots" in err and "sampling.histogram.tau" in err
        and "production.t_max = 0.5" in err, f"points past the end that t_max sets must be reported: {err}")

c.finish("--check refuses what the run would refuse or drop, with the keys, and accepts the exact ends")
