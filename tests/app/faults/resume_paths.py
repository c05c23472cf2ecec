#!/usr/bin/python3
"""A resume writes where the interrupted run would have, whatever the working directory, and
replaces and removes the checkpoint it was given, not whatever file checkpoint.path names from
there:
  - a run interrupted in a/ with `-o o.h5`, resumed from b/ as `--resume ../a/o.h5.checkpoint`,
    writes a/o.h5 (equal to the uninterrupted run), removes a/o.h5.checkpoint, and leaves b/ and
    another run's checkpoint b/o.h5.checkpoint untouched;
  - the same with the output and checkpoint in a subdirectory (`-o out/o.h5`);
  - a checkpoint renamed before resuming is the one continued and removed at the end;
  - a checkpoint that does not record where its output goes (written before haff recorded it,
    simulated here by deleting that record) is resumed the same way from the configuration's
    relative paths.
Usage: resume_paths.py HAFF WORKDIR"""
import os
import sys

import h5py

from common import Checks, differences, fresh_dir, run, write_config

haff, work = sys.argv[1:3]
fresh_dir(work)
c = Checks("resume_paths")
cfg = write_config(os.path.join(work, "run.toml"), seed=4, tau_max=8.0, realisations=2)
reference = os.path.join(work, "reference.h5")
status, _, err, _ = run(haff, "run", cfg, "-o", reference, "--quiet")
c.check(status == 0, f"reference run: {err}")


def interrupted(directory, output):
    os.makedirs(directory, exist_ok=True)
    status, _, err, _ = run(haff, "run", cfg, "-o", output, "--quiet", "--interrupt-after-events", "30000",
                            cwd=directory)
    checkpoint = os.path.join(directory, output + ".checkpoint")
    c.check(status == 130 and os.path.exists(checkpoint), f"interrupted run in {directory}: status {status}: {err}")
    return checkpoint


def listing(directory):
    return sorted(os.listdir(directory))


def resumed(what, given, cwd, output, removed, untouched):
    """Resumes `given` from `cwd`; `output` must appear, `removed` go, `untouched` stay byte for byte."""
    before = {p: open(p, "rb").read() for p in untouched if c.check(os.path.exists(p), f"{what}: {p} is gone")}
    b_before = listing(cwd)
    status, _, err, _ = run(haff, "run", "--resume", given, "--quiet", cwd=cwd)
    c.check(status == 0, f"{what}: status {status}: {err}")
    c.check(os.path.exists(output), f"{what}: no output at {output}; {cwd} holds {listing(cwd)}")
    if os.path.exists(output):
        c.check(differences(reference, output) == [], f"{what}: {differences(reference, output)}")
    c.check(not os.path.exists(removed), f"{what}: the checkpoint resumed ({removed}) must be removed")
    for p, data in before.items():
        c.check(os.path.exists(p) and open(p, "rb").read() == data, f"{what}: {p} must be left as it was")
    c.check(listing(cwd) == b_before, f"{what}: the working directory changed: {b_before} -> {listing(cwd)}")


a, b = os.path.join(work, "a"), os.path.join(work, "b")
checkpoint_a = interrupted(a, "o.h5")
decoy = interrupted(b, "o.h5")  # another run's checkpoint, with the same relative name
resumed("from another directory", os.path.join("..", "a", "o.h5.checkpoint"), b, os.path.join(a, "o.h5"),
        checkpoint_a, [decoy])

sub = os.path.join(work, "sub")
checkpoint_sub = interrupted(sub, os.path.join("out", "o.h5"))
resumed("output in a subdirectory", os.path.join("sub", "out", "o.h5.checkpoint"), work,
        os.path.join(sub, "out", "o.h5"), checkpoint_sub, [decoy])

ren = os.path.join(work, "renamed")
checkpoint_ren = interrupted(ren, "o.h5")
saved = os.path.join(ren, "saved.checkpoint")
os.rename(checkpoint_ren, saved)
resumed("a renamed checkpoint", saved, b, os.path.join(ren, "o.h5"), saved, [decoy])
left = [n for n in listing(ren) if n != "o.h5"]
c.check(left == [], f"a renamed checkpoint: files left next to the output: {left}")

old = os.path.join(work, "old")
checkpoint_old = interrupted(old, os.path.join("out", "o.h5"))
with h5py.File(checkpoint_old, "a") as f:
    if "values/output_from_checkpoint" in f:
        del f["values/output_from_checkpoint"]
resumed("a checkpoint without the output's place", os.path.join("..", "old", "out", "o.h5.checkpoint"), b,
        os.path.join(old, "out", "o.h5"), checkpoint_old, [decoy])

c.finish("resumed runs write next to their checkpoint and remove only the checkpoint they continued")
