#!/usr/bin/python3
"""kill -9 at random moments: a run of several seconds with a checkpoint every 0.3 s is killed at least 10 times,
each time at a moment drawn from a fixed-seed generator, and continued (with --resume when a
checkpoint was left, afresh with --force when it was killed before its first one); the final file
must equal the uninterrupted run's bit for bit, and no stray temporary may be left.
Usage: kill_loop.py HAFF WORKDIR"""
import glob
import os
import random
import signal
import subprocess
import sys
import time

from common import Checks, differences, fresh_dir, run

haff, work = sys.argv[1:3]
fresh_dir(work)
c = Checks("kill_loop")
cfg = os.path.join(work, "run.toml")
with open(cfg, "w") as f:
    f.write("""
[system]
N = 2000
n = 0.03
seed = 11
[equilibration]
tau = 20.0
[production]
r = 0.9
tau_max = 600.0
[sampling]
observables = ["time", "temperature", "velocity_moments"]
two_time = ["velocity_autocorrelation", "mean_square_displacement"]
tau_w = [0.0, 10.0]
[sampling.lag]
spacing = "linear"
start = 0.0
points = 11
[ensemble]
realisations = 4
threads = 1
[output]
snapshots = [10.0, 150.0]
[checkpoint]
interval = 0.3
""")
reference = os.path.join(work, "reference.h5")
start = time.monotonic()
status, _, err, _ = run(haff, "run", cfg, "-o", reference, "--quiet")
uninterrupted = time.monotonic() - start
c.check(status == 0, f"reference run: {err}")

out = os.path.join(work, "killed.h5")
checkpoint = out + ".checkpoint"
rng = random.Random(2024)
kills, attempts, finished = 0, 0, False
while not finished and attempts < 40:
    attempts += 1
    args = ["--resume", checkpoint] if os.path.exists(checkpoint) else [cfg, "-o", out, "--force"]
    p = subprocess.Popen([haff, "run", *args, "--quiet"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    if kills < 10:
        time.sleep(rng.uniform(0.05, 0.8))
        if p.poll() is None:
            p.send_signal(signal.SIGKILL)
            kills += 1
    status = p.wait(timeout=120)
    err = p.stderr.read().decode()
    if status == 0:
        finished = True
    else:
        c.check(status == -signal.SIGKILL, f"attempt {attempts}: status {status}: {err}")
c.check(kills >= 10, f"only {kills} kills before the run finished")
c.check(finished, f"the run did not finish after {attempts} attempts")
if finished:
    c.check(differences(reference, out) == [], f"after {kills} kills: {differences(reference, out)}")
c.check(not os.path.exists(checkpoint), "the checkpoint outlived the output")
left = glob.glob(os.path.join(work, ".killed.h5*"))
c.check(left == [], f"stray files left: {left}")
print(f"{kills} kills in {attempts} attempts; the uninterrupted run takes {uninterrupted:.1f} s")
c.finish("runs killed with SIGKILL at random moments resume to the uninterrupted result bit for bit")
