#!/usr/bin/python3
"""Files that are not what they seem. haff writes results only to regular files and replaces or
removes only what is its own, even with --force; it reads HDF5 inputs only from regular files;
and what is wrong with a path is said when the run starts, not after it:
  - a FIFO or a device node as the output of `run -o`, `merge`, `export -o` or Python's
    Result.write(force=True) is refused and left as it was;
  - a checkpoint.path that names a result file (or any file that is not a haff checkpoint) is
    refused with or without --force, and the file is kept; the refusal never claims that such a
    file was "left by an interrupted run";
  - a FIFO given as the input of `merge`, `export` or `run --resume` is refused at once (opening it
    would wait forever for a writer);
  - a dangling symbolic link (or one to a FIFO) as the output is refused at start, and no
    ".kept" file appears.
The device node is a copy of /dev/null made here with mknod (root only; without it that case is
skipped, saying so), never a device of the machine.
Usage: not_regular_files.py HAFF WORKDIR"""
import glob
import os
import stat
import subprocess
import sys

from common import Checks, fresh_dir, run, write_config

haff, work = sys.argv[1:3]
fresh_dir(work)
c = Checks("not_regular_files")
short = write_config(os.path.join(work, "short.toml"), tau_max=6.0, realisations=1)
# Well over the time limit below: a path refused within it was checked at start-up.
long = write_config(os.path.join(work, "long.toml"), tau_max=2000.0, realisations=4)
limit = 20
result = os.path.join(work, "result.h5")
status, _, err, _ = run(haff, "run", short, "-o", result, "--quiet")
c.check(status == 0, f"a result file to work with: {err}")
with open(result, "rb") as f:
    result_bytes = f.read()

fifo = os.path.join(work, "fifo")
os.mkfifo(fifo)
device = os.path.join(work, "null-device")
try:
    os.mknod(device, stat.S_IFCHR | 0o666, os.makedev(1, 3))
except PermissionError:
    print("note: no permission to make a device node here; the device cases are skipped")
    device = None


def still(path, kind):
    mode = os.lstat(path).st_mode
    return kind(mode)


def refused(args, words, what, timeout=limit):
    status, _, err, _ = run(haff, *args, timeout=timeout, cwd=work)
    if status is None:
        c.check(False, f"{what}: still running after {timeout} s (a FIFO opened, or the path checked only at the end)")
        return ""
    c.check(status == 1, f"{what}: status {status} (want 1): {err}")
    for w in words:
        c.check(w in err, f"{what}: the message should contain {w!r}: {err}")
    return err


# Outputs that are not regular files, with and without --force.
targets = [(fifo, "FIFO", stat.S_ISFIFO)] + ([(device, "character device", stat.S_ISCHR)] if device else [])
for path, kind, is_kind in targets:
    for force in ([], ["--force"]):
        tag = f"{kind}{' --force' if force else ''}"
        refused(["run", long, "--quiet", "-o", path, *force], ["output.path", kind], f"run -o {tag}")
        refused(["merge", path, result, *force], [kind], f"merge into a {tag}")
        refused(["export", result, "--format", "xyz", "-o", path, *force], [kind], f"export -o {tag}")
        c.check(still(path, is_kind), f"{tag}: the {kind} was replaced")
    refused(["run", long, "--quiet", "-o", os.path.join(work, "x.h5"), "--set", f'checkpoint.path="{path}"',
             "--force"], ["checkpoint.path", kind], f"checkpoint.path is a {kind}")
    c.check(still(path, is_kind), f"checkpoint.path: the {kind} was replaced")

# Python's Result.write(force=True) goes through the same writer.
python_dir = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(haff))), "python")
if os.path.isdir(os.path.join(python_dir, "haff")):
    script = f"""
import sys
sys.path.insert(0, {python_dir!r})
import haff
r = haff.read({result!r})
try:
    r.write({fifo!r}, force=True)
except Exception as e:
    print("refused:", e)
"""
    p = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=limit)
    c.check("refused:" in p.stdout and "FIFO" in p.stdout and still(fifo, stat.S_ISFIFO),
            f"Result.write(FIFO, force=True): {p.stdout} {p.stderr}")
else:
    print(f"note: no Python module in {python_dir}; Result.write is not tried")

# checkpoint.path naming a result file: refused with and without --force, the file kept.
for force in ([], ["--force"]):
    err = refused(["run", long, "--quiet", "-o", os.path.join(work, "y.h5"), "--set",
                   f'checkpoint.path="{result}"', *force], ["checkpoint.path", "result file"],
                  f"checkpoint.path is a result file{' (--force)' if force else ''}")
    c.check("interrupted run" not in err, f"a result file is not \"left by an interrupted run\": {err}")
with open(result, "rb") as f:
    c.check(f.read() == result_bytes, "the result file named by checkpoint.path was changed")
text = os.path.join(work, "notes.txt")
with open(text, "w") as f:
    f.write("not a checkpoint\n")
refused(["run", long, "--quiet", "-o", os.path.join(work, "z.h5"), "--set", f'checkpoint.path="{text}"', "--force"],
        ["checkpoint.path", "not a haff checkpoint"], "checkpoint.path is a text file (--force)")
c.check(open(text).read() == "not a checkpoint\n", "the text file named by checkpoint.path was changed")

# FIFOs as inputs: refused at once.
refused(["merge", os.path.join(work, "m.h5"), fifo], ["FIFO"], "merge of a FIFO")
refused(["export", fifo, "--format", "xyz", "-o", os.path.join(work, "e.xyz")], ["FIFO"], "export of a FIFO")
refused(["run", "--resume", fifo], ["FIFO"], "run --resume of a FIFO")
refused(["plot", "snapshot", fifo, "-o", os.path.join(work, "p")], ["FIFO"], "plot snapshot of a FIFO")

# Symbolic links: to nothing, and to a FIFO.
dangling = os.path.join(work, "dangling.h5")
os.symlink(os.path.join(work, "missing-dir", "nothing.h5"), dangling)
refused(["run", long, "--quiet", "-o", dangling], ["output.path", "symbolic link", "does not exist"],
        "run -o a dangling symbolic link")
refused(["run", long, "--quiet", "-o", dangling, "--force"], ["output.path", "symbolic link", "does not exist"],
        "run -o a dangling symbolic link --force")
to_fifo = os.path.join(work, "to-fifo.h5")
os.symlink(fifo, to_fifo)
refused(["run", long, "--quiet", "-o", to_fifo, "--force"], ["output.path", "symbolic link", "FIFO"],
        "run -o a symbolic link to a FIFO")
c.check(os.path.islink(dangling) and os.path.islink(to_fifo), "the symbolic links must be left as they were")
kept = glob.glob(os.path.join(work, "*.kept*"))
c.check(kept == [], f"no output may be kept aside: {kept}")
c.finish("non-regular files and foreign files are refused at start and left alone")
