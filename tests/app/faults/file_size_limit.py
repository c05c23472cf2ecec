#!/usr/bin/python3
"""A file size limit (ulimit -f, RLIMIT_FSIZE) is reported like a full disk, never by SIGXFSZ:
  - a run whose files cannot be written at all is refused at start, naming the limit;
  - a resume whose output exceeds the limit fails with exit 1 (not 153 or a signal), says "File too
    large" and the limit, leaves no temporary or lock file, keeps the finished work in a
    checkpoint, and once the limit is lifted resumes to the uninterrupted result bit for bit;
  - `haff merge` and `haff export` over the limit fail with a clear error and leave nothing.
Usage: file_size_limit.py HAFF WORKDIR"""
import os
import resource
import subprocess
import sys

from common import Checks, differences, fresh_dir, run

haff, work = sys.argv[1:3]
fresh_dir(work)
c = Checks("file_size_limit")
cfg = os.path.join(work, "run.toml")
with open(cfg, "w") as f:
    f.write("""
[system]
N = 400
n = 0.02
seed = 8
[equilibration]
tau = 5.0
[production]
r = 0.9
tau_max = 10.0
[sampling]
observables = ["time", "temperature"]
[ensemble]
realisations = 2
threads = 1
[output]
snapshots = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]
""")
reference = os.path.join(work, "reference.h5")
status, _, err, _ = run(haff, "run", cfg, "-o", reference, "--quiet")
c.check(status == 0, f"reference run: {err}")
size = os.path.getsize(reference) if os.path.exists(reference) else 1 << 20


def limited(limit, *args, cwd=work):
    p = subprocess.run([haff, *args], capture_output=True, text=True, timeout=120, cwd=cwd,
                       preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit)))
    return p.returncode, p.stderr


def strays(directory, keep):
    return sorted(n for n in os.listdir(directory) if n not in keep)


# No file can be written at all: refused at start, with the limit named.
sub = os.path.join(work, "zero")
os.makedirs(sub)
status, err = limited(0, "run", cfg, "-o", os.path.join(sub, "r.h5"), "--quiet")
c.check(status == 1, f"ulimit -f 0: status {status} (want 1; 153 or negative is SIGXFSZ): {err}")
c.check("File too large" in err and "ulimit -f" in err and "output.path" in err,
        f"ulimit -f 0: the message must name the key and the limit: {err}")
c.check(strays(sub, []) == [], f"ulimit -f 0: files left: {strays(sub, [])}")

# An interrupted run, resumed under a limit of half the output's size.
sub = os.path.join(work, "half")
os.makedirs(sub)
out = os.path.join(sub, "r.h5")
checkpoint = out + ".checkpoint"
status, _, err, _ = run(haff, "run", cfg, "-o", out, "--quiet", "--interrupt-after-events", "20000")
c.check(status == 130 and os.path.exists(checkpoint), f"interrupted run: status {status}: {err}")
status, err = limited(size // 2, "run", "--resume", checkpoint, "--quiet")
c.check(status == 1, f"resume over the limit: status {status} (want 1; 153 or negative is SIGXFSZ): {err}")
c.check("File too large" in err and "ulimit -f" in err, f"resume over the limit: the message must say why: {err}")
c.check("--resume" in err, f"resume over the limit: the message must say how to continue: {err}")
c.check(not os.path.exists(out), "resume over the limit: no output may appear")
c.check(os.path.exists(checkpoint), "resume over the limit: the checkpoint must stay")
c.check(strays(sub, ["r.h5.checkpoint"]) == [], f"resume over the limit: files left: {strays(sub, ['r.h5.checkpoint'])}")
status, _, err, _ = run(haff, "run", "--resume", checkpoint, "--quiet")
c.check(status == 0, f"resume without the limit: status {status}: {err}")
if os.path.exists(out):
    c.check(differences(reference, out) == [], f"resumed result: {differences(reference, out)}")

# merge and export over the limit.
merged = os.path.join(work, "merged.h5")
status, err = limited(size // 2, "merge", merged, reference)
c.check(status == 1 and "File too large" in err and "ulimit -f" in err,
        f"merge over the limit: status {status}: {err}")
xyz = os.path.join(work, "snap.xyz")
status, err = limited(4096, "export", reference, "--format", "xyz", "-o", xyz)
c.check(status == 1 and "File too large" in err and "ulimit -f" in err,
        f"export over the limit: status {status}: {err}")
left = [n for n in os.listdir(work) if n.startswith((".merged", ".snap", "merged", "snap"))]
c.check(left == [], f"merge and export over the limit left {left}")

c.finish("a file size limit is an error naming it; the finished work is kept and the temporaries removed")
