#!/usr/bin/python3
"""Two runs never share an output or a checkpoint, and a finished result is never lost:
  - while one `haff run -o same.h5` runs, a second one to the same path (another seed) refuses at
    once, naming the path and the process holding it; the first writes its own result;
  - the same for two runs sharing only the checkpoint path;
  - a file that appears at the output path during a run (written by some other program) is not
    replaced: the finished result is kept under the name the message gives;
  - stray ".<name>.partial-*" temporaries left next to the output and the checkpoint by a killed
    process are removed by the next run of that output.
Usage: concurrent_runs.py HAFF WORKDIR"""
import glob
import os
import subprocess
import sys
import time
import tomllib

import h5py

from common import Checks, fresh_dir, run, write_config

haff, work = sys.argv[1:3]
fresh_dir(work)
c = Checks("concurrent_runs")
first = write_config(os.path.join(work, "a.toml"), seed=1, tau_max=60.0, realisations=2)
second = write_config(os.path.join(work, "b.toml"), seed=2, tau_max=60.0, realisations=2)


def start(*args):
    """Starts a run and returns it once it reports progress (it holds its paths by then)."""
    p = subprocess.Popen([haff, "run", *args, "--progress-interval", "0.1"], stderr=subprocess.PIPE, text=True)
    for line in p.stderr:
        if " done " in line:
            return p
    c.check(False, f"the run {args} ended before its first progress report")
    return p


def seed_of(path):
    with h5py.File(path, "r") as f:
        return tomllib.loads(f["parameters/config_toml"][()].decode())["system"]["seed"]


# 1. The same output path.
same = os.path.join(work, "same.h5")
p = start(first, "-o", same)
status, out, err, seconds = run(haff, "run", second, "-o", same, "--quiet", timeout=30)
c.check(status == 1 and "in use by another haff run" in err and str(p.pid) in err,
        f"a second run to the same output: status {status} (want 1, naming process {p.pid}): {err}")
c.check(seconds < 10, f"the second run must refuse at once, took {seconds:.1f} s")
p.stderr.read()
c.check(p.wait(timeout=300) == 0, "the first run must finish")
if c.check(os.path.exists(same), "the first run's output is missing"):
    c.check(seed_of(same) == 1, "the output must be the first run's (seed 1)")
c.check(not glob.glob(os.path.join(work, ".same.h5*")), f"files left: {glob.glob(os.path.join(work, '.same.h5*'))}")

# 2. Different outputs, the same checkpoint path.
shared = os.path.join(work, "shared.checkpoint")
p = start(first, "-o", os.path.join(work, "one.h5"), "--set", f"checkpoint.path=\"{shared}\"")
status, out, err, seconds = run(haff, "run", second, "-o", os.path.join(work, "two.h5"), "--quiet", "--set",
                                f"checkpoint.path=\"{shared}\"", timeout=30)
c.check(status == 1 and "checkpoint.path" in err and "in use by another haff run" in err,
        f"a second run with the same checkpoint path: status {status}: {err}")
p.stderr.read()
c.check(p.wait(timeout=300) == 0, "the first run (shared checkpoint) must finish")

# 3. A file appears at the output path while the run works: the result is kept aside.
taken = os.path.join(work, "taken.h5")
p = start(first, "-o", taken)
with open(taken, "w") as f:
    f.write("written by another program\n")
rest = p.stderr.read()
status = p.wait(timeout=300)
c.check(status == 1 and "kept as" in rest, f"output path taken during the run: status {status}: {rest}")
with open(taken) as f:
    c.check(f.read() == "written by another program\n", "the other program's file must not be replaced")
kept = [w.rstrip(".,;:") for w in rest.split() if ".kept-" in w]
if c.check(len(kept) == 1 and os.path.exists(kept[0]), f"the message must name the kept result: {rest}"):
    c.check(seed_of(kept[0]) == 1, "the kept file must be the finished result")
    c.check(not os.path.basename(kept[0]).startswith("."), "the kept result must not be a hidden temporary")

# 4. Stray temporaries of killed runs are removed by the next run of the same output.
stray_out = os.path.join(work, "stray.h5")
strays = [os.path.join(work, ".stray.h5.checkpoint.partial-999999-0"),
          os.path.join(work, ".stray.h5.partial-999999-3")]
for s in strays:
    with open(s, "w") as f:
        f.write("left by a killed run\n")
short = write_config(os.path.join(work, "short.toml"), tau_max=6.0, realisations=1)
status, out, err, _ = run(haff, "run", short, "-o", stray_out, "--quiet")
c.check(status == 0, f"run next to stray temporaries: {err}")
for s in strays:
    c.check(not os.path.exists(s), f"stray temporary {os.path.basename(s)} was not removed")

c.finish("concurrent runs refuse at once, results are kept, stray temporaries are removed")
