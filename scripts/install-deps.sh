#!/usr/bin/env bash
# Installs the Debian packages haff needs, and only those that are missing.
# Idempotent: when everything is present it prints so and changes nothing.
# Usage: scripts/install-deps.sh [--with-browser] [--with-mpi] [--check]
#   --check         only list what is missing; exit 1 if anything is.
#   --with-browser  kept for compatibility: chromium (the validation report's browser test) is now
#                   installed by default.
#   --with-mpi      also OpenMPI (optional multi-rank ensembles).
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libgsl-dev libsundials-dev libeigen3-dev libhdf5-dev libfftw3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libfmt-dev libspdlog-dev librandom123-dev
  python3-matplotlib python3-h5py python3-numpy
  python3-mdanalysis python3-gsd python3-ase
  python3-dev pybind11-dev python3-pybind11 python3-pytest python3-tqdm python3-nbconvert python3-ipykernel python3-nbformat
  python3-xarray python3-pandas python3-setuptools python3-venv python3-pip python3-sphinx python3-myst-parser
  clang-format
  chromium
)
check_only=0
for arg in "$@"; do
  case "$arg" in
    --with-browser) ;;  # chromium is in the default list
    --with-mpi) packages+=(libopenmpi-dev openmpi-bin) ;;
    --check) check_only=1 ;;
    *) echo "install-deps.sh: unknown option '$arg'" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: missing: ${missing[*]}"
[[ $check_only -eq 1 ]] && exit 1

sudo=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "install-deps: not root and no sudo; install as root: apt-get install ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
echo "install-deps: apt-get update"
$sudo apt-get update -q
echo "install-deps: installing ${missing[*]}"
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "install-deps: done"
