"""Beyond the paper's model: free cooling of rough spheres, whose collisions exchange translational and
rotational energy (production.rule = "rough", tangential restitution beta). For three beta, one small
EDMD ensemble and one DSMC ensemble (cached like the protocol's runs) and `haff theory rough` at the
same tau; the figure shows T_tr and T_rot against tau with the energy balances at the Maxwellian level.
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import h5py
import numpy as np

from figures import plt, save
import runs

R = 0.9        # normal restitution
Q = 0.4        # solid spheres, I = q m sigma^2 / 4
BETAS = (-0.5, 0.0, 0.5)
TAU_MAX = 40.0

CONFIG = """# Free cooling of rough spheres for `make figures` (paper/scripts/rough.py).
[system]
solver = "{solver}"
N = {N}
n = 0.02
seed = {seed}
inertia_q = {q}
[equilibration]
tau = 5.0
[production]
rule = "rough"
r = {r}
beta = {beta}
tau_max = {tau_max}
[sampling]
observables = ["time", "temperature", "rotational_temperature"]
two_time = []
tau_w = []
[sampling.tau]
spacing = "linear"
start = 0.0
points = 41
[sampling.histogram]
tau = []
[output]
snapshots = []
[ensemble]
realisations = {R}
threads = 2
"""
# (N, realisations) per solver and scale: the pipeline's smoke test (SCALE=test) runs small ensembles.
SIZES = {"test": {"edmd": (500, 2), "dsmc": (2000, 2)}}
DEFAULT_SIZE = {"edmd": (2000, 4), "dsmc": (20000, 2)}


def run(haff: Path, out_dir: Path, say, scale_name: str, solver: str, beta: float) -> Path:
    """The ensemble's HDF5 file, simulated unless present with the same configuration text."""
    N, reps = SIZES.get(scale_name, DEFAULT_SIZE)[solver]
    seed = 911 + BETAS.index(beta) + (10 if solver == "dsmc" else 0)
    text = CONFIG.format(solver=solver, N=N, R=reps, seed=seed, q=Q, r=R, beta=beta, tau_max=TAU_MAX)
    return runs.run_text(haff, out_dir, f"rough_cooling_{solver}_beta{beta:+.2f}", text, say)


def read(h5: Path) -> dict:
    with h5py.File(h5, "r") as f:
        return {k: (f[f"observables/{k}/tau"][:], f[f"observables/{k}/value"][:], f[f"observables/{k}/error"][:])
                for k in ("temperature", "rotational_temperature")}


def theory(haff: Path, beta: float, T0: float) -> dict:
    p = subprocess.run([str(haff), "theory", "rough", "--d", "3", "--n", "0.02", "--r", str(R), "--beta", str(beta),
                        "--q", str(Q), "--T0", f"{T0:.17g}", "--tau", f"0:{TAU_MAX:g}:0.5", "--json"],
                       capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"make figures: haff theory rough failed:\n{p.stderr}")
    return json.loads(p.stdout)


def figure(haff: Path, out_dir: Path, fig_dir: Path, say, scale_name: str) -> list[Path]:
    fig, ax = plt.subplots(figsize=(4.6, 3.4))
    colours = ("tab:blue", "tab:orange", "tab:green")
    ratios = {}
    for beta, colour in zip(BETAS, colours):
        edmd = read(run(haff, out_dir, say, scale_name, "edmd", beta))
        dsmc = read(run(haff, out_dir, say, scale_name, "dsmc", beta))
        T0 = float(edmd["temperature"][1][0])
        th = theory(haff, beta, T0)
        ratios[beta] = th["T_rot_over_T_tr"]
        tau, T, dT = edmd["temperature"]
        ax.errorbar(tau, T / T0, yerr=dT / T0, fmt="o", ms=2.5, color=colour, label=f"β = {beta:g}: T_tr")
        tau, Tr, dTr = edmd["rotational_temperature"]
        keep = tau > 0
        ax.errorbar(tau[keep], Tr[keep] / T0, yerr=dTr[keep] / T0, fmt="s", ms=2.5, mfc="none", color=colour,
                    label="T_rot")
        for key, marker in (("temperature", "+"), ("rotational_temperature", "x")):
            tau, v, _ = dsmc[key]
            keep = tau > 0
            ax.plot(tau[keep], v[keep] / float(dsmc["temperature"][1][0]), marker, ms=3, color=colour, alpha=0.6)
        t_th = np.asarray(th["tau"])
        ax.plot(t_th, np.asarray(th["T_tr"]) / T0, "-", lw=0.9, color=colour)
        Tr_th = np.asarray(th["T_rot"])
        ax.plot(t_th[Tr_th > 0], Tr_th[Tr_th > 0] / T0, "--", lw=0.9, color=colour)
    ax.plot([], [], "k-", lw=0.9, label="theory: T_tr")
    ax.plot([], [], "k--", lw=0.9, label="theory: T_rot")
    ax.plot([], [], "k+", label="DSMC")
    ax.set_yscale("log")
    ax.set_ylim(1e-3, 1.5)
    ax.set_xlabel("τ (collisions per particle)")
    ax.set_ylabel("T / T0")
    ax.set_title(f"Rough spheres, free cooling (r = {R:g}, q = {Q:g})", fontsize=9)
    ax.legend(loc="upper right", fontsize=6, ncol=2)
    (out_dir / "rough_theory.json").write_text(json.dumps({f"{b:g}": v for b, v in ratios.items()}))
    return save(fig, fig_dir, "fig_beyond_rough")
