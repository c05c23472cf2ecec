#!/usr/bin/python3
"""A signal has an answer in every phase of `haff run` (app/commands/run_signals.hpp), and no
finished work is lost to one:
  - SIGINT/SIGTERM during the equilibration and during production write a checkpoint, say how to
    resume, and the resumed run equals the uninterrupted one bit for bit;
  - SIGTERM during set-up says that nothing was saved and leaves no file;
  - SIGTERM or SIGINT during the final write is deferred: the output is completed (equal to the
    uninterrupted run), the checkpoint and every temporary and lock file are removed;
  - SIGHUP checkpoints like SIGTERM, unless it was ignored at start (nohup), when the run goes on;
  - SIGXCPU (a CPU-time limit, ulimit -t) checkpoints;
  - a reader of stderr that went away (SIGPIPE) costs the progress lines, not the run;
  - `haff merge` ended by SIGTERM or SIGINT while it writes leaves no temporary file.
Signals are raised at a known phase by the test hook `haff run --raise-signal PHASE:SIGNAL` (the
process raises the real signal itself at the first chunk of events of that phase, or just before
the final write), or sent from outside once the progress shows the phase, in a run whose phase
lasts minutes; nothing waits a fixed time.
Usage: signal_phases.py HAFF WORKDIR"""
import glob
import os
import resource
import signal
import subprocess
import sys

from common import Checks, differences, fresh_dir, run

haff, work = sys.argv[1:3]
fresh_dir(work)
c = Checks("signal_phases")

# About 27 chunks of 10^4 events in the equilibration and 3 in production: a fraction of a second.
CONFIG = """
[system]
N = 200
n = 0.02
seed = 5
[equilibration]
tau = {equilibration}
[production]
r = 0.9
tau_max = 20.0
[sampling]
observables = ["time", "temperature"]
two_time = ["velocity_autocorrelation"]
tau_w = [0.0, 1.0]
[ensemble]
realisations = 2
threads = 1
[output]
snapshots = [2.0]
"""


def config(name, equilibration=200.0):
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(CONFIG.format(equilibration=equilibration))
    return path


cfg = config("run.toml")
reference = os.path.join(work, "reference.h5")
status, _, err, _ = run(haff, "run", cfg, "-o", reference, "--quiet")
c.check(status == 0, f"reference run: {err}")


def leftovers(out):
    """Files next to `out` that a finished run must not leave (temporaries, locks, probes)."""
    d, name = os.path.split(out)
    return sorted(os.path.basename(p) for p in glob.glob(os.path.join(d, "." + name + "*")))


def interrupted_then_resumed(phase, sig, status_wanted):
    what = f"{sig} during {phase}"
    out = os.path.join(work, f"{phase}-{sig}.h5")
    checkpoint = out + ".checkpoint"
    status, _, err, _ = run(haff, "run", cfg, "-o", out, "--quiet", "--raise-signal", f"{phase}:{sig}")
    c.check(status == status_wanted, f"{what}: status {status} (want {status_wanted}): {err}")
    c.check(f"{sig} received" in err, f"{what}: the signal should be named at once: {err}")
    c.check(os.path.exists(checkpoint) and "checkpoint written" in err and f"--resume {checkpoint}" in err,
            f"{what}: a checkpoint and the way to resume: {err}")
    c.check(not os.path.exists(out), f"{what}: no output may be written")
    c.check(leftovers(out) == [] and leftovers(checkpoint) == [], f"{what}: files left: {leftovers(checkpoint)}")
    if not os.path.exists(checkpoint):
        return
    status, _, err, _ = run(haff, "run", "--resume", checkpoint, "--quiet")
    c.check(status == 0, f"{what}: resume: status {status}: {err}")
    if os.path.exists(out):
        c.check(differences(reference, out) == [], f"{what}: resumed result differs: {differences(reference, out)}")
    c.check(not os.path.exists(checkpoint), f"{what}: the checkpoint outlived the resumed run")


interrupted_then_resumed("equilibration", "SIGINT", 130)
interrupted_then_resumed("equilibration", "SIGTERM", 143)
interrupted_then_resumed("production", "SIGINT", 130)
interrupted_then_resumed("production", "SIGHUP", 129)
interrupted_then_resumed("production", "SIGXCPU", 152)

# Set-up: nothing to save, and the run says so.
out = os.path.join(work, "setup.h5")
status, _, err, _ = run(haff, "run", cfg, "-o", out, "--quiet", "--raise-signal", "setup:SIGTERM")
c.check(status == 143, f"SIGTERM during set-up: status {status} (want 143): {err}")
c.check("nothing was written" in err, f"SIGTERM during set-up: the message must say nothing was saved: {err}")
c.check(not os.path.exists(out) and not os.path.exists(out + ".checkpoint") and leftovers(out) == [],
        f"SIGTERM during set-up: files left: {leftovers(out)}")

# The final write: deferred, the output completed.
for sig in ("SIGTERM", "SIGINT"):
    out = os.path.join(work, f"output-{sig}.h5")
    status, _, err, _ = run(haff, "run", cfg, "-o", out, "--quiet", "--raise-signal", f"output:{sig}")
    c.check(status == 0, f"{sig} during the final write: status {status} (want 0, the output complete): {err}")
    c.check(f"{sig} received while the output is being written" in err and "is complete" in err,
            f"{sig} during the final write: the deferral must be said: {err}")
    c.check(os.path.exists(out) and differences(reference, out) == [],
            f"{sig} during the final write: the output must equal the uninterrupted run")
    c.check(not os.path.exists(out + ".checkpoint") and leftovers(out) == [] and leftovers(out + ".checkpoint") == [],
            f"{sig} during the final write: files left: {leftovers(out)} {leftovers(out + '.checkpoint')}")

# nohup: SIGHUP ignored at start stays ignored, and the run finishes.
out = os.path.join(work, "nohup.h5")
p = subprocess.run([haff, "run", cfg, "-o", out, "--quiet", "--raise-signal", "production:SIGHUP"],
                   capture_output=True, text=True, timeout=120,
                   preexec_fn=lambda: signal.signal(signal.SIGHUP, signal.SIG_IGN))
c.check(p.returncode == 0 and os.path.exists(out) and differences(reference, out) == [],
        f"SIGHUP ignored at start (nohup): the run must go on: status {p.returncode}: {p.stderr}")

# A signal from outside, during an equilibration that lasts minutes: the progress shows the phase.
long_cfg = config("long.toml", equilibration=1.0e6)
out = os.path.join(work, "outside.h5")
p = subprocess.Popen([haff, "run", long_cfg, "-o", out, "--progress-interval", "0.05"], stderr=subprocess.PIPE,
                     text=True)
seen = ""
for line in p.stderr:
    seen += line
    if "equilibration realisation" in line:
        p.send_signal(signal.SIGINT)
        break
rest = p.communicate(timeout=120)[1]
c.check(p.returncode == 130, f"SIGINT from outside during the equilibration: status {p.returncode}: {seen}{rest}")
c.check(os.path.exists(out + ".checkpoint") and "checkpoint written" in rest,
        f"SIGINT from outside during the equilibration: no checkpoint: {rest}")

# A CPU-time limit (ulimit -t): SIGXCPU at the soft limit checkpoints before the hard limit kills.
out = os.path.join(work, "cpu.h5")
p = subprocess.run([haff, "run", long_cfg, "-o", out, "--quiet"], capture_output=True, text=True, timeout=120,
                   preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_CPU, (1, 60)))
c.check(p.returncode == 128 + signal.SIGXCPU and os.path.exists(out + ".checkpoint"),
        f"CPU-time limit: status {p.returncode} (want {128 + signal.SIGXCPU}) and a checkpoint: {p.stderr}")

# SIGPIPE: stderr is a pipe nobody reads any more.
out = os.path.join(work, "pipe.h5")
read_end, write_end = os.pipe()
os.close(read_end)
p = subprocess.run([haff, "run", cfg, "-o", out, "--progress-interval", "0.01"], stdout=subprocess.DEVNULL,
                   stderr=write_end, timeout=120)
os.close(write_end)
c.check(p.returncode == 0, f"stderr closed by its reader: status {p.returncode} (want 0; -13 is SIGPIPE)")
c.check(os.path.exists(out) and differences(reference, out) == [] and leftovers(out) == []
        and not os.path.exists(out + ".checkpoint"),
        f"stderr closed by its reader: output and no stray files: {leftovers(out)}")

# haff merge ended by a signal in the middle of its write leaves no hidden temporary (the hook
# raises it once the temporary holds the results).
for sig in ("SIGTERM", "SIGINT"):
    merged = os.path.join(work, f"merged-{sig}.h5")
    status, _, err, _ = run(haff, "merge", merged, reference, "--raise-signal", sig)
    c.check(status == -getattr(signal, sig), f"merge ended by {sig}: status {status} (want {-getattr(signal, sig)}): {err}")
    c.check(not os.path.exists(merged) and leftovers(merged) == [],
            f"merge ended by {sig}: files left: {leftovers(merged)}")

c.finish("every phase of a run answers SIGINT, SIGTERM, SIGHUP, SIGXCPU and SIGPIPE without losing finished work")
