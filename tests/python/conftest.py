"""Shared pieces of the Python module's tests: the haff binary they compare with, the source
tree, and a tiny fixed-seed configuration. ctest passes HAFF_EXE and HAFF_SOURCE_DIR and puts
the build tree's python/ on PYTHONPATH (tests/python/CMakeLists.txt)."""
import json
import os
import subprocess
import sys

import pytest

SOURCE_DIR = os.environ.get("HAFF_SOURCE_DIR",
                            os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(SOURCE_DIR, "tests", "app"))  # h5compare


def haff_exe():
    exe = os.environ.get("HAFF_EXE")
    if not exe or not os.path.exists(exe):
        pytest.fail("HAFF_EXE must name the built haff binary (ctest sets it)")
    return exe


def cli(*args, check=True):
    """Runs haff with args; returns the CompletedProcess (text)."""
    p = subprocess.run([haff_exe(), *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        pytest.fail(f"haff {' '.join(map(str, args))} exited with {p.returncode}: {p.stderr}")
    return p


def cli_json(*args):
    return json.loads(cli(*args, "--json").stdout)


@pytest.fixture
def small_config_path():
    return os.path.join(HERE, "small_heated.toml")
