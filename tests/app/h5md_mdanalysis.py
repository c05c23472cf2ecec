#!/usr/bin/python3
"""Files other tools open: a fixed-seed `haff run` file read by MDAnalysis's H5MDReader, frame by
frame against h5py, and the H5MD unit attributes (reduced units, docs/output.md "Units").

MDAnalysis opens the file with convert_units=False: haff's units are reduced (lengths in the unit
of system.sigma, times in the unit that initial.T0 implies) and have no conversion to
MDAnalysis's angstrom and picosecond. With convert_units=True its reader refuses the file, which
this test checks too, so that a change of either side shows.
Usage: h5md_mdanalysis.py HAFF WORKDIR"""
import os
import shutil
import subprocess
import sys
import warnings

import h5py
import numpy as np

warnings.simplefilter("ignore", DeprecationWarning)  # MDAnalysis 2.4 imports xdrlib
from MDAnalysis.coordinates.H5MD import H5MDReader  # noqa: E402
from snapshot_run import write_config  # noqa: E402

haff, work = sys.argv[1:3]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
config = os.path.join(work, "gas.toml")
write_config(config, N=300, seed=7, tau_max=6, snapshots=[0, 2, 4, 6], realisations=2)
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def run(name, *sets):
    out = os.path.join(work, name)
    args = [haff, "run", config, "-o", out]
    for s in sets:
        args += ["--set", s]
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"{' '.join(args)} exited {p.returncode}:\n{p.stderr}")
    return out


spheres = run("spheres.h5")
with h5py.File(spheres, "r") as f:
    units = f["h5md/modules/units"].attrs
    check(list(units["version"]) == [1, 0] and units["system"] == b"reduced", "units module 1.0, system reduced")
    a = f["particles/all"]
    check(a["position/value"].attrs.get("unit") == b"length", "position unit = length")
    check(a["velocity/value"].attrs.get("unit") == b"length time-1", "velocity unit = length time-1")
    check(a["position/time"].attrs.get("unit") == b"time", "snapshot time unit = time")
    check(a["box/edges/value"].attrs.get("unit") == b"length", "box edges unit = length")
    check(f["observables/temperature/time"].attrs.get("unit") == b"time", "observable time unit = time")
    check(a["box/edges/value"].shape == (4, 3), "particles/all keeps its box edges as d-vectors")
    position = a["position/value"][()]
    velocity = a["velocity/value"][()]
    edges = a["box/edges/value"][()]
    time = a["position/time"][()]
    step = a["position/step"][()]
    check(list(f["particles"]) == ["MDAnalysis", "all"], f"particle groups {list(f['particles'])}")

try:
    H5MDReader(spheres)
    failures.append("MDAnalysis converted reduced units (convert_units=True should refuse a unit-less group)")
except ValueError as e:
    check("units" in str(e), f"convert_units=True refuses for want of units: {e}")

reader = H5MDReader(spheres, convert_units=False)
check(reader.n_frames == 4, f"MDAnalysis sees {reader.n_frames} frames, expected 4")
check(reader.n_atoms == 300, f"MDAnalysis sees {reader.n_atoms} atoms")
frames = 0
for i, ts in enumerate(reader):
    frames += 1
    # MDAnalysis holds float32; HDF5 and numpy round double to float32 alike (to nearest).
    check(np.array_equal(ts.positions, position[i].astype(np.float32)), f"frame {i}: positions")
    check(np.array_equal(ts.velocities, velocity[i].astype(np.float32)), f"frame {i}: velocities")
    expected_box = np.array([*edges[i], 90.0, 90.0, 90.0], dtype=np.float32)
    check(ts.dimensions is not None and np.array_equal(ts.dimensions, expected_box),
          f"frame {i}: box dimensions {ts.dimensions}, expected {expected_box}")
    check(ts.time == np.float32(time[i]) or ts.time == time[i], f"frame {i}: time {ts.time} vs {time[i]}")
    check(ts.data["step"] == step[i], f"frame {i}: step")
reader.close()
check(frames == 4, f"iterated {frames} frames")

# Disks: MDAnalysis reads 3D boxes only, so a 2D file has particles/all alone, with its units.
disks = run("disks.h5", "system.d=2")
with h5py.File(disks, "r") as f:
    check(list(f["particles"]) == ["all"], f"2D particle groups {list(f['particles'])}")
    check(f["particles/all/position/value"].attrs.get("unit") == b"length", "2D position unit")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("MDAnalysis reads haff's H5MD snapshots: all checks passed")
