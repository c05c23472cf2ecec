"""Beyond the paper's model: free cooling of viscoelastic spheres, whose restitution rises towards 1
as the impacts soften (production.rule = "viscoelastic"). One EDMD ensemble (cached like the
protocol's runs) and `haff theory viscoelastic` at its times; the figure shows T(t) on log-log axes
with Haff's t^-2 of constant restitution and the t^-5/3 law of viscoelastic spheres.
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import h5py
import numpy as np

from figures import plt, save
import runs

B = 0.1  # material constant: r = 0.90 at the mean impact speed of T0 = 1

CONFIG = """# Free cooling of viscoelastic spheres for `make figures` (paper/scripts/viscoelastic.py).
[system]
N = {N}
n = 0.02
seed = 901
[equilibration]
tau = 20.0
[production]
rule = "viscoelastic"
viscoelastic_b = {B}
tau_max = 300.0
[sampling]
observables = ["time", "temperature"]
[sampling.tau]
spacing = "log"
start = 0.1
points = 60
[sampling.histogram]
tau = []
[output]
snapshots = []
[ensemble]
realisations = {R}
threads = 2
"""
# N and realisations per scale: the pipeline's smoke test (SCALE=test) runs a small ensemble.
SIZES = {"test": (500, 2)}
DEFAULT_SIZE = (2000, 8)


def run(haff: Path, out_dir: Path, say, scale_name: str) -> Path:
    """The ensemble's HDF5 file, simulated unless present with the same configuration text."""
    N, R = SIZES.get(scale_name, DEFAULT_SIZE)
    text = CONFIG.format(N=N, R=R, B=B)
    return runs.run_text(haff, out_dir, "viscoelastic_cooling", text, say)


def figure(haff: Path, out_dir: Path, fig_dir: Path, say, scale_name: str) -> list[Path]:
    h5 = run(haff, out_dir, say, scale_name)
    with h5py.File(h5, "r") as f:
        T = f["observables/temperature/value"][:]
        dT = f["observables/temperature/error"][:]
        t = f["observables/time/value"][:]
    keep = t > 0
    t, T, dT = t[keep], T[keep], dT[keep]
    times = ",".join(f"{x:.17g}" for x in t)
    p = subprocess.run([str(haff), "theory", "viscoelastic", "--b", str(B), "--t", times, "--json"],
                       capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"make figures: haff theory viscoelastic failed:\n{p.stderr}")
    th = json.loads(p.stdout)
    (out_dir / "viscoelastic_theory.json").write_text(p.stdout)
    Tth = np.asarray(th["T"])
    fig, ax = plt.subplots(figsize=(4.2, 3.2))
    ax.errorbar(t, T, yerr=dT, fmt="o", ms=2.5, color="tab:blue", label=f"EDMD, viscoelastic (b = {B})")
    ax.plot(t, Tth, color="black", label="moment equations (CVODE)")
    t_ref, T_ref = t[-1], Tth[-1]
    ax.plot(t, T_ref * (t / t_ref) ** -2.0, "--", color="tab:red", label=r"Haff $t^{-2}$")
    ax.plot(t, T_ref * (t / t_ref) ** (-5.0 / 3.0), ":", color="tab:green", label=r"$t^{-5/3}$")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_ylim(0.5 * T.min(), 2.0 * T.max())
    ax.set_xlabel("t")
    ax.set_ylabel("T / T0")
    ax.set_title(f"Viscoelastic spheres, free cooling (late exponent of the theory {th['late_exponent']:.3f})")
    ax.legend(loc="lower left")
    return save(fig, fig_dir, "fig_beyond_viscoelastic")
