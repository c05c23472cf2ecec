#!/usr/bin/python3
"""Restructuring and refactoring must not change any result: each configuration in configs/ is run
with today's haff and compared, science datasets bit for bit (tests/app/h5compare.py), with the
file the same fixed-seed run wrote before (data/reference/regression/<name>.h5.gz). Provenance,
timestamps and attributes are not compared; datasets the reference lacks are allowed. A deliberate
change of the dynamics regenerates the references with `compare_outputs.py HAFF WORKDIR --write`
and says why in the commit message.
Usage: compare_outputs.py HAFF WORKDIR [--write]"""
import glob
import gzip
import os
import shutil
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
sys.path.insert(0, os.path.join(root, "tests", "app"))
import h5py  # noqa: E402
from h5compare import config, differences  # noqa: E402


def missing_or_changed(reference, new, prefix=""):
    """Keys of the reference configuration that the new one lacks or sets otherwise. A key added
    since the reference was written may appear in the new one: its default keeps the old
    behaviour, and the datasets show whether it does."""
    out = []
    for key, value in reference.items():
        if key not in new:
            out.append(prefix + key + " is missing")
        elif isinstance(value, dict) and isinstance(new[key], dict):
            out += missing_or_changed(value, new[key], prefix + key + ".")
        elif new[key] != value:
            out.append(f"{prefix}{key} = {new[key]!r}, was {value!r}")
    return out

haff, work = sys.argv[1:3]
write = "--write" in sys.argv[3:]
reference_dir = os.path.join(root, "data", "reference", "regression")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)

configs = sorted(glob.glob(os.path.join(here, "configs", "*.toml")))
if len(configs) < 3:
    sys.exit(f"expected the three regression configurations in {here}/configs, found {len(configs)}")
failures = 0
for cfg in configs:
    name = os.path.splitext(os.path.basename(cfg))[0]
    out = os.path.join(work, name + ".h5")
    subprocess.run([haff, "run", cfg, "-o", out], check=True, stderr=subprocess.DEVNULL)
    reference = os.path.join(reference_dir, name + ".h5.gz")
    if write:
        with open(out, "rb") as src, gzip.GzipFile(reference, "wb", mtime=0) as dst:
            shutil.copyfileobj(src, dst)
        print(f"wrote {reference}")
        continue
    expected = os.path.join(work, name + ".reference.h5")
    with gzip.open(reference, "rb") as src, open(expected, "wb") as dst:
        shutil.copyfileobj(src, dst)
    # Datasets added to the layout since the reference was written may appear (e.g. the
    # MDAnalysis particle group); every reference dataset must be there with the same bits.
    problems = [p for p in differences(expected, out, allow_added=True) if p != "the configurations differ"]
    with h5py.File(expected, "r") as a, h5py.File(out, "r") as b:
        problems += missing_or_changed(config(a), config(b))
    for p in problems:
        print(f"{name}: {p}")
    failures += bool(problems)
    print(f"{name}: {'differs' if problems else 'identical'}")
if failures:
    sys.exit(f"{failures} of {len(configs)} regression runs differ from data/reference/regression/")
