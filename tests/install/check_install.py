#!/usr/bin/python3
"""The installable CMake package: `cmake --install BUILD --prefix P` into a fresh temporary prefix,
then a downstream project (tests/install/downstream) configured with find_package(haff) against
P alone, built and run. Its one realisation and one theory call must give exactly what the
installed CLI gives: the collision counts of `haff run` of the same configuration, and Ts of
`haff theory steady --json`.
Usage: check_install.py BUILD_DIR DOWNSTREAM_SOURCE WORKDIR CMAKE"""
import json
import os
import shutil
import subprocess
import sys

build, downstream, work, cmake = sys.argv[1:5]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
prefix = os.path.join(work, "prefix")
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def run(*args, **kwargs):
    p = subprocess.run(list(args), capture_output=True, text=True, **kwargs)
    if p.returncode != 0:
        sys.exit(f"{' '.join(args)} exited {p.returncode}:\n{p.stdout[-3000:]}{p.stderr[-3000:]}")
    return p.stdout


run(cmake, "--install", build, "--prefix", prefix)
for path in ("bin/haff", "lib/cmake/haff/haffConfig.cmake", "lib/cmake/haff/haffConfigVersion.cmake",
             "lib/cmake/haff/haffTargets.cmake", "include/haff/md/run/realisation.hpp",
             "include/haff/theory/steady_state.hpp", "include/haff/validation/suite.hpp",
             "include/haff/haff/version.hpp", "lib/libhaff_md_core.a", "lib/libhaff_theory.a",
             "lib/libhaff_validation.a"):
    check(os.path.exists(os.path.join(prefix, path)), f"installed {path}")

# The downstream project sees the install only (not the build tree): CMAKE_PREFIX_PATH = P.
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
""")
out = run(os.path.join(project, "downstream"), config)
values = dict(line.split() for line in out.strip().splitlines())

haff = os.path.join(prefix, "bin", "haff")
summary = json.loads(run(haff, "run", config, "-o", os.path.join(work, "gas.h5"), "--json").strip().splitlines()[-1])
check(int(values["collisions"]) == summary["collisions"],
      f"realisation collisions {values['collisions']} vs haff run {summary['collisions']}")
check(int(values["production_collisions"]) == summary["production_collisions"],
      f"production collisions {values['production_collisions']} vs haff run {summary['production_collisions']}")
check(summary["production_collisions"] > 0, "the realisation collided")
steady = json.loads(run(haff, "theory", "steady", "--d", "3", "--n", "0.02", "--r", "0.8", "--A", "0.001",
                        "--N", "500000", "--json"))
check(float(values["Ts"]) == steady["Ts"], f"Ts {values['Ts']} vs haff theory steady {steady['Ts']}")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print(f"installed package: downstream project built and agrees with the CLI ({values})")
