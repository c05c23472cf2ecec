#!/usr/bin/python3
"""The same seed gives the same ensemble result on 1 thread, 2 threads, as a job array merged by
`haff merge`, and, when haff is built
with MPI, 2 MPI ranks (with 1 and 2 threads each, and interrupted and resumed on 2 ranks): the
output files agree bit for bit in every observable, two-time function and snapshot.
Usage: run_parallel.py HAFF WORKDIR MPIEXEC|none"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from h5compare import differences  # noqa: E402

haff, work, mpiexec = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
cfg = os.path.join(work, "run.toml")
with open(cfg, "w") as f:
    f.write("""
[system]
N = 300
n = 0.03
seed = 11
[equilibration]
tau = 10.0
[production]
r = 0.85
tau_max = 20.0
[sampling]
observables = ["time", "temperature", "collision_rate", "velocity_moments", "pressure"]
two_time = ["velocity_autocorrelation", "mean_square_displacement"]
tau_w = [0.0, 5.0]
[sampling.histogram]
tau = [10.0]
bins = 10
[ensemble]
realisations = 5
[output]
snapshots = [20.0]
""")
failures = []
env = dict(os.environ)
# OpenMPI in a container, possibly as root, on a machine with fewer cores than ranks.
env.update({"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
            "OMPI_MCA_rmaps_base_oversubscribe": "1", "OMPI_MCA_btl_vader_single_copy_mechanism": "none"})


def run(name, threads, ranks=1, extra=(), expect=0):
    out = os.path.join(work, name + ".h5")
    cmd = [haff, "run", cfg, "-o", out, "--quiet", "--set", f"ensemble.threads={threads}", *extra]
    if ranks > 1:
        cmd = [mpiexec, "-np", str(ranks)] + cmd
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=120, env=env)
    if (p.returncode == 0) != (expect == 0):
        failures.append(f"{name}: exit {p.returncode}: {p.stderr}")
    return out


one = run("threads1", 1)
for name, threads, ranks in [("threads2", 2, 1)] + ([("ranks2", 1, 2), ("ranks2_threads2", 2, 2)]
                                                    if mpiexec != "none" else []):
    out = run(name, threads, ranks)
    if os.path.exists(one) and os.path.exists(out):
        d = differences(one, out)
        if d:
            failures.append(f"{name}: {d}")

# A job array: two runs over parts of the range, merged with `haff merge`.
parts = [run("part0", 1, extra=["--realisations", "0:2"]), run("part1", 1, extra=["--realisations", "2:5"])]
merged = os.path.join(work, "merged.h5")
p = subprocess.run([haff, "merge", merged, *parts], capture_output=True, text=True, timeout=120)
if p.returncode != 0:
    failures.append(f"haff merge: {p.stderr}")
elif differences(one, merged):
    failures.append(f"merged job array: {differences(one, merged)}")

if mpiexec != "none":
    # Interrupted on both ranks (each writes its own checkpoint file), resumed on 2 ranks.
    out = run("ranks2_resumed", 1, 2, ["--interrupt-after-events", "20000"], expect=130)
    base = out + ".checkpoint"
    for k in range(2):
        if not os.path.exists(f"{base}.rank{k}-of-2"):
            failures.append(f"no checkpoint {base}.rank{k}-of-2")
    p = subprocess.run([mpiexec, "-np", "2", haff, "run", "--resume", base, "--quiet"], capture_output=True,
                       text=True, timeout=120, env=env)
    if p.returncode != 0:
        failures.append(f"resume on 2 ranks: exit {p.returncode}: {p.stderr}")
    elif differences(one, out):
        failures.append(f"resumed on 2 ranks: {differences(one, out)}")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("1 thread, 2 threads, a merged job array" + (", 2 ranks" if mpiexec != "none" else "") + ": identical results")
