#!/usr/bin/python3
"""T1/T2 of binary mixtures by DSMC against `haff theory mixture` (docs/dsmc.md, "Mixtures").

For each mixture: the homogeneous cooling state and the white-noise steady state under both noise
scalings, run with `haff run` (data/configs/binary_mixture.toml with overrides), T1/T2 averaged over
the second part of each realisation's production (after the transient), mean and standard error
over the realisations; the theory at the Maxwellian and first-Sonine levels with the run's N and A.
Species 1 is the first table ("heavy" in the example), species 2 the reference.

Usage: scripts/mixture_study.py HAFF WORKDIR [--N 20000] [--realisations 8]
About a minute in all at the defaults on one core."""
import argparse
import json
import math
import os
import subprocess

import h5py
import numpy as np

MIXTURES = [
    # label, d, m1/m2, sigma1/sigma2, x1, r11, r22, r12
    ("3D mu=4 w=1 x1=0.5 r=0.8", 3, 4.0, 1.0, 0.5, 0.8, 0.8, 0.8),
    ("3D mu=2 w=2 x1=0.3 r=(0.9,0.8,0.85)", 3, 2.0, 2.0, 0.3, 0.9, 0.8, 0.85),
    ("2D mu=4 w=1 x1=0.5 r=0.8", 2, 4.0, 1.0, 0.5, 0.8, 0.8, 0.8),
    ("2D mu=2 w=2 x1=0.3 r=(0.9,0.8,0.85)", 2, 2.0, 2.0, 0.3, 0.9, 0.8, 0.85),
]
A = 0.01


def theory(haff, d, mu, w, x1, r11, r22, r12, N):
    out = subprocess.run([haff, "theory", "mixture", "--d", str(d), "--n", "0.02", "--mass-ratio", str(mu),
                          "--size-ratio", str(w), "--x1", str(x1), "--r11", str(r11), "--r22", str(r22), "--r12",
                          str(r12), "--A", str(A), "--N", str(N), "--json"], check=True, capture_output=True,
                         text=True).stdout
    return json.loads(out)


CONFIG = """[system]
d = {d}
N = {N}
n = 0.02
solver = "dsmc"
[[system.species]]
name = "species1"
mass = {mu}
sigma = {w}
fraction = {x1}
[[system.species]]
name = "species2"
mass = 1.0
sigma = 1.0
fraction = {x2}
[equilibration]
tau = 10.0
[production]
r = [[{r11}, {r12}], [{r12}, {r22}]]
tau_max = 60.0
[sampling]
observables = ["temperature", "species_temperature"]
tau_w = []
[sampling.tau]
spacing = "linear"
start = 0.0
points = 61
[ensemble]
realisations = {realisations}
"""


def measure(haff, work, name, config, sets, tau_from):
    out = os.path.join(work, name + ".h5")
    path = os.path.join(work, name + ".toml")
    with open(path, "w") as f:
        f.write(config)
    subprocess.run([haff, "run", path, "-o", out, "--force", "--quiet", *[a for s in sets for a in ("--set", s)]],
                   check=True)
    with h5py.File(out, "r") as f:
        g = f["observables/species_temperature"]
        tau = g["tau"][:]
        v = g["value_per_realisation"][:]  # [realisation, tau, species]
    keep = tau >= tau_from
    ratios = (v[:, keep, 0] / v[:, keep, 1]).mean(axis=1)
    return ratios.mean(), ratios.std(ddof=1) / math.sqrt(len(ratios))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("haff")
    p.add_argument("work")
    p.add_argument("--N", type=int, default=20000)
    p.add_argument("--realisations", type=int, default=8)
    a = p.parse_args()
    os.makedirs(a.work, exist_ok=True)
    print("| mixture | state | DSMC T1/T2 | Maxwellian | first Sonine | DSMC - Maxwellian | (DSMC - Sonine)/SE |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for k, (label, d, mu, w, x1, r11, r22, r12) in enumerate(MIXTURES):
        th = theory(a.haff, d, mu, w, x1, r11, r22, r12, a.N)
        config = CONFIG.format(d=d, N=a.N, mu=mu, w=w, x1=x1, x2=1.0 - x1, r11=r11, r22=r22, r12=r12,
                               realisations=a.realisations)
        cases = [("HCS", "hcs", [], 15.0)]
        for scaling in ("force", "velocity"):
            T = th[f"T_heated_{scaling}"]
            cases.append((f"heated, {scaling}", f"heated_{scaling}",
                          ["thermostat.kind=white_noise", f"thermostat.A={A}", f"thermostat.noise_scaling={scaling}",
                           f"initial.T0={T}", "production.tau_max=80", "sampling.tau.points=81"], 20.0))
        for state, key, extra, tau_from in cases:
            mean, se = measure(a.haff, a.work, f"m{k}_{key}", config, extra, tau_from)
            m, s = th[f"temperature_ratio_{key}"], th[f"temperature_ratio_{key}_sonine"]
            print(f"| {label} | {state} | {mean:.4f} ± {se:.4f} | {m:.4f} | {s:.4f} | {mean - m:+.4f} | "
                  f"{(mean - s) / se:+.1f} |", flush=True)


if __name__ == "__main__":
    main()
