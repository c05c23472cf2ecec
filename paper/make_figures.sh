#!/usr/bin/env bash
# make figures: paper/make_figures.sh BUILD_DIR SCALE  (SCALE: test, quick, medium, paper)
# Runs the paper's protocol (paper/protocol.toml) with build/bin/haff, caching every run in
# out/paper/<scale>/, computes the theory curves with `haff theory`, draws the figures into
# out/figures/ (PNG and PDF) and writes out/figures/report.html. Options come from the environment
# (make passes its command-line variables through): R, REALISATIONS, TAU_MAX, FREE, DSMC, THREADS, FORCE, PAPER_OUT,
# PAPER_FIGURES, PAPER_PROTOCOL, HAFF; see paper/scripts/make_figures.py and paper/README.md.
set -euo pipefail
build_dir=${1:-build}
scale=${2:-quick}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
cd "$here/.."
# Debian's interpreter has matplotlib, numpy and h5py; the shell's python3 may not.
exec /usr/bin/python3 "$here/scripts/make_figures.py" "$build_dir" "$scale"
