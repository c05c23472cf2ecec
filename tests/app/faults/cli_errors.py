#!/usr/bin/python3
"""Command-line and configuration mistakes get a message that names the mistake, and every error
exits with status 1 (docs/output.md):
  - `--check` and `run` apply one packing-fraction limit for random placement, and the message
    prints enough digits to show why a value just beyond it is refused;
  - a directory given as the configuration is "not a file";
  - an unknown subcommand is named as such;
  - command-line errors found by the parser (unknown flag, missing value, bad number) exit with 1.
Usage: cli_errors.py HAFF CONFIG WORKDIR"""
import os
import sys

from common import Checks, fresh_dir, run

haff, config, work = sys.argv[1:4]
fresh_dir(work)
c = Checks("cli_errors")

# Case 3: phi = 0.3 up to round-off in the box of N = 2000 at this density.
dense = ["--set", "system.n=0.5729577951308232"]
status, out, err, _ = run(haff, "run", config, *dense, "--check")
c.check(status == 1, f"--check of a packing fraction beyond the placement limit: status {status} (want 1): {err}")
c.check("initial.placement" in err and "0.30000000000000" in err,
        f"--check must name initial.placement and print the packing fraction to full precision: {err}")
status, out, err, seconds = run(haff, "run", config, *dense, "-o", os.path.join(work, "dense.h5"), "--quiet",
                                timeout=60)
c.check(status == 1 and "initial.placement" in err,
        f"run of the same configuration: status {status} (want 1, refused by the check): {err}")
c.check("0.3000 (at most 0.3" not in err, f"the message must not contradict itself: {err}")
# Just inside the limit both accept (a few particles, so that placement is quick).
status, out, err, _ = run(haff, "run", config, "--set", "system.N=200", "--set", "system.n=0.57", "--check")
c.check(status == 0, f"--check just inside the limit: status {status}: {err}")

# Case 4: a directory as the configuration.
status, out, err, _ = run(haff, "run", os.path.dirname(config))
c.check(status == 1 and "not a file" in err, f"a directory as configuration: status {status}: {err}")
c.check("required" not in err, f"a directory must not be reported as missing keys: {err}")

# An unknown subcommand.
status, out, err, _ = run(haff, "frobnicate")
c.check(status == 1 and "unknown subcommand" in err and "frobnicate" in err,
        f"unknown subcommand: status {status}: {err}")
c.check("run" in err, f"the message should list the subcommands: {err}")

# Parser errors exit with 1 like every other error; help and version with 0.
for args, what in ((["run", config, "--no-such-flag"], "an unknown flag"),
                   (["run", config, "--set"], "a flag without its value"),
                   (["run", config, "--progress-interval", "abc"], "a bad number"),
                   (["theory"], "a subcommand without its own subcommand")):
    status, out, err, _ = run(haff, *args)
    c.check(status == 1, f"{what}: status {status} (want 1): {err.strip()}")
for args in (["--help"], ["run", "--help"], ["--version"]):
    status, out, err, _ = run(haff, *args)
    c.check(status == 0, f"haff {' '.join(args)}: status {status}")

c.finish("configuration and command-line errors are named and exit with 1")
