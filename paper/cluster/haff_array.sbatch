#!/bin/bash
# One run of the paper's protocol as a Slurm job array: task k runs realisations
# [k*PER_TASK, (k+1)*PER_TASK) with `haff run --realisations a:b` into parts/, and
# `haff merge` joins them into the file `make figures` expects (paper/README.md, "On a cluster").
#
#   make figures SCALE=paper CONFIGS_ONLY=1            # writes out/paper/paper/<run>.toml, runs nothing
#   RUN=heated_r0.90 sbatch paper/cluster/haff_array.sbatch
#   ... when every task has finished (or as a dependent job, see below):
#   RUN=heated_r0.90 MERGE=1 bash paper/cluster/haff_array.sbatch
#   make figures SCALE=paper                           # finds the merged files in its cache
#
# Sizing (paper/README.md, "Scales and measured runtimes"): one paper-scale realisation of one r
# costs about 62 core-minutes with the cell engine, measured by extrapolation from a short run;
# two realisations per task on two cores take about an hour, so 25 tasks cover the 50
# realisations of one r. Run from the repository root (the paths below are relative to it).
#SBATCH --job-name=haff-paper
#SBATCH --array=0-24
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=02:30:00
#SBATCH --output=parts/%x-%A_%a.log
set -euo pipefail
: "${RUN:?set RUN to a run of the protocol, e.g. RUN=heated_r0.90 (out/paper/paper/RUN.toml)}"
SCALE_DIR=${SCALE_DIR:-out/paper/paper}
HAFF=${HAFF:-build/bin/haff}
PER_TASK=${PER_TASK:-2}
PARTS=${PARTS:-parts}
config="$SCALE_DIR/$RUN.toml"
[[ -f "$config" ]] || { echo "no $config: run 'make figures SCALE=paper CONFIGS_ONLY=1' first" >&2; exit 1; }
mkdir -p "$PARTS"

if [[ "${MERGE:-0}" == 1 ]]; then
  # The merged file is the configuration's output.path, where make figures looks for it.
  output=$("$HAFF" run "$config" --check --json 2>/dev/null | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["output"]["path"])')
  exec "$HAFF" merge "$output" "$PARTS/$RUN".*.h5
fi

k=${SLURM_ARRAY_TASK_ID:?not inside a job array (sbatch sets SLURM_ARRAY_TASK_ID)}
a=$((k * PER_TASK))
b=$((a + PER_TASK))
# Each task checkpoints on its own (SIGTERM at the time limit writes it): resubmitting the same
# task resumes it with `haff run --resume`.
checkpoint="$PARTS/$RUN.$a-$b.h5.checkpoint"
if [[ -f "$checkpoint" ]]; then
  exec "$HAFF" run --resume "$checkpoint"
fi
exec "$HAFF" run "$config" --realisations "$a:$b" -o "$PARTS/$RUN.$a-$b.h5" \
  --set "ensemble.threads=${SLURM_CPUS_PER_TASK:-2}" --set "checkpoint.path=$checkpoint"
