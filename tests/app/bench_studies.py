#!/usr/bin/python3
"""`haff bench dt-study` and `haff bench dsmc-study` at a tiny scale: each prints one JSON line per
run with exactly the keys its readers use (paper/scripts/dt_study.py, scripts/dsmc_study_table.py),
on the sampling grids the options ask for, and bad options are refused before any run.
Usage: bench_studies.py HAFF"""
import json
import math
import subprocess
import sys

haff = sys.argv[1]
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def lines(*args):
    out = subprocess.run([haff, "bench", *args], check=True, capture_output=True, text=True).stdout
    return [json.loads(line) for line in out.splitlines() if line.strip()]


DT_KEYS = {"dt_over_mean_free_time", "dt", "mean_free_time_at_Ts", "Ts_closed_form", "a2_van_noije_ernst", "N", "n",
           "r", "A", "T0", "noise", "realisations", "T_over_Ts", "T_over_Ts_se", "a2", "a2_se", "transient_T_over_Ts",
           "transient_T_over_Ts_se", "lag_tau", "autocorrelation", "autocorrelation_se"}
rows = lines("dt-study", "--N", "200", "--fractions", "0.1,1", "--realisations", "2", "--equilibrate", "2",
             "--transient", "3", "--steady", "8", "--lag-max", "2", "--lag-step", "0.5", "--noise", "gaussian")
check(len(rows) == 2, f"dt-study: {len(rows)} lines for 2 fractions")
for row, fraction in zip(rows, (0.1, 1.0)):
    check(set(row) == DT_KEYS, f"dt-study keys: missing {DT_KEYS - set(row)}, extra {set(row) - DT_KEYS}")
    if set(row) != DT_KEYS:
        continue
    check(row["dt_over_mean_free_time"] == fraction, f"dt-study fraction {row['dt_over_mean_free_time']}")
    check(math.isclose(row["dt"], fraction * row["mean_free_time_at_Ts"], rel_tol=1e-12), "dt = fraction * t_mf")
    check(row["noise"] == "gaussian" and row["realisations"] == 2 and row["N"] == 200, "dt-study echoes its options")
    # The transient is sampled every tau = 1 below --transient, the lags every --lag-step to --lag-max.
    check(len(row["transient_T_over_Ts"]) == 3 == len(row["transient_T_over_Ts_se"]), "transient points")
    check(row["lag_tau"] == [0.0, 0.5, 1.0, 1.5, 2.0], f"lag grid {row['lag_tau']}")
    check(len(row["autocorrelation"]) == 5 == len(row["autocorrelation_se"]), "autocorrelation points")
    # Cbar(0) = 1 in every realisation (round-off of two sums of the same products).
    check(abs(row["autocorrelation"][0] - 1.0) < 1e-12, f"Cbar(0) = {row['autocorrelation'][0]}")
    check(0.0 < row["autocorrelation"][-1] < 1.0, f"Cbar(lag max) = {row['autocorrelation'][-1]}")
    # Equilibrated at T0 = 1, the gas starts far above Ts (T0/Ts ~ 30 at r = 0.8).
    check(row["transient_T_over_Ts"][0] > 10.0, f"T(0)/Ts = {row['transient_T_over_Ts'][0]}")
    for key in ("T_over_Ts_se", "a2_se"):
        check(math.isfinite(row[key]) and row[key] > 0.0, f"{key} = {row[key]} from 2 realisations")

HCS_KEYS = {"state", "d", "r", "N", "tau", "seed", "a2", "a3", "cooling_rate_per_collision", "a2_vne", "a2_bp",
            "a2_second_sonine", "a3_second_sonine"}
WN_KEYS = {"state", "kick", "noise", "dt_mean_free_times", "d", "r", "N", "tau", "seed", "Ts_over_theory", "a2", "a3",
           "a2_vne", "a2_bp", "a2_second_sonine", "a3_second_sonine"}
VACF_KEYS = {"state", "d", "r", "N", "waits", "seed", "profile", "local_rates", "integral",
             "gamma_theory_first_sonine", "one_over_gamma_theory"}
for args, keys, blocked in (
        (["hcs", "--d", "2", "--r", "0.8", "--N", "2000", "--tau", "40", "--tau-relax", "2"], HCS_KEYS,
         ("a2", "a3", "cooling_rate_per_collision")),
        (["wn", "--d", "3", "--r", "0.8", "--N", "2000", "--tau", "40", "--tau-relax", "5", "--kick", "poisson"],
         WN_KEYS, ("Ts_over_theory", "a2", "a3")),
        (["vacf", "--d", "3", "--r", "1", "--N", "2000", "--waits", "3", "--tau-relax", "1"], VACF_KEYS, ())):
    out = lines("dsmc-study", *args)
    check(len(out) == 1, f"dsmc-study {args[0]}: {len(out)} lines")
    j = out[0]
    check(set(j) == keys, f"dsmc-study {args[0]} keys: missing {keys - set(j)}, extra {set(j) - keys}")
    for key in blocked:
        v = j.get(key, {})
        check(set(v) == {"mean", "se", "converged"} and math.isfinite(v["mean"]) and v["se"] > 0.0,
              f"dsmc-study {args[0]} {key} = {v}")
    if args[0] == "hcs" and "cooling_rate_per_collision" in j:
        # Haff's law in the tau clock: -d ln T/dtau = eps (1 + O(a2)) / d, 0.18 for d = 2, r = 0.8.
        rate = j["cooling_rate_per_collision"]["mean"]
        check(abs(rate - 0.36 / 2) < 0.02, f"hcs cooling rate {rate}")
    if args[0] == "wn" and "Ts_over_theory" in j:
        check(abs(j["Ts_over_theory"]["mean"] - 1.0) < 0.1, f"wn Ts/theory {j['Ts_over_theory']['mean']}")
    if args[0] == "vacf" and "profile" in j:
        check(len(j["profile"]) == 7 and len(j["local_rates"]) == 6, "vacf profile and rates")
        # The elastic initial decay rate is 2/d in the tau clock.
        check(abs(j["profile"][0]["minus_ln_C_over_lag"] - 2 / 3) < 0.05, f"vacf initial rate {j['profile'][0]}")
        check(abs(j["integral"]["mean"] - j["one_over_gamma_theory"]) < 0.2, f"vacf integral {j['integral']}")

# Bad options are refused with a message naming them.
for args, name in ((["dt-study", "--steady", "1", "--lag-max", "2"], "--steady"),
                   (["dt-study", "--noise", "pink"], "--noise"),
                   (["dsmc-study", "wn", "--kick", "sideways"], "--kick")):
    p = subprocess.run([haff, "bench", *args], capture_output=True, text=True)
    check(p.returncode != 0 and name in p.stderr + p.stdout, f"{args}: exit {p.returncode}, {p.stderr.strip()}")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
