#!/usr/bin/python3
"""Messages as good as the rest: every error names what haff was doing, the file and the key or
dataset, and no value is cut, rounded into a contradiction, or taken in silently:
  - `haff merge` of a file with a malformed per-realisation dataset names the file and the dataset
    (and is an error of merge, exit 1);
  - the close-packing refusal shows the packing fraction and the limit to full precision, so that
    the one is visibly above the other;
  - an unreadable configuration file says why;
  - a name too long for the file system names the key and the limit, instead of blaming the
    directory;
  - an output name that is not UTF-8 is refused naming output.path, not with a bare parser error;
  - `haff theory steady` at n = 1e300 writes the packing fraction as a number (not 300 digits), and
    at n = 1e-300 either converges or says where it did not, never "did not converge (success)";
  - in Python, haff.run(cfg, threads=1.5) and haff.theory.steady(N=1.5) raise instead of running
    with 1, and haff.theory.steady(r=np.array([])) raises ValueError naming r, not IndexError.
Usage: messages.py HAFF WORKDIR"""
import os
import re
import subprocess
import sys

import h5py
import numpy as np

from common import Checks, fresh_dir, run, write_config

haff, work = sys.argv[1:3]
fresh_dir(work)
c = Checks("messages")
cfg = write_config(os.path.join(work, "run.toml"), tau_max=6.0, realisations=1)
result = os.path.join(work, "result.h5")
status, _, err, _ = run(haff, "run", cfg, "-o", result, "--quiet")
c.check(status == 0, f"a result file: {err}")

# merge: a malformed dataset.
bad = os.path.join(work, "bad.h5")
with open(result, "rb") as src, open(bad, "wb") as dst:
    dst.write(src.read())
with h5py.File(bad, "a") as f:
    g = f["observables/temperature"]
    del g["value_per_realisation"]
    g["value_per_realisation"] = np.zeros(3)
status, _, err, _ = run(haff, "merge", os.path.join(work, "merged.h5"), bad)
c.check(status == 1 and err.startswith("haff merge: "), f"merge of a malformed file: status {status}: {err}")
c.check("bad.h5" in err and "observables/temperature/value_per_realisation" in err,
        f"merge of a malformed file: the message must name the file and the dataset: {err}")

# Close packing to full precision: 1.4143 pi / 6 = 0.74052 is above pi / sqrt(18) = 0.74048.
status, _, err, _ = run(haff, "run", cfg, "--check", "--set", "system.n=1.4143")
numbers = re.findall(r"packing fraction ([0-9.]+), above close packing ([0-9.]+)", err)
c.check(status == 1 and numbers and float(numbers[0][0]) > float(numbers[0][1]),
        f"close packing: the two numbers must show which is larger: {err}")

# A configuration file that cannot be read says why.
status, _, err, _ = run(haff, "run", os.path.join(work, "missing.toml"), "--check")
c.check(status == 1 and "No such file or directory" in err, f"a missing configuration: {err}")

# A name too long.
long_name = os.path.join(work, "r" * 240 + ".h5")
status, _, err, _ = run(haff, "run", cfg, "--quiet", "-o", long_name)
c.check(status == 1 and "file name is" in err and "255" in err and "output.path" in err,
        f"a name too long once the temporary suffix is added: {err}")
c.check(not os.path.exists(long_name), "a name too long: nothing may be written")

# An output name that is not UTF-8 (haff records paths in UTF-8 strings) is refused with the key.
odd = os.path.join(os.fsencode(work), b"caf\xe9.h5")
p = subprocess.run([os.fsencode(haff), b"run", os.fsencode(cfg), b"--quiet", b"-o", odd], capture_output=True)
err = p.stderr.decode(errors="replace")
c.check(p.returncode == 1 and "output.path" in err and "UTF-8" in err and not err.startswith("haff: error"),
        f"an output name that is not UTF-8: status {p.returncode}: {err}")
c.check(not os.path.exists(odd), "an output name that is not UTF-8: nothing may be written")

# Theory at extreme parameters: numbers as numbers, and a failure that says what failed.
status, out, err, _ = run(haff, "theory", "steady", "--r", "0.9", "--n", "1e300")
c.check(status == 1 and "phi = 5.235987755982989e+299" in err and len(err) < 400,
        f"theory steady at n = 1e300: the packing fraction must be written as a number: {err[:400]}")
status, out, err, _ = run(haff, "theory", "steady", "--r", "0.9", "--n", "1e-300", "--json")
c.check("(success)" not in err, f"theory steady at n = 1e-300: a failure reported as success: {err}")
c.check(status == 0 or ("did not converge" in err and "T between" in err),
        f"theory steady at n = 1e-300: status {status}: {err}")

# Python.
python_dir = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(haff))), "python")
if os.path.isdir(os.path.join(python_dir, "haff")):
    script = f"""
import sys
sys.path.insert(0, {python_dir!r})
import numpy as np
import haff
cfg = haff.Config.from_toml({cfg!r})
for what, call in (("threads=1.5", lambda: haff.run(cfg, threads=1.5)),
                   ("N=1.5", lambda: haff.theory.steady(r=0.9, N=1.5)),
                   ("r=[]", lambda: haff.theory.steady(r=np.array([])))):
    try:
        call()
        print(what, "accepted")
    except Exception as e:
        print(what, type(e).__name__, e)
"""
    p = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    lines = dict(line.split(" ", 1) for line in p.stdout.splitlines() if " " in line)
    c.check(lines.get("threads=1.5", "").startswith("TypeError") and "threads" in lines.get("threads=1.5", ""),
            f"haff.run(threads=1.5): {p.stdout}{p.stderr}")
    c.check(lines.get("N=1.5", "").startswith("ValueError") and "N" in lines.get("N=1.5", ""),
            f"haff.theory.steady(N=1.5): {p.stdout}{p.stderr}")
    c.check(lines.get("r=[]", "").startswith("ValueError") and "r is empty" in lines.get("r=[]", ""),
            f"haff.theory.steady(r=[]): {p.stdout}{p.stderr}")
else:
    c.check(False, f"no Python module in {python_dir}")
c.finish("errors name what, where and why; no value is cut, rounded or taken in silently")
