#!/usr/bin/python3
"""`haff export FILE --format xyz|gsd`: the snapshots of fixed-seed runs (3D and 2D) exported and
read back by the other tools' own readers (ASE's extended-XYZ reader, the gsd package's HOOMD
reader, MDAnalysis) and compared with the HDF5 file; and bad input refused with a clear message.
The particles have mass 1.5, so that ASE's velocities (momenta / masses) and masses are tested
against the file, not against defaults of 1; each frame's temperature (XYZ info, GSD log) against
numpy on the file's velocities (to 1e-12 relative: the sums run in another order).
Also `haff plot snapshot FILE`: the picture of the same files, as PNG and PDF.
Usage: export_formats.py HAFF WORKDIR"""
import os
import shutil
import subprocess
import sys
import warnings

import h5py
import numpy as np

warnings.simplefilter("ignore", DeprecationWarning)
import ase.io  # noqa: E402
import gsd.hoomd  # noqa: E402
import MDAnalysis  # noqa: E402
from snapshot_run import write_config  # noqa: E402

haff, work = sys.argv[1:3]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
config = os.path.join(work, "gas.toml")
write_config(config, N=200, seed=11, tau_max=4, snapshots=[0, 2, 4])
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def haff_run(*args):
    return subprocess.run([haff, *args], capture_output=True, text=True)


def run(name, *sets):
    out = os.path.join(work, name)
    args = ["run", config, "-o", out]
    for s in sets:
        args += ["--set", s]
    p = haff_run(*args)
    if p.returncode != 0:
        sys.exit(f"haff {' '.join(args)} exited {p.returncode}:\n{p.stderr}")
    return out


def wrap(x, L):
    """haff's wrap into [0, L): the same arithmetic, so the same doubles."""
    y = x - L * np.floor(x / L)
    return np.where(y < L, y, 0.0)


MASS = 1.5


def temperature(v, d):
    """T = m <|v - V|^2> / d of each frame, with numpy."""
    c = v - v.mean(axis=1, keepdims=True)
    return MASS * (c ** 2).sum(axis=2).mean(axis=1) / d


def stored(path):
    with h5py.File(path, "r") as f:
        a = f["particles/all"]
        return {k: a[p][()] for k, p in (("x", "position/value"), ("v", "velocity/value"),
                                         ("L", "box/edges/value"), ("time", "position/time"),
                                         ("tau", "position/tau"), ("step", "position/step"))}


def check_xyz(h5, d):
    s = stored(h5)
    p = haff_run("export", h5, "--format", "xyz")
    xyz = h5[:-3] + ".xyz"
    check(p.returncode == 0 and os.path.exists(xyz), f"export xyz ({d}D): {p.stderr}")
    frames = ase.io.read(xyz, index=":", format="extxyz")
    check(len(frames) == 3, f"ASE reads {len(frames)} frames from the {d}D XYZ file, expected 3")
    for i, atoms in enumerate(frames):
        L = s["L"][i]
        x = np.zeros((200, 3))
        x[:, :d] = wrap(s["x"][i], L)
        v = np.zeros((200, 3))
        v[:, :d] = s["v"][i]
        check(np.array_equal(atoms.get_positions(), x), f"{d}D XYZ frame {i}: positions")
        check(np.array_equal(atoms.arrays["velo"], v), f"{d}D XYZ frame {i}: velo column")
        # ASE's velocities are momenta / masses: m v rounded, divided by m, within an ulp of v.
        check(np.allclose(atoms.get_velocities(), v, rtol=4e-16, atol=0) and np.any(atoms.get_velocities() != 0),
              f"{d}D XYZ frame {i}: ASE velocities {atoms.get_velocities()[:2]} vs the file's {v[:2]}")
        check(np.all(atoms.get_masses() == MASS), f"{d}D XYZ frame {i}: ASE masses {atoms.get_masses()[:3]}")
        check(np.isclose(atoms.info["temperature"], temperature(s["v"], d)[i], rtol=1e-12, atol=0),
              f"{d}D XYZ frame {i}: temperature {atoms.info.get('temperature')}")
        check(len(atoms.info["velocity_moments"]) == 3, f"{d}D XYZ frame {i}: velocity moments")
        cell = np.diag(atoms.cell.array)
        check(np.array_equal(cell[:d], L) and np.count_nonzero(atoms.cell.array - np.diag(cell)) == 0,
              f"{d}D XYZ frame {i}: cell {atoms.cell.array}")
        check(list(atoms.pbc) == [True, True, d == 3], f"{d}D XYZ frame {i}: pbc {atoms.pbc}")
        check(atoms.info["Time"] == s["time"][i] and atoms.info["tau"] == s["tau"][i]
              and atoms.info["step"] == s["step"][i], f"{d}D XYZ frame {i}: time, tau, step {atoms.info}")
        check(np.all(atoms.arrays["radius"] == 0.5), f"{d}D XYZ frame {i}: radius sigma/2")
    # Existing files are kept unless --force.
    p = haff_run("export", h5, "--format", "xyz")
    check(p.returncode == 1 and "exists" in p.stderr, f"existing XYZ refused: {p.stderr}")
    check(haff_run("export", h5, "--format", "xyz", "--force").returncode == 0, "--force replaces")


def check_gsd(h5, d):
    s = stored(h5)
    out = os.path.join(work, f"out{d}.gsd")
    p = haff_run("export", h5, "--format", "gsd", "-o", out)
    check(p.returncode == 0, f"export gsd ({d}D): {p.stderr}")
    with gsd.hoomd.open(out, "rb") as t:
        check(len(t) == 3, f"gsd reads {len(t)} frames from the {d}D file, expected 3")
        for i, frame in enumerate(t):
            L = s["L"][i]
            x = np.zeros((200, 3), dtype=np.float32)
            x[:, :d] = (wrap(s["x"][i], L) - 0.5 * L).astype(np.float32)
            v = np.zeros((200, 3), dtype=np.float32)
            v[:, :d] = s["v"][i].astype(np.float32)
            image = np.zeros((200, 3), dtype=np.int32)
            image[:, :d] = np.floor(s["x"][i] / L)
            check(frame.particles.N == 200, f"{d}D GSD frame {i}: N")
            check(np.array_equal(frame.particles.position, x), f"{d}D GSD frame {i}: positions")
            check(np.array_equal(frame.particles.velocity, v), f"{d}D GSD frame {i}: velocities")
            check(np.array_equal(frame.particles.image, image), f"{d}D GSD frame {i}: images")
            box = np.array([*L, *([1.0] if d == 2 else []), 0, 0, 0], dtype=np.float32)
            check(np.array_equal(frame.configuration.box, box), f"{d}D GSD frame {i}: box {frame.configuration.box}")
            check(frame.configuration.dimensions == d, f"{d}D GSD frame {i}: dimensions")
            check(frame.configuration.step == s["step"][i], f"{d}D GSD frame {i}: step")
            check(frame.log["haff/time"][0] == s["time"][i] and frame.log["haff/tau"][0] == s["tau"][i],
                  f"{d}D GSD frame {i}: time and tau")
            check(frame.log["haff/collisions"][0] == s["step"][i], f"{d}D GSD frame {i}: collisions")
            check(np.isclose(frame.log["haff/temperature"][0], temperature(s["v"], d)[i], rtol=1e-12, atol=0),
                  f"{d}D GSD frame {i}: log temperature {frame.log['haff/temperature']}")
            check(np.isclose(frame.log["haff/kinetic_energy"][0], 0.5 * MASS * (s["v"][i] ** 2).sum(), rtol=1e-12,
                             atol=0), f"{d}D GSD frame {i}: kinetic energy")
            check(frame.log["haff/velocity_moments"].shape == (3,) and
                  frame.log["haff/sonine_coefficients"].shape == (2,), f"{d}D GSD frame {i}: vector logs")
            check(frame.particles.types == ["A"] and np.all(frame.particles.diameter == 1.0),
                  f"{d}D GSD frame {i}: types and diameters")
            check(np.all(frame.particles.mass == np.float32(MASS)), f"{d}D GSD frame {i}: masses")
    if d == 3:
        # MDAnalysis reads GSD too, also for files whose /observables it cannot (docs/output.md).
        u = MDAnalysis.Universe(out)
        check(len(u.trajectory) == 3, f"MDAnalysis reads {len(u.trajectory)} GSD frames")
        for i, ts in enumerate(u.trajectory):
            x = (wrap(s["x"][i], s["L"][i]) - 0.5 * s["L"][i]).astype(np.float32)
            check(np.array_equal(ts.positions, x), f"MDAnalysis GSD frame {i}: positions")
            check(np.array_equal(ts.dimensions[:3], s["L"][i].astype(np.float32)), f"MDAnalysis GSD frame {i}: box")


spheres = run("spheres.h5", f"system.mass={MASS}")
disks = run("disks.h5", "system.d=2", f"system.mass={MASS}")
for h5, d in ((spheres, 3), (disks, 2)):
    check_xyz(h5, d)
    check_gsd(h5, d)

# Pictures of the gas from the same files.
for h5, d in ((spheres, 3), (disks, 2)):
    stem = h5[:-3] + "_picture"
    p = haff_run("plot", "snapshot", h5, "-o", stem)
    check(p.returncode == 0, f"haff plot snapshot ({d}D): {p.stderr}")
    for ext, magic in (("png", b"\x89PNG"), ("pdf", b"%PDF")):
        f = stem + "." + ext
        check(os.path.exists(f) and os.path.getsize(f) > 5000 and open(f, "rb").read(4) == magic,
              f"haff plot snapshot ({d}D) wrote no {ext.upper()} {f}")

# Bad input: each refused with exit status 1 and a message naming the problem, no file written.
missing = os.path.join(work, "missing.h5")
p = haff_run("export", missing, "--format", "xyz")
check(p.returncode == 1 and "no such file" in p.stderr, f"missing file: {p.stderr}")
bare = run("bare.h5", "output.snapshots=[]")
p = haff_run("export", bare, "--format", "gsd")
check(p.returncode == 1 and "no particle snapshots" in p.stderr and "output.snapshots" in p.stderr,
      f"file without snapshots: {p.stderr}")
check(not os.path.exists(bare[:-3] + ".gsd"), "no GSD file after a refusal")
p = haff_run("plot", "snapshot", bare, "-o", os.path.join(work, "bare_picture"))
check(p.returncode == 1 and "no particle snapshots" in p.stderr, f"plot of a file without snapshots: {p.stderr}")
p = haff_run("plot", "snapshot", missing)
check(p.returncode == 1 and "no such file" in p.stderr, f"plot of a missing file: {p.stderr}")
p = haff_run("export", spheres, "--format", "pdb")
check(p.returncode == 1 and "--format" in p.stderr and "xyz, gsd, h5md" in p.stderr, f"unknown format: {p.stderr}")
p = haff_run("export", config, "--format", "xyz", "-o", os.path.join(work, "c.xyz"))
check(p.returncode == 1 and "gas.toml" in p.stderr, f"not an HDF5 file: {p.stderr}")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("haff export: XYZ and GSD read back by ASE, gsd and MDAnalysis, with each frame's observables: all passed")
