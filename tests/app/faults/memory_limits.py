#!/usr/bin/python3
"""The memory check counts the process's own limits, not only the machine's memory: under an
address-space limit (ulimit -v, RLIMIT_AS) or a data limit (ulimit -d, RLIMIT_DATA) that the run's
estimate does not fit in, `haff run` refuses before any work (exit 1, naming the limit and the keys
that drive the estimate) instead of ending with a bare std::bad_alloc, and `--check` warns; a
small run under the same limits runs.
Usage: memory_limits.py HAFF WORKDIR"""
import os
import resource
import subprocess
import sys

from common import Checks, fresh_dir

haff, work = sys.argv[1:3]
fresh_dir(work)
c = Checks("memory_limits")
GB = 1 << 30
cfg = os.path.join(work, "big.toml")
# About 2 GB of particles (the estimate's largest part), far more than the limits below leave.
with open(cfg, "w") as f:
    f.write("""
[system]
N = 8000000
n = 0.02
seed = 1
[equilibration]
tau = 1.0
[production]
r = 0.9
tau_max = 1.0
[sampling]
observables = ["time", "temperature"]
[ensemble]
realisations = 1
threads = 1
""")
small = os.path.join(work, "small.toml")
with open(small, "w") as f:
    f.write(open(cfg).read().replace("N = 8000000", "N = 200"))


def limited(kind, limit, *args):
    p = subprocess.run([haff, "run", *args], capture_output=True, text=True, timeout=120, cwd=work,
                       preexec_fn=lambda: resource.setrlimit(kind, (limit, limit)))
    return p.returncode, p.stderr


for kind, name, flag in ((resource.RLIMIT_AS, "address space", "ulimit -v"),
                         (resource.RLIMIT_DATA, "data", "ulimit -d")):
    status, err = limited(kind, GB, cfg, "-o", os.path.join(work, "big.h5"), "--quiet")
    c.check(status == 1, f"{name} limit: status {status} (want 1): {err}")
    c.check(flag in err and "system.N" in err, f"{name} limit: the refusal must name {flag} and the keys: {err}")
    c.check("bad_alloc" not in err, f"{name} limit: a bare std::bad_alloc: {err}")
    c.check(not os.path.exists(os.path.join(work, "big.h5")), f"{name} limit: no output may appear")
    status, err = limited(kind, GB, cfg, "--check")
    c.check(status == 0 and "warning" in err and flag in err, f"{name} limit: --check must warn: {status}: {err}")
    status, err = limited(kind, GB, small, "-o", os.path.join(work, f"small-{kind}.h5"), "--quiet")
    c.check(status == 0, f"{name} limit: a small run must still run: status {status}: {err}")
c.finish("the memory check counts ulimit -v and ulimit -d")
