#!/usr/bin/python3
"""A full disk is reported as such, nothing crashes, the checkpoint stays, and the run resumes
once there is space. On a small tmpfs mounted by this test (it needs root; without permission to
mount it skips, exit 77, saying so): a run is interrupted there with its checkpoint, the disk is
then filled so that the output (with particle snapshots) cannot be written, and the resume must
fail with "No space left on device", exit with 1 (no signal), leave the checkpoint byte for byte,
and, once space is free again, resume to the uninterrupted result.
Usage: disk_full.py HAFF WORKDIR"""
import os
import subprocess
import sys

from common import Checks, differences, fresh_dir, run

haff, work = sys.argv[1:3]
fresh_dir(work)
c = Checks("disk_full")
cfg = os.path.join(work, "run.toml")
with open(cfg, "w") as f:
    f.write("""
[system]
N = 4000
n = 0.03
seed = 3
[equilibration]
tau = 5.0
[production]
r = 0.9
tau_max = 10.0
[sampling]
observables = ["time", "temperature"]
[ensemble]
realisations = 2
[output]
snapshots = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]
""")
reference = os.path.join(work, "reference.h5")
status, _, err, _ = run(haff, "run", cfg, "-o", reference, "--quiet")
c.check(status == 0, f"reference run: {err}")

disk = os.path.join(work, "disk")
os.makedirs(disk)
mount = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=8m", "tmpfs", disk], capture_output=True, text=True)
if mount.returncode != 0:
    print(f"SKIP: cannot mount a tmpfs here ({mount.stderr.strip() or 'mount refused'}); this test needs root "
          "and permission to mount")
    sys.exit(77)
try:
    out = os.path.join(disk, "r.h5")
    checkpoint = out + ".checkpoint"
    status, _, err, _ = run(haff, "run", cfg, "-o", out, "--quiet", "--interrupt-after-events", "150000")
    c.check(status == 130 and os.path.exists(checkpoint), f"interrupted run on the tmpfs: status {status}: {err}")
    with open(checkpoint, "rb") as f:
        before = f.read()
    # Fill the disk but for about 60 kB: the probe and the lock fit, the output does not.
    stat = os.statvfs(disk)
    free = stat.f_bavail * stat.f_frsize
    with open(os.path.join(disk, "filler"), "wb") as f:
        f.write(b"\0" * max(0, free - 60_000))
    status, _, err, _ = run(haff, "run", "--resume", checkpoint, "--quiet")
    c.check(status == 1, f"resume on a full disk: status {status} (want 1; negative or > 128 is a crash): {err}")
    c.check("No space left on device" in err, f"the message must say the disk is full: {err}")
    c.check("gave no reason" not in err, f"HDF5's reason must be given: {err}")
    c.check(not os.path.exists(out), "no output may appear on a full disk")
    c.check(os.path.exists(checkpoint), "the checkpoint must stay")
    if os.path.exists(checkpoint):
        with open(checkpoint, "rb") as f:
            c.check(f.read() == before, "the checkpoint must be unchanged")
    leftovers = [n for n in os.listdir(disk) if n not in ("filler", "r.h5.checkpoint")]
    c.check(leftovers == [], f"files left on the full disk: {leftovers}")
    os.remove(os.path.join(disk, "filler"))
    status, _, err, _ = run(haff, "run", "--resume", checkpoint, "--quiet")
    c.check(status == 0, f"resume once space is free: status {status}: {err}")
    if os.path.exists(out):
        c.check(differences(reference, out) == [], f"resumed result: {differences(reference, out)}")
finally:
    subprocess.run(["umount", disk])

c.finish("a full disk is reported, the checkpoint stays, and the run resumes once space is free")
