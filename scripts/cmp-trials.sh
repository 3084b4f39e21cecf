#!/usr/bin/env bash
# Runs every shipped trial (scenarios/ and its folders) of two checkouts with their own builds,
# --no-render, and compares what they wrote: trajectory.csv, poses.csv and scene.json byte for
# byte (cmp), summary.json with its timing fields set aside, and the exit codes; then
# `bode --joint l_hip_pitch --json`. Trials only the new checkout has are listed, not compared.
# A change that should move nothing shows nothing that differs.
# Usage: scripts/cmp-trials.sh OLD_CHECKOUT [NEW_CHECKOUT] [WORK_DIR]
#   each checkout built (CHECKOUT/build/hydroleg), e.g. OLD_CHECKOUT a `git worktree add` of the
#   old commit; NEW_CHECKOUT defaults to this one. About 6 minutes on 2 cores.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
old=$(realpath "$1"); new=$(realpath "${2:-$here}"); work=${3:-$(mktemp -d)}
for which in old new; do
  root=${!which}
  (cd "$root" && for f in scenarios/*.yaml scenarios/*/*.yaml scenarios/*/*/*.yaml; do
     [ "$which" = new ] && [ ! -f "$old/$f" ] && { echo "only in the new checkout: $f"; continue; }
     d="$work/$which/${f%.yaml}"; mkdir -p "$d"
     rc=0; ./build/hydroleg run "$f" --out "$d" --no-render --quiet > /dev/null 2>&1 || rc=$?
     echo "$f $rc" >> "$work/$which/exit_codes.txt"
   done
   ./build/hydroleg bode --joint l_hip_pitch --json > "$work/$which/bode.json")
done
same=0; differ=0
while read -r rel; do
  if cmp -s "$work/old/$rel" "$work/new/$rel"; then same=$((same + 1)); else differ=$((differ + 1)); echo "differs: $rel"; fi
done < <(cd "$work/old" && find . \( -name trajectory.csv -o -name poses.csv -o -name scene.json -o -name bode.json -o -name exit_codes.txt \) | sort)
python3 - "$work" <<'PY'
import json, pathlib, sys
work = pathlib.Path(sys.argv[1])
timing = {"wall_time_s", "real_time_factor", "simulation_real_time_factor", "render_wall_time_s", "render_wall_s"}
def strip(o):
    if isinstance(o, dict): return {k: strip(v) for k, v in o.items() if k not in timing}
    if isinstance(o, list): return [strip(v) for v in o]
    return o
n = bad = 0
for a in sorted((work / "old").rglob("summary.json")):
    b = work / "new" / a.relative_to(work / "old")
    n += 1
    if not b.exists() or strip(json.loads(a.read_text())) != strip(json.loads(b.read_text())):
        bad += 1
        print("summary differs:", a.relative_to(work / "old"))
print(f"summaries: {n - bad} identical, {bad} differ (timing fields set aside)")
PY
echo "files: $same identical, $differ differ (trajectory.csv, poses.csv, scene.json, bode.json, exit codes)"
[ "$differ" -eq 0 ]
