#!/usr/bin/env bash
# A study's throughput (issue 37, docs/performance.md): 200 Monte Carlo walks of
# scenarios/walking_ground.yaml (link masses × normal(1, 0.05), actuator c × uniform(0.8, 1.2)) on
# the machine's cores, in process (`hydroleg sweep`) and through GNU parallel (a --plan), with
# no run files kept, trajectory.csv and trajectory.h5: the wall time of each and the disk its
# runs take. Not a test.
# Usage: scripts/bench-study.sh BUILD_DIR [SAMPLES] [WORK_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
hydroleg=$(realpath "${1:?usage: bench-study.sh BUILD_DIR [SAMPLES] [WORK_DIR]}")/hydroleg
samples=${2:-200}
work=${3:-$(mktemp -d)}
mkdir -p "$work"
jobs=$(nproc)
mc=(scenarios/walking_ground.yaml --samples "$samples" --seed 2025 --vary plant.mass_scale=normal:1:0.05
    --vary plant.actuator_c_scale=uniform:0.8:1.2)
now() { date +%s.%N; }
report() {  # name start end dir
  local du="-"; [ -d "$4/runs" ] && du=$(du -sb "$4/runs" | awk '{ printf "%.0f MB", $1 / 1e6 }')
  printf '%-34s %8.1f s   %s\n' "$1" "$(awk -v s="$2" -v e="$3" 'BEGIN { print e - s }')" "$du"
  rm -rf "$4/runs"  # gigabytes: the next configuration needs the disk
}
printf '%-34s %10s   %s\n' "$samples walks on $jobs cores" "wall" "runs on disk"
for fmt in none csv hdf5; do
  d="$work/inproc_$fmt"; rm -rf "$d"
  extra=(); [ "$fmt" != none ] && extra=(--keep-runs); [ "$fmt" = hdf5 ] && extra+=(--set output.format=hdf5)
  s=$(now); "$hydroleg" sweep "${mc[@]}" "${extra[@]}" --threads "$jobs" --out "$d" > "$d.log" 2>&1; e=$(now)
  report "in process, $fmt" "$s" "$e" "$d"
done
for fmt in csv hdf5; do
  d="$work/parallel_$fmt"; rm -rf "$d"
  extra=(); [ "$fmt" = hdf5 ] && extra=(--set output.format=hdf5)
  s=$(now)
  "$hydroleg" sweep "${mc[@]}" "${extra[@]}" --plan "$d" > "$d.log" 2>&1
  parallel --jobs "$jobs" < "$d/jobs.txt" || { echo "bench-study: jobs failed (see $d/runs/*.log)" >&2; exit 1; }
  "$hydroleg" sweep --collect "$d" >> "$d.log" 2>&1
  e=$(now)
  report "GNU parallel, $fmt" "$s" "$e" "$d"
done
