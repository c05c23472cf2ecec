#!/usr/bin/env bash
# The DSMC runs behind the tables of docs/dsmc.md (about 20 minutes on one core):
#   bench/dsmc/study_table.sh [build] > study.jsonl && /usr/bin/python3 bench/dsmc/study_table.py study.jsonl
set -euo pipefail
study="${1:-build}/bin/haff-dsmc-study"
for d in 3 2; do
  for r in 0.8 0.85 0.9 0.95; do
    "$study" hcs --d "$d" --r "$r" --N 100000 --tau 2000 --seed 1
    "$study" wn --d "$d" --r "$r" --N 20000 --tau 1000 --kick global --noise uniform --dt 0.01 --seed 2
    "$study" wn --d "$d" --r "$r" --N 20000 --tau 1000 --kick poisson --noise uniform --dt 0.05 --seed 3
  done
  for r in 1 0.9 0.8; do
    "$study" vacf --d "$d" --r "$r" --N 50000 --waits 200 --seed 4
  done
done
