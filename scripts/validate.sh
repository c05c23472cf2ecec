#!/usr/bin/env bash
# Runs a validation tier (quick, standard, full) and writes its report to out/validation/<tier>/.
# THREADS (default 2) sets the ensemble runner's threads; extra arguments go to haff validate.
# The statistical reference of the tier is compared when data/reference/<tier>.json exists.
set -euo pipefail
build_dir=${1:-build}
tier=${2:-standard}
shift $(( $# < 2 ? $# : 2 ))
exec "$build_dir/bin/haff" validate --tier "$tier" --threads "${THREADS:-2}" --report "out/validation/$tier" \
  --reference "data/reference/$tier.json" "$@"
