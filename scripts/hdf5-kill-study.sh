#!/usr/bin/env bash
# How often a run killed (SIGKILL) at a random moment leaves an HDF5 file whose columns differ in
# length (a kill during a flush, which writes the columns one after another; docs/outputs.md).
#   scripts/hdf5-kill-study.sh [BINARY] [RUNS]     (defaults: build/hydroleg, 60)
# Each run is 600 s of side to side, killed 0.5-2.0 s of wall time after it starts; the file is
# read by Debian's h5py. Prints each file with two lengths, then the count. Not a test: a study.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build/hydroleg}
runs=${2:-60}
py=/usr/bin/python3  # Debian's, with python3-h5py
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mixed=0
for ((i = 1; i <= runs; ++i)); do
    out=$scratch/run
    rm -rf "$out"
    "$bin" run "$root/scenarios/side_to_side_switching.yaml" --duration 600 --quiet --no-render \
        --set output.format=hdf5 --out "$out" > /dev/null 2>&1 &
    pid=$!
    sleep "$($py -c 'import random; print(0.5 + 1.5 * random.random())')"
    kill -KILL "$pid"
    wait "$pid" 2> /dev/null || true
    verdict=$($py - "$out/trajectory.h5" <<'PY'
import sys
import h5py
try:
    f = h5py.File(sys.argv[1], "r", swmr=True)
except OSError as e:
    print("unreadable:", e)
    sys.exit()
for group in ("trajectory", "poses"):
    lengths = sorted({len(f[group][c]) for c in f[group]}) if group in f else []
    if len(lengths) > 1:
        print(f"{group}: columns of {lengths} rows")
PY
)
    if [[ -n $verdict ]]; then
        mixed=$((mixed + 1))
        echo "run $i: $verdict"
    fi
done
echo "$mixed of $runs killed runs left columns of two lengths (or no readable file)"
