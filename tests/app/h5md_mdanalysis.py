#!/usr/bin/python3
"""MDAnalysis and haff's files, frame by frame against h5py.

A result file holds ensemble means on the tau grid under /observables; MDAnalysis' H5MDReader
copies observables/<key>/value[frame] into ts.data, pairing frame k with grid sample k, which is
another time. So no result file may open in MDAnalysis: it carries H5MD units MDAnalysis does not
know (reduced units) and MDAnalysis refuses it, whatever convert_units says; this test checks that
it stays so. `haff export FILE --format h5md` writes the file MDAnalysis reads, with every
observable measured on the frames themselves (docs/output.md, "Reading with other tools"):
ts.data["temperature"] at frame k is the temperature of frame k's particles.

The snapshots (tau = 0, 2, 4, 6) sit at grid samples 0, 2, 4, 6 of a grid of step 1, so frame k
and grid sample k differ for k > 0: pairing by index, the old layout's error, fails here.
Checked for both recipes of docs/output.md (Universe from the file with n_atoms, and
Universe.empty with load_new): positions, velocities, box, time, step and every ts.data entry equal to the file's
numbers read with h5py; the temperature and the velocity moments equal to those computed with
numpy from the result file's own snapshot (to 1e-12 relative: the sums run in another order),
and to the first realisation's records at the same tau in the result file (same tolerance).
Usage: h5md_mdanalysis.py HAFF WORKDIR"""
import os
import shutil
import subprocess
import sys
import warnings

import h5py
import numpy as np

warnings.simplefilter("ignore", DeprecationWarning)  # MDAnalysis 2.4 imports xdrlib
import MDAnalysis as mda  # noqa: E402
from MDAnalysis.coordinates.H5MD import H5MDReader  # noqa: E402
from snapshot_run import write_config  # noqa: E402

haff, work = sys.argv[1:3]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
config = os.path.join(work, "gas.toml")
N, snapshots = 300, [0, 2, 4, 6]
write_config(config, N=N, seed=7, tau_max=6, snapshots=snapshots, realisations=2,
             observables=("time", "temperature", "kinetic_energy", "velocity_moments"))
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def close(a, b, rtol=1e-12):
    return np.allclose(a, b, rtol=rtol, atol=0.0)


def haff_run(*args):
    p = subprocess.run([haff, *args], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"haff {' '.join(args)} exited {p.returncode}:\n{p.stderr}")
    return p


spheres = os.path.join(work, "spheres.h5")
haff_run("run", config, "-o", spheres)
with h5py.File(spheres, "r") as f:
    units = f["h5md/modules/units"].attrs
    check(list(units["version"]) == [1, 0] and units["system"] == b"reduced", "units module 1.0, system reduced")
    check(list(f["particles"]) == ["all"], f"the result file's particle groups {list(f['particles'])}: no copy")
    a = f["particles/all"]
    check(a["position/value"].attrs.get("unit") == b"length", "position unit = length")
    check(a["velocity/value"].attrs.get("unit") == b"length time-1", "velocity unit = length time-1")
    check(a["position/time"].attrs.get("unit") == b"time", "snapshot time unit = time")
    check(f["observables/temperature/time"].attrs.get("unit") == b"time", "observable time unit = time")
    position, velocity = a["position/value"][()], a["velocity/value"][()]
    edges, time, step, tau = (a[k][()] for k in ("box/edges/value", "position/time", "position/step", "position/tau"))
    grid = f["observables/temperature/tau"][()]
    rows = list(f["observables/temperature/realisation"][()]).index(0)
    T_records = f["observables/temperature/value_per_realisation"][rows]
    moments_records = f["observables/velocity_moments/value_per_realisation"][rows]
    T_mean = f["observables/temperature/value"][()]

# The result file never opens in MDAnalysis, so that it cannot show its means as the frames'.
for convert in (True, False):
    try:
        H5MDReader(spheres, convert_units=convert)
        failures.append(f"MDAnalysis opened a result file (convert_units={convert})")
    except (RuntimeError, ValueError) as e:
        check("unit" in str(e), f"MDAnalysis refuses the result file for its units: {e}")

exported = os.path.join(work, "spheres.h5md")
p = haff_run("export", spheres, "--format", "h5md")
check(os.path.exists(exported) and "4 snapshots" in p.stderr, f"export h5md: {p.stderr}")
with h5py.File(exported, "r") as f:
    observables = {k: f[f"observables/{k}/value"][()] for k in f["observables"]}
    check(sorted(observables) == sorted(["tau", "collisions", "temperature", "kinetic_energy", "velocity_moments",
                                         "sonine_coefficients"]), f"exported observables {sorted(observables)}")
    check(all(len(v) == len(snapshots) for v in observables.values()), "one observable value per frame")
    check(f["observables/temperature/time"][()].tolist() == time.tolist(), "observables' time is the frames'")
    check(f["particles/trajectory/position/value"].compression == "gzip", "exported positions compressed")

# What the frames' observables must be, from the result file's own snapshot with numpy.
c = velocity - velocity.mean(axis=1, keepdims=True)
c2 = (c ** 2).sum(axis=2)
T_numpy = c2.mean(axis=1) / 3.0  # m = 1
moments_numpy = np.stack([c2.mean(axis=1), (c2 ** 2).mean(axis=1),
                          3 / 5 * (c2 ** 2).mean(axis=1) / c2.mean(axis=1) ** 2 - 1], axis=1)
at_grid = [int(np.flatnonzero(grid == t)[0]) for t in tau]
check(at_grid == [0, 2, 4, 6], f"snapshots at grid samples {at_grid}")
check(close(observables["temperature"], T_numpy), "exported T = T of the frame's velocities (numpy)")
check(close(observables["temperature"], T_records[at_grid]), "exported T = the realisation's T at the frame's tau")
check(close(observables["velocity_moments"], moments_numpy), "exported velocity moments = numpy's")
check(close(observables["velocity_moments"], moments_records[at_grid]), "exported moments = the realisation's")
check(close(observables["kinetic_energy"], 0.5 * (velocity ** 2).sum(axis=(1, 2))), "exported kinetic energy")
check(np.array_equal(observables["tau"], tau) and np.array_equal(observables["collisions"], step), "tau, collisions")
check(not close(T_records[1:4], T_records[at_grid][1:4], 1e-3), "frames and grid samples differ (the test can fail)")


def check_frames(trajectory, recipe):
    frames = 0
    for i, ts in enumerate(trajectory):
        frames += 1
        # MDAnalysis holds float32; HDF5 and numpy round double to float32 alike (to nearest).
        check(np.array_equal(ts.positions, position[i].astype(np.float32)), f"{recipe} frame {i}: positions")
        check(np.array_equal(ts.velocities, velocity[i].astype(np.float32)), f"{recipe} frame {i}: velocities")
        box = np.array([*edges[i], 90.0, 90.0, 90.0], dtype=np.float32)
        check(ts.dimensions is not None and np.array_equal(ts.dimensions, box),
              f"{recipe} frame {i}: box {ts.dimensions}, expected {box}")
        check(ts.time == np.float32(time[i]) or ts.time == time[i], f"{recipe} frame {i}: time {ts.time}")
        check(ts.data["step"] == step[i], f"{recipe} frame {i}: step")
        for key, values in observables.items():
            check(np.array_equal(ts.data[key], values[i]), f"{recipe} frame {i}: ts.data[{key!r}] = {ts.data[key]}, "
                                                            f"the file has {values[i]}")
        check(ts.data["temperature"] != T_mean[i] or i == 0, f"{recipe} frame {i}: T is not grid sample {i}'s mean")
    check(frames == len(snapshots), f"{recipe}: iterated {frames} frames")


# Recipe 1: the file alone, with MDAnalysis' minimal topology of N particles (MDAnalysis 2.4
# needs n_atoms: without it, its minimal parser passes convert_units on to a reader that
# does not take it).
u = mda.Universe(exported, n_atoms=N, convert_units=False)
check(len(u.atoms) == N and u.trajectory.n_frames == len(snapshots), f"Universe: {len(u.atoms)} atoms")
check_frames(u.trajectory, "Universe(file)")
# Recipe 2: an empty universe of N particles, the trajectory loaded into it.
u = mda.Universe.empty(N, trajectory=False)
u.load_new(exported, format="H5MD", convert_units=False)
check_frames(u.trajectory, "Universe.empty + load_new")

# Disks: MDAnalysis reads 3D boxes only; the export says so and writes nothing.
disks = os.path.join(work, "disks.h5")
haff_run("run", config, "-o", disks, "--set", "system.d=2")
p = subprocess.run([haff, "export", disks, "--format", "h5md"], capture_output=True, text=True)
check(p.returncode == 1 and "3D" in p.stderr and "gsd" in p.stderr, f"2D h5md export refused: {p.stderr}")
check(not os.path.exists(disks[:-3] + ".h5md"), "no file after the refusal")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("MDAnalysis reads `haff export --format h5md` with each frame's own observables, and refuses result files")
