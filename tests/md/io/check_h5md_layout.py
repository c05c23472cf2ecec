#!/usr/bin/python3
"""The H5MD layout as h5py sees it: files written by haff's writer (through the synthetic
stand-in for the engine) and by `haff merge`; and the h5py example of docs/output.md runs.
Usage: check_h5md_layout.py WRITER HAFF WORKDIR DOCS/OUTPUT.MD"""
import os
import shutil
import subprocess
import sys
import tomllib

import h5py
import numpy as np

writer, haff, work, docs = sys.argv[1:5]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
config = os.path.join(work, "config.toml")
with open(config, "w") as f:
    f.write("""
[system]
N = 30
n = 0.05
seed = 4
[production]
r = 0.85
tau_max = 8.0
[sampling]
observables = ["time", "temperature", "velocity_moments"]
tau_w = [0.0, 4.0]
[sampling.tau]
spacing = "log"
start = 0.5
points = 5
include_zero = true
[sampling.lag]
spacing = "linear"
start = 0.0
points = 5
[sampling.histogram]
tau = [0.0, 8.0]
bins = 6
[ensemble]
realisations = 5
[output]
snapshots = [0.0, 4.0, 8.0]
""")
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def path(name):
    return os.path.join(work, name)


def run(*args, expect_ok=True):
    p = subprocess.run(list(args), capture_output=True, text=True)
    if (p.returncode == 0) != expect_ok:
        sys.exit(f"{' '.join(args)} exited {p.returncode}:\n{p.stdout}{p.stderr}")
    return p.stderr


def write(name, first, count, *sets):
    extra = []
    for s in (f"ensemble.first={first}", f"ensemble.realisations={count}", f"output.path={path(name)}") + sets:
        extra += ["--set", s]
    run(writer, config, *extra)


write("whole.h5", 0, 5)
write("a.h5", 0, 2)
write("b.h5", 2, 3)
write("disks.h5", 0, 2, "system.d=2")
run(haff, "merge", path("merged.h5"), path("b.h5"), path("a.h5"))

with h5py.File(path("whole.h5"), "r") as f:
    # /h5md metadata
    check(list(f["h5md"].attrs["version"]) == [1, 1], "h5md version [1, 1]")
    check(len(f["h5md/author"].attrs["name"]) > 0, "h5md author name")
    check(f["h5md/creator"].attrs["name"] == b"haff", "h5md creator name")
    check(len(f["h5md/creator"].attrs["version"]) > 0, "h5md creator version")
    # particles/all: box and snapshots, step and time shared by hard links
    box = f["particles/all/box"]
    check(box.attrs["dimension"] == 3, "box dimension 3")
    check([b.decode() for b in box.attrs["boundary"]] == ["periodic"] * 3, "box boundary periodic")
    check(box["edges/value"].shape == (3, 3), "box edges as a time series")
    check(np.allclose(box["edges/value"][0], (30 / 0.05) ** (1 / 3)), "box edge (N/n)^(1/3)")
    pos = f["particles/all/position"]
    check(pos["value"].shape == (3, 30, 3), "position value [frames][N][d]")
    check(list(pos["tau"][:]) == [0.0, 4.0, 8.0], "snapshot tau")
    check(f["particles/all/velocity/value"].shape == (3, 30, 3), "velocity value")
    check(f["particles/all/box/edges/step"] == pos["step"], "box/edges/step is position/step (hard link)")
    check(f["particles/all/velocity/time"] == pos["time"], "velocity/time is position/time (hard link)")
    check(f["particles/all"].attrs["realisation"] == 0, "snapshots of the first realisation")
    check(pos["value"].attrs["unit"] == b"length" and pos["time"].attrs["unit"] == b"time", "H5MD unit attributes")
    check(f["h5md/modules/units"].attrs["system"] == b"reduced", "the reduced unit system is declared")
    # One particle group, no copy (MDAnalysis reads `haff export --format h5md`, docs/output.md).
    check(list(f["particles"]) == ["all"], f"particle groups {list(f['particles'])}: particles/all alone")
    # Chunks sized to the data: one chunk holds at most the frames the run records, and the
    # snapshots (values of more than a few kB) are compressed with filters h5py reads by default.
    for name in ("position/value", "velocity/value", "position/step", "position/time", "box/edges/value"):
        ds = f["particles/all/" + name]
        check(ds.chunks is not None and ds.chunks[0] <= 3, f"particles/all/{name} chunked by at most 3 frames")
    check(pos["value"].compression == "gzip" and pos["value"].shuffle, "snapshot positions shuffled and deflated")
    check(f["particles/all/velocity/value"].compression == "gzip", "snapshot velocities deflated")
    # observables: step/time/value plus tau, error, count and per-realisation records
    T = f["observables/temperature"]
    for name in ("step", "time", "tau", "value", "error", "count", "value_per_realisation", "realisation",
                 "time_per_realisation"):
        check(name in T, f"observables/temperature/{name}")
    check(T.attrs["clock"] == b"tau", "clock attribute")
    check(T["step"].dtype == np.int64 and list(T["step"][:]) == [round(t * 15) for t in T["tau"][:]],
          "step is the collision count tau N/2")
    per = T["value_per_realisation"][:]
    check(per.shape == (5, 6), "value_per_realisation [R][samples]")
    check(np.allclose(T["value"][:], np.nanmean(per, axis=0), rtol=1e-13), "value is the mean over realisations")
    n = np.sum(~np.isnan(per), axis=0)
    check(list(T["count"][:]) == list(n), "count is the number of realisations per sample")
    check(np.allclose(T["error"][:], np.nanstd(per, axis=0, ddof=1) / np.sqrt(n), rtol=1e-12),
          "error is the standard error of the mean")
    check(np.allclose(T["time"][:], np.nanmean(T["time_per_realisation"][:], axis=0), rtol=1e-13),
          "time is the ensemble mean of t at each tau")
    check(f["observables/velocity_moments/value"].shape == (6, 3), "vector observable [samples][3]")
    hist = f["observables/velocity_histogram/component"]
    check(hist["value"].shape == (2, 6) and hist["bin_edges"].shape == (7,), "histograms with bin edges")
    # dynamics: two-time functions
    C = f["dynamics/all/velocity_autocorrelation"]
    check(list(C["waiting_time"][:]) == [0.0, 4.0], "waiting_time")
    check(list(C["lag_time"][:]) == [0.0, 2.0, 4.0, 6.0, 8.0], "lag_time")
    check(C["value"].shape == (2, 5) and C["error"].shape == (2, 5) and C["count"].shape == (2, 5), "C shapes")
    check(list(C["count"][1]) == [5, 5, 5, 0, 0], "lags after the end of production are not sampled")
    # parameters: the resolved configuration (TOML and attributes) and provenance
    cfg = tomllib.loads(f["parameters/config_toml"][()].decode())
    check(cfg["production"]["r"] == 0.85 and cfg["system"]["N"] == 30, "config_toml")
    check(f["parameters/config/production"].attrs["r"] == 0.85, "config as attributes")
    check(f["parameters/config/sampling/tau"].attrs["spacing"] == b"log", "nested config tables as groups")
    check(bool(f["parameters/config/output"].attrs["per_realisation"]) is True, "booleans read as booleans")
    prov = f["parameters/provenance"].attrs
    for key in ("haff_version", "git_commit", "host", "start_time", "wall_time_s", "seed", "command_line"):
        check(key in prov, f"provenance/{key}")
    check(prov["seed"] == 4, "provenance seed")

with h5py.File(path("disks.h5"), "r") as f:
    check(f["particles/all/box"].attrs["dimension"] == 2, "2D box dimension")
    check(f["particles/all/position/value"].shape == (3, 30, 2), "2D positions")
    check(f["particles/all/box/edges/value"].shape == (3, 2), "2D box edges")
    check(list(f["particles"]) == ["all"], "2D: particles/all alone")

# The merged file equals the single run, dataset for dataset, bit for bit.
with h5py.File(path("whole.h5"), "r") as a, h5py.File(path("merged.h5"), "r") as b:
    def compare(name, obj):
        if isinstance(obj, h5py.Dataset):
            other = b.get(name)
            if other is None:
                failures.append(f"merged.h5 lacks {name}")
            elif obj.shape != other.shape or obj[()].tobytes() != other[()].tobytes():
                failures.append(f"merged.h5:{name} differs from the single run")
    for group in ("observables", "dynamics", "particles"):
        a[group].visititems(lambda n, o, g=group: compare(f"{g}/{n}", o))
    check(len(b["parameters/provenance/inputs"]) == 2, "merged provenance lists its inputs")
    merged_cfg = tomllib.loads(b["parameters/config_toml"][()].decode())
    check(merged_cfg["ensemble"]["realisations"] == 5 and merged_cfg["ensemble"]["first"] == 0, "merged range")

# Refusals: overlapping ranges, different physics, an existing output.
write("c.h5", 2, 3, "production.r=0.9")
err = run(haff, "merge", path("bad.h5"), path("a.h5"), path("whole.h5"), expect_ok=False)
check("overlap" in err, f"overlapping ranges are refused: {err}")
err = run(haff, "merge", path("bad.h5"), path("a.h5"), path("c.h5"), expect_ok=False)
check("production.r" in err, f"differing configurations are refused naming the key: {err}")
err = run(haff, "merge", path("merged.h5"), path("a.h5"), path("b.h5"), expect_ok=False)
check("already exists" in err, f"an existing output is refused: {err}")
check(not os.path.exists(path("bad.h5")), "no output after a refused merge")
run(haff, "merge", "--force", path("merged.h5"), path("a.h5"), path("b.h5"))

# The example in docs/output.md runs as written on a real file.
with open(docs) as f:
    text = f.read()
example = text.split("```python\n", 1)[1].split("```", 1)[0]
cwd = os.getcwd()
os.chdir(work)
shutil.copy("whole.h5", "haff.h5")
try:
    exec(compile(example, "docs/output.md", "exec"), {})
except Exception as e:  # noqa: BLE001 - any failure of the example is a failure of the docs
    failures.append(f"the h5py example of docs/output.md fails: {e!r}")
os.chdir(cwd)

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("h5md layout: all checks passed")
