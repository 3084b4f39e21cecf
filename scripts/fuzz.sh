#!/usr/bin/env bash
# Runs the three loader fuzzers (scenario, model, urdf) side by side for SECONDS each, seeded
# from scenarios/ and models/, and prints each one's executions, coverage and findings.
# Usage: scripts/fuzz.sh BUILD_DIR SECONDS [INPUTS] (INPUTS: a subset of "scenario model urdf").
# The growing corpus stays in BUILD_DIR/corpus/;
# a crashing input lands in fuzz/findings/<input>/ (exit 1), to be fixed and then moved into
# fuzz/regressions/<input>/, which the test suite replays.
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:?usage: fuzz.sh BUILD_DIR SECONDS}
seconds=${2:?usage: fuzz.sh BUILD_DIR SECONDS}
inputs=(${3:-scenario model urdf})

declare -A seeds=([scenario]="scenarios" [model]="models/hydroleg_humanoid.yaml" [urdf]="models/hydroleg_humanoid.urdf")
pids=()
for input in "${inputs[@]}"; do
  corpus="$build/corpus/$input"
  findings="fuzz/findings/$input"
  mkdir -p "$corpus" "$findings"
  # the seeds: every shipped file of this kind, plus every input that once crashed
  for f in ${seeds[$input]} fuzz/regressions/$input/*; do
    [ -f "$f" ] && cp "$f" "$corpus/seed_$(basename "$f")"
    [ -d "$f" ] && for g in "$f"/*.yaml; do cp "$g" "$corpus/seed_$(basename "$g")"; done
  done
  # the same leak suppressions as make test-sanitize (third-party libraries only)
  LSAN_OPTIONS=suppressions=$PWD/scripts/sanitize.supp \
  "$build/fuzz/fuzz_$input" "$corpus" -max_total_time="$seconds" -max_len=32768 -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$findings/" > "$build/fuzz_$input.log" 2>&1 &
  pids+=($!)
done
echo "fuzz: ${inputs[*]} for ${seconds} s each (logs in $build/fuzz_*.log)"
rc=0
for p in "${pids[@]}"; do wait "$p" || rc=1; done

printf '%-9s %12s %10s %8s %8s %9s\n' input executions exec/s cov ft findings
for input in "${inputs[@]}"; do
  log="$build/fuzz_$input.log"
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | awk '{print $2}')
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | awk '{print $2}')
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(echo "$last" | grep -o 'cov: [0-9]*' | awk '{print $2}')
  ft=$(echo "$last" | grep -o 'ft: [0-9]*' | awk '{print $2}')
  found=$(find "fuzz/findings/$input" -type f | wc -l)
  printf '%-9s %12s %10s %8s %8s %9s\n' "$input" "${execs:-?}" "${rate:-?}" "${cov:-?}" "${ft:-?}" "$found"
  [ "$found" -gt 0 ] && rc=1
done
exit $rc
