#!/usr/bin/python3
"""Every command that runs longer than a few seconds reports its progress on stderr while it runs
(every two seconds): haff run, haff validate, haff bench engine|thermostat|dt-study. Each is run
at a size that takes 3-5 s on this machine class, and must print at least one progress line
before it ends. (haff theory, merge, export, info and bench dsmc finish in about a second at the
sizes they are used at; make figures passes haff run's lines through.)
Usage: progress_on_stderr.py HAFF WORKDIR"""
import os
import re
import shutil
import subprocess
import sys
import time

haff, work = sys.argv[1:3]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
config = os.path.join(work, "gas.toml")
with open(config, "w") as f:
    f.write("""
[system]
N = 10000
n = 0.05
seed = 1
[equilibration]
tau = 10.0
[production]
r = 0.9
tau_max = 80.0
[sampling]
observables = ["temperature"]
tau_w = []
[ensemble]
realisations = 1
""")

COMMANDS = [
    (["run", config, "-o", os.path.join(work, "gas.h5")], r"^haff run: .*production.*tau"),
    # One scenario, cut to 4 of its 16 realisations: its checks may then fail (exit status 1), which is
    # not what this test is about; 2 (the harness could not run) still fails it.
    (["validate", "--only", "free_cooling_3d", "--set", "ensemble.realisations=4", "--report",
      os.path.join(work, "validate"), "--no-plots", "--threads", "1"],
     r"^haff validate:   \d+ of 4 realisations done, \d+%"),
    (["bench", "engine", "--N", "10000", "--tau", "60"], r"^haff bench engine: timed: tau .* of 60 \(\d+%\), \d+ s"),
    (["bench", "thermostat", "--N", "10000", "--tau", "20"], r"^haff bench thermostat: .*: tau .* \(\d+%\), \d+ s"),
    (["bench", "dt-study", "--N", "3000", "--realisations", "1", "--fractions", "0.1", "--equilibrate", "20",
      "--transient", "30", "--steady", "200"], r"^haff bench dt-study: .*realisation 0 .*0/1 done .* \d+%  ETA"),
]
failures = []
for args, pattern in COMMANDS:
    start = time.monotonic()
    p = subprocess.run([haff, *args], capture_output=True, text=True)
    wall = time.monotonic() - start
    lines = [line for line in p.stderr.splitlines() if re.search(pattern, line)]
    name = " ".join(args[:2]) if args[0] == "bench" else args[0]
    print(f"haff {name}: {wall:.1f} s, {len(lines)} progress lines" + (f", e.g. {lines[0]!r}" if lines else ""))
    if p.returncode != 0 and not (args[0] == "validate" and p.returncode == 1):
        failures.append(f"haff {name} exited {p.returncode}: {p.stderr[-500:]}")
    elif not lines and wall > 2.5:
        failures.append(f"haff {name} ran {wall:.1f} s without a progress line matching {pattern!r}:\n{p.stderr[-500:]}")
    elif not lines:
        print(f"  (haff {name} finished in {wall:.1f} s, before its first report was due: not counted)")
if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
