#!/usr/bin/python3
"""A misspelt subcommand at any level is named, with the nearest name and the list of the
subcommands, and exits with status 1 before anything runs; a correct command line is untouched.
Usage: unknown_subcommand.py HAFF"""
import subprocess
import sys

haff = sys.argv[1]
failures = []


def run(*args):
    p = subprocess.run([haff, *args], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


for args, word, nearest, where in ((["theory", "stedy"], "stedy", "steady", "haff theory"),
                                   (["theory", "viscoelstic", "--r", "0.8"], "viscoelstic", "viscoelastic",
                                    "haff theory"),
                                   (["rnu", "cfg.toml"], "rnu", "run", "haff"),
                                   (["bench", "engin"], "engin", "engine", "haff bench"),
                                   (["plot", "snapshto", "x.h5"], "snapshto", "snapshot", "haff plot")):
    status, out, err = run(*args)
    if not (status == 1 and f'{where}: unknown subcommand "{word}"' in err and f'did you mean "{nearest}"' in err):
        failures.append(f"haff {' '.join(args)}: status {status}, stderr {err!r}")
    if "A subcommand is required" in err:
        failures.append(f"haff {' '.join(args)}: CLI11's message instead of the name: {err!r}")
status, out, err = run("theory", "stedy")
if "steady, haff, ode" not in err:
    failures.append(f"the message lists the subcommands: {err!r}")
# Known words pass through: a theory call and options before a positional.
status, out, err = run("theory", "steady", "--r", "0.8", "--json")
if status != 0 or '"Ts"' not in out:
    failures.append(f"haff theory steady --r 0.8 --json: status {status}: {err}")
status, out, err = run("--version")
if status != 0 or "haff" not in out:
    failures.append(f"haff --version: status {status}")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("unknown subcommands are named with the nearest one: all checks passed")
