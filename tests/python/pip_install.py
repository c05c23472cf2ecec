#!/usr/bin/python3
"""`pip install --no-build-isolation .` into a fresh virtual environment that sees the system's
packages (`python3 -m venv --system-site-packages`), offline (`--no-index`: nothing may be
fetched, numpy comes from Debian), with setup.py building the extension from the existing build
tree (HAFF_BUILD_DIR, already built by `make test`, so pip only packages it). Then, from another
folder: the package imports from the environment, finds the files it ships inside itself, gives
the CLI's numbers, runs, and has the CMake project's version; and the source tree has no new file.
Usage: pip_install.py SOURCE_DIR BUILD_DIR WORKDIR HAFF"""
import json
import os
import re
import shutil
import subprocess
import sys

source, build, work, haff = sys.argv[1:5]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def run(*args, **kwargs):
    p = subprocess.run(list(args), capture_output=True, text=True, **kwargs)
    if p.returncode != 0:
        sys.exit(f"{' '.join(args)} exited {p.returncode}:\n{p.stdout[-4000:]}{p.stderr[-4000:]}")
    return p.stdout


def source_files():
    out = set()
    for folder, dirs, files in os.walk(source):
        dirs[:] = [d for d in dirs if not (folder == source and (d in (".git", "out") or d.startswith("build")))]
        out.update(os.path.relpath(os.path.join(folder, f), source) for f in files)
    return out


before = source_files()
venv = os.path.join(work, "venv")
run("/usr/bin/python3", "-m", "venv", "--system-site-packages", "--without-pip", venv)
python = os.path.join(venv, "bin", "python")
env = dict(os.environ, HAFF_BUILD_DIR=build, PIP_NO_CACHE_DIR="1", PIP_DISABLE_PIP_VERSION_CHECK="1",
           PYTHONDONTWRITEBYTECODE="1")
env.pop("PYTHONPATH", None)
log = run(python, "-m", "pip", "install", "--no-build-isolation", "--no-index", source, env=env, cwd=work)
check("Successfully installed haff" in log, f"pip's report: {log[-500:]}")
new = sorted(f for f in source_files() - before if "__pycache__" not in f)
check(not new, f"pip left files in the source tree: {new[:10]}")

code = """
import json, os, haff, haff._share as s
cfg = haff.example("free_cooling_2d").update({"system.N": 100, "equilibration.tau": 1.0, "production.tau_max": 2.0, "sampling.tau_w": [],
                                             "ensemble.realisations": 1})
r = haff.run(cfg)
print(json.dumps({"file": haff.__file__, "share": s.share_dir(), "version": haff.__version__,
                  "Ts": haff.theory.steady(r=0.8)["Ts"], "T": list(r.observables["temperature"].value),
                  "scenarios": len(os.listdir(s.share_path("scenarios")))}))
"""
env.pop("HAFF_BUILD_DIR")
got = json.loads(run(python, "-c", code, env=env, cwd=work).strip().splitlines()[-1])
site = os.path.join(venv, "lib")
check(got["file"].startswith(site), f"haff imported from {got['file']}, not the environment")
check(got["share"].startswith(site) and got["scenarios"] > 10, f"shared files at {got['share']}")
steady = json.loads(run(haff, "theory", "steady", "--r", "0.8", "--json"))
check(got["Ts"] == steady["Ts"], f"Ts {got['Ts']} vs the CLI's {steady['Ts']}")
check(len(got["T"]) > 1 and got["T"][0] > 0, f"the run's temperature {got['T']}")
with open(os.path.join(source, "CMakeLists.txt")) as f:
    cmake_version = re.search(r"project\(haff VERSION ([0-9.]+)", f.read()).group(1)
with open(os.path.join(source, "pyproject.toml")) as f:
    py_version = re.search(r'^version = "([0-9.]+)"', f.read(), re.M).group(1)
check(got["version"] == cmake_version == py_version,
      f"versions: module {got['version']}, CMake {cmake_version}, pyproject {py_version}")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print(f"pip install --no-build-isolation . into {venv}: offline, self-contained, the CLI's numbers")
