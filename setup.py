"""`pip install --no-build-isolation .`: the Python module haff, built through CMake for the
Python that runs pip, offline, with Debian's packages (python3-setuptools, and the build
dependencies of `make deps`). The package metadata is in pyproject.toml; this file only builds
the extension and gathers the files the package ships (docs/python.md, "Installing with pip").

Which CMake build the extension comes from:
- HAFF_BUILD_DIR, when set: that build tree, configured already for this Python's ABI (its
  extension suffix); it is built (`cmake --build DIR --target _haff`), never reconfigured;
- else build/ of this source tree, when it was configured for an interpreter of this ABI (the
  plain build serves /usr/bin/python3, CMake's HAFF_PYTHON);
- else build/python-<tag>/, configured here with -DHAFF_PYTHON=<this Python> (a full build of
  the libraries: minutes, or seconds with ccache).
setuptools' own scratch files go below that build tree, so the source tree is left as it was."""
import glob
import os
import re
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = os.path.dirname(os.path.abspath(__file__))
SUFFIX = sysconfig.get_config_var("EXT_SUFFIX")  # e.g. .cpython-311-x86_64-linux-gnu.so
# What the package ships besides its code (as share/haff of an installed prefix, see
# cmake/HaffShare.cmake): found by haff/_share.py inside the package.
SHARED = {
    "configs": ("data/configs", "*.toml"),
    "scenarios": ("validation/scenarios", "*.toml"),
    "scripts": ("paper/scripts/snapshot.py", "validation/plots/plot_report.py"),
}


def cache_value(build_dir, key):
    try:
        with open(os.path.join(build_dir, "CMakeCache.txt")) as f:
            for line in f:
                m = re.match(rf"{key}:[A-Z]+=(.*)$", line.strip())
                if m:
                    return m.group(1)
    except OSError:
        return None
    return None


def python_suffix(interpreter):
    """The extension suffix of `interpreter` (None if it does not run)."""
    try:
        return subprocess.run([interpreter, "-c", "import sysconfig; print(sysconfig.get_config_var('EXT_SUFFIX'))"],
                              capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None


def serves_this_python(build_dir):
    interpreter = cache_value(build_dir, "HAFF_PYTHON")
    return interpreter is not None and python_suffix(interpreter) == SUFFIX


def build_directory():
    given = os.environ.get("HAFF_BUILD_DIR")
    if given:
        given = os.path.abspath(given)
        if not serves_this_python(given):
            sys.exit(f"HAFF_BUILD_DIR={given} is not a CMake build of haff for this Python ({sys.executable}, "
                     f"{SUFFIX}): its HAFF_PYTHON is {cache_value(given, 'HAFF_PYTHON')}")
        return given, False
    plain = os.path.join(HERE, "build")
    if serves_this_python(plain):
        return plain, False
    tag = SUFFIX.split(".")[1] if SUFFIX.count(".") >= 2 else "python"
    return os.path.join(HERE, "build", f"python-{tag}"), True


class CMakeBuild(build_ext):
    """Builds haff._haff with CMake instead of compiling sources itself."""

    def build_extension(self, ext):
        build_dir, configure = build_directory()
        if configure and not os.path.exists(os.path.join(build_dir, "CMakeCache.txt")):
            args = ["cmake", "-S", HERE, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
                    f"-DHAFF_PYTHON={sys.executable}"]
            if shutil.which("ccache"):
                args += ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache", "-DCMAKE_C_COMPILER_LAUNCHER=ccache"]
            subprocess.run(args, check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 2))
        subprocess.run(["cmake", "--build", build_dir, "--target", "_haff", "-j", jobs], check=True)
        built = glob.glob(os.path.join(build_dir, "python", "haff", "_haff" + SUFFIX))
        if len(built) != 1:
            sys.exit(f"no extension _haff{SUFFIX} in {build_dir}/python/haff after the build")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built[0], target)
        package = os.path.dirname(target)
        for name, sources in SHARED.items():
            destination = os.path.join(package, "share", name)
            shutil.rmtree(destination, ignore_errors=True)
            os.makedirs(destination)
            if len(sources) == 2 and "*" in sources[1]:
                files = sorted(glob.glob(os.path.join(HERE, sources[0], sources[1])))
            else:
                files = [os.path.join(HERE, s) for s in sources]
            for f in files:
                shutil.copy(f, destination)


def scratch():
    """setuptools' build and egg-info folders, below the CMake build tree (not in the sources)."""
    build_dir, _ = build_directory()
    base = os.path.join(build_dir, "setuptools")
    os.makedirs(base, exist_ok=True)
    return {"build": {"build_base": base}, "egg_info": {"egg_base": base}}


setup(ext_modules=[Extension("haff._haff", sources=[])], cmdclass={"build_ext": CMakeBuild}, options=scratch())
