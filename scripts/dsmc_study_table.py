#!/usr/bin/python3
"""Markdown tables of docs/dsmc.md from the JSON lines of scripts/dsmc_study.sh (`haff bench dsmc-study`)."""
import json
import sys


def pm(x, digits=5):
    return f"{x['mean']:.{digits}f} ± {x['se']:.{digits}f}"


def dt_shift(d, r, A_dt_over_T, kappa):
    """First-Sonine shift of the white-noise a2 from a kick interval dt (tests/md/dsmc/test_heated.cpp)."""
    e = 1 - r * r
    mu4_1 = (1 + r) * (62 * d - 30 * d * r - 30 * r**3 + 30 * r**2 - 117 * r + 85) / 32
    mu2_1 = 3 * e / 16
    delta = kappa * A_dt_over_T / 2
    return (d + 2) * e * delta / (mu4_1 - (d + 2) * mu2_1)


rows = [json.loads(line) for line in open(sys.argv[1]) if line.strip()]

print("Homogeneous cooling state (N = 2·10^5, τ = 46 d/ε collisions per particle after 30, a2 sampled every collision per particle, blocking errors)\n")
print("| d | r | a2 DSMC | a2 van Noije-Ernst | a2 Brilliantov-Pöschel | a2 second Sonine | DSMC/VNE − 1 "
      "| a3 DSMC | a3 second Sonine | −d ln T/dτ DSMC | Sonine, measured a2 |")
print("| --- " * 11 + "|")
for j in rows:
    if j["state"] != "hcs":
        continue
    a2 = j["a2"]["mean"]
    eps = 1 - j["r"] ** 2
    rate_theory = eps * (1 + 3 * a2 / 16) / (1 - a2 / 16) / j["d"]
    print(f"| {j['d']} | {j['r']} | {pm(j['a2'])} | {j['a2_vne']:.5f} | {j['a2_bp']:.5f} | "
          f"{j['a2_second_sonine']:.5f} | {a2 / j['a2_vne'] - 1:+.3f} ± {j['a2']['se'] / abs(j['a2_vne']):.3f} | "
          f"{pm(j['a3'])} | {j['a3_second_sonine']:.5f} | {pm(j['cooling_rate_per_collision'], 6)} | {rate_theory:.6f} |")

print("\nWhite-noise steady state (N = 2·10^4, 400 collisions per particle after 30, uniform kicks; A such that the "
      "first-Sonine Ts = 1)\n")
print("| d | r | kicks | dt (mean free times) | a2 DSMC | first-Sonine dt shift | a2 van Noije-Ernst "
      "| a2 Brilliantov-Pöschel | a2 second Sonine | Ts/Ts theory |")
print("| --- " * 10 + "|")
for j in rows:
    if j["state"] != "white_noise":
        continue
    d, r = j["d"], j["r"]
    # A s^2 dt / T with s^2 = 1/12: A s^2 = H = zeta Ts (Ts = 1), zeta dt = (eps/d)(1 + 3a2/16)(dt omega)
    zeta_dt = (1 - r * r) / d * (1 + 3 * j["a2_vne"] / 16) * j["dt_mean_free_times"] / (1 - j["a2_vne"] / 16)
    kappa = (d + 0.8) / (d + 2) if j["noise"] == "uniform" else 1.0
    print(f"| {d} | {r} | {j['kick']} | {j['dt_mean_free_times']} | {pm(j['a2'])} | "
          f"{dt_shift(d, r, zeta_dt, kappa):+.5f} | {j['a2_vne']:.5f} | {j['a2_bp']:.5f} | "
          f"{j['a2_second_sonine']:.5f} | {pm(j['Ts_over_theory'])} |")

print("\nVelocity autocorrelation (N = 5·10^4; waiting times 12 collisions apart: 200 elastic, 46 d/(12 ε) inelastic; τ clock)\n")
print("| d | r | −ln C/τ at τ = 0.1 | local rate τ 1–2 | local rate τ 2–3 | local rate τ 3–5 | ∫C dτ DSMC "
      "| 1/γ first Sonine | γ first Sonine | γ_eff = 1/∫C dτ |")
print("| --- " * 10 + "|")
for j in rows:
    if j["state"] != "vacf":
        continue
    p0 = j["profile"][0]
    lr = {(round(x["lag_from"], 1), round(x["lag_to"], 1)): x["rate"] for x in j["local_rates"]}
    integ = j["integral"]
    print(f"| {j['d']} | {j['r']} | {p0['minus_ln_C_over_lag']:.4f} ± {p0['se']:.4f} | {lr[(1.0, 2.0)]:.4f} | "
          f"{lr[(2.0, 3.0)]:.4f} | {lr[(3.0, 5.0)]:.4f} | {integ['mean']:.4f} ± {integ['se']:.4f} | "
          f"{j['one_over_gamma_theory']:.4f} | {j['gamma_theory_first_sonine']:.4f} | {1 / integ['mean']:.4f} |")
