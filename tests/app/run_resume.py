#!/usr/bin/python3
"""`haff run` interrupted and resumed gives the same output file content as an uninterrupted run:
interrupted at a reproducible point (the test hook --interrupt-after-events), by SIGINT and by
SIGTERM (twice in one run), each time resumed with `haff run --resume`. Also: an interrupted run
leaves no output file, the checkpoint is removed once the output is written, and a fresh run
refuses to start over an existing output or checkpoint without --force.
Usage: run_resume.py HAFF WORKDIR"""
import glob
import os
import shutil
import signal
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from h5compare import differences  # noqa: E402

haff, work = sys.argv[1:3]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
cfg = os.path.join(work, "run.toml")
with open(cfg, "w") as f:
    f.write("""
[system]
N = 3000
n = 0.03
seed = 7
[equilibration]
tau = 20.0
[production]
r = 0.9
tau_max = 40.0
[sampling]
observables = ["time", "temperature", "collision_rate", "velocity_moments", "pressure"]
two_time = ["velocity_autocorrelation", "mean_square_displacement"]
tau_w = [0.0, 10.0]
[sampling.t]
spacing = "linear"
start = 0.0
stop = 100.0
points = 11
[sampling.lag]
spacing = "linear"
start = 0.0
points = 21
[sampling.histogram]
tau = [0.0, 40.0]
bins = 20
[ensemble]
realisations = 4
threads = 2
[output]
snapshots = [5.0, 40.0]
""")
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def path(name):
    return os.path.join(work, name)


def haff_run(*args):
    return subprocess.run([haff, "run", *args], capture_output=True, text=True, timeout=120)


def interrupt_with(sig, args):
    """Starts haff run, waits for its first progress report and sends `sig`; returns (status, stderr)."""
    p = subprocess.Popen([haff, "run", *args, "--progress-interval", "0.1"], stderr=subprocess.PIPE, text=True)
    lines = []
    for line in p.stderr:
        lines.append(line)
        if " done " in line:
            p.send_signal(sig)
            break
    else:
        failures.append(f"{sig.name}: the run ended before its first progress report; it must run longer for this "
                        "test to interrupt it")
    lines.extend(p.stderr.readlines())
    return p.wait(timeout=120), "".join(lines)


reference = haff_run(cfg, "-o", path("reference.h5"), "--quiet")
check(reference.returncode == 0, f"reference run failed: {reference.stderr}")

# 1. The test hook: an interrupt after a fixed number of events.
out = path("hook.h5")
p = haff_run(cfg, "-o", out, "--quiet", "--interrupt-after-events", "400000")
check(p.returncode == 130, f"hook: exit {p.returncode} (want 130): {p.stderr}")
check("haff run --resume" in p.stderr, f"hook: no resume hint: {p.stderr}")
check(not os.path.exists(out), "hook: an interrupted run left an output file")
check(not glob.glob(path(".hook.h5.partial*")), "hook: a temporary output file was left behind")
check(os.path.exists(out + ".checkpoint"), "hook: no checkpoint")
p = haff_run(cfg, "-o", out, "--quiet")
check(p.returncode == 1 and "--resume" in p.stderr, f"a fresh run over a checkpoint must refuse: {p.stderr}")
p = haff_run("--resume", out + ".checkpoint", "--quiet", "--json")
check(p.returncode == 0, f"hook resume: exit {p.returncode}: {p.stderr}")
check('"resumed":true' in p.stdout, f"hook resume: JSON {p.stdout}")
check(not os.path.exists(out + ".checkpoint"), "hook: the checkpoint outlived the output")
if os.path.exists(out):
    check(differences(path("reference.h5"), out) == [], f"hook: {differences(path('reference.h5'), out)}")

# 2. SIGINT, resumed.
out = path("sigint.h5")
status, err = interrupt_with(signal.SIGINT, [cfg, "-o", out])
check(status == 130, f"SIGINT: exit {status}: {err}")
check("checkpoint written" in err, f"SIGINT: {err}")
p = haff_run("--resume", out + ".checkpoint", "--quiet")
check(p.returncode == 0, f"SIGINT resume: {p.stderr}")
if os.path.exists(out):
    check(differences(path("reference.h5"), out) == [], f"SIGINT: {differences(path('reference.h5'), out)}")

# 3. SIGTERM, twice: the resumed run is interrupted again.
out = path("sigterm.h5")
status, err = interrupt_with(signal.SIGTERM, [cfg, "-o", out])
check(status == 128 + signal.SIGTERM, f"SIGTERM: exit {status}: {err}")
status, err = interrupt_with(signal.SIGTERM, ["--resume", out + ".checkpoint"])
check(status in (0, 128 + signal.SIGTERM), f"SIGTERM resume: exit {status}: {err}")
if status != 0:
    p = haff_run("--resume", out + ".checkpoint", "--quiet")
    check(p.returncode == 0, f"SIGTERM second resume: {p.stderr}")
if os.path.exists(out):
    check(differences(path("reference.h5"), out) == [], f"SIGTERM: {differences(path('reference.h5'), out)}")

# 4. No overwriting without --force; --force replaces.
p = haff_run(cfg, "-o", path("reference.h5"), "--quiet")
check(p.returncode == 1 and "exists" in p.stderr and "--force" in p.stderr, f"overwrite refused: {p.stderr}")
p = haff_run(cfg, "-o", path("reference.h5"), "--quiet", "--force", "--set", "ensemble.realisations=1")
check(p.returncode == 0, f"--force: {p.stderr}")
p = haff_run("--resume", path("none.checkpoint"), "--set", "production.r=0.5")
check(p.returncode == 1 and "--resume" in p.stderr, f"--resume with --set must be refused: {p.stderr}")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("interrupted and resumed runs reproduce the uninterrupted output")
