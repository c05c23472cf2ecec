#!/usr/bin/python3
"""Sizes that cannot fit in memory fail at once, before any allocation, with the memory estimate
and the keys that drive it (sizes that no memory would make runnable with the limit they break); `--check` prints the estimate; a signal during set-up ends the run
with a checkpoint instead of being ignored.
Usage: huge_sizes.py HAFF CONFIG WORKDIR"""
import os
import signal
import subprocess
import sys
import time

from common import Checks, fresh_dir, run

haff, config, work = sys.argv[1:4]
fresh_dir(work)
c = Checks("huge_sizes")

# Each with the words its refusal must hold: the memory estimate naming the key, or, for sizes no
# memory would make runnable, the limit itself (the solvers count particles in 32 bits; a run of
# 10^12 realisations never finishes).
MEMORY = ("memory", "available")
huge = [
    (["--set", "system.N=1000000000000"], "system.N", ("2^31",)),
    (["--set", "system.N=1000000000000", "--set", "system.solver=\"dsmc\""], "system.N", ("2^31",)),
    (["--set", "system.N=1e12"], "system.N", ("2^31",)),
    (["--set", "sampling.histogram.tau=[0.0]", "--set", "sampling.histogram.bins=1000000000000"],
     "sampling.histogram.bins", MEMORY),
    (["--set", "system.N=1000000000"], "system.N", MEMORY),
    (["--set", "ensemble.realisations=1e12"], "ensemble.realisations", ("can ever finish",)),
    (["--set", "sampling.tau.points=1e12"], "sampling.tau.points", MEMORY),
    (["--set", "sampling.lag.points=2000000000"], "sampling.lag.points", MEMORY),
]
for k, (sets, key, words) in enumerate(huge):
    out = os.path.join(work, f"huge{k}.h5")
    status, _, err, seconds = run(haff, "run", config, *sets, "-o", out, "--quiet", timeout=30)
    what = " ".join(sets)
    if status is None:
        c.check(False, f"{what}: still running after 30 s")
        continue
    c.check(status == 1, f"{what}: status {status} (want 1): {err.strip()[-300:]}")
    c.check(key in err and all(w in err for w in words),
            f"{what}: the message should name {key} and say {words}: {err.strip()[-300:]}")
    c.check("bad_alloc" not in err, f"{what}: {err.strip()[-200:]}")
    c.check(seconds < 10, f"{what}: took {seconds:.1f} s to fail (want at once)")
    c.check(not os.path.exists(out + ".checkpoint"), f"{what}: a checkpoint was written")

# --check prints the estimate (on stderr; stdout stays the configuration).
status, out, err, _ = run(haff, "run", config, "--check")
c.check(status == 0 and "memory estimate: about" in err and "[system]" in out, f"--check: {status}: {err}")
status, out, err, _ = run(haff, "run", config, "--check", "--set", "system.N=1000000000")
c.check(status == 0 and "does not fit" in err and "system.N" in err, f"--check of a huge N: {status}: {err}")

# A signal early in the run, while the initial state of 3x10^5 spheres is being built, is honoured:
# the run stops with the signal's status instead of running on (a realisation still building its
# state stops once it is built, a fraction of a second here; 30 s allows for a loaded machine).
for sig in (signal.SIGINT, signal.SIGTERM):
    out = os.path.join(work, f"setup_{sig.name}.h5")
    p = subprocess.Popen([haff, "run", config, "--set", "system.N=300000", "--set", "ensemble.realisations=1",
                          "-o", out, "--quiet"], stderr=subprocess.PIPE, text=True)
    time.sleep(0.3)
    sent = time.monotonic()
    p.send_signal(sig)
    try:
        status = p.wait(timeout=60)
        waited = time.monotonic() - sent
    except subprocess.TimeoutExpired:
        p.kill()
        status, waited = None, 60.0
    err = p.stderr.read()
    c.check(status == 128 + sig, f"{sig.name} during set-up: status {status} (want {128 + sig}): {err.strip()}")
    c.check(waited < 30, f"{sig.name} during set-up: took {waited:.1f} s to stop")
    c.check(not os.path.exists(out), f"{sig.name} during set-up: an output was written")

c.finish("huge sizes fail at once with the memory estimate; signals are honoured in set-up")
