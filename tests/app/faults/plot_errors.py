#!/usr/bin/python3
"""`haff plot snapshot` gives the same clear errors as the C++ commands, never a Python traceback:
an empty file, a file that is not HDF5 or holds no snapshots, a frame out of range, a FIFO, an
output whose parent is a file, and an output name over the file system's limit are each refused
with exit 1 and a message naming the file (or -o); and an output stem with a dot in it writes
STEM.png and STEM.pdf, not a file with the dot's suffix replaced.
Usage: plot_errors.py HAFF WORKDIR"""
import os
import sys

from common import Checks, fresh_dir, run, write_config

haff, work = sys.argv[1:3]
fresh_dir(work)
c = Checks("plot_errors")
cfg = write_config(os.path.join(work, "run.toml"), tau_max=6.0, realisations=1)
with_snapshots = os.path.join(work, "snap.h5")
status, _, err, _ = run(haff, "run", cfg, "-o", with_snapshots, "--quiet")
c.check(status == 0, f"a run with snapshots: {err}")
without = os.path.join(work, "plain.h5")
status, _, err, _ = run(haff, "run", cfg, "-o", without, "--quiet", "--set", "output.snapshots=[]")
c.check(status == 0, f"a run without snapshots: {err}")

empty = os.path.join(work, "empty.h5")
open(empty, "w").close()
text = os.path.join(work, "text.h5")
with open(text, "w") as f:
    f.write("not HDF5\n")
fifo = os.path.join(work, "fifo.h5")
os.mkfifo(fifo)
a_file = os.path.join(work, "a-file")
open(a_file, "w").close()


def refused(args, words, what):
    status, _, err, _ = run(haff, "plot", "snapshot", *args, timeout=60, cwd=work)
    c.check(status == 1, f"{what}: status {status} (want 1): {err}")
    c.check("Traceback" not in err, f"{what}: a Python traceback: {err}")
    c.check(err.startswith("haff plot snapshot: "), f"{what}: the message should be haff's: {err}")
    for w in words:
        c.check(w in err, f"{what}: the message should contain {w!r}: {err}")


refused([empty, "-o", os.path.join(work, "p1")], ["empty.h5"], "an empty file")
refused([text, "-o", os.path.join(work, "p2")], ["text.h5"], "a text file")
refused([fifo, "-o", os.path.join(work, "p3")], ["fifo.h5", "FIFO"], "a FIFO")
refused([without, "-o", os.path.join(work, "p4")], ["plain.h5", "no particle snapshots", "output.snapshots"],
        "a file without snapshots")
refused([with_snapshots, "--frame", "7", "-o", os.path.join(work, "p5")], ["--frame 7", "out of range"],
        "a frame out of range")
refused([with_snapshots, "-o", os.path.join(a_file, "picture")], ["-o/--output", "not a directory"],
        "an output whose parent is a file")
refused([with_snapshots, "-o", os.path.join(work, "x" * 300)], ["-o/--output", "file name is 304 bytes"],
        "an output name over 255 bytes")
left = sorted(n for n in os.listdir(work) if n.startswith("p") and n != "plain.h5")
c.check(left == [], f"refused plots left files: {left}")

stem = os.path.join(work, "picture.v2")
status, _, err, _ = run(haff, "plot", "snapshot", with_snapshots, "-o", stem, timeout=120)
c.check(status == 0, f"a stem with a dot: status {status}: {err}")
for ext in ("png", "pdf"):
    c.check(os.path.getsize(f"{stem}.{ext}") > 0 if os.path.exists(f"{stem}.{ext}") else False,
            f"a stem with a dot: {stem}.{ext} missing; the directory holds {sorted(os.listdir(work))}")
c.finish("haff plot snapshot refuses bad files and paths with haff's own messages")
