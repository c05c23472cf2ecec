"""Helpers of the fault-injection tests: a work directory, `haff run` with a time limit, and a
list of failed checks reported at the end."""
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from h5compare import differences  # noqa: E402,F401

# A small free-cooling run used by several tests: about a second per realisation on one core.
SMALL_CONFIG = """
[system]
N = 2000
n = 0.03
seed = {seed}
[equilibration]
tau = 20.0
[production]
r = 0.9
tau_max = {tau_max}
[sampling]
observables = ["time", "temperature", "velocity_moments"]
tau_w = [0.0, 5.0]
[sampling.lag]
spacing = "linear"
start = 0.0
points = 11
[ensemble]
realisations = {realisations}
threads = 1
[output]
snapshots = [5.0]
"""


class Checks:
    def __init__(self, name):
        self.name = name
        self.failures = []

    def check(self, condition, what):
        if not condition:
            self.failures.append(what)
        return condition

    def finish(self, success):
        if self.failures:
            print(f"{self.name}: {len(self.failures)} failed check(s):")
            print("\n".join("  - " + f for f in self.failures))
            sys.exit(1)
        print(success)


def fresh_dir(path):
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def write_config(path, seed=1, tau_max=20.0, realisations=2):
    with open(path, "w") as f:
        f.write(SMALL_CONFIG.format(seed=seed, tau_max=tau_max, realisations=realisations))
    return path


def run(haff, *args, timeout=120, cwd=None):
    """`haff ARGS`; returns (status, stdout, stderr, seconds). A run that outlives `timeout` is
    killed and reported with status None."""
    start = time.monotonic()
    try:
        p = subprocess.run([haff, *args], capture_output=True, text=True, timeout=timeout, cwd=cwd)
        return p.returncode, p.stdout, p.stderr, time.monotonic() - start
    except subprocess.TimeoutExpired as e:
        err = e.stderr.decode() if isinstance(e.stderr, bytes) else (e.stderr or "")
        return None, "", err, time.monotonic() - start
