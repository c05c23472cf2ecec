#!/usr/bin/env bash
# Runs a validation tier (quick, standard, full) and writes its report to out/validation/<tier>/.
# THREADS (default 2) sets the ensemble runner's threads; extra arguments go to haff validate.
# The statistical reference of the tier is compared when data/reference/<tier>.json exists.
# The standard and full tiers also run the long-run integrity soak (validation/soak/soak.py: the
# paper's protocol at N = 10^4 for 5x10^7 collisions; about 6 CPU minutes), written to
# out/validation/<tier>/soak/.
set -euo pipefail
build_dir=${1:-build}
tier=${2:-standard}
shift $(( $# < 2 ? $# : 2 ))
status=0
"$build_dir/bin/haff" validate --tier "$tier" --threads "${THREADS:-2}" --report "out/validation/$tier" \
  --reference "data/reference/$tier.json" "$@" || status=$?
if [ "$tier" != quick ]; then
  /usr/bin/python3 validation/soak/soak.py "$build_dir/bin/haff" paper/protocol.toml "out/validation/$tier/soak" \
    || { echo "validate.sh: the soak test failed (out/validation/$tier/soak/soak.json)" >&2; [ "$status" -ne 0 ] || status=1; }
fi
exit "$status"
