#!/usr/bin/python3
"""The second part of check_install.py, run from a copy outside the source tree, usually with the
source and build trees hidden: an installed prefix P used on its own. Prints what it did; exits 1
with the list of failures.
Usage: check_prefix.py PREFIX DOWNSTREAM_SOURCE WORKDIR CMAKE [HIDDEN_TREE ...] [--trees-visible]"""
import json
import os
import subprocess
import sys

args = [a for a in sys.argv[1:] if a != "--trees-visible"]
prefix, downstream, work, cmake, *hidden = args
if "--trees-visible" not in sys.argv:
    for tree in hidden:
        if os.listdir(tree):
            sys.exit(f"{tree} should be hidden (an empty folder mounted over it)")
os.makedirs(work, exist_ok=True)
haff = os.path.join(prefix, "bin", "haff")
share = os.path.join(prefix, "share", "haff")
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def run(*args, env=None):
    p = subprocess.run(list(args), capture_output=True, text=True, env=env)
    if p.returncode != 0:
        sys.exit(f"{' '.join(args)} exited {p.returncode}:\n{p.stdout[-3000:]}{p.stderr[-3000:]}")
    return p


# The CLI finds its shared files next to itself.
help_text = run(haff, "run", "--help").stdout
check(os.path.join(share, "configs") in help_text, f"haff run --help names {share}/configs")
run(haff, "run", os.path.join(share, "configs", "free_cooling_quick.toml"), "--check")
scenarios = run(haff, "validate", "--list").stdout
check("free_cooling_3d" in scenarios, f"haff validate --list finds the installed scenarios: {scenarios[:300]}")
validate_help = run(haff, "validate", "--help").stdout
check(os.path.join(share, "scenarios") in validate_help, "haff validate's default scenarios are the installed ones")

# The downstream project sees the install only: CMAKE_PREFIX_PATH = P, sources copied out.
# Its one source file is compiled at -O1: the test is about the package, not speed.
project = os.path.join(work, "downstream-build")
run(cmake, "-S", downstream, "-B", project, f"-DCMAKE_PREFIX_PATH={prefix}", "-DCMAKE_BUILD_TYPE=None",
    "-DCMAKE_CXX_FLAGS=-O1", "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF")
with open(os.path.join(project, "CMakeCache.txt")) as f:
    cache = f.read()
check(f"haff_DIR:PATH={prefix}/lib/cmake/haff" in cache, "find_package(haff) found the temporary prefix")
run(cmake, "--build", project, "-j", "2")

config = os.path.join(work, "gas.toml")
with open(config, "w") as f:
    f.write("""
[system]
N = 100
n = 0.05
seed = 3
[equilibration]
tau = 5.0
[production]
r = 0.9
tau_max = 4.0
[sampling]
observables = ["temperature"]
tau_w = []
[ensemble]
realisations = 1
[output]
snapshots = [4.0]
""")
out = run(os.path.join(project, "downstream"), config).stdout
values = dict(line.split() for line in out.strip().splitlines())
summary = json.loads(run(haff, "run", config, "-o", os.path.join(work, "gas.h5"), "--json").stdout
                     .strip().splitlines()[-1])
check(int(values["collisions"]) == summary["collisions"],
      f"realisation collisions {values['collisions']} vs haff run {summary['collisions']}")
check(int(values["production_collisions"]) == summary["production_collisions"],
      f"production collisions {values['production_collisions']} vs haff run {summary['production_collisions']}")
check(summary["production_collisions"] > 0, "the realisation collided")
steady = json.loads(run(haff, "theory", "steady", "--d", "3", "--n", "0.02", "--r", "0.8", "--A", "0.001",
                        "--N", "500000", "--json").stdout)
check(float(values["Ts"]) == steady["Ts"], f"Ts {values['Ts']} vs haff theory steady {steady['Ts']}")
info = run(haff, "info").stdout
check(values["version"] in info, f"the headers' version {values['version']} is the binary's")

# The installed drawing script.
stem = os.path.join(work, "picture")
run(haff, "plot", "snapshot", os.path.join(work, "gas.h5"), "-o", stem)
check(os.path.getsize(stem + ".png") > 5000, "haff plot snapshot drew with the installed script")

# The installed Python package, from P alone.
env = dict(os.environ, PYTHONPATH=os.path.join(prefix, "lib", "python3", "dist-packages"), PYTHONDONTWRITEBYTECODE="1")
code = ("import haff, haff._share as s, json; "
        "print(json.dumps([haff.__file__, s.share_dir(), haff.theory.steady(r=0.8)['Ts']]))")
file, found, Ts = json.loads(run("/usr/bin/python3", "-c", code, env=env).stdout)
check(file.startswith(prefix), f"haff imported from {file}")
check(os.path.realpath(found) == os.path.realpath(share), f"the Python package finds {found}")
check(Ts == steady["Ts"], f"haff.theory.steady Ts {Ts} vs the CLI's {steady['Ts']}")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print(f"the prefix on its own: downstream project, CLI, shared files and Python package agree ({values})")
