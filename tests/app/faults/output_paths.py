#!/usr/bin/python3
"""Output and checkpoint paths are checked when `haff run` starts, before any simulation: a
directory, a trailing '/', an empty -o, and a directory where no file can be created are refused
at once with a message naming the key; missing parent directories are created (docs/output.md).
The run used would take well over the time limit given here, so a check made only after the
simulation fails this test.
Usage: output_paths.py HAFF WORKDIR"""
import os
import sys

from common import Checks, fresh_dir, run, write_config

haff, work = sys.argv[1:3]
fresh_dir(work)
c = Checks("output_paths")
# About a minute of simulation on this machine: any refusal within the limit happened at start-up.
cfg = write_config(os.path.join(work, "long.toml"), tau_max=2000.0, realisations=4)
limit = 20


def refused(args, words, what):
    status, out, err, seconds = run(haff, "run", cfg, "--quiet", *args, timeout=limit, cwd=work)
    if status is None:
        c.check(False, f"{what}: still running after {limit} s: the path is not checked at start-up")
        return
    c.check(status == 1, f"{what}: status {status} (want 1): {err}")
    for w in words:
        c.check(w in err, f"{what}: the message should contain {w!r}: {err}")


os.makedirs(os.path.join(work, "existingdir"))
refused(["-o", "sub/"], ["output.path", "directory"], "-o sub/ (trailing slash)")
refused(["-o", "existingdir", "--force"], ["output.path", "is a directory"], "-o existingdir --force")
refused(["-o", ""], ["-o/--output is empty"], "-o ''")
refused(["--set", "output.path=\"\""], ["output.path is empty"], "output.path = \"\"")
refused(["-o", "/proc/haff-output-test.h5"], ["output.path", "cannot create a file in /proc"],
        "an output directory where no file can be created")
refused(["-o", os.path.join(work, "ok.h5"), "--set", "checkpoint.path=\"/proc/haff-test.checkpoint\""],
        ["checkpoint.path", "cannot create a file in /proc"], "a checkpoint directory where no file can be created")
c.check(not os.path.exists(os.path.join(work, "sub")) or not os.listdir(os.path.join(work, "sub")),
        "a refused run must leave nothing in sub/")

# Parent directories are created, and nothing is left of the probe.
short = write_config(os.path.join(work, "short.toml"), tau_max=6.0, realisations=1)
target = os.path.join(work, "new", "deeper", "r.h5")
status, out, err, _ = run(haff, "run", short, "--quiet", "-o", target)
c.check(status == 0 and os.path.isfile(target), f"missing parent directories are created: status {status}: {err}")
if os.path.isdir(os.path.dirname(target)):
    left = sorted(os.listdir(os.path.dirname(target)))
    c.check(left == ["r.h5"], f"only the output may be left in its directory, found {left}")

c.finish("output and checkpoint paths are checked at start-up")
