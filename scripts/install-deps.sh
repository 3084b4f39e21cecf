#!/usr/bin/env bash
# Installs the Debian packages hydroleg builds and runs with. Idempotent: packages already
# present are skipped, so `make build` stays fast once a machine is set up.
# `install-deps.sh fuzz` adds what `make fuzz` needs (clang and its libFuzzer runtime),
# `install-deps.sh cluster` what `make test-cluster` needs (Slurm and munge).
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config
  liblapack-dev libblas-dev  # Simbody's linear algebra (Simbody itself: scripts/build-simbody.sh)
  curl xz-utils         # build-simbody.sh fetches Debian's Simbody source tarball
  libeigen3-dev         # linear algebra for the pure math (LQR, IK, scheduler)
  libyaml-cpp-dev       # scenario and model files
  liburdfdom-dev        # robot description (URDF)
  libcli11-dev          # command line
  doctest-dev           # unit tests
  libosmesa6-dev        # off-screen software rendering
  libpng-dev            # PNG frames
  nlohmann-json3-dev    # JSON output (summary, --json)
  gnuplot-nox           # hydroleg plot (pngcairo terminal)
  fonts-dejavu-core     # the plots' font
  parallel              # GNU parallel: runs a sweep plan's jobs.txt (and its test)
)
if [ "${1:-}" = "fuzz" ]; then
  PACKAGES+=(clang libclang-rt-14-dev)  # libFuzzer and clang's sanitizer runtimes
fi
if [ "${1:-}" = "bench" ]; then
  PACKAGES+=(libmujoco-dev)              # make bench: the MuJoCo peer it compares against
fi
if [ "${1:-}" = "cluster" ]; then
  PACKAGES+=(slurm-wlm munge python3)    # make test-cluster: a one-node Slurm on localhost
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
