#!/usr/bin/python3
"""The installable package, used as a new user would, with the source and build trees out of
reach. `cmake --install BUILD --prefix P` into a fresh temporary prefix outside both trees; then:

- statically: every installed file is free of the source and build paths (no compiled-in path of
  the build machine), the headers include each other as <haff/...> and the CMake package puts
  P/include alone on the include path with no compile definition;
- with both trees hidden (check_prefix.py under a private mount namespace, `unshare -m`, where
  empty folders are mounted over them): a downstream project (tests/install/downstream, which
  includes <haff/md/...>) configured with find_package(haff) against P alone, built and run, and
  its one realisation and one theory call equal to the installed CLI's; `haff run --help` naming
  P/share/haff/configs; an installed example configuration checked; `haff validate --list`
  finding the installed scenarios; `haff plot snapshot` drawing with the installed script; the
  installed Python package importing from P and finding the same files.

Where no mount namespace can be made (not root), the second part runs with the trees in place
and says so; the static part still shows that nothing points into them.
Usage: check_install.py BUILD_DIR DOWNSTREAM_SOURCE WORKDIR CMAKE"""
import os
import shutil
import subprocess
import sys
import tempfile

build, downstream, work, cmake = sys.argv[1:5]
here = os.path.dirname(os.path.abspath(__file__))
source = os.path.dirname(os.path.dirname(here))
build = os.path.realpath(build)
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
# The prefix lives outside both trees, so that hiding them leaves it in place.
scratch = tempfile.mkdtemp(prefix="haff-install-")
prefix = os.path.join(scratch, "prefix")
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
             "include/haff/version.hpp", "lib/libhaff_md_core.a", "lib/libhaff_theory.a",
             "lib/libhaff_validation.a", "share/haff/configs/free_cooling_quick.toml",
             "share/haff/scenarios/free_cooling_3d.toml", "share/haff/scripts/snapshot.py",
             "share/haff/scripts/plot_report.py", "lib/python3/dist-packages/haff/__init__.py"):
    check(os.path.exists(os.path.join(prefix, path)), f"installed {path}")
check(not os.path.islink(os.path.join(prefix, "share/haff/configs")), "share/haff/configs is a copy, not a link")

# Nothing installed names the source or the build tree: not the binary, the libraries, the CMake
# package, the headers or the Python module.
needles = {p.encode() for p in (source, os.path.realpath(source), build)}
for folder, _, files in os.walk(prefix):
    for name in files:
        path = os.path.join(folder, name)
        if os.path.islink(path):
            continue
        with open(path, "rb") as f:
            data = f.read()
        for n in needles:
            check(n not in data, f"{os.path.relpath(path, prefix)} contains the path {n.decode()}")
include = os.path.join(prefix, "include", "haff")
for folder, _, files in os.walk(include):
    for name in files:
        with open(os.path.join(folder, name)) as f:
            for number, line in enumerate(f, 1):
                if line.startswith("#include \"") and not line.startswith("#include \"haff/"):
                    failures.append(f"include/haff/{os.path.relpath(os.path.join(folder, name), include)}:{number}: "
                                    f"{line.strip()} (not below haff/)")
with open(os.path.join(prefix, "lib/cmake/haff/haffTargets.cmake")) as f:
    targets = f.read()
for line in targets.splitlines():
    line = line.strip()
    if line.startswith("INTERFACE_INCLUDE_DIRECTORIES"):
        # P/include and, for the helpers wrapping system libraries, system folders; never
        # P/include/haff (which would let "md/..." resolve without the prefix).
        for entry in line.split(None, 1)[1].strip('"').split(";"):
            check(entry == "${_IMPORT_PREFIX}/include" or (entry.startswith("/usr/") and "haff" not in entry),
                  f"haffTargets.cmake includes {entry}")
check("HAFF_SOURCE_DIR" not in targets, "the package exports no HAFF_SOURCE_DIR definition")

# The second part, with the source and build trees hidden.
shutil.copytree(downstream, os.path.join(scratch, "downstream"))
shutil.copy(os.path.join(here, "check_prefix.py"), scratch)
empty = os.path.join(scratch, "empty")
os.makedirs(empty)
hidden = [t for t in sorted({os.path.realpath(source), build}, key=len)]
hidden = [t for i, t in enumerate(hidden) if not any(t.startswith(h + os.sep) for h in hidden[:i])]
mounts = " && ".join(f"mount --bind {empty} {t}" for t in hidden)
probe = subprocess.run(["unshare", "--mount", "--propagation", "private", "sh", "-c", f"{mounts} && true"],
                       capture_output=True, text=True)
phase = [sys.executable, os.path.join(scratch, "check_prefix.py"), prefix, os.path.join(scratch, "downstream"),
         os.path.join(scratch, "work"), cmake, *hidden]
if probe.returncode == 0:
    command = ["unshare", "--mount", "--propagation", "private", "sh", "-c", f'{mounts} && exec "$@"', "sh", *phase]
    where = f"with {', '.join(hidden)} hidden"
else:
    command = phase + ["--trees-visible"]
    where = f"with the trees in place (no mount namespace: {probe.stderr.strip()})"
p = subprocess.run(command, capture_output=True, text=True)
sys.stdout.write(p.stdout)
if p.returncode != 0:
    failures.append(f"the installed prefix {where}: exit {p.returncode}\n{p.stderr[-4000:]}")

if failures:
    print(f"FAILED (prefix kept in {scratch}):\n  " + "\n  ".join(failures))
    sys.exit(1)
shutil.rmtree(scratch)
print(f"installed package: self-contained, used {where}")
