#!/usr/bin/env bash
# make bench: real-time factors of the trials, whole process, no rendering, one run at a time,
# RUNS times each (min / median / max), and 5 s of side to side against hydroleg's MuJoCo peer
# (bench/mujoco_peer.cpp: the same robot from our model files, in Debian's libmujoco-dev, RK4 at
# 1 ms, standing under eq. (5)) in alternating runs, as a wall-time ratio. The machine's speed
# drifts (±30 %), so only ratios within one run of this script compare.
# Usage: scripts/bench.sh BUILD_DIR [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(realpath "${1:?usage: bench.sh BUILD_DIR [RUNS]}")
runs=${2:-5}
hydroleg="$build/hydroleg"
out="$build/bench"
mkdir -p "$out"
if [ ! -x "$build/hydroleg_mujoco_peer" ] && [ -e /usr/include/mujoco/mujoco.h ]; then
  cmake -S . -B "$build" > /dev/null  # libmujoco-dev arrived after the first configure
  cmake --build "$build" --target hydroleg_mujoco_peer > /dev/null
fi
peer=""
if [ -x "$build/hydroleg_mujoco_peer" ]; then
  peer="$build/hydroleg_mujoco_peer"
else
  echo "bench: no MuJoCo peer (needs libmujoco-dev: install-deps.sh bench); hydroleg only" >&2
fi

now() { date +%s.%N; }
# seconds of wall time of one command, its output discarded
wall() { local s e; s=$(now); "$@" > /dev/null 2>&1; e=$(now); awk -v s="$s" -v e="$e" 'BEGIN { printf "%.4f\n", e - s }'; }
# "min median max" of the numbers on stdin
stats() { sort -g | awk '{ v[NR] = $1 } END { m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; printf "%.3f %.3f %.3f\n", v[1], m, v[NR] }'; }

printf '%-26s %6s %28s %26s\n' trial "sim s" "wall s min / median / max" "real time min / med / max"
for trial in side_to_side_switching in_air_walking walking_ground; do
  sim=$(awk '/^duration_s:/ { print $2 }' "scenarios/$trial.yaml")
  : > "$out/$trial.txt"
  for _ in $(seq "$runs"); do
    wall "$hydroleg" run "scenarios/$trial.yaml" --no-render --quiet --out "$out/run_$trial" >> "$out/$trial.txt"
  done
  read -r lo med hi < <(stats < "$out/$trial.txt")
  printf '%-26s %6s %10s / %6s / %6s %10.1fx / %5.1fx / %5.1fx\n' "$trial" "$sim" "$lo" "$med" "$hi" \
    "$(awk -v s="$sim" -v w="$hi" 'BEGIN { print s / w }')" "$(awk -v s="$sim" -v w="$med" 'BEGIN { print s / w }')" \
    "$(awk -v s="$sim" -v w="$lo" 'BEGIN { print s / w }')"
done

if [ -n "$peer" ]; then
  : > "$out/ours5.txt"; : > "$out/peer5.txt"
  for _ in $(seq "$runs"); do  # alternating, so both see the same machine
    wall "$hydroleg" run scenarios/side_to_side_switching.yaml --no-render --quiet --duration 5 --out "$out/run_5s" >> "$out/ours5.txt"
    wall "$peer" models/hydroleg_humanoid.yaml 5 rk4 1e-3 >> "$out/peer5.txt"
  done
  read -r olo omed ohi < <(stats < "$out/ours5.txt")
  read -r plo pmed phi < <(stats < "$out/peer5.txt")
  echo
  echo "5 s of side to side (whole process) against the MuJoCo peer (the same robot standing, RK4, 1 ms), $runs alternating runs:"
  printf '  hydroleg   %s / %s / %s s\n  MuJoCo     %s / %s / %s s\n' "$olo" "$omed" "$ohi" "$plo" "$pmed" "$phi"
  awk -v o="$omed" -v p="$pmed" 'BEGIN { printf "  wall-time ratio hydroleg / MuJoCo (medians): %.2f (target <= 1.0)\n", o / p }'
fi

# mimo_lqr against eq. (5) on the five trials of scenarios/mimo/ (issue 24's target: a real-time
# factor at least 90 % of eq. (5)'s), alternating; each real-time factor from the run's own
# simulated time (a run that falls stops early) over its whole-process wall time, the design at
# its start included
echo
echo "mimo_lqr against eq. (5), $runs alternating runs each, median real-time factors (whole process):"
rtf() {  # real-time factor of one run: simulated seconds (control ticks / rate) over wall seconds
  local w; w=$(wall "$hydroleg" run "$1" --no-render --quiet --out "$2")
  python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(s['control_ticks'] / 1000.0 / float(sys.argv[2]))" \
    "$2/summary.json" "$w"
}
for trial in in_air_walking up_down side_to_side_switching zmp_control walking_ground; do
  : > "$out/eq5_$trial.txt"; : > "$out/mimo_$trial.txt"
  for _ in $(seq "$runs"); do
    rtf "scenarios/$trial.yaml" "$out/run_eq5" >> "$out/eq5_$trial.txt"
    rtf "scenarios/mimo/$trial.yaml" "$out/run_mimo" >> "$out/mimo_$trial.txt"
  done
  read -r _ emed _ < <(stats < "$out/eq5_$trial.txt")
  read -r _ mmed _ < <(stats < "$out/mimo_$trial.txt")
  printf '  %-24s eq. (5) %6.1fx   mimo_lqr %6.1fx   ratio %.2f (target >= 0.90)\n' "$trial" "$emed" "$mmed" \
    "$(awk -v a="$mmed" -v b="$emed" 'BEGIN { print a / b }')"
done
