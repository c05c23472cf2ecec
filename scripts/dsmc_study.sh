#!/usr/bin/env bash
# The DSMC runs behind the tables of docs/dsmc.md (`haff bench dsmc-study`; about 10 minutes on one
# core, one run at a time):
#   scripts/dsmc_study.sh [build] > study.jsonl && /usr/bin/python3 scripts/dsmc_study_table.py study.jsonl
# Cooling runs stop once T has fallen by e^-46 (tau = 46 d / eps, at most 2000): velocities are kept
# in the lab frame, and the centre-of-mass velocity left by round-off (~1e-18) must stay far below
# the thermal speed for the thermal velocities to keep their precision (docs/dsmc.md, "Limits").
set -euo pipefail
haff="${1:-build}/bin/haff"
study() { "$haff" bench dsmc-study "$@"; }
horizon() { awk -v d="$1" -v r="$2" -v per="${3:-1}" 'BEGIN { t = 46 * d / (1 - r * r) / per; printf "%d", (t < 2000 ? t : 2000) }'; }
for d in 3 2; do
  for r in 0.8 0.85 0.9 0.95; do
    study hcs --d "$d" --r "$r" --N 200000 --tau "$(horizon "$d" "$r")" --seed 1
  done
  for r in 0.8 0.9; do
    study wn --d "$d" --r "$r" --N 20000 --tau 400 --kick global --noise uniform --dt 0.01 --seed 2
  done
  study wn --d "$d" --r 0.8 --N 20000 --tau 400 --kick poisson --noise uniform --dt 0.05 --seed 3
  study vacf --d "$d" --r 1 --N 50000 --waits 200 --seed 4
  study vacf --d "$d" --r 0.9 --N 50000 --waits "$(horizon "$d" 0.9 12)" --seed 4
done
