#!/usr/bin/env bash
# Installs the Debian packages hydroleg builds and runs with. Idempotent: packages already
# present are skipped, so `make build` stays fast once a machine is set up.
# `install-deps.sh fuzz` adds what `make fuzz` needs (clang and its libFuzzer runtime),
# `install-deps.sh cluster` what `make test-cluster` needs (Slurm and munge), `install-deps.sh
# view` what `make test-view` needs (Debian's Chromium), `install-deps.sh python` the Python
# module's (pybind11, numpy, pytest, SciPy, matplotlib for Debian's python3). Every call also installs the replay page's
# npm packages (web/package-lock.json) with `npm ci`, once per lock file.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config
  ninja-build           # the build compiles across targets at once (Makefile)
  liblapack-dev libblas-dev  # Simbody's linear algebra (Simbody itself: scripts/build-simbody.sh)
  xz-utils              # build-simbody.sh unpacks Debian's Simbody source tarball (fetched with apt-get source)
  libeigen3-dev         # linear algebra for the pure math (LQR, IK, scheduler)
  libyaml-cpp-dev       # scenario and model files
  liburdfdom-dev        # robot description (URDF)
  libcli11-dev          # command line
  doctest-dev           # unit tests
  libosmesa6-dev        # off-screen software rendering
  libpng-dev            # PNG frames
  nlohmann-json3-dev    # JSON output (summary, --json)
  libhdf5-dev zlib1g-dev  # output.format: hdf5 (trajectory.h5, its chunks deflated)
  python3-h5py          # the tests read trajectory.h5 with h5py too, without hydroleg
  gnuplot-nox           # hydroleg plot (pngcairo terminal)
  fonts-dejavu-core     # the plots' font
  parallel              # GNU parallel: runs a sweep plan's jobs.txt (and its test)
)
# Node.js and npm bundle the replay page (web/); a machine that has them (any source) keeps its own
if ! command -v node > /dev/null || ! command -v npm > /dev/null; then
  PACKAGES+=(nodejs npm)
fi
if [ "${1:-}" = "fuzz" ]; then
  PACKAGES+=(clang libclang-rt-14-dev)  # libFuzzer and clang's sanitizer runtimes
fi
if [ "${1:-}" = "bench" ]; then
  PACKAGES+=(libmujoco-dev)              # make bench: the MuJoCo peer it compares against
fi
if [ "${1:-}" = "python" ]; then             # make python, make test-python: Debian's python3
  PACKAGES+=(python3-dev pybind11-dev python3-numpy python3-pytest python3-scipy python3-matplotlib python3-pandas)
  PACKAGES+=(python3-cvxopt)  # the reference QP solver of python/tests/test_qp.py
  PACKAGES+=(python3-venv python3-skbuild python3-build)  # pip install . and the wheel (make test-pip)
fi
if [ "${1:-}" = "view" ]; then
  PACKAGES+=(chromium)                   # make test-view: the replay opened in a real browser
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

if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}" >&2
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The replay page's packages, exactly as web/package-lock.json pins them (three.js, uPlot, esbuild,
# playwright-core); again only when the lock file changed since the last install.
WEB="$(cd "$(dirname "$0")/../web" && pwd)"
if [ ! -f "$WEB/node_modules/.package-lock.json" ] || [ "$WEB/package-lock.json" -nt "$WEB/node_modules/.package-lock.json" ]; then
  echo "install-deps: npm ci in web/" >&2
  (cd "$WEB" && npm ci --no-audit --no-fund --loglevel=error)
fi
