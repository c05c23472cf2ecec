#!/usr/bin/python3
"""Kick-interval (dt) convergence study of the white-noise thermostat.

Runs `haff bench dt-study` (unless its output is already in paper/data/ and --run is not
given), then draws paper/figures/dt_study.png (and .pdf) and prints the convergence table used
in paper/dt_study.md.

    /usr/bin/python3 paper/scripts/dt_study.py [--run] [--haff build/bin/haff]

A dt is "converged" when the steady T/Ts, a2 and every point of the velocity autocorrelation
agree with the smallest dt within two combined standard errors.
"""
import argparse
import json
import math
import pathlib
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
DATA = ROOT / "paper" / "data"
FIG = ROOT / "paper" / "figures"

STUDIES = {
    # noise: (fractions of the mean free time at Ts, realisations)
    "uniform": ("1,0.3,0.1,0.03,0.01,0.003", 8),
    "gaussian": ("1,0.3,0.1,0.01", 8),
}


def run_check(haff):
    """Both noises at dt = 0.03 t_mf with another seed: an independent estimate of the dt -> 0 a2."""
    out = ""
    for noise in ("uniform", "gaussian"):
        cmd = [haff, "bench", "dt-study", "--N", "2000", "--fractions", "0.03", "--realisations", "12",
               "--transient", "80", "--steady", "200", "--noise", noise, "--seed", "101"]
        print("running:", " ".join(cmd), file=sys.stderr)
        out += subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    (DATA / "dt_study_check.jsonl").write_text(out)


def run(haff, noise):
    fractions, reals = STUDIES[noise]
    cmd = [haff, "bench", "dt-study", "--N", "2000", "--fractions", fractions, "--realisations", str(reals),
           "--transient", "80", "--steady", "200", "--noise", noise]
    print("running:", " ".join(cmd), file=sys.stderr)
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    (DATA / f"dt_study_{noise}.jsonl").write_text(out)


def load(noise):
    rows = [json.loads(l) for l in (DATA / f"dt_study_{noise}.jsonl").read_text().splitlines() if l.strip()]
    return sorted(rows, key=lambda r: r["dt_over_mean_free_time"])


def converged(rows):
    ref = rows[0]
    verdict = []
    for r in rows:
        worst = 0.0
        pairs = [(r["T_over_Ts"], r["T_over_Ts_se"], ref["T_over_Ts"], ref["T_over_Ts_se"]),
                 (r["a2"], r["a2_se"], ref["a2"], ref["a2_se"])]
        pairs += list(zip(r["autocorrelation"][1:], r["autocorrelation_se"][1:], ref["autocorrelation"][1:],
                          ref["autocorrelation_se"][1:]))
        for x, ex, y, ey in pairs:
            s = math.hypot(ex, ey)
            worst = max(worst, abs(x - y) / s if s > 0 else 0.0)
        verdict.append(worst)
    return verdict


def table(noise, rows):
    z = converged(rows)
    print(f"\n{noise} noise (N = {rows[0]['N']}, {rows[0]['realisations']} realisations, r = {rows[0]['r']}):")
    print("| dt / t_mf | dt | T / Ts | a2 | Cbar(1) | Cbar(2) | Cbar(4) | max deviation / sigma |")
    print("|---|---|---|---|---|---|---|---|")
    for r, w in zip(rows, z):
        c = r["autocorrelation"]
        ce = r["autocorrelation_se"]
        k = {lag: int(round(lag / r["lag_tau"][1])) for lag in (1, 2, 4)}
        print(f"| {r['dt_over_mean_free_time']:g} | {r['dt']:.3f} | {r['T_over_Ts']:.4f}({r['T_over_Ts_se'] * 1e4:.0f}) "
              f"| {r['a2']:.4f}({r['a2_se'] * 1e4:.0f}) | "
              + " | ".join(f"{c[k[l]]:.4f}({ce[k[l]] * 1e4:.0f})" for l in (1, 2, 4)) + f" | {w:.1f} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--run", action="store_true", help="run the study even if its data exist")
    ap.add_argument("--haff", default=str(ROOT / "build" / "bin" / "haff"))
    args = ap.parse_args()
    DATA.mkdir(parents=True, exist_ok=True)
    FIG.mkdir(parents=True, exist_ok=True)
    for noise in STUDIES:
        if args.run or not (DATA / f"dt_study_{noise}.jsonl").exists():
            run(args.haff, noise)
    if args.run or not (DATA / "dt_study_check.jsonl").exists():
        run_check(args.haff)
    uni, gau = load("uniform"), load("gaussian")
    check = [json.loads(l) for l in (DATA / "dt_study_check.jsonl").read_text().splitlines() if l.strip()]

    fig, ax = plt.subplots(2, 2, figsize=(11, 8.5))
    cmap = plt.get_cmap("viridis")
    for k, r in enumerate(uni):
        col = cmap(k / max(1, len(uni) - 1))
        tr = r["transient_T_over_Ts"]
        ax[0, 0].semilogy(range(len(tr)), tr, color=col, label=f"dt = {r['dt_over_mean_free_time']:g} $t_{{mf}}$")
        ref = uni[0]["autocorrelation"]
        ax[1, 1].errorbar(r["lag_tau"], [a - b for a, b in zip(r["autocorrelation"], ref)],
                          yerr=r["autocorrelation_se"], color=col, marker=".", lw=1, capsize=2,
                          label=f"{r['dt_over_mean_free_time']:g}")
    a = uni[0]
    tau = range(len(a["transient_T_over_Ts"]))
    # Enskog-Sonine relaxation in the collision clock (haff formula sheet): T^(3/2) relaxes to Ts^(3/2) at 3 eps_tau / 2d.
    a2v = a["a2_van_noije_ernst"]
    eps = 1 - a["r"] ** 2
    eps_tau = eps * (1 + 3 * a2v / 16) / (1 - a2v / 16)
    t0 = a["T0"] / a["Ts_closed_form"]
    ax[0, 0].semilogy(tau, [(1 + (t0 ** 1.5 - 1) * math.exp(-3 * eps_tau * x / 6)) ** (2 / 3) for x in tau], "k--",
                      lw=1, label="first-Sonine relaxation")
    ax[0, 0].set_xlabel(r"$\tau$ (collisions per particle)")
    ax[0, 0].set_ylabel(r"$T(\tau)/T_s$")
    ax[0, 0].set_title(f"transient from $T_0$ = {a['T0']:g} (uniform noise)")
    ax[0, 0].legend(fontsize=7)

    for rows, mk, lab in ((uni, "o", "uniform"), (gau, "s", "Gaussian")):
        x = [r["dt_over_mean_free_time"] for r in rows]
        ax[0, 1].errorbar(x, [r["T_over_Ts"] for r in rows], yerr=[r["T_over_Ts_se"] for r in rows], marker=mk,
                          capsize=3, label=lab)
        ax[1, 0].errorbar(x, [r["a2"] for r in rows], yerr=[r["a2_se"] for r in rows], marker=mk, capsize=3,
                          label=lab)
    ax[0, 1].axhline(1.0, color="k", lw=0.8)
    ax[0, 1].set_xscale("log")
    ax[0, 1].set_xlabel(r"$dt / t_{mf}(T_s)$")
    ax[0, 1].set_ylabel(r"steady $T / T_s$ (closed form)")
    ax[0, 1].legend()
    for c in check:
        ax[1, 0].errorbar([c["dt_over_mean_free_time"] * (1.15 if c["noise"] == "gaussian" else 0.87)], [c["a2"]],
                          yerr=[c["a2_se"]], marker="o" if c["noise"] == "uniform" else "s", mfc="none", color="gray",
                          capsize=3, ls="none", label=f"{c['noise']}, other seed")
    ax[1, 0].axhline(a2v, color="k", lw=0.8, ls="--", label="van Noije & Ernst (first Sonine)")
    ax[1, 0].set_xscale("log")
    ax[1, 0].set_xlabel(r"$dt / t_{mf}(T_s)$")
    ax[1, 0].set_ylabel(r"steady $a_2$")
    ax[1, 0].legend(fontsize=8)
    ax[1, 1].axhline(0.0, color="k", lw=0.8)
    ax[1, 1].set_xlabel(r"lag (collisions per particle)")
    ax[1, 1].set_ylabel(rf"$\bar C(\mathrm{{lag}}) - \bar C_{{dt={uni[0]['dt_over_mean_free_time']:g}}}$")
    ax[1, 1].set_title("velocity autocorrelation, steady state (uniform)")
    ax[1, 1].legend(title=r"$dt/t_{mf}$", fontsize=7)
    fig.suptitle(f"white-noise thermostat: d = 3, N = {a['N']}, n = {a['n']}, r = {a['r']}, A = {a['A']}")
    fig.tight_layout()
    for ext in ("png", "pdf"):
        fig.savefig(FIG / f"dt_study.{ext}", dpi=130)
    table("uniform", uni)
    table("gaussian", gau)
    print("\nindependent seeds (seed 101, 12 realisations):")
    for c in check:
        print(f"  {c['noise']:<8} dt = {c['dt_over_mean_free_time']} t_mf: T/Ts = {c['T_over_Ts']:.4f}({c['T_over_Ts_se'] * 1e4:.0f}),"
              f" a2 = {c['a2']:.4f}({c['a2_se'] * 1e4:.0f})")
    # dt -> 0 estimate of a2 from the independent ensembles (both noises, small dt)
    est = [(r["a2"], r["a2_se"]) for rows in (uni, gau) for r in rows if r["dt_over_mean_free_time"] <= 0.1]
    est_u = [(r["a2"], r["a2_se"]) for r in uni if r["dt_over_mean_free_time"] <= 0.1]
    est_g = [(r["a2"], r["a2_se"]) for r in gau if r["dt_over_mean_free_time"] <= 0.1]
    groups = [est_u, est_g] + [[(c["a2"], c["a2_se"])] for c in check]
    means = [(sum(a for a, _ in g) / len(g), max(e for _, e in g)) for g in groups]
    w = [1 / e ** 2 for _, e in means]
    m = sum(a * wi for (a, _), wi in zip(means, w)) / sum(w)
    print(f"a2 for dt <= 0.1 t_mf, four independent ensembles combined: {m:.5f} +- {sum(w) ** -0.5:.5f}"
          f" (van Noije & Ernst: {a2v:.5f})")
    print(f"\nfigure: {FIG / 'dt_study.png'}")


if __name__ == "__main__":
    main()
