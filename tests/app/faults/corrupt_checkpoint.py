#!/usr/bin/python3
"""A damaged checkpoint is refused, never resumed into wrong results, and left as it is:
  - bytes flipped on disk in an unfinished realisation's positions, velocities or collision times,
    or in a finished realisation's snapshot (the checksums catch them);
  - values rewritten through HDF5 (checksums then still match): a position outside the box, two
    particles on top of each other, a velocity that is not finite (the state checks catch them).
Each resume must exit with 1, say what is damaged, and leave the checkpoint byte for byte as it
was; the intact checkpoint resumes to the uninterrupted result.
Usage: corrupt_checkpoint.py HAFF WORKDIR"""
import os
import shutil
import sys

import h5py
import numpy as np

from common import Checks, differences, fresh_dir, run, write_config

haff, work = sys.argv[1:3]
fresh_dir(work)
c = Checks("corrupt_checkpoint")
cfg = write_config(os.path.join(work, "run.toml"), tau_max=20.0, realisations=2)
reference = os.path.join(work, "reference.h5")
status, _, err, _ = run(haff, "run", cfg, "-o", reference, "--quiet")
c.check(status == 0, f"reference run: {err}")

# Interrupted once realisation 0 (which takes the snapshot) has finished and realisation 1 runs.
out = os.path.join(work, "r.h5")
status, _, err, _ = run(haff, "run", cfg, "-o", out, "--quiet", "--interrupt-after-events", "650000")
c.check(status == 130, f"interrupted run: status {status}: {err}")
intact = out + ".checkpoint"
with h5py.File(intact, "r") as f:
    flight = [int(k) for k in f["arrays/in_flight/realisations"][()]]
    c.check(flight == [1], f"realisation 1 should be in flight, found {flight}")
    c.check("arrays/snapshots/0/position" in f, "the finished realisation's snapshot should be in the checkpoint")
base = "arrays/in_flight/1/state/"
# A copy to damage from: a damaged checkpoint that resumed would write r.h5 and remove the
# checkpoint at its configured path.
backup = os.path.join(work, "intact.backup")
shutil.copyfile(intact, backup)


def data_offset(path, name):
    """Byte offset and size in the file of a dataset's data (its first chunk, or its contiguous data)."""
    with h5py.File(path, "r") as f:
        ds = f[name]
        if ds.chunks is not None:
            info = ds.id.get_chunk_info(0)
            return info.byte_offset, info.size
        return ds.id.get_offset(), ds.id.get_storage_size()


def flip(path, name):
    offset, size = data_offset(path, name)
    with open(path, "r+b") as f:
        f.seek(offset + size // 2)
        byte = f.read(1)
        f.seek(offset + size // 2)
        f.write(bytes([byte[0] ^ 0x5A]))


def edit(path, name, change):
    with h5py.File(path, "r+") as f:
        values = f[name][()]
        change(values)
        f[name][...] = values


def overlap(path):
    with h5py.File(path, "r+") as f:
        for entry in ("particles/position", "particles/velocity", "particles/local_time"):
            v = f[base + entry][()]
            width = v.size // f[base + "particles/local_time"].size
            v[width:2 * width] = v[0:width]  # particle 1 where particle 0 is
            f[base + entry][...] = v


def nan_velocity(values):
    values[7] = np.nan


def outside(values):
    values[0] = -0.05


cases = [
    ("flipped bytes in the positions", lambda p: flip(p, base + "particles/position"), ["damaged"]),
    ("flipped bytes in the velocities", lambda p: flip(p, base + "particles/velocity"), ["damaged"]),
    ("flipped bytes in the collision times", lambda p: flip(p, base + "events/collision_time"), ["damaged"]),
    ("flipped bytes in the finished snapshot", lambda p: flip(p, "arrays/snapshots/0/position"), ["damaged"]),
    ("a position outside the box", lambda p: edit(p, base + "particles/position", outside),
     ["outside the box", "realisation 1"]),
    ("two particles overlapping", overlap, ["overlap", "realisation 1"]),
    ("a velocity that is not finite", lambda p: edit(p, base + "particles/velocity", nan_velocity),
     ["velocity", "nan"]),
]
for k, (what, damage, words) in enumerate(cases):
    copy = os.path.join(work, f"damaged{k}.checkpoint")
    shutil.copyfile(backup, copy)
    damage(copy)
    with open(copy, "rb") as f:
        before = f.read()
    status, _, err, _ = run(haff, "run", "--resume", copy, "--quiet")
    c.check(status == 1, f"{what}: resume status {status} (want 1): {err.strip()}")
    for w in words:
        c.check(w in err, f"{what}: the message should contain {w!r}: {err.strip()}")
    c.check(not os.path.exists(out), f"{what}: an output was written")
    if os.path.exists(out):
        os.remove(out)
    with open(copy, "rb") as f:
        c.check(f.read() == before, f"{what}: the checkpoint was changed")

shutil.copyfile(backup, intact)
status, _, err, _ = run(haff, "run", "--resume", intact, "--quiet")
c.check(status == 0, f"the intact checkpoint must resume: {err}")
if os.path.exists(out):
    c.check(differences(reference, out) == [], f"resumed result: {differences(reference, out)}")

c.finish("damaged checkpoints are refused and left untouched; the intact one resumes exactly")
