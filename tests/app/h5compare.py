"""Compares two haff result files the way "the same result" is meant: every dataset under
/observables, /dynamics and /particles bit for bit (NaN included), and the resolved
configurations apart from the keys that may differ (output, checkpoint and ensemble.threads)."""
import tomllib

import h5py
import numpy as np

SCIENCE = ("observables", "dynamics", "particles")


def datasets(f):
    out = {}

    def visit(name, obj):
        if isinstance(obj, h5py.Dataset) and name.split("/")[0] in SCIENCE:
            out[name] = obj[()]

    f.visititems(visit)
    return out


def config(f, ignore=("output", "checkpoint")):
    c = tomllib.loads(f["parameters/config_toml"][()].decode())
    for k in ignore:
        c.pop(k, None)
    c.get("ensemble", {}).pop("threads", None)
    return c


def differences(path_a, path_b, allow_added=False):
    """The list of differences between two files (empty when they hold the same result). With
    allow_added, datasets that only the second file has are no difference (a layout that has
    grown since the first was written); every dataset of the first must still be there."""
    problems = []
    with h5py.File(path_a, "r") as a, h5py.File(path_b, "r") as b:
        da, db = datasets(a), datasets(b)
        missing, added = sorted(set(da) - set(db)), sorted(set(db) - set(da))
        if missing or (added and not allow_added):
            problems.append(f"different datasets: {missing + added}")
        for name in sorted(set(da) & set(db)):
            x, y = np.asarray(da[name]), np.asarray(db[name])
            if x.dtype != y.dtype or x.shape != y.shape or x.tobytes() != y.tobytes():
                problems.append(f"{name} differs")
        if len(da) < 10:
            problems.append(f"only {len(da)} datasets compared")
        if config(a) != config(b):
            problems.append("the configurations differ")
    return problems
