#!/usr/bin/env bash
# Statistical regression test: compares a validation summary with the stored reference.
# Usage: compare_reference.sh HAFF SUMMARY.json REFERENCE.json
# Exit 77 (ctest: skipped) when there is nothing to compare: no reference generated yet, or a
# summary in which every check was skipped (this build cannot simulate).
set -euo pipefail
haff=$1 summary=$2 reference=$3
if [[ ! -f "$reference" ]]; then
  echo "SKIP: no reference $reference yet; generate it with"
  echo "  build/bin/haff validate --tier quick --threads 2 --write-reference data/reference/quick.json"
  echo "(docs/validation.md, \"References\"), and commit it with the command and commit it records"
  exit 77
fi
if [[ ! -f "$summary" ]]; then
  echo "no summary $summary: the quick tier (ctest validation.quick) did not run" >&2
  exit 1
fi
exec "$haff" validate --compare "$summary" --reference "$reference"
