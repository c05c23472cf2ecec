"""Pictures of the gas: a slab of a snapshot's particles coloured by speed, and the same slab's
coarse-grained density and velocity field.

Usage: /usr/bin/python3 paper/scripts/snapshot.py FILE.h5 [-o OUT_STEM] [--frame K] [--slab W]
writes OUT_STEM.png and OUT_STEM.pdf (default: FILE without .h5, plus _snapshot). make figures
draws two of these (paper/scripts/make_figures.py, paper/README.md "Pictures of the gas").

The slab is |z - L_z/2| < W/2 (3D; default W = L_z/8); a 2D run is drawn whole. Speeds are those
of the centre-of-mass frame in units of the snapshot's thermal speed sqrt(T/m), T = m<c^2>/d over
all particles, so pictures of gases at different temperatures share one colour scale. The
density panel bins the slab on a square mesh of cells about 2 mean free paths wide (at least 8
and at most 48 per edge) and shows n_cell / n_slab; the arrows are each cell's mean velocity
(centre-of-mass frame), in the same units, at a fixed length per unit, so arrows in two pictures
compare too.
"""

from __future__ import annotations

import argparse
import math
import tomllib
from dataclasses import dataclass
from pathlib import Path

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

SPEED_MAX = 3.0    # colour scale of the particles: 0 to 3 thermal speeds
DENSITY_MAX = 3.0  # colour scale of the density: 0 to 3 times the slab's mean


@dataclass
class Slab:
    x: np.ndarray        # [n][2] positions in the plane, wrapped into [0, L)
    speed: np.ndarray    # [n] |c| / sqrt(T/m)
    c: np.ndarray        # [n][2] in-plane velocity / sqrt(T/m)
    L: np.ndarray        # [2] box edges of the plane
    thickness: float     # of the slab (L_z for 2D)
    N: int               # particles in the box
    n: float             # number density N/V
    tau: float
    sigma: float
    d: int


def load_slab(path: Path, frame: int = -1, slab: float | None = None) -> Slab:
    with h5py.File(path, "r") as f:
        if "particles/all" not in f:
            raise SystemExit(f"{path}: no particle snapshots (the run had output.snapshots = [])")
        a = f["particles/all"]
        frames = a["position/value"].shape[0]
        if not -frames <= frame < frames:
            raise SystemExit(f"{path}: frame {frame} out of range ({frames} snapshots)")
        x = a["position/value"][frame]
        v = a["velocity/value"][frame]
        L = a["box/edges/value"][frame]
        tau = float(a["position/tau"][frame])
        config = tomllib.loads(f["parameters/config_toml"][()].decode())
    N, d = x.shape
    mass, sigma = config["system"]["mass"], config["system"]["sigma"]
    x = x - L * np.floor(x / L)
    c = v - v.mean(axis=0)
    T = mass * float((c * c).sum()) / (N * d)
    c = c / math.sqrt(T / mass)
    if d == 3:
        thickness = slab if slab else L[2] / 8
        keep = np.abs(x[:, 2] - L[2] / 2) < thickness / 2
    else:
        thickness = 1.0
        keep = np.ones(N, dtype=bool)
    return Slab(x=x[keep, :2], speed=np.linalg.norm(c[keep], axis=1), c=c[keep, :2], L=L[:2], thickness=thickness,
                N=N, n=N / float(np.prod(L)), tau=tau, sigma=sigma, d=d)


def coarse_field(s: Slab, cells: int | None = None):
    """Density / mean and mean in-plane velocity per cell, on a cells x cells mesh."""
    if cells is None:
        mean_free_path = 1.0 / (math.sqrt(2) * math.pi * s.n * s.sigma ** 2) if s.d == 3 else \
            1.0 / (2 * math.sqrt(2) * s.n * s.sigma)
        cells = int(np.clip(round(s.L.min() / (2 * mean_free_path)), 8, 48))
    edges = [np.linspace(0, s.L[k], cells + 1) for k in range(2)]
    count, _, _ = np.histogram2d(s.x[:, 0], s.x[:, 1], bins=edges)
    ux, _, _ = np.histogram2d(s.x[:, 0], s.x[:, 1], bins=edges, weights=s.c[:, 0])
    uy, _, _ = np.histogram2d(s.x[:, 0], s.x[:, 1], bins=edges, weights=s.c[:, 1])
    with np.errstate(invalid="ignore", divide="ignore"):
        ux, uy = np.where(count > 0, ux / count, 0.0), np.where(count > 0, uy / count, 0.0)
    mean = len(s.x) / cells ** 2
    return count / mean if mean > 0 else count, ux, uy, edges


def draw(path: Path, out_stem: Path, title: str | None = None, frame: int = -1, slab: float | None = None) -> list[Path]:
    s = load_slab(path, frame, slab)
    density, ux, uy, edges = coarse_field(s)
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 5.2), constrained_layout=True)
    # Marker area: a disk of diameter sigma at this axis scale (points^2), floored for visibility.
    inches = 4.6 / float(s.L.max())
    size = max((s.sigma * inches * 72) ** 2 * math.pi / 4, 0.3)
    order = np.argsort(s.speed)  # fast particles drawn last, on top
    sc = left.scatter(s.x[order, 0], s.x[order, 1], c=s.speed[order], s=size, cmap="viridis", vmin=0, vmax=SPEED_MAX,
                      linewidths=0)
    fig.colorbar(sc, ax=left, label=r"speed $|c|/\sqrt{T/m}$", shrink=0.85)
    im = right.imshow(density.T, origin="lower", extent=(0, s.L[0], 0, s.L[1]), cmap="magma", vmin=0,
                      vmax=DENSITY_MAX, interpolation="nearest")
    fig.colorbar(im, ax=right, label=r"density $n_\mathrm{cell}/\bar n_\mathrm{slab}$", shrink=0.85)
    cx, cy = [(e[:-1] + e[1:]) / 2 for e in edges]
    X, Y = np.meshgrid(cx, cy, indexing="ij")
    cell = edges[0][1] - edges[0][0]
    # One thermal speed is drawn as 1.5 cells: arrows compare across pictures.
    right.quiver(X, Y, ux, uy, color="cyan", angles="xy", scale_units="xy", scale=1 / (1.5 * cell), width=0.003)
    for ax in (left, right):
        ax.set_xlim(0, s.L[0])
        ax.set_ylim(0, s.L[1])
        ax.set_aspect("equal")
        ax.set_xlabel(r"$x/\sigma$")
        ax.set_ylabel(r"$y/\sigma$")
    where = f"slab |z - L/2| < {s.thickness / 2:.3g}, {len(s.x):,} of {s.N:,} particles" if s.d == 3 else \
        f"{s.N:,} disks"
    left.set_title(f"particles ({where})", fontsize=9)
    right.set_title(f"coarse-grained density and mean velocity ({density.shape[0]}² cells)", fontsize=9)
    fig.suptitle(title or f"{path.name}: tau = {s.tau:g}, L = {s.L[0]:.4g}", fontsize=11)
    out = []
    out_stem.parent.mkdir(parents=True, exist_ok=True)
    for ext in ("png", "pdf"):
        p = out_stem.with_name(f"{out_stem.name}.{ext}")  # with_suffix would cut a stem with a dot
        fig.savefig(p, dpi=130)
        out.append(p)
    plt.close(fig)
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("file", type=Path)
    ap.add_argument("-o", "--output", type=Path, help="output stem (writes .png and .pdf)")
    ap.add_argument("--frame", type=int, default=-1, help="snapshot index (default: the last)")
    ap.add_argument("--slab", type=float, help="slab thickness in sigma (default: L_z/8)")
    args = ap.parse_args()
    if not args.file.exists():
        raise SystemExit(f"{args.file}: no such file")
    stem = args.output or args.file.with_name(args.file.stem + "_snapshot")
    for p in draw(args.file, stem, frame=args.frame, slab=args.slab):
        print(p)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
